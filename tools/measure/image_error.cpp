#include "measure/image_error.h"

#include <algorithm>
#include <cmath>

namespace lc_measure {

ImageError compare_rgb(const RgbaImage& actual, const RgbaImage& expected, const std::vector<uint8_t>& mask,
                       double threshold) {
    ImageError e;
    std::vector<double> errors;
    double sum = 0;
    size_t over = 0;
    for (size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i]) continue;
        double worst = 0;
        for (int c = 0; c < 3; ++c) {
            const double d = std::abs(double(actual.pixels[i * 4 + c]) - double(expected.pixels[i * 4 + c]));
            errors.push_back(d);
            sum += d;
            worst = std::max(worst, d);
        }
        over += worst > threshold;
        ++e.pixels;
    }
    if (errors.empty()) return e;
    e.mean = sum / double(errors.size());
    std::sort(errors.begin(), errors.end());
    e.p99 = errors[std::min(errors.size() - 1, size_t(0.99 * double(errors.size())))];
    e.max = errors.back();
    e.fraction_over = double(over) / double(e.pixels);
    return e;
}

}  // namespace lc_measure
