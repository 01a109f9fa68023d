// Checks on the float arrays the C API takes, and the "all zero means
// identity" rule of its model matrices: one place for each.
#pragma once

#include <cmath>
#include <cstddef>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace lc::detail {

inline bool finite(const float* v, size_t n) {
    for (size_t i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

inline bool all_zero(const float* v, size_t n) {
    for (size_t i = 0; i < n; ++i)
        if (v[i] != 0.0f) return false;
    return true;
}

// A column-major model matrix from the API, in double; NULL or all zero = identity.
inline glm::dmat4 model_or_identity(const float m[16]) {
    return !m || all_zero(m, 16) ? glm::dmat4(1.0) : glm::dmat4(glm::make_mat4(m));
}

}  // namespace lc::detail
