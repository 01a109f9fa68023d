// speed_accuracy: the speed/accuracy trade of every technique and knob the
// module has, side by side in one run, on the same views, against the
// Embree ground truth. Not a test: nothing is asserted; it writes
// summary.csv, summary.md and PNG plots into --out.
//
//   build/bench/speed_accuracy --out bench/results [--quick] [--backend egl-surfaceless|osmesa] [--size N]
//
// The program by role: harness.* (offscreen target, round-robin timing,
// rows), one file per measurement group (reflection, refraction, shadows,
// scaling, bake, precision), static_costs.* (SPIR-V op counts), targets.*
// (the targets as data) and report.* (CSV, markdown, plots).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "groups.h"
#include "report.h"
#include "static_costs.h"

namespace fs = std::filesystem;
using namespace lc_bench;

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
        if (a == "--quick") {
            opt.quick = true;
        } else if (a == "--out") {
            opt.out = value();
        } else if (a == "--size") {
            opt.size = uint32_t(std::strtoul(value().c_str(), nullptr, 10));
        } else if (a == "--backend") {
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

    // The groups in the order of the results' rows.
    {
        TexturedRoom room;
        room.create(bench);
        reflection(bench, room);  // sets the main probes the next two use
        refraction(bench, room);
        scaling_resolution(bench, room);
        room.destroy(bench);
    }
    {
        ShadowScene scene;
        scene.create(bench);
        shadows(bench, scene);
        scaling_draws(bench, scene);
        scaling_casters(bench, scene);
        scene.destroy(bench);
    }
    bake(bench);
    precision(bench);

    const std::map<lc::detail::VariantKey, StaticCost> costs = static_costs(bench.rows);

    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_csv(bench.rows, out / "summary.csv");
    write_markdown(bench, costs, out, seconds);
    progress("wrote %s/summary.csv, summary.md and plots in %.0f s", out.string().c_str(), seconds);

    lc_context_destroy(bench.ctx);
    lc_platform_destroy(bench.platform);
    return 0;
}
