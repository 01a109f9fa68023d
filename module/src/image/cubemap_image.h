// A cubemap's pixels on the CPU, with no GL: six faces, each a mip chain.
// The module keeps one per cubemap (for context loss and saving); the mip
// filters, the KTX reader and writer and the image files work on it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/host_memory.h"
#include "localcube/localcube.h"

namespace lc::detail {

struct CubemapImage {
    uint32_t size = 0;  // level 0 face size
    uint32_t mip_levels = 1;
    lc_pixel_format format = LC_FORMAT_RGBA8;
    // faces[f][level]: every level, tightly packed texels or ASTC blocks,
    // from `allocator` (the level lists themselves are small std vectors).
    std::vector<HostBuffer> faces[LC_FACE_COUNT];
    // Where the pixels come from: a context's (the host's callbacks), or
    // malloc for images made outside one. Mips and parsers allocate here.
    const HostAllocator* allocator = &default_host_allocator();

    // The bytes of every face and level.
    uint64_t bytes() const {
        uint64_t total = 0;
        for (const auto& face : faces)
            for (const HostBuffer& level : face) total += level.size();
        return total;
    }
};

}  // namespace lc::detail
