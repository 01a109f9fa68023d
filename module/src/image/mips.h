// The two mip filters of an uncompressed cubemap image, side by side. Both
// replace levels 1.. from level 0 on the CPU rather than by glGenerateMipmap,
// so the chain is the same on every driver, is kept for context loss and
// can be saved. Both allocate from the image's allocator and return false
// when it refuses (its failed_bytes says how much), leaving level 0 alone.
#pragma once

#include "image/cubemap_image.h"

namespace lc::detail {

// LC_MIPS_GENERATE: 2x2 box filtering per face (box_mips.cpp).
bool generate_box_mips(CubemapImage* image);

// LC_MIPS_FILTERED: each level is level 0 blurred by a Gaussian lobe on the
// sphere, so that a LOD means an angle (filtered_mips.cpp). Reports
// "filter" progress a face and level at a time.
bool generate_filtered_mips(CubemapImage* image, lc_progress_fn progress, void* progress_user);

// The Gaussian lobe that makes level `level` (>= 1) of a filtered chain
// whose level 0 is `size` texels wide from level `level` - 1: sigma takes
// level - 1's width to level's (radians), radius is where the lobe is cut
// (3 sigma, at most pi). The CPU filter and the GPU one (render/gpu_mips.cpp)
// both take it from here.
struct FilterStep {
    float sigma, radius;
};
FilterStep filtered_mip_step(uint32_t size, uint32_t level);

}  // namespace lc::detail
