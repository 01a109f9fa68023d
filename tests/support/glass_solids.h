// The solids of the glass tests (issue 17): closed, outward-facing meshes
// with smooth (or, for the cube, per-face) normals, for two-interface
// refraction on both sides of a comparison. The glass sphere is room_scene's
// sphere().
#pragma once

#include <glm/glm.hpp>

#include "localcube/localcube.h"
#include "reference/reference.h"

namespace lc_test {

// The rotation that turns a solid `y_degrees` about y, then `x_degrees` about x.
glm::mat3 rotation_y_then_x(float y_degrees, float x_degrees);

// A cube of half size `half_size` around `centre`, turned by `rotation` (a
// rotation matrix): six faces of 4 vertices each with the face's own
// normal, counter-clockwise seen from outside, texcoords over [0, 1]^2 per face.
lc_ref::Mesh glass_cube(glm::vec3 centre, float half_size, const glm::mat3& rotation);

// The chess room's queen (examples/chess_room/queen_profile.h) revolved about
// y into the same CR_LATHE_SEGMENTS segments, with the same smooth normals and
// creases, standing on `base_centre` and `scale` times its 1.55 m height.
// Unlike the demo's mesh, each ring closes on its first vertex and the
// triangles that would collapse onto the axis are left out, so the surface
// is watertight; no texcoords.
lc_ref::Mesh queen(glm::vec3 base_centre, float scale);

// Glass of ior 1.5 seen from outside, as the two-interface and three-index
// truths trace it: the refracted ray alone (no Fresnel), reflectivity 1,
// front faces only; no environment set.
lc_material solid_glass(lc_solid solid = LC_SOLID_NONE, float thickness = 0.0f, float dispersion = 0.0f);

}  // namespace lc_test
