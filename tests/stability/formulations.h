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
#include "math/probe_space.h"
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

// A case's box in probe space, built by the module's own setup (the one
// lc_draw uses), with the inside margin of precision T.
template <typename T>
lc::detail::ProbeSpace probe_box(const Case& c) {
    return lc::detail::box_probe_space(c.capture, c.box_min, c.box_max, inside_margin<T>());
}

// The module's way. The vertex stage hands the fragment stage p and d,
// rounded to its precision.
template <typename T>
glm::dvec3 robust_direction(const Case& c) {
    const lc::detail::ProbeSpace b = probe_box<T>(c);
    return from(lc::detail::box_lookup_direction(to<T>(b.to_probe(c.point)), to<T>(c.direction), to<T>(b.axis_scale),
                                                 to<T>(b.box_min), to<T>(b.box_max), to<T>(b.clamp_min),
                                                 to<T>(b.clamp_max), T(direction_epsilon<T>())));
}

// The module's cubemap-shadow lookup for a case: a light `light_distance`
// largest half-extents along the case's ray from its point, the ray to it
// taken in probe space as the fragment stage does. Returns the lookup
// direction; *distance gets the travelled distance the softness multiplies.
template <typename T>
glm::dvec3 robust_shadow_direction(const Case& c, double light_distance, double* distance) {
    const lc::detail::ProbeSpace b = probe_box<T>(c);
    const glm::dvec3 light = c.point + glm::normalize(c.direction) * (light_distance * b.largest_half_extent);
    T travelled(0);
    const glm::dvec3 direction = from(lc::detail::shadow_lookup_direction(
        to<T>(b.to_probe(c.point)), to<T>(b.to_probe(light)), to<T>(b.axis_scale), to<T>(b.box_min), to<T>(b.box_max),
        to<T>(b.clamp_min), to<T>(b.clamp_max), T(direction_epsilon<T>()), &travelled));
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
