// speed_accuracy: the speed/accuracy trade of every technique and knob the
// module has, side by side in one run, on the same views, against the
// Embree ground truth. Not a test: nothing is asserted; it writes
// summary.csv and summary.md into --out, and the PNG plots through
// bench/plot_results.py (matplotlib; skipped with a line on stderr without it).
//
//   build/bench/speed_accuracy --out bench/results [--quick] [--repeat N]
//                              [--backend egl-surfaceless|egl-device|osmesa] [--size N]
//                              [--only bake|refraction]
//
// The program by role: harness.* (options, the run, scene helpers), one
// file per measurement group (reflection, refraction, shadows, scaling,
// bake, precision), static_costs.* (SPIR-V op counts), targets.* (the
// targets as data) and report.* (markdown). The offscreen target, the
// round-robin timing, the rows, summary.csv and the plots are the
// measurement core's (tools/measure/), which the glTF scene tool shares.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "groups.h"
#include "measure/results.h"
#include "report.h"
#include "static_costs.h"

namespace fs = std::filesystem;
using namespace lc_bench;

int main(int argc, char** argv) {
    lc_measure::set_program_name("speed_accuracy");
    Options opt;
    bool print_renderer = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "speed_accuracy: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--quick") {
            opt.quick = true;
        } else if (a == "--only") {
            opt.only = value();
            if (opt.only != "bake" && opt.only != "refraction") {
                std::fprintf(stderr, "speed_accuracy: --only takes bake or refraction (the groups measured alone)\n");
                return 2;
            }
        } else if (a == "--print-renderer") {
            print_renderer = true;
        } else if (a == "--out") {
            opt.out = value();
        } else if (a == "--size") {
            opt.size = uint32_t(std::strtoul(value().c_str(), nullptr, 10));
            if (opt.size < 16) {
                std::fprintf(stderr, "speed_accuracy: --size needs at least 16\n");
                return 2;
            }
        } else if (a == "--repeat") {
            opt.repeat = std::atoi(value().c_str());
            if (opt.repeat < 1) {
                std::fprintf(stderr, "speed_accuracy: --repeat needs a count >= 1\n");
                return 2;
            }
        } else if (a == "--backend") {
            const std::string name = value();
            if (!lc_platform_backend_from_name(name.c_str(), &opt.backend)) {
                std::fprintf(stderr, "speed_accuracy: unknown backend %s\n", name.c_str());
                return 2;
            }
        } else {
            std::fprintf(stderr,
                         "usage: speed_accuracy [--quick] [--repeat N] [--out DIR] "
                         "[--backend egl-surfaceless|egl-device|osmesa] [--size N] [--only bake|refraction] "
                         "[--print-renderer]\n");
            return a == "--help" ? 0 : 2;
        }
    }
    const auto start = std::chrono::steady_clock::now();
    Bench bench;
    bench.opt = opt;
    bench.load_at_start = lc_measure::load_average();
    bench.size = opt.size;

    lc_platform_desc pd{};
    pd.backend = opt.backend;
    pd.width = pd.height = 16;  // every draw goes to the benchmark's own framebuffers
    char error[512] = "";
    bench.platform = lc_platform_create(&pd, error, sizeof error);
    if (!bench.platform) {
        std::fprintf(stderr, "speed_accuracy: %s\n", error);
        return 1;
    }
    if (print_renderer) {  // for bench/gpu_check.sh, which names its results folder by it
        std::printf("%s\n", lc_platform_renderer(bench.platform));
        lc_platform_destroy(bench.platform);
        return 0;
    }
    const fs::path out(opt.out);
    fs::create_directories(out);
    gl.load(bench.platform);
    lc_context_desc cd{};
    cd.get_proc_address = lc_platform_get_proc_address;
    cd.loader_user = bench.platform;
    cd.log = log_to_stderr;
    check(lc_context_create(&cd, &bench.ctx), "lc_context_create");
    progress("%s on %s (%s), output %u^2, %s run, %d x %d rounds",
             lc_platform_backend_name(lc_platform_get_backend(bench.platform)), lc_platform_renderer(bench.platform),
             lc_platform_gl_version(bench.platform), bench.size, opt.quick ? "quick" : "full", opt.repeats(),
             opt.rounds());

    // The groups in the order of the results' rows.
    const bool all = opt.only.empty();
    if (all || opt.only == "refraction") {
        TexturedRoom room;
        room.create(bench);
        if (all)
            reflection(bench, room);  // sets the main probes the next two use
        else
            main_probes(bench, room);
        refraction(bench, room);
        if (all) scaling_resolution(bench, room);
        room.destroy(bench);
    }
    if (all) {
        ShadowScene scene;
        scene.create(bench);
        shadows(bench, scene);
        shadows_furnished(bench, scene);
        scaling_draws(bench, scene);
        scaling_casters(bench, scene);
        scene.destroy(bench);
    }
    clear_rows(bench);
    if (all || opt.only == "bake") bake(bench);
    if (all) precision(bench);

    const std::map<lc::detail::VariantKey, StaticCost> costs = static_costs(bench.rows);

    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    bench.load_at_end = lc_measure::load_average();
    lc_measure::write_csv(bench.rows, out / "summary.csv");
    const std::string caption = std::string(lc_platform_backend_name(lc_platform_get_backend(bench.platform))) + ", " +
                                lc_platform_renderer(bench.platform) + (opt.quick ? ", --quick" : "");
    const std::string plots = opt.only == "bake" ? "--only bake" : lc_measure::draw_plots(out, caption);
    if (!plots.empty()) std::fprintf(stderr, "speed_accuracy: plots skipped: %s\n", plots.c_str());
    write_markdown(bench, costs, out, seconds, plots);
    progress("wrote %s/summary.csv, summary.md%s in %.0f s", out.string().c_str(), plots.empty() ? " and plots" : "",
             seconds);

    lc_context_destroy(bench.ctx);
    lc_platform_destroy(bench.platform);
    return 0;
}
