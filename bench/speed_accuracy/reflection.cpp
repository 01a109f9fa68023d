// Reflection rows (the textured room): the mirrors by cubemap size, sharp and
// rough (the plain level and distance-based), infinite against box; then
// per-vertex correction mesh by mesh; then the round room, sphere probe
// against boxes.
#include <algorithm>
#include <chrono>

#include "groups.h"

namespace lc_bench {

void TexturedRoom::create(Bench& bench) {
    lc_test::add_room_walls(room, &environment);
    floor = lc_test::floor_mirror(room);
    ball = lc_test::sphere(centre, ball_radius);
    check(lc_test::create_module_mesh(bench.ctx, floor, &floor_mesh), "floor mesh");
    check(lc_test::create_module_mesh(bench.ctx, ball, &ball_mesh), "sphere mesh");
    target = std::make_unique<Target>(bench.size);
}

void TexturedRoom::destroy(Bench& bench) {
    check(lc_mesh_destroy(bench.ctx, floor_mesh), "mesh destroy");
    check(lc_mesh_destroy(bench.ctx, ball_mesh), "mesh destroy");
    target.reset();
}

void main_probes(Bench& bench, TexturedRoom& scene) {
    progress("tracing the room into a %d^2 cubemap", kMainCubemap);
    const auto faces = lc_ref::render_cubemap(scene.environment, scene.room.capture, kMainCubemap, 2);
    const lc_cubemap sharp = cubemap_from_faces(bench.ctx, faces, kMainCubemap, LC_MIPS_NONE);
    check(lc_test::create_room_probe(bench.ctx, scene.room, sharp, false, &scene.main_infinite), "probe");
    check(lc_test::create_room_probe(bench.ctx, scene.room, sharp, true, &scene.main_box), "probe");
}

namespace {

// Per-vertex correction mesh by mesh, in the views tests/gl/reflection_test
// measures it from: the mirror sphere, and the floor mirror (about 4 m x 4 m)
// as 2 triangles and cut finer, down to the chess-room demo's floor cells
// (8 m / 48 = 0.167 m, so 24x24 here) and past them.
void per_vertex_reflection(Bench& bench, const TexturedRoom& scene) {
    const uint32_t size = bench.size;
    lc_material mirror{};
    mirror.reflectivity = 1.0f;
    const lc_ref::SecondaryRay reflection{lc_ref::SecondaryRay::Kind::kReflection};
    auto truth_of = [&](const lc_ref::Mesh& mesh, const lc_test::Camera& camera) {
        lc_ref::Scene surface;
        surface.add_mesh(mesh);
        surface.commit();
        return make_truth(lc_ref::trace(surface, scene.environment, lc_test::reference_view(camera, size), reflection),
                          size);
    };
    progress("tracing the per-vertex reflection truths at %u^2", size);
    const lc_test::Camera ball_view{{-1.5f, 1.5f, 1.6f}, scene.centre, 45.0f};
    const Truth ball_truth = truth_of(scene.ball, ball_view);
    correction_rows(bench, "reflection", "sphere 48x96", "sphere", scene.ball, mirror, ball_view, ball_truth,
                    scene.main_infinite, scene.main_box, scene.target.get());

    const lc_test::Camera floor_view{{0.5f, 1.6f, 1.5f}, {0.3f, 0.0f, -1.0f}};
    const Truth floor_truth = truth_of(scene.floor, floor_view);  // the same plane however it is cut
    correction_rows(bench, "reflection", "floor 2 triangles", "2 tri", scene.floor, mirror, floor_view, floor_truth,
                    scene.main_infinite, scene.main_box, scene.target.get());
    for (int n : {8, 24, 32, 64}) {
        const std::string cut = std::to_string(n) + "x" + std::to_string(n);
        correction_rows(bench, "reflection", "floor " + cut + " quads" + (n == 24 ? " (demo density)" : ""),
                        cut + (n == 24 ? " demo" : ""), lc_test::subdivided(scene.floor, n), mirror, floor_view,
                        floor_truth, scene.main_infinite, scene.main_box, scene.target.get());
    }
}

// The room split into `nx` x `nz` cells along x and z, each the influence
// of a copy of the room's box probe: overlapping their neighbours by
// kOverlap, across which they blend.
void create_blend_set(lc_context* ctx, lc_cubemap cubemap, int nx, int nz, lc_influence_shape shape,
                      TexturedRoom* scene, std::vector<lc_probe>* out) {
    constexpr float kOverlap = 1.0f;
    const glm::vec3 lo = scene->room.box_min, hi = scene->room.box_max;
    for (int i = 0; i < nx; ++i)
        for (int k = 0; k < nz; ++k) {
            lc_probe_desc d{};
            d.cubemap = cubemap;
            d.proxy = LC_PROXY_BOX;
            std::copy_n(&scene->room.capture.x, 3, d.position);
            std::copy_n(&lo.x, 3, d.box_min);
            std::copy_n(&hi.x, 3, d.box_max);
            d.influence.shape = shape;
            d.influence.interior = 1;
            const int cell[3] = {i, 0, k}, cells[3] = {nx, 1, nz};
            for (int axis = 0; axis < 3; ++axis) {
                const float width = (hi[axis] - lo[axis]) / float(cells[axis]);
                const bool inner_low = cell[axis] > 0, inner_high = cell[axis] < cells[axis] - 1;
                d.influence.box_min[axis] = lo[axis] + width * float(cell[axis]) - (inner_low ? 0.5f * kOverlap : 0.0f);
                d.influence.box_max[axis] =
                    lo[axis] + width * float(cell[axis] + 1) + (inner_high ? 0.5f * kOverlap : 0.0f);
                d.influence.blend_distance[2 * axis] = inner_low ? kOverlap : 0.0f;
                d.influence.blend_distance[2 * axis + 1] = inner_high ? kOverlap : 0.0f;
            }
            d.label = "room cell";
            lc_probe probe{0};
            check(lc_probe_create(ctx, &d, &probe), "probe");
            out->push_back(probe);
        }
}

void create_blend_sets(lc_context* ctx, lc_cubemap cubemap, TexturedRoom* scene) {
    for (lc_influence_shape shape : {LC_INFLUENCE_BOX, LC_INFLUENCE_OBB}) {
        std::vector<lc_probe>* sets = shape == LC_INFLUENCE_BOX ? scene->blend_sets : scene->turned_blend_sets;
        for (int n = 1; n <= 3; ++n) create_blend_set(ctx, cubemap, n, 1, shape, scene, &sets[n - 1]);
        create_blend_set(ctx, cubemap, 2, 2, shape, scene, &sets[3]);
    }
}

// Blending 1 to 4 probes (LC_BLENDING_INFLUENCES) in the main view: copies
// of the room's box probe, so the error is the box's and the cost is the
// blending's.
// Appended to the main cubemap's group, whose row 1 is the sharp box.
void blend_rows(lc_context* ctx, const TexturedRoom& scene, std::vector<Config>* group) {
    const Config box = (*group)[1];
    const lc_mesh floor_mesh = scene.floor_mesh, ball_mesh = scene.ball_mesh;
    for (int row = 0; row < LC_MAX_BLENDED_PROBES + 2; ++row) {
        // Rows 0-3: 1 to 4 box cells; then 2 and 4 of the turned cells (LC_BLEND_SHAPES).
        const bool turned = row >= LC_MAX_BLENDED_PROBES;
        const int count = turned ? 2 * (row - LC_MAX_BLENDED_PROBES + 1) : row + 1;
        lc_draw_desc d = camera_draw(scene.reflection_camera);
        d.material.reflectivity = 1.0f;
        blend_first(scene, count, &d, turned);
        Config c;
        c.effect = box.effect;
        c.technique = "blend_" + std::to_string(count) + (count == 1 ? "probe" : "probes") + (turned ? "_shapes" : "");
        c.setting = "cube=" + std::to_string(kMainCubemap) +
                    (count == 4 ? " 2x2 cells" : " " + std::to_string(count) + " cells");
        c.label = "blend " + std::to_string(count) + (turned ? " shapes" : "");
        c.note = count == 1 ? "one cell, the whole room: the floor lies inside it, so the draw reads the probe alone "
                              "(the plain box variant, no blending code)"
                 : turned   ? "the cells' influences as LC_INFLUENCE_OBB at no turn: the same image through the "
                              "LC_BLEND_SHAPES variant (per-slot turn and shape choice)"
                            : "the room in cells overlapping by 1 m, a copy of its box probe each: the box's error, "
                              "the blending's cost";
        c.target = box.target;
        c.truth = box.truth;
        c.baseline = 0;  // the infinite cubemap
        d.mesh = floor_mesh;
        c.variants.push_back(lc::detail::variant_for(ctx, d));
        const Target* target = box.target;
        c.frame = mirrors_frame(ctx, d, target, floor_mesh, ball_mesh);
        group->push_back(c);
    }
}

// The round room of tests/gl/sphere_reflection_test (the inside of a
// textured sphere, seen from off its centre): its mirror floor and a mirror
// sphere with the sphere probe, the boxes one would try instead (the one
// enclosing the sphere, the cube inscribed in it) and the infinite cubemap.
// Another view than the room's: points on the plot, not the front.
void round_room_reflection(Bench& bench, const Target& target) {
    lc_context* ctx = bench.ctx;
    const uint32_t size = bench.size;
    const lc_test::Dome dome;
    lc_ref::Scene environment;
    lc_test::add_dome_walls(dome, &environment);
    progress("tracing the round room into a %d^2 cubemap, and its truth at %u^2", kMainCubemap, size);
    const lc_cubemap cubemap = cubemap_from_faces(
        ctx, lc_ref::render_cubemap(environment, dome.capture, kMainCubemap, 2), kMainCubemap, LC_MIPS_NONE);
    const lc_ref::Mesh floor = lc_test::dome_floor_mirror(dome);
    const lc_ref::Mesh ball = lc_test::sphere({-0.6f, 1.3f, 0.5f}, 0.55f);
    const lc_test::Camera camera{{0.4f, 2.2f, 1.9f}, {-0.2f, 0.7f, -0.3f}, 60.0f};
    lc_ref::Scene mirrors;
    mirrors.add_mesh(floor);
    mirrors.add_mesh(ball);
    mirrors.commit();
    const Truth truth = make_truth(lc_ref::trace(mirrors, environment, lc_test::reference_view(camera, size),
                                                 {lc_ref::SecondaryRay::Kind::kReflection}),
                                   size);
    lc_mesh floor_mesh{0}, ball_mesh{0};
    check(lc_test::create_module_mesh(ctx, floor, &floor_mesh), "floor mesh");
    check(lc_test::create_module_mesh(ctx, ball, &ball_mesh), "sphere mesh");

    struct Kind {
        const char *technique, *setting, *label;
        lc_proxy proxy;
        float half;  // the box's half-extent
    };
    const Kind kinds[] = {
        {"infinite", "round room cube=256", "dome inf", LC_PROXY_INFINITE, 0.0f},
        {"local_box", "round room cube=256 enclosing box", "dome box", LC_PROXY_BOX, dome.radius},
        {"local_box", "round room cube=256 inscribed cube", "dome cube", LC_PROXY_BOX, dome.radius / std::sqrt(3.0f)},
        {"local_sphere", "round room cube=256", "dome sph", LC_PROXY_SPHERE, 0.0f}};
    std::vector<lc_probe> probes;
    std::vector<Config> group;
    for (const Kind& kind : kinds) {
        lc_probe_desc p{};
        p.cubemap = cubemap;
        p.proxy = kind.proxy;
        p.label = kind.label;
        std::copy_n(&dome.capture.x, 3, p.position);
        const glm::vec3 lo = dome.centre - glm::vec3(kind.half), hi = dome.centre + glm::vec3(kind.half);
        std::copy_n(&lo.x, 3, p.box_min);
        std::copy_n(&hi.x, 3, p.box_max);
        std::copy_n(&dome.centre.x, 3, p.sphere_center);
        p.sphere_radius = dome.radius;
        probes.push_back({});
        check(lc_probe_create(ctx, &p, &probes.back()), "probe");
        lc_draw_desc d = camera_draw(camera);
        d.material.reflectivity = 1.0f;
        d.material.environment = probes.back();
        Config c;
        c.effect = "reflection";
        c.technique = kind.technique;
        c.setting = kind.setting;
        c.label = kind.label;
        c.plot = OnPlot::kPoint;
        c.target = &target;
        c.truth = &truth;
        c.baseline = 0;  // the infinite cubemap
        d.mesh = floor_mesh;
        c.variants.push_back(lc::detail::variant_for(ctx, d));
        c.frame = mirrors_frame(ctx, d, &target, floor_mesh, ball_mesh);
        group.push_back(c);
    }
    bench.measure("round room", group);
    for (lc_probe probe : probes) check(lc_probe_destroy(ctx, probe), "probe destroy");
    check(lc_mesh_destroy(ctx, floor_mesh), "mesh destroy");
    check(lc_mesh_destroy(ctx, ball_mesh), "mesh destroy");
    check(lc_cubemap_destroy(ctx, cubemap), "cubemap destroy");
}

}  // namespace

std::function<void()> mirrors_frame(lc_context* ctx, const lc_draw_desc& desc, const Target* target, lc_mesh floor,
                                    lc_mesh ball) {
    return [ctx, d = desc, target, floor, ball]() mutable {
        target->begin();
        d.mesh = floor;
        check(lc_draw(ctx, &d), "lc_draw");
        d.mesh = ball;
        check(lc_draw(ctx, &d), "lc_draw");
    };
}

void blend_first(const TexturedRoom& scene, int count, lc_draw_desc* d, bool turned) {
    d->material.blending = LC_BLENDING_INFLUENCES;
    d->material.environment = lc_probe{0};  // interior probes: no fallback
    const std::vector<lc_probe>& set = (turned ? scene.turned_blend_sets : scene.blend_sets)[count - 1];
    for (int k = 0; k < LC_MAX_BLENDED_PROBES; ++k)
        d->blend_probes[k] = k < int(set.size()) ? set[size_t(k)] : lc_probe{0};
}

// Only the per-vertex row is plotted, as a point off the front: its view is
// not the plot's main one. Per fragment's ratio is to infinite; per vertex's
// to per fragment, with the ratio to infinite in the note.
void correction_rows(Bench& bench, const std::string& effect, const std::string& surface, const std::string& label,
                     const lc_ref::Mesh& mesh, const lc_material& material, const lc_test::Camera& camera,
                     const Truth& truth, lc_probe infinite, lc_probe box, const Target* target) {
    lc_mesh module_mesh{0};
    check(lc_test::create_module_mesh(bench.ctx, mesh, &module_mesh), "mesh");
    std::vector<Config> group;
    const char* techniques[] = {"infinite", "local_box", "local_box per_vertex"};
    const char* prefixes[] = {"inf ", "pf ", "pv "};
    for (int k = 0; k < 3; ++k) {
        lc_draw_desc d = camera_draw(camera);
        d.mesh = module_mesh;
        d.material = material;
        d.material.environment = k == 0 ? infinite : box;
        d.material.correction = k == 2 ? LC_CORRECTION_PER_VERTEX : LC_CORRECTION_PER_FRAGMENT;
        Config c = bench.draw_config(effect, d, target, &truth);
        c.technique = techniques[k];
        c.setting = "cube=" + std::to_string(kMainCubemap) + " " + surface;
        c.label = prefixes[k] + label;
        c.plot = k == 2 ? OnPlot::kPoint : OnPlot::kNone;
        c.baseline = k == 2 ? 1 : 0;
        c.also_vs = k == 2 ? 0 : -1;
        group.push_back(c);
    }
    bench.measure(effect + " " + surface, group);
    check(lc_mesh_destroy(bench.ctx, module_mesh), "mesh destroy");
}

void reflection(Bench& bench, TexturedRoom& scene) {
    lc_context* ctx = bench.ctx;
    const uint32_t size = bench.size;

    // A mirror floor and a mirror sphere, seen together.
    lc_ref::Scene mirrors;
    mirrors.add_mesh(scene.floor);
    mirrors.add_mesh(scene.ball);
    mirrors.commit();
    progress("tracing the reflection truth at %u^2", size);
    const Truth reflection_truth =
        make_truth(lc_ref::trace(mirrors, scene.environment, lc_test::reference_view(scene.reflection_camera, size),
                                 {lc_ref::SecondaryRay::Kind::kReflection}),
                   size);

    // The rough rows' truth: the GGX lobe of roughness 0.3 (trace_glossy), two
    // independent halves of kGlossySamples / 2 directions, averaged; their
    // difference measures its noise, which the rows' note states.
    constexpr float kRoughness = 0.3f;
    constexpr int kGlossySamples = 256;
    progress("tracing the roughness-%.1f GGX truth at %u^2, %d samples", double(kRoughness), size, kGlossySamples);
    const lc_test::Camera& camera = scene.reflection_camera;
    const lc_ref::Image half_a = lc_ref::trace_glossy(mirrors, scene.environment, lc_test::reference_view(camera, size),
                                                      {kRoughness, kGlossySamples / 2, 1});
    const lc_ref::Image half_b = lc_ref::trace_glossy(mirrors, scene.environment, lc_test::reference_view(camera, size),
                                                      {kRoughness, kGlossySamples / 2, 2});
    lc_ref::Image glossy = half_a;
    double noise_sum = 0.0;
    size_t noise_count = 0;
    for (size_t i = 0; i < glossy.rgb.size(); ++i) {
        glossy.rgb[i] = 0.5f * (half_a.rgb[i] + half_b.rgb[i]);
        if (!glossy.mask[i]) continue;
        const glm::vec3 d = glm::abs(half_a.rgb[i] - half_b.rgb[i]);
        noise_sum += double(d.x + d.y + d.z);
        noise_count += 3;
    }
    const double truth_noise = 255.0 * noise_sum / double(std::max<size_t>(noise_count, 1)) / 2.0;
    const Truth glossy_truth = make_truth(glossy, size);
    char glossy_note[160];
    std::snprintf(glossy_note, sizeof glossy_note,
                  "error vs the GGX truth (alpha 0.09, %d samples, its noise mean %.2f)", kGlossySamples, truth_noise);
    progress("  GGX truth noise (mean |A - B| / 2): %.2f", truth_noise);

    const Target& target = *scene.target;
    const lc_mesh floor_mesh = scene.floor_mesh, ball_mesh = scene.ball_mesh;
    const std::vector<int> sizes =
        bench.opt.quick ? std::vector<int>{64, 256} : std::vector<int>{64, 128, 256, 512, 1024};
    for (int cube : sizes) {
        progress("tracing the room into a %d^2 cubemap", cube);
        const auto faces = lc_ref::render_cubemap(scene.environment, scene.room.capture, cube, 2);
        const lc_cubemap sharp = cubemap_from_faces(ctx, faces, cube, LC_MIPS_NONE);
        const auto t0 = std::chrono::steady_clock::now();
        const lc_cubemap filtered = cubemap_from_faces(ctx, faces, cube, LC_MIPS_FILTERED);
        progress("  LC_MIPS_FILTERED chain of %d^2 built in %.1f s", cube,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        lc_probe probes[2][2];  // [filtered][local]
        for (int f = 0; f < 2; ++f)
            for (int local = 0; local < 2; ++local)
                check(lc_test::create_room_probe(ctx, scene.room, f ? filtered : sharp, local != 0, &probes[f][local]),
                      "probe");
        if (cube == kMainCubemap) {
            scene.main_infinite = probes[0][0], scene.main_box = probes[0][1];
            lc_probe_desc obb{};
            obb.cubemap = sharp;
            obb.proxy = LC_PROXY_OBB;  // orientation zero: the identity
            std::copy_n(&scene.room.capture.x, 3, obb.position);
            std::copy_n(&scene.room.box_min.x, 3, obb.box_min);
            std::copy_n(&scene.room.box_max.x, 3, obb.box_max);
            obb.label = "room (oriented box)";
            check(lc_probe_create(ctx, &obb, &scene.main_obb), "probe");
            create_blend_sets(ctx, sharp, &scene);
            lc_probe_desc sphere{};
            sphere.cubemap = sharp;
            sphere.proxy = LC_PROXY_SPHERE;
            std::copy_n(&scene.room.capture.x, 3, sphere.position);
            const glm::vec3 centre = 0.5f * (scene.room.box_min + scene.room.box_max);
            std::copy_n(&centre.x, 3, sphere.sphere_center);
            sphere.sphere_radius = 0.5f * glm::length(scene.room.box_max - scene.room.box_min);
            sphere.label = "room (sphere through its corners)";
            check(lc_probe_create(ctx, &sphere, &scene.main_sphere), "probe");
        }

        std::vector<Config> group;
        // Sharp infinite, sharp box, rough infinite, rough box (the plain
        // level), rough box with distance-based roughness.
        for (int k = 0; k < 5; ++k) {
            const int rough = k >= 2, local = k % 2 || k == 4;
            const bool distance = k == 4;
            lc_draw_desc d = camera_draw(scene.reflection_camera);
            d.material.reflectivity = 1.0f;
            d.material.roughness = rough ? kRoughness : 0.0f;
            d.material.glossy = distance ? LC_GLOSSY_DISTANCE : LC_GLOSSY_FILTERED_LEVEL;
            d.material.environment = probes[rough][local];
            Config c;
            c.effect = "reflection";
            c.technique = local ? "local_box" : "infinite";
            c.setting = "cube=" + std::to_string(cube) + (rough ? " roughness=0.3 filtered" : "") +
                        (distance ? " distance" : "");
            c.label = std::string(local ? "box " : "inf ") + std::to_string(cube) + (rough ? " r.3" : "") +
                      (distance ? " dist" : "");
            if (rough) c.note = glossy_note;
            c.target = &target;
            c.truth = rough ? &glossy_truth : &reflection_truth;
            c.baseline = rough ? 2 : 0;   // the infinite cubemap of the same mips and roughness
            if (distance) c.also_vs = 3;  // and the plain level's ratio in the note
            d.mesh = floor_mesh;
            c.variants.push_back(lc::detail::variant_for(ctx, d));
            c.frame = mirrors_frame(ctx, d, &target, floor_mesh, ball_mesh);
            group.push_back(c);
        }
        if (cube == kMainCubemap) blend_rows(ctx, scene, &group);
        bench.measure("reflection cube " + std::to_string(cube), group);
    }
    per_vertex_reflection(bench, scene);
    round_room_reflection(bench, *scene.target);
}

}  // namespace lc_bench
