// The per-pixel weights of blended probes (LC_BLENDING_INFLUENCES): the C++
// mirror of shaders_gles/lc_blend.glsl (lc_influence_weight, and
// lc_blend_take and lc_blend_finish, the loop body and the tail of
// blend_weights below, on the slots they are given), line for line, in
// double. The draw
// fills InfluenceFrame from each probe's lc_influence (render/probe_blending.cpp)
// and uploads the same values; the tests check the shader against this.
//
// Everything is in the draw's blend space (world minus an origin, divided by
// a scale, both chosen per draw so values stay of order 1), and each
// influence in its own frame: its centre at the origin, along its own axes
// (an oriented box's), divided by its largest half-extent (a box) or its
// radius (a sphere).
#pragma once

#include <glm/glm.hpp>

namespace lc::detail {

struct InfluenceFrame {
    // influence point = rotation (blend point * scale) + offset; the rotation
    // turns world axes into an oriented box's (the identity otherwise).
    glm::dvec3 offset{0.0};
    double scale = 1.0;
    glm::dmat3 rotation{1.0};
    glm::dvec3 half_extent{1.0};  // a box: its faces at +-half_extent; a sphere: radius 1
    bool sphere = false;
    // 1 / blend distance of the -x, -y, -z faces and of the +x, +y, +z faces
    // (a sphere: .x of low), in influence units; kHardEdge where it is 0.
    glm::dvec3 inv_blend_low{0.0}, inv_blend_high{0.0};
    bool interior = false;
};

// 1 / the blend distance of a hard edge: a ramp 1e-4 of the influence wide,
// so the weight stays continuous and no division meets a zero. (Below 2^15,
// so it is exact in fp16 too.)
constexpr double kHardEdge = 1.0e4;

// Below this total weight a pixel takes the fallback alone: the interior
// share's division stays far from zero, and the jump is under 1/255 where
// no probe is interior (where one is, its boundary is the room's wall).
constexpr double kNothingTaken = 1.0e-4;

// The smooth fall-off: 0 at or outside the boundary, 1 past the blend distance.
inline double blend_fall_off(double t) {
    t = glm::clamp(t, 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// An interior probe's least weight inside its volume, faces included:
// above kNothingTaken, so a point there is never given to the fallback (no
// line of sky where a floor meets the wall), and too small to see.
constexpr double kInteriorFloor = 2.0 * kNothingTaken;

// The weight of one influence at a blend-space point, before priorities.
inline double influence_weight(const InfluenceFrame& f, glm::dvec3 x) {
    const glm::dvec3 u = f.rotation * (x * f.scale) + f.offset;
    double t;  // how far inside, in blend distances; the nearest face decides
    if (f.sphere) {
        t = (1.0 - glm::length(u)) * f.inv_blend_low.x;
    } else {
        const glm::dvec3 inside =
            glm::min((u + f.half_extent) * f.inv_blend_low, (f.half_extent - u) * f.inv_blend_high);
        t = glm::min(inside.x, glm::min(inside.y, inside.z));
    }
    const double w = blend_fall_off(t);
    return f.interior && t >= 0.0 ? glm::max(w, kInteriorFloor) : w;
}

// The final weights of `count` influences in priority order at `x`, into
// `weights`; returns the fallback's weight. They add up to 1. Probe k takes
// w_k (1 - what came before); of the weight L left over, the interior
// probes' share I / W (W the weight taken) goes back to the probes in
// proportion, the rest E / W to the fallback; nothing taken: the fallback alone.
inline double blend_weights(const InfluenceFrame* frames, int count, glm::dvec3 x, double* weights) {
    double taken = 0.0, interior = 0.0;
    for (int k = 0; k < count; ++k) {
        weights[k] = influence_weight(frames[k], x) * (1.0 - taken);
        taken += weights[k];
        if (frames[k].interior) interior += weights[k];
    }
    if (!(taken > kNothingTaken)) {
        for (int k = 0; k < count; ++k) weights[k] = 0.0;
        return 1.0;
    }
    const double left = 1.0 - taken;
    const double boost = 1.0 + left * interior / (taken * taken);
    for (int k = 0; k < count; ++k) weights[k] *= boost;
    return left * (taken - interior) / taken;
}

}  // namespace lc::detail
