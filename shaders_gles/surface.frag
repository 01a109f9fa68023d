// Surface fragment stage:
//   colour = mix(base, environment_term, reflectivity)
// where the environment term is the reflection, or with LC_REFRACTION the
// refraction (mixed with the reflection by Fresnel under LC_FRESNEL; the
// reflection alone on total internal reflection). Under LC_LOCAL_BOX every
// lookup direction is locally corrected against the probe's box.

uniform vec3 u_base_color;
uniform float u_alpha;              // 1 - material.transparency
#ifdef LC_BASE_TEXTURE
uniform sampler2D u_base_texture;
in vec2 v_texcoord;
#endif

#ifdef LC_ENVIRONMENT
uniform samplerCube u_environment;
uniform float u_reflectivity;
in vec3 v_view_direction;
in vec3 v_normal;
#endif
#ifdef LC_ROUGHNESS
uniform float u_environment_lod;    // roughness * (levels - 1)
#endif
#ifdef LC_REFRACTION
uniform float u_ior;
#endif
#ifdef LC_LOCAL_BOX
uniform vec3 u_box_min;             // probe space
uniform vec3 u_box_max;
uniform vec3 u_box_axis_scale;      // largest half-extent / half-extent, per axis
uniform vec3 u_box_clamp_min;       // the box shrunk a hair, for the shaded point
uniform vec3 u_box_clamp_max;
in vec3 v_shading_position;
#endif
#ifdef LC_DEBUG_OUTPUT
// Tests only: 0 writes the corrected lookup direction of the first lookup,
// 1 the shaded point, 2 the unit view direction, 3 the unit normal, as floats.
uniform int u_debug_output;
#endif

out vec4 o_color;

#ifdef LC_ENVIRONMENT
// The direction to look the cubemap up along for a ray leaving the shaded point.
vec3 lc_lookup_direction(vec3 ray) {
#ifdef LC_LOCAL_BOX
    return lc_box_lookup_direction(v_shading_position, ray, u_box_axis_scale, u_box_min, u_box_max, u_box_clamp_min,
                                   u_box_clamp_max);
#else
    return ray;  // infinite cubemap: right only at the capture point
#endif
}

vec3 lc_sample_environment(vec3 ray) {
#ifdef LC_ROUGHNESS
    return textureLod(u_environment, lc_lookup_direction(ray), u_environment_lod).rgb;
#else
    return texture(u_environment, lc_lookup_direction(ray)).rgb;
#endif
}
#endif

void main() {
    vec3 base = u_base_color;
#ifdef LC_BASE_TEXTURE
    base *= texture(u_base_texture, v_texcoord).rgb;
#endif
    vec3 color = base;
#ifdef LC_ENVIRONMENT
    vec3 d = normalize(v_view_direction);
    vec3 n = normalize(v_normal);
    bool front = gl_FrontFacing;
    if (!front) n = -n;  // seen from behind (double-sided, or from inside a refractor)
    vec3 reflected = reflect(d, n);
    vec3 first_ray = reflected;
#ifdef LC_REFRACTION
    vec3 refracted;
    bool refracts = lc_refract(d, n, front ? 1.0 / u_ior : u_ior, refracted);
    if (refracts) first_ray = refracted;
#ifdef LC_FRESNEL
    vec3 environment = lc_sample_environment(first_ray);
    if (refracts) {
        float f = lc_schlick_fresnel(dot(-d, n), u_ior);
        environment = mix(environment, lc_sample_environment(reflected), f);
    }
#else
    vec3 environment = lc_sample_environment(first_ray);  // total internal reflection: the reflection
#endif
#else
    vec3 environment = lc_sample_environment(reflected);
#endif
    color = mix(base, environment, u_reflectivity);
#ifdef LC_DEBUG_OUTPUT
    if (u_debug_output == 0) color = lc_lookup_direction(first_ray);
    // (alpha stays u_alpha: the tests clear to alpha 0 and draw opaque, so 1 marks coverage)
    else if (u_debug_output == 1) color = v_shading_position;
    else if (u_debug_output == 2) color = d;
    else color = n;
#endif
#endif
    o_color = vec4(color, u_alpha);
}
