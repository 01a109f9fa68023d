// speed_accuracy: the speed/accuracy trade of every technique and knob the
// module has, side by side in one run, on the same views, against the
// Embree ground truth. Not a test: nothing is asserted; it writes
// summary.csv, summary.md and PNG plots into --out.
//
//   build/bench/speed_accuracy --out bench/results [--quick] [--backend egl-surfaceless|osmesa] [--size N]
//
// Timings: every configuration of a group is warmed up (its variant built),
// then the group's configurations are run round-robin, one timed frame each
// per round, so noise hits a candidate and its baseline alike; each frame is
// bounded by glFinish. The ratio is the median over rounds of candidate /
// baseline of the same round.
#include <GLES3/gl3.h>
#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdarg>
#include <cstdlib>
#include <memory>
#include <unistd.h>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "render/draw.h"
#include "localcube/localcube.h"
#include "localcube/platform.h"
#include "math/local_correction.h"
#include "plot.h"
#include "reference/reference.h"
#include "shaders/shader_library.h"
#include "support/images.h"
#include "support/room_scene.h"
#include "support/shadow_room.h"
#include "stability/formulations.h"

namespace fs = std::filesystem;
using lc_test::RgbaImage;

namespace {

// ---------------------------------------------------------------------------
// Options and progress

struct Options {
    bool quick = false;
    std::string out = "bench/results";
    lc_platform_backend backend = LC_PLATFORM_EGL_SURFACELESS;
    uint32_t size = 0;  // 0 = 512, quick 256
    int reps() const { return quick ? 5 : 9; }
};

void progress(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
void progress(const char* fmt, ...) {
    static const auto start = std::chrono::steady_clock::now();
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "[%6.1fs] ", t);
    va_list args;
    va_start(args, fmt);
    std::vfprintf(stderr, fmt, args);
    va_end(args);
    std::fputc('\n', stderr);
}

void check(lc_result r, const char* what) {
    if (r == LC_OK) return;
    std::fprintf(stderr, "speed_accuracy: %s failed: %s\n", what, lc_result_string(r));
    std::exit(1);
}

void log_to_stderr(lc_log_level level, const char* message, void*) {
    if (level <= LC_LOG_WARNING) std::fprintf(stderr, "localcube: %s\n", message);
}

// ---------------------------------------------------------------------------
// GL: the few host calls the benchmark makes itself, through the platform's loader

struct Gl {
    PFNGLGENFRAMEBUFFERSPROC GenFramebuffers;
    PFNGLBINDFRAMEBUFFERPROC BindFramebuffer;
    PFNGLGENRENDERBUFFERSPROC GenRenderbuffers;
    PFNGLBINDRENDERBUFFERPROC BindRenderbuffer;
    PFNGLRENDERBUFFERSTORAGEPROC RenderbufferStorage;
    PFNGLFRAMEBUFFERRENDERBUFFERPROC FramebufferRenderbuffer;
    PFNGLCHECKFRAMEBUFFERSTATUSPROC CheckFramebufferStatus;
    PFNGLDELETEFRAMEBUFFERSPROC DeleteFramebuffers;
    PFNGLDELETERENDERBUFFERSPROC DeleteRenderbuffers;
    PFNGLVIEWPORTPROC Viewport;
    PFNGLCLEARCOLORPROC ClearColor;
    PFNGLCLEARPROC Clear;
    PFNGLFINISHPROC Finish;
    PFNGLREADPIXELSPROC ReadPixels;
    PFNGLPIXELSTOREIPROC PixelStorei;

    void load(lc_platform* platform) {
        auto get = [&](auto& fn, const char* name) {
            fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(lc_platform_get_proc_address(platform, name));
            if (!fn) {
                std::fprintf(stderr, "speed_accuracy: no %s\n", name);
                std::exit(1);
            }
        };
        get(GenFramebuffers, "glGenFramebuffers");
        get(BindFramebuffer, "glBindFramebuffer");
        get(GenRenderbuffers, "glGenRenderbuffers");
        get(BindRenderbuffer, "glBindRenderbuffer");
        get(RenderbufferStorage, "glRenderbufferStorage");
        get(FramebufferRenderbuffer, "glFramebufferRenderbuffer");
        get(CheckFramebufferStatus, "glCheckFramebufferStatus");
        get(DeleteFramebuffers, "glDeleteFramebuffers");
        get(DeleteRenderbuffers, "glDeleteRenderbuffers");
        get(Viewport, "glViewport");
        get(ClearColor, "glClearColor");
        get(Clear, "glClear");
        get(Finish, "glFinish");
        get(ReadPixels, "glReadPixels");
        get(PixelStorei, "glPixelStorei");
    }
};
Gl gl;

// An offscreen RGBA8 + depth framebuffer of one output resolution.
struct Target {
    uint32_t size = 0;
    GLuint fbo = 0, colour = 0, depth = 0;

    explicit Target(uint32_t s) : size(s) {
        gl.GenFramebuffers(1, &fbo);
        gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
        gl.GenRenderbuffers(1, &colour);
        gl.BindRenderbuffer(GL_RENDERBUFFER, colour);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, GLsizei(s), GLsizei(s));
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
        gl.GenRenderbuffers(1, &depth);
        gl.BindRenderbuffer(GL_RENDERBUFFER, depth);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, GLsizei(s), GLsizei(s));
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
        if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            std::fprintf(stderr, "speed_accuracy: %ux%u framebuffer incomplete\n", s, s);
            std::exit(1);
        }
    }
    ~Target() {
        gl.DeleteFramebuffers(1, &fbo);
        gl.DeleteRenderbuffers(1, &colour);
        gl.DeleteRenderbuffers(1, &depth);
    }
    Target(const Target&) = delete;
    Target& operator=(const Target&) = delete;

    // Binds it, sets the viewport and clears to black (the module draws into what is bound).
    void begin() const {
        gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
        gl.Viewport(0, 0, GLsizei(size), GLsizei(size));
        gl.ClearColor(0, 0, 0, 1);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    // Top row first, like the reference's images.
    RgbaImage read() const {
        RgbaImage image{size, size, std::vector<uint8_t>(size_t(size) * size * 4)};
        gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
        gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
        std::vector<uint8_t> rows(image.pixels.size());
        gl.ReadPixels(0, 0, GLsizei(size), GLsizei(size), GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
        const size_t stride = size_t(size) * 4;
        for (uint32_t y = 0; y < size; ++y)
            std::memcpy(&image.pixels[y * stride], &rows[(size - 1 - y) * stride], stride);
        return image;
    }
};

// ---------------------------------------------------------------------------
// Measurement: groups of configurations timed round-robin

struct Truth {
    RgbaImage image;
    std::vector<uint8_t> mask;
};

// Where a row goes on its effect's Pareto plot: a point that counts for the
// front (the effect's main view), a point only (another view: its ms is not
// comparable), or not at all.
enum class OnPlot { kFront, kPoint, kNone };

struct Config {
    std::string effect, technique, setting, note;
    std::string label;               // short name on the plot and in the table, e.g. "pv 32x32"
    OnPlot plot = OnPlot::kFront;
    std::function<void()> frame;     // one frame (or one bake stage), not including glFinish
    const Target* target = nullptr;  // where frame() draws, for the error; null = no error
    const Truth* truth = nullptr;
    int baseline = -1;               // index in the group; -1 = itself
    int also_vs = -1;                // a second baseline, its ratio put in the note; -1 = none
    std::vector<lc::detail::VariantKey> variants;  // the shader variants its draws use
    std::string id() const { return technique + " " + setting; }
};

struct Row {
    std::string effect, technique, setting, note, baseline, label;
    OnPlot plot = OnPlot::kFront;
    double ms_median = 0, ms_min = 0, ms_max = 0, ratio = 0;
    bool timed = false, has_error = false;
    double mean_err = 0, p99_err = 0;
    size_t pixels = 0;
    std::vector<lc::detail::VariantKey> variants;
    std::string id() const { return technique + " " + setting; }
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double time_ms(const std::function<void()>& f) {
    gl.Finish();  // start from an idle pipeline
    const auto t0 = std::chrono::steady_clock::now();
    f();
    gl.Finish();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<Row> measure_group(const std::string& name, std::vector<Config>& group, int reps, int warmups = 2) {
    progress("%s: %zu configurations, %d warm-up + %d timed rounds", name.c_str(), group.size(), warmups, reps);
    for (Config& c : group)
        for (int i = 0; i < warmups; ++i) time_ms(c.frame);
    std::vector<std::vector<double>> ms(group.size());
    for (int r = 0; r < reps; ++r)
        for (size_t i = 0; i < group.size(); ++i) ms[i].push_back(time_ms(group[i].frame));
    std::vector<Row> rows;
    for (size_t i = 0; i < group.size(); ++i) {
        const Config& c = group[i];
        Row row{c.effect, c.technique, c.setting, c.note};
        row.label = c.label;
        row.plot = c.plot;
        row.timed = true;
        row.ms_median = median(ms[i]);
        row.ms_min = *std::min_element(ms[i].begin(), ms[i].end());
        row.ms_max = *std::max_element(ms[i].begin(), ms[i].end());
        auto ratio_to = [&](size_t b) {
            std::vector<double> ratios;
            for (int r = 0; r < reps; ++r) ratios.push_back(ms[i][size_t(r)] / ms[b][size_t(r)]);
            return median(ratios);
        };
        const size_t b = c.baseline < 0 ? i : size_t(c.baseline);
        row.ratio = ratio_to(b);
        row.baseline = group[b].id();
        if (c.also_vs >= 0) {
            char text[160];
            std::snprintf(text, sizeof text, "%.3fx %s", ratio_to(size_t(c.also_vs)), group[size_t(c.also_vs)].id().c_str());
            row.note = text + (row.note.empty() ? "" : "; " + row.note);
        }
        row.variants = c.variants;
        if (c.truth) {
            c.frame();
            const lc_test::ImageError e = lc_test::compare_rgb(c.target->read(), c.truth->image, c.truth->mask, 24.0);
            row.has_error = true;
            row.mean_err = e.mean;
            row.p99_err = e.p99;
            row.pixels = e.pixels;
        }
        progress("  %-44s %8.2f ms  x%.3f%s", row.id().c_str(), row.ms_median, row.ratio,
                 row.has_error ? (" err mean " + std::to_string(row.mean_err) + " p99 " +
                                  std::to_string(row.p99_err)).c_str() : "");
        rows.push_back(row);
    }
    return rows;
}

// ---------------------------------------------------------------------------
// Scene helpers

template <typename M>
void copy_matrix(const M& m, float out[16]) {
    std::copy_n(glm::value_ptr(m), 16, out);
}

lc_draw_desc camera_draw(const lc_test::Camera& camera) {
    lc_draw_desc d{};
    copy_matrix(camera.view_projection(), d.view_projection);
    std::copy_n(glm::value_ptr(camera.eye), 3, d.camera_position);
    return d;
}

Truth make_truth(const lc_ref::Image& image, uint32_t size) {
    return Truth{RgbaImage{size, size, image.rgba8()}, lc_test::erode(image.mask, size, size)};
}

// The truth's diffuse term (n.l * visibility) in grey: what a white lit draw writes.
Truth light_truth(const lc_ref::LightImage& t) {
    return Truth{lc_test::diffuse_image(t), lc_test::erode(t.mask, t.width, t.height)};
}

lc_cubemap cubemap_from_faces(lc_context* ctx, const std::vector<std::vector<uint8_t>>& faces, int size,
                              lc_mip_mode mips) {
    lc_cubemap_desc d{};
    for (int f = 0; f < 6; ++f) d.faces[f] = {uint32_t(size), uint32_t(size), faces[size_t(f)].data()};
    d.mips = mips;
    lc_cubemap cubemap{0};
    check(lc_cubemap_create(ctx, &d, &cubemap), "lc_cubemap_create");
    return cubemap;
}

struct Bench {
    Options opt;
    uint32_t size = 512;
    lc_platform* platform = nullptr;
    lc_context* ctx = nullptr;
    std::vector<Row> rows;
    std::string cubemap_note;
    std::string load_at_start;  // /proc/loadavg's first three fields: was the machine quiet?

    int reps() const { return opt.reps(); }

    void reflection_and_refraction();
    void per_vertex_reflection(const lc_ref::Scene& environment, lc_probe infinite, lc_probe box, const Target* target);
    void water_refraction(const lc_ref::Scene& environment, lc_probe infinite, lc_probe box, const Target* target);
    void correction_rows(const std::string& effect, const std::string& surface, const std::string& label,
                         const lc_ref::Mesh& mesh, const lc_material& material, const lc_test::Camera& camera,
                         const Truth& truth, lc_probe infinite, lc_probe box, const Target* target);
    void shadows();
    void bake();
    void precision();
    Config draw_config(const std::string& effect, const lc_draw_desc& d, const Target* target, const Truth* truth) const;
    void scaling_resolution(lc_probe infinite, lc_probe box, const lc_ref::Mesh& floor, const lc_ref::Mesh& ball,
                            const lc_test::Camera& camera);
};

// One lc_draw of d.mesh into `target`, compared with `truth`.
Config Bench::draw_config(const std::string& effect, const lc_draw_desc& d, const Target* target,
                          const Truth* truth) const {
    Config c;
    c.effect = effect;
    c.target = target;
    c.truth = truth;
    c.variants.push_back(lc::detail::variant_for(ctx, d));
    lc_context* context = ctx;
    c.frame = [context, d, target]() {
        target->begin();
        check(lc_draw(context, &d), "lc_draw");
    };
    return c;
}

// ---------------------------------------------------------------------------
// Reflection, refraction and the output-resolution sweep (the textured room)

constexpr int kMainCubemap = 256;  // the cubemap of every row that does not vary it

void Bench::reflection_and_refraction() {
    const lc_test::Room room;
    lc_ref::Scene environment;
    lc_test::add_room_walls(room, &environment);

    // Reflection: a mirror floor and a mirror sphere, seen together.
    const lc_ref::Mesh floor = lc_test::floor_mirror(room);
    const glm::vec3 centre(0.9f, 1.0f, 0.6f);
    const lc_ref::Mesh ball = lc_test::sphere(centre, 0.55f);
    const lc_test::Camera reflection_camera{{-1.4f, 1.9f, 1.8f}, {0.6f, 0.4f, -0.6f}, 60.0f};
    lc_ref::Scene mirrors;
    mirrors.add_mesh(floor);
    mirrors.add_mesh(ball);
    mirrors.commit();
    progress("tracing the reflection truth at %u^2", size);
    const Truth reflection_truth = make_truth(
        lc_ref::trace(mirrors, environment, lc_test::reference_view(reflection_camera, size),
                      {lc_ref::SecondaryRay::Kind::kReflection}),
        size);

    lc_mesh floor_mesh{0}, ball_mesh{0};
    check(lc_test::create_module_mesh(ctx, floor, &floor_mesh), "floor mesh");
    check(lc_test::create_module_mesh(ctx, ball, &ball_mesh), "sphere mesh");
    Target target(size);

    const std::vector<int> sizes = opt.quick ? std::vector<int>{64, 256} : std::vector<int>{64, 128, 256, 512, 1024};
    lc_probe main_infinite{0}, main_box{0};
    for (int cube : sizes) {
        progress("tracing the room into a %d^2 cubemap", cube);
        const auto faces = lc_ref::render_cubemap(environment, room.capture, cube, 2);
        const lc_cubemap sharp = cubemap_from_faces(ctx, faces, cube, LC_MIPS_NONE);
        const auto t0 = std::chrono::steady_clock::now();
        const lc_cubemap filtered = cubemap_from_faces(ctx, faces, cube, LC_MIPS_FILTERED);
        progress("  LC_MIPS_FILTERED chain of %d^2 built in %.1f s", cube,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        lc_probe probes[2][2];  // [filtered][local]
        for (int f = 0; f < 2; ++f)
            for (int local = 0; local < 2; ++local)
                check(lc_test::create_room_probe(ctx, room, f ? filtered : sharp, local != 0, &probes[f][local]),
                      "probe");
        if (cube == kMainCubemap) main_infinite = probes[0][0], main_box = probes[0][1];

        std::vector<Config> group;
        for (int rough = 0; rough < 2; ++rough)
            for (int local = 0; local < 2; ++local) {
                lc_draw_desc d = camera_draw(reflection_camera);
                d.material.reflectivity = 1.0f;
                d.material.roughness = rough ? 0.3f : 0.0f;
                d.material.environment = probes[rough][local];
                Config c;
                c.effect = "reflection";
                c.technique = local ? "local_box" : "infinite";
                c.setting = "cube=" + std::to_string(cube) + (rough ? " roughness=0.3 filtered" : "");
                c.label = std::string(local ? "box " : "inf ") + std::to_string(cube) + (rough ? " r.3" : "");
                if (rough) c.note = "error vs a sharp mirror truth: includes the intended blur";
                c.target = &target;
                c.truth = &reflection_truth;
                c.baseline = rough ? 2 : 0;  // the infinite cubemap of the same mips and roughness
                d.mesh = floor_mesh;
                c.variants.push_back(lc::detail::variant_for(ctx, d));
                c.frame = [this, d, &target, floor_mesh, ball_mesh]() mutable {
                    target.begin();
                    d.mesh = floor_mesh;
                    check(lc_draw(ctx, &d), "lc_draw");
                    d.mesh = ball_mesh;
                    check(lc_draw(ctx, &d), "lc_draw");
                };
                group.push_back(c);
            }
        for (const Row& r : measure_group("reflection cube " + std::to_string(cube), group, reps()))
            rows.push_back(r);
    }
    per_vertex_reflection(environment, main_infinite, main_box, &target);

    // Refraction: a glass sphere, ior 1.5 with Schlick Fresnel; the truth is
    // the single-interface refraction and the reflection mixed per pixel by
    // the same F of the hit's shading normal; and the single interface
    // against the solid's two-interface truth.
    const lc_test::Camera glass_camera{{-1.5f, 1.5f, 1.6f}, centre, 45.0f};
    lc_ref::Scene glass;
    glass.add_mesh(ball);
    glass.commit();
    const lc_ref::View view = lc_test::reference_view(glass_camera, size);
    progress("tracing the refraction truths at %u^2", size);
    const lc_ref::Image refracted = lc_ref::trace(glass, environment, view, {lc_ref::SecondaryRay::Kind::kRefraction, 1.5f});
    const lc_ref::Image reflected = lc_ref::trace(glass, environment, view, {lc_ref::SecondaryRay::Kind::kReflection});
    const lc_ref::Image solid = lc_ref::trace(glass, environment, view, {lc_ref::SecondaryRay::Kind::kTwoInterfaces, 1.5f});
    lc_ref::Image mixed = refracted;
    const glm::mat4 inverse = glm::inverse(view.view_projection);
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const size_t i = size_t(y) * size + x;
            if (!refracted.mask[i]) continue;
            const glm::vec2 ndc(2.0f * (float(x) + 0.5f) / float(size) - 1.0f, 1.0f - 2.0f * (float(y) + 0.5f) / float(size));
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
        d.mesh = ball_mesh;
        d.material.reflectivity = 1.0f;
        d.material.ior = 1.5f;
        d.material.fresnel = fresnel;
        d.material.environment = local ? main_box : main_infinite;
        d.material.correction = correction;
        Config c = draw_config("refraction", d, &target, truth);
        c.technique = technique;
        c.setting = "cube=" + std::to_string(kMainCubemap) + " glass sphere 48x96 ior=1.5" + (fresnel == LC_FRESNEL_SCHLICK ? " fresnel" : "");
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
    glass_config(true, LC_CORRECTION_PER_VERTEX, LC_FRESNEL_SCHLICK, &fresnel_truth, "local_box per_vertex",
                 "pv glass", "vs single-interface truth");
    group.back().baseline = 1;  // per fragment on the same mesh
    group.back().also_vs = 0;
    for (const Row& r : measure_group("refraction", group, reps())) rows.push_back(r);
    water_refraction(environment, main_infinite, main_box, &target);

    scaling_resolution(main_infinite, main_box, floor, ball, reflection_camera);
    check(lc_mesh_destroy(ctx, floor_mesh), "mesh destroy");
    check(lc_mesh_destroy(ctx, ball_mesh), "mesh destroy");
}

// One surface three ways, timed together: the infinite cubemap, the box
// corrected per fragment (ratio to infinite) and per vertex (ratio to per
// fragment, to infinite in the note). Only the per-vertex row is plotted, as
// a point off the front: its view is not the plot's main one.
void Bench::correction_rows(const std::string& effect, const std::string& surface, const std::string& label,
                            const lc_ref::Mesh& mesh, const lc_material& material, const lc_test::Camera& camera,
                            const Truth& truth, lc_probe infinite, lc_probe box, const Target* target) {
    lc_mesh module_mesh{0};
    check(lc_test::create_module_mesh(ctx, mesh, &module_mesh), "mesh");
    std::vector<Config> group;
    const char* techniques[] = {"infinite", "local_box", "local_box per_vertex"};
    const char* prefixes[] = {"inf ", "pf ", "pv "};
    for (int k = 0; k < 3; ++k) {
        lc_draw_desc d = camera_draw(camera);
        d.mesh = module_mesh;
        d.material = material;
        d.material.environment = k == 0 ? infinite : box;
        d.material.correction = k == 2 ? LC_CORRECTION_PER_VERTEX : LC_CORRECTION_PER_FRAGMENT;
        Config c = draw_config(effect, d, target, &truth);
        c.technique = techniques[k];
        c.setting = "cube=" + std::to_string(kMainCubemap) + " " + surface;
        c.label = prefixes[k] + label;
        c.plot = k == 2 ? OnPlot::kPoint : OnPlot::kNone;
        c.baseline = k == 2 ? 1 : 0;
        c.also_vs = k == 2 ? 0 : -1;
        group.push_back(c);
    }
    for (const Row& r : measure_group(effect + " " + surface, group, reps())) rows.push_back(r);
    check(lc_mesh_destroy(ctx, module_mesh), "mesh destroy");
}

// Per-vertex correction mesh by mesh, in the views tests/gl/reflection_test
// measures it from: the mirror sphere, and the floor mirror (about 4 m x 4 m)
// as 2 triangles and cut finer, down to the chess-room demo's floor cells
// (8 m / 48 = 0.167 m, so 24x24 here) and past them.
void Bench::per_vertex_reflection(const lc_ref::Scene& environment, lc_probe infinite, lc_probe box,
                                  const Target* target) {
    lc_material mirror{};
    mirror.reflectivity = 1.0f;
    const lc_ref::SecondaryRay reflection{lc_ref::SecondaryRay::Kind::kReflection};
    auto truth_of = [&](const lc_ref::Mesh& mesh, const lc_test::Camera& camera) {
        lc_ref::Scene surface;
        surface.add_mesh(mesh);
        surface.commit();
        return make_truth(lc_ref::trace(surface, environment, lc_test::reference_view(camera, size), reflection), size);
    };
    progress("tracing the per-vertex reflection truths at %u^2", size);
    const glm::vec3 centre(0.9f, 1.0f, 0.6f);
    const lc_ref::Mesh ball = lc_test::sphere(centre, 0.55f);
    const lc_test::Camera ball_view{{-1.5f, 1.5f, 1.6f}, centre, 45.0f};
    const Truth ball_truth = truth_of(ball, ball_view);
    correction_rows("reflection", "sphere 48x96", "sphere", ball, mirror, ball_view, ball_truth, infinite, box, target);

    const lc_test::Room room;
    const lc_ref::Mesh floor = lc_test::floor_mirror(room);
    const lc_test::Camera floor_view{{0.5f, 1.6f, 1.5f}, {0.3f, 0.0f, -1.0f}};
    const Truth floor_truth = truth_of(floor, floor_view);  // the same plane however it is cut
    correction_rows("reflection", "floor 2 triangles", "2 tri", floor, mirror, floor_view, floor_truth, infinite, box,
                    target);
    for (int n : {8, 24, 32, 64}) {
        const std::string cut = std::to_string(n) + "x" + std::to_string(n);
        correction_rows("reflection", "floor " + cut + " quads" + (n == 24 ? " (demo density)" : ""),
                        cut + (n == 24 ? " demo" : ""), lc_test::subdivided(floor, n), mirror, floor_view,
                        floor_truth, infinite, box, target);
    }
}

// Water (ior 1.33, refraction alone, as the refraction test's view from
// above): per vertex on its 2 triangles and on a grid of the demo's cell
// size (the plane is about 5 m across: 30x30).
void Bench::water_refraction(const lc_ref::Scene& environment, lc_probe infinite, lc_probe box, const Target* target) {
    const lc_test::Room room;
    const lc_ref::Mesh water = lc_test::water_plane(room, 0.8f);
    const lc_test::Camera above{{0.2f, 2.0f, 1.5f}, {0.0f, 0.0f, -1.0f}};
    lc_ref::Scene surface;
    surface.add_mesh(water);
    surface.commit();
    progress("tracing the water truth at %u^2", size);
    const Truth truth = make_truth(lc_ref::trace(surface, environment, lc_test::reference_view(above, size),
                                                 {lc_ref::SecondaryRay::Kind::kRefraction, 1.33f}),
                                   size);
    lc_material m{};
    m.reflectivity = 1.0f;
    m.ior = 1.33f;
    m.fresnel = LC_FRESNEL_NONE;  // the refracted ray alone, as the truth traces it
    m.double_sided = 1;
    correction_rows("refraction", "water ior=1.33 2 triangles", "water 2 tri", water, m, above, truth, infinite, box,
                    target);
    correction_rows("refraction", "water ior=1.33 30x30 quads (demo density)", "water 30x30", lc_test::subdivided(water, 30),
                    m, above, truth, infinite, box, target);
}

// Frame time of the mirrors against the output resolution, infinite and box.
void Bench::scaling_resolution(lc_probe infinite, lc_probe box, const lc_ref::Mesh& floor, const lc_ref::Mesh& ball,
                               const lc_test::Camera& camera) {
    lc_mesh floor_mesh{0}, ball_mesh{0};
    check(lc_test::create_module_mesh(ctx, floor, &floor_mesh), "floor mesh");
    check(lc_test::create_module_mesh(ctx, ball, &ball_mesh), "sphere mesh");
    const std::vector<uint32_t> sizes = opt.quick ? std::vector<uint32_t>{256, 512, 1024}
                                                  : std::vector<uint32_t>{256, 512, 1024, 2048};
    std::vector<std::unique_ptr<Target>> targets;
    std::vector<Config> group;
    for (uint32_t s : sizes) {
        targets.push_back(std::make_unique<Target>(s));
        const Target* t = targets.back().get();
        for (int local = 0; local < 2; ++local) {
            lc_draw_desc d = camera_draw(camera);
            d.material.reflectivity = 1.0f;
            d.material.environment = local ? box : infinite;
            Config c;
            c.effect = "scaling_resolution";
            c.technique = local ? "local_box" : "infinite";
            c.setting = "output=" + std::to_string(s) + " cube=" + std::to_string(kMainCubemap);
            c.baseline = int(group.size()) - local;  // the infinite cubemap at the same resolution
            c.frame = [this, d, t, floor_mesh, ball_mesh]() mutable {
                t->begin();
                d.mesh = floor_mesh;
                check(lc_draw(ctx, &d), "lc_draw");
                d.mesh = ball_mesh;
                check(lc_draw(ctx, &d), "lc_draw");
            };
            group.push_back(c);
        }
    }
    for (const Row& r : measure_group("output resolution", group, reps())) rows.push_back(r);
    check(lc_mesh_destroy(ctx, floor_mesh), "mesh destroy");
    check(lc_mesh_destroy(ctx, ball_mesh), "mesh destroy");
}

// ---------------------------------------------------------------------------
// Shadows (the room with windows) and the draw-count and caster sweeps

void Bench::shadows() {
    const lc_test::ShadowRoom room;
    const glm::vec3 light_position{5.0f, 3.5f, 0.5f};
    const lc_test::Camera camera{{-1.8f, 2.3f, 0.1f}, {0.6f, 0.0f, 0.2f}, 75.0f};
    const glm::vec3 sphere_centre{0.457f, 0.5f, 0.843f};
    const float sphere_radius = 0.22f;
    constexpr float kLightRadius = 0.25f;

    lc_ref::Scene truth_room, truth_room_and_sphere;
    std::vector<lc_mesh> meshes;
    std::vector<lc_shadow_caster> room_casters;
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
    lc_shadow_caster sphere_caster{};
    sphere_caster.mesh = unit_sphere;
    copy_matrix(glm::scale(glm::translate(glm::mat4(1.0f), sphere_centre), glm::vec3(sphere_radius)), sphere_caster.model);

    progress("tracing the area-light truths (radius %.2f) at %u^2", double(kLightRadius), size);
    lc_ref::Light area{light_position, kLightRadius, opt.quick ? 64 : 256};
    const lc_ref::View view = lc_test::reference_view(camera, size);
    const Truth room_truth = light_truth(lc_ref::trace_light(truth_room, truth_room, view, area));
    const Truth sphere_truth = light_truth(lc_ref::trace_light(truth_room, truth_room_and_sphere, view, area));

    // The static room baked once into the shadow probe.
    lc_probe probe{0};
    check(lc_test::bake_shadow_room_probe(ctx, room, meshes, 256, LC_MIPS_FILTERED, &probe), "shadow bake");

    std::vector<lc_light> lights;
    // radius 0: the softness rule; > 0: the area-light rule (softness ignored).
    auto make_light = [&](glm::vec3 position, lc_probe shadow_probe, uint32_t map_size, uint32_t taps,
                          float radius = 0.0f) {
        lc_light_desc d{};
        std::copy_n(glm::value_ptr(position), 3, d.position);
        d.shadow_probe = shadow_probe;
        d.softness = LC_DEFAULT_SOFTNESS;
        d.radius = radius;
        d.shadow_map_size = map_size;
        d.shadow_map_taps = taps;
        lc_light light{0};
        check(lc_light_create(ctx, &d, &light), "lc_light_create");
        lights.push_back(light);  // destroyed at the end
        return light;
    };
    lc_draw_desc room_draw = camera_draw(camera);
    room_draw.material.base_color[0] = room_draw.material.base_color[1] = room_draw.material.base_color[2] = 1.0f;
    Target target(size);

    // A shadow configuration: optional shadow-map pass, then the room lit.
    auto shadow_config = [&](const std::string& technique, const std::string& setting, lc_light light, uint32_t flags,
                             std::vector<lc_shadow_caster> casters, const Truth* truth) {
        lc_draw_desc d = room_draw;
        d.light = light;
        d.shadows = flags;
        if (!casters.empty()) check(lc_light_render_shadow_map(ctx, light, casters.data(), uint32_t(casters.size())), "shadow map");
        d.mesh = meshes[0];
        Config c;
        c.effect = "shadows";
        c.technique = technique;
        c.setting = setting;
        c.target = &target;
        c.truth = truth;
        c.variants.push_back(lc::detail::variant_for(ctx, d));
        c.frame = [this, d, light, casters, &target, &meshes]() mutable {
            if (!casters.empty())
                check(lc_light_render_shadow_map(ctx, light, casters.data(), uint32_t(casters.size())), "shadow map");
            target.begin();
            for (lc_mesh mesh : meshes) {
                d.mesh = mesh;
                check(lc_draw(ctx, &d), "lc_draw");
            }
        };
        return c;
    };

    std::vector<Config> group;
    group.push_back(shadow_config("shadow_map", "map=1024 pcf=4 room casters", make_light(light_position, {0}, 1024, 4),
                                  LC_SHADOWS_NO_CUBEMAP, room_casters, &room_truth));
    group.back().note = "baseline; the room's own meshes re-rendered into the map every frame";
    group.back().label = "SM 1024/4";
    const std::vector<uint32_t> map_sizes = opt.quick ? std::vector<uint32_t>{1024} : std::vector<uint32_t>{512, 1024, 2048};
    for (uint32_t map : map_sizes)
        for (uint32_t taps : {1u, 4u, 16u}) {
            if (map == 1024 && taps == 4) continue;  // the baseline
            group.push_back(shadow_config("shadow_map",
                                          "map=" + std::to_string(map) + " pcf=" + std::to_string(taps) + " room casters",
                                          make_light(light_position, {0}, map, taps), LC_SHADOWS_NO_CUBEMAP,
                                          room_casters, &room_truth));
            group.back().label = "SM " + std::to_string(map) + "/" + std::to_string(taps);
        }
    group.push_back(shadow_config("cubemap_soft", "bake=256 filtered softness=1.5",
                                  make_light(light_position, probe, 0, 0), 0, {}, &room_truth));
    group.back().label = "cube 1.5";
    group.push_back(shadow_config("cubemap_soft", "bake=256 filtered radius=0.25 (area-light rule)",
                                  make_light(light_position, probe, 0, 0, kLightRadius), 0, {}, &room_truth));
    group.back().label = "cube r.25";
    group.back().note = "the light's radius as the truth's; no factor to tune";
    group.push_back(shadow_config("cubemap+shadow_map", "bake=256 softness=1.5 + map=1024 pcf=4 sphere caster",
                                  make_light(light_position, probe, 1024, 4), 0, {sphere_caster}, &sphere_truth));
    group.back().note = "static room from the cubemap, dynamic sphere from the map; truth includes the sphere";
    group.back().label = "cube+SM";
    for (Config& c : group) c.baseline = 0;
    for (const Row& r : measure_group("shadows", group, reps())) rows.push_back(r);

    // Scaling with the number of lit, cubemap-shadowed passes over the room (one light each).
    const glm::vec3 positions[8] = {{5.0f, 3.5f, 0.5f},  {4.5f, 3.0f, -1.5f}, {6.0f, 4.5f, 1.2f},  {5.5f, 3.2f, -0.8f},
                                    {4.8f, 4.0f, 1.0f},  {6.5f, 3.8f, -0.2f}, {5.2f, 2.8f, 0.0f},  {4.6f, 3.6f, -1.0f}};
    std::vector<lc_light> pass_lights;
    for (const glm::vec3& p : positions) pass_lights.push_back(make_light(p, probe, 0, 0));
    group.clear();
    for (int n : {1, 2, 4, 8}) {
        lc_draw_desc d = room_draw;
        d.light = pass_lights[0];
        d.mesh = meshes[0];
        Config c;
        c.effect = "scaling_draws";
        c.technique = "cubemap_soft";
        c.setting = "lit_passes=" + std::to_string(n) + " draws=" + std::to_string(n * int(meshes.size()));
        c.baseline = 0;
        c.variants.push_back(lc::detail::variant_for(ctx, d));
        c.frame = [this, d, n, &target, &meshes, &pass_lights]() mutable {
            target.begin();
            for (int i = 0; i < n; ++i) {
                d.light = pass_lights[size_t(i)];
                for (lc_mesh mesh : meshes) {
                    d.mesh = mesh;
                    check(lc_draw(ctx, &d), "lc_draw");
                }
            }
        };
        group.push_back(c);
    }
    for (const Row& r : measure_group("lit draws", group, reps())) rows.push_back(r);

    // Scaling with the caster's triangle count through the shadow map.
    group.clear();
    std::vector<lc_mesh> tessellated;
    const lc_light map_light = make_light(light_position, {0}, 1024, 4);
    for (int n : {16, 32, 64, 128, 160}) {
        const lc_ref::Mesh m = lc_test::sphere(glm::vec3(0.0f), 1.0f, n, n);
        lc_mesh mesh{0};
        check(lc_test::create_module_mesh(ctx, m, &mesh), "caster");
        tessellated.push_back(mesh);
        lc_shadow_caster caster = sphere_caster;
        caster.mesh = mesh;
        Config c = shadow_config("shadow_map", "", map_light, LC_SHADOWS_NO_CUBEMAP, {caster}, nullptr);
        c.effect = "scaling_casters";
        c.setting = "map=1024 pcf=4 caster_triangles=" + std::to_string(m.indices.size() / 3);
        c.baseline = 0;
        group.push_back(c);
    }
    for (const Row& r : measure_group("caster triangles", group, reps())) rows.push_back(r);

    for (lc_light l : lights) check(lc_light_destroy(ctx, l), "light destroy");
    for (lc_mesh m : tessellated) check(lc_mesh_destroy(ctx, m), "mesh destroy");
}

// ---------------------------------------------------------------------------
// Bake stages and bytes per probe (the textured room, baked by the module)

void Bench::bake() {
    const lc_test::Room room;
    std::vector<lc_mesh> meshes;
    std::vector<lc_texture> textures;
    std::vector<lc_bake_item> items;
    std::vector<lc_test::RgbaImage> keep;
    const std::vector<lc_ref::Mesh> walls = lc_test::room_walls(room);
    for (size_t w = 0; w < walls.size(); ++w) {
        lc_mesh mesh{0};
        check(lc_test::create_module_mesh(ctx, walls[w], &mesh), "wall");
        const lc_ref::Texture tex = lc_test::wall_texture(int(w));
        lc_texture_desc td{};
        td.image = {tex.width, tex.height, tex.rgba8.data()};
        lc_texture texture{0};
        check(lc_texture_create(ctx, &td, &texture), "wall texture");
        meshes.push_back(mesh);
        textures.push_back(texture);
        lc_bake_item item{};
        item.mesh = mesh;
        item.material.base_color[0] = item.material.base_color[1] = item.material.base_color[2] = 1.0f;
        item.material.base_texture = texture;
        items.push_back(item);
    }
    const fs::path scratch = fs::temp_directory_path() / ("lc_bench_" + std::to_string(::getpid()));
    fs::create_directories(scratch);
    auto bake_desc = [&](uint32_t s, lc_mip_mode mips, lc_pixel_format format) {
        lc_bake_desc d{};
        std::copy_n(glm::value_ptr(room.capture), 3, d.position);
        d.size = s;
        d.mips = mips;
        d.format = format;
        d.items = items.data();
        d.item_count = uint32_t(items.size());
        return d;
    };
    const int bake_reps = 5;  // a bake or an ASTC encode is seconds, not milliseconds
    for (uint32_t s : opt.quick ? std::vector<uint32_t>{256} : std::vector<uint32_t>{256, 512}) {
        const std::string at = "size=" + std::to_string(s);
        std::vector<Config> group;
        const std::pair<const char*, lc_mip_mode> stages[] = {
            {"faces LC_MIPS_NONE", LC_MIPS_NONE}, {"faces + LC_MIPS_GENERATE", LC_MIPS_GENERATE},
            {"faces + LC_MIPS_FILTERED", LC_MIPS_FILTERED}};
        for (const auto& [name, mips] : stages) {
            Config c;
            c.effect = "bake";
            c.technique = "lc_cubemap_bake";
            c.setting = std::string(name) + " " + at;
            c.baseline = 0;
            const lc_bake_desc d = bake_desc(s, mips, LC_FORMAT_RGBA8);
            c.frame = [this, d]() {
                lc_cubemap cubemap{0};
                check(lc_cubemap_bake(ctx, &d, &cubemap), "lc_cubemap_bake");
                check(lc_cubemap_destroy(ctx, cubemap), "cubemap destroy");
            };
            group.push_back(c);
        }
        // What is saved: the filtered chain, in each format a probe can ship in.
        lc_cubemap rgba8{0}, rgba16f{0};
        lc_bake_desc d8 = bake_desc(s, LC_MIPS_FILTERED, LC_FORMAT_RGBA8), d16 = bake_desc(s, LC_MIPS_FILTERED, LC_FORMAT_RGBA16F);
        check(lc_cubemap_bake(ctx, &d8, &rgba8), "bake rgba8");
        check(lc_cubemap_bake(ctx, &d16, &rgba16f), "bake rgba16f");
        struct Save {
            const char* name;
            lc_cubemap cubemap;
            lc_ktx_encoding encoding;
        };
        const Save saves[] = {{"RGBA8", rgba8, LC_KTX_AS_IS}, {"RGBA16F", rgba16f, LC_KTX_AS_IS},
                              {"ASTC_4x4", rgba8, LC_KTX_ASTC_4x4}, {"ASTC_8x8", rgba8, LC_KTX_ASTC_8x8}};
        std::vector<std::string> paths;
        for (const Save& save : saves) {
            const std::string path = (scratch / (std::string(save.name) + "_" + std::to_string(s) + ".ktx")).string();
            paths.push_back(path);
            Config c;
            c.effect = "bake";
            c.technique = "lc_cubemap_save_ktx";
            c.setting = std::string(save.name) + " filtered mips " + at;
            c.baseline = 0;
            c.frame = [this, save, path]() {
                lc_ktx_save_desc k{};
                k.path = path.c_str();
                k.encoding = save.encoding;
                check(lc_cubemap_save_ktx(ctx, save.cubemap, &k), "lc_cubemap_save_ktx");
            };
            group.push_back(c);
        }
        std::vector<Row> measured = measure_group("bake " + at, group, bake_reps, 1);
        for (size_t i = 0; i < measured.size(); ++i) {
            if (i >= 3) {
                const auto bytes = fs::file_size(paths[i - 3]);
                measured[i].setting += " bytes=" + std::to_string(bytes);
                measured[i].note = "bytes per probe (KTX file, all mip levels)";
            }
            rows.push_back(measured[i]);
        }
        check(lc_cubemap_destroy(ctx, rgba8), "destroy");
        check(lc_cubemap_destroy(ctx, rgba16f), "destroy");
    }
    fs::remove_all(scratch);
    for (lc_mesh m : meshes) check(lc_mesh_destroy(ctx, m), "mesh destroy");
    for (lc_texture t : textures) check(lc_texture_destroy(ctx, t), "texture destroy");
}

// ---------------------------------------------------------------------------
// Precision: the corrected lookup direction at fp32 and emulated fp16 over
// the stability work's extreme matrix (tests/stability), in texels of a
// 256^2 face against the exact answer. CPU arithmetic: nothing to time.

void Bench::precision() {
    using lc::detail::Half;
    const std::vector<lc_stability::Case> matrix = lc_stability::extreme_matrix();
    auto add = [&](const std::string& technique, glm::dvec3 (*direction)(const lc_stability::Case&), double margin) {
        std::vector<double> errors;
        for (const lc_stability::Case& c : matrix) {
            const double e = lc_stability::angle_in_texels(direction(c), lc_stability::exact_direction(c, margin));
            if (std::isfinite(e)) errors.push_back(e);
        }
        std::sort(errors.begin(), errors.end());
        Row r;
        r.effect = "precision";
        r.technique = technique + " (texels)";
        r.plot = OnPlot::kNone;
        r.pixels = errors.size();
        r.has_error = !errors.empty();
        if (r.has_error) {
            double sum = 0;
            for (double e : errors) sum += e;
            r.mean_err = sum / double(errors.size());
            r.p99_err = errors[size_t(std::ceil(0.99 * double(errors.size()))) - 1];  // nearest rank
        }
        char text[200];
        std::snprintf(text, sizeof text, "%zu cases, error in texels of a 256^2 face; max %.3g; non-finite %zu",
                      matrix.size(), r.has_error ? errors.back() : 0.0, matrix.size() - errors.size());
        r.setting = text;
        rows.push_back(r);
    };
    add("robust fp32", lc_stability::robust_direction<float>, lc_stability::inside_margin<float>());
    add("robust fp16", lc_stability::robust_direction<Half>, lc_stability::inside_margin<Half>());
    add("naive fp32", lc_stability::naive_direction<float>, lc_stability::inside_margin<float>());
    add("naive fp16", lc_stability::naive_direction<Half>, lc_stability::inside_margin<Half>());
    progress("precision: %zu extreme-matrix cases at fp32 and fp16", matrix.size());
}

// ---------------------------------------------------------------------------
// Static cost per shader variant: ops in optimized SPIR-V

struct StaticCost {
    bool ok = false;
    int alu = 0, fetches = 0, total = 0;
    std::string why;  // when not ok
};

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool is_tool(const char* path) { return path && *path && !std::strstr(path, "NOTFOUND"); }

// The ES 3.00 fragment source compiled as ES 3.10 for OpenGL SPIR-V (-G; SPIR-V
// needs ES >= 3.10, and auto-mapped locations and bindings since the module's
// uniforms carry none), optimized (-O), then disassembled and counted.
StaticCost static_cost(lc::detail::VariantKey key, const fs::path& folder) {
    StaticCost cost;
    if (!is_tool(LC_GLSLANG_VALIDATOR) || !is_tool(LC_SPIRV_OPT) || !is_tool(LC_SPIRV_DIS)) {
        cost.why = "glslangValidator, spirv-opt or spirv-dis missing";
        return cost;
    }
    std::string source = lc::detail::variant_source(key, lc::detail::ShaderStage::kFragment);
    const std::string version = "#version 300 es";
    if (source.compare(0, version.size(), version) == 0) source.replace(0, version.size(), "#version 310 es");
    const std::string name = lc::detail::variant_name(key);
    const fs::path frag = folder / (name + ".frag"), spv = folder / (name + ".spv"), opt = folder / (name + ".opt.spv"),
                   dis = folder / (name + ".spvasm"), log = folder / (name + ".log");
    std::ofstream(frag) << source;
    const std::string cmd = std::string(LC_GLSLANG_VALIDATOR) + " -G --auto-map-locations --auto-map-bindings -o '" +
                            spv.string() + "' '" + frag.string() + "' > '" + log.string() + "' 2>&1 && " + LC_SPIRV_OPT +
                            " -O '" + spv.string() + "' -o '" + opt.string() + "' >> '" + log.string() + "' 2>&1 && " +
                            LC_SPIRV_DIS + " '" + opt.string() + "' -o '" + dis.string() + "' >> '" + log.string() +
                            "' 2>&1";
    if (std::system(cmd.c_str()) != 0) {
        cost.why = "compile failed: " + read_text(log).substr(0, 200);
        return cost;
    }
    std::istringstream lines(read_text(dis));
    for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string op;
        while (words >> op && op.compare(0, 2, "Op") != 0) {
        }
        if (op.compare(0, 2, "Op") != 0) continue;
        auto starts = [&](const char* p) { return op.compare(0, std::strlen(p), p) == 0; };
        if (starts("OpImage")) ++cost.fetches, ++cost.total;
        else if (starts("OpF") || starts("OpI") || starts("OpS") && (starts("OpSDiv") || starts("OpSMod") || starts("OpSNegate") || starts("OpSLessThan") || starts("OpSGreaterThan")) ||
                 starts("OpExtInst") || starts("OpDot") || starts("OpVectorTimes") || starts("OpMatrixTimes") ||
                 starts("OpOuterProduct") || starts("OpSelect") || starts("OpLogical") || starts("OpU") ||
                 starts("OpConvert") || starts("OpTranspose"))
            ++cost.alu, ++cost.total;
        else if (!starts("OpDecorate") && !starts("OpName") && !starts("OpMemberName") && !starts("OpType") &&
                 !starts("OpConstant") && !starts("OpCapability") && !starts("OpExt") && !starts("OpMemoryModel") &&
                 !starts("OpEntryPoint") && !starts("OpExecutionMode") && !starts("OpSource") && !starts("OpVariable") &&
                 !starts("OpFunction") && !starts("OpLabel") && !starts("OpMemberDecorate") && !starts("OpModuleProcessed"))
            ++cost.total;  // loads, stores, composites, branches, phis
    }
    cost.ok = true;
    return cost;
}

// ---------------------------------------------------------------------------
// Output

std::string fmt(double v, int decimals = 3) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// An error figure: fixed decimals, or 2 significant digits under 1, where
// fixed decimals lose it (the precision rows' fp32 errors are ~1e-4 texels).
std::string error_cell(double v, int decimals) {
    if (v == 0 || std::abs(v) >= 1) return fmt(v, decimals);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2g", v);
    return buf;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

void write_csv(const std::vector<Row>& rows, const fs::path& path) {
    std::ofstream out(path);
    out << "effect,technique,setting,ms_median,ms_min,ms_max,ratio,baseline,mean_err,p99_err\n";
    for (const Row& r : rows) {
        out << csv_field(r.effect) << ',' << csv_field(r.technique) << ',' << csv_field(r.setting) << ',';
        if (r.timed) out << fmt(r.ms_median) << ',' << fmt(r.ms_min) << ',' << fmt(r.ms_max) << ',' << fmt(r.ratio) << ',' << csv_field(r.baseline) << ',';
        else out << ",,,,,";
        if (r.has_error) out << error_cell(r.mean_err, 3) << ',' << error_cell(r.p99_err, 3);
        else out << ',';
        out << '\n';
    }
}

const lc_bench::Rgb kPalette[] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {148, 103, 189}, {255, 127, 14},
                                  {23, 190, 207}, {140, 86, 75}, {227, 119, 194}};

// A Pareto plot of one effect: error (mean) against ms, colour per technique,
// each point labelled with its row's label in summary.md.
std::string pareto_plot(const std::vector<Row>& rows, const std::string& effect, const fs::path& out) {
    lc_bench::Plot plot;
    std::vector<std::string> techniques;
    bool off_front = false;
    for (const Row& r : rows) {
        if (r.effect != effect || !r.has_error || r.plot == OnPlot::kNone) continue;
        auto it = std::find(techniques.begin(), techniques.end(), r.technique);
        if (it == techniques.end()) it = techniques.insert(techniques.end(), r.technique);
        const size_t colour = size_t(it - techniques.begin()) % (sizeof kPalette / sizeof kPalette[0]);
        plot.points.push_back({r.ms_median, r.mean_err, kPalette[colour], r.label, r.plot == OnPlot::kFront});
        off_front |= r.plot == OnPlot::kPoint;
    }
    plot.lines.push_back({lc_bench::pareto_front(plot.points), {60, 60, 60}});
    const std::string file = "pareto_" + effect + ".png";
    lc_bench::write_plot_png(plot, (out / file).string());
    std::string legend = "`" + file + "`: x = ms (median), y = mean error (0-255), grey line = Pareto front, label = the "
                         "table's label column";
    if (off_front)
        legend += " (points drawn in their own mesh's view, the per-vertex rows \"pv ...\" of the per-mesh groups, are "
                  "plotted but left out of the front: their ms is of another view; the per-mesh infinite and per-fragment "
                  "rows are in the table only)";
    legend += "; colours: ";
    const char* names[] = {"blue", "red", "green", "purple", "orange", "cyan", "brown", "pink"};
    for (size_t i = 0; i < techniques.size(); ++i)
        legend += std::string(i ? ", " : "") + names[i % 8] + " = " + techniques[i];
    return legend;
}

std::string machine_line() {
    struct utsname u {};
    uname(&u);
    std::string cpu = "unknown CPU";
    std::ifstream info("/proc/cpuinfo");
    for (std::string line; std::getline(info, line);)
        if (line.compare(0, 10, "model name") == 0) {
            cpu = line.substr(line.find(':') + 2);
            break;
        }
    return cpu + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads, " + u.sysname + " " + u.release;
}


const Row* find_row(const std::vector<Row>& rows, const std::string& effect, const std::string& technique,
                    const std::string& setting_prefix) {
    for (const Row& r : rows)
        if (r.effect == effect && r.technique == technique && r.setting.compare(0, setting_prefix.size(), setting_prefix) == 0)
            return &r;
    return nullptr;
}

// "a, b, c" ratios per doubling of `x` between consecutive rows, and a verdict
// against `linear` (the ratio a cost proportional to x gives per doubling).
std::string doubling_report(const std::vector<std::pair<double, double>>& xy, const std::string& what) {
    std::string s;
    std::string verdict;
    int linear_from = -1;
    for (size_t i = 1; i < xy.size(); ++i) {
        const double steps = std::log2(xy[i].first / xy[i - 1].first);
        const double per_doubling = std::pow(xy[i].second / xy[i - 1].second, 1.0 / steps);
        s += (i > 1 ? ", " : "") + fmt(per_doubling, 2) + " (" + fmt(xy[i - 1].first, 0) + "->" + fmt(xy[i].first, 0) + ")";
        if (per_doubling >= 1.7 && linear_from < 0) linear_from = int(i - 1);
        if (per_doubling < 1.7 && linear_from >= 0) linear_from = -2;  // linear, then not: noted below
    }
    if (linear_from == -1) verdict = "sub-linear over the whole range: a fixed per-frame cost dominates (linear would be 2.00 per doubling of " + what + ")";
    else if (linear_from == -2) verdict = "not monotonic in its growth; see the rows";
    else if (linear_from == 0) verdict = "close to linear in " + what + " over the whole range (2.00 = linear)";
    else verdict = "sub-linear up to " + fmt(xy[size_t(linear_from)].first, 0) + " (fixed cost), then close to linear in " + what + " (2.00 = linear)";
    return "time ratio per doubling of " + what + ": " + s + ". " + verdict + ".";
}

// The per-vertex target: mean error under 2/255 on the demo's meshes (its
// floor's cell size, the sphere for its lathe pieces), or where it breaks.
void per_vertex_target(const std::vector<Row>& rows, std::ostream& md) {
    constexpr double kTarget = 2.0;
    std::string list;
    const Row *demo = nullptr, *ball = nullptr, *two = nullptr, *coarse = nullptr, *finest = nullptr, *meets = nullptr;
    for (const Row& r : rows) {
        if (r.technique != "local_box per_vertex") continue;
        const Row* pf = find_row(rows, r.effect, "local_box", r.setting);
        list += std::string(list.empty() ? "" : "; ") + r.effect + " " + r.setting.substr(r.setting.find(' ') + 1) + " " +
                fmt(r.mean_err, 2) + (pf ? " (per fragment " + fmt(pf->mean_err, 2) + ")" : "") + " at " + fmt(r.ratio, 2) +
                "x the per-fragment cost";
        if (r.effect != "reflection") continue;
        if (r.setting.find("demo density") != std::string::npos) demo = &r;
        if (r.setting.find("sphere 48x96") != std::string::npos) ball = &r;
        if (r.setting.find("2 triangles") != std::string::npos) two = &r;
        if (r.setting.find("8x8 ") != std::string::npos) coarse = &r;
        if (r.setting.find(" floor ") != std::string::npos) {
            finest = &r;  // the floor rows run coarse to fine
            if (!meets && r.mean_err < kTarget) meets = &r;
        }
    }
    md << "- **Per-vertex correction: mean error under 2/255 on the demo's meshes, or say where it breaks**: mean error per "
          "vertex, mesh by mesh: " << list << ".";
    if (!demo || !ball) return void(md << "\n");
    auto verdict = [&](const Row* r) { return fmt(r->mean_err, 2) + (r->mean_err < kTarget ? " (met)" : " (missed)"); };
    md << " On the demo's meshes: the floor at the demo's cell size (0.167 m: 24x24 quads on this 4 m floor) " << verdict(demo)
       << "; the 48x96 mirror sphere, standing in for the lathe pieces, " << verdict(ball) << ".";
    if (two && coarse) {
        const Row* pf = find_row(rows, "reflection", "local_box", demo->setting);
        md << " Where it breaks: across large triangles near the box, where the corrected direction is far from linear "
              "over a triangle: the floor of 2 triangles " << fmt(two->mean_err, 1) << ", cut 8x8 " << fmt(coarse->mean_err, 1)
           << ". The error falls as the cells shrink (the floor rows above), but at the demo's floor density it is "
           << fmt(demo->mean_err, 2) << (pf ? " against per fragment's " + fmt(pf->mean_err, 2) + " on the same view" : "")
           << (demo->mean_err < kTarget ? ": under the target." : ": the demo's --quality low floor misses the target. ");
        if (demo->mean_err >= kTarget) {
            if (meets) md << "The coarsest floor measured that meets it is " << meets->setting.substr(meets->setting.find("floor")) << ".";
            else md << "No floor cut measured meets it (the finest, " << finest->setting.substr(finest->setting.find("floor"))
                    << ", is " << fmt(finest->mean_err, 2) << "), while per fragment is " << (pf ? fmt(pf->mean_err, 2) : "?")
                    << " on any cut: on this view the target is within reach of per-fragment correction only.";
        }
    }
    md << "\n";
}

void write_markdown(const Bench& bench, const std::map<lc::detail::VariantKey, StaticCost>& costs, const fs::path& out,
                    double seconds) {
    const std::vector<Row>& rows = bench.rows;
    std::ofstream md(out / "summary.md");
    md << "# Speed against accuracy\n\n"
       << "Generated by `build/bench/speed_accuracy --out " << bench.opt.out << (bench.opt.quick ? " --quick" : "")
       << "` (bench/speed_accuracy.cpp); do not edit by hand.\n\n"
       << "- machine: " << machine_line() << "\n"
       << "- backend: " << lc_platform_backend_name(lc_platform_get_backend(bench.platform)) << "; renderer: "
       << lc_platform_renderer(bench.platform) << "; GL: " << lc_platform_gl_version(bench.platform) << "\n"
       << "- output resolution: " << bench.size << "x" << bench.size << " (the scaling rows state their own)\n"
       << "- cubemap: " << kMainCubemap << "^2 faces wherever a row does not state its size; shadow probe baked at 256^2, LC_MIPS_FILTERED\n"
       << "- run: " << (bench.opt.quick ? "--quick" : "full") << ", " << bench.reps()
       << " timed rounds per configuration (bake stages: 5) after warm-up, each frame bounded by glFinish; "
       << "took " << fmt(seconds, 0) << " s; load average (1, 5, 15 min) at its start: " << bench.load_at_start << "\n"
       << "- ms: median (min-max) of the timed rounds. ratio: median over rounds of this row / its baseline row in the same round "
       << "(baseline and candidates are run round-robin). Errors: mean and 99th percentile of the per-channel RGB difference in "
       << "0-255 against the Embree ground truth of the same view, over the surface's pixels eroded by one; "
       << "except the precision rows, whose errors are in texels of a 256^2 cubemap face (their technique says so).\n\n";

    const std::pair<const char*, const char*> sections[] = {
        {"reflection", "Mirror floor and mirror sphere in the textured room. Rows with roughness 0.3 read a LC_MIPS_FILTERED chain and are compared with the sharp mirror truth, so their error is mostly the intended blur, not a defect."},
        {"refraction", "Glass sphere, ior 1.5. With Fresnel the truth mixes the single-interface refraction and the reflection by Schlick's F of the hit's normal. The `single_interface` row compares the module's one interface with the solid's two-interface truth (kTwoInterfaces): the error of the approximation itself."},
        {"shadows", "The room with two windows, light outside, white surfaces (lit = N.L * visibility). Truth: a spherical area light of radius 0.25 m (trace_light, as shadow_test's soft test). Shadow-map rows render the room's own meshes into the light's map every frame (cost included) and draw with LC_SHADOWS_NO_CUBEMAP."},
        {"bake", "The textured room baked by lc_cubemap_bake (time per probe, including the read-back to the CPU copy), and lc_cubemap_save_ktx of the filtered chain; bytes per probe in the setting."},
        {"scaling_resolution", "Mirror floor + sphere at growing output resolution."},
        {"scaling_draws", "N lit passes over the room, each with its own light and cubemap shadows (draws = passes x room meshes)."},
        {"scaling_casters", "One sphere caster of growing tessellation through a 1024^2 shadow map, PCF 4, plus the lit room."},
        {"precision", "The corrected lookup direction computed on the CPU over the stability work's extreme matrix (tests/stability: zero and axial directions, points on and outside the box, boxes from 1 mm to 1:10000 aspect, offsets to 1e5), at fp32 and at emulated fp16 (lc::detail::Half, the mediump epsilon and margin), by the module's robust formulation and the seed's naive one. **mean err and p99 err are in texels of a 256^2 face here, not 0-255**: the angle to the exact double-precision answer; the non-finite results are counted in the setting and left out of the mean and p99. No timing: CPU emulation says nothing of a GPU's speed."},
    };
    for (const auto& [effect, text] : sections) {
        md << "## " << effect << "\n\n" << text << "\n\n| label | technique | setting | ms median (min-max) | ratio | baseline | mean err | p99 err | note |\n|---|---|---|---|---|---|---|---|---|\n";
        for (const Row& r : rows) {
            if (r.effect != effect) continue;
            md << "| " << r.label << " | " << r.technique << " | " << r.setting << " | ";
            if (r.timed)
                md << fmt(r.ms_median, 2) << " (" << fmt(r.ms_min, 2) << "-" << fmt(r.ms_max, 2) << ") | " << fmt(r.ratio, 3)
                   << " | " << r.baseline;
            else
                md << " |  | ";
            md << " | " << (r.has_error ? error_cell(r.mean_err, 2) : "") << " | " << (r.has_error ? error_cell(r.p99_err, 1) : "")
               << " | " << r.note << " |\n";
        }
        md << "\n";
        if (std::string(effect) == "reflection" || std::string(effect) == "refraction" || std::string(effect) == "shadows")
            md << pareto_plot(rows, effect, out) << ".\n\n";
    }

    // Targets.
    md << "## Targets\n\n";
    const Row* local1024 = find_row(rows, "scaling_resolution", "local_box", "output=1024 ");
    if (local1024)
        md << "- **Local correction at most 1.10x the infinite cubemap at 1024^2 output**: measured " << fmt(local1024->ratio, 3)
           << "x (" << fmt(local1024->ms_median, 2) << " ms against " << fmt(local1024->ms_median / local1024->ratio, 2) << " ms). "
           << (local1024->ratio <= 1.10 ? "Met." : "Missed by " + fmt(100.0 * (local1024->ratio / 1.10 - 1.0), 1) +
               "%: on llvmpipe the fragment shader runs on the CPU, so the correction's ray/box ALU (see the static costs: "
               "the box variant's extra ops over the infinite one) is paid in full, with no latency to hide it behind as on a GPU.")
           << "\n";
    const Row* cube = find_row(rows, "shadows", "cubemap_soft", "");
    const Row* base = find_row(rows, "shadows", "shadow_map", "map=1024 pcf=4");
    if (cube && base) {
        const bool cheap = cube->ratio <= 0.5, accurate = cube->mean_err <= base->mean_err;
        md << "- **Cubemap soft shadows at most half the runtime shadow map of the same room, at an error no worse**: cost "
           << fmt(cube->ratio, 3) << "x the 1024^2/PCF4 map (" << fmt(cube->ms_median, 2) << " vs " << fmt(base->ms_median, 2)
           << " ms), mean error " << fmt(cube->mean_err, 2) << " vs " << fmt(base->mean_err, 2) << " (p99 " << fmt(cube->p99_err, 1)
           << " vs " << fmt(base->p99_err, 1) << "). Cost " << (cheap ? "met" : "missed by " + fmt(100.0 * (cube->ratio / 0.5 - 1.0), 1) + "%")
           << "; error " << (accurate ? "met" : "missed (" + fmt(cube->mean_err / base->mean_err, 2) + "x the map's)") << ".";
        const Row* best = nullptr;
        for (const Row& r : rows)
            if (r.effect == "shadows" && r.technique == "shadow_map" && (!best || r.mean_err < best->mean_err)) best = &r;
        if (best)
            md << " The most accurate shadow map measured (" << best->setting << ") has mean error " << fmt(best->mean_err, 2)
               << " at " << fmt(best->ms_median, 2) << " ms; the cubemap shadows cost " << fmt(cube->ms_median / best->ms_median, 3)
               << "x that.";
        if (const Row* area = find_row(rows, "shadows", "cubemap_soft", "bake=256 filtered radius="))
            md << " The area-light rule (lc_light_desc.radius = the truth's 0.25 m) costs " << fmt(area->ratio, 3)
               << "x the map at mean error " << fmt(area->mean_err, 2) << " (p99 " << fmt(area->p99_err, 1) << "), with no factor to tune.";
        md << " The map is hard (PCF only softens a texel or two) while the truth is an area light, so its error is mostly the missing penumbra; "
              "the cubemap's softness widens with distance from the opening as the truth's does.\n";
    }
    per_vertex_target(rows, md);
    md << "\n";

    // Scaling.
    md << "## Scaling\n\n";
    {
        std::vector<std::pair<double, double>> local, infinite;
        lc_bench::Plot plot;
        for (const Row& r : rows)
            if (r.effect == "scaling_resolution") {
                const double s = std::stod(r.setting.substr(r.setting.find('=') + 1));
                (r.technique == "local_box" ? local : infinite).emplace_back(s * s, r.ms_median);
                plot.points.push_back({s, r.ms_median, kPalette[r.technique == "local_box" ? 1 : 0], ""});
            }
        lc_bench::PlotSeries a{{}, kPalette[1]}, b{{}, kPalette[0]};
        for (auto [p, ms] : local) a.points.emplace_back(std::sqrt(p), ms);
        for (auto [p, ms] : infinite) b.points.emplace_back(std::sqrt(p), ms);
        plot.lines = {a, b};
        plot.log_x = plot.log_y = true;
        lc_bench::write_plot_png(plot, (out / "scaling_resolution.png").string());
        md << "- output resolution, local box: " << doubling_report(local, "pixel count") << "\n"
           << "- output resolution, infinite: " << doubling_report(infinite, "pixel count") << "\n"
           << "  (`scaling_resolution.png`: x = output side in pixels, y = ms, both log; red = local_box, blue = infinite.)\n";
    }
    {
        std::vector<std::pair<double, double>> xy;
        for (const Row& r : rows)
            if (r.effect == "scaling_draws") xy.emplace_back(std::stod(r.setting.substr(r.setting.find('=') + 1)), r.ms_median);
        md << "- lit + shadowed passes: " << doubling_report(xy, "passes") << "\n";
    }
    {
        std::vector<std::pair<double, double>> xy;
        for (const Row& r : rows)
            if (r.effect == "scaling_casters") xy.emplace_back(std::stod(r.setting.substr(r.setting.rfind('=') + 1)), r.ms_median);
        md << "- caster triangles through the shadow map: " << doubling_report(xy, "triangles") << "\n\n";
    }

    md << "## Static cost per shader variant\n\n"
       << "Fragment stage of each variant the rows drew with (lc::detail::variant_source), compiled as ES 3.10 to OpenGL SPIR-V "
          "(`glslangValidator -G --auto-map-locations --auto-map-bindings`; SPIR-V needs ES >= 3.10 and the module's uniforms carry "
          "no locations), `spirv-opt -O`, `spirv-dis`. Counts are static (every branch counted once), independent of this machine: "
          "fetches = OpImage* ops, ALU = OpF*/OpI*/OpU*/OpS* arithmetic, OpExtInst (GLSL.std.450), OpDot, OpVectorTimes*, "
          "OpMatrixTimes*, OpSelect, OpLogical*, conversions; all = every instruction in function bodies (also loads, composites, "
          "branches); a loop body counts once, so PCF 16 (a loop) counts as PCF 4. The shadow map's depth pass is not a library variant and is not counted.\n\n"
       << "| variant | ALU ops | texture fetches | all ops |\n|---|---|---|---|\n";
    for (const auto& [key, c] : costs) {
        md << "| " << lc::detail::variant_name(key) << " | ";
        if (c.ok) md << c.alu << " | " << c.fetches << " | " << c.total << " |\n";
        else md << " |  |  | (" << c.why << ") |\n";
    }
    md << "\n## Not measured yet\n\n"
       << "- A mediump (fp16) shader variant on a GPU: the module builds highp variants only; the precision rows emulate fp16 on "
          "the CPU (lc::detail::Half, the mediump epsilon and margin) over the extreme matrix instead, with no timing.\n"
       << "- Per-vertex correction on the chess-room demo's own meshes: the floor grid at the demo's cell size and the 48x96 "
          "sphere (for the 64-segment lathe pieces) stand in for them, in the textured room.\n";
}

}  // namespace

int main(int argc, char** argv) {
    Options opt;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "speed_accuracy: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--quick") opt.quick = true;
        else if (a == "--out") opt.out = value();
        else if (a == "--size") opt.size = uint32_t(std::strtoul(value().c_str(), nullptr, 10));
        else if (a == "--backend") {
            const std::string name = value();
            if (!lc_platform_backend_from_name(name.c_str(), &opt.backend)) {
                std::fprintf(stderr, "speed_accuracy: unknown backend %s\n", name.c_str());
                return 2;
            }
        } else {
            std::fprintf(stderr,
                         "usage: speed_accuracy [--quick] [--out DIR] [--backend egl-surfaceless|osmesa] [--size N]\n");
            return a == "--help" ? 0 : 2;
        }
    }
    const auto start = std::chrono::steady_clock::now();
    Bench bench;
    bench.opt = opt;
    {
        std::ifstream load("/proc/loadavg");
        std::string one, five, fifteen;
        load >> one >> five >> fifteen;
        bench.load_at_start = one.empty() ? "unknown" : one + ", " + five + ", " + fifteen;
    }
    bench.size = opt.size ? opt.size : (opt.quick ? 256 : 512);
    const fs::path out(opt.out);
    fs::create_directories(out);

    lc_platform_desc pd{};
    pd.backend = opt.backend;
    pd.width = pd.height = 16;  // every draw goes to the benchmark's own framebuffers
    char error[512] = "";
    bench.platform = lc_platform_create(&pd, error, sizeof error);
    if (!bench.platform) {
        std::fprintf(stderr, "speed_accuracy: %s\n", error);
        return 1;
    }
    gl.load(bench.platform);
    lc_context_desc cd{};
    cd.get_proc_address = lc_platform_get_proc_address;
    cd.loader_user = bench.platform;
    cd.log = log_to_stderr;
    check(lc_context_create(&cd, &bench.ctx), "lc_context_create");
    progress("%s on %s (%s), output %u^2, %s run", lc_platform_backend_name(lc_platform_get_backend(bench.platform)),
             lc_platform_renderer(bench.platform), lc_platform_gl_version(bench.platform), bench.size,
             opt.quick ? "quick" : "full");

    bench.reflection_and_refraction();
    bench.shadows();
    bench.bake();
    bench.precision();

    // Static costs of every variant the rows drew with.
    std::set<lc::detail::VariantKey> keys;
    for (const Row& r : bench.rows) keys.insert(r.variants.begin(), r.variants.end());
    const fs::path shader_folder = fs::temp_directory_path() / ("lc_bench_spirv_" + std::to_string(::getpid()));
    fs::create_directories(shader_folder);
    std::map<lc::detail::VariantKey, StaticCost> costs;
    for (auto key : keys) costs[key] = static_cost(key, shader_folder);
    fs::remove_all(shader_folder);
    progress("static costs of %zu variants counted", costs.size());

    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_csv(bench.rows, out / "summary.csv");
    write_markdown(bench, costs, out, seconds);
    progress("wrote %s/summary.csv, summary.md and plots in %.0f s", out.string().c_str(), seconds);

    lc_context_destroy(bench.ctx);
    lc_platform_destroy(bench.platform);
    return 0;
}
