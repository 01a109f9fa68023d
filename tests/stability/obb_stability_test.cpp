// The stability guarantee for the oriented box (LC_PROXY_OBB) over its part
// of the extreme matrix (obb_matrix): the module's formulation is finite in
// fp32 and fp16 and within the box's bounds (0.5 / 1 texel) at every
// rotation; the classic OBB bug (the point taken into the box's frame, the
// ray not) is compiled in and shown failing wherever the box is turned.
#include <gtest/gtest.h>

#include <cstdio>

#include "stability/formulations.h"

namespace lc_stability {
namespace {

using lc::detail::Half;

const std::vector<Case>& matrix() {
    static const std::vector<Case> cases = obb_matrix();
    return cases;
}

struct ObbTally : MatrixTally {
    std::string worst_group;
};

// Errors of formulation<T> over the cases of one rotation ("" = every one),
// against the exact answer at T's precision.
template <typename T>
ObbTally tally(glm::dvec3 (*formulation)(const Case&), const std::string& rotation) {
    ObbTally t;
    static_cast<MatrixTally&>(t) = tally_matrix<T>(matrix(), formulation, exact_obb_direction, [&](const Case& c) {
        return rotation.empty() || c.rotation == rotation;
    });
    if (const Case* c = t.worst_case)
        t.worst_group = c->group + " (size " + std::to_string(c->box_max.x - c->box_min.x) + ", offset " +
                        std::to_string(int(c->offset)) + ")";
    std::printf("[ measured ] %-12s %-12s %6zu cases, %5zu non-finite, %5zu over a texel, worst %.3g texels at %s\n",
                is_mediump<T> ? "fp16" : "fp32", rotation.empty() ? "every" : rotation.c_str(), t.cases, t.non_finite,
                t.over_a_texel, t.worst, t.worst_group.c_str());
    return t;
}

const char* const kRotations[] = {"0 degrees", "90 degrees", "180 degrees", "1e-7 rad", "45 degrees", "arbitrary"};

TEST(ObbStability, MatrixCoversEveryRotation) {
    for (const char* rotation : kRotations) {
        size_t n = 0;
        for (const Case& c : matrix()) n += c.rotation == rotation;
        EXPECT_GT(n, 5000u) << rotation;
    }
}

// The exact answer itself: at 0 degrees it is the box's (the oriented box
// with no rotation is LC_PROXY_BOX), so the two matrices agree on what is right.
TEST(ObbStability, UnturnedBoxHasTheBoxesExactAnswer) {
    size_t checked = 0;
    for (const Case& c : matrix()) {
        if (c.rotation != "0 degrees") continue;
        EXPECT_LE(angle_in_texels(exact_obb_direction(c, lc::detail::kInsideMargin),
                                  exact_direction(c, lc::detail::kInsideMargin)),
                  1e-6)
            << c.group;
        ++checked;
    }
    EXPECT_GT(checked, 0u);
}

TEST(ObbStability, RobustFp32IsFiniteAndWithinHalfATexelAtEveryRotation) {
    for (const char* rotation : kRotations) {
        const ObbTally t = tally<float>(robust_obb_direction<float>, rotation);
        EXPECT_EQ(t.non_finite, 0u) << rotation;
        EXPECT_LE(t.worst, 0.5) << rotation << ": " << t.worst_group;
    }
}

TEST(ObbStability, RobustFp16IsFiniteAndWithinOneTexelAtEveryRotation) {
    for (const char* rotation : kRotations) {
        const ObbTally t = tally<Half>(robust_obb_direction<Half>, rotation);
        EXPECT_EQ(t.non_finite, 0u) << rotation;
        EXPECT_LE(t.worst, 1.0) << rotation << ": " << t.worst_group;
    }
}

// The classic bug is right where the box is not turned (or turned by a
// hair) and badly wrong where it is: the test fails if it ever stops
// failing there, so the comparison cannot pass silently.
TEST(ObbStability, ClassicBugRayLeftInWorldOrientationFailsWhenTurned) {
    EXPECT_LE(tally<float>(classic_bug_obb_direction<float>, "0 degrees").worst, 0.5);
    EXPECT_LE(tally<float>(classic_bug_obb_direction<float>, "1e-7 rad").worst, 0.5);
    for (const char* rotation : {"90 degrees", "180 degrees", "45 degrees", "arbitrary"}) {
        const ObbTally t = tally<float>(classic_bug_obb_direction<float>, rotation);
        EXPECT_GT(t.worst, 100.0) << rotation;
        EXPECT_GT(t.over_a_texel, t.cases / 2) << rotation;  // most lookups, not a corner case
    }
}

}  // namespace
}  // namespace lc_stability
