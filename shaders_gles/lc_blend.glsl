// Several probes blended per pixel (LC_BLEND, lc_material.blending): the
// weights of their influence volumes and each probe's corrected lookup, on
// the slots they are given (the module's LcBlend block holds them; a host
// fills its own). The weights are mirrored line for line by
// module/src/math/blend_weights.h (which says why they are as they are);
// change both together. LC_BLEND_SHAPES (defined before the library) adds
// the turn of an oriented influence box and the sphere and oriented-box
// proxies; without it every slot is an axis-aligned box probe with an
// axis-aligned influence.

// One blended probe: its proxy in its own probe space, and its influence
// volume, both reached from the blend-space point by a scale, an offset and,
// under LC_BLEND_SHAPES, a turn (BlendSlotStd140 in uniform_blocks.h).
struct lc_blend_slot {
    lc_proxy proxy;
    vec3 probe_offset;           // probe-space point = blend point * probe_scale + probe_offset
    float probe_scale;
    vec3 influence_offset;       // influence point = blend point * influence_scale + influence_offset
    float influence_scale;
    vec3 half_extent;            // the influence box's faces, in influence units
    float sphere;                // 1: the influence is the sphere of radius 1
    vec3 inv_blend_low;          // 1 / blend distance of the -x, -y, -z faces (a sphere: .x)
    float interior;              // 1: its share of the leftover weight goes back to the probes
    vec3 inv_blend_high;         // ... of the +x, +y, +z faces
    float lod;                   // this probe's LOD for the material's roughness
    // Read under LC_BLEND_SHAPES only:
    mat3 influence_rotation;     // world axes into an oriented influence box's (else the identity)
    float sphere_proxy;          // 1: the probe's proxy is a sphere; 0: a box, oriented or not
};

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

// The weights of the probes at x in priority order, one slot at a time (a
// host's slots or the module's block; blend_weights in the C++ mirror is
// this loop): a probe takes its influence's weight of what those before it
// left, and `taken` and `interior` carry the sums from one to the next
// (start both at 0):
//     for (int k = 0; k < count; ++k) weights[k] = lc_blend_take(slot[k], x, taken, interior);
//     float fallback = lc_blend_finish(taken, interior, weights);
float lc_blend_take(lc_blend_slot s, vec3 x, inout float taken, inout float interior) {
    float w = lc_influence_weight(s, x) * (1.0 - taken);
    taken += w;
    interior += w * s.interior;
    return w;
}
// Once every probe is taken: the final weights, in `weights` (those
// lc_blend_take returned, 0 past the last), and the fallback's, returned.
// They add up to 1.
float lc_blend_finish(float taken, float interior, inout vec4 weights) {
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
