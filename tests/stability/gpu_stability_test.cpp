// The extreme matrix on the GPU, for the box, the oriented box and the
// sphere: one case per fragment, inputs fetched from a float texture, each
// shape's lookup of lc_proxy.glsl (in the host library's text,
// lc_shader_library_source) run on them, the corrected direction written as
// floats. Finite everywhere, equal to the C++ mirror in fp32,
// and, in the shader's fp16 emulation, within the fp16 bound of the exact
// answer.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "gl/gl_api.h"
#include "shaders/program_cache.h"
#include "shaders/shader_library.h"
#include "stability/formulations.h"
#include "support/gl_fixture.h"

namespace lc_stability {
namespace {

using lc::detail::Half;

// The proxy shapes the matrix runs through, each with its cases, the C++
// mirror of its lookup and the exact answer.
enum class Shape { kBox, kObb, kSphere };

constexpr int kAttributes = 7;     // p (clamped in by the vertex stage), ray, then the shape's lc_proxy fields
constexpr int kCasesPerRow = 128;  // in the input texture, kAttributes texels per case
constexpr uint32_t kImage = 300;   // output: kImage^2 >= the largest matrix's cases

const std::vector<Case>& cases_of(Shape shape) {
    static const std::vector<Case> box = extreme_matrix(), obb = obb_matrix(), sphere = sphere_matrix();
    return shape == Shape::kBox ? box : shape == Shape::kObb ? obb : sphere;
}
const char* name_of(Shape shape) { return shape == Shape::kBox ? "box" : shape == Shape::kObb ? "obb" : "sphere"; }

template <typename T>
glm::dvec3 mirror_direction(Shape shape, const Case& c) {
    return shape == Shape::kBox   ? robust_direction<T>(c)
           : shape == Shape::kObb ? robust_obb_direction<T>(c)
                                  : robust_sphere_direction<T>(c);
}
template <typename T>
glm::dvec3 exact_answer(Shape shape, const Case& c) {
    return shape == Shape::kBox   ? exact_direction(c, inside_margin<T>())
           : shape == Shape::kObb ? exact_obb_direction(c, inside_margin<T>())
                                  : exact_sphere_direction(c, inside_margin<T>());
}

// The probe-space inputs of a case, as the CPU and vertex stage hand them
// to the fragment stage (see robust_direction, robust_obb_direction and
// robust_sphere_direction), rounded to T.
template <typename T>
std::array<glm::vec3, kAttributes> fragment_inputs(Shape shape, const Case& c) {
    glm::dvec3 values[kAttributes] = {};
    if (shape == Shape::kBox) {
        const lc::detail::ProbeSpace b = probe_box<T>(c);
        const glm::dvec3 box[] = {from(shaded_point<T>(b, c.point)), c.direction, b.box_min, b.box_max};
        std::copy(std::begin(box), std::end(box), values);
    } else if (shape == Shape::kObb) {
        const lc::detail::ProbeSpace s = probe_obb<T>(c);
        const lc::detail::Rotation<T> r = to_world<T>(s);
        const glm::dvec3 obb[] = {from(shaded_point<T>(s, c.point)),
                                  glm::dvec3(glm::vec3(s.to_probe_direction(c.direction))),
                                  s.box_min,
                                  s.box_max,
                                  from(r.x),
                                  from(r.y),
                                  from(r.z)};
        std::copy(std::begin(obb), std::end(obb), values);
    } else {
        const lc::detail::ProbeSpace s = probe_sphere<T>(c);
        const glm::dvec3 sphere[] = {from(sphere_shaded_point<T>(s, c.point)), c.direction, s.sphere_center};
        std::copy(std::begin(sphere), std::end(sphere), values);
    }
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

// The shape's own lookup of lc_proxy.glsl, on an lc_proxy filled from the inputs.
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
    vec3 p = input_of(index, 0), ray = input_of(index, 1);
    lc_proxy proxy;
    proxy.box_min = input_of(index, 2);
    proxy.box_max = input_of(index, 3);
    proxy.clamp_min = proxy.box_min;  // unused: p comes clamped
    proxy.clamp_max = proxy.box_max;
    proxy.probe_to_world = mat3(input_of(index, 4), input_of(index, 5), input_of(index, 6));
    proxy.sphere_center = input_of(index, 2);
    proxy.sphere_clamp_radius = 1.0;  // unused: p comes clamped
#if defined(SHAPE_BOX)
    vec3 direction = lc_box_proxy_lookup_direction(p, ray, proxy);
#elif defined(SHAPE_OBB)
    vec3 direction = lc_obb_proxy_lookup_direction(p, ray, proxy);
#else
    vec3 direction = lc_sphere_proxy_lookup_direction(p, ray, proxy);
#endif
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
    std::vector<glm::dvec3> run_on_gpu(Shape shape, const std::vector<Case>& cases) {
        lc::detail::GlApi gl;
        const char* missing = nullptr;
        EXPECT_TRUE(lc::detail::load_gl_api(lc_platform_get_proc_address, platform_, &gl, &missing)) << missing;
        const bool fp16 = is_mediump<T>;
        std::string defines = "#version 300 es\nprecision highp float;\nprecision highp int;\n";
        if (fp16) defines += "#define LC_EMULATE_FP16 1\n";
        defines += shape == Shape::kBox ? "#define SHAPE_BOX 1\n" : shape == Shape::kObb ? "#define SHAPE_OBB 1\n" : "";
        defines += "#define ATTRIBUTES " + std::to_string(kAttributes) + "\n#define CASES_PER_ROW " +
                   std::to_string(kCasesPerRow) + "\n#define IMAGE " + std::to_string(kImage) + "\n#define CASES " +
                   std::to_string(cases.size()) + "\n";
        // The library as a host takes it, whole; fp16 as a mediump host builds it (LC_MEDIUMP).
        if (fp16) defines += "#define LC_MEDIUMP 1\n";
        const std::string fragment = defines + lc_shader_library_source() + kFragmentShader;
        const std::string vertex = "#version 300 es\n" + std::string(kVertexShader);
        const lc::detail::Logger logger{lc_test::LogCapture::callback, &log_};
        const GLuint program = lc::detail::link_program(gl, logger, fp16 ? "stability-fp16" : "stability-fp32",
                                                        vertex.c_str(), fragment.c_str());
        EXPECT_NE(program, 0u) << log_.errors();
        if (!program) return {};

        // Inputs: kAttributes RGBA32F texels per case, kCasesPerRow cases a row.
        const int rows = int((cases.size() + kCasesPerRow - 1) / kCasesPerRow);
        std::vector<float> texels(size_t(rows) * kCasesPerRow * kAttributes * 4, 0.0f);
        for (size_t i = 0; i < cases.size(); ++i) {
            const auto inputs = fragment_inputs<T>(shape, cases[i]);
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

    // Every shape's matrix on the GPU at T's precision: no non-finite
    // result, and the worst distances from the C++ mirror and from the exact
    // answer (texels) within the bounds.
    template <typename T>
    void expect_every_shape(double mirror_bound, double exact_bound) {
        for (Shape shape : {Shape::kBox, Shape::kObb, Shape::kSphere}) {
            const std::vector<Case>& cases = cases_of(shape);
            ASSERT_LE(cases.size(), size_t(kImage) * kImage) << name_of(shape);
            const std::vector<glm::dvec3> gpu = run_on_gpu<T>(shape, cases);
            ASSERT_EQ(gpu.size(), cases.size());
            size_t non_finite = 0;
            double worst_vs_mirror = 0, worst_vs_exact = 0;
            for (size_t i = 0; i < cases.size(); ++i) {
                const double e = angle_in_texels(gpu[i], mirror_direction<T>(shape, cases[i]));
                if (!std::isfinite(e)) {
                    ++non_finite;
                    continue;
                }
                worst_vs_mirror = std::max(worst_vs_mirror, e);
                worst_vs_exact = std::max(worst_vs_exact, angle_in_texels(gpu[i], exact_answer<T>(shape, cases[i])));
            }
            std::printf(
                "[ measured ] GPU %s %-6s: %zu cases, %zu non-finite, worst %.3g texels from the mirror, %.3g "
                "from exact\n",
                is_mediump<T> ? "fp16 emulation" : "fp32", name_of(shape), cases.size(), non_finite, worst_vs_mirror,
                worst_vs_exact);
            EXPECT_EQ(non_finite, 0u) << name_of(shape);
            EXPECT_LE(worst_vs_mirror, mirror_bound) << name_of(shape);
            EXPECT_LE(worst_vs_exact, exact_bound) << name_of(shape);
        }
    }
};

// fp32: finite, equal to the C++ mirror, within half a texel of exact.
TEST_P(GpuStability, Fp32IsFiniteAndEqualsTheMirrorForEveryShape) { expect_every_shape<float>(0.01, 0.5); }

// The fp16 emulation: finite and within a texel of exact (its distance from
// the Half mirror is printed, not bounded: the GPU rounds the OBB's mat3
// product once, the mirror each of its terms).
TEST_P(GpuStability, Fp16EmulationIsFiniteAndWithinOneTexelForEveryShape) {
    expect_every_shape<Half>(std::numeric_limits<double>::infinity(), 1.0);
}

LC_INSTANTIATE_GL_TEST(GpuStability);

}  // namespace
}  // namespace lc_stability
