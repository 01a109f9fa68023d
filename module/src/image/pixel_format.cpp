#include "image/pixel_format.h"

namespace lc::detail {

namespace {

const PixelFormat kFormats[LC_FORMAT_COUNT] = {
    {"RGBA8", 4, 0},
    {"RGBA16F", 8, 0},
    {"ASTC 4x4", 0, 4},
    {"ASTC 8x8", 0, 8},
};

}  // namespace

const PixelFormat* pixel_format(lc_pixel_format format) {
    return unsigned(format) < LC_FORMAT_COUNT ? &kFormats[format] : nullptr;
}

size_t level_bytes(const PixelFormat& format, uint32_t size, uint32_t level) {
    const size_t s = level_size(size, level);
    if (!format.block) return s * s * format.bytes_per_pixel;
    const size_t blocks = (s + format.block - 1) / format.block;
    return blocks * blocks * 16;
}

uint32_t full_mip_levels(uint32_t size) {
    uint32_t levels = 1;
    for (; size > 1; size >>= 1) ++levels;
    return levels;
}

}  // namespace lc::detail
