// Refraction rows (the textured room): the glass sphere and the water plane.
#include <algorithm>

#include "groups.h"
#include "math/local_correction.h"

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

}  // namespace

// A glass sphere, ior 1.5 with Schlick Fresnel; the truth is the
// single-interface refraction and the reflection mixed per pixel by the same
// F of the hit's shading normal; and the single interface against the
// solid's two-interface truth.
void refraction(Bench& bench, TexturedRoom& scene) {
    const uint32_t size = bench.size;
    const lc_test::Camera glass_camera{{-1.5f, 1.5f, 1.6f}, scene.centre, 45.0f};
    lc_ref::Scene glass;
    glass.add_mesh(scene.ball);
    glass.commit();
    const lc_ref::View view = lc_test::reference_view(glass_camera, size);
    progress("tracing the refraction truths at %u^2", size);
    const lc_ref::Image refracted =
        lc_ref::trace(glass, scene.environment, view, {lc_ref::SecondaryRay::Kind::kRefraction, 1.5f});
    const lc_ref::Image reflected =
        lc_ref::trace(glass, scene.environment, view, {lc_ref::SecondaryRay::Kind::kReflection});
    const lc_ref::Image solid =
        lc_ref::trace(glass, scene.environment, view, {lc_ref::SecondaryRay::Kind::kTwoInterfaces, 1.5f});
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
            const lc_ref::Hit hit = glass.intersect(glass_camera.eye, dir);
            if (!hit.hit) continue;
            const float f = lc::detail::schlick_fresnel(std::max(0.0f, -glm::dot(dir, hit.shading_normal)), 1.5f);
            mixed.rgb[i] = glm::mix(refracted.rgb[i], reflected.rgb[i], f);
        }
    const Truth fresnel_truth = make_truth(mixed, size), solid_truth = make_truth(solid, size);
    std::vector<Config> group;
    auto glass_config = [&](bool local, lc_correction correction, lc_fresnel fresnel, const Truth* truth,
                            const std::string& technique, const std::string& label, const std::string& note) {
        lc_draw_desc d = camera_draw(glass_camera);
        d.mesh = scene.ball_mesh;
        d.material.reflectivity = 1.0f;
        d.material.ior = 1.5f;
        d.material.fresnel = fresnel;
        d.material.environment = local ? scene.main_box : scene.main_infinite;
        d.material.correction = correction;
        Config c = bench.draw_config("refraction", d, scene.target.get(), truth);
        c.technique = technique;
        c.setting = "cube=" + std::to_string(kMainCubemap) + " glass sphere 48x96 ior=1.5" +
                    (fresnel == LC_FRESNEL_SCHLICK ? " fresnel" : "");
        c.label = label;
        c.note = note;
        c.baseline = 0;
        group.push_back(c);
    };
    glass_config(false, LC_CORRECTION_PER_FRAGMENT, LC_FRESNEL_SCHLICK, &fresnel_truth, "infinite", "inf",
                 "vs single-interface truth");
    glass_config(true, LC_CORRECTION_PER_FRAGMENT, LC_FRESNEL_SCHLICK, &fresnel_truth, "local_box", "box",
                 "vs single-interface truth");
    glass_config(true, LC_CORRECTION_PER_FRAGMENT, LC_FRESNEL_NONE, &solid_truth, "local_box single_interface",
                 "box 1 interface", "vs the solid's two-interface truth: the cost of one interface");
    glass_config(true, LC_CORRECTION_PER_VERTEX, LC_FRESNEL_SCHLICK, &fresnel_truth, "local_box per_vertex", "pv glass",
                 "vs single-interface truth");
    group.back().baseline = 1;  // per fragment on the same mesh
    group.back().also_vs = 0;
    bench.measure("refraction", group);
    water_refraction(bench, scene);
}

}  // namespace lc_bench
