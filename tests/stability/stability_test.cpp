// The numerical-stability guarantee, enforced over the extreme matrix: the
// robust formulation is finite everywhere in fp32 and fp16 and within the
// stated error; the seed's naive formulation is shown to break where it does.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <map>

#include "stability/formulations.h"

namespace lc_stability {
namespace {

using lc::detail::Half;

struct Tally {
    size_t cases = 0, non_finite = 0;
    double worst = 0;  // texels, over finite results
    std::string worst_group;
    void add(const Case& c, glm::dvec3 result, double inside_margin) {
        ++cases;
        const double e = angle_in_texels(result, exact_direction(c, inside_margin));
        if (!std::isfinite(e)) {
            ++non_finite;
            return;
        }
        if (e > worst) {
            worst = e;
            worst_group = c.group + " (aspect " + std::to_string(int(c.aspect)) + ", offset " +
                          std::to_string(int(c.offset)) + ")";
        }
    }
};

const std::vector<Case>& matrix() {
    static const std::vector<Case> cases = extreme_matrix();
    return cases;
}

// Errors of formulation<T> over the cases `in` selects, against the exact
// answer of the policy at T's precision.
template <typename T>
Tally tally(glm::dvec3 (*formulation)(const Case&), const std::function<bool(const Case&)>& in) {
    Tally t;
    for (const Case& c : matrix())
        if (in(c)) t.add(c, formulation(c), inside_margin<T>());
    return t;
}

bool everywhere(const Case&) { return true; }

void print(const char* name, const Tally& t) {
    std::printf("[ measured ] %-34s %6zu cases, %5zu non-finite, worst %.3g texels at %s\n", name, t.cases,
                t.non_finite, t.worst, t.worst_group.c_str());
}

TEST(Stability, MatrixCoversTheExtremes) { EXPECT_GT(matrix().size(), 10000u); }

TEST(Stability, RobustFp32IsFiniteAndWithinHalfATexelEverywhere) {
    const Tally t = tally<float>(robust_direction<float>, everywhere);
    print("robust fp32", t);
    EXPECT_EQ(t.non_finite, 0u);
    EXPECT_LE(t.worst, 0.5) << t.worst_group;
}

TEST(Stability, RobustFp16IsFiniteAndWithinOneTexelEverywhere) {
    const Tally t = tally<Half>(robust_direction<Half>, everywhere);
    print("robust fp16", t);
    EXPECT_EQ(t.non_finite, 0u);
    EXPECT_LE(t.worst, 1.0) << t.worst_group;
}

// The soft-shadow lookup over the whole matrix, for a light just outside
// the box's reach and one far away: finite everywhere, on the exact exit of
// the ray from the clamped-in point to the light, and the travelled
// distance (what the softness multiplies) right to `distance_tolerance`.
template <typename T>
void expect_shadow_lookup_sound(const char* name, double light_distance, double texels, double distance_tolerance) {
    size_t non_finite = 0, off_exit = 0, off_distance = 0;
    double worst = 0.0, worst_distance = 0.0;
    for (const Case& c : matrix()) {
        double distance = 0.0;
        const glm::dvec3 direction = robust_shadow_direction<T>(c, light_distance, &distance);
        // The exact exit of the ray from the clamped-in point to the light.
        const lc::detail::ProbeSpace space = probe_box<T>(c);
        const glm::dvec3 p = exact_shaded_point(c, inside_margin<T>());
        const glm::dvec3 exact = exact_exit(space, p, space.to_probe(shadow_light<T>(c, light_distance)) - p);
        const double e = angle_in_texels(direction, exact);
        if (!std::isfinite(e) || !std::isfinite(distance)) {
            ++non_finite;
            continue;
        }
        worst = std::max(worst, e);
        off_exit += e > texels;
        // Travelled from the point the vertex stage clamps in to the exit, in
        // largest half-extents (probe units).
        const double exact_distance = glm::length(exact - p);
        const double error = std::abs(distance - exact_distance);
        worst_distance = std::max(worst_distance, error);
        off_distance += error > distance_tolerance;
    }
    std::printf(
        "[ measured ] %-34s light %g half-extents away: %zu non-finite, worst %.3g texels, "
        "distance within %.2g half-extents\n",
        name, light_distance, non_finite, worst, worst_distance);
    EXPECT_EQ(non_finite, 0u);
    EXPECT_EQ(off_exit, 0u) << "worst " << worst << " texels";
    EXPECT_EQ(off_distance, 0u) << "worst " << worst_distance;
}

TEST(Stability, ShadowLookupFp32IsFiniteAndOnTheExitEverywhere) {
    // 2e-3 half-extents: at LC_DEFAULT_SOFTNESS a LOD error of 0.003.
    expect_shadow_lookup_sound<float>("robust shadow lookup fp32", 4.0, 0.5, 2e-3);
    expect_shadow_lookup_sound<float>("robust shadow lookup fp32", 1e4, 0.5, 2e-3);
}

// In fp16 the light's probe-space position must stay below 65504 on every
// axis. Probe space has one scale for every axis, so a thin box no longer
// stretches its short axis: a light 64 half-extents away is safe at every
// aspect (the per-axis space of 0.3.0 overflowed from aspect 1e3).
// 2e-2 half-extents: a LOD error of 0.03 at the default.
TEST(Stability, ShadowLookupFp16IsFiniteAndOnTheExitEverywhere) {
    expect_shadow_lookup_sound<Half>("robust shadow lookup fp16", 4.0, 1.0, 2e-2);
    expect_shadow_lookup_sound<Half>("robust shadow lookup fp16", 64.0, 1.0, 2e-2);
}

bool in_group(const Case& c, const char* words) { return c.group.find(words) != std::string::npos; }

// The seed's formulation, where the matrix says it breaks; the tests fail
// if it ever stops breaking there, so the comparison cannot pass silently.
TEST(Stability, NaiveFp32BreaksOnFacesWithZeroComponentsAndOutside) {
    print("naive fp32", tally<float>(naive_direction<float>, everywhere));
    // On a face with a zero component: (face - p) / 0 = 0 / 0 = NaN.
    const Tally on_face = tally<float>(naive_direction<float>,
                                       [](const Case& c) { return in_group(c, "on a face / axial, signed zeros"); });
    EXPECT_GT(on_face.non_finite, on_face.cases / 10) << "of " << on_face.cases;
    // Outside the box the slabs behind the point win: a mirrored, wrong lookup.
    const Tally outside =
        tally<float>(naive_direction<float>, [](const Case& c) { return in_group(c, "far outside"); });
    EXPECT_GT(outside.worst, 100.0);
    // The robust formulation on the same cases, for contrast.
    EXPECT_EQ(tally<float>(robust_direction<float>, [](const Case& c) { return in_group(c, "on a face"); }).non_finite,
              0u);
}

TEST(Stability, NaiveFp16BreaksFarFromTheOrigin) {
    print("naive fp16", tally<Half>(naive_direction<Half>, everywhere));
    // World coordinates of 1e5 are beyond fp16's 65504: every lookup is lost.
    const Tally far = tally<Half>(naive_direction<Half>, [](const Case& c) { return c.offset == 1e5; });
    EXPECT_EQ(far.non_finite, far.cases);
    // At 1e3 fp16 still holds the coordinates, but not their differences.
    const Tally mid =
        tally<Half>(naive_direction<Half>, [](const Case& c) { return c.offset == 1e3 && in_group(c, "random"); });
    EXPECT_GT(mid.worst, 10.0);
    const Tally robust_far = tally<Half>(robust_direction<Half>, [](const Case& c) { return c.offset == 1e5; });
    EXPECT_EQ(robust_far.non_finite, 0u);
    EXPECT_LE(robust_far.worst, 1.0);
}

}  // namespace
}  // namespace lc_stability
