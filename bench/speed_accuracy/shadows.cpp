// Shadow rows (the room with windows): cubemap soft shadows by softness and
// by light radius against runtime shadow maps by size and PCF, cached or
// re-rendered, and the two combined; then the room furnished. The scene is
// shared with the draw-count and caster sweeps (scaling.cpp).
#include <cmath>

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
        lc_mesh fine{0};
        check(lc_test::create_module_mesh(ctx, lc_test::subdivided(m, kFineCells), &fine), "fine room mesh");
        fine_meshes.push_back(fine);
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
                                 uint32_t taps, float radius, uint32_t lod) {
    lc_light_desc d{};
    std::copy_n(glm::value_ptr(position), 3, d.position);
    d.shadow_probe = shadow_probe;
    d.softness = LC_DEFAULT_SOFTNESS;
    d.radius = radius;
    d.shadow_map_size = map_size;
    d.shadow_map_taps = taps;
    d.shadow_lod = lod;
    lc_light light{0};
    check(lc_light_create(bench.ctx, &d, &light), "lc_light_create");
    lights.push_back(light);  // destroyed with the scene
    return light;
}

Config ShadowScene::shadow_config(Bench& bench, const std::string& technique, const std::string& setting,
                                  lc_light light, uint32_t flags, std::vector<lc_shadow_caster> casters,
                                  const Truth* truth, ShadowDraws draws) {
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
    const std::vector<lc_mesh>* room_meshes = draws.meshes ? draws.meshes : &meshes;
    const bool cached = draws.cached;
    c.frame = [ctx, d, light, casters, t, room_meshes, cached]() mutable {
        if (!casters.empty() && !cached)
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
    // A static light: its map rendered once, at setup; the frame only draws.
    for (uint32_t taps : {4u, 16u}) {
        group.push_back(scene.shadow_config(bench, "shadow_map", "map=1024 pcf=" + std::to_string(taps) + " cached",
                                            scene.make_light(bench, light, {0}, 1024, taps), LC_SHADOWS_NO_CUBEMAP,
                                            scene.room_casters, &scene.room_truth, {nullptr, true}));
        group.back().label = "SM 1024/" + std::to_string(taps) + " cached";
        group.back().note = "static light and casters: the map rendered once at setup, not per frame";
    }
    group.push_back(scene.shadow_config(bench, "cubemap_soft", "bake=256 filtered softness=1.5",
                                        scene.make_light(bench, light, scene.probe, 0, 0), 0, {}, &scene.room_truth));
    group.back().label = "cube 1.5";
    group.push_back(scene.shadow_config(bench, "cubemap_soft", "bake=256 filtered radius=0.25 (area-light rule)",
                                        scene.make_light(bench, light, scene.probe, 0, 0, ShadowScene::kLightRadius), 0,
                                        {}, &scene.room_truth));
    group.back().label = "cube r.25";
    group.back().note = "the light's radius as the truth's; no factor to tune";
    // The LOD per vertex (lc_light_desc.shadow_lod), on the room's own large
    // quads (the floor is 2 triangles) and on the room tessellated; the
    // tessellated rows are also given against per fragment on the same mesh.
    group.push_back(scene.shadow_config(
        bench, "cubemap_soft", "bake=256 filtered radius=0.25 lod per vertex",
        scene.make_light(bench, light, scene.probe, 0, 0, ShadowScene::kLightRadius, LC_SHADOW_LOD_PER_VERTEX), 0, {},
        &scene.room_truth));
    group.back().label = "cube r.25 pv";
    group.back().note = "on the room's 2-triangle walls and floor: the interpolated LOD is far off";
    group.push_back(scene.shadow_config(
        bench, "cubemap_soft", "bake=256 filtered radius=0.25 nearest level",
        scene.make_light(bench, light, scene.probe, 0, 0, ShadowScene::kLightRadius, LC_SHADOW_LOD_NEAREST_LEVEL), 0,
        {}, &scene.room_truth));
    group.back().label = "cube r.25 nl";
    group.back().note = "one mip level read instead of two (LC_SHADOW_LOD_NEAREST_LEVEL)";
    const std::string cells = std::to_string(ShadowScene::kFineCells);
    const int fine = int(group.size());
    const uint32_t pv = LC_SHADOW_LOD_PER_VERTEX, nl = LC_SHADOW_LOD_NEAREST_LEVEL;
    for (uint32_t lod : {0u, pv, pv | nl}) {
        const std::string how = lod == 0 ? "" : lod == pv ? " lod per vertex" : " lod per vertex nearest level";
        group.push_back(scene.shadow_config(
            bench, "cubemap_soft", "bake=256 filtered radius=0.25 room " + cells + "x" + cells + how,
            scene.make_light(bench, light, scene.probe, 0, 0, ShadowScene::kLightRadius, lod), 0, {}, &scene.room_truth,
            {&scene.fine_meshes, false}));
        group.back().label = "cube r.25 " + cells + "x" + cells + (lod == 0 ? "" : lod == pv ? " pv" : " pv nl");
        if (lod) group.back().also_vs = fine;
    }
    group[size_t(fine)].note = "every wall and the floor as " + cells + "x" + cells + " quads (1 m cells)";
    group.push_back(scene.shadow_config(
        bench, "cubemap+shadow_map", "bake=256 softness=1.5 + map=1024 pcf=4 sphere caster",
        scene.make_light(bench, light, scene.probe, 1024, 4), 0, {scene.sphere_caster}, &scene.sphere_truth));
    group.back().note = "static room from the cubemap, dynamic sphere from the map; truth includes the sphere";
    group.back().label = "cube+SM";
    for (Config& c : group) c.baseline = 0;
    bench.measure("shadows", group);
}

namespace {

// A closed axis-aligned box, outward faces, flat normals.
void add_box(lc_ref::Mesh* m, glm::vec3 lo, glm::vec3 hi) {
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            glm::vec3 n(0.0f);
            n[axis] = side ? 1.0f : -1.0f;
            const auto base = uint32_t(m->positions.size());
            for (int k = 0; k < 4; ++k) {
                glm::vec3 p;
                p[axis] = side ? hi[axis] : lo[axis];
                p[u] = (k == 1 || k == 2) ? hi[u] : lo[u];
                p[v] = (k >= 2) ? hi[v] : lo[v];
                m->positions.push_back(p);
                m->normals.push_back(n);
            }
            // (u, v, axis) is right-handed: counter-clockwise seen from +axis.
            if (side)
                m->indices.insert(m->indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
            else
                m->indices.insert(m->indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
        }
}

// A closed vertical cylinder (a chair or table leg) of `segments` around and
// `rings` bands up, caps included.
void add_cylinder(lc_ref::Mesh* m, glm::vec3 bottom, float radius, float height, int segments, int rings) {
    const float pi = 3.14159265358979f;
    const auto base = uint32_t(m->positions.size());
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const float a = 2.0f * pi * float(s) / float(segments);
            const glm::vec3 n(std::cos(a), 0.0f, -std::sin(a));
            m->positions.push_back(bottom + radius * n + glm::vec3(0.0f, height * float(r) / float(rings), 0.0f));
            m->normals.push_back(n);
        }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const uint32_t a = base + uint32_t(r * segments + s),
                           b = base + uint32_t(r * segments + (s + 1) % segments);
            m->indices.insert(m->indices.end(),
                              {a, b, b + uint32_t(segments), a, b + uint32_t(segments), a + uint32_t(segments)});
        }
    for (int cap = 0; cap < 2; ++cap) {  // fans around a centre vertex, facing down then up
        const glm::vec3 n(0.0f, cap ? 1.0f : -1.0f, 0.0f);
        const auto centre = uint32_t(m->positions.size());
        m->positions.push_back(bottom + glm::vec3(0.0f, cap ? height : 0.0f, 0.0f));
        m->normals.push_back(n);
        for (int s = 0; s < segments; ++s) {
            m->positions.push_back(m->positions[base + uint32_t(cap * rings * segments + s)]);
            m->normals.push_back(n);
        }
        for (int s = 0; s < segments; ++s) {
            const uint32_t a = centre + 1 + uint32_t(s), b = centre + 1 + uint32_t((s + 1) % segments);
            if (cap)
                m->indices.insert(m->indices.end(), {centre, a, b});
            else
                m->indices.insert(m->indices.end(), {centre, b, a});
        }
    }
}

// Four legs under a box top: a table or a chair seat.
void add_legged_top(lc_ref::Mesh* m, glm::vec3 centre, glm::vec2 half, float height, float thickness,
                    float leg_radius) {
    add_box(m, centre + glm::vec3(-half.x, height - thickness, -half.y), centre + glm::vec3(half.x, height, half.y));
    for (int i = 0; i < 4; ++i) {
        const glm::vec2 corner((i & 1) ? half.x - 2.0f * leg_radius : -half.x + 2.0f * leg_radius,
                               (i & 2) ? half.y - 2.0f * leg_radius : -half.y + 2.0f * leg_radius);
        add_cylinder(m, centre + glm::vec3(corner.x, 0.0f, corner.y), leg_radius, height - thickness, 64, 8);
    }
}

// Two tables with four chairs each, a ball on each table: one mesh per piece.
std::vector<lc_ref::Mesh> furniture() {
    std::vector<lc_ref::Mesh> pieces;
    for (float z : {-0.8f, 0.8f}) {
        const glm::vec3 table(-0.3f, 0.0f, z);
        lc_ref::Mesh t;
        add_legged_top(&t, table, {0.5f, 0.35f}, 0.75f, 0.04f, 0.03f);
        pieces.push_back(std::move(t));
        pieces.push_back(lc_test::sphere(table + glm::vec3(0.15f, 0.87f, 0.0f), 0.12f, 48, 64));
        for (int c = 0; c < 4; ++c) {
            const float side = (c & 1) ? 1.0f : -1.0f;  // either long side of the table
            const glm::vec3 seat = table + glm::vec3((c & 2) ? 0.22f : -0.22f, 0.0f, side * 0.5f);
            lc_ref::Mesh chair;
            add_legged_top(&chair, seat, {0.2f, 0.2f}, 0.45f, 0.04f, 0.02f);
            add_box(&chair, seat + glm::vec3(-0.2f, 0.45f, side * 0.17f), seat + glm::vec3(0.2f, 0.95f, side * 0.2f));
            pieces.push_back(std::move(chair));
        }
    }
    return pieces;
}

}  // namespace

void shadows_furnished(Bench& bench, ShadowScene& scene) {
    lc_context* ctx = bench.ctx;
    const std::vector<lc_ref::Mesh> pieces = furniture();
    lc_ref::Scene truth_scene;
    for (const lc_ref::Mesh& m : lc_test::shadow_room_meshes(scene.room)) truth_scene.add_mesh(m);
    std::vector<lc_mesh> all = scene.meshes;  // what every frame draws: room, then furniture
    std::vector<lc_shadow_caster> furniture_casters, all_casters = scene.room_casters;
    size_t triangles = 0;
    for (const lc_ref::Mesh& m : pieces) {
        lc_mesh mesh{0};
        check(lc_test::create_module_mesh(ctx, m, &mesh), "furniture mesh");
        all.push_back(mesh);
        lc_shadow_caster caster{};
        caster.mesh = mesh;
        furniture_casters.push_back(caster);
        all_casters.push_back(caster);
        truth_scene.add_mesh(m);
        triangles += m.indices.size() / 3;
    }
    truth_scene.commit();
    const int samples = bench.opt.quick ? 16 : 64;
    progress("tracing the furnished room's truth (%zu furniture triangles, %d light samples) at %u^2", triangles,
             samples, bench.size);
    Truth truth =
        light_truth(lc_ref::trace_light(truth_scene, truth_scene, lc_test::reference_view(scene.camera, bench.size),
                                        lc_ref::Light{scene.light_position, ShadowScene::kLightRadius, samples}));

    const glm::vec3 light = scene.light_position;
    const std::string furnished = " furnished " + std::to_string(triangles / 1000) + "k";
    std::vector<Config> group;
    group.push_back(scene.shadow_config(bench, "shadow_map", "map=1024 pcf=4" + furnished + " room+furniture casters",
                                        scene.make_light(bench, light, {0}, 1024, 4), LC_SHADOWS_NO_CUBEMAP,
                                        all_casters, &truth, {&all, false}));
    group.back().note =
        "baseline of the furnished rows: the map alone shadows room and furniture, re-rendered per frame; "
        "their truth traced with " +
        std::to_string(samples) + " light samples (the empty room's: 256)";
    group.back().label = "SM 1024/4 furn.";
    group.push_back(scene.shadow_config(bench, "shadow_map", "map=1024 pcf=16" + furnished + " room+furniture casters",
                                        scene.make_light(bench, light, {0}, 1024, 16), LC_SHADOWS_NO_CUBEMAP,
                                        all_casters, &truth, {&all, false}));
    group.back().label = "SM 1024/16 furn.";
    group.push_back(scene.shadow_config(bench, "shadow_map", "map=1024 pcf=4 cached" + furnished,
                                        scene.make_light(bench, light, {0}, 1024, 4), LC_SHADOWS_NO_CUBEMAP,
                                        all_casters, &truth, {&all, true}));
    group.back().label = "SM 1024/4 cached furn.";
    group.back().note = "static light: the map of room and furniture rendered once at setup";
    group.push_back(scene.shadow_config(bench, "cubemap+shadow_map",
                                        "bake=256 radius=0.25 + map=1024 pcf=4" + furnished + " furniture casters",
                                        scene.make_light(bench, light, scene.probe, 1024, 4, ShadowScene::kLightRadius),
                                        0, furniture_casters, &truth, {&all, false}));
    group.back().label = "cube+SM furn.";
    group.back().note =
        "the room's shadows from the cubemap (baked without the furniture), the furniture's from the map";
    group.push_back(scene.shadow_config(
        bench, "cubemap+shadow_map",
        "bake=256 radius=0.25 lod per vertex + map=1024 pcf=4" + furnished + " furniture casters",
        scene.make_light(bench, light, scene.probe, 1024, 4, ShadowScene::kLightRadius, LC_SHADOW_LOD_PER_VERTEX), 0,
        furniture_casters, &truth, {&all, false}));
    group.back().label = "cube pv+SM furn.";
    group.back().note = "as above, the cubemap's LOD per vertex (the furniture is finely tessellated; the room is not)";
    group.push_back(scene.shadow_config(
        bench, "cubemap+shadow_map", "bake=256 radius=0.25 + map=1024 pcf=4 cached" + furnished + " furniture casters",
        scene.make_light(bench, light, scene.probe, 1024, 4, ShadowScene::kLightRadius), 0, furniture_casters, &truth,
        {&all, true}));
    group.back().label = "cube+SM cached furn.";
    group.back().note =
        "static light and furniture: the furniture's map rendered once; compare with the cached map alone";
    for (Config& c : group) {
        c.baseline = 0;
        c.plot = OnPlot::kPoint;  // another frame than the empty room's: not on its front
    }
    bench.measure("shadows furnished", group);
}

}  // namespace lc_bench
