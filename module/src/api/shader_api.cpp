// The correction in the host's own shaders: the GLSL library's text, and the
// values its functions take for one probe, one light's cubemap shadows or a
// blend of probes, computed as the module's draws compute them
// (render/proxy_shapes.cpp's rows, render/draw.h's cubemap_shadow_params and
// blend_shader_params; double until the last step).
#include <algorithm>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

#include "core/context.h"
#include "math/finite.h"
#include "render/draw.h"
#include "render/probe_blending.h"
#include "render/proxy_shapes.h"
#include "shaders/shader_library.h"
#include "shaders/uniform_blocks.h"

using namespace lc::detail;

static_assert(sizeof(lc_probe_shader_params) == 208 && offsetof(lc_probe_shader_params, camera) == 64 &&
                  offsetof(lc_probe_shader_params, proxy) == 80,
              "lc_probe_shader_params is the std140 block { mat4; vec4; lc_proxy; }");
static_assert(sizeof(lc_blend_slot_params) == sizeof(BlendSlotStd140) &&
                  offsetof(lc_blend_slot_params, probe_offset) == offsetof(BlendSlotStd140, probe_offset) &&
                  offsetof(lc_blend_slot_params, inv_blend_high) == offsetof(BlendSlotStd140, inv_blend_high) &&
                  offsetof(lc_blend_slot_params, influence_rotation) == offsetof(BlendSlotStd140, influence_rotation) &&
                  offsetof(lc_blend_slot_params, sphere_proxy) == offsetof(BlendSlotStd140, sphere_proxy),
              "lc_blend_slot_params is BlendSlotStd140, the GLSL struct lc_blend_slot");
static_assert(sizeof(lc_blend_shader_params) == 64 + LC_MAX_BLENDED_PROBES * 272 &&
                  offsetof(lc_blend_shader_params, slot) == 64,
              "lc_blend_shader_params is the std140 block { mat4; lc_blend_slot[4]; }");

extern "C" LC_API const char* lc_shader_library_source(void) { return kHostLibrarySource; }

extern "C" LC_API lc_result lc_probe_get_shader_params(lc_context* ctx, lc_probe probe, const float model[16],
                                                       const float camera_position[3], lc_probe_shader_params* out) {
    const char* call = "lc_probe_get_shader_params";
    if (lc_result r = require_context(ctx, call)) return r;
    if (!out || !camera_position) {
        ctx->log.error("%s: %s is NULL", call, out ? "camera_position" : "out");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const Probe* p = lookup(ctx, ctx->probes, probe.id, call, "probe");
    if (!p) return LC_ERROR_INVALID_HANDLE;
    if ((model && !finite(model, 16)) || !finite(camera_position, 3)) {
        ctx->log.error("%s: model or camera_position holds NaN or inf", call);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const glm::dmat4 object = model_or_identity(model);
    const ProxyShape& shape = proxy_shape(p->proxy);
    const ProbeSpace space = shape.space(*p);
    const glm::mat4 model_to_probe(space.world_to_probe * object);
    std::memcpy(out->model_to_probe, glm::value_ptr(model_to_probe), sizeof out->model_to_probe);
    const glm::dvec3 camera = space.to_probe(glm::dvec3(camera_position[0], camera_position[1], camera_position[2]));
    for (int i = 0; i < 3; ++i) out->camera[i] = float(camera[i]);
    out->camera[3] = 1.0f;
    shape.set_block(space, &out->proxy);
    return LC_OK;
}

extern "C" LC_API lc_result lc_light_get_shader_params(lc_context* ctx, lc_light light, const float model[16],
                                                       lc_light_shader_params* out) {
    const char* call = "lc_light_get_shader_params";
    if (lc_result r = require_context(ctx, call)) return r;
    if (!out) {
        ctx->log.error("%s: out is NULL", call);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const Light* l = lookup(ctx, ctx->lights, light.id, call, "light");
    if (!l) return LC_ERROR_INVALID_HANDLE;
    if (model && !finite(model, 16)) {
        ctx->log.error("%s: model holds NaN or inf", call);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (!l->shadow_probe) {
        ctx->log.error("%s: light '%s' has no shadow_probe (no cubemap shadows)", call, l->label.c_str());
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const Probe* probe = lookup(ctx, ctx->probes, l->shadow_probe, call, "probe (the light's shadow_probe)");
    if (!probe) return LC_ERROR_INVALID_HANDLE;
    if (!proxy_shape(probe->proxy).casts_cubemap_shadows) {
        ctx->log.error("%s: light '%s': its shadow probe '%s' is no longer an LC_PROXY_BOX probe", call,
                       l->label.c_str(), probe->label.c_str());
        return LC_ERROR_INVALID_ARGUMENT;
    }
    const Cubemap* cubemap = lookup(ctx, ctx->cubemaps, probe->cubemap, call, "cubemap (the shadow probe's)");
    if (!cubemap) return LC_ERROR_INVALID_HANDLE;
    *out = cubemap_shadow_params(*l, *probe, *cubemap, model_or_identity(model));
    if (cubemap->pending()) out->weight = 0.0f;  // LC_BAKE_DEFERRED, not baked yet: no cubemap shadows
    return LC_OK;
}

extern "C" LC_API lc_result lc_blend_get_shader_params(lc_context* ctx, const lc_probe* probes, uint32_t probe_count,
                                                       const float model[16], float roughness,
                                                       lc_blend_shader_params* out,
                                                       lc_probe slot_probes[LC_MAX_BLENDED_PROBES]) {
    const char* call = "lc_blend_get_shader_params";
    if (lc_result r = require_context(ctx, call)) return r;
    if (!probes || !out || !slot_probes) {
        ctx->log.error("%s: %s is NULL", call, !probes ? "probes" : !out ? "out" : "slot_probes");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (probe_count == 0 || probe_count > LC_MAX_BLENDED_PROBES) {
        ctx->log.error("%s: probe_count %u is not 1..%d", call, probe_count, LC_MAX_BLENDED_PROBES);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if ((model && !finite(model, 16)) || !(roughness >= 0.0f && roughness <= 1.0f)) {
        ctx->log.error("%s: %s", call,
                       model && !finite(model, 16) ? "model holds NaN or inf" : "roughness is outside [0, 1]");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    // Offered as lc_draw offers its blend_probes, with no bounds: every one
    // is taken, in blend order.
    BlendSelection selection;
    const Probe* given[LC_MAX_BLENDED_PROBES] = {};
    for (uint32_t k = 0; k < probe_count; ++k) {
        const Probe* p = given[k] = lookup(ctx, ctx->probes, probes[k].id, call, "probe");
        if (!p) return LC_ERROR_INVALID_HANDLE;
        if (p->influence.shape == LC_INFLUENCE_NONE || selection.holds(p)) {
            ctx->log.error("%s: probes[%u] ('%s') %s", call, k, p->label.c_str(),
                           selection.holds(p) ? "is given twice" : "has no influence");
            return LC_ERROR_INVALID_ARGUMENT;
        }
        if (!probe_pending(ctx, *p)) offer_blend_probe(p, nullptr, &selection);
    }
    const Cubemap* cubemaps[LC_MAX_BLENDED_PROBES] = {};
    for (int k = 0; k < selection.count; ++k) {
        cubemaps[k] = lookup(ctx, ctx->cubemaps, selection.probes[k]->cubemap, call, "cubemap (a probe's)");
        if (!cubemaps[k]) return LC_ERROR_INVALID_HANDLE;
    }
    *out = blend_shader_params(selection.probes, cubemaps, selection.count, roughness, model_or_identity(model));
    for (int k = 0; k < LC_MAX_BLENDED_PROBES; ++k) {
        const Probe* const* at =
            std::find(given, given + probe_count, k < selection.count ? selection.probes[k] : nullptr);
        slot_probes[k] = k < selection.count ? probes[at - given] : lc_probe{0};
    }
    return LC_OK;
}
