// lc_draw: validate, pick the variant the draw needs, set up shading
// spaces, draw.
#include "render/draw.h"

#include <cmath>
#include <cstring>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/context.h"
#include "math/finite.h"
#include "math/probe_space.h"
#include "render/proxy_shapes.h"
#include "shaders/uniform_blocks.h"

namespace lc::detail {
namespace {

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
    if (!(m.ior == 0.0f || (m.ior >= 0.25f && m.ior <= 4.0f))) return fail("material.ior is neither 0 nor in [0.25, 4]");
    if (unsigned(m.fresnel) >= LC_FRESNEL_COUNT) return fail("material.fresnel is unknown");
    if (unsigned(m.correction) >= LC_CORRECTION_COUNT) return fail("material.correction is unknown");
    const lc_host_geometry& g = d.host_geometry;
    if ((d.mesh.id != 0) == (g.vertex_array != 0)) return fail("give exactly one of mesh and host_geometry");
    if (g.vertex_array) {
        if (g.count == 0 || g.count % 3) return fail("host_geometry.count is not a positive multiple of 3");
        if (unsigned(g.index_type) > LC_INDEX_UINT32) return fail("host_geometry.index_type is unknown");
    }
    for (float a : d.ambient)
        if (!(a >= 0.0f) || !std::isfinite(a)) return fail("ambient is negative, NaN or inf");
    if (d.shadows & ~uint32_t(LC_SHADOWS_NO_CUBEMAP | LC_SHADOWS_NO_SHADOW_MAP)) return fail("shadows has unknown flags");
    return LC_OK;
}

ProbeSpace probe_space(const Probe& probe) { return proxy_shape(probe.proxy).space(probe); }

// std140 wants vec3s and matrix columns as whole vec4s; these copy into them.
void copy3(float* out, glm::dvec3 v) {
    out[0] = float(v.x);
    out[1] = float(v.y);
    out[2] = float(v.z);
}
void copy_mat4(float* out, const glm::mat4& m) { std::memcpy(out, glm::value_ptr(m), sizeof(float) * 16); }

void bind_texture(const GlApi& gl, int unit, GLenum target, GLuint texture) {
    gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
    gl.BindTexture(target, texture);
    gl.BindSampler(GLuint(unit), 0);  // the texture's own filtering, not a host sampler's
}

// The live cubemap of a probe, or nullptr after logging why not.
const Cubemap* probe_cubemap(lc_context* ctx, const Probe& probe, const char* what, lc_result* error) {
    const Cubemap* cubemap = lookup(ctx, ctx->cubemaps, probe.cubemap, what, "cubemap");
    *error = LC_ERROR_INVALID_HANDLE;
    if (cubemap && !cubemap->texture) {
        ctx->log.error("lc_draw: imported cubemap '%s' has no texture since the context loss; "
                       "call lc_cubemap_set_import()", cubemap->label.c_str());
        *error = LC_ERROR_CONTEXT_LOST;
        return nullptr;
    }
    return cubemap;
}

bool inside(const Probe& probe, glm::dvec3 p) {
    return glm::all(glm::greaterThan(p, probe.box_min)) && glm::all(glm::lessThan(p, probe.box_max));
}

}  // namespace

VariantKey variant_for(const lc_context* ctx, const lc_draw_desc& desc) {
    const lc_material& m = desc.material;
    VariantKey key = 0;
    if (m.base_texture.id) key |= kVariantBaseTexture;
    if (const Light* light = desc.light.id ? ctx->lights.get(desc.light.id) : nullptr) {
        key |= kVariantLit;
        if (light->shadow_probe && !(desc.shadows & LC_SHADOWS_NO_CUBEMAP)) {
            key |= kVariantCubemapShadow;
            if (light->radius > 0.0f) key |= kVariantAreaLight;
        }
        if (light->shadow_map_filled && !(desc.shadows & LC_SHADOWS_NO_SHADOW_MAP)) {
            key |= kVariantShadowMap;
            if (light->shadow_map_taps == 4) key |= kVariantPcf4;
            if (light->shadow_map_taps == 16) key |= kVariantPcf16;
        }
    }
    if (!m.environment.id || m.reflectivity == 0.0f) return key;
    key |= kVariantEnvironment;
    if (m.ior != 0.0f) key |= kVariantRefraction;
    if (m.ior != 0.0f && m.fresnel == LC_FRESNEL_SCHLICK) key |= kVariantFresnel;
    if (m.roughness > 0.0f) key |= kVariantRoughness;
    const Probe* probe = ctx->probes.get(m.environment.id);
    if (probe && proxy_shape(probe->proxy).variant_bit) {
        key |= proxy_shape(probe->proxy).variant_bit;
        if (m.correction == LC_CORRECTION_PER_VERTEX) key |= kVariantPerVertex;
    }
    return key;
}

lc_result draw_surface(lc_context* ctx, const lc_draw_desc& desc, const DrawOptions& options) {
    if (lc_result r = validate(ctx, desc)) return r;
    const lc_material& material = desc.material;
    const Mesh* mesh = nullptr;
    if (desc.mesh.id && !(mesh = lookup(ctx, ctx->meshes, desc.mesh.id, "lc_draw (mesh)", "mesh")))
        return LC_ERROR_INVALID_HANDLE;
    const Texture* base_texture = nullptr;
    if (material.base_texture.id &&
        !(base_texture = lookup(ctx, ctx->textures, material.base_texture.id, "lc_draw (material.base_texture)",
                                "texture")))
        return LC_ERROR_INVALID_HANDLE;
    const Light* light = nullptr;
    if (desc.light.id && !(light = lookup(ctx, ctx->lights, desc.light.id, "lc_draw (light)", "light")))
        return LC_ERROR_INVALID_HANDLE;
    const VariantKey key = variant_for(ctx, desc) | options.extra_bits;
    lc_result error = LC_OK;
    const Probe* probe = nullptr;
    const Cubemap* cubemap = nullptr;
    if (key & kVariantEnvironment) {
        probe = lookup(ctx, ctx->probes, material.environment.id, "lc_draw (material.environment)", "probe");
        if (!probe) return LC_ERROR_INVALID_HANDLE;
        if (!(cubemap = probe_cubemap(ctx, *probe, "lc_draw (the environment probe's cubemap)", &error))) return error;
    }
    const Probe* shadow_probe = nullptr;
    const Cubemap* shadow_cubemap = nullptr;
    if (key & kVariantCubemapShadow) {
        shadow_probe = lookup(ctx, ctx->probes, light->shadow_probe, "lc_draw (the light's shadow_probe)", "probe");
        if (!shadow_probe) return LC_ERROR_INVALID_HANDLE;
        if (!proxy_shape(shadow_probe->proxy).casts_cubemap_shadows) {
            ctx->log.error("lc_draw: light '%s': its shadow probe '%s' is no longer an LC_PROXY_BOX probe",
                           light->label.c_str(), shadow_probe->label.c_str());
            return LC_ERROR_INVALID_ARGUMENT;
        }
        if (!(shadow_cubemap = probe_cubemap(ctx, *shadow_probe, "lc_draw (the shadow probe's cubemap)", &error)))
            return error;
    }
    if (!is_valid_variant(key)) {
        ctx->log.error("lc_draw: no shader variant '%s'", variant_name(key).c_str());
        return LC_ERROR_INVALID_ARGUMENT;
    }

    const GlApi& gl = ctx->gl;
    const int units = (key & kVariantShadowMap) ? kShadowMapUnit + 1
                      : (key & kVariantCubemapShadow) ? kShadowCubemapUnit + 1
                                                      : kBaseTextureUnit + 1;
    auto saved = ctx->guard(kStateProgram | kStateVertexArray | kStateTextures | kStateRaster | kStateUniformBuffers, units);
    const SurfaceProgram* program = ctx->programs.get(gl, ctx->log, key);
    if (!program) return LC_ERROR_SHADER;

    const glm::dvec3 camera(desc.camera_position[0], desc.camera_position[1], desc.camera_position[2]);
    const glm::dmat4 model = mesh ? mesh->model_matrix(desc.model) : model_or_identity(desc.model);
    const glm::dmat4 view_projection = glm::dmat4(glm::make_mat4(desc.view_projection));
    const ProbeSpace space = probe ? probe_space(*probe) : ProbeSpace{};
    const glm::mat4 model_view_projection(view_projection * model);
    const glm::mat4 model_to_camera(glm::translate(glm::dmat4(1.0), -camera) * model);
    const glm::mat4 model_to_probe(space.world_to_probe * model);
    const glm::mat3 normal_matrix(glm::transpose(glm::inverse(glm::dmat3(model))));

    gl.UseProgram(program->program);
    UniformBuffers& blocks = ctx->programs.uniform_buffers;
    {
        LcObjectBlock object{};
        copy_mat4(object.model_view_projection, model_view_projection);
        copy_mat4(object.model_to_camera, model_to_camera);
        copy_mat4(object.model_to_probe, model_to_probe);
        for (int column = 0; column < 3; ++column) copy3(object.normal_matrix[column], normal_matrix[column]);
        blocks.upload(gl, kBlockObject, object);
        LcMaterialBlock surface{};
        std::memcpy(surface.base_color, material.base_color, sizeof surface.base_color);
        surface.alpha = 1.0f - material.transparency;
        blocks.upload(gl, kBlockMaterial, surface);
    }
    if (base_texture) bind_texture(gl, kBaseTextureUnit, GL_TEXTURE_2D, base_texture->texture);
    if (cubemap) {
        bind_texture(gl, kEnvironmentUnit, GL_TEXTURE_CUBE_MAP, cubemap->texture);
        LcEnvironmentBlock environment{};
        proxy_shape(probe->proxy).set_block(space, &environment.proxy);
        environment.reflectivity = material.reflectivity;
        environment.lod = material.roughness * float(cubemap->mip_levels - 1);
        environment.ior = material.ior;
        environment.debug_output = options.debug_output;
        blocks.upload(gl, kBlockEnvironment, environment);
    }
    if (light) {
        LcLightBlock lit{};
        copy3(lit.light_from_camera, light->position - camera);
        copy3(lit.color, light->radiance);
        copy3(lit.ambient, glm::make_vec3(desc.ambient));
        blocks.upload(gl, kBlockLight, lit);
    }
    if (shadow_cubemap) {
        const ProbeSpace shadow_space = probe_space(*shadow_probe);
        bind_texture(gl, kShadowCubemapUnit, GL_TEXTURE_CUBE_MAP, shadow_cubemap->texture);
        LcCubemapShadowBlock shadow{};
        copy_mat4(shadow.model_to_shadow_probe, glm::mat4(shadow_space.world_to_probe * model));
        proxy_shape(shadow_probe->proxy).set_block(shadow_space, &shadow.proxy);
        copy3(shadow.light, glm::dvec3(shadow_space.world_to_probe * glm::dvec4(light->position, 1.0)));
        shadow.softness = light->softness;
        shadow.light_radius = float(light->radius / shadow_space.largest_half_extent);
        shadow.lod_scale = float(shadow_cubemap->size) / (2.0f * LC_FILTERED_LOD_ANGLE);
        shadow.max_lod = float(shadow_cubemap->mip_levels - 1);
        // A light inside the box has no opening between it and the shaded
        // point for the cubemap to record: the technique does not apply.
        shadow.weight = inside(*shadow_probe, light->position) ? 0.0f : 1.0f;
        blocks.upload(gl, kBlockCubemapShadow, shadow);
    }
    if (key & kVariantShadowMap) {
        bind_texture(gl, kShadowMapUnit, GL_TEXTURE_2D, light->depth_texture);
        LcShadowMapBlock shadow_map{};
        copy_mat4(shadow_map.model_to_light_clip, glm::mat4(light->world_to_light_clip * model));
        shadow_map.texel[0] = shadow_map.texel[1] = 1.0f / float(light->shadow_map_size);
        blocks.upload(gl, kBlockShadowMap, shadow_map);
    }

    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (material.double_sided) {
        gl.Disable(GL_CULL_FACE);
    } else {
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(GL_BACK);
        gl.FrontFace(GL_CCW);
    }
    // ES filters across cube faces always; desktop GL only when asked.
    if (!gl.is_gles) gl.Enable(kGlTextureCubeMapSeamless);

    if (mesh) {
        mesh->draw(gl);
    } else {
        const lc_host_geometry& g = desc.host_geometry;
        gl.BindVertexArray(g.vertex_array);
        if (g.index_type == LC_INDEX_NONE)
            gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(g.count));
        else
            gl.DrawElements(GL_TRIANGLES, GLsizei(g.count),
                            g.index_type == LC_INDEX_UINT16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT, nullptr);
    }
    return ctx->check_gl_errors("lc_draw") ? LC_OK : LC_ERROR_GL;
}

}  // namespace lc::detail
