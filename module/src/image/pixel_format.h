// What each lc_pixel_format is in memory: one table, used by the CPU copy,
// the mip filters and the KTX files. Its GL names are in gl/gl_formats.h.
#pragma once

#include <cstddef>
#include <cstdint>

#include "localcube/localcube.h"

namespace lc::detail {

struct PixelFormat {
    const char* name;          // "RGBA8", used in log lines
    uint32_t bytes_per_pixel;  // uncompressed only
    uint32_t block;            // compressed: block width and height in texels (16 bytes a block); 0 = not
};

// The entry for a format; nullptr for values outside lc_pixel_format.
const PixelFormat* pixel_format(lc_pixel_format format);

// Bytes of one face of mip level `level` of a cubemap of level-0 size `size`.
size_t level_bytes(const PixelFormat& format, uint32_t size, uint32_t level);

// The size of mip level `level`: max(1, size >> level).
inline uint32_t level_size(uint32_t size, uint32_t level) { return size >> level ? size >> level : 1; }

// The full mip chain length of a square image: floor(log2(size)) + 1.
uint32_t full_mip_levels(uint32_t size);

}  // namespace lc::detail
