// Surface vertex stage: object -> world -> clip, plus what the fragment
// stage needs for the features of this variant.
//
// Positions are made relative to the camera here, in highp, so the fragment
// stage only sees small numbers however far from the origin the world is.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;
uniform mat4 u_view_projection;
uniform mat3 u_normal_matrix;     // inverse transpose of u_model's upper 3x3
uniform vec3 u_camera_position;   // world space

#ifdef LC_REFLECTION
out vec3 v_view_direction;        // camera -> vertex, world orientation, not normalized
out vec3 v_world_normal;
#endif

void main() {
    vec4 world = u_model * vec4(a_position, 1.0);
#ifdef LC_REFLECTION
    v_view_direction = world.xyz - u_camera_position;
    v_world_normal = u_normal_matrix * a_normal;
#endif
    gl_Position = u_view_projection * world;
}
