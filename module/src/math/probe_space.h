// The probe-space setup of a box probe, done once on the CPU in double (see
// local_correction.h for what probe space is). lc_draw sets its uniforms
// from it, and the stability tests build every case of the extreme matrix
// with it, so the matrix tests the setup the draw runs.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "math/local_correction.h"

namespace lc::detail {

struct ProbeSpace {
    glm::dmat4 world_to_probe{1.0};
    glm::dvec3 capture{0.0}, half_extent{1.0};
    double largest_half_extent = 1.0;  // world units per probe unit along the longest axis
    // The box and its clamp bounds (the box shrunk by the inside margin), in probe space.
    glm::dvec3 box_min{0.0}, box_max{0.0}, clamp_min{0.0}, clamp_max{0.0};

    glm::dvec3 to_probe(glm::dvec3 world) const { return (world - capture) / largest_half_extent; }
};

// Capture point at the origin, every axis divided by the box's largest
// half-extent (one scale for all three, so directions need none). Built in double, so large world coordinates cancel before anything
// is rounded. `inside_margin` is the fragment precision's (kInsideMargin or
// kInsideMarginMediump).
inline ProbeSpace box_probe_space(glm::dvec3 capture, glm::dvec3 box_min, glm::dvec3 box_max,
                                  double inside_margin = kInsideMargin) {
    ProbeSpace s;
    s.capture = capture;
    s.half_extent = 0.5 * (box_max - box_min);
    s.largest_half_extent = glm::max(s.half_extent.x, glm::max(s.half_extent.y, s.half_extent.z));
    s.world_to_probe = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0 / s.largest_half_extent)) *
                       glm::translate(glm::dmat4(1.0), -capture);
    s.box_min = s.to_probe(box_min);
    s.box_max = s.to_probe(box_max);
    box_clamp_bounds(s.box_min, s.box_max, inside_margin, &s.clamp_min, &s.clamp_max);
    return s;
}

}  // namespace lc::detail
