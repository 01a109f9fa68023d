// The lookup direction of a case computed three ways, at any precision T
// (float for highp, lc::detail::Half for mediump, double):
// - robust: the module's formulation (module/src/math/local_correction.h)
//   on probe-space inputs, as the fragment stage receives them;
// - naive: the seed's world-space formulation, which relies on 1/0 = inf;
//   compiled only into tests and benchmarks, as the thing to beat.
#pragma once

#include <algorithm>

#include "math/half.h"
#include "math/local_correction.h"
#include "stability/extreme_matrix.h"

namespace lc_stability {

template <typename T>
using Vec3 = lc::detail::Vec3<T>;

template <typename T>
Vec3<T> to(glm::dvec3 v) {
    return Vec3<T>(T(v.x), T(v.y), T(v.z));
}

template <typename T>
glm::dvec3 from(Vec3<T> v) {
    return glm::dvec3(double(v.x), double(v.y), double(v.z));
}

// The direction-component epsilon and inside margin each precision uses
// (see local_correction.h): mediump for Half, highp otherwise.
template <typename T>
constexpr bool is_mediump = std::is_same<T, lc::detail::Half>::value;
template <typename T>
double direction_epsilon() {
    return is_mediump<T> ? double(lc::detail::kDirectionEpsilonMediump) : double(lc::detail::kDirectionEpsilon);
}
template <typename T>
double inside_margin() {
    return is_mediump<T> ? double(lc::detail::kInsideMarginMediump) : double(lc::detail::kInsideMargin);
}

// The module's way. The CPU builds probe space in double (draw.cpp); the
// vertex stage hands the fragment stage p and d, rounded to its precision.
template <typename T>
glm::dvec3 robust_direction(const Case& c) {
    const glm::dvec3 half = 0.5 * (c.box_max - c.box_min);
    const glm::dvec3 lo = (c.box_min - c.capture) / half, hi = (c.box_max - c.capture) / half;
    const glm::dvec3 axis_scale = std::max(half.x, std::max(half.y, half.z)) / half;
    glm::dvec3 clamp_lo, clamp_hi;
    lc::detail::box_clamp_bounds(lo, hi, inside_margin<T>(), &clamp_lo, &clamp_hi);
    return from(lc::detail::box_lookup_direction(to<T>((c.point - c.capture) / half), to<T>(c.direction),
                                                 to<T>(axis_scale), to<T>(lo), to<T>(hi), to<T>(clamp_lo),
                                                 to<T>(clamp_hi), T(direction_epsilon<T>())));
}

// The module's cubemap-shadow lookup for a case: a light `light_distance`
// largest half-extents along the case's ray from its point, the ray to it
// taken in probe space as the fragment stage does. Returns the lookup
// direction; *distance gets the travelled distance the softness multiplies.
template <typename T>
glm::dvec3 robust_shadow_direction(const Case& c, double light_distance, double* distance) {
    const glm::dvec3 half = 0.5 * (c.box_max - c.box_min);
    const double largest = std::max(half.x, std::max(half.y, half.z));
    const glm::dvec3 lo = (c.box_min - c.capture) / half, hi = (c.box_max - c.capture) / half;
    const glm::dvec3 axis_scale = largest / half;
    glm::dvec3 clamp_lo, clamp_hi;
    lc::detail::box_clamp_bounds(lo, hi, inside_margin<T>(), &clamp_lo, &clamp_hi);
    const glm::dvec3 light = c.point + glm::normalize(c.direction) * (light_distance * largest);
    T travelled(0);
    const glm::dvec3 direction = from(lc::detail::shadow_lookup_direction(
        to<T>((c.point - c.capture) / half), to<T>((light - c.capture) / half), to<T>(axis_scale), to<T>(lo),
        to<T>(hi), to<T>(clamp_lo), to<T>(clamp_hi), T(direction_epsilon<T>()), &travelled));
    *distance = double(travelled);
    return direction;
}

// The seed's way: world space throughout, slab planes by division.
template <typename T>
glm::dvec3 naive_direction(const Case& c) {
    const Vec3<T> p = to<T>(c.point), d = to<T>(c.direction);
    const Vec3<T> to_max = (to<T>(c.box_max) - p) / d;
    const Vec3<T> to_min = (to<T>(c.box_min) - p) / d;
    const Vec3<T> exits = glm::max(to_max, to_min);
    const T t = glm::min(glm::min(exits.x, exits.y), exits.z);
    return from(p + d * t - to<T>(c.capture));
}

}  // namespace lc_stability
