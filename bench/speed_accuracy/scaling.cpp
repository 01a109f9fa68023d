// Scaling rows: frame time against the output resolution (the textured
// room's mirrors), the number of lit passes and the caster's triangle count
// (the shadow room).
#include "groups.h"

namespace lc_bench {

// The mirrors at growing output resolution: infinite, box, oriented box
// (the room's box as an LC_PROXY_OBB with no turn, for the OBB code's cost)
// and sphere (the sphere through the room's corners, for the sphere code's).
void scaling_resolution(Bench& bench, const TexturedRoom& scene) {
    lc_context* ctx = bench.ctx;
    lc_mesh floor_mesh{0}, ball_mesh{0};
    check(lc_test::create_module_mesh(ctx, scene.floor, &floor_mesh), "floor mesh");
    check(lc_test::create_module_mesh(ctx, scene.ball, &ball_mesh), "sphere mesh");
    const std::vector<uint32_t> sizes =
        bench.opt.quick ? std::vector<uint32_t>{256, 512, 1024} : std::vector<uint32_t>{256, 512, 1024, 2048};
    std::vector<std::unique_ptr<Target>> targets;
    std::vector<Config> group;
    for (uint32_t s : sizes) {
        targets.push_back(std::make_unique<Target>(s));
        const Target* t = targets.back().get();
        const lc_probe probes[4] = {scene.main_infinite, scene.main_box, scene.main_obb, scene.main_sphere};
        const char* const names[4] = {"infinite", "local_box", "local_obb", "local_sphere"};
        const int infinite = int(group.size());  // this size's infinite row, every row's baseline
        for (int local = 0; local < 4; ++local) {
            lc_draw_desc d = camera_draw(scene.reflection_camera);
            d.material.reflectivity = 1.0f;
            d.material.environment = probes[local];
            Config c;
            c.effect = "scaling_resolution";
            c.technique = names[local];
            c.setting = "output=" + std::to_string(s) + " cube=" + std::to_string(kMainCubemap);
            c.baseline = infinite;  // the infinite cubemap at the same resolution
            if (local == 3) c.note = "cost only: a sphere is the wrong proxy for this box room";
            d.mesh = floor_mesh;
            c.variants.push_back(lc::detail::variant_for(ctx, d));  // its static cost in the report
            c.frame = mirrors_frame(ctx, d, t, floor_mesh, ball_mesh);
            group.push_back(c);
        }
        if (s != 1024) continue;
        // Blending 1 to 4 probes at 1024^2 (the targets table's row is 4),
        // then 2 and 4 through LC_BLEND_SHAPES (blend_rows says what they are).
        for (int row = 0; row < LC_MAX_BLENDED_PROBES + 2; ++row) {
            const bool turned = row >= LC_MAX_BLENDED_PROBES;
            const int count = turned ? 2 * (row - LC_MAX_BLENDED_PROBES + 1) : row + 1;
            lc_draw_desc d = camera_draw(scene.reflection_camera);
            d.material.reflectivity = 1.0f;
            blend_first(scene, count, &d, turned);
            Config c;
            c.effect = "scaling_resolution";
            c.technique =
                "blend_" + std::to_string(count) + (count == 1 ? "probe" : "probes") + (turned ? "_shapes" : "");
            c.setting = "output=" + std::to_string(s) + " cube=" + std::to_string(kMainCubemap);
            c.baseline = infinite;
            d.mesh = floor_mesh;
            c.variants.push_back(lc::detail::variant_for(ctx, d));
            c.frame = mirrors_frame(ctx, d, t, floor_mesh, ball_mesh);
            group.push_back(c);
        }
    }
    bench.measure("output resolution", group);
    check(lc_mesh_destroy(ctx, floor_mesh), "mesh destroy");
    check(lc_mesh_destroy(ctx, ball_mesh), "mesh destroy");
}

// N lit, cubemap-shadowed passes over the room, one light each.
void scaling_draws(Bench& bench, ShadowScene& scene) {
    lc_context* ctx = bench.ctx;
    const glm::vec3 positions[8] = {{5.0f, 3.5f, 0.5f}, {4.5f, 3.0f, -1.5f}, {6.0f, 4.5f, 1.2f}, {5.5f, 3.2f, -0.8f},
                                    {4.8f, 4.0f, 1.0f}, {6.5f, 3.8f, -0.2f}, {5.2f, 2.8f, 0.0f}, {4.6f, 3.6f, -1.0f}};
    std::vector<lc_light> pass_lights;
    for (const glm::vec3& p : positions) pass_lights.push_back(scene.make_light(bench, p, scene.probe, 0, 0));
    const Target* t = scene.target.get();
    const std::vector<lc_mesh>* meshes = &scene.meshes;
    std::vector<Config> group;
    for (int n : {1, 2, 4, 8}) {
        lc_draw_desc d = scene.room_draw;
        d.light = pass_lights[0];
        d.mesh = scene.meshes[0];
        Config c;
        c.effect = "scaling_draws";
        c.technique = "cubemap_soft";
        c.setting = "lit_passes=" + std::to_string(n) + " draws=" + std::to_string(n * int(scene.meshes.size()));
        c.baseline = 0;
        c.variants.push_back(lc::detail::variant_for(ctx, d));
        c.frame = [ctx, d, n, t, meshes, pass_lights]() mutable {
            t->begin();
            for (int i = 0; i < n; ++i) {
                d.light = pass_lights[size_t(i)];
                for (lc_mesh mesh : *meshes) {
                    d.mesh = mesh;
                    check(lc_draw(ctx, &d), "lc_draw");
                }
            }
        };
        group.push_back(c);
    }
    bench.measure("lit draws", group);
}

// One sphere caster of growing tessellation through the shadow map, plus the lit room.
void scaling_casters(Bench& bench, ShadowScene& scene) {
    std::vector<Config> group;
    std::vector<lc_mesh> tessellated;
    const lc_light map_light = scene.make_light(bench, scene.light_position, {0}, 1024, 4);
    for (int n : {16, 32, 64, 128, 160}) {
        const lc_ref::Mesh m = lc_test::sphere(glm::vec3(0.0f), 1.0f, n, n);
        lc_mesh mesh{0};
        check(lc_test::create_module_mesh(bench.ctx, m, &mesh), "caster");
        tessellated.push_back(mesh);
        lc_shadow_caster caster = scene.sphere_caster;
        caster.mesh = mesh;
        Config c = scene.shadow_config(bench, "shadow_map", "", map_light, LC_SHADOWS_NO_CUBEMAP, {caster}, nullptr);
        c.effect = "scaling_casters";
        c.setting = "map=1024 pcf=4 caster_triangles=" + std::to_string(m.indices.size() / 3);
        c.baseline = 0;
        group.push_back(c);
    }
    bench.measure("caster triangles", group);
    for (lc_mesh m : tessellated) check(lc_mesh_destroy(bench.ctx, m), "mesh destroy");
}

}  // namespace lc_bench
