// Blending several probes (LC_BLENDING_INFLUENCES) without GL: which probes a
// draw's bounds find, in which order, when a draw reads one probe alone, and
// the per-pixel weights (math/blend_weights.h, the shader's mirror).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "render/draw.h"
#include "render/probe_blending.h"
#include "resources/cubemap.h"

namespace lc::detail {
namespace {

// A box influence [lo, hi] with every face's blend distance `blend`.
Probe box_probe(glm::dvec3 lo, glm::dvec3 hi, double blend, int priority = 0, bool interior = false) {
    Probe p;
    p.proxy = LC_PROXY_BOX;
    p.position = 0.5 * (lo + hi);
    p.box_min = lo;
    p.box_max = hi;
    p.influence.shape = LC_INFLUENCE_BOX;
    p.influence.box_min = lo;
    p.influence.box_max = hi;
    for (double& b : p.influence.blend_distance) b = blend;
    p.influence.priority = priority;
    p.influence.interior = interior;
    return p;
}

WorldSphere ball(glm::dvec3 centre, double radius) { return WorldSphere{centre, radius}; }

// The weights of `probes` (in the order given) at world point x.
double weights_at(const std::vector<const Probe*>& probes, glm::dvec3 x, double* weights) {
    const BlendSpace space = blend_space(probes.data(), int(probes.size()));
    std::vector<InfluenceFrame> frames;
    for (const Probe* p : probes) frames.push_back(influence_frame(p->influence, space));
    return blend_weights(frames.data(), int(frames.size()), space.to_blend(x), weights);
}

TEST(ProbeBlending, TheBoundsFindTheInfluencesTheyTouchByPriorityThenSize) {
    const Probe big = box_probe({-10, -10, -10}, {10, 10, 10}, 1.0);
    const Probe small = box_probe({0, 0, 0}, {2, 2, 2}, 0.5);
    const Probe urgent = box_probe({-5, -5, -5}, {5, 5, 5}, 0.5, 1);
    const Probe far_away = box_probe({100, 100, 100}, {101, 101, 101}, 0.1);
    const WorldSphere bounds = ball({1, 1, 1}, 0.5);
    const BlendSelection s = select_blend_probes({&big, &small, &far_away, &urgent}, &bounds);
    ASSERT_EQ(s.count, 3) << "the far probe's influence is not touched";
    EXPECT_EQ(s.probes[0], &urgent) << "higher priority first";
    EXPECT_EQ(s.probes[1], &small) << "then the smaller volume";
    EXPECT_EQ(s.probes[2], &big);
    EXPECT_FALSE(s.single);
    EXPECT_EQ(s.dropped, 0);
}

TEST(ProbeBlending, ADrawWhereOneProbeHasFullWeightReadsItAlone) {
    const Probe room = box_probe({0, 0, 0}, {4, 3, 4}, 0.5);
    WorldSphere inside = ball({2, 1.5, 2}, 0.5);
    BlendSelection s = select_blend_probes({&room}, &inside);
    EXPECT_TRUE(s.single) << "inside the full-weight core: no blending code";
    // Reaching into the blend band: the weight falls toward the fallback there.
    WorldSphere edge = ball({0.6, 1.5, 2}, 0.5);  // x in [0.1, 1.1]: into the band, not out of the box
    s = select_blend_probes({&room}, &edge);
    ASSERT_EQ(s.count, 1);
    EXPECT_FALSE(s.single) << "an exterior probe's band hands over to the fallback";
    // An interior probe keeps full weight up to its boundary.
    const Probe closed = box_probe({0, 0, 0}, {4, 3, 4}, 0.5, 0, true);
    s = select_blend_probes({&closed}, &edge);
    EXPECT_TRUE(s.single) << "interior: its leftover goes back to it";
    // Nothing touched: the fallback alone.
    WorldSphere outside = ball({20, 0, 0}, 1.0);
    s = select_blend_probes({&room}, &outside);
    EXPECT_EQ(s.count, 0);
    EXPECT_FALSE(s.single);
}

// A floor lying on a room's floor: its bounding sphere pokes through the
// floor, its box's corners do not, so the corners find that the room's
// influence covers it (hard floor face, or interior).
TEST(ProbeBlending, AFloorsBoxCornersShowItIsInsideWhereItsSphereCannot) {
    Probe room = box_probe({0, 0, 0}, {4, 3, 4}, 0.5);
    room.influence.blend_distance[2] = 0.0;  // the floor face: hard
    const WorldSphere sphere = ball({2, 0.01, 2}, std::sqrt(2.0));
    const glm::dvec3 floor[8] = {{1, 0.01, 1}, {3, 0.01, 1}, {1, 0.01, 3}, {3, 0.01, 3},
                                 {1, 0.01, 1}, {3, 0.01, 1}, {1, 0.01, 3}, {3, 0.01, 3}};
    EXPECT_FALSE(select_blend_probes({&room}, &sphere).single) << "the sphere alone cannot tell";
    EXPECT_TRUE(select_blend_probes({&room}, &sphere, floor).single);
    glm::dvec3 into_band[8];
    std::copy_n(floor, 8, into_band);
    into_band[1].x = into_band[3].x = 3.7;  // 0.3 from the +x face: on its ramp
    EXPECT_FALSE(select_blend_probes({&room}, &sphere, into_band).single);
    room.influence.interior = true;  // interior: the whole volume is full weight
    EXPECT_TRUE(select_blend_probes({&room}, &sphere, into_band).single);
    into_band[3].x = 4.2;
    EXPECT_FALSE(select_blend_probes({&room}, &sphere, into_band).single) << "a corner outside the room";
}

TEST(ProbeBlending, PastFourProbesTheLowestPrioritiesAreDropped) {
    std::vector<Probe> probes;
    for (int k = 0; k < 6; ++k) probes.push_back(box_probe({-1, -1, -1}, {1, 1, 1}, 0.1, k));
    std::vector<const Probe*> candidates;
    for (const Probe& p : probes) candidates.push_back(&p);
    const WorldSphere bounds = ball({0, 0, 0}, 0.1);
    const BlendSelection s = select_blend_probes(candidates, &bounds);
    ASSERT_EQ(s.count, LC_MAX_BLENDED_PROBES);
    ASSERT_EQ(s.dropped, 2);
    EXPECT_EQ(s.probes[0], &probes[5]);
    EXPECT_FALSE(s.holds(&probes[1])) << "the lowest priorities are the ones left out";
    EXPECT_FALSE(s.holds(&probes[0]));
    // Offered in any order, the same four in the same blend order.
    for (const std::vector<int>& order : {std::vector<int>{5, 4, 3, 2, 1, 0}, std::vector<int>{1, 4, 0, 5, 2, 3}}) {
        std::vector<const Probe*> shuffled;
        for (int k : order) shuffled.push_back(&probes[size_t(k)]);
        const BlendSelection t = select_blend_probes(shuffled, &bounds);
        ASSERT_EQ(t.count, LC_MAX_BLENDED_PROBES);
        EXPECT_EQ(t.dropped, 2);
        for (int k = 0; k < LC_MAX_BLENDED_PROBES; ++k) EXPECT_EQ(t.probes[k], &probes[size_t(5 - k)]);
    }
}

TEST(ProbeBlending, HostGeometryWithoutBoundsBlendsItsListAsGiven) {
    const Probe a = box_probe({0, 0, 0}, {1, 1, 1}, 0.1);
    const Probe b = box_probe({5, 5, 5}, {6, 6, 6}, 0.1);
    const BlendSelection s = select_blend_probes({&a, &b}, nullptr);
    EXPECT_EQ(s.count, 2) << "no bounds: every listed probe";
    EXPECT_FALSE(s.single) << "no bounds: never known to have full weight";
}

TEST(ProbeBlending, WeightsRiseSmoothlyAcrossTheBlendDistanceAndAddUpToOne) {
    const Probe room = box_probe({0, 0, 0}, {4, 4, 4}, 1.0);
    double w[4];
    // Inside the core: the probe alone.
    EXPECT_DOUBLE_EQ(weights_at({&room}, {2, 2, 2}, w), 0.0);
    EXPECT_DOUBLE_EQ(w[0], 1.0);
    // Half-way across the -x face's band: smoothstep(0.5) = 0.5, the rest the fallback's.
    const double fallback = weights_at({&room}, {0.5, 2, 2}, w);
    EXPECT_NEAR(w[0], 0.5, 1e-12);
    EXPECT_NEAR(w[0] + fallback, 1.0, 1e-12);
    // Outside: the fallback alone.
    EXPECT_DOUBLE_EQ(weights_at({&room}, {-0.1, 2, 2}, w), 1.0);
    EXPECT_DOUBLE_EQ(w[0], 0.0);
    // Continuous: no step of more than the ramp's slope allows along a line through the band.
    double previous = -1.0, largest_step = 0.0;
    for (int i = 0; i <= 1000; ++i) {
        weights_at({&room}, {-0.5 + 2.0 * i / 1000.0, 2, 2}, w);
        if (previous >= 0.0) largest_step = std::max(largest_step, std::abs(w[0] - previous));
        previous = w[0];
    }
    EXPECT_LT(largest_step, 0.004) << "smoothstep's slope is at most 1.5 per blend distance (0.002 a step here)";
}

TEST(ProbeBlending, AHigherPriorityProbeTakesItsWeightFirstAndAnInteriorOneLetsNoSkyIn) {
    // Two overlapping wings; the doorway probe first, the hall after it.
    const Probe door = box_probe({2, 0, 0}, {4, 3, 3}, 1.0, 1);
    const Probe hall = box_probe({0, 0, 0}, {10, 3, 3}, 0.5);
    double w[4];
    double fallback = weights_at({&door, &hall}, {3, 1.5, 1.5}, w);
    EXPECT_DOUBLE_EQ(w[0], 1.0) << "the door's core";
    EXPECT_DOUBLE_EQ(w[1], 0.0) << "nothing left for the hall";
    EXPECT_DOUBLE_EQ(fallback, 0.0);
    fallback = weights_at({&door, &hall}, {2.5, 1.5, 1.5}, w);  // the door's band
    EXPECT_NEAR(w[0], 0.5, 1e-12);
    EXPECT_NEAR(w[1], 0.5, 1e-12) << "the hall takes what the door leaves";
    EXPECT_NEAR(fallback, 0.0, 1e-12);

    // At the hall's own edge the sky comes in, unless the hall is interior.
    fallback = weights_at({&hall}, {0.1, 1.5, 1.5}, w);
    EXPECT_GT(fallback, 0.5);
    const Probe closed = box_probe({0, 0, 0}, {10, 3, 3}, 0.5, 0, true);
    fallback = weights_at({&closed}, {0.1, 1.5, 1.5}, w);
    EXPECT_NEAR(fallback, 0.0, 1e-12) << "interior: no sky";
    EXPECT_NEAR(w[0], 1.0, 1e-12);
    fallback = weights_at({&closed}, {0.0, 1.5, 1.5}, w);
    EXPECT_NEAR(fallback, 0.0, 1e-12) << "interior: no sky on its very face either (where a floor meets a wall)";
    EXPECT_NEAR(w[0], 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(weights_at({&closed}, {-1e-3, 1.5, 1.5}, w), 1.0) << "outside it: the fallback";
    // Interior and exterior overlapping: the interior's share of the leftover goes back to the probes.
    const Probe exterior = box_probe({0, 0, 0}, {10, 3, 3}, 0.5);
    const Probe inner = box_probe({0, 0, 0}, {0.5, 3, 3}, 0.25, 1, true);
    fallback = weights_at({&inner, &exterior}, {0.1, 1.5, 1.5}, w);
    EXPECT_NEAR(w[0] + w[1] + fallback, 1.0, 1e-12);
    EXPECT_GT(fallback, 0.0) << "the exterior probe's share still goes to the sky";
    const Probe inner_open = box_probe({0, 0, 0}, {0.5, 3, 3}, 0.25, 1, false);
    const double open_fallback = weights_at({&inner_open, &exterior}, {0.1, 1.5, 1.5}, w);
    EXPECT_LT(fallback, 0.5 * open_fallback) << "the interior's share does not";
}

TEST(ProbeBlending, ASphereInfluenceFallsOffInsideItsSurface) {
    Probe p = box_probe({-2, -2, -2}, {2, 2, 2}, 0.0);
    p.influence.shape = LC_INFLUENCE_SPHERE;
    p.influence.sphere_center = {0, 0, 0};
    p.influence.sphere_radius = 2.0;
    p.influence.blend_distance[0] = 1.0;
    double w[4];
    weights_at({&p}, {0, 0.5, 0}, w);
    EXPECT_DOUBLE_EQ(w[0], 1.0);
    weights_at({&p}, {0, 1.5, 0}, w);
    EXPECT_NEAR(w[0], 0.5, 1e-12);
    weights_at({&p}, {0, 2.5, 0}, w);
    EXPECT_DOUBLE_EQ(w[0], 0.0);
    const WorldSphere inside = ball({0, 0, 0}, 0.9), reaching = ball({0, 0, 0}, 1.5);
    EXPECT_TRUE(influence_covers(p.influence, inside));
    EXPECT_FALSE(influence_covers(p.influence, reaching));
    EXPECT_TRUE(influence_touches(p.influence, reaching));
}

TEST(ProbeBlending, AHardEdgeIsFullUpToAndOnItsFaceAndSteep) {
    const Probe room = box_probe({0, 0, 0}, {4, 4, 4}, 0.0);
    double w[4];
    weights_at({&room}, {1e-3, 2, 2}, w);
    EXPECT_DOUBLE_EQ(w[0], 1.0) << "a millimetre inside a 4 m room is past a hard edge's ramp";
    weights_at({&room}, {2, 0.0, 2}, w);
    EXPECT_DOUBLE_EQ(w[0], 1.0) << "a floor on the box's bottom face is inside";
    weights_at({&room}, {2, -1e-3, 2}, w);
    EXPECT_DOUBLE_EQ(w[0], 0.0) << "a millimetre below it is not";
    // A blended face, by contrast, starts its ramp at 0 on the face.
    const Probe soft = box_probe({0, 0, 0}, {4, 4, 4}, 1.0);
    weights_at({&soft}, {2, 0.0, 2}, w);
    EXPECT_DOUBLE_EQ(w[0], 0.0);
}

// An oriented influence box is the axis-aligned one seen in its own frame:
// its weight at a point is the unturned box's weight at that point turned
// back about the capture point, and its bounds tests are the same.
TEST(ProbeBlending, AnOrientedInfluenceIsItsBoxTurnedAboutTheCapturePoint) {
    const glm::dvec3 lo{10, 0, -3}, hi{16, 3, 1}, capture{12, 1.5, -1};
    const double blend[6] = {0.5, 1.0, 0.0, 0.3, 0.8, 0.2};  // every face its own
    auto unturned = [&] {
        Probe p = box_probe(lo, hi, 0.0);
        p.position = capture;
        std::copy_n(blend, 6, p.influence.blend_distance);
        return p;
    };
    const Probe straight = unturned();
    Probe turned = unturned();
    turned.influence.shape = LC_INFLUENCE_OBB;
    turned.influence.orientation = glm::angleAxis(glm::radians(37.0), glm::normalize(glm::dvec3(0.2, 1.0, -0.1)));
    turned.influence.pivot = capture;
    const glm::dmat3 turn = glm::mat3_cast(turned.influence.orientation);
    auto turned_point = [&](glm::dvec3 p) { return capture + turn * (p - capture); };
    double largest = 0.0;
    int ramps = 0;
    for (int i = 0; i < 2000; ++i) {
        // Points on a lattice through and around the box, before the turn.
        const glm::dvec3 p =
            lo - 1.0 + glm::dvec3(i % 10, (i / 10) % 10, i / 100) * (hi - lo + 2.0) / glm::dvec3(9.0, 9.0, 19.0);
        double w_straight[4], w_turned[4];
        weights_at({&straight}, p, w_straight);
        weights_at({&turned}, turned_point(p), w_turned);
        largest = std::max(largest, std::abs(w_straight[0] - w_turned[0]));
        ramps += w_straight[0] > 0.0 && w_straight[0] < 1.0;
        for (double r : {0.1, 0.7}) {
            EXPECT_EQ(influence_touches(straight.influence, ball(p, r)),
                      influence_touches(turned.influence, ball(turned_point(p), r)));
            EXPECT_EQ(influence_covers(straight.influence, ball(p, r)),
                      influence_covers(turned.influence, ball(turned_point(p), r)));
        }
    }
    EXPECT_LT(largest, 1e-9);
    EXPECT_GT(ramps, 100) << "the lattice should cross the ramps";
    // Control: the same point not turned back is another weight.
    double w_straight[4], w_turned[4];
    weights_at({&straight}, {lo.x + 0.25, 1.5, -1}, w_straight);
    weights_at({&turned}, {lo.x + 0.25, 1.5, -1}, w_turned);
    EXPECT_GT(std::abs(w_straight[0] - w_turned[0]), 0.1);
}

// The variant: a blending draw's bits name how many probes it reads, and a
// draw that reads one probe alone has none of them.
TEST(ProbeBlending, OnlyABlendingDrawCompilesBlendingCode) {
    Probe a = box_probe({0, 0, 0}, {1, 1, 1}, 0.1), b = box_probe({1, 0, 0}, {2, 1, 1}, 0.1);
    Cubemap cubemap;
    ResolvedDraw d;
    d.desc.material.reflectivity = 1.0f;
    d.desc.material.blending = LC_BLENDING_INFLUENCES;
    d.probe = &a;  // one probe alone: what resolve does when it has full weight
    d.cubemap = &cubemap;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantLocalBox));
    d.probe = nullptr;
    d.cubemap = nullptr;
    d.blend_count = 1;
    d.blend_probes[0] = &a;
    d.blend_cubemaps[0] = &cubemap;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantBlend)) << "one probe and the fallback";
    d.blend_count = 2;
    d.blend_probes[1] = &b;
    d.blend_cubemaps[1] = &cubemap;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantBlend | kVariantBlendTwo));
    d.desc.material.roughness = 0.2f;
    d.desc.material.correction = LC_CORRECTION_PER_VERTEX;
    EXPECT_EQ(variant_key(d), VariantKey(kVariantEnvironment | kVariantRoughness | kVariantBlend | kVariantBlendTwo))
        << "blending corrects per fragment";
    EXPECT_TRUE(is_valid_variant(variant_key(d)));
    EXPECT_FALSE(is_valid_variant(kVariantEnvironment | kVariantBlend | kVariantLocalBox));
    EXPECT_FALSE(is_valid_variant(kVariantEnvironment | kVariantBlendTwo)) << "a count needs the blend bit";
    EXPECT_FALSE(is_valid_variant(kVariantEnvironment | kVariantBlend | kVariantBlendTwo | kVariantBlendFour));
    // Only a probe that is not an axis-aligned box, or a turned influence, brings the shapes' code.
    const VariantKey boxes = variant_key(d);
    b.proxy = LC_PROXY_SPHERE;
    EXPECT_EQ(variant_key(d), boxes | kVariantBlendShapes);
    b.proxy = LC_PROXY_OBB;
    EXPECT_EQ(variant_key(d), boxes | kVariantBlendShapes);
    b.proxy = LC_PROXY_BOX;
    b.influence.shape = LC_INFLUENCE_SPHERE;
    EXPECT_EQ(variant_key(d), boxes) << "a sphere influence needs no turn";
    a.influence.shape = LC_INFLUENCE_OBB;
    EXPECT_EQ(variant_key(d), boxes | kVariantBlendShapes);
    EXPECT_FALSE(is_valid_variant(kVariantEnvironment | kVariantBlendShapes)) << "shapes need the blend bit";
}

}  // namespace
}  // namespace lc::detail
