// The object behind an lc_cubemap: its CPU image (kept for context loss and
// saving) and its GL texture.
#pragma once

#include "core/host_memory.h"

#include "gl/gl_api.h"
#include "image/cubemap_image.h"

namespace lc::detail {

// A re-bake spread over frames (lc_cubemap_update_begin / _step): drawn
// into `back`, which takes the place of the cubemap's texture only once
// every face and level is done, so no draw sees it half made.
struct CubemapUpdate {
    bool active = false;
    lc_bake_desc desc{};             // its items point into `items`
    HostVector<lc_bake_item> items;  // the host's array, copied at begin
    uint32_t faces_done = 0;         // 0..6; then the mips
    uint32_t levels_done = 1;        // levels built: 1 (level 0, once the faces are done) .. the chain's
    uint32_t level_faces_done = 0;   // faces built of level levels_done (LC_MIPS_FILTERED, 0..5)
    // Kept from one update to the next: the texture being filled (the last
    // front texture, once swapped) and its face target.
    GLuint back = 0, framebuffer = 0, depth = 0;
};

struct Cubemap : CubemapImage {
    HostString label;
    bool imported = false;  // the host's texture: never uploaded or deleted here, and no CPU image
    // False with LC_CUBEMAP_NO_CPU_COPY: the faces are emptied once
    // uploaded, and after a context loss the host re-supplies them.
    bool keeps_cpu_copy = true;
    lc_mip_mode mips = LC_MIPS_NONE;  // how the chain was made (a re-supply must match)

    bool baked_on_gpu = false;  // LC_BAKE_ON_GPU: its texture was rendered, and may be updated
    // LC_BAKE_DEFERRED: no texture until its first update completes; until
    // then whatever reads it leaves it out (see pending()).
    bool first_bake_pending = false;
    bool pending() const { return first_bake_pending; }

    GLuint texture = 0;
    CubemapUpdate update;

    // Uploads every level of every face. Returns false on GL_OUT_OF_MEMORY.
    bool upload(const GlApi& gl);
    void destroy_gl(const GlApi& gl);
    void forget_gl() {
        texture = 0;
        update.active = false;
        update.back = update.framebuffer = update.depth = 0;
    }
    // Estimated GPU bytes of the module's texture: every face and level
    // (in 64 bits: six 16384^2 faces pass 4 GiB, a 32-bit size_t).
    uint64_t gpu_bytes() const;
};

}  // namespace lc::detail
