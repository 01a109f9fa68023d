// LC_MIPS_FILTERED on the GPU: each level of each face is one full-screen
// triangle into a framebuffer holding that face and level, whose fragment
// shader (shaders_gles/filter_lobe.frag) gathers the level before it.
#include "render/gpu_mips.h"

#include <algorithm>
#include <cmath>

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

// The squared chord |a - b|^2 = 2 - 2 cos(angle) between two unit
// directions the lobe's cut apart.
float lobe_max_chord2(const FilterStep& step) { return float(2.0 - 2.0 * std::cos(double(step.radius))); }

// The lobe's exponent -angle^2 / (2 sigma^2), in powers of two, as
// out[0] x + out[1] x^2 + out[2] x^3 of the squared chord x, equal to it at
// a third, two thirds and all of the cut's: the shader's weight is one exp2
// of it, no trigonometry per texel. Off by at most 1e-5 (in powers of two)
// for cuts up to 0.65 rad, 1e-3 at 1.3 rad (the 2x2 level), 0.16 at 2.6 rad
// (the 1x1 level, whose 24 source texels the test still finds within 1/255).
void lobe_cubic(const FilterStep& step, float out[3]) {
    const double max_chord2 = lobe_max_chord2(step);
    const double scale = -1.0 / (2.0 * double(step.sigma) * step.sigma * std::log(2.0));
    double x[3], y[3];
    for (int i = 0; i < 3; ++i) {
        x[i] = max_chord2 * (i + 1) / 3.0;
        const double angle = 2.0 * std::asin(std::min(0.5 * std::sqrt(x[i]), 1.0));
        y[i] = scale * angle * angle / x[i];  // a1 + a2 x + a3 x^2
    }
    // The quadratic through (x[i], y[i]), in Newton's form.
    const double d01 = (y[1] - y[0]) / (x[1] - x[0]), d12 = (y[2] - y[1]) / (x[2] - x[1]);
    const double d012 = (d12 - d01) / (x[2] - x[0]);
    out[2] = float(d012);
    out[1] = float(d01 - d012 * (x[0] + x[1]));
    out[0] = float(y[0] - d01 * x[0] + d012 * x[0] * x[1]);
}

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
    // LINEAR: one tap blends a 2 x 2 block of source texels by the weights
    // the shader places it for.
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    // Level L - 1 alone is sampled while L is drawn: no feedback loop.
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BASE_LEVEL, GLint(level - 1));
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, GLint(level - 1));

    GLuint framebuffer = 0, vertex_array = 0;
    gl.GenFramebuffers(1, &framebuffer);
    gl.GenVertexArrays(1, &vertex_array);  // no attributes: the triangle comes from gl_VertexID
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.BindVertexArray(vertex_array);
    label_gl_object(gl, GL_FRAMEBUFFER, framebuffer, "GPU mip filter target", label);
    set_target_raster(gl, TargetRaster{});  // colour alone: no depth, blending or culling
    gl.UseProgram(program->program);
    gl.Uniform1i(program->source, 0);
    static const FaceTable kFaceTable;
    gl.Uniform3fv(program->faces, 3 * LC_FACE_COUNT, kFaceTable.values);
    const FilterStep step = filtered_mip_step(size, level);
    const uint32_t target_size = level_size(size, level);
    gl.Uniform1f(program->radius, step.radius);
    gl.Uniform1f(program->sin_radius, std::sin(step.radius));
    gl.Uniform1f(program->max_chord2, lobe_max_chord2(step));
    float lobe[3];
    lobe_cubic(step, lobe);
    gl.Uniform3fv(program->lobe, 1, lobe);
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
