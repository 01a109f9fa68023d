// LC_MIPS_FILTERED built on the GPU (render/gpu_mips.cpp) against the CPU
// filter (image/filtered_mips.cpp) on the same level 0, level by level,
// with glGenerateMipmap's box chain as the control that must fail the same
// tolerances; and the pass's promises: the texture's parameters as found,
// no read-back during the call. (The host's GL state around it:
// gl_state_test.cpp.) The GPU levels are read back by the test itself.
#include <GLES3/gl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/context.h"
#include "image/cube_faces.h"
#include "image/mips.h"
#include "image/pixel_format.h"
#include "math/half.h"
#include "render/gpu_mips.h"
#include "support/gl_fixture.h"
#include "support/read_pixels_counter.h"

namespace lc_test {
namespace {

using lc::detail::CubemapImage;
using lc::detail::HostBuffer;
using lc::detail::level_size;

// Every texel of every level, as floats: [level][face][4 * texel + channel].
using Chain = std::vector<std::vector<std::vector<float>>>;

// Level 0 with detail at every scale: each texel's direction in RGB (a
// gradient across every seam), hashed noise in alpha, and a bright spot on
// the +X/+Z seam (over 1 only in RGBA16F; RGBA8 clamps it).
float texel_value(int face, uint32_t x, uint32_t y, uint32_t n, int channel, bool half_float) {
    const lc::detail::CubeFace& f = lc::detail::kCubeFaces[face];
    const float s = 2.0f * (x + 0.5f) / n - 1.0f, t = 2.0f * (y + 0.5f) / n - 1.0f;
    const glm::vec3 dir = glm::normalize(glm::vec3(f.n[0], f.n[1], f.n[2]) + s * glm::vec3(f.u[0], f.u[1], f.u[2]) +
                                         t * glm::vec3(f.v[0], f.v[1], f.v[2]));
    if (channel == 3) {
        uint32_t h = (uint32_t(face) * 73856093u) ^ (x * 19349663u) ^ (y * 83492791u);
        h = (h ^ (h >> 13)) * 0x5bd1e995u;
        return float((h ^ (h >> 15)) & 1023u) / 1023.0f;
    }
    const float spot = glm::dot(dir, glm::normalize(glm::vec3(1.0f, 0.2f, 1.0f))) > 0.995f ? 1.0f : 0.0f;
    const float base = 0.5f + 0.5f * dir[channel];
    return channel == 0 ? base + spot * (half_float ? 15.0f : 1.0f) : base;
}

CubemapImage level0(uint32_t size, lc_pixel_format format) {
    const bool half_float = format == LC_FORMAT_RGBA16F;
    CubemapImage c;
    c.size = size;
    c.format = format;
    for (int f = 0; f < 6; ++f) {
        std::vector<uint8_t> bytes(lc::detail::level_bytes(*lc::detail::pixel_format(format), size, 0));
        for (uint32_t y = 0; y < size; ++y) {
            for (uint32_t x = 0; x < size; ++x) {
                for (int ch = 0; ch < 4; ++ch) {
                    const float v = texel_value(f, x, y, size, ch, half_float);
                    const size_t i = 4 * (size_t(y) * size + x) + ch;
                    if (half_float) {
                        const uint16_t h = lc::detail::half_bits(v);
                        std::memcpy(&bytes[2 * i], &h, 2);
                    } else {
                        bytes[i] = uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
                    }
                }
            }
        }
        HostBuffer stored;
        EXPECT_TRUE(stored.assign(lc::detail::default_host_allocator(), bytes.data(), bytes.size()));
        c.faces[f].push_back(std::move(stored));
    }
    return c;
}

Chain chain_of(const CubemapImage& c) {
    Chain chain(c.mip_levels, std::vector<std::vector<float>>(6));
    for (uint32_t level = 0; level < c.mip_levels; ++level) {
        for (int f = 0; f < 6; ++f) {
            const HostBuffer& bytes = c.faces[f][level];
            const size_t count = 4 * size_t(level_size(c.size, level)) * level_size(c.size, level);
            for (size_t i = 0; i < count; ++i) {
                if (c.format == LC_FORMAT_RGBA16F) {
                    uint16_t h;
                    std::memcpy(&h, &bytes[2 * i], 2);
                    chain[level][f].push_back(lc::detail::half_to_float(h));
                } else {
                    chain[level][f].push_back(bytes[i] / 255.0f);
                }
            }
        }
    }
    return chain;
}

// How far a level is from the CPU's: mean and max over every channel of
// every texel; RGBA8 in steps of 1/255, RGBA16F relative to max(1, |cpu|).
struct Difference {
    double mean = 0, max = 0;
};
Difference difference(const Chain& gpu, const Chain& cpu, uint32_t level, bool half_float) {
    Difference d;
    size_t count = 0;
    for (int f = 0; f < 6; ++f) {
        for (size_t i = 0; i < cpu[level][f].size(); ++i) {
            const double a = gpu[level][f][i], b = cpu[level][f][i];
            const double e = half_float ? std::abs(a - b) / std::max(1.0, std::abs(b)) : std::abs(a - b) * 255.0;
            d.mean += e;
            d.max = std::max(d.max, e);
            ++count;
        }
    }
    d.mean /= double(count);
    return d;
}

// A GL that fails on demand: a fragment stage that does not compile, and
// GL_OUT_OF_MEMORY reported once after the first draw.
PFNGLSHADERSOURCEPROC g_real_shader_source = nullptr;
void GL_APIENTRY broken_shader_source(GLuint shader, GLsizei, const GLchar* const*, const GLint*) {
    const char* broken = "#version 300 es\nvoid main() { not glsl }\n";
    g_real_shader_source(shader, 1, &broken, nullptr);
}
PFNGLDRAWARRAYSPROC g_real_draw_arrays = nullptr;
PFNGLGETERRORPROC g_real_get_error = nullptr;
bool g_out_of_memory_pending = false;
void GL_APIENTRY drawing_runs_out(GLenum mode, GLint first, GLsizei count) {
    g_real_draw_arrays(mode, first, count);
    g_out_of_memory_pending = true;
}
GLenum GL_APIENTRY get_error_out_of_memory() {
    if (!g_out_of_memory_pending) return g_real_get_error();
    g_out_of_memory_pending = false;
    return GL_OUT_OF_MEMORY;
}

class GpuMips : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_TRUE(make_context());
        tex_storage_ =
            reinterpret_cast<PFNGLTEXSTORAGE2DPROC>(lc_platform_get_proc_address(platform_, "glTexStorage2D"));
        tex_sub_image_ =
            reinterpret_cast<PFNGLTEXSUBIMAGE2DPROC>(lc_platform_get_proc_address(platform_, "glTexSubImage2D"));
        ASSERT_TRUE(tex_storage_ && tex_sub_image_);
    }
    void TearDown() override {
        if (texture_) ctx_->gl.DeleteTextures(1, &texture_);
        GlTest::TearDown();
    }

    // The cubemap texture of `image`'s level 0 with storage for every level
    // (immutable, or each level by glTexImage2D as a GPU bake makes it), its
    // parameters set to what a cubemap of the module has.
    void make_texture(const CubemapImage& image, bool immutable = true) {
        const lc::detail::GlApi& gl = ctx_->gl;
        const bool half_float = image.format == LC_FORMAT_RGBA16F;
        const GLenum internal_format = half_float ? GL_RGBA16F : GL_RGBA8;
        const GLenum type = half_float ? GL_HALF_FLOAT : GL_UNSIGNED_BYTE;
        levels_ = lc::detail::full_mip_levels(image.size);
        gl.GenTextures(1, &texture_);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, texture_);
        if (immutable)
            tex_storage_(GL_TEXTURE_CUBE_MAP, GLsizei(levels_), internal_format, GLsizei(image.size),
                         GLsizei(image.size));
        for (uint32_t level = 0; level < levels_ && !immutable; ++level)
            for (int f = 0; f < 6; ++f)
                gl.TexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), GLint(level), GLint(internal_format),
                              GLsizei(level_size(image.size, level)), GLsizei(level_size(image.size, level)), 0,
                              GL_RGBA, type, nullptr);
        for (int f = 0; f < 6; ++f)
            tex_sub_image_(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, 0, 0, GLsizei(image.size),
                           GLsizei(image.size), GL_RGBA, type, image.faces[f][0].data());
        gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, GLint(levels_ - 1));
        ASSERT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
    }

    // The pass under the guard its caller opens.
    lc_result build(uint32_t size, lc_pixel_format format) {
        auto saved = ctx_->guard("gpu_mips_test", lc::detail::kGpuMipsStateGroups, lc::detail::kGpuMipsTextureUnits,
                                 lc_context::kGuardWatchesOutOfMemory);
        return lc::detail::build_filtered_mips_on_gpu(ctx_, texture_, size, format, levels_, "gpu_mips_test", "probe");
    }

    // Every level of the texture, read back through a framebuffer.
    Chain read_back(uint32_t size, bool half_float) {
        const lc::detail::GlApi& gl = ctx_->gl;
        Chain chain(levels_, std::vector<std::vector<float>>(6));
        GLuint framebuffer = 0;
        gl.GenFramebuffers(1, &framebuffer);
        gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        for (uint32_t level = 0; level < levels_; ++level) {
            const uint32_t n = level_size(size, level);
            for (int f = 0; f < 6; ++f) {
                gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                        GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), texture_, GLint(level));
                std::vector<float>& out = chain[level][f];
                out.resize(4 * size_t(n) * n);
                if (half_float) {
                    gl.ReadPixels(0, 0, GLsizei(n), GLsizei(n), GL_RGBA, GL_FLOAT, out.data());
                } else {
                    std::vector<uint8_t> bytes(out.size());
                    gl.ReadPixels(0, 0, GLsizei(n), GLsizei(n), GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
                    for (size_t i = 0; i < bytes.size(); ++i) out[i] = bytes[i] / 255.0f;
                }
            }
        }
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
        gl.DeleteFramebuffers(1, &framebuffer);
        EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
        return chain;
    }

    // The GPU chain (or, as the control, glGenerateMipmap's) of a level 0
    // against the CPU filter's, with every level's difference printed.
    std::vector<Difference> compare(uint32_t size, lc_pixel_format format, bool immutable, bool box_control) {
        const bool half_float = format == LC_FORMAT_RGBA16F;
        CubemapImage cpu = level0(size, format);
        make_texture(cpu, immutable);
        if (HasFatalFailure()) return {};
        if (box_control) {
            ctx_->gl.GenerateMipmap(GL_TEXTURE_CUBE_MAP);
        } else {
            EXPECT_EQ(build(size, format), LC_OK) << log_.errors();
        }
        const Chain gpu = read_back(size, half_float);
        EXPECT_TRUE(lc::detail::generate_filtered_mips(&cpu, nullptr, nullptr));
        const Chain reference = chain_of(cpu);
        std::vector<Difference> differences;
        for (uint32_t level = 1; level < levels_; ++level) {
            differences.push_back(difference(gpu, reference, level, half_float));
            std::printf("[ measured ] %s %s%s %u^2 level %u (%u^2): mean %.4f max %.4f %s\n",
                        box_control ? "glGenerateMipmap" : "GPU filter", half_float ? "RGBA16F" : "RGBA8",
                        immutable ? "" : " (glTexImage2D levels)", size, level, level_size(size, level),
                        differences.back().mean, differences.back().max, half_float ? "(relative)" : "(1/255 steps)");
        }
        return differences;
    }

    PFNGLTEXSTORAGE2DPROC tex_storage_ = nullptr;
    PFNGLTEXSUBIMAGE2DPROC tex_sub_image_ = nullptr;
    GLuint texture_ = 0;
    uint32_t levels_ = 0;
};

// The tolerances every level of the GPU chain meets. RGBA8: the GPU filters
// each level from the level before as stored, so it is rounded to 1/255 at
// every level, where the CPU filters from its unrounded floats and rounds
// once; RGBA16F likewise rounds to half at every level. The shader also
// reads its source texels four at a time by LINEAR taps, whose blend is each
// texel's own weight only where the lobe is separable across the block (and
// whose fractions the sampler rounds), and takes its lobe and solid angles
// from cheaper forms than the CPU's. Measured on llvmpipe, 64^2 and 128^2,
// level by level (1 to 7): RGBA8 at most 2 steps (1 before the LINEAR taps),
// mean at most 0.07 (EGL) and 0.47 (OSMesa, whose LINEAR RGBA8 blend is
// coarser) below the 2x2 level, 0.54 at the 1x1 level (24 values); RGBA16F
// at most 0.0058 at level 1 (0.0010 before), 0.0031 above, mean at most
// 0.0010. The box chain misses by 11 steps and 0.27 at least.
struct Tolerance {
    double mean, max;
};
constexpr Tolerance kRgba8Tolerance{0.6, 2.5};         // steps of 1/255
constexpr Tolerance kRgba16fTolerance{0.0025, 0.008};  // relative to max(1, |cpu|)

Tolerance tolerance(lc_pixel_format format) {
    return format == LC_FORMAT_RGBA16F ? kRgba16fTolerance : kRgba8Tolerance;
}

bool within(const Difference& d, const Tolerance& t) { return d.mean <= t.mean && d.max <= t.max; }

struct Case {
    uint32_t size;
    lc_pixel_format format;
    bool immutable;  // glTexStorage2D, or each level by glTexImage2D
};
constexpr Case kCases[] = {{64, LC_FORMAT_RGBA8, true},
                           {128, LC_FORMAT_RGBA8, true},
                           {64, LC_FORMAT_RGBA16F, true},
                           {128, LC_FORMAT_RGBA16F, true},
                           {64, LC_FORMAT_RGBA16F, false}};

TEST_P(GpuMips, EveryLevelMatchesTheCpuFilter) {
    for (const Case& c : kCases) {
        SCOPED_TRACE(testing::Message() << c.size << "^2 " << (c.format == LC_FORMAT_RGBA16F ? "RGBA16F" : "RGBA8")
                                        << (c.immutable ? "" : " (glTexImage2D levels)"));
        const std::vector<Difference> d = compare(c.size, c.format, c.immutable, false);
        ASSERT_EQ(d.size(), size_t(levels_ - 1));
        for (size_t i = 0; i < d.size(); ++i) {
            EXPECT_LE(d[i].mean, tolerance(c.format).mean) << "level " << i + 1;
            EXPECT_LE(d[i].max, tolerance(c.format).max) << "level " << i + 1;
        }
        ctx_->gl.DeleteTextures(1, &texture_);
        texture_ = 0;
    }
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

// Control: the box chain of the same level 0 fails the tolerances at every
// level, so the comparison above can tell the lobe from no lobe.
TEST_P(GpuMips, ControlTheBoxChainFailsTheTolerances) {
    for (const Case& c : kCases) {
        SCOPED_TRACE(testing::Message() << c.size << "^2 " << (c.format == LC_FORMAT_RGBA16F ? "RGBA16F" : "RGBA8")
                                        << (c.immutable ? "" : " (glTexImage2D levels)"));
        const std::vector<Difference> d = compare(c.size, c.format, c.immutable, true);
        for (size_t i = 0; i < d.size(); ++i) EXPECT_FALSE(within(d[i], tolerance(c.format))) << "level " << i + 1;
        ctx_->gl.DeleteTextures(1, &texture_);
        texture_ = 0;
    }
}

TEST_P(GpuMips, KeepsTheTexturesParametersAndReadsNothingBack) {
    CubemapImage image = level0(32, LC_FORMAT_RGBA8);
    make_texture(image);
    ASSERT_FALSE(HasFatalFailure());
    const lc::detail::GlApi& gl = ctx_->gl;
    // Odd values of the host's, within what a complete chain allows.
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, GLint(levels_ - 2));
    const GLenum names[] = {GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER};
    const auto parameters = [&] {
        std::vector<GLint> values;
        for (GLenum name : names) {
            GLint value = -1;
            gl.GetTexParameteriv(GL_TEXTURE_CUBE_MAP, name, &value);
            values.push_back(value);
        }
        return values;
    };
    const std::vector<GLint> before = parameters();

    {
        const ReadPixelsCounter reads(ctx_);
        EXPECT_EQ(build(32, LC_FORMAT_RGBA8), LC_OK) << log_.errors();
        EXPECT_EQ(reads.calls(), 0) << "the pass read pixels back";
        // The counter counts: the test's own read-back goes through it.
        const Chain gpu = read_back(32, false);
        EXPECT_EQ(reads.calls(), int(6 * levels_));
    }

    gl.BindTexture(GL_TEXTURE_CUBE_MAP, texture_);
    EXPECT_EQ(parameters(), before);
    // glFinish is not in the module's GL table (gl/gl_functions.h), so the
    // pass cannot call it; the table has no glFlush either.
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

// A chain built a few levels a call (an update's steps) is the chain built
// in one, texel for texel.
TEST_P(GpuMips, LevelsBuiltInStepsAreTheWholeChain) {
    const CubemapImage image = level0(32, LC_FORMAT_RGBA16F);
    make_texture(image);
    ASSERT_FALSE(HasFatalFailure());
    ASSERT_EQ(build(32, LC_FORMAT_RGBA16F), LC_OK) << log_.errors();
    const Chain whole = read_back(32, true);
    ctx_->gl.DeleteTextures(1, &texture_);
    texture_ = 0;
    make_texture(image);
    ASSERT_FALSE(HasFatalFailure());
    for (const auto& [first, end] : {std::pair<uint32_t, uint32_t>{1, 3}, {3, 4}, {4, levels_}}) {
        auto saved = ctx_->guard("gpu_mips_test", lc::detail::kGpuMipsStateGroups, lc::detail::kGpuMipsTextureUnits,
                                 lc_context::kGuardWatchesOutOfMemory);
        ASSERT_EQ(lc::detail::build_filtered_mip_levels_on_gpu(ctx_, texture_, 32, LC_FORMAT_RGBA16F, first, end,
                                                               "gpu_mips_test", "probe"),
                  LC_OK)
            << log_.errors();
    }
    const Chain stepped = read_back(32, true);
    EXPECT_EQ(stepped, whole);
    // Control: a chain whose last levels were never built is not the whole one.
    ctx_->gl.DeleteTextures(1, &texture_);
    texture_ = 0;
    make_texture(image);
    ASSERT_FALSE(HasFatalFailure());
    {
        auto saved = ctx_->guard("gpu_mips_test", lc::detail::kGpuMipsStateGroups, lc::detail::kGpuMipsTextureUnits,
                                 lc_context::kGuardWatchesOutOfMemory);
        ASSERT_EQ(lc::detail::build_filtered_mip_levels_on_gpu(ctx_, texture_, 32, LC_FORMAT_RGBA16F, 1, 3,
                                                               "gpu_mips_test", "probe"),
                  LC_OK);
    }
    EXPECT_NE(read_back(32, true), whole);
}

TEST_P(GpuMips, AFilterThatDoesNotBuildIsAShaderErrorOfOneLine) {
    make_texture(level0(16, LC_FORMAT_RGBA8));
    ASSERT_FALSE(HasFatalFailure());
    g_real_shader_source = ctx_->gl.ShaderSource;
    ctx_->gl.ShaderSource = broken_shader_source;
    const lc_result first = build(16, LC_FORMAT_RGBA8);
    const lc_result again = build(16, LC_FORMAT_RGBA8);
    ctx_->gl.ShaderSource = g_real_shader_source;
    expect_rejected(first, LC_ERROR_SHADER, {"filter lobe", "compile"});
    EXPECT_EQ(again, LC_ERROR_SHADER);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << "a failed program is reported once: " << log_.errors();
}

TEST_P(GpuMips, GlOutOfMemoryIsOneLine) {
    make_texture(level0(16, LC_FORMAT_RGBA8));
    ASSERT_FALSE(HasFatalFailure());
    g_real_draw_arrays = ctx_->gl.DrawArrays;
    g_real_get_error = ctx_->gl.GetError;
    ctx_->gl.DrawArrays = drawing_runs_out;
    ctx_->gl.GetError = get_error_out_of_memory;
    const lc_result result = build(16, LC_FORMAT_RGBA8);
    ctx_->gl.DrawArrays = g_real_draw_arrays;
    ctx_->gl.GetError = g_real_get_error;
    g_out_of_memory_pending = false;
    expect_rejected(result, LC_ERROR_OUT_OF_MEMORY, {"gpu_mips_test(probe)", "out of memory"});
}

// The filter's program is a blob entry of its own: after a load, the pass
// compiles nothing and renders the same chain.
TEST_P(GpuMips, TheFilterProgramRoundTripsThroughTheBinaryCache) {
    if (!driver_lists_binary_formats()) GTEST_SKIP() << "the driver lists no program binary format";
    const CubemapImage image = level0(32, LC_FORMAT_RGBA16F);
    make_texture(image);
    ASSERT_FALSE(HasFatalFailure());
    ASSERT_EQ(build(32, LC_FORMAT_RGBA16F), LC_OK) << log_.errors();
    const Chain compiled = read_back(32, true);
    size_t size = 0;
    ASSERT_EQ(lc_program_cache_save(ctx_, nullptr, 0, &size), LC_OK) << log_.errors();
    std::vector<uint8_t> blob(size);
    ASSERT_EQ(lc_program_cache_save(ctx_, blob.data(), blob.size(), &size), LC_OK) << log_.errors();

    ctx_->gl.DeleteTextures(1, &texture_);
    texture_ = 0;
    lc_context_destroy(ctx_);
    ctx_ = nullptr;
    ASSERT_TRUE(replace_platform());
    ASSERT_TRUE(make_context());
    uint32_t loaded = 0;
    ASSERT_EQ(lc_program_cache_load(ctx_, blob.data(), blob.size(), &loaded), LC_OK) << log_.errors();
    EXPECT_EQ(loaded, 1u);
    make_texture(image);
    ASSERT_FALSE(HasFatalFailure());
    ASSERT_EQ(build(32, LC_FORMAT_RGBA16F), LC_OK) << log_.errors();
    lc_context_stats stats{};
    ASSERT_EQ(lc_context_get_stats(ctx_, &stats), LC_OK);
    EXPECT_EQ(stats.programs_loaded, 1u);
    EXPECT_EQ(stats.shaders_compiled, 0u);
    EXPECT_EQ(stats.programs_linked, 0u);
    EXPECT_EQ(read_back(32, true), compiled);
    EXPECT_EQ(log_.count(LC_LOG_WARNING) + log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

LC_INSTANTIATE_GL_TEST(GpuMips);

}  // namespace
}  // namespace lc_test
