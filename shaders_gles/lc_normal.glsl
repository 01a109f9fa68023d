// Unit normals that stay finite whatever the host's normals hold. A mesh's
// short normals are repaired at lc_mesh_create, but a host's own vertex
// array (lc_host_geometry) may hold zero or NaN normals, and opposite vertex
// normals interpolate to zero inside a triangle: bare normalize() gives NaN.

// Whether v can serve as a normal: its squared length is a normal float,
// neither zero (nor too short to normalise) nor overflowing, nor NaN.
bool lc_usable_normal(vec3 v) {
    float length2 = dot(v, v);
    return length2 > 1e-30 && length2 < 1e30;
}

// v / |v|, or `fallback` where v is not usable.
vec3 lc_normalize_or(vec3 v, vec3 fallback) { return lc_usable_normal(v) ? normalize(v) : fallback; }

// v as it is (for what takes a normal of any length), or `fallback` where v is not usable.
vec3 lc_usable_or(vec3 v, vec3 fallback) { return lc_usable_normal(v) ? v : fallback; }

#ifdef LC_FRAGMENT_STAGE
// The unit normal of the triangle under the fragment, from the screen-space
// derivatives of its position `p` (camera to point), on the side
// gl_FrontFacing calls front: toward the camera on a front face, away from
// it on a back face, as an interpolated normal would be. Derivatives are
// taken here, outside any branch, where GLSL ES defines them.
vec3 lc_face_normal(vec3 p) {
    vec3 face = cross(dFdx(p), dFdy(p));
    if ((dot(face, p) < 0.0) != gl_FrontFacing) face = -face;
    return lc_normalize_or(face, vec3(0.0, 0.0, 1.0));
}
#endif
