// The object behind an lc_texture: a 2D RGBA8 base texture and its CPU copy.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gl/gl_api.h"

namespace lc::detail {

struct Texture {
    std::string label;
    uint32_t width = 0, height = 0;
    bool mipmapped = false, clamp = false;
    std::vector<uint8_t> pixels;  // RGBA8, tightly packed

    GLuint texture = 0;

    bool upload(const GlApi& gl);
    void destroy_gl(const GlApi& gl);
    void forget_gl() { texture = 0; }
};

}  // namespace lc::detail
