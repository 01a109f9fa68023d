#include "render/proxy_shapes.h"

#include "math/finite.h"

namespace lc::detail {
namespace {

// LC_PROXY_INFINITE: the cubemap as if infinitely far; no fields, no correction.
Reason validate_infinite(const lc_probe_desc&) { return {}; }
ProbeSpace infinite_space(const Probe&) { return ProbeSpace{}; }
void set_infinite_block(const ProbeSpace&, ProxyStd140* block) { *block = ProxyStd140{}; }

// LC_PROXY_BOX: an axis-aligned box around the capture point.
Reason validate_box(const lc_probe_desc& d) {
    if (!finite(d.box_min, 3) || !finite(d.box_max, 3)) return Reason::format("box holds NaN or inf");
    const glm::dvec3 box_min(d.box_min[0], d.box_min[1], d.box_min[2]);
    const glm::dvec3 box_max(d.box_max[0], d.box_max[1], d.box_max[2]);
    const glm::dvec3 extent = box_max - box_min;
    for (int axis = 0; axis < 3; ++axis) {
        if (!(extent[axis] > 0.0))
            return Reason::format("box_min.%c %g is not below box_max.%c %g", "xyz"[axis], box_min[axis], "xyz"[axis],
                                  box_max[axis]);
    }
    const double largest = glm::max(extent.x, glm::max(extent.y, extent.z));
    if (glm::min(extent.x, glm::min(extent.y, extent.z)) < 1e-6 * largest)
        return Reason::format("box is over 1e6 times longer than it is thin");
    const glm::dvec3 position(d.position[0], d.position[1], d.position[2]);
    if (glm::any(glm::lessThan(position, box_min)) || glm::any(glm::greaterThan(position, box_max)))
        return Reason::format("position (the capture point) is outside the box");
    return {};
}
ProbeSpace box_space(const Probe& probe) { return box_probe_space(probe.position, probe.box_min, probe.box_max); }

void copy3(float* out, glm::dvec3 v) {
    out[0] = float(v.x);
    out[1] = float(v.y);
    out[2] = float(v.z);
}
// The rotation back to world orientation, which every local shape's block
// holds (the identity but for the oriented box): a blend of several shapes
// turns every slot by it (lc_blend.glsl), whatever the slot's shape.
void set_probe_to_world(const ProbeSpace& s, ProxyStd140* block) {
    for (int column = 0; column < 3; ++column) copy3(block->probe_to_world[column], s.probe_to_world[column]);
}

// The box's and the oriented box's block: the box in probe space and the
// rotation back to world orientation.
void set_box_block(const ProbeSpace& s, ProxyStd140* block) {
    *block = ProxyStd140{};
    copy3(block->box_min, s.box_min);
    copy3(block->box_max, s.box_max);
    copy3(block->clamp_min, s.clamp_min);
    copy3(block->clamp_max, s.clamp_max);
    set_probe_to_world(s, block);
}

// LC_PROXY_OBB: the box's fields turned by the probe's orientation about the
// capture point. The turn keeps the capture point where it is, so the box's
// checks hold as they are; the orientation was checked finite and made unit
// by the API.
ProbeSpace obb_space(const Probe& probe) {
    return obb_probe_space(probe.position, probe.box_min, probe.box_max, probe.orientation);
}

// LC_PROXY_SPHERE: a sphere holding the capture point. The one log line
// gives the distance and radius, since "outside" alone says not by how much.
Reason validate_sphere(const lc_probe_desc& d) {
    if (!(d.sphere_radius > 0.0f)) return Reason::format("sphere_radius %g is not above zero", double(d.sphere_radius));
    const glm::dvec3 center(d.sphere_center[0], d.sphere_center[1], d.sphere_center[2]);
    const glm::dvec3 position(d.position[0], d.position[1], d.position[2]);
    const double distance = glm::length(position - center);
    if (distance > double(d.sphere_radius))
        return Reason::format("position (the capture point) is outside the sphere (%g from its centre, radius %g)",
                              distance, double(d.sphere_radius));
    return {};
}
ProbeSpace sphere_space(const Probe& probe) {
    return sphere_probe_space(probe.position, probe.sphere_center, probe.sphere_radius);
}
void set_sphere_block(const ProbeSpace& s, ProxyStd140* block) {
    *block = ProxyStd140{};
    copy3(block->sphere_center, s.sphere_center);
    block->sphere_clamp_radius = float(s.sphere_clamp_radius);
    set_probe_to_world(s, block);
}

}  // namespace

const ProxyShape kProxyShapes[LC_PROXY_COUNT] = {
    // proxy, name, variant bit, GLSL shaded point and lookup, casts cubemap shadows, ..., GLSL hit
    {LC_PROXY_INFINITE, "LC_PROXY_INFINITE", 0, "lc_infinite_shaded_point", "lc_infinite_lookup_direction", false,
     validate_infinite, infinite_space, set_infinite_block},
    {LC_PROXY_BOX, "LC_PROXY_BOX", kVariantLocalBox, "lc_box_proxy_shaded_point", "lc_box_proxy_lookup_direction", true,
     validate_box, box_space, set_box_block, "lc_box_proxy_hit"},
    // The shadow lookup is the axis-aligned box's: an oriented box casts none (yet).
    {LC_PROXY_OBB, "LC_PROXY_OBB", kVariantLocalObb, "lc_obb_proxy_shaded_point", "lc_obb_proxy_lookup_direction",
     false, validate_box, obb_space, set_box_block, "lc_obb_proxy_hit"},
    // Cubemap shadows are the box's alone: a sphere cannot be a light's shadow_probe.
    {LC_PROXY_SPHERE, "LC_PROXY_SPHERE", kVariantLocalSphere, "lc_sphere_proxy_shaded_point",
     "lc_sphere_proxy_lookup_direction", false, validate_sphere, sphere_space, set_sphere_block, "lc_sphere_proxy_hit"},
};

const ProxyShape& proxy_shape(lc_proxy proxy) { return kProxyShapes[proxy]; }

}  // namespace lc::detail
