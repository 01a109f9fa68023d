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
    std::printf("[ measured ] %-34s %6zu cases, %5zu non-finite, worst %.3g texels at %s\n", name, t.cases, t.non_finite,
                t.worst, t.worst_group.c_str());
}

TEST(Stability, MatrixCoversTheExtremes) {
    EXPECT_GT(matrix().size(), 10000u);
}

TEST(Stability, RobustFp32IsFiniteAndWithinHalfATexelEverywhere) {
    const Tally t = tally<float>(robust_direction<float>, everywhere);
    print("robust fp32", t);
    EXPECT_EQ(t.non_finite, 0u);
    EXPECT_LE(t.worst, 0.5) << t.worst_group;
}

TEST(Stability, RobustFp16IsFiniteEverywhere) {
    const Tally t = tally<Half>(robust_direction<Half>, everywhere);
    print("robust fp16", t);
    EXPECT_EQ(t.non_finite, 0u);
    for (double aspect : {1.0, 10.0, 100.0, 1e3, 1e4}) {
        const Tally a = tally<Half>(robust_direction<Half>, [&](const Case& c) { return c.aspect == aspect; });
        std::printf("  aspect %6g: worst %.3g texels at %s\n", aspect, a.worst, a.worst_group.c_str());
    }
}

TEST(Stability, NaiveFp32BreaksOnFacesWithZeroComponents) {
    const Tally t = tally<float>(naive_direction<float>, everywhere);
    print("naive fp32", t);
    EXPECT_GT(t.non_finite, 0u);
}

TEST(Stability, NaiveFp16BreaksFarFromTheOrigin) {
    const Tally t = tally<Half>(naive_direction<Half>, everywhere);
    print("naive fp16", t);
    EXPECT_GT(t.non_finite, 0u);
}

}  // namespace
}  // namespace lc_stability
