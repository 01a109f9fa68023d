// The report of speed_accuracy: summary.csv (one line per row) and summary.md
// (a table per effect, the targets of targets.h checked, scaling verdicts,
// static costs). The PNG plots are drawn from summary.csv by
// bench/plot_results.py (main.cpp runs it).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "harness.h"
#include "static_costs.h"

namespace lc_bench {

void write_csv(const std::vector<Row>& rows, const std::filesystem::path& path);

// summary.md into `out`; `seconds` is the run's duration, `plots` why the
// plots were not drawn ("" = drawn).
void write_markdown(const Bench& bench, const std::map<lc::detail::VariantKey, StaticCost>& costs,
                    const std::filesystem::path& out, double seconds, const std::string& plots);

}  // namespace lc_bench
