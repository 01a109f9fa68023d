// --measure (see measure.h). Every row draws the same camera's view into the
// same target, and the rows are one group timed round-robin with the
// infinite cubemap as row 0, so every ratio is to it, in the same rounds.
#include "measure.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "measure/measure.h"
#include "measure/results.h"
#include "reference/reference.h"
#include "reference_scene.h"

namespace lc_gltf {
namespace {

namespace fs = std::filesystem;
using lc_measure::Config;
using lc_measure::Row;
using lc_measure::Truth;

// One way of drawing the scene: a row.
struct Knob {
    std::string effect, technique, setting, label;
    Settings settings;
    View view = View::kMirrors;
};

std::string cube(uint32_t size) { return "cube=" + std::to_string(size); }

bool any_mirror(const Scene& scene, bool rough) {
    for (const Instance& i : scene.instances) {
        const Material& m = scene.material_of(i);
        if (m.reflects() && (!rough || m.module_roughness() > 0.0f)) return true;
    }
    return false;
}

// The reflection rows: the infinite cubemap (every row's baseline), the box
// by cubemap size, the sphere, per-vertex correction, and with rough
// materials the box-filtered mips, the distance-based rule and roughness
// left out.
std::vector<Knob> reflection_knobs(const Scene& scene, const MeasureOptions& o) {
    std::vector<Knob> k;
    Settings infinite;
    infinite.proxy = LC_PROXY_INFINITE;
    k.push_back({"reflection", "infinite", cube(infinite.cube_size), "inf", infinite});
    const std::vector<uint32_t> sizes =
        o.quick ? std::vector<uint32_t>{64, 256} : std::vector<uint32_t>{64, 128, 256, 512};
    for (uint32_t size : sizes) {
        Settings box;
        box.cube_size = size;
        k.push_back({"reflection", "local_box", cube(size), "box " + std::to_string(size), box});
    }
    Settings sphere;
    sphere.proxy = LC_PROXY_SPHERE;
    k.push_back({"reflection", "local_sphere", cube(sphere.cube_size), "sphere", sphere});
    Settings per_vertex;
    per_vertex.correction = LC_CORRECTION_PER_VERTEX;
    k.push_back({"reflection", "local_box per_vertex", cube(per_vertex.cube_size), "pv", per_vertex});
    if (any_mirror(scene, true)) {
        Settings box_mips;
        box_mips.mips = LC_MIPS_GENERATE;
        k.push_back({"reflection", "local_box box_filtered_mips", cube(box_mips.cube_size), "box mips", box_mips});
        Settings distance;
        distance.glossy = LC_GLOSSY_DISTANCE;
        k.push_back({"reflection", "local_box glossy_distance", cube(distance.cube_size), "distance", distance});
        Settings mirror;
        mirror.roughness = false;
        k.push_back({"reflection", "local_box roughness_ignored", cube(mirror.cube_size), "mirror", mirror});
    }
    return k;
}

// The shadow rows: none (the control), cubemap shadows by softness and by
// the light's radius, shadow maps by size, and both.
std::vector<Knob> shadow_knobs(const Light& light, const MeasureOptions& o) {
    std::vector<Knob> k;
    Settings none;
    none.shadows = Shadows::kNone;
    k.push_back({"shadows", "unshadowed", "lit without shadows", "none", none, View::kDiffuse});
    const std::vector<float> softness = o.quick ? std::vector<float>{0.0f, LC_DEFAULT_SOFTNESS}
                                                : std::vector<float>{0.0f, 0.75f, LC_DEFAULT_SOFTNESS, 3.0f};
    for (float f : softness) {
        Settings s;
        s.softness = f;
        char setting[64], label[32];
        std::snprintf(setting, sizeof setting, "%s softness=%g", cube(s.cube_size).c_str(), double(f));
        std::snprintf(label, sizeof label, "soft %g", double(f));
        k.push_back({"shadows", "cubemap_soft", setting, label, s, View::kDiffuse});
    }
    if (light.radius > 0.0f) {
        Settings s;
        s.shadows = Shadows::kCubemapAreaLight;
        k.push_back(
            {"shadows", "cubemap_area_light", cube(s.cube_size) + " radius rule", "radius rule", s, View::kDiffuse});
    }
    for (uint32_t size : o.quick ? std::vector<uint32_t>{1024} : std::vector<uint32_t>{512, 1024, 2048}) {
        Settings s;
        s.shadows = Shadows::kShadowMap;
        s.shadow_map_size = size;
        k.push_back({"shadows", "shadow_map", "map=" + std::to_string(size) + " pcf=4 cached",
                     "map " + std::to_string(size), s, View::kDiffuse});
    }
    Settings both;
    both.shadows = Shadows::kBoth;
    k.push_back({"shadows", "cubemap+shadow_map",
                 cube(both.cube_size) + " softness=1.5 map=" + std::to_string(both.shadow_map_size), "both", both,
                 View::kDiffuse});
    return k;
}

lc_ref::View reference_view(const Scene& scene, const Camera& camera, uint32_t size) {
    lc_ref::View v;
    v.view_projection = camera.view_projection(scene);
    v.eye = camera.eye;
    v.width = v.height = size;
    return v;
}

// The reflection's truth: each mirror's reflection traced in the whole
// scene (the other mirrors in it as their base colour, as the probe shows
// them) with its own material's roughness (the GGX lobe sampled;
// the mirror direction alone at roughness 0), pixel by pixel from the
// mirror each pixel sees.
Truth reflection_truth(const Scene& scene, const lc_ref::Scene& environment, const lc_ref::View& view,
                       const MeasureOptions& o) {
    const auto mirrors = reference_mirrors(scene);
    const float start_offset = reflection_start_offset(environment);
    std::vector<float> roughness;  // per mesh of `mirrors`
    for (size_t i : mirror_instances(scene))
        roughness.push_back(scene.material_of(scene.instances[i]).module_roughness());
    std::map<float, lc_ref::Image> traced;
    for (float r : roughness) {
        if (traced.count(r)) continue;
        lc_measure::progress("tracing the reflection truth at %u^2, roughness %.2f", view.width, double(r));
        lc_ref::GlossyRay ray;
        ray.roughness = r;
        ray.samples = r > 0.0f ? o.glossy_samples : 1;
        ray.start_offset = start_offset;
        lc_ref::SecondaryRay mirror;
        mirror.start_offset = start_offset;
        traced.emplace(r, r > 0.0f ? lc_ref::trace_glossy(*mirrors, environment, view, ray)
                                   : lc_ref::trace(*mirrors, environment, view, mirror));
    }
    const std::vector<int> seen = lc_ref::primary_meshes(*mirrors, view);
    lc_ref::Image image;
    image.width = view.width;
    image.height = view.height;
    image.rgb.assign(seen.size(), glm::vec3(0.0f));
    image.mask.assign(seen.size(), 0);
    for (size_t p = 0; p < seen.size(); ++p) {
        if (seen[p] < 0) continue;
        const lc_ref::Image& t = traced.at(roughness[size_t(seen[p])]);
        image.rgb[p] = t.rgb[p];
        image.mask[p] = t.mask[p];
    }
    return Truth{{view.width, view.height, image.rgba8()}, lc_measure::erode(image.mask, view.width, view.height)};
}

// The shadows' truth: the light's visibility (its disc sampled, for a
// sphere light) times N.L on the scene made white, as a white lit draw
// with no ambient writes it.
Truth shadow_truth(const lc_ref::Scene& environment, const lc_ref::View& view, const Light& light,
                   const MeasureOptions& o) {
    lc_measure::progress("tracing the shadow truth at %u^2 (light radius %g)", view.width, double(light.radius));
    const lc_ref::LightImage t = lc_ref::trace_light(environment, environment, view,
                                                     lc_ref::Light{light.position, light.radius, o.light_samples});
    return Truth{{t.width, t.height, t.diffuse_rgba8()}, lc_measure::erode(t.mask, t.width, t.height)};
}

// The cheapest row of `effect` (by its ratio) whose mean error is within
// the budget; null if none is.
const Row* cheapest_within(const std::vector<Row>& rows, const std::string& effect, double budget) {
    const Row* best = nullptr;
    for (const Row& r : rows)
        if (r.effect == effect && r.has_error && r.mean_err <= budget && (!best || r.ratio < best->ratio)) best = &r;
    return best;
}

const Row* most_accurate(const std::vector<Row>& rows, const std::string& effect) {
    const Row* best = nullptr;
    for (const Row& r : rows)
        if (r.effect == effect && r.has_error && (!best || r.mean_err < best->mean_err)) best = &r;
    return best;
}

// The table and the recommendations, as markdown (printed, and summary.md).
std::string report(const std::vector<Row>& rows, const MeasureOptions& o, const std::string& renderer,
                   const std::string& load) {
    std::string md = "# The speed/accuracy trade on the scene\n\nGenerated by `" + o.command + "` on " + renderer +
                     " (load average " + load + "); do not edit by hand.\n\n";
    char line[512];
    std::snprintf(line, sizeof line,
                  "Cost: the frame's median ms, and its ratio to the infinite cubemap's frame (the first row) timed "
                  "in the same rounds (median over rounds and repeats, min-max over repeats). Error: mean and 99th "
                  "percentile against the Embree truth of the same %ux%u view, 0-255. Reflection rows draw the "
                  "reflecting surfaces' environment term alone; shadow rows the scene white and lit.\n\n",
                  o.size, o.size);
    md += line;
    md +=
        "| effect | technique | setting | ms | ratio (min-max) | mean error | p99 | note |\n"
        "| --- | --- | --- | ---: | ---: | ---: | ---: | --- |\n";
    for (const Row& r : rows) {
        std::snprintf(line, sizeof line, "| %s | %s | %s | %.2f | %.2f (%.2f-%.2f) | %s | %s | %s |\n",
                      r.effect.c_str(), r.technique.c_str(), r.setting.c_str(), r.ms_median, r.ratio, r.ratio_min,
                      r.ratio_max, r.has_error ? lc_measure::error_cell(r.mean_err, 2).c_str() : "-",
                      r.has_error ? lc_measure::error_cell(r.p99_err, 0).c_str() : "-", r.note.c_str());
        md += line;
    }
    md += "\n";
    for (const char* effect : {"reflection", "shadows"}) {
        if (!most_accurate(rows, effect)) continue;
        if (const Row* best = cheapest_within(rows, effect, o.budget)) {
            std::snprintf(line, sizeof line,
                          "- **%s:** the cheapest setting within the budget of %g/255 is `%s` (%s): %.2fx the "
                          "infinite cubemap, mean error %.2f.\n",
                          effect, o.budget, best->id().c_str(), best->label.c_str(), best->ratio, best->mean_err);
        } else {
            const Row* closest = most_accurate(rows, effect);
            std::snprintf(line, sizeof line,
                          "- **%s:** no setting is within the budget of %g/255; the most accurate is `%s` (%s), "
                          "mean error %.2f at %.2fx the infinite cubemap.\n",
                          effect, o.budget, closest->id().c_str(), closest->label.c_str(), closest->mean_err,
                          closest->ratio);
        }
        md += line;
    }
    return md;
}

}  // namespace

int measure(lc_platform* platform, ModuleScene& module, const Scene& scene, const Camera& camera, const Light* light,
            const MeasureOptions& o) {
    const bool mirrors = any_mirror(scene, false);
    if (!mirrors && !light) {
        std::fprintf(stderr,
                     "gltf_scene: --measure: nothing to measure: no material reflects (metallic 0 everywhere) "
                     "and no --light\n");
        return 1;
    }
    lc_measure::set_program_name("gltf_scene");
    lc_measure::gl.load(platform);
    std::vector<Knob> knobs = reflection_knobs(scene, o);
    if (!mirrors) knobs.resize(1);  // the infinite cubemap is still every ratio's baseline, with no error
    if (light)
        for (const Knob& k : shadow_knobs(*light, o)) knobs.push_back(k);

    const lc_ref::View view = reference_view(scene, camera, o.size);
    const auto environment = reference_environment(scene);  // both truths trace the whole scene
    const Truth reflection = mirrors ? reflection_truth(scene, *environment, view, o) : Truth{};
    const Truth shadows = light ? shadow_truth(*environment, view, *light, o) : Truth{};
    // What each row drew, and the truths: pictures, where a figure alone does not say what is wrong.
    const fs::path out(o.out);
    fs::create_directories(out / "images");
    auto write_png = [out](const std::string& name, const lc_measure::RgbaImage& image) {
        const std::string path = (out / "images" / (name + ".png")).string();
        if (!lc_platform_write_png(path.c_str(), image.width, image.height, image.pixels.data()))
            std::fprintf(stderr, "gltf_scene: cannot write %s\n", path.c_str());
    };
    if (mirrors) write_png("truth_reflection", reflection.image);
    if (light) write_png("truth_shadows", shadows.image);
    lc_measure::Target target(o.size);
    std::string error;
    std::vector<Config> group;
    int unshadowed = -1;
    for (size_t i = 0; i < knobs.size(); ++i) {
        const Knob& k = knobs[i];
        lc_measure::progress("preparing %zu/%zu: %s %s", i + 1, knobs.size(), k.technique.c_str(), k.setting.c_str());
        if (!module.prepare(k.settings, &error)) {
            std::fprintf(stderr, "gltf_scene: --measure: %s\n", error.c_str());
            return 1;
        }
        Config c;
        c.effect = k.effect;
        c.technique = k.technique;
        c.setting = k.setting;
        c.label = k.label;
        c.baseline = 0;
        c.truth = k.view == View::kDiffuse ? &shadows : mirrors ? &reflection : nullptr;
        c.target = c.truth ? &target : nullptr;
        char prefix[24];
        std::snprintf(prefix, sizeof prefix, "%02zu_", i);
        std::string picture = prefix + k.effect + "_" + k.label;
        std::replace(picture.begin(), picture.end(), ' ', '_');
        c.measured = [write_png, picture](const lc_measure::RgbaImage& image) { write_png(picture, image); };
        if (k.view == View::kDiffuse) {
            if (unshadowed < 0)
                unshadowed = int(i);
            else
                c.also_vs = unshadowed;  // the note: its cost over the lit draw without shadows
        }
        ModuleScene* drawn = &module;
        const lc_measure::Target* into = &target;
        c.frame = [drawn, into, camera, k]() {
            into->begin();
            std::string e;
            if (!drawn->draw(camera, k.settings, k.view, &e)) {
                std::fprintf(stderr, "gltf_scene: --measure: %s\n", e.c_str());
                std::exit(1);
            }
        };
        group.push_back(c);
    }
    const std::string load_at_start = lc_measure::load_average();
    const std::vector<Row> rows =
        lc_measure::measure_group("the scene's settings", group, o.quick ? 3 : 9, 2, o.quick ? 2 : 5);

    lc_measure::write_csv(rows, out / "summary.csv");
    const std::string renderer = lc_platform_renderer(platform);
    const std::string plots = lc_measure::draw_plots(out, "gltf_scene --measure, " + renderer);
    if (!plots.empty()) std::fprintf(stderr, "gltf_scene: plots skipped: %s\n", plots.c_str());
    const std::string md =
        report(rows, o, renderer, load_at_start + " at the start, " + lc_measure::load_average() + " at the end");
    std::ofstream(out / "summary.md") << md;
    std::fputs(md.c_str(), stdout);
    lc_measure::progress("wrote %s/summary.csv, summary.md%s", out.string().c_str(), plots.empty() ? " and plots" : "");
    return 0;
}

}  // namespace lc_gltf
