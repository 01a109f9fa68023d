// Surface vertex stage: object -> clip, plus what the fragment stage needs
// for the features of this variant.
//
// The CPU builds every transform below in double precision, so however far
// from the origin the world is, the fragment stage only ever sees values of
// order 1: view and light directions come from camera-relative world space
// (turned into the box's frame under an oriented box, LC_LOCAL_OBB), the
// shaded point of a local proxy from probe space (capture point at the
// origin, a box scaled to span 2 on its longest axis).

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;

// Uniforms: the blocks of lc_blocks.glsl.

#if defined(LC_ENVIRONMENT) || defined(LC_LIT)
out vec3 v_view_direction;             // camera -> vertex, not normalized
out vec3 v_normal;
#endif
#if defined(LC_LOCAL_PROXY) && !defined(LC_PER_VERTEX)
out vec3 v_shading_position;           // environment probe space, inside the proxy
#endif
#ifdef LC_BLEND
out vec3 v_blend_position;             // the draw's blend space (every blended probe is reached from it)
#endif
#ifdef LC_PER_VERTEX
// The correction done here, once per vertex, and interpolated: the fragment
// stage then only samples. Whether the camera sees a vertex's front is
// judged from its normal, since gl_FrontFacing exists only per fragment.
out vec3 v_reflection_lookup;
#ifdef LC_REFRACTION
out vec3 v_refraction_lookup;
#endif
#endif
#ifdef LC_CUBEMAP_SHADOW
out vec3 v_shadow_position;            // shadow probe space, inside the box
#endif
#ifdef LC_SHADOW_LOD_PER_VERTEX
out float v_shadow_lod;                // the cubemap shadow's blur LOD (lc_cubemap_shadow.glsl)
#endif
#ifdef LC_SHADOW_MAP
out vec4 v_light_clip;
#endif
#ifdef LC_BASE_TEXTURE
out vec2 v_texcoord;
#endif

void main() {
#if defined(LC_ENVIRONMENT) || defined(LC_LIT)
    v_view_direction = (lc_object.model_to_camera * vec4(a_position, 1.0)).xyz;
    v_normal = lc_object.normal_matrix * a_normal;
#endif
#if defined(LC_LOCAL_PROXY) && !defined(LC_PER_VERTEX)
    // Brought inside here, once per vertex: the proxy is convex, so every
    // interpolated point is inside too, and the fragment stage need not clamp.
    // (A triangle partly outside the proxy is shaded, inside, at points
    // interpolated from its clamped corners, not at its own clamped points.)
    v_shading_position =
        lc_proxy_shaded_point((lc_object.model_to_probe * vec4(a_position, 1.0)).xyz, lc_environment.proxy);
#endif
#ifdef LC_BLEND
    v_blend_position = (lc_object.model_to_blend * vec4(a_position, 1.0)).xyz;
#endif
#ifdef LC_PER_VERTEX
    {
        vec3 p = lc_proxy_shaded_point((lc_object.model_to_probe * vec4(a_position, 1.0)).xyz, lc_environment.proxy);
        vec3 d = normalize(v_view_direction);
        vec3 n = normalize(lc_usable_or(v_normal, -d));  // no usable normal: face the camera
        bool front = dot(d, n) <= 0.0;
        if (!front) n = -n;
        vec3 reflected = reflect(d, n);
        // Interpolated as the lean exit returns them, times their factor:
        // measured against unit directions and exit points (note of issue 13),
        // best on fine meshes and the sphere, a little worse on 8x8 quads.
        v_reflection_lookup = lc_proxy_lookup_direction(p, reflected, lc_environment.proxy);
#ifdef LC_REFRACTION
        vec3 leaving;
        v_refraction_lookup = lc_transmitted_ray(d, n, reflected, lc_environment.ior, front, leaving)
                                  ? lc_proxy_lookup_direction(p, leaving, lc_environment.proxy)
                                  : v_reflection_lookup;
#endif
    }
#endif
#ifdef LC_CUBEMAP_SHADOW
    v_shadow_position = lc_cubemap_shadow_point(a_position, lc_cubemap_shadow.params);
#endif
#ifdef LC_SHADOW_LOD_PER_VERTEX
    {
        float distance;
        vec3 direction = lc_cubemap_shadow_direction(v_shadow_position, lc_cubemap_shadow.params, distance);
        v_shadow_lod = lc_cubemap_shadow_lod(v_shadow_position, direction, distance, lc_cubemap_shadow.params);
    }
#endif
#ifdef LC_SHADOW_MAP
    v_light_clip = lc_shadow_map.model_to_light_clip * vec4(a_position, 1.0);
#endif
#ifdef LC_BASE_TEXTURE
    v_texcoord = a_texcoord;
#endif
    gl_Position = lc_object.model_view_projection * vec4(a_position, 1.0);
}
