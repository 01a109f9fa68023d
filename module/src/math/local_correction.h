// The C++ mirror of shaders_gles/lc_local_correction.glsl: the same functions,
// line for line, on any scalar type (float for the GPU's highp, double for
// the exact reference, _Float16 for mediump). The tests hold the shaders to
// this, and the stability tests run it at the extremes.
//
// "Probe space" is world space translated so the capture point C is the
// origin and scaled, per axis, by 1 / (the box's half-extent on that axis):
// the box then spans exactly 2 on every axis, within [-2, 2]^3, and every
// value here is of order 1 whatever the box's size, aspect ratio or
// distance from the world origin. A ray direction r (world orientation)
// becomes r * axis_scale there, with axis_scale = largest half-extent /
// half-extent (each >= 1), and a probe-space point turns back into a world
// direction by / axis_scale; both hold up to a uniform factor, which a
// cubemap lookup ignores.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace lc::detail {

// Smallest magnitude a direction component may have before its reciprocal
// is taken (highp). With probe-space boxes no larger than 4 across, the ray
// parameters stay below 4e6: far inside fp32 range, never infinite.
constexpr float kDirectionEpsilon = 1e-6f;

// The same for mediump (fp16, largest finite 65504): 2^-12 keeps every ray
// parameter below 4 * 4096 = 16384, and its reciprocal exact.
constexpr float kDirectionEpsilonMediump = 1.0f / 4096.0f;

// How far inside the box a shaded point is clamped, in probe units, at most;
// each axis uses no more than a quarter of its extent (see box_clamp_bounds).
// The margin must survive rounding to the fragment precision, or a point
// clamped "inside" lands back on the face and a +0 component exits there at
// once: fp16 spaces values near 2 by 2^-9, so mediump needs 2^-8.
constexpr float kInsideMargin = 1e-4f;
constexpr float kInsideMarginMediump = 1.0f / 256.0f;

template <typename T>
using Vec3 = glm::vec<3, T, glm::defaultp>;

// Each component's magnitude raised to at least `epsilon`, sign kept; +0
// (and -0) count as positive, so a zero component never selects a face.
template <typename T>
Vec3<T> keep_away_from_zero(Vec3<T> d, T epsilon) {
    for (int i = 0; i < 3; ++i) d[i] = d[i] >= T(0) ? glm::max(d[i], epsilon) : glm::min(d[i], -epsilon);
    return d;
}

// The point where the ray p + t d (t >= 0) leaves the box [box_min, box_max],
// with p first clamped into [clamp_min, clamp_max] (the box shrunk by the
// margin). In probe space that point is also the corrected lookup direction
// C->P, since C is the origin. d need not be unit length.
template <typename T>
Vec3<T> box_exit_point(Vec3<T> p, Vec3<T> d, Vec3<T> box_min, Vec3<T> box_max, Vec3<T> clamp_min, Vec3<T> clamp_max,
                       T epsilon) {
    p = glm::clamp(p, clamp_min, clamp_max);
    const Vec3<T> safe = keep_away_from_zero(d, epsilon);
    const Vec3<T> inverse = T(1) / safe;
    const Vec3<T> to_max = (box_max - p) * inverse;
    const Vec3<T> to_min = (box_min - p) * inverse;
    const Vec3<T> exits = glm::max(to_max, to_min);  // per axis, the plane ahead of the ray
    const T t = glm::min(glm::min(exits.x, exits.y), exits.z);
    return p + safe * t;
}

// The corrected lookup direction (world orientation, not unit length) for
// a ray r leaving probe-space point p: the exit point, back in world axes.
template <typename T>
Vec3<T> box_lookup_direction(Vec3<T> p, Vec3<T> ray, Vec3<T> axis_scale, Vec3<T> box_min, Vec3<T> box_max,
                             Vec3<T> clamp_min, Vec3<T> clamp_max, T epsilon) {
    return box_exit_point(p, ray * axis_scale, box_min, box_max, clamp_min, clamp_max, epsilon) / axis_scale;
}

// The cubemap-shadow lookup for probe-space point p and a light (probe
// space): the ray p -> light leaves the box at q; returns the direction
// C->q in world axes and, in *distance, |p - q| in units of the box's
// largest half-extent.
template <typename T>
Vec3<T> shadow_lookup_direction(Vec3<T> p, Vec3<T> light, Vec3<T> axis_scale, Vec3<T> box_min, Vec3<T> box_max,
                                Vec3<T> clamp_min, Vec3<T> clamp_max, T epsilon, T* distance) {
    const Vec3<T> q = box_exit_point(p, light - p, box_min, box_max, clamp_min, clamp_max, epsilon);
    const Vec3<T> travelled = (q - p) / axis_scale;
    using std::sqrt;  // and lc::detail::sqrt(Half), found by argument
    *distance = sqrt(glm::dot(travelled, travelled));
    return q / axis_scale;
}

// The box shrunk by `inside_margin` (or a quarter of each extent, whichever
// is less), so a clamped point is strictly inside and min <= max always holds.
template <typename T>
void box_clamp_bounds(Vec3<T> box_min, Vec3<T> box_max, T inside_margin, Vec3<T>* clamp_min, Vec3<T>* clamp_max) {
    const Vec3<T> margin = glm::min(Vec3<T>(inside_margin), (box_max - box_min) * T(0.25));
    *clamp_min = box_min + margin;
    *clamp_max = box_max - margin;
}

// GLSL's refract(), returning false on total internal reflection instead of
// the zero vector (so no caller has to compare floats with zero).
template <typename T>
bool refract_direction(Vec3<T> d, Vec3<T> n, T eta, Vec3<T>* out) {
    const T cos_i = glm::dot(n, d);
    const T k = T(1) - eta * eta * (T(1) - cos_i * cos_i);
    if (k < T(0)) return false;
    using std::sqrt;  // and lc::detail::sqrt(Half), found by argument
    *out = eta * d - (eta * cos_i + sqrt(k)) * n;
    return true;
}

// Schlick's Fresnel reflectance for the cosine between the view ray and the normal.
template <typename T>
T schlick_fresnel(T cos_theta, T ior) {
    const T r = (ior - T(1)) / (ior + T(1));
    const T f0 = r * r;
    const T m = T(1) - glm::clamp(cos_theta, T(0), T(1));
    return f0 + (T(1) - f0) * m * m * m * m * m;
}

}  // namespace lc::detail
