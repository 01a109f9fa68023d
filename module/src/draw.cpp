// lc_draw: validate, pick the variant the material needs, set up shading
// space, draw.
#include "draw.h"

#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "context.h"
#include "math/local_correction.h"

namespace lc::detail {
namespace {

constexpr int kEnvironmentUnit = 0;
constexpr int kBaseTextureUnit = 1;

bool finite(const float* v, int n) {
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

bool all_zero(const float* v, int n) {
    for (int i = 0; i < n; ++i)
        if (v[i] != 0.0f) return false;
    return true;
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
    if (!(m.ior == 0.0f || (m.ior >= 0.25f && m.ior <= 4.0f))) return fail("material.ior is neither 0 nor in [0.25, 4]");
    if (unsigned(m.fresnel) >= LC_FRESNEL_COUNT) return fail("material.fresnel is unknown");
    const lc_host_geometry& g = d.host_geometry;
    if ((d.mesh.id != 0) == (g.vertex_array != 0)) return fail("give exactly one of mesh and host_geometry");
    if (g.vertex_array) {
        if (g.count == 0 || g.count % 3) return fail("host_geometry.count is not a positive multiple of 3");
        if (unsigned(g.index_type) > LC_INDEX_UINT32) return fail("host_geometry.index_type is unknown");
    }
    return LC_OK;
}

// Everything the shaders need from a box probe, in probe space.
struct ProbeSpace {
    glm::dmat4 world_to_probe{1.0};
    glm::vec3 box_min{0.0f}, box_max{0.0f}, axis_scale{1.0f}, clamp_min{0.0f}, clamp_max{0.0f};
};

// Capture point at the origin, each axis scaled by 1 / the box's half-extent
// on it (see math/local_correction.h). Built in double, so large world
// coordinates cancel before anything is rounded.
ProbeSpace probe_space(const Probe& probe) {
    ProbeSpace s;
    const glm::dvec3 half = 0.5 * (probe.box_max - probe.box_min);
    s.world_to_probe = glm::scale(glm::dmat4(1.0), 1.0 / half) * glm::translate(glm::dmat4(1.0), -probe.position);
    s.box_min = glm::vec3((probe.box_min - probe.position) / half);
    s.box_max = glm::vec3((probe.box_max - probe.position) / half);
    s.axis_scale = glm::vec3(glm::max(half.x, glm::max(half.y, half.z)) / half);
    box_clamp_bounds(s.box_min, s.box_max, kInsideMargin, &s.clamp_min, &s.clamp_max);
    return s;
}

}  // namespace

VariantKey variant_for(const lc_context* ctx, const lc_material& m) {
    VariantKey key = 0;
    if (m.base_texture.id) key |= kVariantBaseTexture;
    if (!m.environment.id || m.reflectivity == 0.0f) return key;
    key |= kVariantEnvironment;
    if (m.ior != 0.0f) key |= kVariantRefraction;
    if (m.ior != 0.0f && m.fresnel == LC_FRESNEL_SCHLICK) key |= kVariantFresnel;
    if (m.roughness > 0.0f) key |= kVariantRoughness;
    const Probe* probe = ctx->probes.get(m.environment.id);
    if (probe && probe->proxy == LC_PROXY_BOX) key |= kVariantLocalBox;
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
    const VariantKey key = variant_for(ctx, material) | options.extra_bits;
    const Probe* probe = nullptr;
    const Cubemap* cubemap = nullptr;
    if (key & kVariantEnvironment) {
        probe = lookup(ctx, ctx->probes, material.environment.id, "lc_draw (material.environment)", "probe");
        if (!probe) return LC_ERROR_INVALID_HANDLE;
        cubemap = lookup(ctx, ctx->cubemaps, probe->cubemap, "lc_draw (the environment probe's cubemap)", "cubemap");
        if (!cubemap) return LC_ERROR_INVALID_HANDLE;
        if (!cubemap->texture) {
            ctx->log.error("lc_draw: imported cubemap '%s' has no texture since the context loss; "
                           "call lc_cubemap_set_import()", cubemap->label.c_str());
            return LC_ERROR_CONTEXT_LOST;
        }
    }
    if (!is_valid_variant(key)) {
        ctx->log.error("lc_draw: no shader variant '%s'", variant_name(key).c_str());
        return LC_ERROR_INVALID_ARGUMENT;
    }

    const GlApi& gl = ctx->gl;
    auto saved = ctx->guard(kStateProgram | kStateVertexArray | kStateTextures | kStateRaster, kBaseTextureUnit + 1);
    const SurfaceProgram* program = ctx->programs.get(gl, ctx->log, key);
    if (!program) return LC_ERROR_SHADER;

    const glm::dvec3 camera(desc.camera_position[0], desc.camera_position[1], desc.camera_position[2]);
    const glm::dmat4 model = all_zero(desc.model, 16) ? glm::dmat4(1.0) : glm::dmat4(glm::make_mat4(desc.model));
    const glm::dmat4 view_projection = glm::dmat4(glm::make_mat4(desc.view_projection));
    const ProbeSpace space = (key & kVariantLocalBox) ? probe_space(*probe) : ProbeSpace{};
    const glm::mat4 model_view_projection(view_projection * model);
    const glm::mat4 model_to_camera(glm::translate(glm::dmat4(1.0), -camera) * model);
    const glm::mat4 model_to_probe(space.world_to_probe * model);
    const glm::mat3 normal_matrix(glm::transpose(glm::inverse(glm::dmat3(model))));

    gl.UseProgram(program->program);
    gl.UniformMatrix4fv(program->model_view_projection, 1, GL_FALSE, glm::value_ptr(model_view_projection));
    gl.UniformMatrix4fv(program->model_to_camera, 1, GL_FALSE, glm::value_ptr(model_to_camera));
    gl.UniformMatrix4fv(program->model_to_probe, 1, GL_FALSE, glm::value_ptr(model_to_probe));
    gl.UniformMatrix3fv(program->normal_matrix, 1, GL_FALSE, glm::value_ptr(normal_matrix));
    gl.Uniform3fv(program->base_color, 1, material.base_color);
    gl.Uniform1f(program->alpha, 1.0f - material.transparency);
    if (base_texture) {
        gl.ActiveTexture(GLenum(GL_TEXTURE0 + kBaseTextureUnit));
        gl.BindTexture(GL_TEXTURE_2D, base_texture->texture);
        gl.BindSampler(kBaseTextureUnit, 0);
        gl.Uniform1i(program->base_texture, kBaseTextureUnit);
    }
    if (cubemap) {
        gl.ActiveTexture(GLenum(GL_TEXTURE0 + kEnvironmentUnit));
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, cubemap->texture);
        gl.BindSampler(kEnvironmentUnit, 0);  // the texture's own filtering, not a host sampler's
        gl.Uniform1i(program->environment, kEnvironmentUnit);
        gl.Uniform1f(program->reflectivity, material.reflectivity);
        gl.Uniform1f(program->environment_lod, material.roughness * float(cubemap->mip_levels - 1));
        gl.Uniform1f(program->ior, material.ior);
        gl.Uniform3fv(program->box_min, 1, glm::value_ptr(space.box_min));
        gl.Uniform3fv(program->box_max, 1, glm::value_ptr(space.box_max));
        gl.Uniform3fv(program->box_axis_scale, 1, glm::value_ptr(space.axis_scale));
        gl.Uniform3fv(program->box_clamp_min, 1, glm::value_ptr(space.clamp_min));
        gl.Uniform3fv(program->box_clamp_max, 1, glm::value_ptr(space.clamp_max));
        gl.Uniform1i(program->debug_output, options.debug_output);
    }

    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_SCISSOR_TEST);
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
        gl.BindVertexArray(mesh->vertex_array);
        if (mesh->indices.empty())
            gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(mesh->vertex_count));
        else
            gl.DrawElements(GL_TRIANGLES, GLsizei(mesh->indices.size()), GL_UNSIGNED_INT, nullptr);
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

extern "C" LC_API lc_result lc_draw(lc_context* ctx, const lc_draw_desc* desc) {
    if (lc_result r = lc::detail::require_current(ctx, "lc_draw")) return r;
    if (!desc) {
        ctx->log.error("lc_draw: desc is NULL");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    return lc::detail::draw_surface(ctx, *desc, lc::detail::DrawOptions{});
}
