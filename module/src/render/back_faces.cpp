#include "render/back_faces.h"

#include <glm/gtc/type_ptr.hpp>

#include "gl/gl_state.h"
#include "gl/gl_texture.h"

namespace lc::detail {

namespace {

// The target at width x height, made anew when the size changes (the
// texture is bound on the active unit, which the caller's guard saves).
lc_result resize(lc_context* ctx, int width, int height) {
    BackFaceTarget& t = ctx->back_faces;
    if (t.framebuffer && t.width == width && t.height == height) return LC_OK;
    const GlApi& gl = ctx->gl;
    t.destroy_gl(gl);
    // The host's unpack buffer would turn the texture's null data into an offset in it.
    auto saved = ctx->guard("lc_draw", kStatePixelStore | kStateRenderbuffer);
    set_module_pixel_store(gl);
    gl.GenTextures(1, &t.texture);
    gl.BindTexture(GL_TEXTURE_2D, t.texture);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32UI, width, height, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, nullptr);
    // Integer textures are complete only unfiltered; the draw reads texelFetch.
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.GenRenderbuffers(1, &t.depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, t.depth);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
    gl.GenFramebuffers(1, &t.framebuffer);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, t.framebuffer);
    gl.FramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.texture, 0);
    gl.FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
    label_gl_object(gl, GL_TEXTURE, t.texture, "solid glass back faces");
    label_gl_object(gl, GL_FRAMEBUFFER, t.framebuffer, "solid glass back faces");
    t.width = width;
    t.height = height;
    if (drain_out_of_memory(gl)) {
        t.destroy_gl(gl);
        ctx->log.error("lc_draw: out of memory: GL ran out making the %dx%d back-face target of solid glass", width,
                       height);
        return LC_ERROR_OUT_OF_MEMORY;
    }
    if (gl.CheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        t.destroy_gl(gl);
        ctx->log.error("lc_draw: cannot render solid glass's RGBA32UI back-face target here");
        return LC_ERROR_UNSUPPORTED;
    }
    return LC_OK;
}

}  // namespace

lc_result render_back_faces(lc_context* ctx, const BackFaceObject& object, int unit) {
    const GlApi& gl = ctx->gl;
    const BackFaceProgram* program = ctx->programs.back_faces(gl, ctx->log);
    if (!program) return LC_ERROR_SHADER;
    auto saved = ctx->guard("lc_draw", kStateClear);
    // The draw that follows goes to the host's target and viewport: put back
    // here whatever the restore mode (LC_CONTEXT_SKIP_STATE_RESTORE too).
    GLint viewport[4], host_framebuffer = 0;
    gl.GetIntegerv(GL_VIEWPORT, viewport);
    gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &host_framebuffer);
    const auto back_to_the_host = [&] {
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(host_framebuffer));
        gl.Viewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    };
    gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
    if (lc_result r = resize(ctx, viewport[2] > 0 ? viewport[2] : 1, viewport[3] > 0 ? viewport[3] : 1)) {
        back_to_the_host();
        return r;
    }
    const BackFaceTarget& t = ctx->back_faces;
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, t.framebuffer);
    gl.Viewport(0, 0, t.width, t.height);
    TargetRaster raster;
    raster.depth = TargetRaster::kDepthTest;
    set_target_raster(gl, raster);
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_FRONT);  // the back faces alone: where the rays leave
    gl.FrontFace(object.mirrored ? GL_CW : GL_CCW);
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    const GLuint none[4] = {0, 0, 0, 0};  // a zero normal: no back face here
    gl.ClearBufferuiv(GL_COLOR, 0, none);
    gl.ClearDepthf(1.0f);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(program->program);
    gl.UniformMatrix4fv(program->model_to_clip, 1, GL_FALSE, glm::value_ptr(object.model_to_clip));
    gl.UniformMatrix3fv(program->normal_matrix, 1, GL_FALSE, glm::value_ptr(object.normal_matrix));
    draw_geometry(gl, object.mesh, *object.host_geometry);
    gl.BindTexture(GL_TEXTURE_2D, t.texture);
    back_to_the_host();
    return LC_OK;
}

}  // namespace lc::detail
