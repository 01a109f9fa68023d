// Precision rows: the corrected lookup direction at fp32 and emulated fp16
// over the stability work's extreme matrix (tests/stability), in texels of a
// 256^2 face against the exact answer. CPU arithmetic: nothing to time.
#include <cmath>
#include <cstdio>

#include "groups.h"
#include "stability/formulations.h"

namespace lc_bench {

void precision(Bench& bench) {
    using lc::detail::Half;
    const std::vector<lc_stability::Case> matrix = lc_stability::extreme_matrix();
    auto add = [&](const std::string& technique, glm::dvec3 (*direction)(const lc_stability::Case&), double margin) {
        std::vector<double> errors;
        for (const lc_stability::Case& c : matrix) {
            const double e = lc_stability::angle_in_texels(direction(c), lc_stability::exact_direction(c, margin));
            if (std::isfinite(e)) errors.push_back(e);
        }
        std::sort(errors.begin(), errors.end());
        Row r;
        r.effect = "precision";
        r.technique = technique + " (texels)";
        r.plot = OnPlot::kNone;
        r.pixels = errors.size();
        r.has_error = !errors.empty();
        if (r.has_error) {
            double sum = 0;
            for (double e : errors) sum += e;
            r.mean_err = sum / double(errors.size());
            r.p99_err = errors[size_t(std::ceil(0.99 * double(errors.size()))) - 1];  // nearest rank
        }
        char text[200];
        std::snprintf(text, sizeof text, "%zu cases, error in texels of a 256^2 face; max %.3g; non-finite %zu",
                      matrix.size(), r.has_error ? errors.back() : 0.0, matrix.size() - errors.size());
        r.setting = text;
        bench.rows.push_back(r);
    };
    add("lean exit fp32", lc_stability::robust_direction<float>, lc_stability::inside_margin<float>());
    add("lean exit fp16", lc_stability::robust_direction<Half>, lc_stability::inside_margin<Half>());
    add("naive fp32", lc_stability::naive_direction<float>, lc_stability::inside_margin<float>());
    add("naive fp16", lc_stability::naive_direction<Half>, lc_stability::inside_margin<Half>());
    progress("precision: %zu extreme-matrix cases at fp32 and fp16", matrix.size());
}

}  // namespace lc_bench
