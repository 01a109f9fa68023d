// Refraction rows (the textured room): the glass sphere (one interface, the
// solid models, dispersion), the glass cube, the glass queen and the water plane.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "chess_room/queen_profile.h"
#include "groups.h"
#include "math/local_correction.h"
#include "support/glass_solids.h"

namespace lc_bench {

namespace {

// Water (ior 1.33, refraction alone, as the refraction test's view from
// above): per vertex on its 2 triangles and on a grid of the demo's cell
// size (the plane is about 5 m across: 30x30).
void water_refraction(Bench& bench, const TexturedRoom& scene) {
    const uint32_t size = bench.size;
    const lc_ref::Mesh water = lc_test::water_plane(scene.room, 0.8f);
    const lc_test::Camera above{{0.2f, 2.0f, 1.5f}, {0.0f, 0.0f, -1.0f}};
    lc_ref::Scene surface;
    surface.add_mesh(water);
    surface.commit();
    progress("tracing the water truth at %u^2", size);
    const Truth truth = make_truth(lc_ref::trace(surface, scene.environment, lc_test::reference_view(above, size),
                                                 {lc_ref::SecondaryRay::Kind::kRefraction, 1.33f}),
                                   size);
    lc_material m{};
    m.reflectivity = 1.0f;
    m.ior = 1.33f;
    m.fresnel = LC_FRESNEL_NONE;  // the refracted ray alone, as the truth traces it
    m.double_sided = 1;
    correction_rows(bench, "refraction", "water ior=1.33 2 triangles", "water 2 tri", water, m, above, truth,
                    scene.main_infinite, scene.main_box, scene.target.get());
    correction_rows(bench, "refraction", "water ior=1.33 30x30 quads (demo density)", "water 30x30",
                    lc_test::subdivided(water, 30), m, above, truth, scene.main_infinite, scene.main_box,
                    scene.target.get());
}

// Glass of ior 1.5 through the main probe, corrected per fragment; no
// Fresnel (the refracted ray alone, as the two-interface and three-index
// truths trace it) unless the caller sets it.
lc_material glass(lc_probe environment, lc_solid solid = LC_SOLID_NONE, float thickness = 0.0f,
                  float dispersion = 0.0f) {
    lc_material m = lc_test::solid_glass(solid, thickness, dispersion);
    m.environment = environment;
    return m;
}

// A truth of `solid` from `camera`: the refracted ray at ior 1.5 through one
// interface or two, each colour at its own index when `dispersion` > 0.
Truth glass_truth(const lc_ref::Scene& solid, const TexturedRoom& scene, const lc_test::Camera& camera,
                  lc_ref::SecondaryRay::Kind kind, float dispersion, uint32_t size) {
    lc_ref::SecondaryRay ray{kind, 1.5f};
    ray.dispersion = dispersion;
    return make_truth(lc_ref::trace(solid, scene.environment, lc_test::reference_view(camera, size), ray), size);
}

// A solid's name in a row's technique.
const char* solid_name(lc_solid solid) {
    switch (solid) {
        case LC_SOLID_SPHERE: return "solid_sphere";
        case LC_SOLID_SLAB: return "solid_slab";
        case LC_SOLID_BACK_FACES: return "solid_back_faces";
        default: return "single_interface";
    }
}

// The same, short, for a row's label.
const char* solid_label(lc_solid solid) {
    switch (solid) {
        case LC_SOLID_SPHERE: return "sph";
        case LC_SOLID_SLAB: return "slab";
        case LC_SOLID_BACK_FACES: return "back";
        default: return "1 if";
    }
}

// " thickness=T" for a row's setting.
std::string thickness_setting(float thickness) {
    char text[32];
    std::snprintf(text, sizeof text, " thickness=%.3g", double(thickness));
    return text;
}

struct SolidModel {
    lc_solid solid;
    float thickness;  // 0 for one interface
};

// A solid glass object seen in a view of its own: each model against its
// two-interface truth, timed together, the ratios to the first model (one
// interface). Another view than the sphere's: hollow points.
void solid_rows(Bench& bench, const TexturedRoom& scene, const lc_ref::Mesh& mesh, const std::string& group_name,
                const std::string& object, const std::string& label, const lc_test::Camera& camera,
                const std::vector<SolidModel>& models) {
    lc_ref::Scene solid;
    solid.add_mesh(mesh);
    solid.commit();
    progress("tracing the %s's two-interface truth at %u^2", label.c_str(), bench.size);
    const Truth truth = glass_truth(solid, scene, camera, lc_ref::SecondaryRay::Kind::kTwoInterfaces, 0.0f, bench.size);
    lc_mesh module_mesh{0};
    check(lc_test::create_module_mesh(bench.ctx, mesh, &module_mesh), "solid mesh");
    std::vector<Config> group;
    for (const SolidModel& model : models) {
        lc_draw_desc d = camera_draw(camera);
        d.mesh = module_mesh;
        d.material = glass(scene.main_box, model.solid, model.thickness);
        Config c = bench.draw_config("refraction", d, scene.target.get(), &truth);
        c.technique = std::string("local_box ") + solid_name(model.solid);
        c.setting = "cube=" + std::to_string(kMainCubemap) + " " + object + " ior=1.5" +
                    (model.solid == LC_SOLID_NONE ? "" : thickness_setting(model.thickness));
        c.label = label + " " + solid_label(model.solid);
        c.note = "vs the " + label + "'s two-interface truth";
        c.plot = OnPlot::kPoint;
        c.baseline = 0;  // one interface on the same object
        group.push_back(c);
    }
    bench.measure(group_name, group);
    check(lc_mesh_destroy(bench.ctx, module_mesh), "mesh destroy");
}

// The glass cube (the solid-glass test's: half size 0.45, turned 30 degrees
// about y then 20 about x) at the ball's centre, in the ball's view: one
// interface, the two thickness models (thickness = its edge) and its back
// faces (thickness = its longest chord, the diagonal).
void glass_cube_rows(Bench& bench, const TexturedRoom& scene, const lc_test::Camera& camera) {
    constexpr float kHalfSize = 0.45f;
    const float edge = 2 * kHalfSize, diagonal = std::sqrt(3.0f) * edge;
    solid_rows(
        bench, scene, lc_test::glass_cube(scene.centre, kHalfSize, lc_test::rotation_y_then_x(30.0f, 20.0f)),
        "refraction glass cube", "glass cube 12 tri turned 30y 20x", "cube", camera,
        {{LC_SOLID_NONE, 0.0f}, {LC_SOLID_SPHERE, edge}, {LC_SOLID_SLAB, edge}, {LC_SOLID_BACK_FACES, diagonal}});
}

// The chess room's glass queen (scale 1, 1.55 m) standing at the ball's
// place, framed as the solid-glass test frames her: one interface, the
// sphere model at her body's mean diameter and her back faces over her
// longest chord, as the demo draws them.
void queen_rows(Bench& bench, const TexturedRoom& scene) {
    const lc_test::Camera camera{{-1.2f, 1.4f, 2.2f}, {scene.centre.x, 0.8f, scene.centre.z}, 50.0f};
    solid_rows(bench, scene, lc_test::queen({scene.centre.x, 0.0f, scene.centre.z}, 1.0f), "refraction queen",
               "glass queen lathe 64 segments", "queen", camera,
               {{LC_SOLID_NONE, 0.0f},
                {LC_SOLID_SPHERE, cr_queen_body_diameter()},
                {LC_SOLID_BACK_FACES, cr_queen_longest_chord()}});
}

}  // namespace

// A glass sphere, ior 1.5 with Schlick Fresnel; the truth is the
// single-interface refraction and the reflection mixed per pixel by the same
// F of the hit's shading normal. Without Fresnel: one interface, the two
// thickness models and the back faces against the solid's two-interface
// truth, and dispersion against the truths traced at three indices (with the
// same draws without dispersion as controls). Then the glass cube and queen.
void refraction(Bench& bench, TexturedRoom& scene) {
    const uint32_t size = bench.size;
    const lc_test::Camera glass_camera{{-1.5f, 1.5f, 1.6f}, scene.centre, 45.0f};
    lc_ref::Scene glass_ball;
    glass_ball.add_mesh(scene.ball);
    glass_ball.commit();
    const lc_ref::View view = lc_test::reference_view(glass_camera, size);
    progress("tracing the refraction truths at %u^2", size);
    const lc_ref::Image refracted =
        lc_ref::trace(glass_ball, scene.environment, view, {lc_ref::SecondaryRay::Kind::kRefraction, 1.5f});
    const lc_ref::Image reflected =
        lc_ref::trace(glass_ball, scene.environment, view, {lc_ref::SecondaryRay::Kind::kReflection});
    lc_ref::Image mixed = refracted;
    const glm::mat4 inverse = glm::inverse(view.view_projection);
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const size_t i = size_t(y) * size + x;
            if (!refracted.mask[i]) continue;
            const glm::vec2 ndc(2.0f * (float(x) + 0.5f) / float(size) - 1.0f,
                                1.0f - 2.0f * (float(y) + 0.5f) / float(size));
            const glm::vec4 far = inverse * glm::vec4(ndc, 1.0f, 1.0f);
            const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - glass_camera.eye);
            const lc_ref::Hit hit = glass_ball.intersect(glass_camera.eye, dir);
            if (!hit.hit) continue;
            const float f = lc::detail::schlick_fresnel(std::max(0.0f, -glm::dot(dir, hit.shading_normal)), 1.5f);
            mixed.rgb[i] = glm::mix(refracted.rgb[i], reflected.rgb[i], f);
        }
    using Kind = lc_ref::SecondaryRay::Kind;
    constexpr float kDispersion = 1.0f;  // an Abbe number of 20 (dense flint)
    const Truth fresnel_truth = make_truth(mixed, size);
    const Truth solid_truth = glass_truth(glass_ball, scene, glass_camera, Kind::kTwoInterfaces, 0.0f, size);
    const Truth dispersed_truth = glass_truth(glass_ball, scene, glass_camera, Kind::kRefraction, kDispersion, size);
    const Truth dispersed_solid_truth =
        glass_truth(glass_ball, scene, glass_camera, Kind::kTwoInterfaces, kDispersion, size);
    const float diameter = 2.0f * scene.ball_radius;
    std::vector<Config> group;
    auto glass_config = [&](const lc_material& material, lc_correction correction, const Truth* truth,
                            const std::string& technique, const std::string& setting, const std::string& label,
                            const std::string& note) {
        lc_draw_desc d = camera_draw(glass_camera);
        d.mesh = scene.ball_mesh;
        d.material = material;
        d.material.correction = correction;
        Config c = bench.draw_config("refraction", d, scene.target.get(), truth);
        c.technique = technique;
        c.setting = "cube=" + std::to_string(kMainCubemap) + " glass sphere 48x96 ior=1.5" + setting;
        c.label = label;
        c.note = note;
        c.baseline = 0;
        group.push_back(c);
    };
    lc_material with_fresnel = glass(scene.main_box);
    with_fresnel.fresnel = LC_FRESNEL_SCHLICK;
    lc_material infinite = with_fresnel;
    infinite.environment = scene.main_infinite;
    glass_config(infinite, LC_CORRECTION_PER_FRAGMENT, &fresnel_truth, "infinite", " fresnel", "inf",
                 "vs single-interface truth");
    glass_config(with_fresnel, LC_CORRECTION_PER_FRAGMENT, &fresnel_truth, "local_box", " fresnel", "box",
                 "vs single-interface truth");
    glass_config(glass(scene.main_box), LC_CORRECTION_PER_FRAGMENT, &solid_truth, "local_box single_interface", "",
                 "box 1 interface", "vs the solid's two-interface truth: the cost of one interface");
    glass_config(with_fresnel, LC_CORRECTION_PER_VERTEX, &fresnel_truth, "local_box per_vertex", " fresnel", "pv glass",
                 "vs single-interface truth");
    group.back().baseline = 1;  // per fragment on the same mesh
    group.back().also_vs = 0;
    // Against one interface without Fresnel (row 2), the same draw but for the knob.
    constexpr int kOneInterface = 2;
    const size_t first_knob = group.size();
    const std::string thickness = thickness_setting(diameter);
    glass_config(glass(scene.main_box, LC_SOLID_SPHERE, diameter), LC_CORRECTION_PER_FRAGMENT, &solid_truth,
                 "local_box solid_sphere", thickness, "solid sph", "vs the two-interface truth");
    glass_config(glass(scene.main_box, LC_SOLID_SLAB, diameter), LC_CORRECTION_PER_FRAGMENT, &solid_truth,
                 "local_box solid_slab", thickness, "solid slab", "vs the two-interface truth");
    // The back-face pass is inside lc_draw: its time is in the row's.
    glass_config(glass(scene.main_box, LC_SOLID_BACK_FACES, diameter), LC_CORRECTION_PER_FRAGMENT, &solid_truth,
                 "local_box solid_back_faces", thickness, "solid back", "vs the two-interface truth");
    // Dispersion and its controls, each against the truth of its own interface
    // count traced at three indices: another truth, so off the front.
    const std::string three_index = " vs three-index truth";
    const size_t first_dispersion = group.size();
    glass_config(glass(scene.main_box, LC_SOLID_NONE, 0.0f, kDispersion), LC_CORRECTION_PER_FRAGMENT, &dispersed_truth,
                 "local_box dispersion", " dispersion=1", "disp 1 if", "vs the one-interface three-index truth");
    glass_config(glass(scene.main_box), LC_CORRECTION_PER_FRAGMENT, &dispersed_truth, "local_box single_interface",
                 three_index, "no disp 1 if", "control: no dispersion, vs the one-interface three-index truth");
    glass_config(glass(scene.main_box, LC_SOLID_SPHERE, diameter, kDispersion), LC_CORRECTION_PER_FRAGMENT,
                 &dispersed_solid_truth, "local_box solid_sphere dispersion", thickness + " dispersion=1", "disp sph",
                 "vs the two-interface three-index truth");
    glass_config(glass(scene.main_box, LC_SOLID_SPHERE, diameter), LC_CORRECTION_PER_FRAGMENT, &dispersed_solid_truth,
                 "local_box solid_sphere", thickness + three_index, "no disp sph",
                 "control: no dispersion, vs the two-interface three-index truth");
    glass_config(glass(scene.main_box, LC_SOLID_BACK_FACES, diameter, kDispersion), LC_CORRECTION_PER_FRAGMENT,
                 &dispersed_solid_truth, "local_box solid_back_faces dispersion", thickness + " dispersion=1",
                 "disp back", "vs the two-interface three-index truth");
    glass_config(glass(scene.main_box, LC_SOLID_BACK_FACES, diameter), LC_CORRECTION_PER_FRAGMENT,
                 &dispersed_solid_truth, "local_box solid_back_faces", thickness + three_index, "no disp back",
                 "control: no dispersion, vs the two-interface three-index truth");
    for (size_t i = first_knob; i < group.size(); ++i) {
        group[i].baseline = kOneInterface;
        if (i >= first_dispersion) group[i].plot = OnPlot::kPoint;
    }
    bench.measure("refraction", group);
    glass_cube_rows(bench, scene, glass_camera);
    queen_rows(bench, scene);
    water_refraction(bench, scene);
}

}  // namespace lc_bench
