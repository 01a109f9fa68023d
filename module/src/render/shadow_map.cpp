// The shadow-map pass: caster depth from the light, through one perspective
// frustum fitted to the casters' bounding sphere (one pass instead of a cube
// map's six, and every texel spent on the casters).
#include "render/shadow_map.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "math/finite.h"

namespace lc::detail {
namespace {

struct Sphere {
    glm::dvec3 centre{0.0};
    double radius = -1.0;  // negative: empty
};

// The smallest sphere around both (exact for two spheres).
Sphere enclose(const Sphere& a, const Sphere& b) {
    if (a.radius < 0.0) return b;
    const double d = glm::length(b.centre - a.centre);
    if (d + b.radius <= a.radius) return a;
    if (d + a.radius <= b.radius) return b;
    const double radius = 0.5 * (d + a.radius + b.radius);
    return {a.centre + (b.centre - a.centre) * ((radius - a.radius) / d), radius};
}

// A perspective frustum from `eye` just containing `bounds`; false when
// the eye is inside it (no frustum can hold a sphere around its apex).
bool fit_frustum(glm::dvec3 eye, const Sphere& bounds, glm::dmat4* world_to_clip) {
    const glm::dvec3 axis = bounds.centre - eye;
    const double distance = glm::length(axis);
    const double radius = bounds.radius * 1.02;  // a margin, so PCF taps at the rim read empty texels
    if (!(distance > radius * 1.001)) return false;
    const double half_angle = std::asin(radius / distance);
    const double near_plane = (distance - radius) * 0.999, far_plane = distance + radius;
    const glm::dvec3 up = std::abs(axis.y) < 0.9 * distance ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    *world_to_clip =
        glm::perspective(2.0 * half_angle, 1.0, near_plane, far_plane) * glm::lookAt(eye, bounds.centre, up);
    return true;
}

}  // namespace

lc_result render_shadow_map(lc_context* ctx, Light* l, const lc_shadow_caster* casters, uint32_t caster_count) {
    const char* call = "lc_light_render_shadow_map";
    Sphere bounds;
    for (uint32_t i = 0; i < caster_count; ++i) {
        const Mesh* mesh = ctx->meshes.get(casters[i].mesh.id);
        const WorldSphere caster = mesh->world_bounds(mesh->model_matrix(casters[i].model));
        bounds = enclose(bounds, {caster.centre, caster.radius});
    }
    l->shadow_map_filled = false;
    if (caster_count == 0) return LC_OK;
    if (!fit_frustum(l->position, bounds, &l->world_to_light_clip)) {
        if (!l->warned_no_frustum)
            ctx->log.warning(
                "%s(%s): the light is inside its casters' bounding sphere; no shadow map this time "
                "(logged once)",
                call, l->label.c_str());
        l->warned_no_frustum = true;
        return LC_OK;
    }

    const GlApi& gl = ctx->gl;
    auto saved = ctx->guard(call, kStateProgram | kStateVertexArray | kStateFramebuffer | kStateViewport |
                                      kStateRaster | kStateClear | kStateUniformBuffers);
    const DepthProgram* program = ctx->programs.depth(gl, ctx->log);
    if (!program) return LC_ERROR_SHADER;
    gl.BindFramebuffer(GL_FRAMEBUFFER, l->framebuffer);
    gl.Viewport(0, 0, GLsizei(l->shadow_map_size), GLsizei(l->shadow_map_size));
    TargetRaster raster;  // depth alone; culling off, as both faces cast: open meshes too
    raster.depth = TargetRaster::kDepthTest;
    raster.color_writes = false;
    set_target_raster(gl, raster);
    // Slope-scaled bias: a receiver's depth must clear its own caster's surface.
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(l->shadow_map_slope_bias, l->shadow_map_bias);
    gl.ClearDepthf(1.0f);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(program->program);
    for (uint32_t i = 0; i < caster_count; ++i) {
        const Mesh* mesh = ctx->meshes.get(casters[i].mesh.id);
        const glm::mat4 to_clip(l->world_to_light_clip * mesh->model_matrix(casters[i].model));
        gl.UniformMatrix4fv(program->model_to_light_clip, 1, GL_FALSE, glm::value_ptr(to_clip));
        mesh->draw(gl);
    }
    l->shadow_map_filled = true;
    return ctx->check_gl_errors(call) ? LC_OK : LC_ERROR_GL;
}

}  // namespace lc::detail
