// Every variant the library can build, both stages, validated offline by
// glslangValidator as GLSL ES 3.00: Mesa accepts things that stricter mobile
// compilers reject, so passing on llvmpipe is not enough.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "localcube/localcube.h"
#include "shaders/shader_library.h"

namespace lc::detail {
namespace {

struct StageOf {
    VariantKey key;
    ShaderStage stage;
};

// Each distinct stage source once: variants that differ only in bits a
// stage ignores share that stage's text (a fragment-only bit leaves the
// vertex stage as it was), so validating it again would prove nothing new.
// The text depends on the stage key alone (variant_source's contract, which
// Variants.StageKeysKeepOnlyTheBitsAStageReads checks), so the keys are compared,
// not the texts: every test process builds this list, and building every
// source for it took most of each test's time.
std::vector<StageOf> every_stage_of_every_variant() {
    std::vector<StageOf> all;
    std::set<std::pair<int, VariantKey>> seen;
    for (VariantKey key : all_variants())
        for (ShaderStage stage : {ShaderStage::kVertex, ShaderStage::kFragment})
            if (seen.insert({int(stage), stage_key(key, stage)}).second) all.push_back({key, stage});
    return all;
}

std::string stage_extension(ShaderStage stage) { return stage == ShaderStage::kVertex ? "vert" : "frag"; }

std::string test_name(const testing::TestParamInfo<StageOf>& info) {
    std::string name = variant_name(info.param.key).c_str() + ("_" + stage_extension(info.param.stage));
    for (char& c : name)
        if (c == '+') c = '_';
    return name;
}

// Writes `source` to shaders/<name> in the test output and runs
// glslangValidator on it (the extension names the stage); fails with its output.
void expect_valid(const std::string& name, const std::string& source) {
    const char* validator = LC_GLSLANG_VALIDATOR;
    if (!*validator || std::strstr(validator, "NOTFOUND")) {
        const char* ci = std::getenv("CI");
        if (ci && std::strcmp(ci, "true") == 0) FAIL() << "glslangValidator not found (package glslang-tools)";
        GTEST_SKIP() << "glslangValidator not found (package glslang-tools)";
    }
    const std::filesystem::path folder = std::filesystem::path(LC_TEST_OUTPUT_DIR) / "shaders";
    std::filesystem::create_directories(folder);
    const std::filesystem::path file = folder / name;
    std::ofstream(file) << source;
    const std::string log = file.string() + ".log";
    const std::string command = std::string(validator) + " " + file.string() + " > " + log + " 2>&1";
    const int status = std::system(command.c_str());
    std::ifstream in(log);
    const std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(status, 0) << command << "\n" << output;
}

class GlslangValidator : public testing::TestWithParam<StageOf> {};

TEST_P(GlslangValidator, AcceptsAsGlslEs300) {
    expect_valid(test_name({GetParam(), 0}) + "." + stage_extension(GetParam().stage),
                 variant_source(GetParam().key, GetParam().stage).c_str());
}

// The stability tests' fp16 emulation of the correction math, too.
TEST(GlslangValidatorExtras, Fp16EmulationBuildIsGlslEs300) {
    expect_valid("fp16_emulation.frag",
                 std::string("#version 300 es\nprecision highp float;\n#define LC_EMULATE_FP16 1\n") +
                     embedded_shader("lc_local_correction.glsl") +
                     "out vec4 o;\nvoid main() { o = vec4(lc_box_lookup_direction(vec3(0.1), vec3(1.0), vec3(-1.0),"
                     " vec3(1.0)), 1.0); }\n");
}

// The host library as a host takes it (lc_shader_library_source), whole, at
// the precision a mobile host would choose: mediump, with and without the
// mediump build's constants (LC_MEDIUMP, with blending's LC_BLEND_SHAPES),
// in a vertex stage that brings a point into every shape and a fragment
// stage that calls every lookup, refraction, the cubemap-shadow functions
// and blending's. The text must stand alone.
TEST(GlslangValidatorExtras, HostLibraryIsGlslEs300AtMediump) {
    std::string vertex =
        "uniform lc_proxy u_proxy;\nuniform lc_cubemap_shadow_params u_shadow;\n"
        "in vec3 a_p;\nout vec3 v_p;\nout vec3 v_shadow_p;\nvoid main() {\n    v_p = vec3(0.0);\n";
    std::string fragment =
        "out vec4 o;\nuniform lc_proxy u_proxy;\nuniform lc_cubemap_shadow_params u_shadow;\n"
        "uniform lc_blend_slot u_slots[4];\nuniform samplerCube u_shadow_cubemap;\nin vec3 v_p;\nin vec3 "
        "v_shadow_p;\nin vec3 v_d;\n"
        "in vec3 v_n;\nvoid main() {\n    vec3 leaving;\n"
        "    bool refracts = lc_transmitted_ray(v_d, v_n, reflect(v_d, v_n), 1.33, true, leaving);\n"
        "    o = vec4(0.0, 0.0, 0.0, lc_schlick_fresnel(dot(-v_d, v_n), 1.33));\n"
        "    float distance;\n";
    for (const char* shape : {"box", "obb", "sphere"}) {
        vertex += std::string("    v_p += lc_") + shape + "_proxy_shaded_point(a_p, u_proxy);\n";
        fragment += std::string("    o.xyz += lc_") + shape + "_proxy_lookup_direction(v_p, leaving, u_proxy) + lc_" +
                    shape + "_proxy_hit(v_p, leaving, u_proxy, distance);\n";
    }
    vertex += "    v_shadow_p = lc_cubemap_shadow_point(a_p, u_shadow);\n    gl_Position = vec4(v_p, 1.0);\n}\n";
    fragment +=
        "    vec3 direction = lc_cubemap_shadow_direction(v_shadow_p, u_shadow, distance);\n"
        "    float lod = lc_cubemap_shadow_lod(v_shadow_p, direction, distance, u_shadow);\n"
        "    o.w *= lc_cubemap_shadow_sample(u_shadow_cubemap, direction, lod, u_shadow) *\n"
        "           lc_cubemap_shadow_visibility(u_shadow_cubemap, v_shadow_p, u_shadow);\n"
        "    if (!refracts) o.xyz = lc_reflect_unnormalized(v_d, v_n);\n"
        "    vec4 weights = vec4(0.0);\n    float taken = 0.0, interior = 0.0;\n"
        "    for (int k = 0; k < 3; ++k) weights[k] = lc_blend_take(u_slots[k], v_p, taken, interior);\n"
        "    o.w += lc_blend_finish(taken, interior, weights) + weights.x;\n"
        "    o.xyz += lc_blend_lookup(u_slots[0], v_p, leaving);\n}\n";
    for (const char* build : {"", "#define LC_MEDIUMP 1\n#define LC_BLEND_SHAPES 1\n"}) {
        const std::string head = std::string("#version 300 es\nprecision mediump float;\n") + build;
        const std::string name = *build ? "host_library_lc_mediump" : "host_library_mediump";
        expect_valid(name + ".vert", head + lc_shader_library_source() + vertex);
        expect_valid(name + ".frag", head + lc_shader_library_source() + fragment);
    }
}

INSTANTIATE_TEST_SUITE_P(EveryVariant, GlslangValidator, testing::ValuesIn(every_stage_of_every_variant()), test_name);

}  // namespace
}  // namespace lc::detail
