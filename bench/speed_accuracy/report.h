// The report of speed_accuracy: summary.csv (one line per row), summary.md
// (a table per effect, the targets of targets.h checked, scaling verdicts,
// static costs) and the PNG plots.
#pragma once

#include <filesystem>
#include <map>
#include <vector>

#include "harness.h"
#include "static_costs.h"

namespace lc_bench {

void write_csv(const std::vector<Row>& rows, const std::filesystem::path& path);

// summary.md and the plots into `out`; `seconds` is the run's duration.
void write_markdown(const Bench& bench, const std::map<lc::detail::VariantKey, StaticCost>& costs,
                    const std::filesystem::path& out, double seconds);

}  // namespace lc_bench
