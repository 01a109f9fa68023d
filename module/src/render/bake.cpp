// lc_cubemap_bake's rendering: the generation stage. Each face is rendered
// (the module's items, then the host's callback) either into an offscreen
// framebuffer and read back into the CPU copy, the cubemap then built from
// that copy like any other (mips on the CPU, registered by the API), or,
// with LC_BAKE_ON_GPU, straight into level 0 of the cubemap's texture, its
// mips built there too and nothing read back unless the host asks.
#include "render/bake.h"

#include <algorithm>
#include <cstring>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl/gl_formats.h"
#include "gl/gl_texture.h"
#include "image/cube_faces.h"
#include "image/mips.h"
#include "image/pixel_format.h"
#include "math/half.h"
#include "render/draw.h"
#include "render/gpu_mips.h"

namespace lc::detail {
namespace {

// The face framebuffer: a colour renderbuffer of the bake's format and depth.
struct FaceTarget {
    GLuint framebuffer = 0, color = 0, depth = 0;

    bool create(const GlApi& gl, GLenum internal_format, uint32_t size) {
        gl.GenRenderbuffers(1, &color);
        gl.BindRenderbuffer(GL_RENDERBUFFER, color);
        gl.RenderbufferStorage(GL_RENDERBUFFER, internal_format, GLsizei(size), GLsizei(size));
        label_gl_object(gl, GL_RENDERBUFFER, color, "bake face colour");
        create_depth_and_framebuffer(gl, size);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
        return gl.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    }
    // LC_BAKE_ON_GPU: depth only, the colour being a face and level of
    // `texture` (attach() picks which; face 0, level 0 to begin with).
    bool create_on_texture(const GlApi& gl, GLuint texture, uint32_t size) {
        create_depth_and_framebuffer(gl, size);
        attach(gl, texture, 0, 0);
        return gl.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    }
    // The depth renderbuffer and the framebuffer holding it, left bound.
    void create_depth_and_framebuffer(const GlApi& gl, uint32_t size) {
        gl.GenRenderbuffers(1, &depth);
        gl.BindRenderbuffer(GL_RENDERBUFFER, depth);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, GLsizei(size), GLsizei(size));
        gl.GenFramebuffers(1, &framebuffer);
        gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
        label_gl_object(gl, GL_FRAMEBUFFER, framebuffer, "bake face target");
        label_gl_object(gl, GL_RENDERBUFFER, depth, "bake face depth");
    }
    // Binds the framebuffer with face `face`, level `level` of `texture` as its colour.
    void attach(const GlApi& gl, GLuint texture, int face, uint32_t level) const {
        gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face),
                                texture, GLint(level));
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

// Reads the bound framebuffer's size x size colour into `texels` (RGBA8,
// or RGBA16F through `floats`, one face's worth): the CPU copy's rows are
// the face's rows (see image/cube_faces.h).
void read_face(const GlApi& gl, uint32_t size, bool half_float, HostArray<float>* floats, HostBuffer* texels) {
    set_module_pixel_store(gl);
    if (half_float) {
        gl.ReadPixels(0, 0, GLsizei(size), GLsizei(size), GL_RGBA, GL_FLOAT, floats->data());
        for (size_t i = 0; i < size_t(size) * size * 4; ++i) {
            const uint16_t h = half_bits((*floats)[i]);
            std::memcpy(&(*texels)[2 * i], &h, 2);
        }
    } else {
        gl.ReadPixels(0, 0, GLsizei(size), GLsizei(size), GL_RGBA, GL_UNSIGNED_BYTE, texels->data());
    }
}

// Draws face `face` of the bake into the framebuffer bound: cleared (alpha
// 0 where nothing is drawn), the module's items, then the host's callback.
lc_result draw_face(lc_context* ctx, const lc_bake_desc& d, const char* label, int face) {
    const GlApi& gl = ctx->gl;
    const uint32_t size = d.size;
    const glm::vec3 eye(d.position[0], d.position[1], d.position[2]);
    const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, d.near_plane, d.far_plane);
    const CubeFace& f = kCubeFaces[face];
    const glm::mat4 view = glm::lookAt(eye, eye + glm::make_vec3(f.n), glm::make_vec3(f.v));
    GLint framebuffer = 0;
    gl.GetIntegerv(GL_FRAMEBUFFER_BINDING, &framebuffer);
    gl.Viewport(0, 0, GLsizei(size), GLsizei(size));
    // Each item's draw sets its own depth test, blending and culling, the
    // host's callback whatever it needs.
    TargetRaster raster;
    raster.depth = TargetRaster::kDepthWrites;
    raster.plain_fragments = false;
    set_target_raster(gl, raster);
    gl.ClearColor(d.background[0], d.background[1], d.background[2], 0.0f);  // nothing there: alpha 0
    gl.ClearDepthf(1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (uint32_t i = 0; i < d.item_count; ++i) {
        const lc_bake_item& item = d.items[i];
        lc_draw_desc draw{};
        draw.mesh = item.mesh;
        // Only what a bake uses (and the API checked): no environment term.
        std::memcpy(draw.material.base_color, item.material.base_color, sizeof draw.material.base_color);
        draw.material.base_texture = item.material.base_texture;
        draw.material.transparency = item.material.transparency;
        draw.material.double_sided = item.material.double_sided;
        std::memcpy(draw.model, item.model, sizeof draw.model);
        draw.light = item.light;  // {0}: unlit
        std::memcpy(draw.ambient, item.ambient, sizeof draw.ambient);
        draw.shadows = item.shadows;
        const glm::mat4 view_projection = projection * view;
        std::memcpy(draw.view_projection, glm::value_ptr(view_projection), sizeof draw.view_projection);
        std::memcpy(draw.camera_position, d.position, sizeof draw.camera_position);
        if (lc_result r = draw_surface(ctx, draw, DrawOptions{})) {
            // Out of memory is the program cache's one line already.
            if (r != LC_ERROR_OUT_OF_MEMORY)
                ctx->log.error("lc_cubemap_bake(%s): drawing item %u failed: %s", label, i, lc_result_string(r));
            return r;
        }
    }
    if (d.draw_face) {
        d.draw_face(lc_cube_face(face), glm::value_ptr(view), glm::value_ptr(projection), d.draw_user);
        gl.BindFramebuffer(GL_FRAMEBUFFER, GLuint(framebuffer));                // the host may have moved it
        ctx->take_host_errors("lc_cubemap_bake", "by the draw_face callback");  // not the bake's
    }
    return LC_OK;
}

// A cube texture with every face of `levels` levels allocated and nothing
// in it, left bound to nothing; 0 on GL_OUT_OF_MEMORY. The caller's guard
// saves the texture and pixel-store groups.
GLuint make_render_texture(const GlApi& gl, lc_pixel_format format, uint32_t size, uint32_t levels) {
    const GlFormat& f = gl_format(format);
    const GLuint texture = create_gl_texture(
        gl, GL_TEXTURE_CUBE_MAP, levels > 1 ? Mips::kUploadedMips : Mips::kNone, GL_CLAMP_TO_EDGE, [&] {
            for (uint32_t level = 0; level < levels; ++level) {
                const GLsizei s = GLsizei(level_size(size, level));
                for (int face = 0; face < 6; ++face)
                    gl.TexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), GLint(level), GLint(f.internal_format),
                                  s, s, 0, f.format, f.type, nullptr);
            }
            gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, GLint(levels - 1));
        });
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, 0);  // rendered into: no draw of the bake may sample it
    return texture;
}

// The next faces of the update's filtered chain, a face of a level at a
// time, until `texels` texels are filtered (at least one face).
lc_result filter_within_budget(lc_context* ctx, Cubemap* cubemap, uint32_t texels) {
    CubemapUpdate& u = cubemap->update;
    uint64_t spent = 0;
    while (u.levels_done < cubemap->mip_levels) {
        const uint64_t face_texels =
            uint64_t(level_size(cubemap->size, u.levels_done)) * level_size(cubemap->size, u.levels_done);
        const uint64_t fit = (texels - std::min<uint64_t>(spent, texels)) / face_texels;
        const uint32_t faces =
            uint32_t(std::min<uint64_t>(6 - u.level_faces_done, spent ? fit : std::max<uint64_t>(fit, 1)));
        if (faces == 0) break;
        if (lc_result r = build_filtered_mip_faces_on_gpu(ctx, u.back, cubemap->size, cubemap->format, u.levels_done,
                                                          u.level_faces_done, u.level_faces_done + faces,
                                                          "lc_cubemap_update_step", cubemap->label.c_str()))
            return r;
        spent += faces * face_texels;
        u.level_faces_done += faces;
        if (u.level_faces_done == 6) {
            ++u.levels_done;
            u.level_faces_done = 0;
        }
    }
    return LC_OK;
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
            gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
            if (lc_result r = draw_face(ctx, d, label, face)) {
                target.destroy(gl);
                return r;
            }
            read_face(gl, size, half_float, &floats, &faces[face]);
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

namespace {

// A GPU bake's texture of `levels` levels and its face target; RGBA16F is
// RGBA8, with a warning, where it cannot be rendered (no
// EXT_color_buffer_half_float), so *format may change. Under the caller's guard.
lc_result make_gpu_target(lc_context* ctx, const char* label, uint32_t size, uint32_t levels, lc_pixel_format* format,
                          GLuint* texture, FaceTarget* target) {
    const GlApi& gl = ctx->gl;
    for (;;) {
        if (!(*texture = make_render_texture(gl, *format, size, levels))) {
            ctx->log.error("lc_cubemap_bake(%s): GL out of memory for %u^2 faces", label, size);
            return LC_ERROR_OUT_OF_MEMORY;
        }
        if (target->create_on_texture(gl, *texture, size)) return LC_OK;
        target->destroy(gl);
        *target = FaceTarget{};
        gl.DeleteTextures(1, texture);
        *texture = 0;
        if (*format != LC_FORMAT_RGBA16F) {
            ctx->log.error("lc_cubemap_bake(%s): cannot render to an RGBA8 cube texture here", label);
            return LC_ERROR_UNSUPPORTED;
        }
        ctx->log.warning(
            "lc_cubemap_bake(%s): RGBA16F is not colour-renderable here (no EXT_color_buffer_half_float); "
            "baked as RGBA8",
            label);
        *format = LC_FORMAT_RGBA8;
    }
}

// Faces [first, first + count) of the bake, into level 0 of `texture`.
lc_result draw_faces_on_gpu(lc_context* ctx, const lc_bake_desc& d, const char* label, GLuint texture,
                            const FaceTarget& target, uint32_t first, uint32_t count) {
    for (uint32_t face = first; face < first + count; ++face) {
        target.attach(ctx->gl, texture, int(face), 0);
        if (lc_result r = draw_face(ctx, d, label, int(face))) return r;
        report(d, "bake faces", face + 1, 6);
    }
    return LC_OK;
}

// Levels [first, end) of the chain `d.mips` asks for, from the level below
// (level 0 first), on the GPU: the box chain by glGenerateMipmap, whole
// (any range asks for all of it), the filtered one by the lobe's shader.
lc_result build_mips_on_gpu(lc_context* ctx, const lc_bake_desc& d, const char* call, const char* label, GLuint texture,
                            lc_pixel_format format, uint32_t first, uint32_t end) {
    const GlApi& gl = ctx->gl;
    if (d.mips == LC_MIPS_GENERATE) {
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, texture);
        gl.GenerateMipmap(GL_TEXTURE_CUBE_MAP);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, 0);
    } else if (d.mips == LC_MIPS_FILTERED) {
        if (lc_result r = build_filtered_mip_levels_on_gpu(ctx, texture, d.size, format, first, end, call, label))
            return r;
    }
    report(d, "mips", end - 1, full_mip_levels(d.size) - 1);
    return LC_OK;
}

}  // namespace

void start_gpu_cubemap(const lc_bake_desc& d, Cubemap* cubemap) {
    cubemap->size = d.size;
    cubemap->format = d.format;
    cubemap->mip_levels = d.mips == LC_MIPS_NONE ? 1 : full_mip_levels(d.size);
    cubemap->keeps_cpu_copy = (d.flags & LC_BAKE_KEEP_CPU_COPY) != 0;
    cubemap->baked_on_gpu = true;
}

lc_result bake_cubemap_on_gpu(lc_context* ctx, const lc_bake_desc& d, const char* label, Cubemap* cubemap) {
    const GlApi& gl = ctx->gl;
    start_gpu_cubemap(d, cubemap);
    const uint32_t size = cubemap->size;
    const uint32_t levels = cubemap->mip_levels;
    const bool keep_cpu_copy = cubemap->keeps_cpu_copy;
    auto saved = ctx->guard("lc_cubemap_bake", kStateAll, LC_MAX_TEXTURE_UNITS, lc_context::kGuardWatchesOutOfMemory);
    GLuint texture = 0;
    FaceTarget target;
    const auto release = [&] {
        target.destroy(gl);
        target = FaceTarget{};
        if (texture) gl.DeleteTextures(1, &texture);
        texture = 0;
    };
    const auto fail = [&](lc_result r) {
        release();
        return r;
    };
    lc_pixel_format format = d.format;
    if (lc_result r = make_gpu_target(ctx, label, size, levels, &format, &texture, &target)) return r;
    const bool half_float = format == LC_FORMAT_RGBA16F;
    // The CPU copy the host asked for, allocated before anything is drawn.
    HostArray<float> floats;
    if (keep_cpu_copy) {
        bool allocated = floats.allocate(ctx->allocator, half_float ? size_t(size) * size * 4 : 0);
        for (int face = 0; face < 6 && allocated; ++face) {
            cubemap->faces[face].clear();
            for (uint32_t level = 0; level < levels && allocated; ++level) {
                HostBuffer bytes;
                allocated = bytes.allocate(ctx->allocator, level_bytes(*pixel_format(format), size, level)) &&
                            cubemap->faces[face].push_back(std::move(bytes));
            }
        }
        if (!allocated) {
            for (auto& face : cubemap->faces) face.clear();
            release();
            return out_of_memory(ctx, "lc_cubemap_bake", label, "the CPU copy (LC_BAKE_KEEP_CPU_COPY)");
        }
    }
    if (lc_result r = draw_faces_on_gpu(ctx, d, label, texture, target, 0, 6)) return fail(r);
    if (levels > 1)
        if (lc_result r = build_mips_on_gpu(ctx, d, "lc_cubemap_bake", label, texture, format, 1, levels))
            return fail(r);
    // LC_BAKE_KEEP_CPU_COPY: the one read-back, of the finished chain.
    if (keep_cpu_copy)
        for (uint32_t level = 0; level < levels; ++level)
            for (int face = 0; face < 6; ++face) {
                target.attach(gl, texture, face, level);
                read_face(gl, level_size(size, level), half_float, &floats, &cubemap->faces[face][level]);
            }
    target.destroy(gl);
    target = FaceTarget{};
    if (!ctx->check_gl_errors("lc_cubemap_bake")) return fail(LC_ERROR_GL);
    label_gl_object(gl, GL_TEXTURE, texture, "cubemap", label);
    cubemap->texture = texture;
    cubemap->format = format;  // RGBA8 where RGBA16F could not be rendered
    return LC_OK;
}

lc_result update_step_on_gpu(lc_context* ctx, Cubemap* cubemap, const lc_update_budget& budget, int* complete) {
    const GlApi& gl = ctx->gl;
    CubemapUpdate& u = cubemap->update;
    const char* label = cubemap->label.c_str();
    auto saved =
        ctx->guard("lc_cubemap_update_step", kStateAll, LC_MAX_TEXTURE_UNITS, lc_context::kGuardWatchesOutOfMemory);
    FaceTarget target{u.framebuffer, 0, u.depth};
    if (!u.back) {  // the first update: the second texture
        lc_pixel_format format = cubemap->format;
        if (lc_result r = make_gpu_target(ctx, label, cubemap->size, cubemap->mip_levels, &format, &u.back, &target))
            return r;
        cubemap->format = format;  // a deferred bake's first step may fall back to RGBA8
        u.framebuffer = target.framebuffer;
        u.depth = target.depth;
        label_gl_object(gl, GL_TEXTURE, u.back, "cubemap", label);  // the two swap roles
    }
    const uint32_t faces = std::min(budget.faces ? budget.faces : 1u, 6u - u.faces_done);
    if (lc_result r = draw_faces_on_gpu(ctx, u.desc, label, u.back, target, u.faces_done, faces)) return r;
    u.faces_done += faces;
    *complete = 0;
    const uint32_t levels = cubemap->mip_levels;
    if (u.faces_done == 6 && u.levels_done < levels) {
        if (cubemap->mips == LC_MIPS_FILTERED && budget.mip_texels) {
            if (lc_result r = filter_within_budget(ctx, cubemap, budget.mip_texels)) return r;
        } else {  // a box chain, or the whole filtered one
            if (lc_result r = build_mips_on_gpu(ctx, u.desc, "lc_cubemap_update_step", label, u.back, cubemap->format,
                                                u.levels_done, levels))
                return r;
            u.levels_done = levels;
        }
    }
    if (u.faces_done == 6 && u.levels_done == levels) {
        // Complete: draws read it from now on; the old one is the next update's.
        std::swap(cubemap->texture, u.back);
        u.active = false;
        cubemap->first_bake_pending = false;
        *complete = 1;
    }
    if (!ctx->check_gl_errors("lc_cubemap_update_step")) return LC_ERROR_GL;
    return LC_OK;
}

}  // namespace lc::detail
