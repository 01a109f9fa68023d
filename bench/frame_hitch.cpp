// The first-frame hitch of the chess room (examples/chess_room): its first
// frame against its steady frame, four ways:
//   cold     - nothing ahead: every variant compiles inside the first frame's lc_draw calls;
//   prepare  - lc_prepare of the first frame's draws (cr_frame_draws) after the scene is made,
//              its time stated apart (it builds the programs and draws each desc once offscreen);
//   binary   - lc_program_cache_load of a blob saved by an earlier run, right after
//              lc_context_create (so the bakes use it too), its time stated apart;
//   binary + prepare - both: the programs from the blob, the warm-up draws from lc_prepare.
// Each run is its own process (this program started again with --child), so
// nothing the driver kept in memory carries over. Mesa lists a program binary
// format only while its own shader cache is on, so the figures come in two
// settings: Mesa's cache off (MESA_SHADER_CACHE_DISABLE=true: no binary
// format, so no binary row) and on but empty (a fresh MESA_SHADER_CACHE_DIR
// per process: nothing of an earlier run is in it; only the blob is).
// Figures are medians over --runs processes; the steady frame is the median
// of frames 1..N-1 of each run.
//
// Usage: frame_hitch [--backend NAME] [--size WxH] [--frames N] [--runs R]
// Prints a Markdown table (bench/results/frame_hitch.md is its output).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <time.h>
#include <unistd.h>

#include "localcube/localcube.h"
#include "localcube/platform.h"
extern "C" {
#include "chess_room/options.h"
#include "chess_room/render.h"
#include "chess_room/scene.h"
}

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// CPU time of the whole process (every driver thread), in ms: on a machine
// others share, less disturbed than the wall clock by their load.
double cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Options {
    std::string backend = "auto", size = "640x480";
    unsigned frames = 6, runs = 5;
    // --child MODE [--blob PATH]: one measured run.
    std::string child, blob;
};

bool parse(int argc, char** argv, Options* o) {
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string arg = argv[i], value = argv[i + 1];
        if (arg == "--backend")
            o->backend = value;
        else if (arg == "--size")
            o->size = value;
        else if (arg == "--frames")
            o->frames = unsigned(std::atoi(value.c_str()));
        else if (arg == "--runs")
            o->runs = unsigned(std::atoi(value.c_str()));
        else if (arg == "--child")
            o->child = value;
        else if (arg == "--blob")
            o->blob = value;
        else
            return false;
    }
    return argc % 2 == 1 && o->frames >= 2 && o->runs >= 1;
}

void print_errors(lc_log_level level, const char* message, void*) {
    if (level != LC_LOG_INFO) std::fprintf(stderr, "localcube: %s\n", message);
}

// What one run measured, as the child prints it on one line.
struct Run {
    double first = 0, first_cpu = 0, steady = 0, ahead = 0, scene = 0;
    unsigned linked_in_first = 0, loaded = 0;
};

// One run in this process: the chess room's scene, then its frames.
// mode: "cold", "prepare", "save" (cold, then the blob to --blob), "load" or "load+prepare".
int child(const Options& o) {
    // The chess room's own defaults and parser for the size and backend.
    std::vector<std::string> args = {"frame_hitch", "--size", o.size, "--backend", o.backend};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(&a[0]);
    cr_options co;
    if (cr_options_parse(CR_PROGRAM_OFFSCREEN, int(argv.size()), argv.data(), &co)) return 2;
    lc_platform_desc pd{};
    pd.backend = co.backend;
    pd.width = co.width;
    pd.height = co.height;
    char error[512];
    lc_platform* platform = lc_platform_create(&pd, error, sizeof error);
    if (!platform) {
        std::fprintf(stderr, "frame_hitch: %s\n", error);
        return 1;
    }
    lc_context_desc cd{};
    cd.get_proc_address = lc_platform_get_proc_address;
    cd.loader_user = platform;
    cd.log = print_errors;
    lc_context* ctx = nullptr;
    if (lc_context_create(&cd, &ctx) != LC_OK) return 1;

    Run run;
    const bool loads = o.child == "load" || o.child == "load+prepare";
    if (loads) {
        std::FILE* f = std::fopen(o.blob.c_str(), "rb");
        if (!f) return 1;
        std::vector<uint8_t> blob;
        uint8_t chunk[65536];
        for (size_t n; (n = std::fread(chunk, 1, sizeof chunk, f)) > 0;) blob.insert(blob.end(), chunk, chunk + n);
        std::fclose(f);
        const auto t0 = Clock::now();
        uint32_t loaded = 0;
        if (lc_program_cache_load(ctx, blob.data(), blob.size(), &loaded) != LC_OK) return 1;
        run.ahead = ms_since(t0);
        run.loaded = loaded;
    }

    cr_scene_settings settings;
    cr_options_scene_settings(&co, &settings);
    settings.progress = nullptr;  // no bars in the table
    cr_scene scene;
    auto t0 = Clock::now();
    if (cr_scene_create(ctx, &settings, &scene) != LC_OK) return 1;
    run.scene = ms_since(t0);
    cr_renderer renderer;
    if (!cr_renderer_init(&renderer, &scene, lc_platform_get_proc_address, platform)) return 1;

    cr_state state;
    state.effects = co.effects;
    cr_state_animate(&state, 0.0f);
    if (o.child == "prepare" || o.child == "load+prepare") {
        std::vector<lc_draw_desc> draws(CR_MAX_FRAME_DRAWS);
        const uint32_t count = cr_frame_draws(&scene, &state, co.width, co.height, draws.data(), nullptr);
        t0 = Clock::now();
        if (lc_prepare(ctx, draws.data(), count) != LC_OK) return 1;
        run.ahead += ms_since(t0);  // after a load: the load and the prepare
    }
    lc_context_stats before{}, after{};
    lc_context_get_stats(ctx, &before);
    std::vector<double> steady;
    for (unsigned i = 0; i < o.frames; ++i) {
        cr_state_animate(&state, float(i) / float(o.frames));
        t0 = Clock::now();
        const double cpu0 = cpu_ms();
        if (cr_render_frame(&renderer, &state, co.width, co.height) != LC_OK) return 1;
        cr_render_finish(&renderer);
        const double ms = ms_since(t0);
        if (i == 0) {
            run.first = ms;
            run.first_cpu = cpu_ms() - cpu0;
            lc_context_get_stats(ctx, &after);
            run.linked_in_first = after.programs_linked - before.programs_linked;
        } else {
            steady.push_back(ms);
        }
    }
    run.steady = median(steady);

    if (o.child == "save") {
        size_t size = 0;
        if (lc_program_cache_save(ctx, nullptr, 0, &size) != LC_OK) return 1;
        std::vector<uint8_t> blob(size);
        if (lc_program_cache_save(ctx, blob.data(), blob.size(), &size) != LC_OK) return 1;
        std::FILE* f = std::fopen(o.blob.c_str(), "wb");
        if (!f || std::fwrite(blob.data(), 1, size, f) != size) return 1;
        std::fclose(f);
    }
    std::printf("%f %f %f %f %f %u %u\n", run.first, run.first_cpu, run.steady, run.ahead, run.scene,
                run.linked_in_first, run.loaded);
    cr_scene_destroy(&scene);
    lc_context_destroy(ctx);
    lc_platform_destroy(platform);
    return 0;
}

// Runs this program again as a child of `mode` with Mesa's cache as `mesa_cache` says; false if it failed.
bool run_child(const Options& o, const std::string& mode, bool mesa_cache, const std::string& blob, Run* out) {
    std::string env, cache_dir;
    if (mesa_cache) {
        char dir[] = "/tmp/frame_hitch_mesa_XXXXXX";  // fresh and empty: nothing of an earlier run
        if (!mkdtemp(dir)) return false;
        cache_dir = dir;
        env = "MESA_SHADER_CACHE_DISABLE=false MESA_SHADER_CACHE_DIR=" + cache_dir;
    } else {
        env = "MESA_SHADER_CACHE_DISABLE=true";
    }
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0) return false;
    self[n] = '\0';
    const std::string command = env + " '" + self + "' --child " + mode + " --backend " + o.backend + " --size " +
                                o.size + " --frames " + std::to_string(o.frames) +
                                (blob.empty() ? "" : " --blob '" + blob + "'");
    std::FILE* p = popen(command.c_str(), "r");
    if (!p) return false;
    Run r;
    const int got = std::fscanf(p, "%lf %lf %lf %lf %lf %u %u", &r.first, &r.first_cpu, &r.steady, &r.ahead, &r.scene,
                                &r.linked_in_first, &r.loaded);
    const int status = pclose(p);
    if (!cache_dir.empty()) std::filesystem::remove_all(cache_dir);
    if (got != 7 || status != 0) return false;
    *out = r;
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    if (!parse(argc, argv, &o)) {
        std::fprintf(stderr, "usage: frame_hitch [--backend NAME] [--size WxH] [--frames N>=2] [--runs R]\n");
        return 2;
    }
    if (!o.child.empty()) return child(o);

    struct Row {
        const char* label;
        const char* mode;
        bool mesa_cache;
    };
    const Row rows[] = {{"cold: nothing ahead", "cold", false},
                        {"lc_prepare of the first frame's draws", "prepare", false},
                        {"cold: nothing ahead", "cold", true},
                        {"lc_prepare of the first frame's draws", "prepare", true},
                        {"warm binary cache (lc_program_cache_load)", "load", true},
                        {"warm binary cache, then lc_prepare", "load+prepare", true}};
    char blob_path[] = "/tmp/frame_hitch_blob_XXXXXX";
    const int fd = mkstemp(blob_path);
    if (fd < 0) return 1;
    close(fd);
    Run saved;
    if (!run_child(o, "save", true, blob_path, &saved)) {
        std::fprintf(stderr, "frame_hitch: the run that saves the blob failed\n");
        return 1;
    }
    std::printf("chess room %s, %u frames a run, medians of %u runs (each its own process), backend %s\n\n",
                o.size.c_str(), o.frames, o.runs, o.backend.c_str());
    std::printf(
        "| Mesa's shader cache | programs ahead | ahead (ms) | first frame (ms) | its CPU time (ms) | "
        "steady frame (ms) | first / steady | programs linked in the first frame | scene made, with bakes "
        "(ms) |\n");
    std::printf("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    // The rows take turns within each round, so that a machine busy for a
    // while slows every row alike.
    const size_t row_count = sizeof rows / sizeof rows[0];
    std::vector<std::vector<Run>> runs(row_count);
    for (unsigned i = 0; i < o.runs; ++i)
        for (size_t k = 0; k < row_count; ++k) {
            Run r;
            const bool load = std::string(rows[k].mode).rfind("load", 0) == 0;
            if (!run_child(o, rows[k].mode, rows[k].mesa_cache, load ? blob_path : "", &r)) {
                std::fprintf(stderr, "frame_hitch: a '%s' run failed\n", rows[k].mode);
                return 1;
            }
            runs[k].push_back(r);
        }
    for (size_t k = 0; k < row_count; ++k) {
        std::vector<double> first, first_cpu, steady, ahead, scene, linked;
        for (const Run& r : runs[k]) {
            first.push_back(r.first);
            first_cpu.push_back(r.first_cpu);
            steady.push_back(r.steady);
            ahead.push_back(r.ahead);
            scene.push_back(r.scene);
            linked.push_back(r.linked_in_first);
        }
        const Row& row = rows[k];
        const bool timed_ahead = row.mode != std::string("cold");
        std::printf("| %s | %s | %s | %.0f | %.0f | %.1f | %.1f | %.0f | %.0f |\n",
                    row.mesa_cache ? "on, empty" : "off", row.label,
                    timed_ahead ? std::to_string(int(median(ahead) + 0.5)).c_str() : "-", median(first),
                    median(first_cpu), median(steady), median(first) / median(steady), median(linked), median(scene));
    }
    std::remove(blob_path);
    return 0;
}
