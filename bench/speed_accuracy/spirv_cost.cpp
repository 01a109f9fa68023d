#include "spirv_cost.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace lc_bench {

namespace {

// SPIR-V 3.32.13 arithmetic, 3.32.14 bit, 3.32.15 relational and logical,
// 3.32.16 derivative, and the numeric conversions of 3.32.11 (not OpBitcast
// or the pointer conversions, which move no value through an ALU).
const std::set<std::string>& alu_ops() {
    static const std::set<std::string> ops = {
        "OpSNegate", "OpFNegate", "OpIAdd", "OpFAdd", "OpISub", "OpFSub", "OpIMul", "OpFMul", "OpUDiv", "OpSDiv",
        "OpFDiv", "OpUMod", "OpSRem", "OpSMod", "OpFRem", "OpFMod", "OpVectorTimesScalar", "OpMatrixTimesScalar",
        "OpVectorTimesMatrix", "OpMatrixTimesVector", "OpMatrixTimesMatrix", "OpOuterProduct", "OpDot", "OpIAddCarry",
        "OpISubBorrow", "OpUMulExtended", "OpSMulExtended",
        // bit
        "OpShiftRightLogical", "OpShiftRightArithmetic", "OpShiftLeftLogical", "OpBitwiseOr", "OpBitwiseXor",
        "OpBitwiseAnd", "OpNot", "OpBitFieldInsert", "OpBitFieldSExtract", "OpBitFieldUExtract", "OpBitReverse",
        "OpBitCount",
        // relational and logical
        "OpAny", "OpAll", "OpIsNan", "OpIsInf", "OpIsFinite", "OpIsNormal", "OpSignBitSet", "OpLessOrGreater",
        "OpOrdered", "OpUnordered", "OpLogicalEqual", "OpLogicalNotEqual", "OpLogicalOr", "OpLogicalAnd",
        "OpLogicalNot", "OpSelect", "OpIEqual", "OpINotEqual", "OpUGreaterThan", "OpSGreaterThan",
        "OpUGreaterThanEqual", "OpSGreaterThanEqual", "OpULessThan", "OpSLessThan", "OpULessThanEqual",
        "OpSLessThanEqual", "OpFOrdEqual", "OpFUnordEqual", "OpFOrdNotEqual", "OpFUnordNotEqual", "OpFOrdLessThan",
        "OpFUnordLessThan", "OpFOrdGreaterThan", "OpFUnordGreaterThan", "OpFOrdLessThanEqual", "OpFUnordLessThanEqual",
        "OpFOrdGreaterThanEqual", "OpFUnordGreaterThanEqual",
        // derivative
        "OpDPdx", "OpDPdy", "OpFwidth", "OpDPdxFine", "OpDPdyFine", "OpFwidthFine", "OpDPdxCoarse", "OpDPdyCoarse",
        "OpFwidthCoarse",
        // numeric conversion
        "OpConvertFToU", "OpConvertFToS", "OpConvertSToF", "OpConvertUToF", "OpUConvert", "OpSConvert", "OpFConvert",
        "OpQuantizeToF16"};
    return ops;
}

// The image instructions of 3.32.10 that read texels; not OpSampledImage,
// OpImage or the queries, which read none.
bool is_fetch(const std::string& op) {
    static const std::set<std::string> others = {"OpImageFetch",        "OpImageSparseFetch", "OpImageGather",
                                                 "OpImageSparseGather", "OpImageDrefGather",  "OpImageSparseDrefGather",
                                                 "OpImageRead",         "OpImageSparseRead"};
    const bool sample = op.compare(0, 13, "OpImageSample") == 0 || op.compare(0, 19, "OpImageSparseSample") == 0;
    return (sample && op != "OpImageSampleFootprintNV") || others.count(op) > 0;
}

// In a function body but executed by no machine: structure, debug lines and
// the declarations of function variables.
bool is_bookkeeping(const std::string& op) {
    static const std::set<std::string> ops = {"OpFunction",
                                              "OpFunctionParameter",
                                              "OpFunctionEnd",
                                              "OpLabel",
                                              "OpSelectionMerge",
                                              "OpLoopMerge",
                                              "OpLine",
                                              "OpNoLine",
                                              "OpNop",
                                              "OpVariable"};
    return ops.count(op) > 0;
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool is_tool(const char* path) { return path && *path && !std::strstr(path, "NOTFOUND"); }

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// Runs `command` with its output appended to `log`; false on a non-zero exit.
bool run(const std::string& command, const fs::path& log) {
    return std::system((command + " >> " + quoted(log) + " 2>&1").c_str()) == 0;
}

// Every OpLoopMerge's loop control set to Unroll, so that spirv-opt -O's
// loop-unroll pass fully unrolls the loops whose trip count is constant.
std::string mark_loops_unroll(const std::string& disassembly) {
    std::istringstream lines(disassembly);
    std::string out;
    for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string op, merge, cont;
        if (words >> op && op == "OpLoopMerge" && words >> merge >> cont)
            line = line.substr(0, line.find("OpLoopMerge")) + "OpLoopMerge " + merge + " " + cont + " Unroll";
        out += line + "\n";
    }
    return out;
}

}  // namespace

SpirvCost count_spirv(const std::string& disassembly) {
    SpirvCost cost;
    std::set<std::string> glsl_sets;  // result ids of OpExtInstImport "GLSL.std.450"
    bool in_function = false;
    std::istringstream lines(disassembly);
    for (std::string line; std::getline(lines, line);) {
        std::vector<std::string> words;
        std::istringstream split(line.substr(0, line.find(';')));  // ';' starts a comment
        for (std::string w; split >> w;) words.push_back(w);
        if (words.empty()) continue;
        // "%id = OpName operands" or "OpName operands"
        const size_t at = words.size() > 2 && words[1] == "=" ? 2 : 0;
        const std::string& op = words[at];
        if (op.compare(0, 2, "Op") != 0) continue;
        if (op == "OpExtInstImport" && at == 2 && line.find("\"GLSL.std.450\"") != std::string::npos)
            glsl_sets.insert(words[0]);
        if (op == "OpFunction") in_function = true;
        if (op == "OpFunctionEnd") in_function = false;
        if (in_function && op == "OpLoopMerge") ++cost.loops_left;
        if (!in_function || is_bookkeeping(op)) continue;
        ++cost.total;
        if (is_fetch(op))
            ++cost.fetches;
        else if (alu_ops().count(op) || (op == "OpExtInst" && words.size() > at + 2 && glsl_sets.count(words[at + 2])))
            ++cost.alu;
    }
    cost.ok = true;
    return cost;
}

bool spirv_tools_found() {
    return is_tool(LC_GLSLANG_VALIDATOR) && is_tool(LC_SPIRV_AS) && is_tool(LC_SPIRV_OPT) && is_tool(LC_SPIRV_DIS);
}

SpirvCost compile_and_count(std::string source, const fs::path& folder, const std::string& name) {
    SpirvCost cost;
    if (!spirv_tools_found()) {
        cost.why = "glslangValidator, spirv-as, spirv-opt or spirv-dis missing";
        return cost;
    }
    const std::string version = "#version 300 es";
    if (source.compare(0, version.size(), version) == 0) source.replace(0, version.size(), "#version 310 es");
    const fs::path base = folder / name;
    auto file = [&](const char* suffix) { return fs::path(base.string() + suffix); };
    const fs::path frag = file(".frag"), spv = file(".spv"), dis = file(".spvasm"), marked = file(".unroll.spvasm"),
                   marked_spv = file(".unroll.spv"), opt = file(".opt.spv"), opt_dis = file(".opt.spvasm"),
                   log = file(".log");
    std::ofstream(frag) << source;
    std::ofstream(log).close();
    // SPIR-V needs auto-mapped locations and bindings: the module's uniforms carry none.
    bool ok = run(std::string(LC_GLSLANG_VALIDATOR) + " -G --auto-map-locations --auto-map-bindings -o " + quoted(spv) +
                      " " + quoted(frag),
                  log) &&
              run(std::string(LC_SPIRV_DIS) + " " + quoted(spv) + " -o " + quoted(dis), log);
    if (ok) {
        std::ofstream(marked) << mark_loops_unroll(read_text(dis));
        ok = run(std::string(LC_SPIRV_AS) + " --target-env spv1.0 " + quoted(marked) + " -o " + quoted(marked_spv),
                 log) &&
             run(std::string(LC_SPIRV_OPT) + " -O " + quoted(marked_spv) + " -o " + quoted(opt), log) &&
             run(std::string(LC_SPIRV_DIS) + " " + quoted(opt) + " -o " + quoted(opt_dis), log);
    }
    if (!ok) {
        cost.why = "compile failed: " + read_text(log).substr(0, 200);
        return cost;
    }
    return count_spirv(read_text(opt_dis));
}

}  // namespace lc_bench
