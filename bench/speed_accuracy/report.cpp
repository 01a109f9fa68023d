#include "report.h"

#include <sys/utsname.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <string>
#include <thread>

#include "measure/results.h"
#include "shaders/shader_library.h"
#include "targets.h"

namespace fs = std::filesystem;

namespace lc_bench {

using lc_measure::error_cell;
using lc_measure::fmt;

namespace {

// What the plot of an effect shows (bench/plot_results.py draws it from summary.csv).
std::string plot_legend(const std::vector<Row>& rows, const std::string& effect, const std::string& plots) {
    const std::string file = "pareto_" + effect + ".png";
    if (!plots.empty()) return "`" + file + "` not drawn: " + plots;
    bool off_front = false;
    for (const Row& r : rows) off_front |= r.effect == effect && r.plot == OnPlot::kPoint;
    std::string legend = "`" + file +
                         "`: x = frame time in ms (median of every timed frame), y = mean error against the Embree "
                         "truth (0-255), one colour per technique (legend), each point named by the table's label "
                         "column, grey line = Pareto front";
    if (off_front)
        legend +=
            " (points drawn in their own mesh's view, the per-vertex rows \"pv ...\" of the per-mesh groups and the "
            "glass cube's and the glass queen's rows, are hollow and left out of the front: their ms is of another "
            "view; so are the "
            "dispersion rows and their controls, whose error is against another truth, the three-index one; the "
            "per-mesh infinite and per-fragment rows are in the table only)";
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
    return cpu + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads, " + u.sysname + " " +
           u.release;
}

const Row* find_row(const std::vector<Row>& rows, const std::string& effect, const std::string& technique,
                    const std::string& setting_prefix) {
    for (const Row& r : rows)
        if (r.effect == effect && r.technique == technique &&
            r.setting.compare(0, setting_prefix.size(), setting_prefix) == 0)
            return &r;
    return nullptr;
}

const Row* find_row(const std::vector<Row>& rows, const std::string& effect, const RowPick& pick) {
    return find_row(rows, effect, pick.technique, pick.setting_prefix);
}

// "1.362 (1.310-1.401)": a ratio's median and its spread over repeats.
std::string spread_cell(double median, double min, double max) {
    return fmt(median, 3) + " (" + fmt(min, 3) + "-" + fmt(max, 3) + ")";
}

std::string pick_text(const RowPick& pick) {
    return pick.technique + (pick.setting_prefix.empty() ? "" : " \"" + pick.setting_prefix + "...\"");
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
        s += (i > 1 ? ", " : "") + fmt(per_doubling, 2) + " (" + fmt(xy[i - 1].first, 0) + "->" + fmt(xy[i].first, 0) +
             ")";
        if (per_doubling >= 1.7 && linear_from < 0) linear_from = int(i - 1);
        if (per_doubling < 1.7 && linear_from >= 0) linear_from = -2;  // linear, then not: noted below
    }
    if (linear_from == -1)
        verdict =
            "sub-linear over the whole range: a fixed per-frame cost dominates (linear would be 2.00 per doubling of " +
            what + ")";
    else if (linear_from == -2)
        verdict = "not monotonic in its growth; see the rows";
    else if (linear_from == 0)
        verdict = "close to linear in " + what + " over the whole range (2.00 = linear)";
    else
        verdict = "sub-linear up to " + fmt(xy[size_t(linear_from)].first, 0) +
                  " (fixed cost), then close to linear in " + what + " (2.00 = linear)";
    return "time ratio per doubling of " + what + ": " + s + ". " + verdict + ".";
}

// The per-vertex target: mean error under the goal's on the demo's meshes (its
// floor's cell size, the sphere for its lathe pieces), or where it breaks.
void per_vertex_target(const std::vector<Row>& rows, const Goal& goal, std::ostream& md) {
    const double kTarget = goal.max_error;
    std::string list;
    const Row *demo = nullptr, *ball = nullptr, *two = nullptr, *coarse = nullptr, *finest = nullptr, *meets = nullptr;
    for (const Row& r : rows) {
        if (r.technique != goal.candidate.technique) continue;
        const Row* pf = find_row(rows, r.effect, goal.baseline.technique, r.setting);
        list += std::string(list.empty() ? "" : "; ") + r.effect + " " + r.setting.substr(r.setting.find(' ') + 1) +
                " " + fmt(r.mean_err, 2) + (pf ? " (per fragment " + fmt(pf->mean_err, 2) + ")" : "") + " at " +
                fmt(r.ratio, 2) + "x the per-fragment cost";
        if (r.effect != goal.effect) continue;
        if (r.setting.find("demo density") != std::string::npos) demo = &r;
        if (r.setting.find("sphere 48x96") != std::string::npos) ball = &r;
        if (r.setting.find("2 triangles") != std::string::npos) two = &r;
        if (r.setting.find("8x8 ") != std::string::npos) coarse = &r;
        if (r.setting.find(" floor ") != std::string::npos) {
            finest = &r;  // the floor rows run coarse to fine
            if (!meets && r.mean_err < kTarget) meets = &r;
        }
    }
    md << "- **" << goal.claim << "**: mean error per vertex, mesh by mesh: " << list << ".";
    if (!demo || !ball) return void(md << "\n");
    auto verdict = [&](const Row* r) { return fmt(r->mean_err, 2) + (r->mean_err < kTarget ? " (met)" : " (missed)"); };
    md << " On the demo's meshes: the floor at the demo's cell size (0.167 m: 24x24 quads on this 4 m floor) "
       << verdict(demo) << "; the 48x96 mirror sphere, standing in for the lathe pieces, " << verdict(ball) << ".";
    if (two && coarse) {
        const Row* pf = find_row(rows, goal.effect, goal.baseline.technique, demo->setting);
        md << " Where it breaks: across large triangles near the box, where the corrected direction is far from linear "
              "over a triangle: the floor of 2 triangles "
           << fmt(two->mean_err, 1) << ", cut 8x8 " << fmt(coarse->mean_err, 1)
           << ". The error falls as the cells shrink (the floor rows above), but at the demo's floor density it is "
           << fmt(demo->mean_err, 2)
           << (pf ? " against per fragment's " + fmt(pf->mean_err, 2) + " on the same view" : "")
           << (demo->mean_err < kTarget ? ": under the target."
                                        : ": the demo's --quality low floor misses the target. ");
        if (demo->mean_err >= kTarget) {
            if (meets)
                md << "The coarsest floor measured that meets it is "
                   << meets->setting.substr(meets->setting.find("floor")) << ".";
            else
                md << "No floor cut measured meets it (the finest, "
                   << finest->setting.substr(finest->setting.find("floor")) << ", is " << fmt(finest->mean_err, 2)
                   << "), while per fragment is " << (pf ? fmt(pf->mean_err, 2) : "?")
                   << " on any cut: on this view the target is within reach of per-fragment correction only.";
        }
    }
    md << "\n";
}

// The per-vertex goal's verdict for the targets table: met when the demo's
// floor cut and the 48x96 sphere are both under the goal's mean error.
std::string per_vertex_verdict(const std::vector<Row>& rows, const Goal& goal, std::string* errors) {
    const Row *demo = nullptr, *ball = nullptr;
    for (const Row& r : rows) {
        if (r.effect != goal.effect || r.technique != goal.candidate.technique) continue;
        if (r.setting.find("demo density") != std::string::npos) demo = &r;
        if (r.setting.find("sphere 48x96") != std::string::npos) ball = &r;
    }
    if (!demo || !ball) return "**not measured yet** (no per-vertex row of the demo's floor cut or the 48x96 sphere)";
    *errors = "floor " + fmt(demo->mean_err, 2) + ", sphere " + fmt(ball->mean_err, 2);
    const bool met = demo->mean_err < goal.max_error && ball->mean_err < goal.max_error;
    return met ? "**met**" : "**missed** (where it breaks: below)";
}

// One line of the targets table for a ratio goal: the ratio's median and
// spread over repeats, its limit, the errors and the verdict.
void ratio_goal_row(const std::vector<Row>& rows, const Goal& goal, std::ostream& md) {
    const Row* cand = find_row(rows, goal.effect, goal.candidate);
    const Row* base = find_row(rows, goal.effect, goal.baseline);
    const Spread r = cand && base ? ratio_spread(*cand, *base) : Spread{};
    md << "| " << goal.claim << " | " << (cand ? cand->id() : pick_text(goal.candidate)) << " | "
       << (base ? base->id() : pick_text(goal.baseline)) << " | ";
    if (r.repeats == 0) {
        md << " | " << fmt(goal.max_ratio, 2) << " |  | **not measured yet** ("
           << (!cand   ? "no row " + pick_text(goal.candidate) + " in " + goal.effect
               : !base ? "no row " + pick_text(goal.baseline) + " in " + goal.effect
                       : std::string("the two rows are not timed in the same rounds"))
           << ") |\n";
        return;
    }
    std::string errors, why;
    bool accurate = true;
    if (goal.max_error != 0) {
        const double limit = goal.max_error == kNoWorseThanBaseline ? base->mean_err : goal.max_error;
        accurate = cand->mean_err <= limit;
        errors = fmt(cand->mean_err, 2) + " vs " + fmt(base->mean_err, 2);
        if (!accurate) why = "error " + fmt(cand->mean_err / base->mean_err, 2) + "x the baseline's";
    }
    const bool cheap = r.median <= goal.max_ratio;
    if (!cheap)
        why = "cost " + fmt(100.0 * (r.median / goal.max_ratio - 1.0), 1) + "% over" + (why.empty() ? "" : "; " + why);
    std::string verdict = cheap && accurate ? "**met**" : "**missed** (" + why + ")";
    if (cheap && accurate && r.max > goal.max_ratio)
        verdict += " (by the median; the slowest repeat is " + fmt(r.max, 3) + ")";
    md << spread_cell(r.median, r.min, r.max) << " | " << fmt(goal.max_ratio, 2) << " | " << errors << " | " << verdict
       << " |\n";
}

// The targets: a table of every goal (met, missed or not measured yet), then
// what the figures behind it are.
void targets(const std::vector<Row>& rows, int repeats, std::ostream& md) {
    md << "## Targets\n\n"
       << "Ratio: candidate / baseline timed in the same rounds, the median over " << repeats
       << " repeats of each repeat's median over rounds, (min-max) over the repeats; a goal is met when the median is "
          "within the limit. Mean error in 0-255 against the Embree truth, candidate vs baseline.\n\n"
       << "| target | candidate | baseline | ratio (min-max) | limit | mean err | verdict |\n"
       << "|---|---|---|---|---|---|---|\n";
    for (const Goal& goal : goals()) {
        if (goal.kind == GoalKind::kRatio) {
            ratio_goal_row(rows, goal, md);
        } else {
            std::string errors;
            const std::string verdict = per_vertex_verdict(rows, goal, &errors);
            md << "| " << goal.claim << " | " << pick_text(goal.candidate) << " on the demo's meshes | "
               << pick_text(goal.baseline) << " on the same mesh |  |  | " << errors << " (limit "
               << fmt(goal.max_error, 1) << ") | " << verdict << " |\n";
        }
    }
    md << "\n";

    // What the figures are, goal by goal.
    const Row* clear_1024 = find_row(rows, "clear", "clear", "output=1024 ");
    bool shadow_notes = false;
    for (const Goal& goal : goals()) {
        if (goal.kind == GoalKind::kPerVertex) {
            per_vertex_target(rows, goal, md);
            continue;
        }
        const Row* cand = find_row(rows, goal.effect, goal.candidate);
        const Row* base = find_row(rows, goal.effect, goal.baseline);
        if (!cand || !base || ratio_spread(*cand, *base).repeats == 0) continue;
        const Spread r = ratio_spread(*cand, *base);
        if (goal.effect == "scaling_resolution") {
            md << "- **" << goal.claim << "**: " << fmt(cand->ms_median, 2) << " ms against " << fmt(base->ms_median, 2)
               << " ms (medians).";
            if (clear_1024 && goal.baseline.setting_prefix == "output=1024 ")
                md << " The colour+depth clear, left out of both (" << fmt(clear_1024->ms_median, 2)
                   << " ms at 1024^2), would pull the ratio to about "
                   << fmt((cand->ms_median + clear_1024->ms_median) / (base->ms_median + clear_1024->ms_median), 3)
                   << " if it were timed inside the frames.";
            if (r.median > goal.max_ratio)
                md << " On llvmpipe the fragment shader runs on the CPU, so the correction's ALU (see the static "
                      "costs: "
                      "the variant's extra ops over the infinite one) is paid in full, with no latency to hide it "
                      "behind as on a GPU.";
            md << "\n";
        } else if (goal.effect == "shadows" && !shadow_notes) {
            shadow_notes = true;
            md << "- **Cubemap soft shadows** (" << cand->id() << "): " << fmt(cand->ms_median, 2) << " ms, mean error "
               << fmt(cand->mean_err, 2) << " (p99 " << fmt(cand->p99_err, 1) << ").";
            const Row* best = nullptr;
            // Only maps timed in the candidate's rounds (the same room): the
            // furnished room's maps are another scene.
            for (const Row& m : rows)
                if (m.effect == goal.effect && m.technique == goal.baseline.technique &&
                    ratio_spread(*cand, m).repeats > 0 && (!best || m.mean_err < best->mean_err))
                    best = &m;
            if (best)
                md << " The most accurate shadow map measured in the same room (" << best->setting
                   << ") has mean error " << fmt(best->mean_err, 2) << " at " << fmt(best->ms_median, 2)
                   << " ms; the cubemap shadows cost " << fmt(ratio_spread(*cand, *best).median, 3) << "x that.";
            if (const Row* area = find_row(rows, goal.effect, goal.candidate.technique, "bake=256 filtered radius=")) {
                md << " The area-light rule (lc_light_desc.radius = the truth's 0.25 m) is at mean error "
                   << fmt(area->mean_err, 2) << " (p99 " << fmt(area->p99_err, 1) << "), with no factor to tune";
                const char* separator = "; it costs ";
                for (const Goal& g : goals())
                    if (g.effect == "shadows" && g.kind == GoalKind::kRatio)
                        if (const Row* b = find_row(rows, g.effect, g.baseline)) {
                            const Spread a = ratio_spread(*area, *b);
                            md << separator << spread_cell(a.median, a.min, a.max) << "x " << b->id();
                            separator = " and ";
                        }
                md << ".";
            }
            md << " The map is hard (PCF only softens a texel or two) while the truth is an area light, so its error "
                  "is mostly the missing penumbra; the cubemap's softness widens with distance from the opening as the "
                  "truth's does.\n";
        }
    }
    md << "\n";
}

}  // namespace

void write_markdown(const Bench& bench, const std::map<lc::detail::VariantKey, StaticCost>& costs, const fs::path& out,
                    double seconds, const std::string& plots) {
    const std::vector<Row>& rows = bench.rows;
    const Options& opt = bench.opt;
    std::string command = "build/bench/speed_accuracy --out " + opt.out + (opt.quick ? " --quick" : "");
    if (opt.repeat) command += " --repeat " + std::to_string(opt.repeat);
    if (opt.backend != Options{}.backend) command += std::string(" --backend ") + lc_platform_backend_name(opt.backend);
    if (opt.size != Options{}.size) command += " --size " + std::to_string(opt.size);
    if (!opt.only.empty()) command += " --only " + opt.only;
    std::ofstream md(out / "summary.md");
    md << "# Speed against accuracy\n\n"
       << "Generated by `" << command << "` (bench/speed_accuracy/); do not edit by hand.\n\n"
       << "- machine: " << machine_line() << "\n"
       << "- backend: " << lc_platform_backend_name(lc_platform_get_backend(bench.platform))
       << "; renderer: " << lc_platform_renderer(bench.platform) << "; GL: " << lc_platform_gl_version(bench.platform)
       << "\n"
       << "- output resolution: " << bench.size << "x" << bench.size << " (the scaling rows state their own)\n"
       << "- cubemap: " << kMainCubemap
       << "^2 faces wherever a row does not state its size; shadow probe baked at 256^2, LC_MIPS_FILTERED\n"
       << "- run: " << (opt.quick ? "--quick" : "full") << ", " << opt.repeats() << " repeats of " << opt.rounds()
       << " timed rounds per group (bake stages: 1 x 5) after warm-up, each frame bounded by glFinish, the target "
          "cleared before the timed span; took "
       << fmt(seconds, 0) << " s\n"
       << "- load average (1, 5, 15 min): " << bench.load_at_start << " at the start, " << bench.load_at_end
       << " at the end\n"
       << "- ms: median (min-max) of every timed frame. ratio: this row / its baseline row in the same round, the "
          "median over rounds per repeat, then the median (min-max) over the repeats (baseline and candidates run "
          "round-robin, so noise hits both). Errors: mean and 99th percentile of the per-channel RGB difference in "
          "0-255 against the Embree ground truth of the same view, over the surface's pixels eroded by one; "
          "except the precision rows, whose errors are in texels of a 256^2 cubemap face (their technique says "
          "so).\n\n";

    targets(rows, opt.repeats(), md);

    const std::pair<const char*, const char*> sections[] = {
        {"reflection",
         "Mirror floor and mirror sphere in the textured room. Rows with roughness 0.3 read a LC_MIPS_FILTERED chain "
         "and are compared with the GGX truth of that roughness (trace_glossy: alpha = roughness^2, importance-"
         "sampled reflected directions through the room; its own noise is in the note); `distance` rows use "
         "distance-based roughness (LC_GLOSSY_DISTANCE), their note giving the ratio to the plain level."},
        {"refraction",
         "Glass sphere, ior 1.5. With Fresnel the truth mixes the single-interface refraction and the reflection by "
         "Schlick's F of the hit's normal. The `single_interface` row compares the module's one interface with the "
         "solid's two-interface truth (kTwoInterfaces): the error of the approximation itself; the `solid_sphere`, "
         "`solid_slab` and `solid_back_faces` rows (lc_material.solid, thickness = the ball's diameter) are held to "
         "the same truth, their ratio to that one-interface row (`solid_back_faces` includes its back-face pass, "
         "which lc_draw renders before the draw). `dispersion` rows (lc_material.dispersion 1, Abbe number 20) are "
         "compared with the truth traced at three indices through as many interfaces, and the same draws without "
         "dispersion with those truths (`vs three-index truth`, the controls). The glass cube (half size 0.45 at the "
         "ball's centre, turned 30 degrees about y then 20 about x; thickness 0.9, its edge, for the sphere and slab "
         "models, 1.56, its diagonal, for the back faces) and the chess room's glass queen (scale 1, 1.45 m, standing "
         "at the ball's place, in a view of her own; thickness 0.41, her body's mean diameter, for the sphere model, "
         "1.45, her height, for the back faces) are each measured against their own two-interface truth, their "
         "ratios to their one-interface row."},
        {"shadows",
         "The room with two windows, light outside, white surfaces (lit = N.L * visibility). Truth: a spherical area "
         "light of radius 0.25 m (trace_light, as shadow_test's soft test). Shadow-map rows render the room's own "
         "meshes into the light's map every frame (cost included) and draw with LC_SHADOWS_NO_CUBEMAP."},
        {"clear",
         "The colour+depth clear of the output target alone, at each output size. Every other row clears its target "
         "before its timed span (after the previous frame's glFinish), so the clear, which costs every technique the "
         "same, does not pull their ratios toward 1."},
        {"bake",
         "The textured room baked by lc_cubemap_bake (time per probe: on the CPU path including the read-back to "
         "the CPU copy; `on the GPU` rows LC_BAKE_ON_GPU, nothing read back; `lit` rows every wall lit by a light in "
         "the room with cubemap shadows from a 128^2 bake of it), lc_cubemap_save_ktx of the filtered chain (bytes "
         "per probe in the setting), lc_cubemap_update_step at each budget, and the filtered chain alone on the CPU "
         "and on the GPU."},
        {"scaling_resolution", "Mirror floor + sphere at growing output resolution."},
        {"scaling_draws",
         "N lit passes over the room, each with its own light and cubemap shadows (draws = passes x room meshes)."},
        {"scaling_casters",
         "One sphere caster of growing tessellation through a 1024^2 shadow map, PCF 4, plus the lit room."},
        {"precision",
         "The corrected lookup direction computed on the CPU over the stability work's extreme matrix "
         "(tests/stability: zero and axial directions, points on and outside the box, boxes from 1 mm to 1:10000 "
         "aspect, offsets to 1e5), at fp32 and at emulated fp16 (lc::detail::Half, the mediump inside margin), by "
         "the module's lean exit and the seed's naive formulation. **mean err and p99 err are in texels of a 256^2 "
         "face here, not 0-255**: the angle to the exact double-precision answer; the non-finite results are counted "
         "in the setting and left out of the mean and p99. No timing: CPU emulation says nothing of a GPU's speed."},
    };
    for (const auto& [effect, text] : sections) {
        md << "## " << effect << "\n\n"
           << text
           << "\n\n| label | technique | setting | ms median (min-max) | ratio (min-max over repeats) | baseline | "
              "mean "
              "err | p99 err | note |\n|---|---|---|---|---|---|---|---|---|\n";
        for (const Row& r : rows) {
            if (r.effect != effect) continue;
            md << "| " << r.label << " | " << r.technique << " | " << r.setting << " | ";
            if (r.timed)
                md << fmt(r.ms_median, 2) << " (" << fmt(r.ms_min, 2) << "-" << fmt(r.ms_max, 2) << ") | "
                   << spread_cell(r.ratio, r.ratio_min, r.ratio_max) << " | " << r.baseline;
            else
                md << " |  | ";
            md << " | " << (r.has_error ? error_cell(r.mean_err, 2) : "") << " | "
               << (r.has_error ? error_cell(r.p99_err, 1) : "") << " | " << r.note << " |\n";
        }
        md << "\n";
        if (std::string(effect) == "reflection" || std::string(effect) == "refraction" ||
            std::string(effect) == "shadows")
            md << plot_legend(rows, effect, plots) << ".\n\n";
    }

    // Scaling.
    md << "## Scaling\n\n";
    {
        std::vector<std::pair<double, double>> local, infinite;
        for (const Row& r : rows)
            if (r.effect == "scaling_resolution" && (r.technique == "local_box" || r.technique == "infinite")) {
                const double side = std::stod(r.setting.substr(r.setting.find('=') + 1));
                (r.technique == "local_box" ? local : infinite).emplace_back(side * side, r.ms_median);
            }
        md << "- output resolution, local box: " << doubling_report(local, "pixel count") << "\n"
           << "- output resolution, infinite: " << doubling_report(infinite, "pixel count") << "\n"
           << "  ("
           << (plots.empty() ? "`scaling_resolution.png`: left, ms against output side in pixels, both log, per "
                               "technique; right, each technique's ratio to the infinite cubemap at the same side, "
                               "median with the min-max over repeats as a bar"
                             : "`scaling_resolution.png` not drawn: " + plots)
           << ".)\n";
    }
    {
        std::vector<std::pair<double, double>> xy;
        for (const Row& r : rows)
            if (r.effect == "scaling_draws")
                xy.emplace_back(std::stod(r.setting.substr(r.setting.find('=') + 1)), r.ms_median);
        md << "- lit + shadowed passes: " << doubling_report(xy, "passes") << "\n";
    }
    {
        std::vector<std::pair<double, double>> xy;
        for (const Row& r : rows)
            if (r.effect == "scaling_casters")
                xy.emplace_back(std::stod(r.setting.substr(r.setting.rfind('=') + 1)), r.ms_median);
        md << "- caster triangles through the shadow map: " << doubling_report(xy, "triangles") << "\n\n";
    }

    md << "## Static cost per shader variant\n\n"
       << "Fragment stage of each variant the rows drew with (lc::detail::variant_source), compiled as ES 3.10 to "
          "OpenGL SPIR-V (`glslangValidator -G --auto-map-locations --auto-map-bindings`; SPIR-V needs ES >= 3.10 "
          "and the module's uniforms carry no locations), every loop marked Unroll, `spirv-opt -O` (which unrolls "
          "the loops of constant trip count, as a GPU compiler does with small constant loops), `spirv-dis`; the "
          "counter is bench/speed_accuracy/spirv_cost.cpp, checked by tests/unit/spirv_cost_test.cpp. Counts are "
          "static (every branch counted once), independent of this machine, by the SPIR-V specification's "
          "instruction classes: fetches = image instructions that read texels, one per call site after unrolling "
          "(PCF 4 counts 4, PCF 16 counts 16); ALU = arithmetic, bit, relational and logical, derivative and numeric "
          "conversion instructions and GLSL.std.450 calls; all = every instruction in function bodies (also loads, "
          "stores, composites, phis, branches, returns) less OpFunction, OpFunctionParameter, OpFunctionEnd, "
          "OpLabel and the merge declarations. Loops left: loops the optimizer could not unroll, whose bodies count "
          "once. The shadow map's depth pass is not a library variant and is not counted.\n\n"
       << "| variant | ALU ops | texture fetches | all ops | loops left |\n|---|---|---|---|---|\n";
    for (const auto& [key, c] : costs) {
        md << "| " << lc::detail::variant_name(key).c_str() << " | ";
        if (c.ok)
            md << c.alu << " | " << c.fetches << " | " << c.total << " | " << c.loops_left << " |\n";
        else
            md << " |  |  |  | (" << c.why << ") |\n";
    }
    md << "\n## Not measured yet\n\n";
    for (const Goal& goal : goals())
        if (goal.kind == GoalKind::kRatio &&
            (!find_row(rows, goal.effect, goal.candidate) || !find_row(rows, goal.effect, goal.baseline)))
            md << "- " << goal.claim << ": no row " << pick_text(goal.candidate) << " (or its baseline "
               << pick_text(goal.baseline) << ") in " << goal.effect << " yet.\n";
    md << "- A mediump (fp16) shader variant on a GPU: the module builds highp variants only; the precision rows "
          "emulate fp16 on the CPU (lc::detail::Half, the mediump inside margin) over the extreme matrix "
          "instead, with no timing.\n"
       << "- Per-vertex correction on the chess-room demo's own meshes: the floor grid at the demo's cell size and the "
          "48x96 sphere (for the 64-segment lathe pieces) stand in for them, in the textured room.\n";
}

}  // namespace lc_bench
