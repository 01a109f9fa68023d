// Surface vertex stage: object -> clip, plus what the fragment stage needs
// for the features of this variant.
//
// Shading happens in "shading space": world space translated to the capture
// point and scaled by the probe box (probe space) for a local probe, or
// translated to the camera otherwise. The CPU builds u_model_to_shading in
// double precision, so however far from the origin the world is, the
// fragment stage only ever sees values of order 1.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;

uniform mat4 u_model_view_projection;
uniform mat4 u_model_to_shading;
uniform mat3 u_normal_matrix;       // inverse transpose of the model's upper 3x3
uniform vec3 u_camera_shading;      // the camera in shading space

#ifdef LC_ENVIRONMENT
out vec3 v_view_direction;          // camera -> vertex, not normalized
out vec3 v_normal;
#endif
#ifdef LC_LOCAL_BOX
out vec3 v_shading_position;        // probe space
#endif
#ifdef LC_BASE_TEXTURE
out vec2 v_texcoord;
#endif

void main() {
#ifdef LC_ENVIRONMENT
    vec3 shading = (u_model_to_shading * vec4(a_position, 1.0)).xyz;
    v_view_direction = shading - u_camera_shading;
    v_normal = u_normal_matrix * a_normal;
#ifdef LC_LOCAL_BOX
    v_shading_position = shading;
#endif
#endif
#ifdef LC_BASE_TEXTURE
    v_texcoord = a_texcoord;
#endif
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
}
