// The blur LOD of cubemap shadows, one rule for both stages: the fragment
// stage computes it per fragment, or, under LC_SHADOW_LOD_PER_VERTEX
// (lc_light_desc.shadow_lod), the vertex stage per vertex and the
// fragment stage reads it interpolated. p is the shaded point in shadow
// probe space, direction = C->Q and distance = |P-Q| in largest half-extents,
// as lc_shadow_lookup_direction returns them.

#ifdef LC_CUBEMAP_SHADOW
float lc_cubemap_shadow_lod(vec3 p, vec3 direction, float distance) {
    // The area-light rule is a uniform branch, not a variant: the same for
    // every fragment of a draw, and measured to cost nothing on its own
    // (bench rows cubemap_soft, before and after).
    if (lc_cubemap_shadow.light_radius > 0.0) {
        // The disc the light casts through the opening, R |P-Q| / |P-L|, seen
        // from C (|Q - C| is |direction| in these units); blur by half its angle.
        float to_light = length(lc_cubemap_shadow.light - p);
        float angle = lc_cubemap_shadow.light_radius * distance / max(to_light * length(direction), 1e-6);
        return clamp(log2(max(angle * lc_cubemap_shadow.lod_scale, 1e-6)), 0.0, lc_cubemap_shadow.max_lod);
    }
    return min(lc_cubemap_shadow.softness * distance, lc_cubemap_shadow.max_lod);
}
#endif
