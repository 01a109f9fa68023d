// The error of a rendered image against its truth, in 0-255 units: what the
// tests assert on and what the bench (bench/speed_accuracy) and the glTF
// scene tool (tools/gltf_scene) report. One implementation for all three;
// tests/support/images.h brings it into lc_test.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lc_measure {

struct RgbaImage {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> pixels;  // RGBA8, top row first
};

// Error statistics over the pixels where mask != 0, per channel (RGB) in
// 0-255 units: mean, 99th percentile, and the fraction of pixels whose
// largest channel error is over `threshold`.
struct ImageError {
    double mean = 0, p99 = 0, max = 0, fraction_over = 0;
    size_t pixels = 0;
};
ImageError compare_rgb(const RgbaImage& actual, const RgbaImage& expected, const std::vector<uint8_t>& mask,
                       double threshold);

// Shrinks a mask by one pixel (a pixel stays only if its 4 neighbours are
// set), so silhouette pixels, where rasterization and ray casting may
// disagree about coverage, are not compared.
std::vector<uint8_t> erode(const std::vector<uint8_t>& mask, uint32_t width, uint32_t height);

}  // namespace lc_measure
