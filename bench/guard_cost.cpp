// The cost of the host-state guard per draw: N lc_draw calls of a tiny mesh
// into a small target, timed three ways:
//   restore  - the default: every call saves and restores the host's state;
//   skip     - LC_CONTEXT_SKIP_STATE_RESTORE: no glGet*, no restore;
//   pass     - the default flags, the N draws between lc_begin and lc_end:
//              one save and one restore for all of them.
// Each round ends with glFinish, so the GPU work (a few pixels) is inside the
// time and the same in every mode; what differs is the guard. The figure is
// the median over rounds of (round time / N), and its ratio to `skip`.
//
// Usage: guard_cost [--backend egl-surfaceless|osmesa|...] [--draws N] [--rounds R]
// Prints a Markdown table (bench/results/guard_cost.md is its output).
// Self-contained: the public API and the offscreen platform only.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "localcube/localcube.h"
#include "localcube/platform.h"

namespace {

struct Options {
    lc_platform_backend backend = LC_PLATFORM_AUTO;
    int draws = 2000;
    int rounds = 15;
};

bool parse(int argc, char** argv, Options* o) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (i + 1 >= argc) return false;
        const char* value = argv[++i];
        if (arg == "--backend") {
            if (!lc_platform_backend_from_name(value, &o->backend)) return false;
        } else if (arg == "--draws") {
            o->draws = std::atoi(value);
        } else if (arg == "--rounds") {
            o->rounds = std::atoi(value);
        } else {
            return false;
        }
    }
    return o->draws > 0 && o->rounds > 0;
}

void log_errors(lc_log_level level, const char* message, void*) {
    if (level == LC_LOG_ERROR) std::fprintf(stderr, "localcube: %s\n", message);
}

enum class Mode { kRestore, kSkip, kPass };
const char* mode_name(Mode m) { return m == Mode::kRestore ? "restore" : m == Mode::kSkip ? "skip" : "pass"; }

// One context of the mode's flags with a tiny scene: a triangle, a 4^2
// cubemap behind a box probe, and a light with a 16^2 shadow map.
struct Scene {
    lc_context* ctx = nullptr;
    lc_mesh mesh{0};
    lc_cubemap cubemap{0};
    lc_probe probe{0};
    lc_light light{0};

    bool make(lc_platform* platform, uint32_t flags) {
        lc_context_desc desc{};
        desc.get_proc_address = lc_platform_get_proc_address;
        desc.loader_user = platform;
        desc.log = log_errors;
        desc.flags = flags;
        if (lc_context_create(&desc, &ctx) != LC_OK) return false;
        const float positions[] = {-0.5f, -0.5f, 0.0f, 0.5f, -0.5f, 0.0f, 0.0f, 0.5f, 0.0f};
        const float normals[] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
        lc_mesh_desc m{};
        m.positions = positions;
        m.normals = normals;
        m.vertex_count = 3;
        if (lc_mesh_create(ctx, &m, &mesh) != LC_OK) return false;
        std::vector<uint8_t> texels(4 * 4 * 4, 100);
        lc_cubemap_desc c{};
        for (auto& face : c.faces) face = lc_image{4, 4, texels.data()};
        if (lc_cubemap_create(ctx, &c, &cubemap) != LC_OK) return false;
        lc_probe_desc p{};
        p.cubemap = cubemap;
        p.proxy = LC_PROXY_BOX;
        for (int i = 0; i < 3; ++i) {
            p.box_min[i] = -2.0f;
            p.box_max[i] = 2.0f;
        }
        if (lc_probe_create(ctx, &p, &probe) != LC_OK) return false;
        lc_light_desc l{};
        l.position[0] = l.position[1] = l.position[2] = 5.0f;
        l.shadow_probe = probe;
        l.shadow_map_size = 16;
        if (lc_light_create(ctx, &l, &light) != LC_OK) return false;
        lc_shadow_caster caster{};
        caster.mesh = mesh;
        return lc_light_render_shadow_map(ctx, light, &caster, 1) == LC_OK;
    }
    void destroy() { lc_context_destroy(ctx); }
};

struct Variant {
    const char* name;
    bool environment, lit;
};
const Variant kVariants[] = {
    {"base colour (no texture unit)", false, false},
    {"box reflection (unit 0)", true, false},
    {"box reflection, lit, both shadows (units 0-3)", true, true},
};

lc_draw_desc draw_of(const Scene& s, const Variant& v) {
    lc_draw_desc d{};
    d.mesh = s.mesh;
    d.material.base_color[0] = 0.8f;
    if (v.environment) {
        d.material.environment = s.probe;
        d.material.reflectivity = 0.5f;
    }
    if (v.lit) d.light = s.light;
    for (int i = 0; i < 4; ++i) d.view_projection[i * 5] = 1.0f;
    d.camera_position[2] = 1.0f;
    return d;
}

// One round: N draws (in a pass for kPass), then glFinish; ns per draw, or
// a negative value on a failed call.
double round_per_draw(const Scene& s, const lc_draw_desc& draw, Mode mode, int draws, void (*finish)()) {
    const auto start = std::chrono::steady_clock::now();
    if (mode == Mode::kPass && lc_begin(s.ctx) != LC_OK) return -1.0;
    for (int i = 0; i < draws; ++i)
        if (lc_draw(s.ctx, &draw) != LC_OK) return -1.0;
    if (mode == Mode::kPass && lc_end(s.ctx) != LC_OK) return -1.0;
    finish();
    const std::chrono::duration<double, std::nano> elapsed = std::chrono::steady_clock::now() - start;
    return elapsed.count() / draws;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    if (!parse(argc, argv, &o)) {
        std::fprintf(stderr, "usage: guard_cost [--backend NAME] [--draws N] [--rounds R]\n");
        return 2;
    }
    lc_platform_desc pd{};
    pd.backend = o.backend;
    pd.width = pd.height = 32;
    char error[512] = "";
    lc_platform* platform = lc_platform_create(&pd, error, sizeof error);
    if (!platform) {
        std::fprintf(stderr, "guard_cost: %s\n", error);
        return 1;
    }
    static void (*gl_finish)() = nullptr;
    gl_finish = reinterpret_cast<void (*)()>(lc_platform_get_proc_address(platform, "glFinish"));
    static void (*gl_viewport)(int, int, int, int) = nullptr;
    gl_viewport = reinterpret_cast<void (*)(int, int, int, int)>(lc_platform_get_proc_address(platform, "glViewport"));
    if (!gl_finish || !gl_viewport) {
        std::fprintf(stderr, "guard_cost: glFinish or glViewport is missing\n");
        return 1;
    }

    std::printf("Guard cost per draw, %s (%s), %dx%d target, %d draws a round, median of %d rounds.\n\n",
                lc_platform_backend_name(lc_platform_get_backend(platform)), lc_platform_renderer(platform),
                int(pd.width), int(pd.height), o.draws, o.rounds);
    std::printf("| draw | mode | ns per draw | ratio to skip |\n|---|---|---:|---:|\n");
    // One scene (context) per mode, all on the one GL context; the modes
    // take turns within each round so that a machine's load changes hit
    // them alike.
    const Mode modes[3] = {Mode::kRestore, Mode::kSkip, Mode::kPass};
    Scene scenes[3];
    for (int m = 0; m < 3; ++m) {
        if (!scenes[m].make(platform, modes[m] == Mode::kSkip ? LC_CONTEXT_SKIP_STATE_RESTORE : 0u)) {
            std::fprintf(stderr, "guard_cost: the scene could not be made\n");
            return 1;
        }
    }
    // As a host with LC_CONTEXT_SKIP_STATE_RESTORE must: its own target and
    // viewport back after the scenes' shadow-map passes.
    lc_platform_make_current(platform);
    gl_viewport(0, 0, int(pd.width), int(pd.height));
    int failures = 0;
    for (const Variant& v : kVariants) {
        std::vector<double> per_draw[3];
        for (int m = 0; m < 3; ++m)  // warm-up: builds the variant's program, settles the driver
            failures += round_per_draw(scenes[m], draw_of(scenes[m], v), modes[m], 100, gl_finish) < 0.0;
        for (int round = 0; round < o.rounds; ++round)
            for (int m = 0; m < 3; ++m) {
                const double ns = round_per_draw(scenes[m], draw_of(scenes[m], v), modes[m], o.draws, gl_finish);
                failures += ns < 0.0;
                per_draw[m].push_back(ns);
            }
        double ns[3];
        for (int m = 0; m < 3; ++m) ns[m] = median(per_draw[m]);
        for (int m = 0; m < 3; ++m)
            std::printf("| %s | %s | %.0f | %.2f |\n", v.name, mode_name(modes[m]), ns[m], ns[m] / ns[1]);
    }
    for (Scene& s : scenes) s.destroy();
    lc_platform_destroy(platform);
    if (failures) std::fprintf(stderr, "guard_cost: %d rounds failed (a call returned an error)\n", failures);
    return failures ? 1 : 0;
}
