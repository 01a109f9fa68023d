// What roughness means (math/glossy_lobe.h): the Gaussian fit of GGX's
// reflected lobe, checked against importance-sampled GGX, the LOD it maps
// to, and the distance-based rule's C++ mirror (math/local_correction.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "math/glossy_lobe.h"
#include "math/local_correction.h"

namespace lc::detail {
namespace {

// Angles (radians) between the mirror direction and `count` reflected
// directions of GGX half vectors (alpha) sampled from D(h) (h.n), for a view
// ray making `incidence` radians with the normal; those reflected below the
// surface are left out, as the glossy truth (tools/reference) leaves them.
std::vector<double> ggx_reflected_angles(double alpha, double incidence, int count) {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const glm::dvec3 n(0, 0, 1), d(std::sin(incidence), 0.0, -std::cos(incidence));
    const glm::dvec3 mirror = d - 2.0 * glm::dot(n, d) * n;
    std::vector<double> angles;
    while (int(angles.size()) < count) {
        const double u = uniform(random), phi = 2.0 * M_PI * uniform(random);
        const double tan_h = alpha * std::sqrt(u / (1.0 - u)), theta_h = std::atan(tan_h);
        const glm::dvec3 h(std::sin(theta_h) * std::cos(phi), std::sin(theta_h) * std::sin(phi), std::cos(theta_h));
        const glm::dvec3 r = d - 2.0 * glm::dot(h, d) * h;
        if (r.z <= 0.0) continue;
        angles.push_back(std::acos(std::clamp(glm::dot(r, mirror), -1.0, 1.0)));
    }
    return angles;
}

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return v[v.size() / 2];
}

// The fit: sigma = 2 atan(alpha / sqrt(1 + 2 alpha^2)) / sqrt(2 ln 2), the
// Gaussian with the median angle of GGX's reflected lobe (below-surface
// directions left out). Measured against 200000 sampled directions per
// roughness along the normal: within 0.5% from 0.05 to 0.7 (the plain
// 2 atan(alpha), which keeps the below-surface half vectors, is 6% off at
// 0.5 and 19% at 0.7). At 60 degrees incidence the lobe is no longer round;
// its median is printed (the mapping assumes the normal).
TEST(GlossyLobe, GaussianFitHasTheMedianAngleOfSampledGgx) {
    const double gaussian_median = std::sqrt(2.0 * std::log(2.0));  // in sigmas
    for (double roughness : {0.05, 0.1, 0.2, 0.3, 0.5, 0.7}) {
        const double alpha = roughness * roughness, sigma = ggx_reflected_sigma(roughness);
        const double sampled = median(ggx_reflected_angles(alpha, 0.0, 200000));
        const double oblique = median(ggx_reflected_angles(alpha, M_PI / 3.0, 200000));
        std::printf(
            "[ measured ] roughness %.2f alpha %.4f: sigma %.5f rad (%.3f alpha), median %.5f sampled "
            "%.5f, at 60 deg %.5f\n",
            roughness, alpha, sigma, sigma / alpha, sigma * gaussian_median, sampled, oblique);
        EXPECT_NEAR(sigma * gaussian_median, sampled, 0.01 * sampled) << "roughness " << roughness;
    }
    // The control: the spread a plain "sigma = alpha" would give is far off.
    const double sampled = median(ggx_reflected_angles(0.09, 0.0, 200000));
    EXPECT_GT(std::fabs(0.09 * gaussian_median - sampled), 0.3 * sampled);
}

TEST(GlossyLobe, RoughnessLodIsTheFilteredLevelOfTheLobe) {
    float unclamped = 0.0f;
    // 0.3 on a 256^2 chain of 9 levels: sigma 0.1513 rad, 2^L = 0.1513 * 256.
    EXPECT_NEAR(roughness_lod(0.3f, 256, 9, &unclamped), std::log2(ggx_reflected_sigma(0.3) * 256.0), 1e-5);
    EXPECT_NEAR(unclamped, 5.275f, 0.01f);
    // Narrow lobes clamp at level 0 (the unclamped LOD stays below it), wide ones at the last level.
    EXPECT_EQ(roughness_lod(0.05f, 64, 7, &unclamped), 0.0f);
    EXPECT_LT(unclamped, 0.0f);
    EXPECT_EQ(roughness_lod(1.0f, 8, 2), 1.0f);
    // Roughness 1 (sigma 0.889 rad) sits 0.17 below the last level of any full chain: log2(0.889).
    EXPECT_NEAR(roughness_lod(1.0f, 64, 7), 6.0f + std::log2(0.8889f), 1e-3);
    EXPECT_EQ(roughness_lod(0.0f, 256, 9), 0.0f);
    EXPECT_EQ(roughness_lod(0.5f, 256, 1), 0.0f) << "no mips: level 0";
    // The old mapping, roughness * (levels - 1), was far sharper at 0.3: 2.4.
    EXPECT_GT(roughness_lod(0.3f, 256, 9), 2.4f + 2.0f);
}

// Distance-based roughness's mirror: the base LOD plus log2(|P-Q| / |Q-C|).
TEST(GlossyLobe, DistanceLodAddsTheLog2OfTheDistanceRatio) {
    using V = glm::dvec3;
    const V box_min(-1.0), box_max(1.0);
    double distance = 0.0;
    // From (0.5, 0, 0) along +x: Q = (1, 0, 0), |P-Q| = 0.5, |Q-C| = 1.
    const V q = box_exit_point(V(0.5, 0, 0), V(1, 0, 0), box_min, box_max, &distance);
    EXPECT_EQ(q, V(1, 0, 0));
    EXPECT_DOUBLE_EQ(distance, 0.5);
    EXPECT_DOUBLE_EQ(distance_lod(4.0, q, distance, 8.0), 3.0);
    // From (-0.5, 0, 0) along +x: |P-Q| = 1.5, but the ratio is capped at 1: never blurrier than the base.
    const V q2 = box_exit_point(V(-0.5, 0, 0), V(1, 0, 0), box_min, box_max, &distance);
    EXPECT_DOUBLE_EQ(distance, 1.5);
    EXPECT_DOUBLE_EQ(distance_lod(4.0, q2, distance, 8.0), 4.0);
    // Along +y from (0.5, 0, 0): Q = (0.5, 1, 0), |P-Q| = 1, |Q-C| = sqrt(1.25).
    const V q3 = box_exit_point(V(0.5, 0, 0), V(0, 2, 0), box_min, box_max, &distance);
    EXPECT_NEAR(distance_lod(4.0, q3, distance, 8.0), 4.0 - 0.5 * std::log2(1.25), 1e-12);
    // Clamped to the chain; a point on the proxy (|P-Q| = 0) gets level 0.
    EXPECT_DOUBLE_EQ(distance_lod(9.5, q2, distance, 8.0), 8.0);
    EXPECT_DOUBLE_EQ(distance_lod(4.0, q, 0.0, 8.0), 0.0);
    // The shadow lookup is the same exit point of the ray to the light.
    double shadow_distance = 0.0;
    EXPECT_EQ(shadow_lookup_direction(V(0.5, 0, 0), V(1.5, 0, 0), box_min, box_max, &shadow_distance), q);
    EXPECT_DOUBLE_EQ(shadow_distance, 0.5);
}

}  // namespace
}  // namespace lc::detail
