// lc_draw: validate, pick the variant the material needs, draw.
#include <cmath>
#include <cstring>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "context.h"

using namespace lc::detail;

namespace {

constexpr int kEnvironmentUnit = 0;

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
    if (!finite(m.base_color, 3)) return fail("material.base_color holds NaN or inf");
    if (!(m.reflectivity >= 0.0f && m.reflectivity <= 1.0f)) return fail("material.reflectivity is outside [0, 1]");
    return LC_OK;
}

// The variant a material needs: nothing it does not use.
VariantKey variant_for(const lc_material& m) {
    VariantKey key = 0;
    if (m.environment.id && m.reflectivity > 0.0f) key |= kVariantReflection;
    return key;
}

}  // namespace

extern "C" LC_API lc_result lc_draw(lc_context* ctx, const lc_draw_desc* desc) {
    if (lc_result r = require_current(ctx, "lc_draw")) return r;
    if (!desc) {
        ctx->log.error("lc_draw: desc is NULL");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (lc_result r = validate(ctx, *desc)) return r;
    const Mesh* mesh = lookup(ctx, ctx->meshes, desc->mesh.id, "lc_draw (mesh)", "mesh");
    if (!mesh) return LC_ERROR_INVALID_HANDLE;
    const VariantKey key = variant_for(desc->material);
    const Cubemap* environment = nullptr;
    if (key & kVariantReflection) {
        environment = lookup(ctx, ctx->cubemaps, desc->material.environment.id, "lc_draw (material.environment)",
                             "cubemap");
        if (!environment) return LC_ERROR_INVALID_HANDLE;
    }

    const GlApi& gl = ctx->gl;
    auto saved = ctx->guard(kStateProgram | kStateVertexArray | kStateTextures | kStateRaster, kEnvironmentUnit + 1);
    const SurfaceProgram* program = ctx->programs.get(gl, ctx->log, key);
    if (!program) return LC_ERROR_SHADER;

    const glm::mat4 model = all_zero(desc->model, 16) ? glm::mat4(1.0f) : glm::make_mat4(desc->model);
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model)));

    gl.UseProgram(program->program);
    gl.UniformMatrix4fv(program->model, 1, GL_FALSE, glm::value_ptr(model));
    gl.UniformMatrix4fv(program->view_projection, 1, GL_FALSE, desc->view_projection);
    gl.UniformMatrix3fv(program->normal_matrix, 1, GL_FALSE, glm::value_ptr(normal_matrix));
    gl.Uniform3fv(program->camera_position, 1, desc->camera_position);
    gl.Uniform3fv(program->base_color, 1, desc->material.base_color);
    if (environment) {
        gl.ActiveTexture(GLenum(GL_TEXTURE0 + kEnvironmentUnit));
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, environment->texture);
        gl.BindSampler(kEnvironmentUnit, 0);  // the texture's own filtering, not a host sampler's
        gl.Uniform1i(program->environment, kEnvironmentUnit);
        gl.Uniform1f(program->reflectivity, desc->material.reflectivity);
    }

    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_SCISSOR_TEST);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (desc->material.double_sided) {
        gl.Disable(GL_CULL_FACE);
    } else {
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(GL_BACK);
        gl.FrontFace(GL_CCW);
    }
    // ES filters across cube faces always; desktop GL only when asked.
    if (!gl.is_gles) gl.Enable(kGlTextureCubeMapSeamless);

    gl.BindVertexArray(mesh->vertex_array);
    if (mesh->indices.empty())
        gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(mesh->vertex_count));
    else
        gl.DrawElements(GL_TRIANGLES, GLsizei(mesh->indices.size()), GL_UNSIGNED_INT, nullptr);
    return ctx->check_gl_errors("lc_draw") ? LC_OK : LC_ERROR_GL;
}
