// What each lc_pixel_format is in GL and in memory: one table, used by
// uploads, mip generation, and the file formats.
#pragma once

#include <cstddef>
#include <cstdint>

#include "gl/gl_api.h"

namespace lc::detail {

struct PixelFormat {
    const char* name;          // "RGBA8", used in log lines
    GLenum internal_format;    // glTexImage2D / glCompressedTexImage2D internalformat
    GLenum format, type;       // for uncompressed uploads; 0 for compressed ones
    uint32_t bytes_per_pixel;  // uncompressed only
    uint32_t block;            // compressed: block width and height in texels (16 bytes a block); 0 = not
};

// The entry for a format; nullptr for values outside lc_pixel_format.
const PixelFormat* pixel_format(lc_pixel_format format);

// Bytes of one face of mip level `level` of a cubemap of level-0 size `size`.
size_t level_bytes(const PixelFormat& format, uint32_t size, uint32_t level);

// The size of mip level `level`: max(1, size >> level).
inline uint32_t level_size(uint32_t size, uint32_t level) { return size >> level ? size >> level : 1; }

// GL names of the ASTC formats (GL_KHR_texture_compression_astc_ldr).
constexpr GLenum kGlCompressedRgbaAstc4x4 = 0x93B0;
constexpr GLenum kGlCompressedRgbaAstc8x8 = 0x93B7;

}  // namespace lc::detail
