// The GL names of each lc_pixel_format, for uploads and render targets.
// What a format is in memory is image/pixel_format.h.
#pragma once

#include "gl/gl_api.h"

namespace lc::detail {

struct GlFormat {
    GLenum internal_format;  // glTexImage2D / glCompressedTexImage2D / glRenderbufferStorage internalformat
    GLenum format, type;     // for uncompressed uploads and read-backs; 0 for compressed ones
};

// The entry for a valid format.
const GlFormat& gl_format(lc_pixel_format format);

}  // namespace lc::detail
