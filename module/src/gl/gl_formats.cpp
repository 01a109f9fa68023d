#include "gl/gl_formats.h"

namespace lc::detail {

namespace {

// GL_KHR_texture_compression_astc_ldr; not in every GLES3/gl3.h.
constexpr GLenum kGlCompressedRgbaAstc4x4 = 0x93B0;
constexpr GLenum kGlCompressedRgbaAstc8x8 = 0x93B7;

const GlFormat kGlFormats[LC_FORMAT_COUNT] = {
    {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE},
    {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT},
    {kGlCompressedRgbaAstc4x4, 0, 0},
    {kGlCompressedRgbaAstc8x8, 0, 0},
};

}  // namespace

const GlFormat& gl_format(lc_pixel_format format) { return kGlFormats[format]; }

GlIndexType gl_index_type(lc_index_type type) {
    switch (type) {
        case LC_INDEX_UINT8: return {GL_UNSIGNED_BYTE, 1};
        case LC_INDEX_UINT16: return {GL_UNSIGNED_SHORT, 2};
        case LC_INDEX_UINT32: return {GL_UNSIGNED_INT, 4};
        default: return {0, 0};
    }
}

}  // namespace lc::detail
