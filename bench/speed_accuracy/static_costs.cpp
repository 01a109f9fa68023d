#include "static_costs.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "shaders/shader_library.h"

namespace fs = std::filesystem;

namespace lc_bench {

namespace {

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool is_tool(const char* path) { return path && *path && !std::strstr(path, "NOTFOUND"); }

// The ES 3.00 fragment source compiled as ES 3.10 for OpenGL SPIR-V (-G; SPIR-V
// needs ES >= 3.10, and auto-mapped locations and bindings since the module's
// uniforms carry none), optimized (-O), then disassembled and counted.
StaticCost static_cost(lc::detail::VariantKey key, const fs::path& folder) {
    StaticCost cost;
    if (!is_tool(LC_GLSLANG_VALIDATOR) || !is_tool(LC_SPIRV_OPT) || !is_tool(LC_SPIRV_DIS)) {
        cost.why = "glslangValidator, spirv-opt or spirv-dis missing";
        return cost;
    }
    std::string source = lc::detail::variant_source(key, lc::detail::ShaderStage::kFragment);
    const std::string version = "#version 300 es";
    if (source.compare(0, version.size(), version) == 0) source.replace(0, version.size(), "#version 310 es");
    const std::string name = lc::detail::variant_name(key);
    const fs::path frag = folder / (name + ".frag"), spv = folder / (name + ".spv"), opt = folder / (name + ".opt.spv"),
                   dis = folder / (name + ".spvasm"), log = folder / (name + ".log");
    std::ofstream(frag) << source;
    const std::string cmd = std::string(LC_GLSLANG_VALIDATOR) + " -G --auto-map-locations --auto-map-bindings -o '" +
                            spv.string() + "' '" + frag.string() + "' > '" + log.string() + "' 2>&1 && " +
                            LC_SPIRV_OPT + " -O '" + spv.string() + "' -o '" + opt.string() + "' >> '" + log.string() +
                            "' 2>&1 && " + LC_SPIRV_DIS + " '" + opt.string() + "' -o '" + dis.string() + "' >> '" +
                            log.string() + "' 2>&1";
    if (std::system(cmd.c_str()) != 0) {
        cost.why = "compile failed: " + read_text(log).substr(0, 200);
        return cost;
    }
    std::istringstream lines(read_text(dis));
    for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string op;
        while (words >> op && op.compare(0, 2, "Op") != 0) {
        }
        if (op.compare(0, 2, "Op") != 0) continue;
        auto starts = [&](const char* p) { return op.compare(0, std::strlen(p), p) == 0; };
        const bool signed_arithmetic = starts("OpSDiv") || starts("OpSMod") || starts("OpSNegate") ||
                                       starts("OpSLessThan") || starts("OpSGreaterThan");
        if (starts("OpImage"))
            ++cost.fetches, ++cost.total;
        else if (starts("OpF") || starts("OpI") || signed_arithmetic || starts("OpExtInst") || starts("OpDot") ||
                 starts("OpVectorTimes") || starts("OpMatrixTimes") || starts("OpOuterProduct") || starts("OpSelect") ||
                 starts("OpLogical") || starts("OpU") || starts("OpConvert") || starts("OpTranspose"))
            ++cost.alu, ++cost.total;
        else if (!starts("OpDecorate") && !starts("OpName") && !starts("OpMemberName") && !starts("OpType") &&
                 !starts("OpConstant") && !starts("OpCapability") && !starts("OpExt") && !starts("OpMemoryModel") &&
                 !starts("OpEntryPoint") && !starts("OpExecutionMode") && !starts("OpSource") &&
                 !starts("OpVariable") && !starts("OpFunction") && !starts("OpLabel") && !starts("OpMemberDecorate") &&
                 !starts("OpModuleProcessed"))
            ++cost.total;  // loads, stores, composites, branches, phis
    }
    cost.ok = true;
    return cost;
}

}  // namespace

std::map<lc::detail::VariantKey, StaticCost> static_costs(const std::vector<Row>& rows) {
    std::set<lc::detail::VariantKey> keys;
    for (const Row& r : rows) keys.insert(r.variants.begin(), r.variants.end());
    const fs::path shader_folder = fs::temp_directory_path() / ("lc_bench_spirv_" + std::to_string(::getpid()));
    fs::create_directories(shader_folder);
    std::map<lc::detail::VariantKey, StaticCost> costs;
    for (auto key : keys) costs[key] = static_cost(key, shader_folder);
    fs::remove_all(shader_folder);
    progress("static costs of %zu variants counted", costs.size());
    return costs;
}

}  // namespace lc_bench
