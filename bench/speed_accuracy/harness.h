// The harness of speed_accuracy: options and progress, the few GL calls the
// bench makes itself, an offscreen target, and groups of configurations timed
// round-robin into rows. The measurement groups (reflection.cpp, ...) fill
// Bench::rows; report.cpp writes them out.
//
// Timings: every configuration of a group is warmed up (its variant built),
// then the group's configurations are run round-robin, one timed frame each
// per round, so noise hits a candidate and its baseline alike; each frame is
// bounded by glFinish, and the colour+depth clear of its target is done
// before the timed span (the clear has rows of its own). A run of the rounds
// is repeated: a ratio is the median over rounds of candidate / baseline of
// the same round, per repeat, then the median over repeats, with the
// repeats' minimum and maximum as its spread.
#pragma once

#include <GLES3/gl3.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "localcube/localcube.h"
#include "localcube/platform.h"
#include "reference/reference.h"
#include "render/draw.h"
#include "support/images.h"
#include "support/room_scene.h"

namespace lc_bench {

using lc_test::RgbaImage;

// ---------------------------------------------------------------------------
// Options and progress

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

// A line on stderr, prefixed with the seconds since the first call.
void progress(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// Exits with a message unless r is LC_OK: a bench that cannot draw has nothing to report.
void check(lc_result r, const char* what);

void log_to_stderr(lc_log_level level, const char* message, void* user);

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

    void load(lc_platform* platform);  // exits if a function is missing
};
extern Gl gl;

// An offscreen RGBA8 + depth framebuffer of one output resolution.
struct Target {
    uint32_t size = 0;
    GLuint fbo = 0, colour = 0, depth = 0;

    explicit Target(uint32_t s);
    ~Target();
    Target(const Target&) = delete;
    Target& operator=(const Target&) = delete;

    // Binds it and sets the viewport (the module draws into what is bound),
    // then clears it to black, unless the harness cleared it just before a
    // timed frame: a frame calls begin() and is timed without the clear.
    void begin() const;
    // Binds it and clears colour and depth.
    void clear() const;
    // Top row first, like the reference's images.
    RgbaImage read() const;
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
    std::string label;  // short name on the plot and in the table, e.g. "pv 32x32"
    OnPlot plot = OnPlot::kFront;
    std::function<void()> frame;     // one frame (or one bake stage), not including glFinish
    const Target* target = nullptr;  // where frame() draws, for the error; null = no error
    const Truth* truth = nullptr;
    int baseline = -1;                             // index in the group; -1 = itself
    int also_vs = -1;                              // a second baseline, its ratio put in the note; -1 = none
    std::vector<lc::detail::VariantKey> variants;  // the shader variants its draws use
    std::string id() const { return technique + " " + setting; }
};

// One line of summary.csv and of a table in summary.md.
struct Row {
    std::string effect, technique, setting, note, baseline, label;
    OnPlot plot = OnPlot::kFront;
    double ms_median = 0, ms_min = 0, ms_max = 0;    // over every timed frame of every repeat
    double ratio = 0, ratio_min = 0, ratio_max = 0;  // to `baseline`: median and spread over repeats
    bool timed = false, has_error = false;
    double mean_err = 0, p99_err = 0;
    size_t pixels = 0;
    std::vector<lc::detail::VariantKey> variants;
    int group = -1;                       // which measure_group call timed it: ratios pair rows of one group
    std::vector<std::vector<double>> ms;  // [repeat][round], the frames behind the figures
    std::string id() const { return technique + " " + setting; }
};

double median(std::vector<double> v);

// A ratio over repeats: the median, minimum and maximum of the per-repeat
// ratios, each the median over rounds of a / b in the same round.
struct Spread {
    double median = 0, min = 0, max = 0;
    int repeats = 0;  // 0: not comparable (not timed in the same group)
};
Spread ratio_spread(const Row& a, const Row& b);

// Warms every configuration of `group` up (at least once: the first warm-up
// records the targets its frame begins, cleared before each timed frame),
// times `repeats` runs of `rounds` rounds round-robin, then draws each
// configuration with a truth once more and measures its error.
std::vector<Row> measure_group(const std::string& name, std::vector<Config>& group, int rounds, int warmups = 2,
                               int repeats = 1);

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
