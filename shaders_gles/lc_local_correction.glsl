// Local correction against an axis-aligned box, in probe space (capture
// point at the origin, scaled per axis so the box spans 2 on each, within
// [-2, 2]^3). Mirrored line for line by module/src/math/local_correction.h;
// change both together.

// Smallest magnitude of a direction component before its reciprocal is
// taken; see kDirectionEpsilon (highp) and kDirectionEpsilonMediump, which
// a mediump build defines instead, since 1 / 1e-6 overflows fp16.
#ifndef LC_DIRECTION_EPSILON
#define LC_DIRECTION_EPSILON 1e-6
#endif

// lc_rounded(x) is x, except in the stability tests' fp16 emulation
// (LC_EMULATE_FP16), where it rounds to half precision: desktop drivers run
// mediump as highp, so rounding every intermediate by hand is the only way
// to see what a mobile GPU's fp16 would compute. Selections (min, max,
// clamp) need no rounding; every arithmetic result does.
#ifdef LC_EMULATE_FP16
vec3 lc_rounded(vec3 v) {
    return vec3(unpackHalf2x16(packHalf2x16(v.xy)), unpackHalf2x16(packHalf2x16(vec2(v.z, 0.0))).x);
}
float lc_rounded(float v) { return unpackHalf2x16(packHalf2x16(vec2(v, 0.0))).x; }
#else
vec3 lc_rounded(vec3 v) { return v; }
float lc_rounded(float v) { return v; }
#endif

// Each component at least LC_DIRECTION_EPSILON away from zero, sign kept;
// +0 and -0 count as positive. No division below can give an infinity.
vec3 lc_keep_away_from_zero(vec3 d) {
    return vec3(d.x >= 0.0 ? max(d.x, LC_DIRECTION_EPSILON) : min(d.x, -LC_DIRECTION_EPSILON),
                d.y >= 0.0 ? max(d.y, LC_DIRECTION_EPSILON) : min(d.y, -LC_DIRECTION_EPSILON),
                d.z >= 0.0 ? max(d.z, LC_DIRECTION_EPSILON) : min(d.z, -LC_DIRECTION_EPSILON));
}

// Where the ray p + t d leaves the box, after clamping p a hair inside it.
// In probe space this is the corrected lookup direction C->P.
vec3 lc_box_exit_point(vec3 p, vec3 d, vec3 box_min, vec3 box_max, vec3 clamp_min, vec3 clamp_max) {
    p = clamp(p, clamp_min, clamp_max);
    vec3 safe = lc_keep_away_from_zero(d);
    vec3 inverse = lc_rounded(1.0 / safe);
    vec3 to_max = lc_rounded(lc_rounded(box_max - p) * inverse);
    vec3 to_min = lc_rounded(lc_rounded(box_min - p) * inverse);
    vec3 exits = max(to_max, to_min);  // per axis, the plane ahead of the ray
    float t = min(min(exits.x, exits.y), exits.z);
    return lc_rounded(p + lc_rounded(safe * t));
}

// The corrected lookup direction for a ray (world orientation) leaving the
// probe-space point p. Probe space is scaled per axis so the box spans 2 on
// each: the ray is taken there by axis_scale and the exit brought back.
vec3 lc_box_lookup_direction(vec3 p, vec3 ray, vec3 axis_scale, vec3 box_min, vec3 box_max, vec3 clamp_min,
                             vec3 clamp_max) {
    vec3 probe_ray = lc_rounded(ray * axis_scale);
    return lc_rounded(lc_box_exit_point(p, probe_ray, box_min, box_max, clamp_min, clamp_max) / axis_scale);
}

// The cubemap-shadow lookup for probe-space point p and light: the ray
// p -> light leaves the box at q; returns the direction C->q (world axes,
// for the cubemap) and, in `distance`, |p - q| in units of the box's largest
// half-extent (what the softness factor multiplies).
vec3 lc_shadow_lookup_direction(vec3 p, vec3 light, vec3 axis_scale, vec3 box_min, vec3 box_max, vec3 clamp_min,
                                vec3 clamp_max, out float distance) {
    vec3 q = lc_box_exit_point(p, lc_rounded(light - p), box_min, box_max, clamp_min, clamp_max);
    distance = lc_rounded(length(lc_rounded(lc_rounded(q - p) / axis_scale)));
    return lc_rounded(q / axis_scale);
}

// refract() that says whether it refracted, instead of returning zero on
// total internal reflection.
bool lc_refract(vec3 d, vec3 n, float eta, out vec3 refracted) {
    float cos_i = dot(n, d);
    float k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    refracted = vec3(0.0);
    if (k < 0.0) return false;
    refracted = eta * d - (eta * cos_i + sqrt(k)) * n;
    return true;
}

// Schlick's Fresnel reflectance.
float lc_schlick_fresnel(float cos_theta, float ior) {
    float r = (ior - 1.0) / (ior + 1.0);
    float f0 = r * r;
    float m = 1.0 - clamp(cos_theta, 0.0, 1.0);
    return f0 + (1.0 - f0) * m * m * m * m * m;
}
