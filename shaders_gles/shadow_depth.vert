// Shadow-map depth pass: casters' positions into the light's clip space.
// The depth is all the pass writes; its bias comes from glPolygonOffset.

layout(location = 0) in vec3 a_position;

uniform mat4 u_model_to_light_clip;

void main() {
    gl_Position = u_model_to_light_clip * vec4(a_position, 1.0);
}
