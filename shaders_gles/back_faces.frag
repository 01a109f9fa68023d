// Solid glass's back-face pass: per pixel the nearest back face's outward
// unit normal and NDC depth, as float bits (an integer target is colour-
// renderable on every ES 3.0 device; float targets need an extension).
// A zero normal marks a pixel no back face covers (the target's clear).

in vec3 v_normal;
in vec2 v_depth;

out highp uvec4 o_back_face;

void main() {
    // A normal too short to normalise (a mesh's degenerate one) still marks
    // the pixel covered: along the view axis, away from the viewer.
    vec3 n = dot(v_normal, v_normal) > 1e-30 ? normalize(v_normal) : vec3(0.0, 0.0, 1.0);
    o_back_face = uvec4(floatBitsToUint(n), floatBitsToUint(v_depth.x / v_depth.y));
}
