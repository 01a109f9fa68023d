// Saves the host's GL state a call is about to change and restores it when
// the call returns. Groups match the list in localcube.h; a call names only
// the groups it touches, so it queries no more than it must.
#pragma once

#include <cstdint>

#include "gl/gl_api.h"

namespace lc::detail {

enum GlStateGroup : uint32_t {
    kStateProgram = 1u << 0,      // current program
    kStateVertexArray = 1u << 1,  // VAO and GL_ARRAY_BUFFER bindings
    kStateTextures = 1u << 2,     // active unit; 2D, cube and sampler bindings of units 0..N-1
    kStateFramebuffer = 1u << 3,  // draw and read framebuffer bindings
    kStateViewport = 1u << 4,
    kStateRaster = 1u << 5,       // depth, blend, cull, front face, polygon offset, stencil/scissor enables,
                                  // colour mask, seamless
    kStatePixelStore = 1u << 6,   // pack/unpack parameters and the pixel pack/unpack buffer bindings
    kStateUniformBuffers = 1u << 7,  // GL_UNIFORM_BUFFER_BINDING and indexed bindings 0..7 (buffer, start, size)
    kStateAll = 0xFFu
};

class GlStateGuard {
public:
    // Saves `groups` (none at all when `enabled` is false). `texture_units`
    // is how many units from 0 up the call binds textures on.
    GlStateGuard(const GlApi& gl, uint32_t groups, int texture_units, bool enabled);
    ~GlStateGuard();

    GlStateGuard(const GlStateGuard&) = delete;
    GlStateGuard& operator=(const GlStateGuard&) = delete;

private:
    static constexpr int kMaxUnits = LC_MAX_TEXTURE_UNITS;

    const GlApi& gl_;
    uint32_t groups_;
    int units_;

    GLint program_ = 0;
    GLint vertex_array_ = 0, array_buffer_ = 0;
    GLint active_texture_ = 0;
    GLint texture_2d_[kMaxUnits] = {}, texture_cube_[kMaxUnits] = {}, sampler_[kMaxUnits] = {};
    GLint draw_framebuffer_ = 0, read_framebuffer_ = 0;
    GLint viewport_[4] = {};
    GLboolean depth_test_ = 0, depth_mask_ = 0, blend_ = 0, cull_face_ = 0, stencil_test_ = 0,
              scissor_test_ = 0, seamless_ = 0, polygon_offset_fill_ = 0;
    GLfloat polygon_offset_factor_ = 0.0f, polygon_offset_units_ = 0.0f;
    GLint depth_func_ = 0, cull_mode_ = 0, front_face_ = 0;
    GLboolean color_mask_[4] = {};
    GLint pixel_store_[10] = {};
    GLint pack_buffer_ = 0, unpack_buffer_ = 0;
    static constexpr int kUniformBufferBindings = 8;
    GLint uniform_buffer_ = 0, uniform_buffers_[kUniformBufferBindings] = {};
    GLint64 uniform_buffer_start_[kUniformBufferBindings] = {}, uniform_buffer_size_[kUniformBufferBindings] = {};
};

// The pixel-store parameters saved by kStatePixelStore, with the values the
// module sets while it uploads or reads tightly packed pixels.
struct PixelStoreParameter {
    GLenum name;
    GLint module_value;
};
extern const PixelStoreParameter kPixelStoreParameters[10];

// Sets every pixel-store parameter to the module's value and unbinds the
// pixel pack/unpack buffers, so client-memory transfers are tightly packed.
void set_module_pixel_store(const GlApi& gl);

}  // namespace lc::detail
