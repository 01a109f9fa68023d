// The report of speed_accuracy: summary.md (a table per effect, the targets
// of targets.h checked, scaling verdicts, static costs). summary.csv (one
// line per row) and the PNG plots drawn from it by bench/plot_results.py
// are the measurement core's (tools/measure/results.h; main.cpp calls them).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "harness.h"
#include "static_costs.h"

namespace lc_bench {

// summary.md into `out`; `seconds` is the run's duration, `plots` why the
// plots were not drawn ("" = drawn).
void write_markdown(const Bench& bench, const std::map<lc::detail::VariantKey, StaticCost>& costs,
                    const std::filesystem::path& out, double seconds, const std::string& plots);

}  // namespace lc_bench
