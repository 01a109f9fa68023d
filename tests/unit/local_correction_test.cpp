// The C++ mirror on cases worked out by hand (in double), at float and double.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "math/local_correction.h"

namespace lc::detail {
namespace {

using dvec3 = glm::dvec3;

// The exit of the ray from p (clamped in, as the vertex stage does) through
// the box [lo, hi], and the lookup direction the lean exit returns for it.
dvec3 clamped(dvec3 p, dvec3 lo, dvec3 hi) {
    dvec3 cmin, cmax;
    box_clamp_bounds(lo, hi, double(kInsideMargin), &cmin, &cmax);
    return clamp_into_box(p, cmin, cmax);
}
dvec3 exit_point(dvec3 p, dvec3 d, dvec3 lo = dvec3(-1), dvec3 hi = dvec3(1)) {
    p = clamped(p, lo, hi);
    const Exit<double> exit = box_exit(p, d, lo, hi);
    return p + d * (exit.ahead / exit.speed);
}
dvec3 lookup(dvec3 p, dvec3 d, dvec3 lo = dvec3(-1), dvec3 hi = dvec3(1)) {
    return box_lookup_direction(clamped(p, lo, hi), d, lo, hi);
}
// Whether a is b times a positive factor, to `tolerance` in angle (radians).
bool same_direction(dvec3 a, dvec3 b, double tolerance = 1e-12) {
    return glm::dot(a, b) > 0.0 && glm::length(glm::cross(glm::normalize(a), glm::normalize(b))) <= tolerance;
}

TEST(LocalCorrection, AxisAlignedRaysLeaveThroughTheFaceAheadExactly) {
    EXPECT_EQ(exit_point(dvec3(0.2, 0.3, 0.4), dvec3(1, 0, 0)), dvec3(1.0, 0.3, 0.4));
    EXPECT_EQ(exit_point(dvec3(0.2, 0.3, 0.4), dvec3(0, -1, 0)), dvec3(0.2, -1.0, 0.4));
    // No epsilon moves the hit: the zero components stay exactly zero.
    EXPECT_EQ(lookup(dvec3(0.2, 0.3, 0.4), dvec3(0, 0, 1)), dvec3(0.2, 0.3, 1.0));
    const dvec3 twice = lookup(dvec3(0.2, 0.3, 0.4), dvec3(0, 0, -2));
    EXPECT_EQ(twice.x, 0.4) << "the exit times the speed, 2";
    EXPECT_EQ(twice.y, 0.6);
    EXPECT_NEAR(twice.z, -2.0, 1e-15);
}

TEST(LocalCorrection, ObliqueRayMatchesHandComputedHit) {
    // From (0.5, 0, 0) along (1, 1, 0): x reaches 1 at t = 0.5, where y = 0.5.
    EXPECT_EQ(exit_point(dvec3(0.5, 0, 0), dvec3(1, 1, 0)), dvec3(1.0, 0.5, 0.0));
    EXPECT_TRUE(same_direction(lookup(dvec3(0.5, 0, 0), dvec3(1, 1, 0)), dvec3(1.0, 0.5, 0.0)));
}

TEST(LocalCorrection, TheLookupIsTheExitTimesAPositiveFactor) {
    for (int i = 0; i < 1000; ++i) {
        const dvec3 p(std::sin(i * 1.1) * 0.9, std::cos(i * 0.7) * 0.9, std::sin(i * 0.3) * 0.9);
        const dvec3 d(std::cos(i * 2.3), std::sin(i * 1.9), std::cos(i * 0.5 + 1));
        ASSERT_TRUE(same_direction(lookup(p, d), exit_point(p, d), 1e-12)) << i;
        ASSERT_NEAR(
            glm::length(exit_point(p, d) - p) / glm::length(d),
            std::min({(d.x > 0 ? 1 - p.x : 1 + p.x) / std::abs(d.x), (d.y > 0 ? 1 - p.y : 1 + p.y) / std::abs(d.y),
                      (d.z > 0 ? 1 - p.z : 1 + p.z) / std::abs(d.z)}),
            1e-12)
            << "the nearest plane ahead, found by products, is the slab method's";
    }
}

TEST(LocalCorrection, SignedZerosAndOffBoxPointsNeverGiveNaNInfOrZero) {
    const double z = 0.0;
    for (dvec3 d : {dvec3(z, z, 1), dvec3(-z, -z, -1), dvec3(z, -z, 1e-30), dvec3(1e-30, -z, -z)}) {
        for (dvec3 p : {dvec3(0), dvec3(1, 1, 1), dvec3(-1, 0.3, 1), dvec3(5, -7, 2)}) {
            const dvec3 l = lookup(p, d), hit = exit_point(p, d);
            for (int i = 0; i < 3; ++i) ASSERT_TRUE(std::isfinite(l[i]) && std::isfinite(hit[i])) << i;
            EXPECT_GT(glm::length(l), 0.0);
            EXPECT_LE(glm::length(hit), std::sqrt(3.0) + 1e-9) << "the hit is on the box";
        }
    }
}

TEST(LocalCorrection, PointsOutsideAreClampedInside) {
    EXPECT_NEAR(exit_point(dvec3(3, 0, 0), dvec3(-1, 0, 0)).x, -1.0, 1e-12)
        << "clamped to just inside +x, then out through -x";
}

TEST(LocalCorrection, FloatAgreesWithDoubleOnAGrid) {
    double worst = 0;
    for (int i = 0; i < 1000; ++i) {
        const dvec3 p(std::sin(i * 1.1) * 0.9, std::cos(i * 0.7) * 0.9, std::sin(i * 0.3) * 0.9);
        const dvec3 d = glm::normalize(dvec3(std::cos(i * 2.3), std::sin(i * 1.9), std::cos(i * 0.5 + 1)));
        const dvec3 exact = glm::normalize(lookup(p, d));
        const glm::vec3 single = box_lookup_direction(glm::vec3(p), glm::vec3(d), glm::vec3(-1), glm::vec3(1));
        worst = std::max(worst, glm::length(glm::normalize(dvec3(single)) - exact));
    }
    EXPECT_LT(worst, 1e-5);
}

// The vertex stage clamps, the fragment stage interpolates: for a triangle
// inside the box that is the per-fragment clamp exactly; for one partly
// outside, the points interpolated from its clamped corners are still inside
// (the box is convex) but are not its own points clamped: along the floor
// of a box extended past a wall, the shaded points near the wall slide in.
TEST(LocalCorrection, TheVertexClampKeepsInterpolatedPointsInsideAndChangesOnlyTrianglesThatLeave) {
    const dvec3 lo(-1), hi(1);
    dvec3 cmin, cmax;
    box_clamp_bounds(lo, hi, double(kInsideMargin), &cmin, &cmax);
    auto interpolate = [](const dvec3 v[3], double u, double w) { return v[0] * (1 - u - w) + v[1] * u + v[2] * w; };
    const dvec3 inside[3] = {dvec3(-0.5, -0.9, -0.5), dvec3(0.8, -0.9, -0.5), dvec3(-0.5, -0.9, 0.7)};
    const dvec3 leaving[3] = {dvec3(-0.5, -0.9, -0.5), dvec3(3.0, -0.9, -0.5), dvec3(-0.5, -0.9, 0.7)};
    double worst_inside = 0, worst_leaving = 0;
    for (int i = 0; i <= 10; ++i) {
        for (int j = 0; i + j <= 10; ++j) {
            const double u = i / 10.0, w = j / 10.0;
            for (int k = 0; k < 2; ++k) {
                const dvec3* v = k ? leaving : inside;
                const dvec3 clamped_corners[3] = {clamp_into_box(v[0], cmin, cmax), clamp_into_box(v[1], cmin, cmax),
                                                  clamp_into_box(v[2], cmin, cmax)};
                const dvec3 per_vertex = interpolate(clamped_corners, u, w);
                const dvec3 per_fragment = clamp_into_box(interpolate(v, u, w), cmin, cmax);
                EXPECT_TRUE(glm::all(glm::greaterThanEqual(per_vertex, cmin)) &&
                            glm::all(glm::lessThanEqual(per_vertex, cmax)));
                (k ? worst_leaving : worst_inside) =
                    std::max(k ? worst_leaving : worst_inside, glm::length(per_vertex - per_fragment));
            }
        }
    }
    EXPECT_LT(worst_inside, 1e-12);
    EXPECT_GT(worst_leaving, 0.1) << "a triangle that leaves the box is shaded at other points inside it";
}

TEST(LocalCorrection, TheUnnormalizedReflectionIsTheReflectionTimesAPositiveFactor) {
    for (int i = 0; i < 100; ++i) {
        const dvec3 d(std::cos(i * 2.3) * 7, std::sin(i * 1.9) * 7, std::cos(i * 0.5 + 1) * 7);
        const dvec3 n(std::sin(i * 0.9) * 0.3, std::cos(i * 1.3) * 0.3, 0.2);
        EXPECT_TRUE(
            same_direction(reflect_unnormalized(d, n), glm::reflect(glm::normalize(d), glm::normalize(n)), 1e-12))
            << i;
    }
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

// The sphere model is a sphere: its exit is the ray's second hit on the
// sphere of that diameter touching the surface, and it leaves at the angle
// it entered by (so the leaving ray, met from outside, refracts back into t).
TEST(LocalCorrection, TheSphereModelLeavesWhereTheSphereDoesAtTheAngleItEntered) {
    const dvec3 n = glm::normalize(dvec3(0.2, 1.0, -0.3)), p(0.1, 0.4, -0.2);
    const double thickness = 0.7, ior = 1.5;
    for (double tilt : {0.0, 0.3, 0.9, 1.4}) {
        const dvec3 d = glm::normalize(-n + tilt * glm::normalize(glm::cross(n, dvec3(1, 0, 0))));
        dvec3 t, exit;
        ASSERT_TRUE(refract_direction(d, n, 1.0 / ior, &t));
        const dvec3 leaving = sphere_solid_exit(p, t, n, thickness, ior, &exit);
        const dvec3 centre = p - 0.5 * thickness * n;
        EXPECT_NEAR(glm::length(exit - centre), 0.5 * thickness, 1e-12) << tilt;
        EXPECT_NEAR(glm::length(leaving), 1.0, 1e-12) << tilt;
        const dvec3 outward = (exit - centre) / (0.5 * thickness);
        EXPECT_NEAR(glm::dot(leaving, outward), -glm::dot(d, n), 1e-12) << "the exit angle is the entry angle";
    }
    // Tangent in (grazing, rounding past total reflection) and a vanishing thickness: finite, no NaN.
    dvec3 exit;
    const dvec3 grazing = glm::normalize(dvec3(1, -1e-9, 0));
    const dvec3 out = sphere_solid_exit(p, grazing, dvec3(0, 1, 0), 1e-30, ior, &exit);
    EXPECT_TRUE(std::isfinite(out.x + out.y + out.z + exit.x + exit.y + exit.z));
}

// The slab hands back the view ray, displaced; an index that bends the ray
// to graze keeps the exit finite.
TEST(LocalCorrection, TheSlabModelLeavesParallelAndFinite) {
    const dvec3 n(0, 1, 0), d = glm::normalize(dvec3(0.5, -1, 0));
    dvec3 t, exit;
    ASSERT_TRUE(refract_direction(d, n, 1.0 / 1.5, &t));
    EXPECT_EQ(slab_solid_exit(dvec3(0), t, n, d, 0.2, &exit), d);
    EXPECT_NEAR(exit.y, -0.2, 1e-12);
    slab_solid_exit(dvec3(0), dvec3(1, 0, 0), n, d, 0.2, &exit);  // t along the surface
    EXPECT_TRUE(std::isfinite(exit.x)) << "the cosine is kept from 0";
}

TEST(LocalCorrection, DispersionSpreadsTheIndicesAsKhrMaterialsDispersion) {
    EXPECT_FLOAT_EQ(dispersion_half_spread(1.5f, 1.0f), 0.0125f);  // (ior - 1) * 0.025 * dispersion
    const glm::vec3 iors = dispersion_iors(1.5f, 0.0125f);
    EXPECT_FLOAT_EQ(iors.x, 1.4875f);
    EXPECT_FLOAT_EQ(iors.z, 1.5125f);
    EXPECT_FLOAT_EQ(dispersion_iors(1.01f, dispersion_half_spread(1.01f, 10.0f) * 10.0f).x, 1.0f) << "red kept >= 1";
    const glm::vec3 below = dispersion_iors(0.75f, dispersion_half_spread(0.75f, 1.0f));
    EXPECT_GT(below.x, 0.75f) << "below 1 the spread turns round, unclamped";
}

TEST(LocalCorrection, SchlickAtNormalAndGrazingIncidence) {
    EXPECT_NEAR(schlick_fresnel(1.0, 1.5), 0.04, 1e-12);
    EXPECT_NEAR(schlick_fresnel(0.0, 1.5), 1.0, 1e-12);
    EXPECT_NEAR(schlick_fresnel(1.0, 1.0), 0.0, 1e-12);
}

}  // namespace
}  // namespace lc::detail
