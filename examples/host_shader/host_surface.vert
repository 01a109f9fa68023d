// The host example's own vertex stage: its attribute layout, its blocks,
// its names. What comes from localcube is the library text put before this
// file (lc_shader_library_source()) and the values of HostProbe.

layout(std140) uniform HostFrame {
    mat4 view_projection;
    vec4 eye;          // world
    vec4 light;        // world position of the host's point light
    vec4 light_color;
    vec4 ambient;
} frame;

// lc_probe_shader_params as it is, one per draw (its model matrix is in it).
layout(std140) uniform HostProbe {
    mat4 model_to_probe;
    vec4 camera;
    lc_proxy proxy;
} probe;

// lc_light_shader_params as it is: the light's cubemap-shadow values.
layout(std140) uniform HostLight {
    lc_cubemap_shadow_params shadow;
} light;

uniform mat4 u_model;

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;

out vec3 v_world;
out vec3 v_normal;
out vec2 v_uv;
out vec3 v_probe_point;
out vec3 v_shadow_point;

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world = world.xyz;
    v_normal = mat3(u_model) * a_normal;  // the host's models are rigid
    v_uv = a_uv;
    // The shaded point in the probe's space, brought inside its box once per
    // vertex (the module's own draws do the same).
    v_probe_point = lc_box_proxy_shaded_point((probe.model_to_probe * vec4(a_position, 1.0)).xyz, probe.proxy);
    // The same point in the light's shadow probe's space, inside its box.
    v_shadow_point = lc_cubemap_shadow_point(a_position, light.shadow);
    gl_Position = frame.view_projection * world;
}
