// The C++ mirror of shaders_gles/lc_local_correction.glsl: the same functions,
// line for line, on any scalar type (float for the GPU's highp, double for
// the exact reference, lc::detail::Half for mediump). The tests hold the
// shaders to this, and the stability tests run it at the extremes.
//
// "Probe space" is world space translated so the capture point C is the
// origin and divided by the box's largest half-extent: the box then spans 2
// along its longest axis and lies within [-2, 2]^3, so every value here is of
// order 1 whatever the box's size or distance from the world origin. The
// scale is the same on every axis: a world direction is a probe-space
// direction unchanged, and a probe-space point is the world direction C->P.
// For the oriented box (LC_PROXY_OBB) probe space is also turned into the
// box's frame: directions are then rotated, once, on the way in and out.
// For the sphere (LC_PROXY_SPHERE) the scale is the radius instead: the
// sphere is the unit sphere about a centre within 1 of the origin.
//
// The lean exit: the shaded point is clamped into the box once per vertex
// (the box is convex, so interpolated points stay inside); per fragment the
// plane ahead on each axis is picked by the ray's sign, the nearest is found
// by comparing products instead of dividing, and the lookup is the exit
// times a positive factor, which a cubemap ignores. No division, no epsilon.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace lc::detail {

// How far inside the box a shaded point is clamped, in probe units, at most;
// each axis uses no more than a quarter of its extent (see box_clamp_bounds).
// The margin keeps the distance to every plane ahead positive, so an axis
// the ray is parallel to never wins the comparison in box_exit. It must
// survive rounding to the fragment precision, or a point clamped "inside"
// lands back on the face: fp16 spaces values near 2 by 2^-9, so mediump
// needs 2^-8.
constexpr float kInsideMargin = 1e-4f;
constexpr float kInsideMarginMediump = 1.0f / 256.0f;

template <typename T>
using Vec3 = glm::vec<3, T, glm::defaultp>;

// The vertex stage's clamp: the shaded point brought a hair inside the box.
template <typename T>
Vec3<T> clamp_into_box(Vec3<T> p, Vec3<T> clamp_min, Vec3<T> clamp_max) {
    return glm::clamp(p, clamp_min, clamp_max);
}

// Where a ray p + t d (t >= 0) leaves a proxy, as t = ahead / speed, both
// >= 0 (speed > 0 for a moving ray). For the box: the distance to the plane
// ahead on the exit axis and the ray's speed along it; p must be within the
// clamp bounds; d need not be unit length.
template <typename T>
struct Exit {
    T ahead, speed;
};

template <typename T>
Exit<T> box_exit(Vec3<T> p, Vec3<T> d, Vec3<T> box_min, Vec3<T> box_max) {
    using std::abs;  // and lc::detail::abs(Half), found by argument
    Exit<T> axis[3];
    for (int i = 0; i < 3; ++i) axis[i] = {abs((d[i] >= T(0) ? box_max[i] : box_min[i]) - p[i]), abs(d[i])};
    // The smallest ahead / speed, compared as a_i s_k < a_k s_i (all >= 0):
    // an axis with zero speed never wins against one that moves.
    Exit<T> nearest = axis[0];
    for (int i = 1; i < 3; ++i)
        if (axis[i].ahead * nearest.speed < nearest.ahead * axis[i].speed) nearest = axis[i];
    return nearest;
}

// What the lookups make of any shape's exit. The corrected lookup direction
// for a ray (world orientation) leaving the probe-space point p: the exit
// p + d a / s, times s, no division.
template <typename T>
Vec3<T> exit_lookup(Vec3<T> p, Vec3<T> ray, Exit<T> exit) {
    return p * exit.speed + ray * exit.ahead;
}
// The exit point q itself (the direction C->q) and, in *distance, |p - q| in
// probe units. Its one division is by the speed, which is not zero.
template <typename T>
Vec3<T> exit_point(Vec3<T> p, Vec3<T> d, Exit<T> exit, T* distance) {
    const Vec3<T> travelled = d * (exit.ahead / exit.speed);
    using std::sqrt;  // and lc::detail::sqrt(Half), found by argument
    *distance = sqrt(glm::dot(travelled, travelled));
    return p + travelled;
}

template <typename T>
Vec3<T> box_lookup_direction(Vec3<T> p, Vec3<T> ray, Vec3<T> box_min, Vec3<T> box_max) {
    return exit_lookup(p, ray, box_exit(p, ray, box_min, box_max));
}

// The oriented box (LC_PROXY_OBB): in its probe space it is an axis-aligned
// box, so the lookup is the box's, of a ray given in probe (box) orientation
// -- the point and the ray both taken into the box's frame, which is what the
// classic OBB bug forgets for the ray -- turned back into world orientation
// by the rotation `to_world` (GLSL's mat3 probe_to_world).
template <typename T>
struct Rotation {
    Vec3<T> x, y, z;  // the columns: the probe axes in world axes
};
template <typename T>
Vec3<T> rotate_to_world(const Rotation<T>& to_world, Vec3<T> v) {
    return to_world.x * v.x + to_world.y * v.y + to_world.z * v.z;
}
template <typename T>
Vec3<T> obb_lookup_direction(Vec3<T> p, Vec3<T> ray, Vec3<T> box_min, Vec3<T> box_max, const Rotation<T>& to_world) {
    return rotate_to_world(to_world, box_lookup_direction(p, ray, box_min, box_max));
}

// The sphere (LC_PROXY_SPHERE), radius 1 about `center` in probe space. The
// vertex stage's clamp: a point farther than `clamp_radius` (1 less the
// inside margin) from the centre is brought onto that radius, toward the
// centre. Its division is per vertex only, and by a root of q2 >
// clamp_radius^2, never zero; the sphere is convex, so interpolated points
// stay inside.
template <typename T>
Vec3<T> clamp_into_sphere(Vec3<T> p, Vec3<T> center, T clamp_radius) {
    const Vec3<T> q = p - center;
    const T q2 = glm::dot(q, q);
    using std::sqrt;  // and lc::detail::sqrt(Half), found by argument
    return q2 <= clamp_radius * clamp_radius ? p : center + q * (clamp_radius / sqrt(q2));
}

// The corrected lookup for a ray leaving the probe-space point p (inside the
// sphere): the exit p + t d times a positive factor, with no division and no
// epsilon. With q = p - c, b = d.q, e = 1 - |q|^2 (>= 0 inside), A = |d|^2
// and D = b^2 + A e, the exit is at t = (-b + sqrt D) / A = e / (b + sqrt D).
// Each form cancels for one sign of b, so the sign picks the other:
//   b <= 0:  A (p + t d) = A p + (sqrt D - b) d     (a sum of non-negatives)
//   b > 0:   (b + sqrt D)(p + t d) = (b + sqrt D) p + e d
// Both factors are positive for a ray of any non-zero length. e is kept
// from going below zero, so a point that rounding puts on or past the
// surface still gives a real root (D >= b^2): the clamp's margin keeps e
// positive over the whole extreme matrix, but without the max a tangent ray
// from such a point would take the root of a negative number (NaN); the
// stability test SphereStability.PointRoundedPastTheSurfaceStaysFinite
// holds that case.
// As an Exit: ahead sqrt D - b over speed A, or e over b + sqrt D.
template <typename T>
Exit<T> sphere_exit(Vec3<T> p, Vec3<T> ray, Vec3<T> center) {
    using std::max;
    using std::sqrt;  // and lc::detail::sqrt(Half), found by argument
    const Vec3<T> q = p - center;
    const T b = glm::dot(ray, q);
    const T e = max(T(1) - glm::dot(q, q), T(0));
    const T a = glm::dot(ray, ray);
    const T root = sqrt(b * b + a * e);
    return b <= T(0) ? Exit<T>{root - b, a} : Exit<T>{e, b + root};
}
template <typename T>
Vec3<T> sphere_lookup_direction(Vec3<T> p, Vec3<T> ray, Vec3<T> center) {
    return exit_lookup(p, ray, sphere_exit(p, ray, center));
}

// The exact point q where the ray p + t d (d not zero) leaves the box:
// returns q (the direction C->q) and, in *distance, |p - q| in units of the
// box's largest half-extent. Its one division is by the exit axis's speed,
// which is not zero: a moving axis beats a still one.
template <typename T>
Vec3<T> box_exit_point(Vec3<T> p, Vec3<T> d, Vec3<T> box_min, Vec3<T> box_max, T* distance) {
    return exit_point(p, d, box_exit(p, d, box_min, box_max), distance);
}

// The cubemap-shadow lookup for probe-space point p and a light (probe
// space): the ray p -> light leaves the box at q; returns q and |p - q|, as
// box_exit_point (the light is away from p, so the ray moves).
template <typename T>
Vec3<T> shadow_lookup_direction(Vec3<T> p, Vec3<T> light, Vec3<T> box_min, Vec3<T> box_max, T* distance) {
    return box_exit_point(p, light - p, box_min, box_max, distance);
}

// Distance-based roughness (LC_GLOSSY_DISTANCE): a lobe of angle a seen from
// the shaded point P covers, where it meets the proxy at Q, a patch that the
// capture point C sees under a |P - Q| / |Q - C|. So the LOD is the draw's
// base LOD (unclamped: the lobe's filtered level, glossy_lobe.h) plus log2
// of that ratio, clamped to the chain. As in Frostbite's form the ratio is
// capped at 1 (the lobe only narrows, never widens past the plain level):
// measured on the glossy floor (tests/gl/glossy_test.cpp), the uncapped
// ratio loses to the plain level at roughness 0.5 (mean 10.6 vs 8.8), where
// a wide lobe's patch is no longer a scaled copy of the capture point's.
// `hit` is C->Q and `distance` |P - Q|, as a shape's hit function returns
// them (box_exit_point for the box). The ratio is floored at 1e-6 (P on the
// proxy: the sharpest level).
template <typename T>
T distance_lod(T base_lod, Vec3<T> hit, T distance, T max_lod) {
    using std::log2;
    using std::sqrt;
    const T ratio = distance / sqrt(glm::dot(hit, hit));
    return glm::clamp(base_lod + log2(glm::clamp(ratio, T(1e-6), T(1))), T(0), max_lod);
}

// The box shrunk by `inside_margin` (or a quarter of each extent, whichever
// is less), so a clamped point is strictly inside and min <= max always holds.
template <typename T>
void box_clamp_bounds(Vec3<T> box_min, Vec3<T> box_max, T inside_margin, Vec3<T>* clamp_min, Vec3<T>* clamp_max) {
    const Vec3<T> margin = glm::min(Vec3<T>(inside_margin), (box_max - box_min) * T(0.25));
    *clamp_min = box_min + margin;
    *clamp_max = box_max - margin;
}

// The reflection of d about a normal n of any length, without normalizing
// either: |n|^2 d - 2 (n.d) n is |n|^2 times reflect(d, n / |n|), and the
// lookups it feeds ignore a positive factor.
template <typename T>
Vec3<T> reflect_unnormalized(Vec3<T> d, Vec3<T> n) {
    return glm::dot(n, n) * d - T(2) * glm::dot(n, d) * n;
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

// KHR_materials_dispersion's spread: the blue channel's index less the
// green's, (ior - 1) * 0.025 * dispersion (dispersion = 20 / Abbe number).
inline float dispersion_half_spread(float ior, float dispersion) { return (ior - 1.0f) * 0.025f * dispersion; }

// The red, green and blue channels' indices around `ior` for a half spread
// h: ior - h, ior, ior + h, the red one kept at least 1 where ior is (as
// the extension clamps it). lc_dispersion_iors in lc_local_correction.glsl.
template <typename T>
Vec3<T> dispersion_iors(T ior, T half_spread) {
    T red = ior - half_spread;
    if (ior >= T(1) && red < T(1)) red = T(1);
    return Vec3<T>(red, ior, ior + half_spread);
}

// Two interfaces through the solid LC_SOLID_SPHERE takes the object to be
// at a shaded point p: a sphere of diameter `thickness` touching the
// surface there, its centre p - n thickness / 2 (n the unit outward normal,
// toward the viewer). `t` is the unit ray refracted in. The ray crosses the
// sphere in a chord of thickness * cos(angle between t and -n) and leaves
// at *exit, refracting out with eta = ior. A sphere gives back at its exit
// the angle it took at its entry, so that refraction never reflects
// totally in exact arithmetic; where rounding says it would (grazing), the
// ray goes on as it was. Returns the ray that leaves (unit up to rounding).
// lc_sphere_solid_exit in lc_local_correction.glsl.
template <typename T>
Vec3<T> sphere_solid_exit(Vec3<T> p, Vec3<T> t, Vec3<T> n, T thickness, T ior, Vec3<T>* exit) {
    const T chord = thickness * glm::max(-glm::dot(t, n), T(0));
    *exit = p + chord * t;
    // (exit - centre) / radius, with the centre's p cancelled first.
    const Vec3<T> outward = (chord * t) * (T(2) / thickness) + n;
    Vec3<T> leaving;
    return refract_direction(t, -outward, ior, &leaving) ? leaving : t;
}

// LC_SOLID_SLAB: the far side parallel to the surface, `thickness` behind
// it: the ray reaches it after thickness / cos(angle between t and -n) and
// leaves along the view ray d it entered by. The cosine is kept from 0
// (1e-3: an index below 1, the inside the less dense side, can bend t to
// graze the surface), so the exit stays finite. lc_slab_solid_exit in GLSL.
template <typename T>
Vec3<T> slab_solid_exit(Vec3<T> p, Vec3<T> t, Vec3<T> n, Vec3<T> d, T thickness, Vec3<T>* exit) {
    *exit = p + (thickness / glm::max(-glm::dot(t, n), T(1e-3))) * t;
    return d;
}

}  // namespace lc::detail
