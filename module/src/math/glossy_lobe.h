// What lc_material.roughness means: GGX with alpha = roughness^2, read at
// the LC_MIPS_FILTERED level whose Gaussian lobe matches the GGX lobe of the
// reflected direction. The draw computes the level once per draw, on the CPU.
#pragma once

#include <cmath>
#include <cstdint>

#include "localcube/localcube.h"

namespace lc::detail {

// The standard deviation (radians, per axis on the sphere) of the Gaussian
// that stands in for the GGX lobe of reflected directions, for a view along
// the normal. GGX's half vectors (sampled from D(h) (h.n)) have
// P(tan theta_h < t) = t^2 / (alpha^2 + t^2); the reflected direction turns
// by twice theta_h and goes below the surface past theta_h = 45 degrees
// (t = 1), where it is left out (as the glossy truth in tools/reference
// leaves it). The median of what is left is t = alpha / sqrt(1 + 2 alpha^2),
// so the reflected lobe's median angle is 2 atan(that). A 2D Gaussian's
// median angle is sigma sqrt(2 ln 2), and matching the medians gives the
// sigma below (about 1.70 alpha for small alpha). GGX's tails are heavier
// than any Gaussian's (its variance diverges), so the median, not the
// spread, is what is matched. tests/unit/glossy_lobe_test.cpp checks it
// against importance-sampled GGX.
inline double ggx_reflected_sigma(double roughness) {
    const double alpha = roughness * roughness;
    const double median_tan = alpha / std::sqrt(1.0 + 2.0 * alpha * alpha);
    return 2.0 * std::atan(median_tan) / std::sqrt(2.0 * std::log(2.0));
}

// The LC_MIPS_FILTERED LOD of a Gaussian lobe of `sigma` radians on a
// size^2 cubemap (level L's lobe is LC_FILTERED_LOD_ANGLE 2^L / size), not
// clamped: below 0 for lobes narrower than level 1's half, -inf for sigma 0.
inline double filtered_lod(double sigma, uint32_t size) {
    return std::log2(sigma * double(size) / double(LC_FILTERED_LOD_ANGLE));
}

// The LOD a draw of `roughness` reads on a cubemap of `size` and `levels`
// (the unclamped one in *unclamped, if given): level 0 for roughness 0, else
// filtered_lod of the GGX lobe clamped to [0, levels - 1]. LC_MIPS_GENERATE
// chains get the same LOD (their box-filtered levels are not calibrated).
inline float roughness_lod(float roughness, uint32_t size, uint32_t levels, float* unclamped = nullptr) {
    const double lod = roughness > 0.0f ? filtered_lod(ggx_reflected_sigma(roughness), size) : -1e9;
    const double max_lod = double(levels - 1);
    if (unclamped) *unclamped = float(std::fmax(lod, -1e9));
    return float(lod < 0.0 ? 0.0 : lod > max_lod ? max_lod : lod);
}

}  // namespace lc::detail
