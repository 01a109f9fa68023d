// lc_probe_*: a cubemap, its capture point and its proxy volume, checked.
#include <cmath>

#include "core/context.h"
#include "math/finite.h"
#include "math/probe_space.h"
#include "render/proxy_shapes.h"

namespace lc::detail {
namespace {

bool finite3(const float* v) { return finite(v, 3); }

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
    // The shape's own fields, checked by its row of the proxy table.
    const ProxyShape& shape = proxy_shape(d.proxy);
    const std::string why = shape.validate(d);
    if (!why.empty()) return fail(why.c_str());
    const bool has_box = shape.variant_bit != 0;  // the fields every local shape reads
    const glm::dvec3 box_min = has_box ? glm::dvec3(d.box_min[0], d.box_min[1], d.box_min[2]) : glm::dvec3(0.0);
    const glm::dvec3 box_max = has_box ? glm::dvec3(d.box_max[0], d.box_max[1], d.box_max[2]) : glm::dvec3(0.0);
    probe->label = label;
    probe->cubemap = d.cubemap.id;
    probe->proxy = d.proxy;
    probe->position = position;
    probe->box_min = box_min;
    probe->box_max = box_max;
    probe->orientation = obb_orientation(d.orientation);  // all zero: the identity; read by LC_PROXY_OBB only
    return LC_OK;
}

}  // namespace
}  // namespace lc::detail

using namespace lc::detail;

extern "C" LC_API lc_result lc_probe_create(lc_context* ctx, const lc_probe_desc* desc, lc_probe* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_probe_create", false)) return r;
    auto probe = std::make_unique<Probe>();
    if (lc_result r = validate(ctx, *desc, "lc_probe_create", probe.get())) return r;
    if (!pool_has_room(ctx, ctx->probes, "lc_probe_create", probe->label.c_str(), "probes"))
        return LC_ERROR_LIMIT_REACHED;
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
    *p = updated;
    return LC_OK;
}

extern "C" LC_API lc_result lc_probe_destroy(lc_context* ctx, lc_probe probe) {
    return destroy_object(ctx, &lc_context::probes, probe.id, "lc_probe_destroy", "probe");
}
