// The stability guarantee for the sphere (LC_PROXY_SPHERE) over its part of
// the extreme matrix (sphere_matrix): the module's lean exit is finite in
// fp32 and fp16 and within the box's bounds (0.5 / 1 texel) for every kind
// of shaded point, size and offset; the textbook quadratic in world units
// is compiled in and shown failing where it does. (The one-form root
// t = (-b + sqrt D) / A in probe space, tried over this matrix, measured the
// same as the lean exit, fp16 worst 0.521 texel: its cancellation is an
// absolute error far below a texel here. The lean exit is preferred for
// what it leaves out, the division per fragment.)
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "stability/formulations.h"

namespace lc_stability {
namespace {

using lc::detail::Half;

const std::vector<Case>& matrix() {
    static const std::vector<Case> cases = sphere_matrix();
    return cases;
}

struct SphereTally : MatrixTally {
    std::string worst_group;
};

// Errors of formulation<T> over the cases `in` selects, against the exact
// answer at T's margin; `name` labels the printed line.
template <typename T>
SphereTally tally(glm::dvec3 (*formulation)(const Case&), const std::function<bool(const Case&)>& in,
                  const std::string& name) {
    SphereTally t;
    static_cast<MatrixTally&>(t) = tally_matrix<T>(matrix(), formulation, exact_sphere_direction, in);
    if (const Case* c = t.worst_case) {
        char where[64];
        std::snprintf(where, sizeof where, " (radius %g, offset %g)", c->sphere_radius, c->offset);
        t.worst_group = c->group + where;
    }
    std::printf("[ measured ] %-4s %-28s %6zu cases, %5zu non-finite, %5zu over a texel, worst %.3g texels at %s\n",
                is_mediump<T> ? "fp16" : "fp32", name.c_str(), t.cases, t.non_finite, t.over_a_texel, t.worst,
                t.worst_group.c_str());
    return t;
}

const char* const kPointKinds[] = {"from the centre", "on the surface", "near the surface", "from outside",
                                   "capture point"};

std::function<bool(const Case&)> of_kind(const std::string& kind) {
    return [kind](const Case& c) { return c.point_kind == kind; };
}
bool tangent(const Case& c) { return c.group.find("/ tangent") != std::string::npos; }
bool off_centre(const Case& c) { return c.group.find("capture at the centre") == std::string::npos; }

TEST(SphereStability, MatrixCoversTheExtremes) {
    EXPECT_GT(matrix().size(), 50000u);
    for (const char* kind : kPointKinds) {
        size_t n = 0;
        for (const Case& c : matrix()) n += c.point_kind == kind;
        EXPECT_GT(n, 1000u) << kind;
    }
    size_t tangents = 0, radii_extremes = 0;
    for (const Case& c : matrix()) {
        tangents += tangent(c);
        radii_extremes += (c.sphere_radius == 1e-3 || c.sphere_radius == 1e4) && c.offset == 1e5;
    }
    EXPECT_GT(tangents, 1000u);
    EXPECT_GT(radii_extremes, 1000u);
}

// The exact answer is the exit: on the unit sphere of probe space, along
// the ray from the clamped point.
TEST(SphereStability, ExactAnswerLiesOnTheSphereAlongTheRay) {
    double worst_radius = 0, worst_off_ray = 0;
    for (const Case& c : matrix()) {
        const lc::detail::ProbeSpace s = sphere_space(c, lc::detail::kInsideMargin);
        const glm::dvec3 hit = exact_sphere_direction(c, lc::detail::kInsideMargin);
        const glm::dvec3 p = lc::detail::clamp_into_sphere(s.to_probe(c.point), s.sphere_center, s.sphere_clamp_radius);
        worst_radius = std::max(worst_radius, std::abs(glm::length(hit - s.sphere_center) - 1.0));
        const glm::dvec3 along = hit - p;
        worst_off_ray = std::max(worst_off_ray, glm::length(glm::cross(along, glm::normalize(c.direction))));
        ASSERT_GE(glm::dot(along, c.direction), 0.0) << c.group;
    }
    EXPECT_LE(worst_radius, 1e-12);
    EXPECT_LE(worst_off_ray, 1e-12);
}

TEST(SphereStability, RobustFp32IsFiniteAndWithinHalfATexelForEveryKindOfPoint) {
    for (const char* kind : kPointKinds) {
        const SphereTally t = tally<float>(robust_sphere_direction<float>, of_kind(kind), kind);
        EXPECT_EQ(t.non_finite, 0u) << kind;
        EXPECT_LE(t.worst, 0.5) << kind << ": " << t.worst_group;
    }
    for (const auto& [name, in] : {std::pair<std::string, std::function<bool(const Case&)>>{"tangent rays", tangent},
                                   {"capture off the centre", off_centre}}) {
        const SphereTally t = tally<float>(robust_sphere_direction<float>, in, name);
        EXPECT_EQ(t.non_finite, 0u) << name;
        EXPECT_LE(t.worst, 0.5) << name << ": " << t.worst_group;
    }
}

TEST(SphereStability, RobustFp16IsFiniteAndWithinOneTexelForEveryKindOfPoint) {
    for (const char* kind : kPointKinds) {
        const SphereTally t = tally<Half>(robust_sphere_direction<Half>, of_kind(kind), kind);
        EXPECT_EQ(t.non_finite, 0u) << kind;
        EXPECT_LE(t.worst, 1.0) << kind << ": " << t.worst_group;
    }
    const SphereTally t = tally<Half>(robust_sphere_direction<Half>, tangent, "tangent rays");
    EXPECT_EQ(t.non_finite, 0u);
    EXPECT_LE(t.worst, 1.0) << t.worst_group;
}

// A point a hair past the unit sphere (as mediump rounding could leave one
// if the margin were smaller) with a tangent ray: e < 0 and b = 0, so
// without the max on e the root is of a negative number. The lookup stays
// finite, the exit taken at the point itself.
TEST(SphereStability, PointRoundedPastTheSurfaceStaysFinite) {
    using V = lc::detail::Vec3<Half>;
    const V center(Half(0.25f), Half(0.0f), Half(0.0f));
    const V p(Half(0.25f), Half(1.0f + 1.0f / 512.0f), Half(0.0f));  // 1 + 2^-9 from the centre, exact in fp16
    const V tangent(Half(1.0f), Half(0.0f), Half(0.0f));
    const glm::dvec3 lookup = from(lc::detail::sphere_lookup_direction(p, tangent, center));
    EXPECT_TRUE(std::isfinite(lookup.x) && std::isfinite(lookup.y) && std::isfinite(lookup.z));
    EXPECT_LE(angle_in_texels(lookup, from(p)), 1e-6) << "the exit at the point itself";
}

// The textbook quadratic in world units: right for a 1 m sphere at the
// origin, wrong far from it, where the world coordinates' rounding is
// larger than the sphere's detail, and non-finite for points outside (no
// clamp: a negative discriminant). The test fails if it ever stops failing.
TEST(SphereStability, NaiveWorldSpaceQuadraticFailsFarFromTheOrigin) {
    const SphereTally near_origin = tally<float>(
        naive_sphere_direction<float>,
        [](const Case& c) { return c.offset == 0.0 && c.sphere_radius == 1.0 && c.point_kind == "from the centre"; },
        "naive, 1 m at 0, centre");
    EXPECT_EQ(near_origin.non_finite, 0u);
    EXPECT_LE(near_origin.worst, 0.5);
    const SphereTally far = tally<float>(
        naive_sphere_direction<float>,
        [](const Case& c) { return c.offset == 1e5 && c.sphere_radius <= 1.0 && c.point_kind != "from outside"; },
        "naive, <= 1 m at 1e5");
    EXPECT_GT(far.worst + double(far.non_finite), 100.0);
    EXPECT_GT(far.over_a_texel + far.non_finite, far.cases / 2) << "most lookups, not a corner case";
    const SphereTally outside = tally<float>(naive_sphere_direction<float>, of_kind("from outside"), "naive, outside");
    EXPECT_GT(outside.non_finite, outside.cases / 10);
}

}  // namespace
}  // namespace lc_stability
