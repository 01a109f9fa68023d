// The harness of speed_accuracy: options, the run (Bench) and the scene
// helpers its groups share. The measurement itself (offscreen target,
// round-robin timing into rows, the error against the truth) is the
// measurement core, tools/measure/measure.h, shared with the glTF scene
// tool. The measurement groups (reflection.cpp, ...) fill Bench::rows;
// report.cpp writes them out.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "localcube/localcube.h"
#include "localcube/platform.h"
#include "measure/measure.h"
#include "reference/reference.h"
#include "support/images.h"
#include "support/room_scene.h"

namespace lc_bench {

// The measurement core, as the groups name it.
using lc_measure::check;
using lc_measure::Config;
using lc_measure::gl;
using lc_measure::log_to_stderr;
using lc_measure::measure_group;
using lc_measure::median;
using lc_measure::OnPlot;
using lc_measure::progress;
using lc_measure::ratio_spread;
using lc_measure::RgbaImage;
using lc_measure::Row;
using lc_measure::Spread;
using lc_measure::Target;
using lc_measure::Truth;

// ---------------------------------------------------------------------------
// Options

struct Options {
    bool quick = false;  // fewer configurations, rounds and repeats; the same output sizes
    std::string out = "bench/results";
    lc_platform_backend backend = LC_PLATFORM_EGL_SURFACELESS;
    uint32_t size = 512;  // output resolution of the error rows
    int repeat = 0;       // repeats of each group's rounds; 0 = 5, quick 2
    // --only bake or refraction: that group's rows alone (a change to it, measured on its own);
    // bake draws no plots, refraction its own Pareto plot. Empty: every group.
    std::string only;
    int rounds() const { return quick ? 5 : 9; }
    int repeats() const { return repeat > 0 ? repeat : (quick ? 2 : 5); }
};

// ---------------------------------------------------------------------------
// Scene helpers

constexpr int kMainCubemap = 256;  // the cubemap of every row that does not vary it

template <typename M>
void copy_matrix(const M& m, float out[16]) {
    std::copy_n(glm::value_ptr(m), 16, out);
}

// A draw from `camera`: its view-projection and position set, everything else zero.
lc_draw_desc camera_draw(const lc_test::Camera& camera);

Truth make_truth(const lc_ref::Image& image, uint32_t size);

// The truth's diffuse term (n.l * visibility) in grey: what a white lit draw writes.
Truth light_truth(const lc_ref::LightImage& t);

lc_cubemap cubemap_from_faces(lc_context* ctx, const std::vector<std::vector<uint8_t>>& faces, int size,
                              lc_mip_mode mips);

// The run: its options, the platform and context, and the rows measured so far.
struct Bench {
    Options opt;
    uint32_t size = 512;  // output resolution of the error rows
    lc_platform* platform = nullptr;
    lc_context* ctx = nullptr;
    std::vector<Row> rows;
    std::string load_at_start, load_at_end;  // /proc/loadavg's first three fields: was the machine quiet?

    // Measures `group` with the run's rounds and repeats and appends its rows.
    void measure(const std::string& name, std::vector<Config>& group);

    // One lc_draw of d.mesh into `target`, compared with `truth`.
    Config draw_config(const std::string& effect, const lc_draw_desc& d, const Target* target,
                       const Truth* truth) const;
};

}  // namespace lc_bench
