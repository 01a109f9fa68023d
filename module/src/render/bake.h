// lc_cubemap_bake's rendering: six faces from the capture point, read back
// into a CPU image, and its mip chain.
#pragma once

#include "core/context.h"
#include "image/cubemap_image.h"

namespace lc::detail {

// `d` with every zero that stands for a default replaced by it (size,
// near and far planes, label): the one place a bake's defaults live.
lc_bake_desc bake_desc_defaults(const lc_bake_desc& d);

// Renders the bake's items and callback into `out` (level 0 of six faces,
// then the mips `d.mips` asks for), reporting progress. `d` has its
// defaults filled in (bake_desc_defaults), and the API checked every
// argument and item. Logs one line and returns the error if GL cannot
// render the format or a GL error occurs.
lc_result bake_cubemap(lc_context* ctx, const lc_bake_desc& d, const char* label, CubemapImage* out);

// LC_BAKE_ON_GPU: what `cubemap` is before its texture exists: the bake's
// size and format, its level count (the full chain, or level 0 alone with
// LC_MIPS_NONE), whether it keeps a CPU copy, baked on the GPU. The one
// place a GPU cubemap's levels are counted; its texture is made to match
// (by bake_cubemap_on_gpu, or a deferred bake's first update_step_on_gpu).
void start_gpu_cubemap(const lc_bake_desc& d, Cubemap* cubemap);

// LC_BAKE_ON_GPU: the same faces rendered straight into level 0 of a new
// texture for `cubemap` (RGBA16F is baked RGBA8, with a warning, where it
// is not colour-renderable), the mips `d.mips` asks for built there, and
// nothing read back but with LC_BAKE_KEEP_CPU_COPY (every level, once the
// chain is built). Sets the cubemap's texture, size, format, levels and
// keeps_cpu_copy; the API registers it as it is (no upload).
lc_result bake_cubemap_on_gpu(lc_context* ctx, const lc_bake_desc& d, const char* label, Cubemap* cubemap);

// One step of the update `cubemap->update` holds (lc_cubemap_update_step):
// up to budget.faces faces into the second texture; once all six are
// there, its mips, and it takes the place of the texture (*complete = 1).
// No read-back and no wait on the GPU.
lc_result update_step_on_gpu(lc_context* ctx, Cubemap* cubemap, const lc_update_budget& budget, int* complete);

}  // namespace lc::detail
