// The extreme matrix: a deterministic set of lookups at the edges of what
// the local correction must survive, in the spirit of dEQP's precision
// tests (fixed cases plus fixed-seed random ones). Every case is given in
// world space and double precision; the formulations below turn it into
// what a fragment shader would see and evaluate it at a precision.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "math/probe_space.h"

namespace lc_stability {

struct Case {
    std::string group;            // e.g. "zero components", "1 mm box", "offset 1e5"
    glm::dvec3 box_min, box_max;  // world space
    glm::dvec3 capture;           // inside the box
    glm::dvec3 point;             // the shaded point; may be on or outside the box
    glm::dvec3 direction;         // the ray leaving it (reflected or refracted), unit or exactly axial
    double aspect = 1.0;          // largest / smallest box extent
    double offset = 0.0;          // distance of the box from the world origin
    // LC_PROXY_OBB cases (obb_matrix): the box [box_min, box_max] turned by
    // this unit quaternion about the capture point; point and direction are
    // then world space, as the module sees them. Identity for the box matrix.
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
    std::string rotation;  // "0 degrees", "45 degrees", ...; empty for the box matrix
    // LC_PROXY_SPHERE cases (sphere_matrix): the sphere, world space; the box
    // fields are unused then. A radius of zero for the box matrices.
    glm::dvec3 sphere_center{0.0};
    double sphere_radius = 0.0;
    std::string point_kind;  // sphere_matrix: "from the centre", "near the surface", "tangent", "from outside", ...
};

// Every case, in a fixed order.
std::vector<Case> extreme_matrix();

// The oriented-box cases: rotations of exactly 0, 90 and 180 degrees, 1e-7
// rad, 45 degrees and an arbitrary one, each over boxes of 1 mm to 10 km (at
// the origin and 1e5 away) and a 1:100 box 1e3 away, with the box matrix's
// points and directions taken with the box (a direction "axial" here is
// axial to the box's faces).
std::vector<Case> obb_matrix();

// The sphere cases: radii of 1 mm to 10 km, at the origin and 1e3 and 1e5
// away; the capture point at the centre and off it; shaded points at the
// centre, on the surface, inside it by 1e-4 to 1e-7 of the radius, a hair
// outside and far outside (clamped in per vertex); the box matrix's
// directions plus, at each point, the tangent rays and the rays straight out
// and in.
std::vector<Case> sphere_matrix();

// The sphere's probe space of a case, as the module builds it.
lc::detail::ProbeSpace sphere_space(const Case& c, double inside_margin);

// The exact answer for a sphere case, in probe units: the point clamped
// `inside_margin` inside the sphere (in double), and its ray's exit from the
// unit sphere by the textbook quadratic in long double.
glm::dvec3 exact_sphere_direction(const Case& c, double inside_margin);

// The oriented box's probe space of a case, as the module builds it.
lc::detail::ProbeSpace obb_space(const Case& c, double inside_margin);

// The exact answer for an oriented-box case: exact_direction's policy in the
// box's probe space, turned back into world orientation.
glm::dvec3 exact_obb_direction(const Case& c, double inside_margin);

// The exact answer of the module's policy, in double: the point clamped
// `inside_margin` inside the box (as the module clamps it at a precision:
// points on or outside the box are brought in), the ray's exit from the
// box with axes of zero direction skipped (no epsilon), and the direction
// from the capture point.
// The result is in probe units (capture point at the origin, divided by the
// box's largest half-extent).
glm::dvec3 exact_direction(const Case& c, double inside_margin);

// The shaded point the exact answer starts from: the case's point in probe
// units, clamped `inside_margin` inside the box.
glm::dvec3 exact_shaded_point(const Case& c, double inside_margin);

// Where the ray p + t d (probe units, p inside) leaves the box of `space`,
// in double, skipping axes of zero direction.
glm::dvec3 exact_exit(const lc::detail::ProbeSpace& space, glm::dvec3 p, glm::dvec3 d);

// Angle between two directions, in texels of a 256^2 cubemap face (a face
// spans 90 degrees over 256 texels). Infinite when either is non-finite or zero.
double angle_in_texels(glm::dvec3 a, glm::dvec3 b);

}  // namespace lc_stability
