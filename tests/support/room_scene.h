// The scene of the reflection and refraction tests: a box room whose six
// walls carry distinct, detailed textures and nothing inside, so the box is
// an exact proxy and the local correction is exact up to filtering. The same
// triangles go to the module (lc_mesh) and to the Embree reference.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "localcube/localcube.h"
#include "reference/reference.h"
#include "support/images.h"  // erode, with the comparisons

namespace lc_test {

struct Room {
    glm::vec3 box_min{-2.0f, 0.0f, -3.0f};
    glm::vec3 box_max{3.0f, 2.5f, 2.0f};
    glm::vec3 capture{0.7f, 1.1f, -0.6f};  // off-centre on every axis
};

// The round room of the sphere proxy's tests: the inside of a sphere and
// nothing else, so the sphere is an exact proxy (up to the tessellation's
// sag, about 0.4 mm here) as the box room is the box's.
struct Dome {
    glm::vec3 centre{0.0f, 1.5f, 0.0f};
    float radius = 3.0f;
    glm::vec3 capture{0.7f, 1.1f, -0.6f};  // off the centre on every axis, 1.0 from it
};

// Fills `environment` with the dome's inward-facing sphere in six textured
// patches (three bands of latitude by two halves of longitude, patch p
// with wall_texture(p) repeating every 5 m, as dense as the box room's
// walls), and commits it.
void add_dome_walls(const Dome& dome, lc_ref::Scene* environment);

// A mirror floor in the dome, 1.3 below its centre, 3.6 m square and cut
// into 16 x 16 quads (so a box probe's per-vertex clamp follows its box).
lc_ref::Mesh dome_floor_mirror(const Dome& dome);

// The room's six inward-facing walls (face order +X, -X, +Y, -Y, +Z, -Z),
// each with its texture index w (see wall_texture) not yet set.
std::vector<lc_ref::Mesh> room_walls(const Room& room);

// The texture of wall w: its own hue, a checker, a gradient and grid lines.
lc_ref::Texture wall_texture(int wall);

// Fills `environment` with the room's six inward-facing textured walls and
// the meshes of `contents` (things in the room, in their own colours), and commits it.
void add_room_walls(const Room& room, lc_ref::Scene* environment, const std::vector<lc_ref::Mesh>& contents = {});

// A quad with corners origin, origin + u, origin + u + v, origin + v, front
// face toward cross(u, v), texcoords over [0, 1]^2.
lc_ref::Mesh quad(glm::vec3 origin, glm::vec3 u, glm::vec3 v);

// Surfaces placed in the room, as triangle meshes with smooth normals.
lc_ref::Mesh floor_mirror(const Room& room);  // a quad a little above the floor, facing +y
lc_ref::Mesh wall_mirror(const Room& room);   // a quad a little in front of the +x wall, facing -x
lc_ref::Mesh sphere(glm::vec3 centre, float radius, int rings = 48, int segments = 96);
lc_ref::Mesh water_plane(const Room& room, float height);  // spans the room, facing +y

// A quad (as `quad` makes it) cut into n x n quads, bilinear in its corners:
// the tessellation that per-vertex correction needs.
lc_ref::Mesh subdivided(const lc_ref::Mesh& quad, int n);

// Registers a reference mesh with the module (positions, normals, texcoords, indices).
lc_result create_module_mesh(lc_context* ctx, const lc_ref::Mesh& mesh, lc_mesh* out);

// Registers six RGBA8 faces as a cubemap (no mips: lookups at level 0, like the reference's rays).
lc_result create_module_cubemap(lc_context* ctx, const std::vector<std::vector<uint8_t>>& faces, int size,
                                lc_cubemap* out);

// A probe of `cubemap` captured at room.capture: boxed (local) or infinite.
lc_probe_desc room_probe_desc(const Room& room, lc_cubemap cubemap, bool local);
lc_result create_room_probe(lc_context* ctx, const Room& room, lc_cubemap cubemap, bool local, lc_probe* out);

// A camera: world-to-clip for a square image, with its eye.
struct Camera {
    glm::vec3 eye, target;
    float fov_degrees = 60.0f;
    glm::mat4 view_projection() const;
};

lc_ref::View reference_view(const Camera& camera, uint32_t size);

// Points a draw at `camera`: its view_projection and camera_position.
void aim(const Camera& camera, lc_draw_desc* draw);

}  // namespace lc_test
