// The measurement core of the bench (bench/speed_accuracy) and of the glTF
// scene tool's --measure (tools/gltf_scene): configurations of one view
// timed round-robin against each other, and their error against a truth
// image, into rows (results.h writes them as summary.csv and plots them).
//
// Timings: every configuration of a group is warmed up (its variant built),
// then the group's configurations are run round-robin, one timed frame each
// per round, so noise hits a candidate and its baseline alike; each frame is
// bounded by glFinish, and the colour+depth clear of its target is done
// before the timed span. A run of the rounds is repeated: a ratio is the
// median over rounds of candidate / baseline of the same round, per repeat,
// then the median over repeats, with the repeats' minimum and maximum as
// its spread.
#pragma once

#include <GLES3/gl3.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "localcube/localcube.h"
#include "localcube/platform.h"
#include "measure/image_error.h"
#include "render/draw.h"

namespace lc_measure {

// ---------------------------------------------------------------------------
// Messages

// The name the messages below start with (default "measure").
void set_program_name(const std::string& name);

// A line on stderr, prefixed with the seconds since the first call.
void progress(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// Exits with a message unless r is LC_OK: a program that cannot draw has nothing to report.
void check(lc_result r, const char* what);

// /proc/loadavg's 1, 5 and 15 minute load averages, "a, b, c" ("unknown"
// where there is none): a run's figures say whether the machine was quiet.
std::string load_average();

// An lc_context_desc::log that prints warnings and errors on stderr.
void log_to_stderr(lc_log_level level, const char* message, void* user);

// ---------------------------------------------------------------------------
// GL: the few host calls a measuring program makes itself, through the platform's loader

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
extern Gl gl;  // load() it once the platform's context is current

// An offscreen RGBA8 + depth framebuffer of one output resolution.
struct Target {
    uint32_t size = 0;
    GLuint fbo = 0, colour = 0, depth = 0;

    explicit Target(uint32_t s);
    ~Target();
    Target(const Target&) = delete;
    Target& operator=(const Target&) = delete;

    // Binds it and sets the viewport (the module draws into what is bound),
    // then clears it to black, unless measure_group cleared it just before a
    // timed frame: a frame calls begin() and is timed without the clear.
    void begin() const;
    // Binds it and clears colour and depth.
    void clear() const;
    // Top row first, like the reference's images.
    RgbaImage read() const;
};

// ---------------------------------------------------------------------------
// Measurement: groups of configurations timed round-robin

// What a configuration's picture is compared with: the truth's image and the
// pixels that count (mask != 0).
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
    // With a truth: called with the picture its error was measured on (the
    // scene tool keeps it as a PNG); empty = none.
    std::function<void(const RgbaImage&)> measured;
    int baseline = -1;                             // index in the group; -1 = itself
    int also_vs = -1;                              // a second baseline, its ratio put in the note; -1 = none
    std::vector<lc::detail::VariantKey> variants;  // the shader variants its draws use
    std::string id() const { return technique + " " + setting; }
};

// One line of summary.csv.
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
// configuration with a truth once more and measures its error (compare_rgb,
// mean and p99 over the truth's mask).
std::vector<Row> measure_group(const std::string& name, std::vector<Config>& group, int rounds, int warmups = 2,
                               int repeats = 1);

}  // namespace lc_measure
