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

// Blend-space point x in an influence's own frame. Only LC_BLEND_SHAPES
// turns it (an oriented box); axis-aligned influences skip the product.
vec3 lc_influence_point(lc_blend_slot s, vec3 x) {
#ifdef LC_BLEND_SHAPES
    return s.influence_rotation * (x * s.influence_scale) + s.influence_offset;
#else
    return x * s.influence_scale + s.influence_offset;
#endif
}

// One influence's weight at blend-space point x, before priorities.
float lc_influence_weight(lc_blend_slot s, vec3 x) {
    vec3 u = lc_influence_point(s, x);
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
// probe space, the point clamped into its proxy here (per fragment, so a
// triangle reaching across probes is right in each).
#ifdef LC_BLEND_SHAPES
// Any shape: the point and the ray turned into the probe's frame (v * M is
// M's transpose times v: the oriented box's way in; the identity for the
// others), the slot's shape chosen by a uniform, the lookup turned back.
vec3 lc_blend_lookup(lc_blend_slot s, vec3 x, vec3 ray) {
    vec3 p = (x * s.probe_scale) * s.proxy.probe_to_world + s.probe_offset;
    if (s.sphere_proxy > 0.5) {
        p = lc_sphere_proxy_shaded_point(p, s.proxy);
        return lc_sphere_proxy_lookup_direction(p, ray, s.proxy);
    }
    p = lc_obb_proxy_shaded_point(p, s.proxy);
    return lc_obb_proxy_lookup_direction(p, ray * s.proxy.probe_to_world, s.proxy);
}
#else
vec3 lc_blend_lookup(lc_blend_slot s, vec3 x, vec3 ray) {
    vec3 p = lc_box_proxy_shaded_point(x * s.probe_scale + s.probe_offset, s.proxy);
    return lc_box_proxy_lookup_direction(p, ray, s.proxy);
}
#endif
#endif
