// The box room handed to the module as static scene geometry to bake, and
// the read-back of a cube texture the module made: what the bake tests and
// the runtime-probe tests share.
#pragma once

#include <cstdint>
#include <vector>

#include "gl/gl_api.h"
#include "localcube/localcube.h"
#include "support/room_scene.h"

namespace lc_test {

// The room registered with the module: six walls, each its own mesh and
// texture (wall_texture, clamped as the reference samples it), drawn unlit.
struct ModuleRoom {
    std::vector<lc_mesh> meshes;
    std::vector<lc_texture> textures;
    std::vector<lc_bake_item> items;
};

// Registers `room`'s walls into *out, all but `skip_wall` (an opening) if
// one is given. Fails the running test if the module refuses one.
void register_room(lc_context* ctx, const Room& room, ModuleRoom* out, int skip_wall = -1);

// Every face of levels 0 to levels - 1 of a size^2 cube texture, read back
// by the test (RGBA8; level by level, faces in GL order).
std::vector<uint8_t> read_texture(const lc::detail::GlApi& gl, GLuint texture, uint32_t size, uint32_t levels);

}  // namespace lc_test
