// The probe-space setup of a box, oriented-box or sphere probe, done once on the CPU
// in double (see local_correction.h for what probe space is). lc_draw sets its uniforms
// from it, and the stability tests build every case of the extreme matrix
// with it, so the matrix tests the setup the draw runs.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "math/local_correction.h"

namespace lc::detail {

struct ProbeSpace {
    glm::dmat4 world_to_probe{1.0};
    glm::dvec3 capture{0.0}, half_extent{1.0};
    double largest_half_extent = 1.0;  // world units per probe unit: the box's longest half-extent, the sphere's radius
    // The box and its clamp bounds (the box shrunk by the inside margin), in probe space.
    glm::dvec3 box_min{0.0}, box_max{0.0}, clamp_min{0.0}, clamp_max{0.0};
    // Probe-space axes in world orientation: a pure rotation, the identity
    // for every shape but the oriented box. Its transpose takes a world
    // direction into probe space.
    glm::dmat3 probe_to_world{1.0};
    // The sphere (LC_PROXY_SPHERE) in probe space, where its radius is 1:
    // its centre, and the radius the shaded point is clamped to (1 less the
    // inside margin). Zero for the other shapes.
    glm::dvec3 sphere_center{0.0};
    double sphere_clamp_radius = 0.0;

    glm::dvec3 to_probe(glm::dvec3 world) const {
        return glm::transpose(probe_to_world) * (world - capture) / largest_half_extent;
    }
    glm::dvec3 to_probe_direction(glm::dvec3 world) const { return glm::transpose(probe_to_world) * world; }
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

// The oriented box's probe space: the box [box_min, box_max] (world
// coordinates before the rotation) turned by the unit quaternion
// `orientation` about the capture point, as LC_PROXY_OBB defines it. Probe
// space is the box probe space with that rotation undone after the
// translation, so in it the oriented box is the axis-aligned box of
// box_probe_space and the lean exit applies unchanged; probe_to_world turns
// a lookup back into world orientation. `orientation` must have unit length
// (obb_orientation makes it so).
inline ProbeSpace obb_probe_space(glm::dvec3 capture, glm::dvec3 box_min, glm::dvec3 box_max, glm::dquat orientation,
                                  double inside_margin = kInsideMargin) {
    ProbeSpace s = box_probe_space(capture, box_min, box_max, inside_margin);
    s.probe_to_world = glm::mat3_cast(orientation);
    s.world_to_probe = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0 / s.largest_half_extent)) *
                       glm::dmat4(glm::transpose(s.probe_to_world)) * glm::translate(glm::dmat4(1.0), -capture);
    return s;
}

// The sphere's probe space: the capture point at the origin, divided by the
// radius, so the sphere is the unit sphere about (center - capture) / radius,
// within 1 of the origin since the capture point is inside. Directions keep
// their world orientation (one scale). The capture point need not be the
// centre: a sphere seen from off its centre is what makes the correction
// more than a scale.
inline ProbeSpace sphere_probe_space(glm::dvec3 capture, glm::dvec3 center, double radius,
                                     double inside_margin = kInsideMargin) {
    ProbeSpace s;
    s.capture = capture;
    s.half_extent = glm::dvec3(radius);
    s.largest_half_extent = radius;
    s.world_to_probe =
        glm::scale(glm::dmat4(1.0), glm::dvec3(1.0 / radius)) * glm::translate(glm::dmat4(1.0), -capture);
    s.sphere_center = s.to_probe(center);
    s.sphere_clamp_radius = 1.0 - inside_margin;
    return s;
}

// lc_probe_desc's orientation (x, y, z, w) as a unit quaternion, normalised in
// double; all zero is the identity. The caller has checked it is finite and
// not of zero length unless all zero.
inline glm::dquat obb_orientation(const float q[4]) {
    if (q[0] == 0.0f && q[1] == 0.0f && q[2] == 0.0f && q[3] == 0.0f) return glm::dquat(1.0, 0.0, 0.0, 0.0);
    return glm::normalize(glm::dquat(double(q[3]), double(q[0]), double(q[1]), double(q[2])));
}

}  // namespace lc::detail
