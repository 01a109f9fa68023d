// Surface fragment stage: base colour, mixed with what the environment
// reflects when the variant has LC_REFLECTION.

uniform vec3 u_base_color;

#ifdef LC_REFLECTION
uniform samplerCube u_environment;
uniform float u_reflectivity;
in vec3 v_view_direction;
in vec3 v_world_normal;
#endif

out vec4 o_color;

void main() {
    vec3 color = u_base_color;
#ifdef LC_REFLECTION
    vec3 n = normalize(v_world_normal);
    if (!gl_FrontFacing) n = -n;  // double-sided materials see their back faces
    vec3 r = reflect(normalize(v_view_direction), n);
    color = mix(color, lc_environment_infinite(u_environment, r), u_reflectivity);
#endif
    o_color = vec4(color, 1.0);
}
