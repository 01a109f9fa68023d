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

std::vector<uint8_t> erode(const std::vector<uint8_t>& mask, uint32_t width, uint32_t height) {
    std::vector<uint8_t> out(mask.size(), 0);
    for (uint32_t y = 1; y + 1 < height; ++y)
        for (uint32_t x = 1; x + 1 < width; ++x) {
            const size_t i = size_t(y) * width + x;
            out[i] = mask[i] && mask[i - 1] && mask[i + 1] && mask[i - width] && mask[i + width];
        }
    return out;
}

}  // namespace lc_measure
