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
    std::string name = variant_name(info.param.key) + "_" + stage_extension(info.param.stage);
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
                 variant_source(GetParam().key, GetParam().stage));
}

// The stability tests' fp16 emulation of the correction math, too.
TEST(GlslangValidatorExtras, Fp16EmulationBuildIsGlslEs300) {
    expect_valid("fp16_emulation.frag",
                 std::string("#version 300 es\nprecision highp float;\n#define LC_EMULATE_FP16 1\n") +
                     embedded_shader("lc_local_correction.glsl") +
                     "out vec4 o;\nvoid main() { o = vec4(lc_box_lookup_direction(vec3(0.1), vec3(1.0), vec3(-1.0),"
                     " vec3(1.0)), 1.0); }\n");
}

// The host library as a host takes it (lc_shader_library_source), in a
// mediump fragment shader calling every shape's two functions: the text
// must stand alone at the precision a mobile host would choose.
TEST(GlslangValidatorExtras, HostLibraryIsGlslEs300AtMediump) {
    std::string body = "out vec4 o;\nuniform lc_proxy u_proxy;\nin vec3 v_p;\nin vec3 v_ray;\nvoid main() {\n";
    for (const char* shape : {"box", "obb", "sphere"})
        body += std::string("    o.xyz += lc_") + shape + "_proxy_lookup_direction(lc_" + shape +
                "_proxy_shaded_point(v_p, u_proxy), v_ray, u_proxy);\n";
    body += "}\n";
    expect_valid("host_library.frag",
                 std::string("#version 300 es\nprecision mediump float;\n") + lc_shader_library_source() + body);
}

INSTANTIATE_TEST_SUITE_P(EveryVariant, GlslangValidator, testing::ValuesIn(every_stage_of_every_variant()), test_name);

}  // namespace
}  // namespace lc::detail
