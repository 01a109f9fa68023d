#include "gl/gl_state.h"

#include <algorithm>
#include <cstdio>

namespace lc::detail {

const PixelStoreParameter kPixelStoreParameters[10] = {
    {GL_PACK_ALIGNMENT, 4},      {GL_PACK_ROW_LENGTH, 0},    {GL_PACK_SKIP_ROWS, 0},   {GL_PACK_SKIP_PIXELS, 0},
    {GL_UNPACK_ALIGNMENT, 4},    {GL_UNPACK_ROW_LENGTH, 0},  {GL_UNPACK_SKIP_ROWS, 0}, {GL_UNPACK_SKIP_PIXELS, 0},
    {GL_UNPACK_IMAGE_HEIGHT, 0}, {GL_UNPACK_SKIP_IMAGES, 0},
};

void set_module_pixel_store(const GlApi& gl) {
    for (const PixelStoreParameter& p : kPixelStoreParameters) gl.PixelStorei(p.name, p.module_value);
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
}

void set_target_raster(const GlApi& gl, const TargetRaster& raster) {
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_RASTERIZER_DISCARD);
    const GLboolean color = raster.color_writes ? GL_TRUE : GL_FALSE;
    gl.ColorMask(color, color, color, color);
    if (raster.depth == TargetRaster::kDepthOff) {
        gl.Disable(GL_DEPTH_TEST);
    } else {
        if (raster.depth == TargetRaster::kDepthTest) {
            gl.Enable(GL_DEPTH_TEST);
            gl.DepthFunc(GL_LESS);
        }
        gl.DepthMask(GL_TRUE);
    }
    if (raster.plain_fragments) {
        gl.Disable(GL_BLEND);
        gl.Disable(GL_STENCIL_TEST);
        gl.Disable(GL_CULL_FACE);
    }
}

namespace {

void set_enabled(const GlApi& gl, GLenum cap, GLboolean on) {
    if (on)
        gl.Enable(cap);
    else
        gl.Disable(cap);
}

}  // namespace

GlStateGuard::GlStateGuard(const GlApi& gl, uint32_t groups, int texture_units, bool enabled, const char* debug_group)
    : gl_(gl), groups_(enabled ? groups : 0), units_(texture_units < kMaxUnits ? texture_units : kMaxUnits) {
    if (debug_group && gl.PushDebugGroup) {
        GLint depth = 0;
        gl.GetIntegerv(kGlDebugGroupStackDepth, &depth);
        if (depth < gl.max_debug_group_depth) {
            char message[64];  // no allocation per draw
            const int length = std::snprintf(message, sizeof message, "localcube %s", debug_group);
            gl.PushDebugGroup(kGlDebugSourceApplication, 0, GLsizei(std::min<int>(length, sizeof message - 1)),
                              message);
            grouped_ = true;
        }
    }
    if (groups_ & kStateProgram) {
        gl.GetIntegerv(GL_CURRENT_PROGRAM, &program_);
        if (program_) {
            GLint deleted = GL_FALSE;
            gl.GetProgramiv(GLuint(program_), GL_DELETE_STATUS, &deleted);
            program_pending_deletion_ = deleted == GL_TRUE;
        }
    }
    if (groups_ & kStateVertexArray) {
        gl.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertex_array_);
        gl.GetIntegerv(GL_ARRAY_BUFFER_BINDING, &array_buffer_);
    }
    if (groups_ & kStateTextures) {
        gl.GetIntegerv(GL_ACTIVE_TEXTURE, &active_texture_);
        for (int unit = 0; unit < units_; ++unit) {
            gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
            gl.GetIntegerv(GL_TEXTURE_BINDING_2D, &texture_2d_[unit]);
            gl.GetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &texture_cube_[unit]);
            gl.GetIntegerv(GL_SAMPLER_BINDING, &sampler_[unit]);
        }
    }
    if (groups_ & kStateFramebuffer) {
        gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_framebuffer_);
        gl.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_framebuffer_);
    }
    if (groups_ & kStateViewport) gl.GetIntegerv(GL_VIEWPORT, viewport_);
    if (groups_ & kStateRaster) {
        depth_test_ = gl.IsEnabled(GL_DEPTH_TEST);
        gl.GetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask_);
        gl.GetIntegerv(GL_DEPTH_FUNC, &depth_func_);
        blend_ = gl.IsEnabled(GL_BLEND);
        cull_face_ = gl.IsEnabled(GL_CULL_FACE);
        gl.GetIntegerv(GL_CULL_FACE_MODE, &cull_mode_);
        gl.GetIntegerv(GL_FRONT_FACE, &front_face_);
        polygon_offset_fill_ = gl.IsEnabled(GL_POLYGON_OFFSET_FILL);
        gl.GetFloatv(GL_POLYGON_OFFSET_FACTOR, &polygon_offset_factor_);
        gl.GetFloatv(GL_POLYGON_OFFSET_UNITS, &polygon_offset_units_);
        stencil_test_ = gl.IsEnabled(GL_STENCIL_TEST);
        scissor_test_ = gl.IsEnabled(GL_SCISSOR_TEST);
        rasterizer_discard_ = gl.IsEnabled(GL_RASTERIZER_DISCARD);
        gl.GetBooleanv(GL_COLOR_WRITEMASK, color_mask_);
        if (!gl.is_gles) seamless_ = gl.IsEnabled(kGlTextureCubeMapSeamless);
    }
    if (groups_ & kStatePixelStore) {
        for (int i = 0; i < 10; ++i) gl.GetIntegerv(kPixelStoreParameters[i].name, &pixel_store_[i]);
        gl.GetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &pack_buffer_);
        gl.GetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &unpack_buffer_);
    }
    if (groups_ & kStateClear) {
        gl.GetFloatv(GL_COLOR_CLEAR_VALUE, clear_color_);
        gl.GetFloatv(GL_DEPTH_CLEAR_VALUE, &clear_depth_);
        gl.GetIntegerv(GL_STENCIL_CLEAR_VALUE, &clear_stencil_);
    }
    if (groups_ & kStateRenderbuffer) gl.GetIntegerv(GL_RENDERBUFFER_BINDING, &renderbuffer_);
    if (groups_ & kStateUniformBuffers) {
        gl.GetIntegerv(GL_UNIFORM_BUFFER_BINDING, &uniform_buffer_);
        for (int i = 0; i < kModuleUniformBindings; ++i) {
            gl.GetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, GLuint(i), &uniform_buffers_[i]);
            gl.GetInteger64i_v(GL_UNIFORM_BUFFER_START, GLuint(i), &uniform_offsets_[i]);
            gl.GetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, GLuint(i), &uniform_sizes_[i]);
        }
    }
}

GlStateGuard::~GlStateGuard() {
    const GlApi& gl = gl_;
    if (grouped_) gl.PopDebugGroup();
    if (groups_ & kStateProgram) {
        if (program_pending_deletion_) {
            // Deleted while current, it lived only while it stayed current:
            // binding ours deleted it, and its name may since be reused, so
            // 0 is what the host has now (Dear ImGui #6220).
            GLint current = 0;
            gl.GetIntegerv(GL_CURRENT_PROGRAM, &current);
            if (current != program_) gl.UseProgram(0);
        } else {
            // A name that is no longer a program (a bake callback may delete
            // one) would be GL_INVALID_VALUE.
            const GLuint program = GLuint(program_);
            gl.UseProgram(program && gl.IsProgram(program) ? program : 0);
        }
    }
    if (groups_ & kStateVertexArray) {
        gl.BindVertexArray(GLuint(vertex_array_));
        gl.BindBuffer(GL_ARRAY_BUFFER, GLuint(array_buffer_));
    }
    if (groups_ & kStateTextures) {
        for (int unit = 0; unit < units_; ++unit) {
            gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
            gl.BindTexture(GL_TEXTURE_2D, GLuint(texture_2d_[unit]));
            gl.BindTexture(GL_TEXTURE_CUBE_MAP, GLuint(texture_cube_[unit]));
            gl.BindSampler(GLuint(unit), GLuint(sampler_[unit]));
        }
        gl.ActiveTexture(GLenum(active_texture_));
    }
    if (groups_ & kStateFramebuffer) {
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw_framebuffer_));
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_framebuffer_));
    }
    if (groups_ & kStateViewport) gl.Viewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
    if (groups_ & kStateRaster) {
        set_enabled(gl, GL_DEPTH_TEST, depth_test_);
        gl.DepthMask(depth_mask_);
        gl.DepthFunc(GLenum(depth_func_));
        set_enabled(gl, GL_BLEND, blend_);
        set_enabled(gl, GL_CULL_FACE, cull_face_);
        gl.CullFace(GLenum(cull_mode_));
        gl.FrontFace(GLenum(front_face_));
        set_enabled(gl, GL_POLYGON_OFFSET_FILL, polygon_offset_fill_);
        gl.PolygonOffset(polygon_offset_factor_, polygon_offset_units_);
        set_enabled(gl, GL_STENCIL_TEST, stencil_test_);
        set_enabled(gl, GL_SCISSOR_TEST, scissor_test_);
        set_enabled(gl, GL_RASTERIZER_DISCARD, rasterizer_discard_);
        gl.ColorMask(color_mask_[0], color_mask_[1], color_mask_[2], color_mask_[3]);
        if (!gl.is_gles) set_enabled(gl, kGlTextureCubeMapSeamless, seamless_);
    }
    if (groups_ & kStatePixelStore) {
        for (int i = 0; i < 10; ++i) gl.PixelStorei(kPixelStoreParameters[i].name, pixel_store_[i]);
        gl.BindBuffer(GL_PIXEL_PACK_BUFFER, GLuint(pack_buffer_));
        gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, GLuint(unpack_buffer_));
    }
    if (groups_ & kStateClear) {
        gl.ClearColor(clear_color_[0], clear_color_[1], clear_color_[2], clear_color_[3]);
        gl.ClearDepthf(clear_depth_);
        gl.ClearStencil(clear_stencil_);
    }
    if (groups_ & kStateRenderbuffer) gl.BindRenderbuffer(GL_RENDERBUFFER, GLuint(renderbuffer_));
    if (groups_ & kStateUniformBuffers) {
        for (int i = 0; i < kModuleUniformBindings; ++i) {
            // Size 0 is how GL reports glBindBufferBase (the whole buffer).
            const GLuint buffer = GLuint(uniform_buffers_[i]);
            if (buffer && uniform_sizes_[i] > 0)
                gl.BindBufferRange(GL_UNIFORM_BUFFER, GLuint(i), buffer, GLintptr(uniform_offsets_[i]),
                                   GLsizeiptr(uniform_sizes_[i]));
            else
                gl.BindBufferBase(GL_UNIFORM_BUFFER, GLuint(i), buffer);
        }
        gl.BindBuffer(GL_UNIFORM_BUFFER, GLuint(uniform_buffer_));  // last: the indexed binds set it too
    }
}

}  // namespace lc::detail
