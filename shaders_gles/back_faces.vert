// Solid glass's back-face pass (LC_SOLID_BACK_FACES): the object's back
// faces, where the refracted rays of its front faces leave it.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model_to_clip;  // the draw's own
uniform mat3 u_normal_matrix;  // object normals to the draw's probe orientation

out vec3 v_normal;
out vec2 v_depth;  // clip z and w: their ratio is the surface point's NDC depth

void main() {
    gl_Position = u_model_to_clip * vec4(a_position, 1.0);
    v_normal = u_normal_matrix * a_normal;
    v_depth = gl_Position.zw;
}
