// The bench's static op counter (bench/speed_accuracy/spirv_cost.h) on known
// SPIR-V: a hand-written module whose counts are worked out below, and small
// shaders through the whole pipeline, where PCF-style loops must count one
// fetch per tap.
#include "spirv_cost.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>

namespace lc_bench {
namespace {

namespace fs = std::filesystem;

// A valid module (KnownModuleIsValidSpirv checks it) with every kind of line
// the rule tells apart. In function bodies:
//   %twice: OpFMul (ALU), OpReturnValue                                   -> ALU 1, all 2
//   %main:  2 OpLoad, OpImageSampleImplicitLod (fetch), OpCompositeExtract,
//           OpExtInst Sqrt (ALU), OpFunctionCall, OpFOrdLessThan (ALU),
//           OpBranchConditional, OpImageSampleExplicitLod (fetch), OpBranch,
//           OpPhi, OpVectorTimesScalar (ALU), OpStore, OpReturn            -> ALU 3, fetches 2, all 14
// Not counted: OpExtInstImport and everything else outside the bodies, and
// OpFunction, OpFunctionParameter, OpFunctionEnd, OpLabel, OpSelectionMerge.
// The old counter, which matched "OpF*", "OpExtInst*" and "OpU*" prefixes
// over the whole module, found 12 ALU ops here (OpSelectionMerge among them).
const char* kKnownModule = R"(
               OpCapability Shader
          %1 = OpExtInstImport "GLSL.std.450"
               OpMemoryModel Logical GLSL450
               OpEntryPoint Fragment %main "main" %uv %color
               OpExecutionMode %main OriginUpperLeft
               OpName %main "main"
               OpDecorate %uv Location 0
               OpDecorate %color Location 0
               OpDecorate %tex DescriptorSet 0
               OpDecorate %tex Binding 0
       %void = OpTypeVoid
          %3 = OpTypeFunction %void
      %float = OpTypeFloat 32
    %v2float = OpTypeVector %float 2
    %v4float = OpTypeVector %float 4
       %bool = OpTypeBool
      %image = OpTypeImage %float 2D 0 0 0 1 Unknown
    %sampled = OpTypeSampledImage %image
%ptr_sampled = OpTypePointer UniformConstant %sampled
   %ptr_in_2 = OpTypePointer Input %v2float
  %ptr_out_4 = OpTypePointer Output %v4float
   %scale_fn = OpTypeFunction %float %float
    %float_2 = OpConstant %float 2
        %tex = OpVariable %ptr_sampled UniformConstant
         %uv = OpVariable %ptr_in_2 Input
      %color = OpVariable %ptr_out_4 Output
      %twice = OpFunction %float None %scale_fn
          %x = OpFunctionParameter %float
         %10 = OpLabel
         %11 = OpFMul %float %x %float_2
               OpReturnValue %11
               OpFunctionEnd
       %main = OpFunction %void None %3
         %20 = OpLabel
         %21 = OpLoad %v2float %uv
         %22 = OpLoad %sampled %tex
         %23 = OpImageSampleImplicitLod %v4float %22 %21
         %24 = OpCompositeExtract %float %21 0
         %25 = OpExtInst %float %1 Sqrt %24 ; a comment: OpFAdd OpImageFetch
         %26 = OpFunctionCall %float %twice %25
         %27 = OpFOrdLessThan %bool %26 %float_2
               OpSelectionMerge %31 None
               OpBranchConditional %27 %30 %31
         %30 = OpLabel
         %32 = OpImageSampleExplicitLod %v4float %22 %21 Lod %float_2
               OpBranch %31
         %31 = OpLabel
         %33 = OpPhi %v4float %23 %20 %32 %30
         %34 = OpVectorTimesScalar %v4float %33 %26
               OpStore %color %34
               OpReturn
               OpFunctionEnd
)";

bool found(const char* tool) { return tool && *tool && !std::strstr(tool, "NOTFOUND"); }

fs::path scratch_folder() {
    const fs::path folder = fs::temp_directory_path() / ("lc_spirv_cost_test_" + std::to_string(::getpid()));
    fs::create_directories(folder);
    return folder;
}

TEST(SpirvCost, CountsTheKnownModuleByClass) {
    const SpirvCost c = count_spirv(kKnownModule);
    ASSERT_TRUE(c.ok);
    EXPECT_EQ(c.alu, 4);
    EXPECT_EQ(c.fetches, 2);
    EXPECT_EQ(c.total, 16);
    EXPECT_EQ(c.loops_left, 0);
}

TEST(SpirvCost, KnownModuleIsValidSpirv) {
    if (!found(LC_SPIRV_AS) || !found(LC_SPIRV_VAL)) GTEST_SKIP() << "spirv-as or spirv-val not installed";
    const fs::path folder = scratch_folder();
    std::ofstream(folder / "known.spvasm") << kKnownModule;
    const std::string cmd = std::string(LC_SPIRV_AS) + " --target-env spv1.0 '" + (folder / "known.spvasm").string() +
                            "' -o '" + (folder / "known.spv").string() + "' && " + LC_SPIRV_VAL + " '" +
                            (folder / "known.spv").string() + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    fs::remove_all(folder);
}

// A PCF-like loop of side x side shadow taps, as shaders_gles/surface.frag writes it.
std::string pcf_shader(const std::string& side) {
    return "#version 300 es\nprecision highp float;\nuniform highp sampler2DShadow u_map;\nuniform vec2 u_texel;\n"
           "uniform int u_side;\nin vec3 v_p;\nout vec4 o_color;\nvoid main() {\n    float sum = 0.0;\n"
           "    for (int y = 0; y < " +
           side + "; ++y)\n        for (int x = 0; x < " + side +
           "; ++x)\n            sum += texture(u_map, vec3(v_p.xy + vec2(x, y) * u_texel, v_p.z));\n"
           "    o_color = vec4(sum);\n}\n";
}

TEST(SpirvCost, ConstantLoopsCountOneFetchPerTap) {
    if (!spirv_tools_found()) GTEST_SKIP() << "glslangValidator or spirv-tools not installed";
    const fs::path folder = scratch_folder();
    const SpirvCost pcf4 = compile_and_count(pcf_shader("2"), folder, "pcf4");
    const SpirvCost pcf16 = compile_and_count(pcf_shader("4"), folder, "pcf16");
    ASSERT_TRUE(pcf4.ok) << pcf4.why;
    ASSERT_TRUE(pcf16.ok) << pcf16.why;
    EXPECT_EQ(pcf4.fetches, 4);
    EXPECT_EQ(pcf16.fetches, 16);
    EXPECT_EQ(pcf4.loops_left, 0);
    EXPECT_EQ(pcf16.loops_left, 0);
    EXPECT_GT(pcf16.alu, pcf4.alu);  // each tap's offset and sum
    fs::remove_all(folder);
}

TEST(SpirvCost, ALoopOfUnknownLengthIsCountedOnceAndReported) {
    if (!spirv_tools_found()) GTEST_SKIP() << "glslangValidator or spirv-tools not installed";
    const fs::path folder = scratch_folder();
    const SpirvCost c = compile_and_count(pcf_shader("u_side"), folder, "uniform_loop");
    ASSERT_TRUE(c.ok) << c.why;
    EXPECT_EQ(c.fetches, 1);
    EXPECT_EQ(c.loops_left, 2);
    fs::remove_all(folder);
}

TEST(SpirvCost, StraightLineShaderCountsItsArithmetic) {
    if (!spirv_tools_found()) GTEST_SKIP() << "glslangValidator or spirv-tools not installed";
    const fs::path folder = scratch_folder();
    const SpirvCost c = compile_and_count(
        "#version 300 es\nprecision highp float;\nin float v_a;\nin float v_b;\nout vec4 o_color;\n"
        "void main() { o_color = vec4(sqrt(v_a * v_b)); }\n",
        folder, "straight");
    ASSERT_TRUE(c.ok) << c.why;
    EXPECT_EQ(c.alu, 2);  // OpFMul and Sqrt; not OpFunction, OpFunctionEnd or OpExtInstImport
    EXPECT_EQ(c.fetches, 0);
    fs::remove_all(folder);
}

}  // namespace
}  // namespace lc_bench
