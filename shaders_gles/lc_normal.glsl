// Normals that stay finite whatever the host's normals hold. A mesh's short
// normals are repaired at lc_mesh_create, but a host's own vertex array
// (lc_host_geometry) may hold zero normals, and opposite vertex normals
// interpolate to zero inside a triangle: normalize() of those gives NaN, and
// a reflection about them none at all.

// v, or `fallback` where v cannot serve as a normal: its squared length is
// zero or too small to normalise (or NaN, for which the compare is false).
// One dot, one compare, one select: it runs on every fragment, for bad
// input only.
vec3 lc_usable_or(vec3 v, vec3 fallback) { return dot(v, v) > 1e-30 ? v : fallback; }
