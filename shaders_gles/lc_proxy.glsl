// The proxy shapes, three functions each, each with one signature: the
// shaded point brought inside the shape (once per vertex), the direction
// to look the cubemap up along for a ray (world orientation) leaving the
// probe-space point p, which that first function has brought inside, and
// the exact hit of that ray (only distance-based roughness asks for it). The
// variant's proxy bit picks which ones lc_proxy_lookup_direction and
// lc_proxy_hit are; the C++ side of each shape is its row in
// module/src/render/proxy_shapes.cpp (which names the functions below).

// A proxy volume in its probe's space (capture point at the origin, divided
// by the box's largest half-extent or the sphere's radius, turned into the
// box's frame for the oriented box), as the LcEnvironment and
// LcCubemapShadow blocks hold it (ProxyStd140 in uniform_blocks.h). Every
// shape reads the fields it needs; the box reads them all.
struct lc_proxy {
    vec3 box_min;
    vec3 box_max;
    vec3 clamp_min;    // the box shrunk a hair: the vertex stage clamps the shaded point into it
    vec3 clamp_max;
    mat3 probe_to_world; // probe axes in world axes: the oriented box's way back (the identity for the box)
    vec3 sphere_center;  // the sphere's: its centre (the radius is 1 in its probe space)
    float sphere_clamp_radius; // 1 less the inside margin: the vertex stage clamps the shaded point into it
};

// The shaded point brought inside the proxy's box (the box, the oriented box
// and cubemap shadows): into its clamp bounds, or in a mediump build into
// the box shrunk by the mediump margin (at most a quarter of each extent, as
// box_clamp_bounds in local_correction.h).
vec3 lc_clamp_into_proxy_box(vec3 p, lc_proxy proxy) {
#ifdef LC_MEDIUMP
    vec3 margin = min(vec3(lc_mediump_inside_margin), (proxy.box_max - proxy.box_min) * 0.25);
    return lc_clamp_into_box(p, proxy.box_min + margin, proxy.box_max - margin);
#else
    return lc_clamp_into_box(p, proxy.clamp_min, proxy.clamp_max);
#endif
}

// LC_PROXY_INFINITE: the cubemap as if infinitely far; right only at the capture point.
vec3 lc_infinite_shaded_point(vec3 p, lc_proxy proxy) {
    return p;
}
vec3 lc_infinite_lookup_direction(vec3 p, vec3 ray, lc_proxy proxy) {
    return ray;
}

// LC_PROXY_BOX (LC_LOCAL_BOX): the ray's exit from the box, seen from the capture point.
vec3 lc_box_proxy_shaded_point(vec3 p, lc_proxy proxy) {
    return lc_clamp_into_proxy_box(p, proxy);
}
vec3 lc_box_proxy_lookup_direction(vec3 p, vec3 ray, lc_proxy proxy) {
    return lc_box_lookup_direction(p, ray, proxy.box_min, proxy.box_max);
}
// The hit Q itself: returns C->Q (world orientation, not up to a factor)
// and, in `distance`, |P - Q|, both in probe units. Every shape's _hit has
// this contract; the distance-based LOD (surface.frag) reads nothing else.
vec3 lc_box_proxy_hit(vec3 p, vec3 ray, lc_proxy proxy, out float distance) {
    return lc_box_exit_point(p, ray, proxy.box_min, proxy.box_max, distance);
}

// LC_PROXY_OBB (LC_LOCAL_OBB): the box, in its own frame. The draw turns
// the view direction, the normal and the light into the box's orientation
// (LcObject, LcLight), so the ray arrives in probe orientation like the point
// (turning the point alone is the classic OBB bug); reflection and refraction
// commute with the turn. The lookup is turned back: one mat3 per lookup.
vec3 lc_obb_proxy_shaded_point(vec3 p, lc_proxy proxy) {
    return lc_clamp_into_proxy_box(p, proxy);
}
vec3 lc_obb_proxy_lookup_direction(vec3 p, vec3 ray, lc_proxy proxy) {
    return lc_rounded(proxy.probe_to_world * lc_box_lookup_direction(p, ray, proxy.box_min, proxy.box_max));
}
vec3 lc_obb_proxy_hit(vec3 p, vec3 ray, lc_proxy proxy, out float distance) {
    return lc_rounded(proxy.probe_to_world * lc_box_exit_point(p, ray, proxy.box_min, proxy.box_max, distance));
}

// LC_PROXY_SPHERE (LC_LOCAL_SPHERE): the ray's exit from the sphere, seen
// from the capture point (which need not be the centre).
vec3 lc_sphere_proxy_shaded_point(vec3 p, lc_proxy proxy) {
#ifdef LC_MEDIUMP
    return lc_clamp_into_sphere(p, proxy.sphere_center, 1.0 - lc_mediump_inside_margin);
#else
    return lc_clamp_into_sphere(p, proxy.sphere_center, proxy.sphere_clamp_radius);
#endif
}
vec3 lc_sphere_proxy_lookup_direction(vec3 p, vec3 ray, lc_proxy proxy) {
    return lc_sphere_lookup_direction(p, ray, proxy.sphere_center);
}
// The exact hit, for distance-based roughness: the lookup's own exit.
vec3 lc_sphere_proxy_hit(vec3 p, vec3 ray, lc_proxy proxy, out float distance) {
    return lc_exit_point(p, ray, lc_sphere_exit(p, ray, proxy.sphere_center), distance);
}

// The variant's shape. LC_LOCAL_PROXY: some shape corrects the lookups, so
// the stages carry the probe-space shaded point.
#if defined(LC_LOCAL_BOX)
#define LC_LOCAL_PROXY 1
#define lc_proxy_shaded_point lc_box_proxy_shaded_point
#define lc_proxy_lookup_direction lc_box_proxy_lookup_direction
#define lc_proxy_hit lc_box_proxy_hit
#elif defined(LC_LOCAL_OBB)
#define LC_LOCAL_PROXY 1
#define lc_proxy_shaded_point lc_obb_proxy_shaded_point
#define lc_proxy_lookup_direction lc_obb_proxy_lookup_direction
#define lc_proxy_hit lc_obb_proxy_hit
#elif defined(LC_LOCAL_SPHERE)
#define LC_LOCAL_PROXY 1
#define lc_proxy_shaded_point lc_sphere_proxy_shaded_point
#define lc_proxy_lookup_direction lc_sphere_proxy_lookup_direction
#define lc_proxy_hit lc_sphere_proxy_hit
#else
#define lc_proxy_shaded_point lc_infinite_shaded_point
#define lc_proxy_lookup_direction lc_infinite_lookup_direction
#endif
