#include "plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "localcube/platform.h"

namespace lc_bench {
namespace {

// 3x5 glyphs, one row per 3 bits (MSB left): digits, '.', '-', capitals
// (lower case is drawn as capitals), a small 'x' for sizes like 32x32, and
// a few signs.
const char kGlyphChars[] = "0123456789.-ABCDEFGHIJKLMNOPQRSTUVWXYZx/+=()";
const uint16_t kGlyphs[] = {
    0x7B6F, 0x2C97, 0x73E7, 0x73CF, 0x5BC9, 0x79CF, 0x79EF, 0x7249, 0x7BEF, 0x7BCF, 0x0002,
    0x01C0, 0x2BED, 0x6BAE, 0x3923, 0x6B6E, 0x79A7, 0x79A4, 0x396B, 0x5BED, 0x7497, 0x126A,
    0x5BAD, 0x4927, 0x5FED, 0x6B6D, 0x2B6A, 0x6BA4, 0x2B73, 0x6BAD, 0x388E, 0x7492, 0x5B6F,
    0x5B6A, 0x5BFD, 0x5AAD, 0x5A92, 0x72A7, 0x0AA8, 0x12A4, 0x05D0, 0x0E38, 0x2922, 0x224A,
};

// The glyph index of a character, or -1 (drawn blank); an 'x' after a
// digit is the small one ("32x32"), any other letter a capital.
int glyph(char ch, char previous) {
    if (ch >= 'a' && ch <= 'z' && !(ch == 'x' && previous >= '0' && previous <= '9')) ch = char(ch - 'a' + 'A');
    const char* at = ch ? std::strchr(kGlyphChars, ch) : nullptr;
    return at ? int(at - kGlyphChars) : -1;
}

class Canvas {
public:
    Canvas(int w, int h) : w_(w), h_(h), pixels_(size_t(w) * h * 4, 255) {}

    void set(int x, int y, Rgb c) {
        if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
        uint8_t* p = &pixels_[(size_t(y) * w_ + x) * 4];
        p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
    }
    void line(int x0, int y0, int x1, int y1, Rgb c, int thickness = 1) {
        const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
        int err = dx + dy;
        for (;;) {
            for (int t = 0; t < thickness; ++t)
                set(x0 + t / 2 * ((t & 1) ? 1 : -1), y0 + ((t + 1) / 2) * ((t & 1) ? -1 : 1), c);
            if (x0 == x1 && y0 == y1) break;
            const int e2 = 2 * err;
            if (e2 >= dy) err += dy, x0 += sx;
            if (e2 <= dx) err += dx, y0 += sy;
        }
    }
    void disc(int cx, int cy, int r, Rgb c) {
        for (int y = -r; y <= r; ++y)
            for (int x = -r; x <= r; ++x)
                if (x * x + y * y <= r * r) set(cx + x, cy + y, c);
    }
    // Text at (x, y) top-left, each font pixel `scale` wide; unknown characters are blank.
    void text(int x, int y, const std::string& s, Rgb c, int scale = 2) {
        char previous = 0;
        for (char ch : s) {
            if (glyph(ch, previous) >= 0) {
                const uint16_t g = kGlyphs[glyph(ch, previous)];
                for (int row = 0; row < 5; ++row)
                    for (int col = 0; col < 3; ++col)
                        if (g >> (14 - row * 3 - col) & 1)
                            for (int i = 0; i < scale * scale; ++i)
                                set(x + col * scale + i % scale, y + row * scale + i / scale, c);
            }
            x += 4 * scale;
            previous = ch;
        }
    }
    static int text_width(const std::string& s, int scale = 2) { return int(s.size()) * 4 * scale; }
    bool write(const std::string& path) const {
        return lc_platform_write_png(path.c_str(), uint32_t(w_), uint32_t(h_), pixels_.data()) != 0;
    }

private:
    int w_, h_;
    std::vector<uint8_t> pixels_;
};

std::string tick_label(double v) {
    char buf[32];
    if (v != 0 && (std::abs(v) >= 10000 || std::abs(v) < 0.01))
        std::snprintf(buf, sizeof buf, "%.0e", v);
    else
        std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// Round tick values covering [lo, hi]: 1-2-5 steps, or powers of ten on a log axis.
std::vector<double> ticks(double lo, double hi, bool log) {
    std::vector<double> t;
    if (log) {
        for (double p = std::pow(10.0, std::floor(std::log10(lo))); p <= hi * 1.0001; p *= 10)
            for (double m : {1.0, 2.0, 5.0})
                if (p * m >= lo * 0.9999 && p * m <= hi * 1.0001) t.push_back(p * m);
        return t;
    }
    const double raw = (hi - lo) / 6.0, mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / mag < 2 ? 2 * mag : raw / mag < 5 ? 5 * mag : 10 * mag;
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
        t.push_back(std::abs(v) < 1e-12 ? 0 : v);
    return t;
}

}  // namespace

std::vector<std::pair<double, double>> pareto_front(const std::vector<PlotPoint>& points) {
    std::vector<std::pair<double, double>> sorted;
    for (const PlotPoint& p : points)
        if (p.on_front) sorted.emplace_back(p.x, p.y);
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::pair<double, double>> front;
    for (const auto& p : sorted)
        if (front.empty() || p.second < front.back().second) front.push_back(p);
    return front;
}

bool write_plot_png(const Plot& plot, const std::string& path, int width, int height) {
    Canvas c(width, height);
    const int left = 70, right = 20, top = 20, bottom = 40;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    auto extend = [&](double x, double y) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    };
    for (const PlotPoint& p : plot.points) extend(p.x, p.y);
    for (const PlotSeries& s : plot.lines)
        for (const auto& p : s.points) extend(p.first, p.second);
    if (x0 > x1) return false;
    auto pad = [](double& lo, double& hi, bool log) {
        if (log)
            lo /= 1.25, hi *= 1.25;
        else {
            const double m = hi > lo ? 0.08 * (hi - lo) : std::max(1e-3, 0.1 * std::abs(hi));
            lo = std::max(0.0, lo - m) == 0.0 && lo >= 0 ? 0.0 : lo - m, hi += m;
        }
    };
    pad(x0, x1, plot.log_x);
    pad(y0, y1, plot.log_y);
    auto fx = [&](double x) {
        const double t = plot.log_x ? std::log(x / x0) / std::log(x1 / x0) : (x - x0) / (x1 - x0);
        return left + int(std::lround(t * (width - left - right)));
    };
    auto fy = [&](double y) {
        const double t = plot.log_y ? std::log(y / y0) / std::log(y1 / y0) : (y - y0) / (y1 - y0);
        return height - bottom - int(std::lround(t * (height - top - bottom)));
    };
    const Rgb black{0, 0, 0}, grey{215, 215, 215};
    for (double t : ticks(x0, x1, plot.log_x)) {
        c.line(fx(t), top, fx(t), height - bottom, grey);
        const std::string s = tick_label(t);
        c.text(fx(t) - Canvas::text_width(s) / 2, height - bottom + 8, s, black);
    }
    for (double t : ticks(y0, y1, plot.log_y)) {
        c.line(left, fy(t), width - right, fy(t), grey);
        const std::string s = tick_label(t);
        c.text(left - 6 - Canvas::text_width(s), fy(t) - 5, s, black);
    }
    c.line(left, top, left, height - bottom, black, 2);
    c.line(left, height - bottom, width - right, height - bottom, black, 2);
    for (const PlotSeries& s : plot.lines)
        for (size_t i = 1; i < s.points.size(); ++i)
            c.line(fx(s.points[i - 1].first), fy(s.points[i - 1].second), fx(s.points[i].first), fy(s.points[i].second),
                   s.color, 2);
    for (const PlotPoint& p : plot.points) c.disc(fx(p.x), fy(p.y), 5, p.color);
    // Labels at scale 1, each at the first of eight spots around its point
    // that overlaps no label placed before and no point; else the spot that
    // overlaps least, alternating sides so a crowd fans out.
    struct Box {
        int x0, y0, x1, y1;
        int overlap(const Box& o) const {
            return std::max(0, std::min(x1, o.x1) - std::max(x0, o.x0)) *
                   std::max(0, std::min(y1, o.y1) - std::max(y0, o.y0));
        }
    };
    std::vector<Box> taken;
    for (const PlotPoint& p : plot.points) taken.push_back({fx(p.x) - 5, fy(p.y) - 5, fx(p.x) + 6, fy(p.y) + 6});
    int alternate = 0;
    for (const PlotPoint& p : plot.points) {
        if (p.label.empty()) continue;
        const int w = Canvas::text_width(p.label, 1), h = 5, x = fx(p.x), y = fy(p.y);
        const Box spots[] = {{x + 7, y - 9, x + 7 + w, y - 9 + h},       {x + 7, y + 4, x + 7 + w, y + 4 + h},
                             {x - 7 - w, y - 9, x - 7, y - 9 + h},       {x - 7 - w, y + 4, x - 7, y + 4 + h},
                             {x + 7, y - 2, x + 7 + w, y - 2 + h},       {x - 7 - w, y - 2, x - 7, y - 2 + h},
                             {x - w / 2, y - 15, x - w / 2 + w, y - 10}, {x - w / 2, y + 9, x - w / 2 + w, y + 14}};
        int best = -1, best_overlap = 1 << 30;
        for (int k = 0; k < 8; ++k) {
            const int i = (k + 2 * (alternate & 1)) % 8;  // odd labels try the left side first
            const Box& s = spots[i];
            if (s.x0 < 0 || s.y0 < 0 || s.x1 > width || s.y1 > height) continue;
            int o = 0;
            for (const Box& t : taken) o += s.overlap(t);
            if (o < best_overlap) best = i, best_overlap = o;
            if (o == 0) break;
        }
        ++alternate;
        if (best < 0) continue;
        taken.push_back(spots[best]);
        c.text(spots[best].x0, spots[best].y0, p.label, black, 1);
    }
    return c.write(path);
}

}  // namespace lc_bench
