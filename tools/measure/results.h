// The rows of measure.h written out as the bench (bench/speed_accuracy) and
// the glTF scene tool (tools/gltf_scene) both do: summary.csv in one set of
// columns, and the Pareto plots drawn from it by bench/plot_results.py.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "measure/measure.h"

namespace lc_measure {

// v with `decimals` fixed decimals.
std::string fmt(double v, int decimals = 3);

// An error figure: fixed decimals, or 2 significant digits under 1, where
// fixed decimals lose it (the bench's precision rows' fp32 errors are ~1e-4 texels).
std::string error_cell(double v, int decimals);

// summary.csv: effect, technique, setting, ms_median, ms_min, ms_max, ratio,
// baseline, mean_err, p99_err, ratio_min, ratio_max, repeats, label, plot;
// a row not timed leaves the timing fields empty, one without a truth the
// error fields and plot.
void write_csv(const std::vector<Row>& rows, const std::filesystem::path& path);

// Draws the plots of <out>/summary.csv into `out` with bench/plot_results.py
// (pareto_<effect>.png per effect; `caption` under each, with quotes and
// backslashes dropped): the system python3 first (Debian's
// python3-matplotlib is for it), then python3 from PATH. Returns "" when
// drawn, else why not.
std::string draw_plots(const std::filesystem::path& out, const std::string& caption);

}  // namespace lc_measure
