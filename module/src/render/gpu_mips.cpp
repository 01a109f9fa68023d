// LC_MIPS_FILTERED on the GPU: each level of each face is one full-screen
// triangle into a framebuffer holding that face and level, whose fragment
// shader (shaders_gles/filter_lobe.frag) gathers the level before it.
#include "render/gpu_mips.h"

#include "gl/gl_texture.h"
#include "image/cube_faces.h"
#include "image/mips.h"
#include "image/pixel_format.h"

namespace lc::detail {
namespace {

// The texture's own parameters the pass changes, put back as found.
struct TextureParameters {
    static constexpr GLenum kNames[4] = {GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_MIN_FILTER,
                                         GL_TEXTURE_MAG_FILTER};
    GLint values[4] = {};

    void save(const GlApi& gl) {
        for (int i = 0; i < 4; ++i) gl.GetTexParameteriv(GL_TEXTURE_CUBE_MAP, kNames[i], &values[i]);
    }
    void restore(const GlApi& gl) const {
        for (int i = 0; i < 4; ++i) gl.TexParameteri(GL_TEXTURE_CUBE_MAP, kNames[i], values[i]);
    }
};

// Every face's n, u, v, in the order filter_lobe.frag's u_faces takes them.
struct FaceTable {
    float values[LC_FACE_COUNT * 9] = {};
    FaceTable() {
        for (int f = 0; f < LC_FACE_COUNT; ++f) {
            for (int i = 0; i < 3; ++i) {
                values[9 * f + i] = kCubeFaces[f].n[i];
                values[9 * f + 3 + i] = kCubeFaces[f].u[i];
                values[9 * f + 6 + i] = kCubeFaces[f].v[i];
            }
        }
    }
};

}  // namespace

lc_result build_filtered_mips_on_gpu(lc_context* ctx, GLuint texture, uint32_t size, lc_pixel_format format,
                                     uint32_t levels, const char* call, const char* label) {
    return build_filtered_mip_levels_on_gpu(ctx, texture, size, format, 1, levels, call, label);
}

lc_result build_filtered_mip_levels_on_gpu(lc_context* ctx, GLuint texture, uint32_t size, lc_pixel_format format,
                                           uint32_t first, uint32_t end, const char* call, const char* label) {
    for (uint32_t level = first ? first : 1; level < end; ++level)  // level 0 is the faces
        if (lc_result r =
                build_filtered_mip_faces_on_gpu(ctx, texture, size, format, level, 0, LC_FACE_COUNT, call, label))
            return r;
    return LC_OK;
}

lc_result build_filtered_mip_faces_on_gpu(lc_context* ctx, GLuint texture, uint32_t size, lc_pixel_format format,
                                          uint32_t level, uint32_t first_face, uint32_t end_face, const char* call,
                                          const char* label) {
    const GlApi& gl = ctx->gl;
    if (level == 0 || first_face >= end_face) return LC_OK;
    const FilterLobeProgram* program = ctx->programs.filter_lobe(gl, ctx->log);
    if (!program) return LC_ERROR_SHADER;

    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, texture);
    gl.BindSampler(0, 0);  // a sampler object would override the texture's filters
    TextureParameters found;
    found.save(gl);
    // NEAREST: a tap at a source texel's centre reads that texel alone.
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    // Level L - 1 alone is sampled while L is drawn: no feedback loop.
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BASE_LEVEL, GLint(level - 1));
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, GLint(level - 1));

    GLuint framebuffer = 0, vertex_array = 0;
    gl.GenFramebuffers(1, &framebuffer);
    gl.GenVertexArrays(1, &vertex_array);  // no attributes: the triangle comes from gl_VertexID
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.BindVertexArray(vertex_array);
    label_gl_object(gl, GL_FRAMEBUFFER, framebuffer, "GPU mip filter target", label);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_RASTERIZER_DISCARD);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.UseProgram(program->program);
    gl.Uniform1i(program->source, 0);
    static const FaceTable kFaceTable;
    gl.Uniform3fv(program->faces, 3 * LC_FACE_COUNT, kFaceTable.values);
    const FilterStep step = filtered_mip_step(size, level);
    const uint32_t target_size = level_size(size, level);
    gl.Uniform1f(program->sigma, step.sigma);
    gl.Uniform1f(program->radius, step.radius);
    gl.Uniform1i(program->source_size, GLint(level_size(size, level - 1)));
    gl.Uniform1f(program->target_size, float(target_size));
    gl.Viewport(0, 0, GLsizei(target_size), GLsizei(target_size));

    lc_result result = LC_OK;
    for (uint32_t face = first_face; face < end_face; ++face) {
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face),
                                texture, GLint(level));
        if (face == first_face && gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            const bool half_float = format == LC_FORMAT_RGBA16F;
            ctx->log.error("%s(%s): cannot render the mip chain to %s here%s", call, label,
                           half_float ? "RGBA16F" : "RGBA8",
                           half_float ? " (EXT_color_buffer_half_float or _float missing?)" : "");
            result = LC_ERROR_UNSUPPORTED;
            break;
        }
        gl.Uniform1i(program->target_face, GLint(face));
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
    }

    found.restore(gl);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, 0);
    gl.DeleteFramebuffers(1, &framebuffer);
    gl.DeleteVertexArrays(1, &vertex_array);
    if (drain_out_of_memory(gl)) {
        ctx->log.error("%s(%s): out of memory: GL ran out rendering the filtered mip chain", call, label);
        return LC_ERROR_OUT_OF_MEMORY;
    }
    return result;
}

}  // namespace lc::detail
