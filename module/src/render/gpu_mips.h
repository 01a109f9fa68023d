// LC_MIPS_FILTERED built on the GPU: the chain of a cubemap texture whose
// level 0 was rendered there, filtered level by level by the same Gaussian
// lobe as the CPU filter (image/filtered_mips.cpp), with no read-back.
#pragma once

#include "core/context.h"

namespace lc::detail {

// The state groups build_filtered_mips_on_gpu changes, and the texture
// units from 0 up it binds: the caller's guard saves them (with
// lc_context::kGuardWatchesOutOfMemory, so a GL out-of-memory is the call's).
constexpr uint32_t kGpuMipsStateGroups =
    kStateProgram | kStateVertexArray | kStateTextures | kStateFramebuffer | kStateViewport | kStateRaster;
constexpr int kGpuMipsTextureUnits = 1;

// Renders levels 1..levels-1 of every face of `texture`, a
// GL_TEXTURE_CUBE_MAP with every one of its `levels` levels allocated
// (glTexStorage2D, or glTexImage2D per level) in `format` (RGBA8 or
// RGBA16F, colour-renderable here) whose
// level 0 holds the faces `size` texels wide: level L from level L - 1 by
// filtered_mip_step's lobe, one full-screen triangle per face and level.
// Queues GL work only: no glFinish, no read-back, no CPU copy. The texture's
// base and max level and filters are left as they were found; the groups
// above are the caller's guard's. `call` and `label` start its log line.
// LC_ERROR_SHADER if the filter program does not build (logged once by the
// program cache), LC_ERROR_UNSUPPORTED if GL cannot render to `format`,
// LC_ERROR_OUT_OF_MEMORY if GL runs out: one line each.
lc_result build_filtered_mips_on_gpu(lc_context* ctx, GLuint texture, uint32_t size, lc_pixel_format format,
                                     uint32_t levels, const char* call, const char* label);

// Levels [first, end) only (1 <= first; every level below first built),
// each from the one before, as above: a chain built a few levels a step.
// Building [1, k) then [k, levels) renders what [1, levels) does.
lc_result build_filtered_mip_levels_on_gpu(lc_context* ctx, GLuint texture, uint32_t size, lc_pixel_format format,
                                           uint32_t first, uint32_t end, const char* call, const char* label);

// Faces [first_face, end_face) of level `level` (>= 1; every face of the
// level below built) only: a level built a few faces a step. The faces of
// a level may come in any number of calls, in order; each reads the whole
// level below, since the lobe crosses the seams.
lc_result build_filtered_mip_faces_on_gpu(lc_context* ctx, GLuint texture, uint32_t size, lc_pixel_format format,
                                          uint32_t level, uint32_t first_face, uint32_t end_face, const char* call,
                                          const char* label);

}  // namespace lc::detail
