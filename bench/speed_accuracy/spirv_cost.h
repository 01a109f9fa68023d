// The static cost of a fragment shader: its instructions in optimized SPIR-V,
// counted by class without running it. Standalone (no GL, no module), so the
// unit test tests/unit/spirv_cost_test.cpp checks the counter on known code.
//
// The rule, by the SPIR-V specification's instruction classes (section 3.32):
// - fetches: the image instructions that read texels (OpImageSample*,
//   OpImageFetch, OpImage*Gather, OpImageRead and their Sparse forms), one per
//   call site after the loops are unrolled (see compile_and_count);
// - ALU: arithmetic, bit, relational and logical, derivative and numeric
//   conversion instructions, and OpExtInst of GLSL.std.450 (sqrt, min, ...);
// - all: every instruction in a function body except the bookkeeping that no
//   machine executes (OpFunction, OpFunctionParameter, OpFunctionEnd, OpLabel,
//   OpSelectionMerge, OpLoopMerge, OpLine, OpNoLine, OpNop): also loads,
//   stores, composites, phis, branches and returns.
// Nothing outside function bodies counts (types, constants, decorations,
// OpExtInstImport, OpEntryPoint, ...).
#pragma once

#include <filesystem>
#include <string>

namespace lc_bench {

struct SpirvCost {
    bool ok = false;
    int alu = 0, fetches = 0, total = 0;
    int loops_left = 0;  // loops the optimizer could not unroll: their bodies count once
    std::string why;     // when not ok
};

// Counts the disassembly (spirv-dis text) of one module by the rule above.
SpirvCost count_spirv(const std::string& disassembly);

// Compiles a fragment shader (GLSL ES 3.00 or 3.10 source; 3.00 is raised to
// 3.10, as SPIR-V needs) for OpenGL SPIR-V with glslangValidator, marks every
// loop Unroll, optimizes (spirv-opt -O, which fully unrolls the marked loops
// with a constant trip count, as a GPU compiler does with small constant
// loops: PCF 16 then counts 16 fetches), disassembles and counts. Scratch
// files go to `folder` as `name`.*. Not ok, with the reason, when a tool is
// missing or a step fails.
SpirvCost compile_and_count(std::string source, const std::filesystem::path& folder, const std::string& name);

// Whether glslangValidator, spirv-as, spirv-opt and spirv-dis were found at configure time.
bool spirv_tools_found();

}  // namespace lc_bench
