// lc_probe_*: a cubemap, its capture point and its proxy volume, checked.
#include <cmath>

#include "core/context.h"
#include "math/finite.h"
#include "math/probe_space.h"
#include "render/proxy_shapes.h"

namespace lc::detail {
namespace {

bool finite3(const float* v) { return finite(v, 3); }

// Checks the influence of `d` (a probe whose proxy is sound) and writes it
// into `out`; an empty reason when sound, else why not.
Reason read_influence(const lc_probe_desc& d, Influence* out) {
    const lc_influence& in = d.influence;
    if (unsigned(in.shape) >= LC_INFLUENCE_COUNT) return Reason::format("influence.shape is unknown");
    // Every value finite, whatever the shape, as for the proxy's fields.
    if (!finite3(in.box_min) || !finite3(in.box_max) || !finite3(in.sphere_center) ||
        !std::isfinite(in.sphere_radius) || !finite(in.orientation, 4))
        return Reason::format("influence holds NaN or inf");
    for (float b : in.blend_distance)
        if (!(b >= 0.0f) || !std::isfinite(b))
            return Reason::format("influence.blend_distance is negative, NaN or inf");
    Influence r;
    r.shape = in.shape;
    r.box_min = glm::dvec3(in.box_min[0], in.box_min[1], in.box_min[2]);
    r.box_max = glm::dvec3(in.box_max[0], in.box_max[1], in.box_max[2]);
    r.sphere_center = glm::dvec3(in.sphere_center[0], in.sphere_center[1], in.sphere_center[2]);
    r.sphere_radius = in.sphere_radius;
    for (int face = 0; face < 6; ++face) r.blend_distance[face] = in.blend_distance[face];
    r.priority = in.priority;
    r.interior = in.interior != 0;
    if (r.shape == LC_INFLUENCE_OBB) {
        r.orientation = obb_orientation(in.orientation);
        r.pivot = glm::dvec3(d.position[0], d.position[1], d.position[2]);
    }
    if (r.shape == LC_INFLUENCE_NONE) {
        *out = Influence{};
        return {};
    }
    if (d.proxy == LC_PROXY_INFINITE)
        return Reason::format(
            "an LC_PROXY_INFINITE probe cannot have an influence (a blend's fallback is one instead)");
    if (r.is_box()) {
        const glm::dvec3 extent = r.box_max - r.box_min;
        for (int axis = 0; axis < 3; ++axis) {
            if (!(extent[axis] > 0.0))
                return Reason::format("influence.box_min is not below influence.box_max on every axis");
            if (r.blend_distance[2 * axis] + r.blend_distance[2 * axis + 1] > extent[axis])
                return Reason::format("influence.blend_distance of two opposite faces add up to more than the box");
        }
    } else if (!(r.sphere_radius > 0.0)) {
        return Reason::format("influence.sphere_radius is not above 0");
    } else if (r.blend_distance[0] > r.sphere_radius) {
        return Reason::format("influence.blend_distance[0] is larger than the sphere");
    }
    *out = r;
    return {};
}

// Checks `d` and, if it is sound, writes it into `probe`.
lc_result validate(const lc_context* ctx, const lc_probe_desc& d, const char* call, Probe* probe) {
    const char* label = d.label ? d.label : "probe";
    auto fail = [&](const char* why) {
        ctx->log.error("%s(%s): %s", call, label, why);
        return LC_ERROR_INVALID_ARGUMENT;
    };
    if (!lookup(ctx, ctx->cubemaps, d.cubemap.id, call, "cubemap")) return LC_ERROR_INVALID_HANDLE;
    if (unsigned(d.proxy) >= LC_PROXY_COUNT) return fail("unknown proxy type");
    if (!finite3(d.position)) return fail("position holds NaN or inf");
    const glm::dvec3 position(d.position[0], d.position[1], d.position[2]);
    // Every value finite, as the header says, whatever the proxy: an
    // infinite probe ignores its box, but a NaN there is still a mistake.
    if (!finite3(d.box_min) || !finite3(d.box_max)) return fail("box holds NaN or inf");
    if (!finite(d.orientation, 4)) return fail("orientation holds NaN or inf");
    if (!finite3(d.sphere_center) || !std::isfinite(d.sphere_radius)) return fail("sphere holds NaN or inf");
    // The shape's own fields, checked by its row of the proxy table.
    const ProxyShape& shape = proxy_shape(d.proxy);
    const Reason why = shape.validate(d);
    if (!why.empty()) return fail(why.c_str());
    const bool has_box = shape.variant_bit != 0;  // a local shape: its box is kept (the sphere ignores it)
    const glm::dvec3 box_min = has_box ? glm::dvec3(d.box_min[0], d.box_min[1], d.box_min[2]) : glm::dvec3(0.0);
    const glm::dvec3 box_max = has_box ? glm::dvec3(d.box_max[0], d.box_max[1], d.box_max[2]) : glm::dvec3(0.0);
    if (lc_result r = copy_label(ctx, call, label, &probe->label)) return r;
    probe->cubemap = d.cubemap.id;
    probe->proxy = d.proxy;
    probe->position = position;
    probe->box_min = box_min;
    probe->box_max = box_max;
    probe->orientation = obb_orientation(d.orientation);  // all zero: the identity; read by LC_PROXY_OBB only
    probe->sphere_center = glm::dvec3(d.sphere_center[0], d.sphere_center[1], d.sphere_center[2]);
    probe->sphere_radius = d.sphere_radius;  // read by LC_PROXY_SPHERE only
    const Reason influence_why = read_influence(d, &probe->influence);
    if (!influence_why.empty()) return fail(influence_why.c_str());
    return LC_OK;
}

}  // namespace
}  // namespace lc::detail

using namespace lc::detail;

extern "C" LC_API lc_result lc_probe_create(lc_context* ctx, const lc_probe_desc* desc, lc_probe* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_probe_create", false)) return r;
    HostPtr<Probe> probe;
    if (lc_result r = new_object(ctx, "lc_probe_create", desc->label ? desc->label : "probe", &probe)) return r;
    if (lc_result r = validate(ctx, *desc, "lc_probe_create", probe.get())) return r;
    if (lc_result r = make_room(ctx, ctx->probes, "lc_probe_create", probe->label.c_str(), "probes")) return r;
    out->id = ctx->probes.insert(std::move(probe));
    return LC_OK;
}

extern "C" LC_API lc_result lc_probe_update(lc_context* ctx, lc_probe probe, const lc_probe_desc* desc) {
    if (lc_result r = require_context(ctx, "lc_probe_update")) return r;
    Probe* p = lookup(ctx, ctx->probes, probe.id, "lc_probe_update", "probe");
    if (!p) return LC_ERROR_INVALID_HANDLE;
    if (!desc) {
        ctx->log.error("lc_probe_update: desc is NULL");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    Probe updated;
    if (lc_result r = validate(ctx, *desc, "lc_probe_update", &updated)) return r;
    *p = std::move(updated);  // no allocation: an update lands whole or not at all
    return LC_OK;
}

extern "C" LC_API lc_result lc_probe_destroy(lc_context* ctx, lc_probe probe) {
    return destroy_object(ctx, &lc_context::probes, probe.id, "lc_probe_destroy", "probe");
}
