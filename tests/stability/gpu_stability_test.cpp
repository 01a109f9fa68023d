// The extreme matrix on the GPU: one case per fragment, inputs fetched from
// a float texture, the corrected direction written as floats. Finite
// everywhere, equal to the C++ mirror in fp32, and, in the shader's fp16
// emulation, within the fp16 bound of the exact answer.
#include <cmath>

#include "gl/gl_api.h"
#include "shaders/program_cache.h"
#include "shaders/shader_library.h"
#include "stability/formulations.h"
#include "support/gl_fixture.h"

namespace lc_stability {
namespace {

using lc::detail::Half;

constexpr int kAttributes = 4;     // p (clamped in by the vertex stage), ray, box min, box max
constexpr int kCasesPerRow = 128;  // in the input texture, kAttributes texels per case
constexpr uint32_t kImage = 160;   // output: kImage^2 >= the matrix's cases

// The probe-space inputs of a case, as the CPU and vertex stage hand them
// to the fragment stage (see robust_direction), rounded to T.
template <typename T>
std::array<glm::vec3, kAttributes> fragment_inputs(const Case& c) {
    const lc::detail::ProbeSpace b = probe_box<T>(c);
    const glm::dvec3 values[kAttributes] = {from(shaded_point<T>(b, c.point)), c.direction, b.box_min, b.box_max};
    std::array<glm::vec3, kAttributes> out;
    for (int k = 0; k < kAttributes; ++k) out[size_t(k)] = glm::vec3(from(to<T>(values[k])));
    return out;
}

const char* kVertexShader = R"(
void main() {  // one triangle over the whole viewport
    vec2 corner = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    gl_Position = vec4(corner, 0.0, 1.0);
}
)";

const char* kFragmentShader = R"(
uniform highp sampler2D u_inputs;
out vec4 o_direction;

vec3 input_of(int index, int slot) {
    ivec2 texel = ivec2((index % CASES_PER_ROW) * ATTRIBUTES + slot, index / CASES_PER_ROW);
    return lc_rounded(texelFetch(u_inputs, texel, 0).xyz);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    int index = pixel.y * IMAGE + pixel.x;
    if (index >= CASES) {
        o_direction = vec4(0.0);
        return;
    }
    vec3 direction =
        lc_box_lookup_direction(input_of(index, 0), input_of(index, 1), input_of(index, 2), input_of(index, 3));
    o_direction = vec4(direction, 1.0);
}
)";

class GpuStability : public lc_test::GlTest {
protected:
    GpuStability() {
        size_ = kImage;
        color_format_ = LC_PLATFORM_COLOR_RGBA32F;
    }

    // Runs the matrix through the shader (with fp16 emulation or not) and
    // returns one direction per case.
    template <typename T>
    std::vector<glm::dvec3> run_on_gpu(const std::vector<Case>& cases) {
        lc::detail::GlApi gl;
        const char* missing = nullptr;
        EXPECT_TRUE(lc::detail::load_gl_api(lc_platform_get_proc_address, platform_, &gl, &missing)) << missing;
        const bool fp16 = is_mediump<T>;
        std::string defines = "#version 300 es\nprecision highp float;\nprecision highp int;\n";
        if (fp16) defines += "#define LC_EMULATE_FP16 1\n";
        defines += "#define ATTRIBUTES " + std::to_string(kAttributes) + "\n#define CASES_PER_ROW " +
                   std::to_string(kCasesPerRow) + "\n#define IMAGE " + std::to_string(kImage) + "\n#define CASES " +
                   std::to_string(cases.size()) + "\n";
        const std::string fragment =
            defines + lc::detail::embedded_shader("lc_local_correction.glsl") + kFragmentShader;
        const std::string vertex = "#version 300 es\n" + std::string(kVertexShader);
        const lc::detail::Logger logger{lc_test::LogCapture::callback, &log_};
        const GLuint program =
            lc::detail::link_program(gl, logger, fp16 ? "stability-fp16" : "stability-fp32", vertex, fragment);
        EXPECT_NE(program, 0u) << log_.errors();
        if (!program) return {};

        // Inputs: kAttributes RGBA32F texels per case, kCasesPerRow cases a row.
        const int rows = int((cases.size() + kCasesPerRow - 1) / kCasesPerRow);
        std::vector<float> texels(size_t(rows) * kCasesPerRow * kAttributes * 4, 0.0f);
        for (size_t i = 0; i < cases.size(); ++i) {
            const auto inputs = fragment_inputs<T>(cases[i]);
            for (int k = 0; k < kAttributes; ++k)
                for (int c = 0; c < 3; ++c)
                    texels[(i * kAttributes + size_t(k)) * 4 + size_t(c)] = inputs[size_t(k)][c];
        }
        GLuint texture = 0, vertex_array = 0;
        gl.GenTextures(1, &texture);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_2D, texture);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kCasesPerRow * kAttributes, rows, 0, GL_RGBA, GL_FLOAT,
                      texels.data());
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl.GenVertexArrays(1, &vertex_array);  // core profiles draw nothing without one
        gl.BindVertexArray(vertex_array);
        gl.UseProgram(program);
        gl.Uniform1i(gl.GetUniformLocation(program, "u_inputs"), 0);
        lc_platform_clear(platform_, 0, 0, 0, 0);
        gl.Disable(GL_DEPTH_TEST);
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
        EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
        const std::vector<float> pixels = read_rgba32f();
        gl.DeleteVertexArrays(1, &vertex_array);
        gl.DeleteTextures(1, &texture);
        gl.DeleteProgram(program);

        // Readback is top row first; gl_FragCoord.y counts from the bottom.
        std::vector<glm::dvec3> out(cases.size());
        for (size_t i = 0; i < cases.size(); ++i) {
            const size_t x = i % kImage, y = i / kImage;
            const float* p = &pixels[((kImage - 1 - y) * kImage + x) * 4];
            out[i] = glm::dvec3(p[0], p[1], p[2]);
        }
        return out;
    }
};

TEST_P(GpuStability, Fp32IsFiniteAndEqualsTheMirror) {
    const std::vector<Case> cases = extreme_matrix();
    ASSERT_LE(cases.size(), size_t(kImage) * kImage);
    const std::vector<glm::dvec3> gpu = run_on_gpu<float>(cases);
    ASSERT_EQ(gpu.size(), cases.size());
    size_t non_finite = 0;
    double worst_vs_mirror = 0, worst_vs_exact = 0;
    for (size_t i = 0; i < cases.size(); ++i) {
        const double e = angle_in_texels(gpu[i], robust_direction<float>(cases[i]));
        if (!std::isfinite(e)) {
            ++non_finite;
            continue;
        }
        worst_vs_mirror = std::max(worst_vs_mirror, e);
        worst_vs_exact =
            std::max(worst_vs_exact, angle_in_texels(gpu[i], exact_direction(cases[i], inside_margin<float>())));
    }
    std::printf(
        "[ measured ] GPU fp32: %zu cases, %zu non-finite, worst %.3g texels from the mirror, %.3g from exact\n",
        cases.size(), non_finite, worst_vs_mirror, worst_vs_exact);
    EXPECT_EQ(non_finite, 0u);
    EXPECT_LE(worst_vs_mirror, 0.01);
    EXPECT_LE(worst_vs_exact, 0.5);
}

TEST_P(GpuStability, Fp16EmulationIsFiniteAndWithinOneTexel) {
    const std::vector<Case> cases = extreme_matrix();
    const std::vector<glm::dvec3> gpu = run_on_gpu<Half>(cases);
    ASSERT_EQ(gpu.size(), cases.size());
    size_t non_finite = 0;
    double worst_vs_mirror = 0, worst_vs_exact = 0;
    for (size_t i = 0; i < cases.size(); ++i) {
        const double e = angle_in_texels(gpu[i], robust_direction<Half>(cases[i]));
        if (!std::isfinite(e)) {
            ++non_finite;
            continue;
        }
        worst_vs_mirror = std::max(worst_vs_mirror, e);
        worst_vs_exact =
            std::max(worst_vs_exact, angle_in_texels(gpu[i], exact_direction(cases[i], inside_margin<Half>())));
    }
    std::printf(
        "[ measured ] GPU fp16 emulation: %zu cases, %zu non-finite, worst %.3g texels from the Half mirror, "
        "%.3g from exact\n",
        cases.size(), non_finite, worst_vs_mirror, worst_vs_exact);
    EXPECT_EQ(non_finite, 0u);
    EXPECT_LE(worst_vs_exact, 1.0);
}

LC_INSTANTIATE_GL_TEST(GpuStability);

}  // namespace
}  // namespace lc_stability
