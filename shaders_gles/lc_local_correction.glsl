// Local correction against an axis-aligned box, in probe space (capture
// point at the origin, divided by the box's largest half-extent, so the box
// lies within [-2, 2]^3 and directions are world directions), and against a
// sphere (divided by its radius: the unit sphere about a centre within 1 of
// the origin). Mirrored line
// for line by module/src/math/local_correction.h, which says why this form
// (the lean exit) needs no division and no epsilon; change both together.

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
// dot() with every product and sum rounded, in GLM's order ((x + y) + z).
float lc_dot(vec3 a, vec3 b) {
    return lc_rounded(lc_rounded(lc_rounded(a.x * b.x) + lc_rounded(a.y * b.y)) + lc_rounded(a.z * b.z));
}
#else
vec3 lc_rounded(vec3 v) { return v; }
float lc_rounded(float v) { return v; }
float lc_dot(vec3 a, vec3 b) { return dot(a, b); }
#endif

// A host's mediump build (LC_MEDIUMP, defined before the library) takes the
// constants the stability tests' fp16 emulation found. The shaded point is
// clamped inside by kInsideMarginMediump (module/src/math/local_correction.h:
// fp16 spaces values near 2 by 2^-9, so the highp margin the shader params'
// clamp bounds hold rounds back onto the faces in a mediump varying), and a
// guard against zero is fp16's smallest normal, not a value a GPU may flush
// to zero. The module's own stages are highp and define neither.
#ifdef LC_MEDIUMP
const float lc_mediump_inside_margin = 1.0 / 256.0;  // kInsideMarginMediump
const float lc_tiny = 6.103515625e-5;                // 2^-14
#else
const float lc_tiny = 1e-6;
#endif

// The vertex stage's clamp: the shaded point brought a hair inside the box.
// Once per vertex is enough: the box is convex, so every point interpolated
// between clamped vertices is inside too.
vec3 lc_clamp_into_box(vec3 p, vec3 clamp_min, vec3 clamp_max) {
    return clamp(p, clamp_min, clamp_max);
}

// Where the ray p + t d leaves the box, as t = exit.x / exit.y: the distance
// to the plane ahead on the exit axis and the ray's speed along it. The
// nearest plane is found by comparing products, a_i s_k < a_k s_i, not by
// dividing; a still axis (s = 0) never beats a moving one, since p is inside.
vec2 lc_box_exit(vec3 p, vec3 d, vec3 box_min, vec3 box_max) {
    vec3 ahead = abs(lc_rounded(mix(box_min, box_max, greaterThanEqual(d, vec3(0.0))) - p));
    vec3 speed = abs(d);
    vec2 nearest = vec2(ahead.x, speed.x);
    if (lc_rounded(ahead.y * nearest.y) < lc_rounded(nearest.x * speed.y)) nearest = vec2(ahead.y, speed.y);
    if (lc_rounded(ahead.z * nearest.y) < lc_rounded(nearest.x * speed.z)) nearest = vec2(ahead.z, speed.z);
    return nearest;
}

// Every shape's exit is a vec2 (a, s), t = a / s with s > 0, and these two
// turn it into what the lookups need. The lookup direction for a ray (world
// orientation) leaving the probe-space point p: the exit p + ray a / s,
// times s (a cubemap lookup ignores the positive factor), no division.
vec3 lc_exit_lookup(vec3 p, vec3 ray, vec2 exit) {
    return lc_rounded(lc_rounded(p * exit.y) + lc_rounded(ray * exit.x));
}
// The exit point q itself (the direction C->q) and, in `distance`, |p - q|
// in probe units: one division, by the speed, which is not zero.
vec3 lc_exit_point(vec3 p, vec3 d, vec2 exit, out float distance) {
    vec3 travelled = lc_rounded(d * lc_rounded(exit.x / exit.y));
    distance = lc_rounded(length(travelled));
    return lc_rounded(p + travelled);
}

vec3 lc_box_lookup_direction(vec3 p, vec3 ray, vec3 box_min, vec3 box_max) {
    return lc_exit_lookup(p, ray, lc_box_exit(p, ray, box_min, box_max));
}

// The sphere, radius 1 about `center` in probe space. The vertex stage's
// clamp: a point farther than clamp_radius (1 less the inside margin) from
// the centre is brought onto that radius. A division per vertex only; the
// sphere is convex, so interpolated points stay inside.
vec3 lc_clamp_into_sphere(vec3 p, vec3 center, float clamp_radius) {
    vec3 q = p - center;
    float q2 = dot(q, q);
    return q2 <= clamp_radius * clamp_radius ? p : center + q * (clamp_radius / sqrt(q2));
}

// The ray's exit from the sphere times a positive factor, no division, no
// epsilon. q = p - c, b = d.q, e = 1 - |q|^2, A = |d|^2, D = b^2 + A e: the
// exit t = (-b + sqrt D) / A = e / (b + sqrt D), so
//   b <= 0:  A (p + t d) = A p + (sqrt D - b) d
//   b > 0:   (b + sqrt D)(p + t d) = (b + sqrt D) p + e d
// each free of cancellation on its side. e >= 0 (max) keeps the root real
// for a point that rounding puts on or past the surface (see the C++ mirror).
// As an exit (a, s): (sqrt D - b, A) or (e, b + sqrt D), s > 0 either way.
vec2 lc_sphere_exit(vec3 p, vec3 ray, vec3 center) {
    vec3 q = lc_rounded(p - center);
    float b = lc_dot(ray, q);
    float e = max(lc_rounded(1.0 - lc_dot(q, q)), 0.0);
    float a = lc_dot(ray, ray);
    float root = lc_rounded(sqrt(lc_rounded(lc_rounded(b * b) + lc_rounded(a * e))));
    return b <= 0.0 ? vec2(lc_rounded(root - b), a) : vec2(e, lc_rounded(b + root));
}
vec3 lc_sphere_lookup_direction(vec3 p, vec3 ray, vec3 center) {
    return lc_exit_lookup(p, ray, lc_sphere_exit(p, ray, center));
}

// The exact point q where the ray p + t d (d not zero) leaves the box:
// returns q (the direction C->q) and, in `distance`, |p - q| in units of the
// box's largest half-extent. One division, by a speed that is not zero (a
// moving axis beats a still one). The lookups that need the hit itself, not
// just its direction, use this: cubemap shadows and distance-based roughness.
vec3 lc_box_exit_point(vec3 p, vec3 d, vec3 box_min, vec3 box_max, out float distance) {
    return lc_exit_point(p, d, lc_box_exit(p, d, box_min, box_max), distance);
}

// The cubemap-shadow lookup for probe-space point p and light: the ray
// p -> light leaves the box at q; returns q and |p - q| (what the softness
// factor multiplies), as lc_box_exit_point.
vec3 lc_shadow_lookup_direction(vec3 p, vec3 light, vec3 box_min, vec3 box_max, out float distance) {
    return lc_box_exit_point(p, lc_rounded(light - p), box_min, box_max, distance);
}

// The reflection of d about a normal n of any length, neither normalized:
// |n|^2 d - 2 (n.d) n is |n|^2 times reflect(d, n / |n|).
vec3 lc_reflect_unnormalized(vec3 d, vec3 n) {
    return dot(n, n) * d - 2.0 * dot(n, d) * n;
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

// The ray that leaves a refracting surface into the probe, as both of the
// module's stages take it: d the unit view direction, n the unit normal
// toward the viewer (flipped on a back face), front whether the viewer sees
// the front (entering the medium: eta = 1 / ior; leaving it: ior). In
// `leaving` the refracted ray, or `reflected` on total internal reflection;
// returns whether it refracted. Any shape's lookup direction takes it like
// any other ray.
bool lc_transmitted_ray(vec3 d, vec3 n, vec3 reflected, float ior, bool front, out vec3 leaving) {
    vec3 refracted;
    bool refracts = lc_refract(d, n, front ? 1.0 / ior : ior, refracted);
    leaving = reflected;
    if (refracts) leaving = refracted;
    return refracts;
}

// Solid glass: where a ray that refracted into the object at probe-space
// point p along unit t leaves it again (in `exit_point`), and the ray that
// leaves (returned); n is the unit outward normal at p. The C++ twins are
// sphere_solid_exit and slab_solid_exit in module/src/math/local_correction.h.
//
// A sphere of diameter `thickness` touching the surface at p: the chord is
// thickness * cos(t, -n), and a sphere refracts out at the angle it took in,
// so only rounding (grazing) can find total internal reflection; the ray
// then goes on as it was.
vec3 lc_sphere_solid_exit(vec3 p, vec3 t, vec3 n, float thickness, float ior, out vec3 exit_point) {
    float chord = thickness * max(-dot(t, n), 0.0);
    exit_point = p + chord * t;
    vec3 outward = (chord * t) * (2.0 / thickness) + n;  // (exit - centre) / radius
    vec3 leaving;
    return lc_refract(t, -outward, ior, leaving) ? leaving : t;
}

// A slab of `thickness` whose far side is parallel to the surface at p: the
// ray leaves along the view ray d it came in by, displaced. The cosine is
// kept from 0, so an index below 1 that bends t to graze stays finite.
vec3 lc_slab_solid_exit(vec3 p, vec3 t, vec3 n, vec3 d, float thickness, out vec3 exit_point) {
    exit_point = p + (thickness / max(-dot(t, n), 1e-3)) * t;
    return d;
}

// Dispersion (glTF's KHR_materials_dispersion): the red, green and blue
// indices around `ior` for a half spread h = (ior - 1) * 0.025 * dispersion,
// the red kept at least 1 where ior is.
vec3 lc_dispersion_iors(float ior, float half_spread) {
    float red = ior - half_spread;
    if (ior >= 1.0) red = max(red, 1.0);
    return vec3(red, ior, ior + half_spread);
}

// Schlick's Fresnel reflectance.
float lc_schlick_fresnel(float cos_theta, float ior) {
    float r = (ior - 1.0) / (ior + 1.0);
    float f0 = r * r;
    float m = 1.0 - clamp(cos_theta, 0.0, 1.0);
    return f0 + (1.0 - f0) * m * m * m * m * m;
}
