// The C++ mirror on cases worked out by hand (in double), at float and double.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "math/local_correction.h"

namespace lc::detail {
namespace {

using dvec3 = glm::dvec3;

dvec3 exit_point(dvec3 p, dvec3 d, dvec3 lo = dvec3(-1), dvec3 hi = dvec3(1)) {
    dvec3 cmin, cmax;
    box_clamp_bounds(lo, hi, double(kInsideMargin), &cmin, &cmax);
    return box_exit_point(p, d, lo, hi, cmin, cmax, double(kDirectionEpsilon));
}

TEST(LocalCorrection, AxisAlignedRaysLeaveThroughTheFaceAhead) {
    EXPECT_EQ(exit_point(dvec3(0.2, 0.3, 0.4), dvec3(1, 0, 0)).x, 1.0);
    EXPECT_EQ(exit_point(dvec3(0.2, 0.3, 0.4), dvec3(0, -1, 0)).y, -1.0);
    const dvec3 hit = exit_point(dvec3(0.2, 0.3, 0.4), dvec3(0, 0, 1));
    EXPECT_EQ(hit.z, 1.0);
    EXPECT_NEAR(hit.x, 0.2, 1e-5) << "a zero component moves the hit by at most epsilon * t";
    EXPECT_NEAR(hit.y, 0.3, 1e-5);
}

TEST(LocalCorrection, ObliqueRayMatchesHandComputedHit) {
    // From (0.5, 0, 0) along (1, 1, 0)/sqrt2: x reaches 1 at t' = 0.5 (in units of d), y = 0.5.
    const dvec3 hit = exit_point(dvec3(0.5, 0, 0), dvec3(1, 1, 0));
    EXPECT_NEAR(hit.x, 1.0, 1e-12);
    EXPECT_NEAR(hit.y, 0.5, 1e-12);
    EXPECT_NEAR(hit.z, 0.0, 1e-5);
}

TEST(LocalCorrection, SignedZerosAndOffBoxPointsNeverGiveNaNOrInf) {
    const double z = 0.0;
    for (dvec3 d : {dvec3(z, z, 1), dvec3(-z, -z, -1), dvec3(z, -z, z), dvec3(-z, -z, -z)}) {
        for (dvec3 p : {dvec3(0), dvec3(1, 1, 1), dvec3(-1, 0.3, 1), dvec3(5, -7, 2)}) {
            const dvec3 hit = exit_point(p, d);
            for (int i = 0; i < 3; ++i) ASSERT_TRUE(std::isfinite(hit[i])) << i;
            EXPECT_LE(glm::length(hit), std::sqrt(3.0) + 1e-9) << "the hit is on the box";
        }
    }
}

TEST(LocalCorrection, PointsOutsideAreClampedInside) {
    const dvec3 hit = exit_point(dvec3(3, 0, 0), dvec3(-1, 0, 0));
    EXPECT_NEAR(hit.x, -1.0, 1e-12) << "clamped to just inside +x, then out through -x";
}

TEST(LocalCorrection, FloatAgreesWithDoubleOnAGrid) {
    double worst = 0;
    for (int i = 0; i < 1000; ++i) {
        const dvec3 p(std::sin(i * 1.1) * 0.9, std::cos(i * 0.7) * 0.9, std::sin(i * 0.3) * 0.9);
        const dvec3 d = glm::normalize(dvec3(std::cos(i * 2.3), std::sin(i * 1.9), std::cos(i * 0.5 + 1)));
        const dvec3 exact = exit_point(p, d);
        glm::vec3 cmin, cmax;
        box_clamp_bounds(glm::vec3(-1), glm::vec3(1), kInsideMargin, &cmin, &cmax);
        const glm::vec3 single =
            box_exit_point(glm::vec3(p), glm::vec3(d), glm::vec3(-1), glm::vec3(1), cmin, cmax, kDirectionEpsilon);
        worst = std::max(worst, glm::length(dvec3(single) - exact));
    }
    EXPECT_LT(worst, 1e-5);
}

TEST(LocalCorrection, RefractionFallsBackOnTotalInternalReflection) {
    dvec3 t;
    const dvec3 n(0, 1, 0);
    EXPECT_TRUE(refract_direction(glm::normalize(dvec3(1, -1, 0)), n, 1.0 / 1.33, &t));
    EXPECT_NEAR(glm::length(t), 1.0, 1e-12);
    // Snell: sin(theta_t) = sin(45 deg) / 1.33.
    EXPECT_NEAR(t.x, std::sin(glm::radians(45.0)) / 1.33, 1e-12);
    // From inside at 60 degrees, beyond the 48.75 degree critical angle.
    EXPECT_FALSE(refract_direction(dvec3(std::sin(glm::radians(60.0)), -std::cos(glm::radians(60.0)), 0), n, 1.33, &t));
    EXPECT_TRUE(refract_direction(dvec3(0.3, -0.8, 0.1), n, 1.0, &t));
}

TEST(LocalCorrection, SchlickAtNormalAndGrazingIncidence) {
    EXPECT_NEAR(schlick_fresnel(1.0, 1.5), 0.04, 1e-12);
    EXPECT_NEAR(schlick_fresnel(0.0, 1.5), 1.0, 1e-12);
    EXPECT_NEAR(schlick_fresnel(1.0, 1.0), 0.0, 1e-12);
}

}  // namespace
}  // namespace lc::detail
