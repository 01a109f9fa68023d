// Cubemap shadows: how much of a point light a shaded point sees through the
// openings of a box probe's static scene (the cubemap's alpha: opaque 1,
// openings 0), blurred by one of two softness rules. Every function takes
// the light's values as an lc_cubemap_shadow_params, the struct the
// module's LcCubemapShadow block holds (LcCubemapShadowBlock in
// uniform_blocks.h) and lc_light_get_shader_params fills for a host.

// A light and its shadow probe, in that probe's space (capture point at the
// origin, over the box's largest half-extent).
struct lc_cubemap_shadow_params {
    mat4 model_to_shadow_probe; // object space to the shadow probe's space
    lc_proxy proxy;             // the shadow probe's box
    vec3 light;                 // the light in shadow probe space
    float softness;             // the distance rule: LOD per half-extent of distance to the box
    float light_radius;         // > 0: the area-light rule, the light's radius in largest half-extents
    float lod_scale;            // size / (2 LC_FILTERED_LOD_ANGLE): blur angle -> 2^LOD
    float max_lod;              // the cubemap's levels - 1
    float weight;               // 1; 0 while the light is inside the box (the technique does not apply)
    float nearest_level;        // 1: the LOD rounded to a whole level; 0: as computed
};

// The shaded point in shadow probe space, brought a hair inside the box:
// once per vertex is enough, the box is convex.
vec3 lc_cubemap_shadow_point(vec3 model_position, lc_cubemap_shadow_params s) {
    return lc_clamp_into_proxy_box((s.model_to_shadow_probe * vec4(model_position, 1.0)).xyz, s.proxy);
}

// Where the ray from the shadow-probe-space point p to the light leaves the
// box: returns C->Q and, in `distance`, |P - Q| in largest half-extents.
vec3 lc_cubemap_shadow_direction(vec3 p, lc_cubemap_shadow_params s, out float distance) {
    return lc_shadow_lookup_direction(p, s.light, s.proxy.box_min, s.proxy.box_max, distance);
}

// The blur LOD, one rule for both stages: per fragment, or, under the
// module's LC_SHADOW_LOD_PER_VERTEX (lc_light_desc.shadow_lod), per vertex
// and interpolated. direction and distance as lc_cubemap_shadow_direction
// returns them.
float lc_cubemap_shadow_lod(vec3 p, vec3 direction, float distance, lc_cubemap_shadow_params s) {
    // The area-light rule is a uniform branch, not a variant: the same for
    // every fragment of a draw, and measured to cost nothing on its own
    // (bench rows cubemap_soft, before and after).
    if (s.light_radius > 0.0) {
        // The disc the light casts through the opening, R |P-Q| / |P-L|, seen
        // from C (|Q - C| is |direction| in these units); blur by half its angle.
        float to_light = length(s.light - p);
        float angle = s.light_radius * distance / max(to_light * length(direction), lc_tiny);
        return clamp(log2(max(angle * s.lod_scale, lc_tiny)), 0.0, s.max_lod);
    }
    return min(s.softness * distance, s.max_lod);
}

// The visibility, 1 - the static scene's opacity, read along `direction` at `lod`.
float lc_cubemap_shadow_sample(samplerCube shadow_cubemap, vec3 direction, float lod, lc_cubemap_shadow_params s) {
    // The nearest level is a uniform select, not a variant: a whole LOD
    // reads one level, and a sampler that sees no fraction skips the second
    // (bench rows cubemap_soft "nearest level").
    lod = s.nearest_level > 0.0 ? floor(lod + 0.5) : lod;
    return 1.0 - s.weight * textureLod(shadow_cubemap, direction, lod).a;
}

// All of it at one point p (from lc_cubemap_shadow_point): what a light's
// diffuse term is multiplied by, 0 in full shadow, 1 in full light.
float lc_cubemap_shadow_visibility(samplerCube shadow_cubemap, vec3 p, lc_cubemap_shadow_params s) {
    float distance;
    vec3 direction = lc_cubemap_shadow_direction(p, s, distance);
    return lc_cubemap_shadow_sample(shadow_cubemap, direction, lc_cubemap_shadow_lod(p, direction, distance, s), s);
}
