// Shadow rows (the room with windows): cubemap soft shadows by softness and
// by light radius against runtime shadow maps by size and PCF, and the two
// combined. The scene is shared with the draw-count and caster sweeps
// (scaling.cpp).
#include <glm/gtc/matrix_transform.hpp>

#include "groups.h"

namespace lc_bench {

void ShadowScene::create(Bench& bench) {
    lc_context* ctx = bench.ctx;
    lc_ref::Scene truth_room, truth_room_and_sphere;
    for (const lc_ref::Mesh& m : lc_test::shadow_room_meshes(room)) {
        lc_mesh mesh{0};
        check(lc_test::create_module_mesh(ctx, m, &mesh), "room mesh");
        meshes.push_back(mesh);
        lc_shadow_caster caster{};
        caster.mesh = mesh;
        room_casters.push_back(caster);
        truth_room.add_mesh(m);
        truth_room_and_sphere.add_mesh(m);
    }
    truth_room.commit();
    truth_room_and_sphere.add_mesh(lc_test::sphere(sphere_centre, sphere_radius, 24, 48));
    truth_room_and_sphere.commit();
    lc_mesh unit_sphere{0};
    check(lc_test::create_module_mesh(ctx, lc_test::sphere(glm::vec3(0.0f), 1.0f, 24, 48), &unit_sphere), "sphere");
    sphere_caster.mesh = unit_sphere;
    copy_matrix(glm::scale(glm::translate(glm::mat4(1.0f), sphere_centre), glm::vec3(sphere_radius)),
                sphere_caster.model);

    progress("tracing the area-light truths (radius %.2f) at %u^2", double(kLightRadius), bench.size);
    lc_ref::Light area{light_position, kLightRadius, bench.opt.quick ? 64 : 256};
    const lc_ref::View view = lc_test::reference_view(camera, bench.size);
    room_truth = light_truth(lc_ref::trace_light(truth_room, truth_room, view, area));
    sphere_truth = light_truth(lc_ref::trace_light(truth_room, truth_room_and_sphere, view, area));

    check(lc_test::bake_shadow_room_probe(ctx, room, meshes, 256, LC_MIPS_FILTERED, &probe), "shadow bake");

    room_draw = camera_draw(camera);
    room_draw.material.base_color[0] = room_draw.material.base_color[1] = room_draw.material.base_color[2] = 1.0f;
    target = std::make_unique<Target>(bench.size);
}

void ShadowScene::destroy(Bench& bench) {
    for (lc_light l : lights) check(lc_light_destroy(bench.ctx, l), "light destroy");
    lights.clear();
    target.reset();
}

lc_light ShadowScene::make_light(Bench& bench, glm::vec3 position, lc_probe shadow_probe, uint32_t map_size,
                                 uint32_t taps, float radius) {
    lc_light_desc d{};
    std::copy_n(glm::value_ptr(position), 3, d.position);
    d.shadow_probe = shadow_probe;
    d.softness = LC_DEFAULT_SOFTNESS;
    d.radius = radius;
    d.shadow_map_size = map_size;
    d.shadow_map_taps = taps;
    lc_light light{0};
    check(lc_light_create(bench.ctx, &d, &light), "lc_light_create");
    lights.push_back(light);  // destroyed with the scene
    return light;
}

Config ShadowScene::shadow_config(Bench& bench, const std::string& technique, const std::string& setting,
                                  lc_light light, uint32_t flags, std::vector<lc_shadow_caster> casters,
                                  const Truth* truth) {
    lc_context* ctx = bench.ctx;
    lc_draw_desc d = room_draw;
    d.light = light;
    d.shadows = flags;
    if (!casters.empty())
        check(lc_light_render_shadow_map(ctx, light, casters.data(), uint32_t(casters.size())), "shadow map");
    d.mesh = meshes[0];
    Config c;
    c.effect = "shadows";
    c.technique = technique;
    c.setting = setting;
    c.target = target.get();
    c.truth = truth;
    c.variants.push_back(lc::detail::variant_for(ctx, d));
    const Target* t = target.get();
    const std::vector<lc_mesh>* room_meshes = &meshes;
    c.frame = [ctx, d, light, casters, t, room_meshes]() mutable {
        if (!casters.empty())
            check(lc_light_render_shadow_map(ctx, light, casters.data(), uint32_t(casters.size())), "shadow map");
        t->begin();
        for (lc_mesh mesh : *room_meshes) {
            d.mesh = mesh;
            check(lc_draw(ctx, &d), "lc_draw");
        }
    };
    return c;
}

void shadows(Bench& bench, ShadowScene& scene) {
    const glm::vec3 light = scene.light_position;
    std::vector<Config> group;
    group.push_back(scene.shadow_config(bench, "shadow_map", "map=1024 pcf=4 room casters",
                                        scene.make_light(bench, light, {0}, 1024, 4), LC_SHADOWS_NO_CUBEMAP,
                                        scene.room_casters, &scene.room_truth));
    group.back().note = "baseline; the room's own meshes re-rendered into the map every frame";
    group.back().label = "SM 1024/4";
    const std::vector<uint32_t> map_sizes =
        bench.opt.quick ? std::vector<uint32_t>{1024} : std::vector<uint32_t>{512, 1024, 2048};
    for (uint32_t map : map_sizes)
        for (uint32_t taps : {1u, 4u, 16u}) {
            if (map == 1024 && taps == 4) continue;  // the baseline
            group.push_back(scene.shadow_config(
                bench, "shadow_map", "map=" + std::to_string(map) + " pcf=" + std::to_string(taps) + " room casters",
                scene.make_light(bench, light, {0}, map, taps), LC_SHADOWS_NO_CUBEMAP, scene.room_casters,
                &scene.room_truth));
            group.back().label = "SM " + std::to_string(map) + "/" + std::to_string(taps);
        }
    group.push_back(scene.shadow_config(bench, "cubemap_soft", "bake=256 filtered softness=1.5",
                                        scene.make_light(bench, light, scene.probe, 0, 0), 0, {}, &scene.room_truth));
    group.back().label = "cube 1.5";
    group.push_back(scene.shadow_config(bench, "cubemap_soft", "bake=256 filtered radius=0.25 (area-light rule)",
                                        scene.make_light(bench, light, scene.probe, 0, 0, ShadowScene::kLightRadius), 0,
                                        {}, &scene.room_truth));
    group.back().label = "cube r.25";
    group.back().note = "the light's radius as the truth's; no factor to tune";
    group.push_back(scene.shadow_config(
        bench, "cubemap+shadow_map", "bake=256 softness=1.5 + map=1024 pcf=4 sphere caster",
        scene.make_light(bench, light, scene.probe, 1024, 4), 0, {scene.sphere_caster}, &scene.sphere_truth));
    group.back().note = "static room from the cubemap, dynamic sphere from the map; truth includes the sphere";
    group.back().label = "cube+SM";
    for (Config& c : group) c.baseline = 0;
    bench.measure("shadows", group);
}

}  // namespace lc_bench
