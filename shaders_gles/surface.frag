// Surface fragment stage:
//   lit   = base * (ambient + light * max(N.L, 0) * visibility)   (LC_LIT; else base)
//   colour = mix(lit, environment_term, reflectivity)
// where the environment term is the reflection, or with LC_REFRACTION the
// refraction (mixed with the reflection by Fresnel under LC_FRESNEL; the
// reflection alone on total internal reflection). Under LC_LOCAL_BOX every
// environment lookup is locally corrected against the probe's box; the
// visibility is the darker of the cubemap shadow (LC_CUBEMAP_SHADOW) and the
// shadow map (LC_SHADOW_MAP), 1 without either.

uniform vec3 u_base_color;
uniform float u_alpha;                 // 1 - material.transparency
#ifdef LC_BASE_TEXTURE
uniform sampler2D u_base_texture;
in vec2 v_texcoord;
#endif

#if defined(LC_ENVIRONMENT) || defined(LC_LIT)
in vec3 v_view_direction;
in vec3 v_normal;
#endif
#ifdef LC_ENVIRONMENT
uniform samplerCube u_environment;
uniform float u_reflectivity;
#endif
#ifdef LC_ROUGHNESS
uniform float u_environment_lod;       // roughness * (levels - 1)
#endif
#ifdef LC_REFRACTION
uniform float u_ior;
#endif
#if defined(LC_LOCAL_BOX) && !defined(LC_PER_VERTEX)
uniform lc_box u_environment_box;
in vec3 v_shading_position;
#endif
#ifdef LC_PER_VERTEX
in vec3 v_reflection_lookup;         // corrected at the vertices, interpolated
#ifdef LC_REFRACTION
in vec3 v_refraction_lookup;
#endif
#endif

#ifdef LC_LIT
uniform vec3 u_light_from_camera;      // light - camera, world axes
uniform vec3 u_light_color;            // colour * intensity
uniform vec3 u_ambient;
#endif
#ifdef LC_CUBEMAP_SHADOW
uniform samplerCube u_shadow_cubemap;  // alpha: the static scene's opacity
uniform lc_box u_shadow_box;
uniform vec3 u_shadow_light;           // the light in shadow probe space
uniform float u_shadow_softness;       // LOD per half-extent of distance to the box
uniform float u_shadow_max_lod;
uniform float u_shadow_weight;         // 1; 0 while the light is inside the box
in vec3 v_shadow_position;
#endif
#ifdef LC_AREA_LIGHT
uniform float u_shadow_light_radius;   // the light's radius in largest half-extents
uniform float u_shadow_lod_scale;      // size / (2 LC_FILTERED_LOD_ANGLE): blur angle -> 2^LOD
#endif
#ifdef LC_SHADOW_MAP
uniform highp sampler2DShadow u_shadow_map;
uniform vec2 u_shadow_map_texel;       // 1 / size
in vec4 v_light_clip;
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
#if defined(LC_LOCAL_BOX) && !defined(LC_PER_VERTEX)
    lc_box b = u_environment_box;
    return lc_box_lookup_direction(v_shading_position, ray, b.axis_scale, b.box_min, b.box_max, b.clamp_min,
                                   b.clamp_max);
#else
    return ray;  // infinite cubemap: right only at the capture point
#endif
}

// The lookups of the reflected and the refracted ray: corrected here, or,
// under LC_PER_VERTEX, at the vertices (cheaper, exact only where the
// correction is close to linear across a triangle).
vec3 lc_reflection_lookup(vec3 reflected) {
#ifdef LC_PER_VERTEX
    return v_reflection_lookup;
#else
    return lc_lookup_direction(reflected);
#endif
}
#ifdef LC_REFRACTION
vec3 lc_refraction_lookup(vec3 refracted) {
#ifdef LC_PER_VERTEX
    return v_refraction_lookup;
#else
    return lc_lookup_direction(refracted);
#endif
}
#endif

vec3 lc_sample_environment(vec3 lookup) {
#ifdef LC_ROUGHNESS
    return textureLod(u_environment, lookup, u_environment_lod).rgb;
#else
    return texture(u_environment, lookup).rgb;
#endif
}
#endif

#ifdef LC_CUBEMAP_SHADOW
// 1 - the static scene's opacity where the ray to the light leaves the box,
// blurred by a LOD that grows with the distance travelled to get there.
float lc_cubemap_visibility() {
    lc_box b = u_shadow_box;
    float distance;
    vec3 direction = lc_shadow_lookup_direction(v_shadow_position, u_shadow_light, b.axis_scale, b.box_min,
                                                b.box_max, b.clamp_min, b.clamp_max, distance);
#ifdef LC_AREA_LIGHT
    // The disc the light casts through the opening, R |P-Q| / |P-L|, seen
    // from C (|Q - C| is |direction| in these units); blur by half its angle.
    float to_light = length((u_shadow_light - v_shadow_position) / b.axis_scale);
    float angle = u_shadow_light_radius * distance / max(to_light * length(direction), 1e-6);
    float lod = clamp(log2(max(angle * u_shadow_lod_scale, 1e-6)), 0.0, u_shadow_max_lod);
#else
    float lod = min(u_shadow_softness * distance, u_shadow_max_lod);
#endif
    return 1.0 - u_shadow_weight * textureLod(u_shadow_cubemap, direction, lod).a;
}
#endif

#ifdef LC_SHADOW_MAP
// The fraction of PCF taps that see no caster nearer the light. Each tap is
// a hardware comparison with linear filtering (2x2 texels).
float lc_shadow_map_visibility() {
    if (v_light_clip.w <= 0.0) return 1.0;  // behind the light: no caster there
    vec3 p = v_light_clip.xyz / v_light_clip.w * 0.5 + 0.5;
    if (any(lessThan(p.xy, vec2(0.0))) || any(greaterThan(p.xy, vec2(1.0)))) return 1.0;  // outside every caster
    p.z = clamp(p.z, 0.0, 1.0);  // past the far plane is behind every caster
#if defined(LC_PCF16)
    float sum = 0.0;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            sum += texture(u_shadow_map, vec3(p.xy + (vec2(x, y) - 1.5) * u_shadow_map_texel, p.z));
    return sum / 16.0;
#elif defined(LC_PCF4)
    float sum = 0.0;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x)
            sum += texture(u_shadow_map, vec3(p.xy + (vec2(x, y) - 0.5) * u_shadow_map_texel, p.z));
    return sum / 4.0;
#else
    return texture(u_shadow_map, p);
#endif
}
#endif

#ifdef LC_LIT
vec3 lc_lit(vec3 base, vec3 n) {
    float n_dot_l = dot(n, normalize(u_light_from_camera - v_view_direction));
    if (n_dot_l <= 0.0) return base * u_ambient;  // facing away: in its own shadow
    float visibility = 1.0;
#ifdef LC_CUBEMAP_SHADOW
    visibility = min(visibility, lc_cubemap_visibility());
#endif
#ifdef LC_SHADOW_MAP
    visibility = min(visibility, lc_shadow_map_visibility());
#endif
    return base * (u_ambient + u_light_color * (n_dot_l * visibility));
}
#endif

void main() {
    vec3 base = u_base_color;
#ifdef LC_BASE_TEXTURE
    base *= texture(u_base_texture, v_texcoord).rgb;
#endif
#if defined(LC_ENVIRONMENT) || defined(LC_LIT)
    vec3 n = normalize(v_normal);
    bool front = gl_FrontFacing;
    if (!front) n = -n;  // seen from behind (double-sided, or from inside a refractor)
#endif
#ifdef LC_LIT
    base = lc_lit(base, n);
#endif
    vec3 color = base;
#ifdef LC_ENVIRONMENT
    vec3 d = normalize(v_view_direction);
    vec3 reflected = reflect(d, n);
    vec3 first_ray = reflected;
#ifdef LC_REFRACTION
    vec3 refracted;
    bool refracts = lc_refract(d, n, front ? 1.0 / u_ior : u_ior, refracted);
    if (refracts) first_ray = refracted;  // else total internal reflection: the reflection
    vec3 environment =
        lc_sample_environment(refracts ? lc_refraction_lookup(refracted) : lc_reflection_lookup(reflected));
#ifdef LC_FRESNEL
    if (refracts) {
        float f = lc_schlick_fresnel(dot(-d, n), u_ior);
        environment = mix(environment, lc_sample_environment(lc_reflection_lookup(reflected)), f);
    }
#endif
#else
    vec3 environment = lc_sample_environment(lc_reflection_lookup(reflected));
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
