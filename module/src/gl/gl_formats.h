// The GL names of each lc_pixel_format, for uploads and render targets, and
// of each lc_index_type. What a pixel format is in memory is
// image/pixel_format.h.
#pragma once

#include "gl/gl_api.h"

namespace lc::detail {

struct GlFormat {
    GLenum internal_format;  // glTexImage2D / glCompressedTexImage2D / glRenderbufferStorage internalformat
    GLenum format, type;     // for uncompressed uploads and read-backs; 0 for compressed ones
};

// The entry for a valid format.
const GlFormat& gl_format(lc_pixel_format format);

// An index type's GL type and bytes per index; both 0 for LC_INDEX_NONE and
// for values outside the enum (which the API rejects with that).
struct GlIndexType {
    GLenum type;
    size_t size;
};
GlIndexType gl_index_type(lc_index_type type);

}  // namespace lc::detail
