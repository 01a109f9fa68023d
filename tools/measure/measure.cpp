#include "measure/measure.h"

#include <algorithm>
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <type_traits>

namespace lc_measure {

namespace {

// Who the messages say they are from (set_program_name).
std::string& program_name() {
    static std::string name = "measure";
    return name;
}

}  // namespace

void set_program_name(const std::string& name) { program_name() = name; }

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
    std::fprintf(stderr, "%s: %s failed: %s\n", program_name().c_str(), what, lc_result_string(r));
    std::exit(1);
}

std::string load_average() {
    std::ifstream load("/proc/loadavg");
    std::string one, five, fifteen;
    load >> one >> five >> fifteen;
    return one.empty() ? "unknown" : one + ", " + five + ", " + fifteen;
}

void log_to_stderr(lc_log_level level, const char* message, void*) {
    if (level <= LC_LOG_WARNING) std::fprintf(stderr, "localcube: %s\n", message);
}

// ---------------------------------------------------------------------------
// GL

Gl gl;

namespace {

// The targets a configuration's frame begins, recorded in its first warm-up
// (begin() appends itself while `g_begun` is set) ...
std::vector<const Target*>* g_begun = nullptr;
// ... and those measure_group has just cleared before a timed frame: begin()
// skips the clear once for each.
std::vector<const Target*> g_cleared;

}  // namespace

void Gl::load(lc_platform* platform) {
    auto get = [&](auto& fn, const char* name) {
        fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(lc_platform_get_proc_address(platform, name));
        if (!fn) {
            std::fprintf(stderr, "%s: no %s\n", program_name().c_str(), name);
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

Target::Target(uint32_t s) : size(s) {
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
        std::fprintf(stderr, "%s: %ux%u framebuffer incomplete\n", program_name().c_str(), s, s);
        std::exit(1);
    }
}

Target::~Target() {
    gl.DeleteFramebuffers(1, &fbo);
    gl.DeleteRenderbuffers(1, &colour);
    gl.DeleteRenderbuffers(1, &depth);
}

void Target::begin() const {
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.Viewport(0, 0, GLsizei(size), GLsizei(size));
    if (g_begun && std::find(g_begun->begin(), g_begun->end(), this) == g_begun->end()) g_begun->push_back(this);
    const auto cleared = std::find(g_cleared.begin(), g_cleared.end(), this);
    if (cleared != g_cleared.end()) {
        g_cleared.erase(cleared);  // cleared outside the timed span
        return;
    }
    clear();
}

void Target::clear() const {
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.Viewport(0, 0, GLsizei(size), GLsizei(size));
    gl.ClearColor(0, 0, 0, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

RgbaImage Target::read() const {
    RgbaImage image{size, size, std::vector<uint8_t>(size_t(size) * size * 4)};
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<uint8_t> rows(image.pixels.size());
    gl.ReadPixels(0, 0, GLsizei(size), GLsizei(size), GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    const size_t stride = size_t(size) * 4;
    for (uint32_t y = 0; y < size; ++y) std::memcpy(&image.pixels[y * stride], &rows[(size - 1 - y) * stride], stride);
    return image;
}

// ---------------------------------------------------------------------------
// Measurement

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Spread ratio_spread(const Row& a, const Row& b) {
    Spread s;
    if (a.group < 0 || a.group != b.group || a.ms.size() != b.ms.size() || a.ms.empty()) return s;
    std::vector<double> per_repeat;
    for (size_t r = 0; r < a.ms.size(); ++r) {
        std::vector<double> ratios;
        for (size_t k = 0; k < a.ms[r].size() && k < b.ms[r].size(); ++k) ratios.push_back(a.ms[r][k] / b.ms[r][k]);
        per_repeat.push_back(median(ratios));
    }
    s.median = median(per_repeat);
    s.min = *std::min_element(per_repeat.begin(), per_repeat.end());
    s.max = *std::max_element(per_repeat.begin(), per_repeat.end());
    s.repeats = int(per_repeat.size());
    return s;
}

namespace {

// One frame; `cleared` are the targets it begins, cleared here before the
// timed span (begin() then skips their clear).
double time_ms(const std::function<void()>& f, const std::vector<const Target*>& cleared = {}) {
    for (const Target* t : cleared) t->clear();
    gl.Finish();  // start from an idle pipeline, the clears done
    g_cleared = cleared;
    const auto t0 = std::chrono::steady_clock::now();
    f();
    gl.Finish();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    g_cleared.clear();  // in case the frame did not begin one of them
    return ms;
}

}  // namespace

std::vector<Row> measure_group(const std::string& name, std::vector<Config>& group, int rounds, int warmups,
                               int repeats) {
    static int groups_measured = 0;
    const int group_id = groups_measured++;
    warmups = std::max(warmups, 1);  // the first warm-up records the targets the frames draw into
    progress("%s: %zu configurations, %d warm-up + %d x %d timed rounds", name.c_str(), group.size(), warmups, repeats,
             rounds);
    std::vector<std::vector<const Target*>> begun(group.size());
    for (size_t i = 0; i < group.size(); ++i)
        for (int w = 0; w < warmups; ++w) {
            g_begun = w == 0 ? &begun[i] : nullptr;  // which targets the frame draws into
            time_ms(group[i].frame);
            g_begun = nullptr;
        }
    std::vector<std::vector<std::vector<double>>> ms(group.size(), std::vector<std::vector<double>>(size_t(repeats)));
    for (int r = 0; r < repeats; ++r)
        for (int k = 0; k < rounds; ++k)
            for (size_t i = 0; i < group.size(); ++i) ms[i][size_t(r)].push_back(time_ms(group[i].frame, begun[i]));
    std::vector<Row> rows;
    for (size_t i = 0; i < group.size(); ++i) {
        const Config& c = group[i];
        Row row;
        row.effect = c.effect;
        row.technique = c.technique;
        row.setting = c.setting;
        row.note = c.note;
        row.label = c.label;
        row.plot = c.plot;
        row.timed = true;
        row.group = group_id;
        row.ms = ms[i];
        std::vector<double> all;
        for (const std::vector<double>& run : ms[i]) all.insert(all.end(), run.begin(), run.end());
        row.ms_median = median(all);
        row.ms_min = *std::min_element(all.begin(), all.end());
        row.ms_max = *std::max_element(all.begin(), all.end());
        rows.push_back(row);
    }
    for (size_t i = 0; i < group.size(); ++i) {
        const Config& c = group[i];
        Row& row = rows[i];
        const size_t b = c.baseline < 0 ? i : size_t(c.baseline);
        const Spread to_baseline = ratio_spread(row, rows[b]);
        row.ratio = to_baseline.median;
        row.ratio_min = to_baseline.min;
        row.ratio_max = to_baseline.max;
        row.baseline = group[b].id();
        if (c.also_vs >= 0) {
            char text[160];
            std::snprintf(text, sizeof text, "%.3fx %s", ratio_spread(row, rows[size_t(c.also_vs)]).median,
                          group[size_t(c.also_vs)].id().c_str());
            row.note = text + (row.note.empty() ? "" : "; " + row.note);
        }
        row.variants = c.variants;
        if (c.truth) {
            c.frame();
            const RgbaImage image = c.target->read();
            const ImageError e = compare_rgb(image, c.truth->image, c.truth->mask, 24.0);
            if (c.measured) c.measured(image);
            row.has_error = true;
            row.mean_err = e.mean;
            row.p99_err = e.p99;
            row.pixels = e.pixels;
        }
        progress("  %-44s %8.2f ms  x%.3f (%.3f-%.3f)%s", row.id().c_str(), row.ms_median, row.ratio, row.ratio_min,
                 row.ratio_max,
                 row.has_error
                     ? (" err mean " + std::to_string(row.mean_err) + " p99 " + std::to_string(row.p99_err)).c_str()
                     : "");
    }
    return rows;
}

}  // namespace lc_measure
