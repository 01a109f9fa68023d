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

// A case's box in probe space, built in double as the CPU does (draw.cpp),
// with the inside margin of precision T.
struct ProbeBox {
    glm::dvec3 half, lo, hi, axis_scale, clamp_lo, clamp_hi;
    double largest_half;
    glm::dvec3 to_probe(glm::dvec3 world, glm::dvec3 capture) const { return (world - capture) / half; }
};

template <typename T>
ProbeBox probe_box(const Case& c) {
    ProbeBox b;
    b.half = 0.5 * (c.box_max - c.box_min);
    b.largest_half = std::max(b.half.x, std::max(b.half.y, b.half.z));
    b.lo = b.to_probe(c.box_min, c.capture);
    b.hi = b.to_probe(c.box_max, c.capture);
    b.axis_scale = b.largest_half / b.half;
    lc::detail::box_clamp_bounds(b.lo, b.hi, inside_margin<T>(), &b.clamp_lo, &b.clamp_hi);
    return b;
}

// The module's way. The vertex stage hands the fragment stage p and d,
// rounded to its precision.
template <typename T>
glm::dvec3 robust_direction(const Case& c) {
    const ProbeBox b = probe_box<T>(c);
    return from(lc::detail::box_lookup_direction(to<T>(b.to_probe(c.point, c.capture)), to<T>(c.direction),
                                                 to<T>(b.axis_scale), to<T>(b.lo), to<T>(b.hi), to<T>(b.clamp_lo),
                                                 to<T>(b.clamp_hi), T(direction_epsilon<T>())));
}

// The module's cubemap-shadow lookup for a case: a light `light_distance`
// largest half-extents along the case's ray from its point, the ray to it
// taken in probe space as the fragment stage does. Returns the lookup
// direction; *distance gets the travelled distance the softness multiplies.
template <typename T>
glm::dvec3 robust_shadow_direction(const Case& c, double light_distance, double* distance) {
    const ProbeBox b = probe_box<T>(c);
    const glm::dvec3 light = c.point + glm::normalize(c.direction) * (light_distance * b.largest_half);
    T travelled(0);
    const glm::dvec3 direction = from(lc::detail::shadow_lookup_direction(
        to<T>(b.to_probe(c.point, c.capture)), to<T>(b.to_probe(light, c.capture)), to<T>(b.axis_scale),
        to<T>(b.lo), to<T>(b.hi), to<T>(b.clamp_lo), to<T>(b.clamp_hi), T(direction_epsilon<T>()), &travelled));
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
