// lc_draw's pipeline: resolve (checks and lookups), variant_key (pure),
// apply (GL). See draw.h.
#include "render/draw.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/context.h"
#include "gl/gl_formats.h"
#include "math/finite.h"
#include "math/glossy_lobe.h"
#include "math/probe_space.h"
#include "render/back_faces.h"
#include "render/probe_blending.h"
#include "render/proxy_shapes.h"
#include "shaders/uniform_blocks.h"

namespace lc::detail {
namespace {

// Solid glass and dispersion (lc_material.solid, thickness, dispersion).
template <typename Fail>
lc_result validate_glass(const lc_material& m, lc_light light, const Fail& fail) {
    if (unsigned(m.solid) >= LC_SOLID_COUNT) return fail("material.solid is unknown");
    const bool thick = m.solid != LC_SOLID_NONE;  // every solid model needs one
    if (thick && !(m.thickness > 0.0f && std::isfinite(m.thickness)))
        return fail("material.thickness is not positive and finite (a material.solid needs it)");
    if (!thick && m.thickness != 0.0f) return fail("material.thickness is set but material.solid takes none");
    if (!(m.dispersion >= 0.0f && m.dispersion <= 10.0f)) return fail("material.dispersion is outside [0, 10]");
    const bool glass = m.solid != LC_SOLID_NONE || m.dispersion > 0.0f;
    if (glass && m.ior == 0.0f) return fail("material.solid or dispersion is set without an ior");
    if (glass && m.correction == LC_CORRECTION_PER_VERTEX)
        return fail("material.solid and dispersion are corrected per fragment: not with LC_CORRECTION_PER_VERTEX");
    if (glass && m.blending != LC_BLENDING_NONE)
        return fail("material.solid and dispersion read one probe: not with LC_BLENDING_INFLUENCES");
    if (glass && light.id) return fail("material.solid and dispersion are glass, which has no diffuse term: no light");
    return LC_OK;
}

lc_result validate(const lc_context* ctx, const lc_draw_desc& d) {
    auto fail = [&](const char* why) {
        ctx->log.error("lc_draw: %s", why);
        return LC_ERROR_INVALID_ARGUMENT;
    };
    if (!finite(d.model, 16)) return fail("model matrix holds NaN or inf");
    if (!finite(d.view_projection, 16)) return fail("view_projection holds NaN or inf");
    if (all_zero(d.view_projection, 16)) return fail("view_projection is all zero");
    if (!finite(d.camera_position, 3)) return fail("camera_position holds NaN or inf");
    const lc_material& m = d.material;
    for (float c : m.base_color)
        if (!(c >= 0.0f && c <= 1.0f)) return fail("material.base_color is outside [0, 1] (or NaN)");
    if (!(m.reflectivity >= 0.0f && m.reflectivity <= 1.0f)) return fail("material.reflectivity is outside [0, 1]");
    if (!(m.roughness >= 0.0f && m.roughness <= 1.0f)) return fail("material.roughness is outside [0, 1]");
    if (!(m.transparency >= 0.0f && m.transparency <= 1.0f)) return fail("material.transparency is outside [0, 1]");
    if (!(m.ior == 0.0f || (m.ior >= 0.25f && m.ior <= 4.0f)))
        return fail("material.ior is neither 0 nor in [0.25, 4]");
    if (unsigned(m.fresnel) >= LC_FRESNEL_COUNT) return fail("material.fresnel is unknown");
    if (unsigned(m.correction) >= LC_CORRECTION_COUNT) return fail("material.correction is unknown");
    if (unsigned(m.blending) >= LC_BLENDING_COUNT) return fail("material.blending is unknown");
    if (unsigned(m.glossy) >= LC_GLOSSY_COUNT) return fail("material.glossy is unknown");
    if (lc_result e = validate_glass(m, d.light, fail)) return e;
    const lc_host_geometry& g = d.host_geometry;
    if ((d.mesh.id != 0) == (g.vertex_array != 0)) return fail("give exactly one of mesh and host_geometry");
    if (g.vertex_array) {
        if (g.count == 0 || g.count % 3) return fail("host_geometry.count is not a positive multiple of 3");
        if (g.index_type != LC_INDEX_NONE && !gl_index_type(g.index_type).size)
            return fail("host_geometry.index_type is unknown");
    }
    for (float a : d.ambient)
        if (!(a >= 0.0f) || !std::isfinite(a)) return fail("ambient is negative, NaN or inf");
    if (d.shadows & ~uint32_t(LC_SHADOWS_NO_CUBEMAP | LC_SHADOWS_NO_SHADOW_MAP))
        return fail("shadows has unknown flags");
    return LC_OK;
}

// The live object behind a handle, or nullptr after logging why not (unless `quiet`).
template <typename T>
const T* find(const lc_context* ctx, const HandlePool<T>& pool, uint32_t id, bool quiet, const char* call,
              const char* kind) {
    return quiet ? pool.get(id) : lookup(ctx, pool, id, call, kind);
}

// The live cubemap of a probe, or nullptr after logging why not (unless
// `quiet`); nullptr with *error LC_OK for a pending one (LC_BAKE_DEFERRED),
// which the draw leaves out.
const Cubemap* probe_cubemap(const lc_context* ctx, const DrawOptions& options, const Probe& probe, bool quiet,
                             const char* what, lc_result* error) {
    const Cubemap* cubemap = find(ctx, ctx->cubemaps, probe.cubemap, quiet, what, "cubemap");
    if (!cubemap) {
        *error = LC_ERROR_INVALID_HANDLE;
        return nullptr;
    }
    *error = LC_OK;
    if (cubemap->pending()) return options.pending_as_baked ? cubemap : nullptr;  // lc_prepare: the variant it needs
    if (!cubemap->texture) {
        if (!quiet) {
            const char* what_it_is = cubemap->imported       ? "imported"
                                     : cubemap->baked_on_gpu ? "GPU-baked (LC_BAKE_ON_GPU, no CPU copy)"
                                                             : "LC_CUBEMAP_NO_CPU_COPY";
            const char* remedy = cubemap->imported       ? "lc_cubemap_set_import()"
                                 : cubemap->baked_on_gpu ? "lc_cubemap_update_begin() and _step() to bake it again"
                                                         : "lc_cubemap_resupply() with its pixels";
            ctx->log.error("lc_draw: %s cubemap '%s' has no texture since the context loss; call %s", what_it_is,
                           cubemap->label.c_str(), remedy);
        }
        *error = LC_ERROR_CONTEXT_LOST;
        return nullptr;
    }
    return cubemap;
}

}  // namespace

bool probe_pending(const lc_context* ctx, const Probe& probe) {
    const Cubemap* cubemap = ctx->cubemaps.get(probe.cubemap);
    return cubemap && cubemap->pending();
}

namespace {

// std140 wants vec3s and matrix columns as whole vec4s; these copy into them.
void copy3(float* out, glm::dvec3 v) {
    out[0] = float(v.x);
    out[1] = float(v.y);
    out[2] = float(v.z);
}
void copy_mat4(float* out, const glm::dmat4& m) {
    const glm::mat4 rounded(m);  // built in double, rounded once
    std::memcpy(out, glm::value_ptr(rounded), sizeof(float) * 16);
}

// Object to the blend space: world less its origin, over its scale.
glm::dmat4 model_to_blend(const BlendSpace& space, const glm::dmat4& model) {
    return glm::scale(glm::dmat4(1.0), glm::dvec3(1.0 / space.scale)) * glm::translate(glm::dmat4(1.0), -space.origin) *
           model;
}

// The one place a draw's model matrix is made: object (as stored) to world, in double.
glm::dmat4 model_matrix(const ResolvedDraw& d) {
    return d.mesh ? d.mesh->model_matrix(d.desc.model) : model_or_identity(d.desc.model);
}

// The transforms and spaces every block below is built from, computed once per draw.
struct DrawSpaces {
    glm::dmat4 model{1.0};
    glm::dvec3 camera{0.0};
    ProbeSpace environment;  // the environment probe's (identity without one)
    BlendSpace blend;        // the blended probes' (LC_BLEND)
    // World to the environment probe's orientation: the identity but for an
    // oriented box, whose lookups take the view ray in the box's frame (the
    // ray turned with the point; the lookup is turned back in the shader).
    glm::dmat3 world_to_probe_orientation() const { return glm::transpose(environment.probe_to_world); }
};

// Object normals to the environment probe's orientation.
glm::mat3 normal_matrix(const DrawSpaces& s) {
    return glm::mat3(s.world_to_probe_orientation() * glm::transpose(glm::inverse(glm::dmat3(s.model))));
}

// One function per uniform block: the block's values for a draw.
LcObjectBlock object_block(const ResolvedDraw& d, const DrawSpaces& s) {
    LcObjectBlock b{};
    copy_mat4(b.model_view_projection, glm::dmat4(glm::make_mat4(d.desc.view_projection)) * s.model);
    copy_mat4(b.model_to_blend, model_to_blend(s.blend, s.model));
    const glm::dmat3 orient = s.world_to_probe_orientation();
    copy_mat4(b.model_to_camera, glm::dmat4(orient) * glm::translate(glm::dmat4(1.0), -s.camera) * s.model);
    copy_mat4(b.model_to_probe, s.environment.world_to_probe * s.model);
    const glm::mat3 normals = normal_matrix(s);
    for (int column = 0; column < 3; ++column) copy3(b.normal_matrix[column], normals[column]);
    return b;
}

LcMaterialBlock material_block(const ResolvedDraw& d) {
    LcMaterialBlock b{};
    std::memcpy(b.base_color, d.desc.material.base_color, sizeof b.base_color);
    b.alpha = 1.0f - d.desc.material.transparency;
    return b;
}

// The LOD the material's roughness reads a cubemap at (GGX's lobe, glossy_lobe.h); *unclamped, if given, the
// same before the clamp to the chain.
float material_lod(const lc_material& m, const Cubemap& cubemap, float* unclamped = nullptr) {
    return roughness_lod(m.roughness, cubemap.size, cubemap.mip_levels, unclamped);
}

LcEnvironmentBlock environment_block(const ResolvedDraw& d, const DrawSpaces& s) {
    const lc_material& m = d.desc.material;
    LcEnvironmentBlock b{};
    // A blending draw without a fallback has no probe here: the zero block.
    if (d.probe) proxy_shape(d.probe->proxy).set_block(s.environment, &b.proxy);
    b.reflectivity = m.reflectivity;
    if (d.cubemap) {
        b.lod = material_lod(m, *d.cubemap, &b.base_lod);
        b.max_lod = float(d.cubemap->mip_levels - 1);
    }
    b.ior = m.ior;
    // In probe units, as the shaded point the solid's exit is found from.
    b.thickness = float(double(m.thickness) / s.environment.largest_half_extent);
    b.dispersion_spread = dispersion_half_spread(m.ior, m.dispersion);
    if (m.solid == LC_SOLID_BACK_FACES) {
        // Camera-relative points in the probe's axes (as v_view_direction) to clip space, in double.
        copy_mat4(b.camera_to_clip, glm::dmat4(glm::make_mat4(d.desc.view_projection)) *
                                        glm::translate(glm::dmat4(1.0), s.camera) *
                                        glm::dmat4(s.environment.probe_to_world));
        b.probe_units_per_world = float(1.0 / s.environment.largest_half_extent);
        b.march_length = m.thickness;
    }
    b.debug_output = d.options.debug_output;
    return b;
}

LcBlendBlock blend_block(const ResolvedDraw& d, const DrawSpaces& s) {
    const lc_blend_shader_params params =
        blend_shader_params(d.blend_probes, d.blend_cubemaps, d.blend_count, d.desc.material.roughness, s.model);
    LcBlendBlock b{};
    static_assert(sizeof b.slot == sizeof params.slot, "LcBlend's slots are lc_blend_shader_params' slots");
    std::memcpy(b.slot, params.slot, sizeof b.slot);
    b.fallback = d.probe ? 1.0f : 0.0f;
    return b;
}

LcLightBlock light_block(const ResolvedDraw& d, const DrawSpaces& s) {
    LcLightBlock b{};
    copy3(b.light_from_camera, s.world_to_probe_orientation() * (d.light->position - s.camera));
    copy3(b.color, d.light->radiance);
    copy3(b.ambient, glm::make_vec3(d.desc.ambient));
    return b;
}

LcCubemapShadowBlock cubemap_shadow_block(const ResolvedDraw& d, const DrawSpaces& s) {
    return cubemap_shadow_params(*d.light, *d.shadow_probe, *d.shadow_cubemap, s.model);
}

LcShadowMapBlock shadow_map_block(const ResolvedDraw& d, const DrawSpaces& s) {
    LcShadowMapBlock b{};
    copy_mat4(b.model_to_light_clip, d.light->world_to_light_clip * s.model);
    b.texel[0] = b.texel[1] = 1.0f / float(d.light->shadow_map_size);
    return b;
}

void bind_texture(const GlApi& gl, int unit, GLenum target, GLuint texture) {
    gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
    gl.BindTexture(target, texture);
    gl.BindSampler(GLuint(unit), 0);  // the texture's own filtering, not a host sampler's
}

}  // namespace

namespace {

bool inside(const Probe& probe, glm::dvec3 p) {
    return glm::all(glm::greaterThan(p, probe.box_min)) && glm::all(glm::lessThan(p, probe.box_max));
}

}  // namespace

lc_light_shader_params cubemap_shadow_params(const Light& light, const Probe& shadow_probe,
                                             const Cubemap& shadow_cubemap, const glm::dmat4& model) {
    const ProxyShape& shape = proxy_shape(shadow_probe.proxy);
    const ProbeSpace space = shape.space(shadow_probe);
    lc_light_shader_params b{};
    copy_mat4(b.model_to_shadow_probe, space.world_to_probe * model);
    shape.set_block(space, &b.proxy);
    copy3(b.light, glm::dvec3(space.world_to_probe * glm::dvec4(light.position, 1.0)));
    b.softness = light.softness;
    b.light_radius = float(light.radius / space.largest_half_extent);
    b.lod_scale = float(shadow_cubemap.size) / (2.0f * LC_FILTERED_LOD_ANGLE);
    b.max_lod = float(shadow_cubemap.mip_levels - 1);
    // A light inside the box has no opening between it and the shaded
    // point for the cubemap to record: the technique does not apply.
    b.weight = inside(shadow_probe, light.position) ? 0.0f : 1.0f;
    b.nearest_level = (light.shadow_lod & LC_SHADOW_LOD_NEAREST_LEVEL) ? 1.0f : 0.0f;
    return b;
}

lc_blend_shader_params blend_shader_params(const Probe* const* probes, const Cubemap* const* cubemaps, int count,
                                           float roughness, const glm::dmat4& model) {
    lc_blend_shader_params out{};
    const BlendSpace space = blend_space(probes, count);
    copy_mat4(out.model_to_blend, model_to_blend(space, model));
    for (int k = 0; k < count; ++k) {
        const Probe& probe = *probes[k];
        const ProxyShape& shape = proxy_shape(probe.proxy);
        const ProbeSpace probe_space = shape.space(probe);
        BlendSlotStd140 slot{};
        shape.set_block(probe_space, &slot.proxy);
        // probe point = turn^T (world - capture) / extent, world = blend * scale + origin:
        // turn^T (blend * probe_scale) + the origin's probe point (the turn, the proxy's probe_to_world).
        copy3(slot.probe_offset, probe_space.to_probe(space.origin));
        slot.probe_scale = float(space.scale / probe_space.largest_half_extent);
        const InfluenceFrame f = influence_frame(probe.influence, space);
        for (int column = 0; column < 3; ++column) copy3(slot.influence_rotation[column], f.rotation[column]);
        slot.sphere_proxy = probe.proxy == LC_PROXY_SPHERE ? 1.0f : 0.0f;
        copy3(slot.influence_offset, f.offset);
        slot.influence_scale = float(f.scale);
        copy3(slot.half_extent, f.half_extent);
        slot.sphere = f.sphere ? 1.0f : 0.0f;
        copy3(slot.inv_blend_low, f.inv_blend_low);
        slot.interior = f.interior ? 1.0f : 0.0f;
        copy3(slot.inv_blend_high, f.inv_blend_high);
        slot.lod = roughness_lod(roughness, cubemaps[k]->size, cubemaps[k]->mip_levels);
        static_assert(sizeof slot == sizeof out.slot[k], "lc_blend_slot_params is BlendSlotStd140");
        std::memcpy(&out.slot[k], &slot, sizeof slot);
    }
    return out;
}

lc_draw_desc draw_desc_defaults(const lc_draw_desc& desc) {
    lc_draw_desc d = desc;
    if (all_zero(d.model, 16))
        for (int i = 0; i < 4; ++i) d.model[i * 5] = 1.0f;
    // lc_material: no zero stands for anything else (0 reflectivity, ior,
    // roughness, transparency, fresnel and correction are what they say).
    return d;
}

namespace {

// LC_BLENDING_INFLUENCES: which probes the draw reads, into `r` (whose
// `probe` is the material's environment, the fallback, on entry).
lc_result resolve_blending(const lc_context* ctx, bool quiet, ResolvedDraw* out) {
    ResolvedDraw& r = *out;
    const lc_draw_desc& d = r.desc;
    auto fail = [&](lc_result error, const char* why) {
        if (!quiet) ctx->log.error("lc_draw: %s", why);
        return error;
    };
    if (r.probe && r.probe->proxy != LC_PROXY_INFINITE)
        return fail(LC_ERROR_INVALID_ARGUMENT,
                    "material.environment, the fallback of a blending draw, is not an LC_PROXY_INFINITE probe");
    const Probe* listed[LC_MAX_BLENDED_PROBES];
    int listed_count = 0;
    for (int k = 0; k < LC_MAX_BLENDED_PROBES; ++k) {
        if (!d.blend_probes[k].id) continue;
        const Probe* p = find(ctx, ctx->probes, d.blend_probes[k].id, quiet, "lc_draw (blend_probes)", "probe");
        if (!p) return LC_ERROR_INVALID_HANDLE;
        if (p->influence.shape == LC_INFLUENCE_NONE)
            return fail(LC_ERROR_INVALID_ARGUMENT, "a probe of blend_probes has no influence");
        if (std::find(listed, listed + listed_count, p) != listed + listed_count)
            return fail(LC_ERROR_INVALID_ARGUMENT, "blend_probes names a probe twice");
        listed[listed_count++] = p;
    }
    if (!listed_count && !r.mesh)
        return fail(LC_ERROR_INVALID_ARGUMENT, "blending host_geometry needs blend_probes (no bounds)");
    // The candidates: the list, or every registered probe (those without an influence are passed over).
    auto for_each_candidate = [&](auto&& visit) {
        if (listed_count)
            std::for_each(listed, listed + listed_count, visit);
        else
            ctx->probes.for_each([&](const Probe& p) { visit(&p); });
    };
    WorldSphere sphere;
    glm::dvec3 corners[8];
    if (r.mesh) {
        const glm::dmat4 model = model_matrix(r);
        sphere = r.mesh->world_bounds(model);
        r.mesh->world_box_corners(model, corners);
    }
    const WorldSphere* bounds = r.mesh ? &sphere : nullptr;
    BlendSelection selection;
    for_each_candidate([&](const Probe* p) {
        if (r.options.pending_as_baked || !probe_pending(ctx, *p)) offer_blend_probe(p, bounds, &selection);
    });
    finish_blend_selection(bounds, r.mesh ? corners : nullptr, &selection);
    if (selection.dropped && !quiet && !ctx->warned_dropped_blend_probes) {
        ctx->warned_dropped_blend_probes = true;
        Reason names;  // a fixed buffer: a long list is cut
        for_each_candidate([&](const Probe* p) {
            if (reaches_draw(*p, bounds) && !selection.holds(p))
                names.append(names.empty() ? "'%s'" : ", '%s'", p->label.c_str());
        });
        ctx->log.warning(
            "lc_draw: more than %d probes reach the draw; left out (lowest priority): %s "
            "(logged once per context)",
            LC_MAX_BLENDED_PROBES, names.c_str());
    }
    lc_result error = LC_OK;
    if (selection.single || !selection.count) {
        // One probe with full weight wherever the draw is, or none: no blending.
        if (selection.single) {
            r.probe = selection.probes[0];
            if (!(r.cubemap =
                      probe_cubemap(ctx, r.options, *r.probe, quiet, "lc_draw (a blended probe's cubemap)", &error)))
                return error;
        }
        return LC_OK;
    }
    r.blend_count = selection.count;
    for (int k = 0; k < r.blend_count; ++k) {
        r.blend_probes[k] = selection.probes[k];
        if (!(r.blend_cubemaps[k] = probe_cubemap(ctx, r.options, *r.blend_probes[k], quiet,
                                                  "lc_draw (a blended probe's cubemap)", &error)))
            return error;
    }
    return LC_OK;
}

// The objects a checked desc names that its draw uses, into `r`. `quiet`
// (variant_for) logs nothing.
lc_result resolve_objects(const lc_context* ctx, bool quiet, ResolvedDraw* out) {
    ResolvedDraw& r = *out;
    const lc_draw_desc& d = r.desc;
    const lc_material& m = d.material;
    if (d.mesh.id && !(r.mesh = find(ctx, ctx->meshes, d.mesh.id, quiet, "lc_draw (mesh)", "mesh")))
        return LC_ERROR_INVALID_HANDLE;
    if (m.base_texture.id && !(r.base_texture = find(ctx, ctx->textures, m.base_texture.id, quiet,
                                                     "lc_draw (material.base_texture)", "texture")))
        return LC_ERROR_INVALID_HANDLE;
    if (d.light.id && !(r.light = find(ctx, ctx->lights, d.light.id, quiet, "lc_draw (light)", "light")))
        return LC_ERROR_INVALID_HANDLE;
    lc_result error = LC_OK;
    // A zero reflectivity leaves the environment out, probe and all.
    if (m.environment.id && m.reflectivity != 0.0f) {
        r.probe = find(ctx, ctx->probes, m.environment.id, quiet, "lc_draw (material.environment)", "probe");
        if (!r.probe) return LC_ERROR_INVALID_HANDLE;
        r.cubemap = probe_cubemap(ctx, r.options, *r.probe, quiet, "lc_draw (the environment probe's cubemap)", &error);
        if (error) return error;
    }
    if (m.blending == LC_BLENDING_INFLUENCES && m.reflectivity != 0.0f)
        if (lc_result e = resolve_blending(ctx, quiet, &r)) return e;
    if (r.probe && !r.cubemap) r.probe = nullptr;  // pending (LC_BAKE_DEFERRED): no environment term, or fallback
    const Light* light = r.light;
    if (light && light->shadow_probe && !(d.shadows & LC_SHADOWS_NO_CUBEMAP)) {
        r.shadow_probe =
            find(ctx, ctx->probes, light->shadow_probe, quiet, "lc_draw (the light's shadow_probe)", "probe");
        if (!r.shadow_probe) return LC_ERROR_INVALID_HANDLE;
        if (!proxy_shape(r.shadow_probe->proxy).casts_cubemap_shadows) {
            if (!quiet)
                ctx->log.error("lc_draw: light '%s': its shadow probe '%s' is no longer an LC_PROXY_BOX probe",
                               light->label.c_str(), r.shadow_probe->label.c_str());
            return LC_ERROR_INVALID_ARGUMENT;
        }
        r.shadow_cubemap =
            probe_cubemap(ctx, r.options, *r.shadow_probe, quiet, "lc_draw (the shadow probe's cubemap)", &error);
        if (error) return error;
        if (!r.shadow_cubemap) r.shadow_probe = nullptr;  // pending: no cubemap shadows yet
    }
    r.shadow_map = light &&
                   (light->shadow_map_filled || (r.options.shadow_map_as_rendered && light->shadow_map_size)) &&
                   !(d.shadows & LC_SHADOWS_NO_SHADOW_MAP);
    return LC_OK;
}

}  // namespace

lc_result resolve(const lc_context* ctx, const lc_draw_desc& desc, const DrawOptions& options, ResolvedDraw* out) {
    ResolvedDraw r;
    r.desc = draw_desc_defaults(desc);
    r.options = options;
    if (lc_result e = validate(ctx, r.desc)) return e;
    if (lc_result e = resolve_objects(ctx, false, &r)) return e;
    *out = r;
    return LC_OK;
}

VariantKey variant_key(const ResolvedDraw& d) {
    const lc_material& m = d.desc.material;
    VariantKey key = d.options.extra_bits;
    if (d.base_texture) key |= kVariantBaseTexture;
    if (d.light) {
        key |= kVariantLit;
        if (d.shadow_probe) {
            key |= kVariantCubemapShadow;
            if (d.light->shadow_lod & LC_SHADOW_LOD_PER_VERTEX) key |= kVariantShadowLodPerVertex;
        }
        if (d.shadow_map) {
            key |= kVariantShadowMap;
            if (d.light->shadow_map_taps == 4) key |= kVariantPcf4;
            if (d.light->shadow_map_taps == 16) key |= kVariantPcf16;
        }
    }
    if (!d.probe && !d.blend_count) return key;
    key |= kVariantEnvironment;
    if (m.ior != 0.0f) key |= kVariantRefraction;
    if (m.ior != 0.0f && m.fresnel == LC_FRESNEL_SCHLICK) key |= kVariantFresnel;
    if (m.solid == LC_SOLID_SPHERE) key |= kVariantSolidSphere;
    if (m.solid == LC_SOLID_SLAB) key |= kVariantSolidSlab;
    if (m.solid == LC_SOLID_BACK_FACES) key |= kVariantSolidBackFaces;
    if (m.dispersion > 0.0f) key |= kVariantDispersion;
    if (m.roughness > 0.0f) key |= kVariantRoughness;
    if (d.blend_count) {
        constexpr VariantKey kCountBits[LC_MAX_BLENDED_PROBES] = {0, kVariantBlendTwo, kVariantBlendThree,
                                                                  kVariantBlendFour};
        key |= kVariantBlend | kCountBits[d.blend_count - 1];  // each probe corrected per fragment
        for (int k = 0; k < d.blend_count; ++k)
            if (d.blend_probes[k]->proxy != LC_PROXY_BOX || d.blend_probes[k]->influence.shape == LC_INFLUENCE_OBB)
                key |= kVariantBlendShapes;
        return key;
    }
    if (const VariantKey proxy_bit = proxy_shape(d.probe->proxy).variant_bit) {
        key |= proxy_bit;
        if (m.correction == LC_CORRECTION_PER_VERTEX)
            key |= kVariantPerVertex;
        else if (m.roughness > 0.0f && m.glossy == LC_GLOSSY_DISTANCE)
            key |= kVariantDistanceRoughness;  // needs the fragment's own hit
    }
    return key;
}

// What solid glass's back-face pass draws: the draw's own object, in its clip space.
BackFaceObject back_face_object(const ResolvedDraw& d, const DrawSpaces& s) {
    BackFaceObject o{};
    o.model_to_clip = glm::mat4(glm::dmat4(glm::make_mat4(d.desc.view_projection)) * s.model);
    o.normal_matrix = normal_matrix(s);
    o.mirrored = glm::determinant(glm::dmat3(s.model)) < 0.0;
    o.mesh = d.mesh;
    o.host_geometry = &d.desc.host_geometry;
    return o;
}

lc_result apply(lc_context* ctx, const ResolvedDraw& d, VariantKey key) {
    const GlApi& gl = ctx->gl;
    const int units = d.blend_count                    ? kBlendUnit0 + d.blend_count
                      : (key & kVariantSolidBackFaces) ? kBackFaceUnit + 1
                      : (key & kVariantShadowMap)      ? kShadowMapUnit + 1
                      : (key & kVariantCubemapShadow)  ? kShadowCubemapUnit + 1
                                                       : kBaseTextureUnit + 1;
    auto saved = ctx->guard("lc_draw", kPassStateGroups, units, lc_context::kGuardSkippedInPass);
    const SurfaceProgram* program = nullptr;
    if (lc_result r = ctx->programs.get(gl, ctx->log, key, &program)) return r;

    DrawSpaces spaces;
    spaces.model = model_matrix(d);
    spaces.camera = glm::dvec3(d.desc.camera_position[0], d.desc.camera_position[1], d.desc.camera_position[2]);
    if (d.probe) spaces.environment = proxy_shape(d.probe->proxy).space(*d.probe);
    if (d.blend_count) spaces.blend = blend_space(d.blend_probes, d.blend_count);
    if (key & kVariantSolidBackFaces)
        if (lc_result r = render_back_faces(ctx, back_face_object(d, spaces), kBackFaceUnit)) return r;

    gl.UseProgram(program->program);
    UniformBuffers& blocks = ctx->programs.uniform_buffers;
    blocks.upload(gl, kBlockObject, object_block(d, spaces));
    blocks.upload(gl, kBlockMaterial, material_block(d));
    if (d.base_texture) bind_texture(gl, kBaseTextureUnit, GL_TEXTURE_2D, d.base_texture->texture);
    if (d.probe) bind_texture(gl, kEnvironmentUnit, GL_TEXTURE_CUBE_MAP, d.cubemap->texture);
    if (d.probe || d.blend_count) blocks.upload(gl, kBlockEnvironment, environment_block(d, spaces));
    if (d.blend_count) {
        for (int k = 0; k < d.blend_count; ++k)
            bind_texture(gl, kBlendUnit0 + k, GL_TEXTURE_CUBE_MAP, d.blend_cubemaps[k]->texture);
        blocks.upload(gl, kBlockBlend, blend_block(d, spaces));
    }
    if (d.light) blocks.upload(gl, kBlockLight, light_block(d, spaces));
    if (d.shadow_probe) {
        bind_texture(gl, kShadowCubemapUnit, GL_TEXTURE_CUBE_MAP, d.shadow_cubemap->texture);
        blocks.upload(gl, kBlockCubemapShadow, cubemap_shadow_block(d, spaces));
    }
    if (d.shadow_map) {
        bind_texture(gl, kShadowMapUnit, GL_TEXTURE_2D, d.light->depth_texture);
        blocks.upload(gl, kBlockShadowMap, shadow_map_block(d, spaces));
    }

    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (d.desc.material.double_sided) {
        gl.Disable(GL_CULL_FACE);
    } else {
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(GL_BACK);
    }
    // A mirroring model matrix turns counter-clockwise faces clockwise on
    // screen: the object's front faces stay front (for culling and for
    // gl_FrontFacing, double-sided too) if the draw says clockwise is front.
    gl.FrontFace(glm::determinant(glm::dmat3(spaces.model)) < 0.0 ? GL_CW : GL_CCW);
    // ES filters across cube faces always; desktop GL only when asked.
    if (!gl.is_gles) gl.Enable(kGlTextureCubeMapSeamless);

    draw_geometry(gl, d.mesh, d.desc.host_geometry);
    return ctx->check_gl_errors("lc_draw") ? LC_OK : LC_ERROR_GL;
}

lc_result resolve_variant(const lc_context* ctx, const lc_draw_desc& desc, const DrawOptions& options,
                          ResolvedDraw* out, VariantKey* key) {
    if (lc_result r = resolve(ctx, desc, options, out)) return r;
    *key = variant_key(*out);
    if (!is_valid_variant(*key)) {
        ctx->log.error("lc_draw: no shader variant '%s'", variant_name(*key).c_str());
        return LC_ERROR_INVALID_ARGUMENT;
    }
    return LC_OK;
}

lc_result draw_surface(lc_context* ctx, const lc_draw_desc& desc, const DrawOptions& options) {
    ResolvedDraw draw;
    VariantKey key = 0;
    if (lc_result r = resolve_variant(ctx, desc, options, &draw, &key)) return r;
    return apply(ctx, draw, key);
}

VariantKey variant_for(const lc_context* ctx, const lc_draw_desc& desc) {
    // The objects only: a desc that is not yet drawable (no mesh, say) still has a key.
    ResolvedDraw draw;
    draw.desc = draw_desc_defaults(desc);
    return resolve_objects(ctx, true, &draw) == LC_OK ? variant_key(draw) : 0;
}

}  // namespace lc::detail
