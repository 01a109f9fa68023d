// The measurement groups of speed_accuracy, one file each, and the two
// scenes they share. Each group appends its rows to Bench::rows; main()
// runs them in a fixed order, which is the order of the rows in the results.
#pragma once

#include <functional>

#include <memory>
#include <string>
#include <vector>

#include "harness.h"
#include "support/shadow_room.h"

namespace lc_bench {

// The textured room of the reflection, refraction and output-resolution rows:
// a mirror floor and a mirror sphere, registered once, and one target at
// the run's output size.
struct TexturedRoom {
    lc_test::Room room;
    lc_ref::Scene environment;           // the room's walls, for the truths
    glm::vec3 centre{0.9f, 1.0f, 0.6f};  // the mirror (and glass) sphere's
    float ball_radius = 0.55f;
    lc_ref::Mesh floor, ball;
    lc_test::Camera reflection_camera{{-1.4f, 1.9f, 1.8f}, {0.6f, 0.4f, -0.6f}, 60.0f};
    lc_mesh floor_mesh{0}, ball_mesh{0};
    std::unique_ptr<Target> target;
    lc_probe main_infinite{0}, main_box{0};  // of the kMainCubemap cubemap; set by reflection()
    // The same room as an LC_PROXY_OBB probe with a zero orientation: the
    // oriented box's code at the box's answer (its cost does not depend on
    // the turn). Set by reflection().
    lc_probe main_obb{0};
    // For blending N = 1..4 probes: the room split into N interior
    // influences (N cells along x, or 2 x 2 for four) overlapping by 1 m,
    // each the room's box probe, so a pixel reads one probe in a cell's
    // core and two (four at the 2 x 2 centre) in the bands, at the box's
    // accuracy (the weights add up to the same probe). Set by reflection().
    std::vector<lc_probe> blend_sets[LC_MAX_BLENDED_PROBES];
    // The same cells with LC_INFLUENCE_OBB influences at no turn: the same
    // weights and image, through the LC_BLEND_SHAPES variant, so its rows
    // price the per-slot turn and shape choice alone.
    std::vector<lc_probe> turned_blend_sets[LC_MAX_BLENDED_PROBES];
    // The room's cubemap as an LC_PROXY_SPHERE probe: the sphere through the
    // room's corners. Its lookups are wrong for a box room (the point is the
    // sphere code's cost, not its error here). Set by reflection().
    lc_probe main_sphere{0};

    void create(Bench& bench);
    void destroy(Bench& bench);
};

// What a shadow configuration draws and how its map is kept.
struct ShadowDraws {
    const std::vector<lc_mesh>* meshes = nullptr;  // null: the shadow room's own meshes
    bool cached = false;                           // a static light: the map rendered once at setup, frames only draw
};

// The shadow room (two windows, light outside), its meshes registered, its
// probe baked, the area-light truths traced; the lights made are destroyed
// with it.
struct ShadowScene {
    lc_test::ShadowRoom room;
    glm::vec3 light_position{5.0f, 3.5f, 0.5f};
    lc_test::Camera camera{{-1.8f, 2.3f, 0.1f}, {0.6f, 0.0f, 0.2f}, 75.0f};
    glm::vec3 sphere_centre{0.457f, 0.5f, 0.843f};
    float sphere_radius = 0.22f;
    static constexpr float kLightRadius = 0.25f;
    static constexpr int kFineCells = 4;  // the tessellated room's cells a side per wall

    std::vector<lc_mesh> meshes;
    std::vector<lc_mesh> fine_meshes;  // the same surfaces, kFineCells^2 quads each (per-vertex LOD)
    std::vector<lc_shadow_caster> room_casters;
    lc_shadow_caster sphere_caster{};  // a unit sphere scaled to the dynamic one
    Truth room_truth, sphere_truth;    // without and with the sphere
    lc_probe probe{0};                 // the static room, baked once
    lc_draw_desc room_draw{};          // white, from the camera
    std::unique_ptr<Target> target;
    std::vector<lc_light> lights;

    void create(Bench& bench);
    void destroy(Bench& bench);

    // A light at `position`; radius 0: the softness rule; > 0: the area-light
    // rule (softness ignored).
    lc_light make_light(Bench& bench, glm::vec3 position, lc_probe shadow_probe, uint32_t map_size, uint32_t taps,
                        float radius = 0.0f, uint32_t lod = 0);  // lod: lc_shadow_lod flags

    // A shadow configuration: an optional shadow-map pass of `casters`, then the room lit by `light`.
    Config shadow_config(Bench& bench, const std::string& technique, const std::string& setting, lc_light light,
                         uint32_t flags, std::vector<lc_shadow_caster> casters, const Truth* truth,
                         ShadowDraws draws = {});
};

// reflection.cpp: the cubemap-size and roughness sweep, then per-vertex
// against per-fragment correction mesh by mesh.
void reflection(Bench& bench, TexturedRoom& scene);

// One surface three ways, timed together: the infinite cubemap, the box
// corrected per fragment and per vertex (reflection.cpp; water uses it too).
void correction_rows(Bench& bench, const std::string& effect, const std::string& surface, const std::string& label,
                     const lc_ref::Mesh& mesh, const lc_material& material, const lc_test::Camera& camera,
                     const Truth& truth, lc_probe infinite, lc_probe box, const Target* target);

// The main probes alone (set by reflection() in a full run), for --only refraction.
void main_probes(Bench& bench, TexturedRoom& scene);

// refraction.cpp: the glass sphere (Fresnel, one interface, per vertex, the
// solid models, dispersion), the glass cube, the glass queen and the water plane.
void refraction(Bench& bench, TexturedRoom& scene);

// shadows.cpp: cubemap soft shadows against runtime shadow maps, and combined;
// then the room furnished with >= 50k triangles, map only against cubemap + map.
void shadows(Bench& bench, ShadowScene& scene);
void shadows_furnished(Bench& bench, ShadowScene& scene);

// scaling.cpp: frame time against output resolution, lit passes and caster triangles.
void scaling_resolution(Bench& bench, const TexturedRoom& scene);
// One frame of the room's two mirrors: `d` drawn with the floor, then the sphere, into `target`.
std::function<void()> mirrors_frame(lc_context* ctx, const lc_draw_desc& d, const Target* target, lc_mesh floor,
                                    lc_mesh ball);
// lc_draw_desc's blending of scene.blend_sets[count - 1] (no fallback), or
// `turned`, of turned_blend_sets[count - 1].
void blend_first(const TexturedRoom& scene, int count, lc_draw_desc* d, bool turned = false);
void scaling_draws(Bench& bench, ShadowScene& scene);
void scaling_casters(Bench& bench, ShadowScene& scene);

// harness.cpp: the colour+depth clear at each output size, which every
// other row does before its timed span.
void clear_rows(Bench& bench);

// bake.cpp: bake stages and bytes per probe.
void bake(Bench& bench);

// precision.cpp: the lookup direction at fp32 and emulated fp16 over the extreme matrix.
void precision(Bench& bench);

}  // namespace lc_bench
