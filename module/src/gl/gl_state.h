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
    kStateRaster = 1u << 5,          // depth, blend, cull, front face, polygon offset, stencil/scissor/
                                     // rasterizer-discard enables, colour mask, seamless
    kStatePixelStore = 1u << 6,      // pack/unpack parameters and the pixel pack/unpack buffer bindings
    kStateClear = 1u << 7,           // clear colour, depth and stencil values
    kStateRenderbuffer = 1u << 8,    // GL_RENDERBUFFER_BINDING
    kStateUniformBuffers = 1u << 9,  // the generic GL_UNIFORM_BUFFER binding and the indexed bindings
                                     // 0..kModuleUniformBindings-1 (buffer, offset, size)
    kStateAll = 0x3FFu
};

// The uniform-buffer binding points the module binds its std140 blocks at:
// 0..kModuleUniformBindings-1. Points above are never touched.
constexpr int kModuleUniformBindings = 8;

class GlStateGuard {
public:
    // Saves `groups` (none at all when `enabled` is false). `texture_units`
    // is how many units from 0 up the call binds textures on.
    // `debug_group` (a public call's name): its GL work is a KHR_debug group
    // "localcube <name>" in frame captures, where the context has KHR_debug
    // and the host's group stack has room (a full one is left alone).
    GlStateGuard(const GlApi& gl, uint32_t groups, int texture_units, bool enabled, const char* debug_group = nullptr);
    ~GlStateGuard();

    // Drops what was saved without a GL call (the GL context is lost): the
    // destructor then restores nothing.
    void forget() {
        groups_ = 0;
        grouped_ = false;
    }
    bool saves_anything() const { return groups_ != 0; }

    GlStateGuard(const GlStateGuard&) = delete;
    GlStateGuard& operator=(const GlStateGuard&) = delete;

private:
    static constexpr int kMaxUnits = LC_MAX_TEXTURE_UNITS;

    const GlApi& gl_;
    uint32_t groups_;
    int units_;
    bool grouped_ = false;  // pushed a debug group, popped last

    GLint program_ = 0;
    bool program_pending_deletion_ = false;  // glDeleteProgram'd while current: gone once unbound
    GLint vertex_array_ = 0, array_buffer_ = 0;
    GLint active_texture_ = 0;
    GLint texture_2d_[kMaxUnits] = {}, texture_cube_[kMaxUnits] = {}, sampler_[kMaxUnits] = {};
    GLint draw_framebuffer_ = 0, read_framebuffer_ = 0;
    GLint viewport_[4] = {};
    GLboolean depth_test_ = 0, depth_mask_ = 0, blend_ = 0, cull_face_ = 0, stencil_test_ = 0, scissor_test_ = 0,
              seamless_ = 0, polygon_offset_fill_ = 0, rasterizer_discard_ = 0;
    GLfloat polygon_offset_factor_ = 0.0f, polygon_offset_units_ = 0.0f;
    GLint depth_func_ = 0, cull_mode_ = 0, front_face_ = 0;
    GLboolean color_mask_[4] = {};
    GLint pixel_store_[10] = {};
    GLint pack_buffer_ = 0, unpack_buffer_ = 0;
    GLfloat clear_color_[4] = {}, clear_depth_ = 0.0f;
    GLint clear_stencil_ = 0;
    GLint renderbuffer_ = 0;
    GLint uniform_buffer_ = 0, uniform_buffers_[kModuleUniformBindings] = {};
    GLint64 uniform_offsets_[kModuleUniformBindings] = {}, uniform_sizes_[kModuleUniformBindings] = {};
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

// The raster state of a render into one of the module's own targets (a
// bake face, a level of the GPU mip filter, a shadow map), set under a
// guard saving kStateRaster. Every one turns off the host's scissor test
// and rasterizer discard (either would leave the target partly or wholly
// unwritten); the rest differs, so each caller names its own here.
struct TargetRaster {
    bool color_writes = true;  // every channel; false: none (a depth-only target)
    enum Depth {
        kDepthOff,     // no depth test
        kDepthWrites,  // depth writes on (the target's clear needs them), the test left to the draws
        kDepthTest,    // test (GL_LESS) and writes
    } depth = kDepthOff;
    // Blending, stencil and face culling off; false leaves them to the draws
    // that follow, which set their own.
    bool plain_fragments = true;
};
void set_target_raster(const GlApi& gl, const TargetRaster& raster);

}  // namespace lc::detail
