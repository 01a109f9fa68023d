// The host example's own fragment stage: its Lambert lighting and albedo
// texture, the light's cubemap soft shadows, and, per material, a mirror or
// water lookup, all through localcube's library. A uniform picks the look,
// as a host's uber-shader might.

layout(std140) uniform HostFrame {
    mat4 view_projection;
    vec4 eye;
    vec4 light;
    vec4 light_color;
    vec4 ambient;
} frame;

layout(std140) uniform HostProbe {
    mat4 model_to_probe;
    vec4 camera;
    lc_proxy proxy;
} probe;

layout(std140) uniform HostLight {
    lc_cubemap_shadow_params shadow;
} light;

uniform sampler2D u_albedo;     // the host's texture (white when it has none)
uniform samplerCube u_probe;    // the probe's cubemap (lc_cubemap_gl_texture)
uniform samplerCube u_shadow_cubemap;  // the light's shadow probe's (its alpha: the room's opacity)
uniform int u_shadowed;         // 0: no cubemap shadows (the light has no shadow probe)
uniform vec3 u_albedo_color;
uniform int u_look;             // 0 matte, 1 mirror, 2 water
uniform float u_reflectivity;   // mirror: how much of the reflection
uniform float u_ior;            // water: 1.33
uniform int u_corrected;        // 0: the ray looked up as it is (the uncorrected control)

in vec3 v_world;
in vec3 v_normal;
in vec2 v_uv;
in vec3 v_probe_point;
in vec3 v_shadow_point;

out vec4 color;

// The probe's colour along `ray` leaving the shaded point.
vec3 environment(vec3 ray) {
    vec3 direction = u_corrected != 0 ? lc_box_proxy_lookup_direction(v_probe_point, ray, probe.proxy) : ray;
    return texture(u_probe, direction).rgb;
}

void main() {
    vec3 n = normalize(v_normal);
    vec3 to_light = frame.light.xyz - v_world;
    float lambert = max(dot(n, normalize(to_light)), 0.0);
    if (u_shadowed != 0) lambert *= lc_cubemap_shadow_visibility(u_shadow_cubemap, v_shadow_point, light.shadow);
    vec3 albedo = u_albedo_color * texture(u_albedo, v_uv).rgb;
    vec3 lit = albedo * (frame.ambient.rgb + frame.light_color.rgb * lambert);

    // The view ray in the probe's space (the box's: world axes, scaled).
    vec3 d = normalize(v_probe_point - probe.camera.xyz);
    if (u_look == 1) {
        color = vec4(mix(lit, environment(reflect(d, n)), u_reflectivity), 1.0);
    } else if (u_look == 2) {
        // Into the water, or back up on total internal reflection (seen
        // from below), as lc_draw refracts.
        bool front = dot(n, d) < 0.0;
        vec3 leaving;
        lc_transmitted_ray(d, front ? n : -n, reflect(d, front ? n : -n), u_ior, front, leaving);
        color = vec4(environment(leaving), 1.0);
    } else {
        color = vec4(lit, 1.0);
    }
}
