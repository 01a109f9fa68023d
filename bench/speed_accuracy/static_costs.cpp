#include "static_costs.h"

#include <unistd.h>

#include <filesystem>
#include <set>

#include "shaders/shader_library.h"

namespace fs = std::filesystem;

namespace lc_bench {

std::map<lc::detail::VariantKey, StaticCost> static_costs(const std::vector<Row>& rows) {
    std::set<lc::detail::VariantKey> keys;
    for (const Row& r : rows) keys.insert(r.variants.begin(), r.variants.end());
    const fs::path shader_folder = fs::temp_directory_path() / ("lc_bench_spirv_" + std::to_string(::getpid()));
    fs::create_directories(shader_folder);
    std::map<lc::detail::VariantKey, StaticCost> costs;
    for (auto key : keys)
        costs[key] = compile_and_count(lc::detail::variant_source(key, lc::detail::ShaderStage::kFragment).c_str(),
                                       shader_folder, lc::detail::variant_name(key).c_str());
    fs::remove_all(shader_folder);
    progress("static costs of %zu variants counted", costs.size());
    return costs;
}

}  // namespace lc_bench
