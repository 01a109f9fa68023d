// GL_LINEAR sampling of level 0, as OpenGL ES 3.0 section 3.8.10 defines it.
#include <cmath>

#include "reference/reference.h"

namespace lc_ref {
namespace {

// A texel index wrapped into [0, size) by the wrap mode.
int64_t wrap_index(int64_t i, int64_t size, Wrap wrap) {
    if (wrap == Wrap::kClampToEdge) return i < 0 ? 0 : (i >= size ? size - 1 : i);
    const int64_t m = i % size;  // C++ `%` keeps the sign of i; repeat needs a true modulo
    return m < 0 ? m + size : m;
}

glm::vec3 texel(const Texture& texture, int64_t i, int64_t j) {
    const uint8_t* p = &texture.rgba8[(size_t(j) * texture.width + size_t(i)) * 4];
    return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

}  // namespace

glm::vec3 sample_linear(const Texture& texture, glm::vec2 st, Wrap wrap) {
    if (texture.width == 0 || texture.height == 0) return glm::vec3(0.0f);
    // A NaN or infinite coordinate has no texel; black rather than undefined behaviour in the casts below.
    if (!std::isfinite(st.x) || !std::isfinite(st.y)) return glm::vec3(0.0f);
    const int64_t w = texture.width, h = texture.height;
    // Texel centres sit at (i + 0.5) / size, hence the half-texel shift.
    // Clamped so the integer casts below stay defined; a float this large has no fraction left to filter.
    constexpr float kLimit = 1099511627776.0f;  // 2^40
    const float u = glm::clamp(st.x * float(w) - 0.5f, -kLimit, kLimit);
    const float v = glm::clamp(st.y * float(h) - 0.5f, -kLimit, kLimit);
    const float u_floor = std::floor(u), v_floor = std::floor(v);
    const float a = u - u_floor, b = v - v_floor;
    const int64_t i0 = int64_t(u_floor), j0 = int64_t(v_floor);
    const int64_t i_lo = wrap_index(i0, w, wrap), i_hi = wrap_index(i0 + 1, w, wrap);
    const int64_t j_lo = wrap_index(j0, h, wrap), j_hi = wrap_index(j0 + 1, h, wrap);
    return (1.0f - a) * (1.0f - b) * texel(texture, i_lo, j_lo) + a * (1.0f - b) * texel(texture, i_hi, j_lo) +
           (1.0f - a) * b * texel(texture, i_lo, j_hi) + a * b * texel(texture, i_hi, j_hi);
}

}  // namespace lc_ref
