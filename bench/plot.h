// A tiny rasterizer for the benchmark's plots: axes with ticks, coloured
// points with short labels, polylines, all text in a built-in 3x5 font
// (digits, capitals, a few signs), written as PNG.
// No plotting dependency, so the results regenerate on any machine.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lc_bench {

struct Rgb {
    uint8_t r, g, b;
};

struct PlotPoint {
    double x, y;
    Rgb color;
    std::string label;     // drawn next to the point, where it overlaps no other label if it can; "" = none
    bool on_front = true;  // counted by pareto_front
};

struct PlotSeries {  // a polyline through points in data space
    std::vector<std::pair<double, double>> points;
    Rgb color;
};

struct Plot {
    std::vector<PlotPoint> points;
    std::vector<PlotSeries> lines;
    bool log_x = false, log_y = false;
};

// The Pareto front of (cost x, error y), both lower-better: the points no
// other point beats on both, sorted by x; points with on_front false are left out.
std::vector<std::pair<double, double>> pareto_front(const std::vector<PlotPoint>& points);

// Renders `plot` at width x height into a PNG. Tick values are printed with
// the digit font; returns false if the file cannot be written.
bool write_plot_png(const Plot& plot, const std::string& path, int width = 640, int height = 480);

}  // namespace lc_bench
