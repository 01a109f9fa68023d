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

}  // namespace lc::detail
