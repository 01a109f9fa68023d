// A cubemap's pixels on the CPU, with no GL: six faces, each a mip chain.
// The module keeps one per cubemap (for context loss and saving); the mip
// filters, the KTX reader and writer and the image files work on it.
#pragma once

#include <cstdint>
#include <vector>

#include "localcube/localcube.h"

namespace lc::detail {

struct CubemapImage {
    uint32_t size = 0;  // level 0 face size
    uint32_t mip_levels = 1;
    lc_pixel_format format = LC_FORMAT_RGBA8;
    // faces[f][level]: every level, tightly packed texels or ASTC blocks.
    std::vector<std::vector<uint8_t>> faces[LC_FACE_COUNT];
};

}  // namespace lc::detail
