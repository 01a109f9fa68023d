// The object behind an lc_texture: a 2D RGBA8 base texture and its CPU copy.
#pragma once

#include <cstdint>

#include "core/host_memory.h"
#include "gl/gl_api.h"

namespace lc::detail {

struct Texture {
    HostString label;
    uint32_t width = 0, height = 0;
    bool mipmapped = false, clamp = false;
    HostBuffer pixels;  // RGBA8, tightly packed, from the context's allocator

    GLuint texture = 0;

    bool upload(const GlApi& gl);
    void destroy_gl(const GlApi& gl);
    void forget_gl() { texture = 0; }
    // Estimated GPU bytes: level 0, and a third more for a mip chain.
    uint64_t gpu_bytes() const { return texture ? (mipmapped ? uint64_t(pixels.size()) * 4 / 3 : pixels.size()) : 0; }
};

}  // namespace lc::detail
