// The lookup direction of a case computed three ways, at any precision T
// (float for highp, lc::detail::Half for mediump, double):
// - robust: the module's lean formulation (module/src/math/local_correction.h)
//   on probe-space inputs, as the fragment stage receives them;
// - naive: the seed's world-space formulation, which relies on 1/0 = inf;
//   compiled only into tests and benchmarks, as the thing to beat.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>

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

// The inside margin each precision uses (see local_correction.h): mediump
// for Half, highp otherwise.
template <typename T>
constexpr bool is_mediump = std::is_same<T, lc::detail::Half>::value;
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

// The shaded point as the fragment stage receives it: brought into the box
// by the vertex stage (highp, float) and rounded to the fragment's precision.
template <typename T>
Vec3<T> shaded_point(const lc::detail::ProbeSpace& b, glm::dvec3 world_point) {
    const glm::vec3 p =
        lc::detail::clamp_into_box(glm::vec3(b.to_probe(world_point)), glm::vec3(b.clamp_min), glm::vec3(b.clamp_max));
    return to<T>(glm::dvec3(p));
}

// The module's way: the lean exit on what the fragment stage receives.
template <typename T>
glm::dvec3 robust_direction(const Case& c) {
    const lc::detail::ProbeSpace b = probe_box<T>(c);
    return from(lc::detail::box_lookup_direction(shaded_point<T>(b, c.point), to<T>(c.direction), to<T>(b.box_min),
                                                 to<T>(b.box_max)));
}

// The module's cubemap-shadow lookup for a case: a light `light_distance`
// largest half-extents along the case's ray from its point, the ray to it
// taken in probe space from the shaded point the vertex stage clamps in, as
// the fragment stage does (for a point outside the box, that ray is not
// the case's direction). Returns the lookup
// direction; *distance gets the travelled distance the softness multiplies.
template <typename T>
glm::dvec3 shadow_light(const Case& c, double light_distance) {
    const lc::detail::ProbeSpace b = probe_box<T>(c);
    return c.point + glm::normalize(c.direction) * (light_distance * b.largest_half_extent);
}
template <typename T>
glm::dvec3 robust_shadow_direction(const Case& c, double light_distance, double* distance) {
    const lc::detail::ProbeSpace b = probe_box<T>(c);
    const glm::dvec3 light = shadow_light<T>(c, light_distance);
    T travelled(0);
    const glm::dvec3 direction = from(lc::detail::shadow_lookup_direction(
        shaded_point<T>(b, c.point), to<T>(b.to_probe(light)), to<T>(b.box_min), to<T>(b.box_max), &travelled));
    *distance = double(travelled);
    return direction;
}

// The oriented box, the module's way: the shaded point and the ray both in
// the box's probe space. The draw folds the rotation into the vertex stage's
// transforms (highp), so the fragment receives the point and the ray in box
// orientation, rounded to its precision, runs the box's lean exit, and turns
// the lookup back with the block's rotation (floats, then its precision).
template <typename T>
lc::detail::ProbeSpace probe_obb(const Case& c) {
    return obb_space(c, inside_margin<T>());
}
template <typename T>
lc::detail::Rotation<T> to_world(const lc::detail::ProbeSpace& s) {
    auto column = [&](int i) { return to<T>(glm::dvec3(glm::vec3(s.probe_to_world[i]))); };
    return {column(0), column(1), column(2)};
}
template <typename T>
glm::dvec3 robust_obb_direction(const Case& c) {
    const lc::detail::ProbeSpace s = probe_obb<T>(c);
    const Vec3<T> ray = to<T>(glm::dvec3(glm::vec3(s.to_probe_direction(c.direction))));
    return from(lc::detail::obb_lookup_direction(shaded_point<T>(s, c.point), ray, to<T>(s.box_min), to<T>(s.box_max),
                                                 to_world<T>(s)));
}

// The classic OBB bug: the shaded point taken into the box's frame, the ray
// left in world orientation (everything else as robust_obb_direction).
// Right only when the box is not turned.
template <typename T>
glm::dvec3 classic_bug_obb_direction(const Case& c) {
    const lc::detail::ProbeSpace s = probe_obb<T>(c);
    return from(lc::detail::obb_lookup_direction(shaded_point<T>(s, c.point), to<T>(c.direction), to<T>(s.box_min),
                                                 to<T>(s.box_max), to_world<T>(s)));
}

// The sphere, the module's way: the point clamped into the sphere by the
// vertex stage (highp), then the lean exit on what the fragment receives.
template <typename T>
lc::detail::ProbeSpace probe_sphere(const Case& c) {
    return sphere_space(c, inside_margin<T>());
}
template <typename T>
Vec3<T> sphere_shaded_point(const lc::detail::ProbeSpace& s, glm::dvec3 world_point) {
    const glm::vec3 p = lc::detail::clamp_into_sphere(glm::vec3(s.to_probe(world_point)), glm::vec3(s.sphere_center),
                                                      float(s.sphere_clamp_radius));
    return to<T>(glm::dvec3(p));
}
template <typename T>
glm::dvec3 robust_sphere_direction(const Case& c) {
    const lc::detail::ProbeSpace s = probe_sphere<T>(c);
    return from(lc::detail::sphere_lookup_direction(sphere_shaded_point<T>(s, c.point), to<T>(c.direction),
                                                    to<T>(s.sphere_center)));
}

// The textbook sphere: world space throughout, no clamp,
// t = (-b + sqrt(b^2 - A (|q|^2 - r^2))) / A with q = p - centre.
template <typename T>
glm::dvec3 naive_sphere_direction(const Case& c) {
    const Vec3<T> p = to<T>(c.point), d = to<T>(c.direction);
    const Vec3<T> q = p - to<T>(c.sphere_center);
    const T r = T(c.sphere_radius);
    using std::sqrt;
    const T b = glm::dot(d, q), a = glm::dot(d, d);
    const T t = (sqrt(b * b - a * (glm::dot(q, q) - r * r)) - b) / a;
    return from(p + d * t - to<T>(c.capture));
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

// The errors of `formulation` at precision T over the cases `in` selects,
// in texels against `exact` at T's inside margin: what the shape tests
// (obb_stability_test, sphere_stability_test) tally and print.
struct MatrixTally {
    size_t cases = 0, non_finite = 0, over_a_texel = 0;
    double worst = 0;                  // texels, over finite results
    const Case* worst_case = nullptr;  // where `worst` is
};
template <typename T>
MatrixTally tally_matrix(const std::vector<Case>& matrix, glm::dvec3 (*formulation)(const Case&),
                         glm::dvec3 (*exact)(const Case&, double), const std::function<bool(const Case&)>& in) {
    MatrixTally t;
    for (const Case& c : matrix) {
        if (!in(c)) continue;
        ++t.cases;
        const double e = angle_in_texels(formulation(c), exact(c, inside_margin<T>()));
        if (!std::isfinite(e)) {
            ++t.non_finite;
            continue;
        }
        t.over_a_texel += e > 1.0;
        if (e > t.worst) {
            t.worst = e;
            t.worst_case = &c;
        }
    }
    return t;
}

}  // namespace lc_stability
