// The scene of the shadow tests: a closed box room with two window openings
// cut into its +x wall and the light outside, as in the seed's chess room.
// The walls lie exactly on the box, so the box is an exact proxy; every
// surface is white, so a lit draw with white light, intensity 1 and no
// ambient writes max(N.L, 0) * visibility, which the reference traces.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "localcube/localcube.h"
#include "reference/reference.h"
#include "support/images.h"
#include "support/room_scene.h"

namespace lc_test {

struct ShadowRoom {
    glm::vec3 box_min{-2.0f, 0.0f, -2.0f};
    glm::vec3 box_max{2.0f, 2.5f, 2.0f};
    glm::vec3 capture{0.3f, 1.2f, -0.2f};
    // Openings in the +x wall: (z from, z to, y from, y to).
    std::vector<glm::vec4> windows{{-1.2f, -0.4f, 0.9f, 1.9f}, {0.4f, 1.2f, 0.9f, 1.9f}};
};

// The room's inward-facing surfaces, the +x wall in pieces around the windows.
std::vector<lc_ref::Mesh> shadow_room_meshes(const ShadowRoom& room);

// Bakes the room's registered meshes (grey, opaque) from its capture point
// into a `size`^2 cubemap with `mips`, and makes the box probe of it that a
// light's shadow_probe takes: walls alpha 1, the windows 0.
lc_result bake_shadow_room_probe(lc_context* ctx, const ShadowRoom& room, const std::vector<lc_mesh>& meshes,
                                 uint32_t size, lc_mip_mode mips, lc_probe* out);

// The same bake with every mesh drawn as `look` says (its mesh replaced),
// `flags` as lc_bake_desc.flags: e.g. white and lit, the probe that a
// reflection of the lit room reads.
lc_result bake_room_probe(lc_context* ctx, const ShadowRoom& room, const std::vector<lc_mesh>& meshes, uint32_t size,
                          lc_mip_mode mips, const lc_bake_item& look, uint32_t flags, lc_probe* out);

// Lit/shadowed agreement between a lit draw and the truth, over the receiver
// pixels (eroded mask, N.L > 0.1) away from the truth's shadow edges: a
// pixel next to one of the other class is left out, so the one-pixel band
// where rasterization and the tracer's pixel centres may differ is not judged.
struct Agreement {
    double fraction = 0.0;   // of the judged pixels, classified alike
    double truth_lit = 0.0;  // of the judged pixels, lit in the truth
    size_t judged = 0;
};
// `visibility` of the draw is its value / N.L; lit means visibility > 0.5.
Agreement classify(const RgbaImage& drawn, const lc_ref::LightImage& truth);

// The draw's visibility per pixel (red / N.L of the truth), -1 where not judged.
std::vector<float> drawn_visibility(const RgbaImage& drawn, const lc_ref::LightImage& truth);

// The pixels judged: receivers (visibility >= 0) none of whose four
// neighbours is of the other lit/shadowed class in the truth.
std::vector<size_t> judged_pixels(const std::vector<float>& visibility, const lc_ref::LightImage& truth);

// The truth's diffuse term (max(N.L, 0) * visibility) as an RGBA8 image:
// what a lit draw of the white room should write.
RgbaImage diffuse_image(const lc_ref::LightImage& truth);

}  // namespace lc_test
