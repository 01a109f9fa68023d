// Prints the numerical-stability table of the README: for each formulation
// and precision, over the extreme matrix (tests/stability), the worst error
// of the corrected lookup direction in texels of a 256^2 face and the count
// of non-finite results, overall and for the classes of case that break
// the seed's formulation.
//
//   build/bench/stability_table > bench/results/stability.md
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "stability/formulations.h"

using lc::detail::Half;
using namespace lc_stability;

namespace {

struct Row {
    size_t cases = 0, non_finite = 0;
    double worst = 0;
};

template <typename T>
Row measure(glm::dvec3 (*formulation)(const Case&), const std::vector<Case>& matrix,
            const std::function<bool(const Case&)>& in) {
    Row row;
    for (const Case& c : matrix) {
        if (!in(c)) continue;
        ++row.cases;
        const double e = angle_in_texels(formulation(c), exact_direction(c, inside_margin<T>()));
        if (std::isfinite(e))
            row.worst = std::max(row.worst, e);
        else
            ++row.non_finite;
    }
    return row;
}

std::string cell(const Row& r) {
    char text[64];
    if (r.non_finite == r.cases)
        std::snprintf(text, sizeof text, "none finite / %zu", r.non_finite);
    else
        std::snprintf(text, sizeof text, "%.3g / %zu", r.worst, r.non_finite);
    return text;
}

}  // namespace

int main() {
    const std::vector<Case> matrix = extreme_matrix();
    const std::pair<const char*, std::function<bool(const Case&)>> columns[] = {
        {"all cases", [](const Case&) { return true; }},
        {"on a face, axial ±0 directions",
         [](const Case& c) { return c.group.find("on a face / axial") != std::string::npos; }},
        {"outside the box", [](const Case& c) { return c.group.find("outside") != std::string::npos; }},
        {"box 1:10000", [](const Case& c) { return c.aspect == 1e4; }},
        {"offset 1e5", [](const Case& c) { return c.offset == 1e5; }},
    };
    std::printf(
        "Worst error in texels of a 256² face / non-finite results, over %zu cases\n"
        "(`build/bench/stability_table`; the cases are in tests/stability/extreme_matrix.cpp).\n\n",
        matrix.size());
    std::printf("| formulation |");
    for (const auto& column : columns) std::printf(" %s |", column.first);
    std::printf("\n| --- |");
    for (size_t i = 0; i < sizeof columns / sizeof columns[0]; ++i) std::printf(" --- |");
    std::printf("\n");
    auto row = [&](const char* name, auto measure_column) {
        std::printf("| %s |", name);
        for (const auto& column : columns) std::printf(" %s |", cell(measure_column(column.second)).c_str());
        std::printf("\n");
    };
    row("module (lean exit), fp32",
        [&](const auto& in) { return measure<float>(robust_direction<float>, matrix, in); });
    row("module (lean exit), fp16", [&](const auto& in) { return measure<Half>(robust_direction<Half>, matrix, in); });
    row("seed's naive, fp32", [&](const auto& in) { return measure<float>(naive_direction<float>, matrix, in); });
    row("seed's naive, fp16", [&](const auto& in) { return measure<Half>(naive_direction<Half>, matrix, in); });
    return 0;
}
