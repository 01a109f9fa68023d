// Several probes blended per pixel (LC_BLEND, lc_material.blending): the
// weights of their influence volumes and each probe's corrected lookup.
// The weights are mirrored line for line by module/src/math/blend_weights.h
// (which says why they are as they are); change both together.

#ifdef LC_BLEND
#if defined(LC_BLEND_FOUR)
#define LC_BLEND_COUNT 4
#elif defined(LC_BLEND_THREE)
#define LC_BLEND_COUNT 3
#elif defined(LC_BLEND_TWO)
#define LC_BLEND_COUNT 2
#else
#define LC_BLEND_COUNT 1
#endif

// Below this total weight a pixel takes the fallback alone (kNothingTaken);
// an interior probe weighs at least twice that inside its volume
// (kInteriorFloor), so no sky shows where its floor meets its walls.
const float lc_nothing_taken = 1.0e-4;
const float lc_interior_floor = 2.0e-4;

// 0 on the influence's boundary, 1 past its blend distance, smooth between.
float lc_blend_fall_off(float t) {
    t = clamp(t, 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// One influence's weight at blend-space point x, before priorities.
float lc_influence_weight(lc_blend_slot s, vec3 x) {
    vec3 u = x * s.influence_scale + s.influence_offset;
    float t;  // how far inside, in blend distances; the nearest face decides
    if (s.sphere > 0.5) {
        t = (1.0 - length(u)) * s.inv_blend_low.x;
    } else {
        vec3 inside = min((u + s.half_extent) * s.inv_blend_low, (s.half_extent - u) * s.inv_blend_high);
        t = min(inside.x, min(inside.y, inside.z));
    }
    float w = lc_blend_fall_off(t);
    return s.interior > 0.5 && t >= 0.0 ? max(w, lc_interior_floor) : w;
}

// The final weights of the LC_BLEND_COUNT probes at x (priority order), in
// `weights`; returns the fallback's. They add up to 1.
float lc_blend_weights(vec3 x, out vec4 weights) {
    weights = vec4(0.0);
    float taken = 0.0;
    float interior = 0.0;
    for (int k = 0; k < LC_BLEND_COUNT; ++k) {
        float w = lc_influence_weight(lc_blend.slot[k], x) * (1.0 - taken);
        weights[k] = w;
        taken += w;
        interior += w * lc_blend.slot[k].interior;
    }
    if (taken <= lc_nothing_taken) {
        weights = vec4(0.0);
        return 1.0;
    }
    float left = 1.0 - taken;
    weights *= 1.0 + left * interior / (taken * taken);
    return left * (taken - interior) / taken;
}

// Probe k's corrected lookup for a ray leaving blend-space point x: its own
// probe space, the point clamped into its box here (per fragment, so a
// triangle reaching across probes is right in each).
vec3 lc_blend_lookup(lc_blend_slot s, vec3 x, vec3 ray) {
    vec3 p = lc_clamp_into_box(x * s.probe_scale + s.probe_offset, s.proxy.clamp_min, s.proxy.clamp_max);
    return lc_box_lookup_direction(p, ray, s.proxy.box_min, s.proxy.box_max);
}
#endif
