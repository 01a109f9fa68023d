// lc_cubemap_bake's rendering: the generation stage. Each face is rendered into an
// offscreen framebuffer (the module's items, then the host's callback),
// read back into the CPU copy, and the cubemap is built from that copy like
// any other: mips on the CPU, then registered by the API.
#include "render/bake.h"

#include <cstring>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl/gl_formats.h"
#include "image/cube_faces.h"
#include "image/mips.h"
#include "image/pixel_format.h"
#include "math/half.h"
#include "render/draw.h"

namespace lc::detail {
namespace {

// The face framebuffer: a colour renderbuffer of the bake's format and depth.
struct FaceTarget {
    GLuint framebuffer = 0, color = 0, depth = 0;

    bool create(const GlApi& gl, GLenum internal_format, uint32_t size) {
        gl.GenRenderbuffers(1, &color);
        gl.BindRenderbuffer(GL_RENDERBUFFER, color);
        gl.RenderbufferStorage(GL_RENDERBUFFER, internal_format, GLsizei(size), GLsizei(size));
        gl.GenRenderbuffers(1, &depth);
        gl.BindRenderbuffer(GL_RENDERBUFFER, depth);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, GLsizei(size), GLsizei(size));
        gl.GenFramebuffers(1, &framebuffer);
        gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
        label_gl_object(gl, GL_FRAMEBUFFER, framebuffer, "bake face target");
        label_gl_object(gl, GL_RENDERBUFFER, color, "bake face colour");
        label_gl_object(gl, GL_RENDERBUFFER, depth, "bake face depth");
        return gl.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    }
    void destroy(const GlApi& gl) {
        if (framebuffer) gl.DeleteFramebuffers(1, &framebuffer);
        if (color) gl.DeleteRenderbuffers(1, &color);
        if (depth) gl.DeleteRenderbuffers(1, &depth);
    }
};

void report(const lc_bake_desc& d, const char* stage, uint32_t done, uint32_t total) {
    if (d.progress) d.progress(stage, done, total, d.progress_user);
}

}  // namespace

lc_bake_desc bake_desc_defaults(const lc_bake_desc& d) {
    lc_bake_desc r = d;
    if (r.size == 0) r.size = 256;
    if (r.near_plane == 0.0f) r.near_plane = 0.01f;
    if (r.far_plane == 0.0f) r.far_plane = 1000.0f;
    if (!r.label) r.label = "baked cubemap";
    return r;
}

lc_result bake_cubemap(lc_context* ctx, const lc_bake_desc& d, const char* label, CubemapImage* out) {
    const uint32_t size = d.size;
    const float near_plane = d.near_plane, far_plane = d.far_plane;
    const bool half_float = d.format == LC_FORMAT_RGBA16F;
    const GlApi& gl = ctx->gl;

    CubemapImage* cubemap = out;
    cubemap->size = size;
    cubemap->format = d.format;
    {
        // Every group: the host's draw_face callback may change any of them.
        auto saved = ctx->guard("lc_cubemap_bake", kStateAll, LC_MAX_TEXTURE_UNITS);
        FaceTarget target;
        if (!target.create(gl, gl_format(d.format).internal_format, size)) {
            target.destroy(gl);
            ctx->log.error("lc_cubemap_bake(%s): cannot render to %s here%s", label, half_float ? "RGBA16F" : "RGBA8",
                           half_float ? " (EXT_color_buffer_half_float or _float missing?)" : "");
            return LC_ERROR_UNSUPPORTED;
        }
        const glm::vec3 eye(d.position[0], d.position[1], d.position[2]);
        const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, near_plane, far_plane);
        // The read-back buffers, allocated before any face is drawn.
        HostArray<float> floats;
        HostBuffer faces[6];
        bool allocated = floats.allocate(ctx->allocator, half_float ? size_t(size) * size * 4 : 0);
        for (int face = 0; face < 6 && allocated; ++face)
            allocated = faces[face].allocate(ctx->allocator, level_bytes(*pixel_format(d.format), size, 0));
        if (!allocated) {
            target.destroy(gl);
            return out_of_memory(ctx, "lc_cubemap_bake", label, "the faces' read-back buffers");
        }
        for (int face = 0; face < 6; ++face) {
            const CubeFace& f = kCubeFaces[face];
            const glm::mat4 view = glm::lookAt(eye, eye + glm::make_vec3(f.n), glm::make_vec3(f.v));
            gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
            gl.Viewport(0, 0, GLsizei(size), GLsizei(size));
            gl.Disable(GL_SCISSOR_TEST);
            gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            gl.DepthMask(GL_TRUE);
            gl.ClearColor(d.background[0], d.background[1], d.background[2], 0.0f);  // nothing there: alpha 0
            gl.ClearDepthf(1.0f);
            gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            for (uint32_t i = 0; i < d.item_count; ++i) {
                const lc_bake_item& item = d.items[i];
                lc_draw_desc draw{};
                draw.mesh = item.mesh;
                // Unlit, and only what a bake uses (and the API checked): nothing else can fail the draw.
                std::memcpy(draw.material.base_color, item.material.base_color, sizeof draw.material.base_color);
                draw.material.base_texture = item.material.base_texture;
                draw.material.transparency = item.material.transparency;
                draw.material.double_sided = item.material.double_sided;
                std::memcpy(draw.model, item.model, sizeof draw.model);
                const glm::mat4 view_projection = projection * view;
                std::memcpy(draw.view_projection, glm::value_ptr(view_projection), sizeof draw.view_projection);
                std::memcpy(draw.camera_position, d.position, sizeof draw.camera_position);
                if (lc_result r = draw_surface(ctx, draw, DrawOptions{})) {
                    target.destroy(gl);
                    // Out of memory is the program cache's one line already.
                    if (r != LC_ERROR_OUT_OF_MEMORY)
                        ctx->log.error("lc_cubemap_bake(%s): drawing item %u failed: %s", label, i,
                                       lc_result_string(r));
                    return r;
                }
            }
            if (d.draw_face) {
                d.draw_face(lc_cube_face(face), glm::value_ptr(view), glm::value_ptr(projection), d.draw_user);
                gl.BindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer);            // the host may have moved it
                ctx->take_host_errors("lc_cubemap_bake", "by the draw_face callback");  // not the bake's
            }
            // Read the face into the CPU copy; its rows are the face's rows (see image/cube_faces.h).
            set_module_pixel_store(gl);
            HostBuffer& texels = faces[face];
            if (half_float) {
                gl.ReadPixels(0, 0, GLsizei(size), GLsizei(size), GL_RGBA, GL_FLOAT, floats.data());
                for (size_t i = 0; i < floats.size(); ++i) {
                    const uint16_t h = half_bits(floats[i]);
                    std::memcpy(&texels[2 * i], &h, 2);
                }
            } else {
                gl.ReadPixels(0, 0, GLsizei(size), GLsizei(size), GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
            }
            report(d, "bake faces", uint32_t(face + 1), 6);
        }
        target.destroy(gl);
        if (!ctx->check_gl_errors("lc_cubemap_bake")) return LC_ERROR_GL;
        for (int face = 0; face < 6; ++face) {
            cubemap->faces[face].clear();
            cubemap->faces[face].push_back(std::move(faces[face]));
        }
    }
    if (d.mips == LC_MIPS_GENERATE) {
        if (!generate_box_mips(cubemap))
            return out_of_memory(ctx, "lc_cubemap_bake", label, "a level of the box-filtered mip chain");
        report(d, "mips", 1, 1);
    } else if (d.mips == LC_MIPS_FILTERED) {
        if (!generate_filtered_mips(cubemap, d.progress, d.progress_user))
            return out_of_memory(ctx, "lc_cubemap_bake", label, "the filtered mip chain");
    }
    return LC_OK;
}

}  // namespace lc::detail
