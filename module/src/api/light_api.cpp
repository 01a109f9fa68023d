// lc_light_*: point lights, their cubemap-shadow settings and their shadow
// maps for dynamic casters: argument checks, then the settings or the pass.
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "core/context.h"
#include "math/finite.h"
#include "render/proxy_shapes.h"
#include "render/shadow_map.h"

namespace lc::detail {
namespace {

constexpr uint32_t kLightFlags = LC_LIGHT_EXPLICIT_COLOR | LC_LIGHT_EXPLICIT_INTENSITY |
                                 LC_LIGHT_EXPLICIT_SHADOW_MAP_BIAS | LC_LIGHT_EXPLICIT_SHADOW_MAP_SLOPE_BIAS;

// Checks the host's `desc` with its defaults filled in and, if it is sound,
// writes its settings into `light` (not its GL objects).
lc_result validate(const lc_context* ctx, const lc_light_desc& desc, const char* call, Light* light) {
    const lc_light_desc d = light_desc_defaults(desc);
    const char* label = d.label;
    auto fail = [&](const char* why) {
        ctx->log.error("%s(%s): %s", call, label, why);
        return LC_ERROR_INVALID_ARGUMENT;
    };
    if (d.flags & ~kLightFlags) return fail("flags holds bits that are no lc_light_flags");
    if (!finite(d.position, 3)) return fail("position holds NaN or inf");
    for (float c : d.color)
        if (!(c >= 0.0f && c <= 1.0f)) return fail("color is outside [0, 1] (or NaN)");
    if (!(d.intensity >= 0.0f) || !std::isfinite(d.intensity)) return fail("intensity is negative, NaN or inf");
    if (!(d.softness >= 0.0f) || !std::isfinite(d.softness)) return fail("softness is negative, NaN or inf");
    if (!(d.radius >= 0.0f) || !std::isfinite(d.radius)) return fail("radius is negative, NaN or inf");
    if (d.shadow_lod & ~uint32_t(LC_SHADOW_LOD_PER_VERTEX | LC_SHADOW_LOD_NEAREST_LEVEL))
        return fail("shadow_lod holds bits that are no lc_shadow_lod");
    if (d.shadow_map_size != 0 && (d.shadow_map_size < 16 || d.shadow_map_size > 4096))
        return fail("shadow_map_size is neither 0 nor in 16..4096");
    if (d.shadow_map_taps != 1 && d.shadow_map_taps != 4 && d.shadow_map_taps != 16)
        return fail("shadow_map_taps is not 0, 1, 4 or 16");
    if (!std::isfinite(d.shadow_map_bias) || !std::isfinite(d.shadow_map_slope_bias))
        return fail("a shadow map bias is NaN or inf");
    if (d.shadow_probe.id) {
        const Probe* probe = lookup(ctx, ctx->probes, d.shadow_probe.id, call, "probe (shadow_probe)");
        if (!probe) return LC_ERROR_INVALID_HANDLE;
        if (!proxy_shape(probe->proxy).casts_cubemap_shadows)
            return fail("shadow_probe is not an LC_PROXY_BOX probe");  // the only shape that casts them
    }
    if (lc_result r = copy_label(ctx, call, label, &light->label)) return r;
    light->position = glm::dvec3(d.position[0], d.position[1], d.position[2]);
    light->radiance = glm::make_vec3(d.color) * d.intensity;
    light->shadow_probe = d.shadow_probe.id;
    light->softness = d.softness;
    light->radius = d.radius;
    light->shadow_lod = d.shadow_lod;
    light->shadow_map_size = d.shadow_map_size;
    light->shadow_map_taps = d.shadow_map_taps;
    light->shadow_map_bias = d.shadow_map_bias;
    light->shadow_map_slope_bias = d.shadow_map_slope_bias;
    return LC_OK;
}

// Makes a light's shadow map, logging why it could not.
lc_result make_shadow_map(lc_context* ctx, Light* light, const char* call) {
    auto saved = ctx->guard(call, kStateTextures | kStateFramebuffer | kStatePixelStore, 1,
                            lc_context::kGuardWatchesOutOfMemory);
    if (light->upload(ctx->gl)) return LC_OK;
    ctx->log.error("%s(%s): could not make a %u^2 depth shadow map (out of memory or no depth-renderable format)", call,
                   light->label.c_str(), light->shadow_map_size);
    return LC_ERROR_OUT_OF_MEMORY;
}

}  // namespace
}  // namespace lc::detail

using namespace lc::detail;

extern "C" LC_API lc_result lc_light_create(lc_context* ctx, const lc_light_desc* desc, lc_light* out) {
    if (lc_result r = begin_create(ctx, desc, out, "lc_light_create", desc && desc->shadow_map_size)) return r;
    HostPtr<Light> light;
    if (lc_result r = new_object(ctx, "lc_light_create", desc->label ? desc->label : "light", &light)) return r;
    if (lc_result r = validate(ctx, *desc, "lc_light_create", light.get())) return r;
    if (lc_result r = make_room(ctx, ctx->lights, "lc_light_create", light->label.c_str(), "lights")) return r;
    if (light->shadow_map_size)
        if (lc_result r = make_shadow_map(ctx, light.get(), "lc_light_create")) return r;
    ctx->check_gl_errors("lc_light_create");
    out->id = ctx->lights.insert(std::move(light));
    return LC_OK;
}

extern "C" LC_API lc_result lc_light_update(lc_context* ctx, lc_light light, const lc_light_desc* desc) {
    if (lc_result r = require_context(ctx, "lc_light_update")) return r;
    Light* l = lookup(ctx, ctx->lights, light.id, "lc_light_update", "light");
    if (!l) return LC_ERROR_INVALID_HANDLE;
    if (!desc) {
        ctx->log.error("lc_light_update: desc is NULL");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    Light updated;
    if (lc_result r = validate(ctx, *desc, "lc_light_update", &updated)) return r;
    if (updated.shadow_map_size != l->shadow_map_size) {
        if (lc_result r = require_current(ctx, "lc_light_update")) return r;
        if (updated.shadow_map_size)
            if (lc_result r = make_shadow_map(ctx, &updated, "lc_light_update")) return r;
        l->destroy_gl(ctx->gl);
    } else {
        // Same map: keep its GL objects and what was rendered into it.
        updated.depth_texture = l->depth_texture;
        updated.framebuffer = l->framebuffer;
        updated.shadow_map_filled = l->shadow_map_filled;
        updated.world_to_light_clip = l->world_to_light_clip;
    }
    updated.warned_no_frustum = l->warned_no_frustum;
    *l = std::move(updated);  // no allocation: an update lands whole or not at all
    return LC_OK;
}

extern "C" LC_API lc_result lc_light_set_position(lc_context* ctx, lc_light light, const float position[3]) {
    if (lc_result r = require_context(ctx, "lc_light_set_position")) return r;
    Light* l = lookup(ctx, ctx->lights, light.id, "lc_light_set_position", "light");
    if (!l) return LC_ERROR_INVALID_HANDLE;
    if (!position || !finite(position, 3)) {
        ctx->log.error("lc_light_set_position(%s): position is NULL or holds NaN or inf", l->label.c_str());
        return LC_ERROR_INVALID_ARGUMENT;
    }
    l->position = glm::dvec3(position[0], position[1], position[2]);
    return LC_OK;
}

extern "C" LC_API lc_result lc_light_destroy(lc_context* ctx, lc_light light) {
    return destroy_object(ctx, &lc_context::lights, light.id, "lc_light_destroy", "light");
}

extern "C" LC_API lc_result lc_light_shadow_map_texture(lc_context* ctx, lc_light light, uint32_t* out_gl_texture) {
    if (lc_result r = require_context(ctx, "lc_light_shadow_map_texture")) return r;
    const Light* l = lookup(ctx, ctx->lights, light.id, "lc_light_shadow_map_texture", "light");
    if (!l) return LC_ERROR_INVALID_HANDLE;
    if (!out_gl_texture) {
        ctx->log.error("lc_light_shadow_map_texture: out_gl_texture is NULL");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    *out_gl_texture = l->depth_texture;
    return LC_OK;
}

extern "C" LC_API lc_result lc_light_render_shadow_map(lc_context* ctx, lc_light light, const lc_shadow_caster* casters,
                                                       uint32_t caster_count) {
    const char* call = "lc_light_render_shadow_map";
    if (lc_result r = require_current(ctx, call)) return r;
    Light* l = lookup(ctx, ctx->lights, light.id, call, "light");
    if (!l) return LC_ERROR_INVALID_HANDLE;
    if (!l->shadow_map_size) {
        ctx->log.error("%s(%s): the light has no shadow map (shadow_map_size 0)", call, l->label.c_str());
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (caster_count && !casters) {
        ctx->log.error("%s(%s): casters is NULL with caster_count %u", call, l->label.c_str(), caster_count);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    for (uint32_t i = 0; i < caster_count; ++i) {
        if (!lookup(ctx, ctx->meshes, casters[i].mesh.id, call, "mesh (caster)")) return LC_ERROR_INVALID_HANDLE;
        if (!finite(casters[i].model, 16)) {
            ctx->log.error("%s(%s): caster %u's model matrix holds NaN or inf", call, l->label.c_str(), i);
            return LC_ERROR_INVALID_ARGUMENT;
        }
    }
    return render_shadow_map(ctx, l, casters, caster_count);
}
