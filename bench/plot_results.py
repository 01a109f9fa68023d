#!/usr/bin/env python3
"""Draws the speed_accuracy plots from its summary.csv with matplotlib.

    bench/plot_results.py RESULTS/summary.csv OUT_DIR [--caption TEXT]

Writes into OUT_DIR:
  pareto_reflection.png, pareto_refraction.png, pareto_shadows.png
      mean error against the Embree truth (0-255) over frame time (ms), one
      colour per technique, each point named by the row's label, the Pareto
      front as a grey line (rows whose plot column is "point" are drawn
      hollow and left out of the front: their ms is of another view, or
      their error of another truth);
  scaling_resolution.png
      ms against output side (log-log) per technique, with the clear the
      frames leave out, and each technique's ratio to the infinite cubemap
      at the same side (median, min-max over repeats as a bar).

speed_accuracy runs it at the end of a run. Uses the Agg backend (no
display). Exits 3 with one line on stderr when matplotlib is missing.
"""
import argparse
import csv
import os
import sys


def number(text):
    return float(text) if text not in (None, "") else None


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for column in ("ms_median", "ms_min", "ms_max", "ratio", "ratio_min", "ratio_max", "mean_err", "p99_err"):
            r[column] = number(r.get(column))
    return rows


def pareto_front(points):
    """The (x, y) points no other beats on both (lower is better), by x."""
    front, best = [], float("inf")
    for x, y in sorted(points):
        if y < best:
            front.append((x, y))
            best = y
    return front


def place_labels(ax, fig, points):
    """Labels each (x, y, text) point, trying a few offsets for one that overlaps no label placed before."""
    offsets = [(5, 4, "left", "bottom"), (5, -4, "left", "top"), (-5, 4, "right", "bottom"), (-5, -4, "right", "top"),
               (0, 9, "center", "bottom"), (0, -9, "center", "top"), (12, 12, "left", "bottom"),
               (-12, -12, "right", "top")]
    renderer = fig.canvas.get_renderer()
    placed = []
    for x, y, text in points:
        best = None
        for dx, dy, ha, va in offsets:
            label = ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points", ha=ha, va=va, fontsize=7)
            box = label.get_window_extent(renderer)
            if not any(box.overlaps(other) for other in placed):
                best = (label, box)
                break
            label.remove()
        if best is None:  # every offset overlaps: keep the first, with a leader line
            dx, dy, ha, va = offsets[0]
            label = ax.annotate(text, (x, y), xytext=(dx + 10, dy + 10), textcoords="offset points", ha=ha, va=va,
                                fontsize=7, arrowprops={"arrowstyle": "-", "color": "0.6", "lw": 0.5})
            best = (label, label.get_window_extent(renderer))
        placed.append(best[1])


def pareto_plot(plt, rows, effect, out_dir, caption):
    rows = [r for r in rows if r["effect"] == effect and r.get("plot") in ("front", "point")
            and r["ms_median"] is not None and r["mean_err"] is not None]
    if not rows:
        return None
    fig, ax = plt.subplots(figsize=(9, 6), dpi=110)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    techniques = []
    for r in rows:
        if r["technique"] not in techniques:
            techniques.append(r["technique"])
    for i, technique in enumerate(techniques):
        colour = colours[i % len(colours)]
        mine = [r for r in rows if r["technique"] == technique]
        front = [r for r in mine if r["plot"] == "front"]
        other = [r for r in mine if r["plot"] == "point"]
        if front:
            ax.scatter([r["ms_median"] for r in front], [r["mean_err"] for r in front], color=colour, s=28, zorder=3,
                       label=technique)
        if other:
            ax.scatter([r["ms_median"] for r in other], [r["mean_err"] for r in other], facecolors="none",
                       edgecolors=colour, s=28, zorder=3,
                       label=technique + " (own view or truth, off the front)")
    front = pareto_front([(r["ms_median"], r["mean_err"]) for r in rows if r["plot"] == "front"])
    ax.plot([x for x, _ in front], [y for _, y in front], color="0.45", lw=1.2, zorder=2,
            label="Pareto front (lower left is better)")
    errors = [r["mean_err"] for r in rows if r["mean_err"] > 0]
    if errors and max(errors) / min(errors) > 20:
        ax.set_yscale("log")
    ax.set_xlabel("frame time (ms, median of the timed frames)")
    ax.set_ylabel("mean error against the Embree truth (0-255" + (", log scale)" if ax.get_yscale() == "log" else ")"))
    ax.set_title(f"{effect}: error against cost" + (f"\n{caption}" if caption else ""), fontsize=10)
    ax.margins(x=0.08, y=0.08)  # room for the labels of the outermost points
    ax.grid(True, which="both", color="0.9", lw=0.6)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    fig.canvas.draw()
    place_labels(ax, fig, [(r["ms_median"], r["mean_err"], r["label"] or r["setting"]) for r in rows])
    path = os.path.join(out_dir, f"pareto_{effect}.png")
    fig.savefig(path)
    plt.close(fig)
    return path


def output_side(setting):
    # "output=1024 cube=256" -> 1024
    for word in setting.split():
        if word.startswith("output="):
            return int(word.split("=", 1)[1])
    return None


def scaling_plot(plt, rows, out_dir, caption):
    scaling = [r for r in rows if r["effect"] == "scaling_resolution" and r["ms_median"] is not None]
    if not scaling:
        return None
    clears = [r for r in rows if r["effect"] == "clear" and r["ms_median"] is not None]
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 5), dpi=110)
    techniques = []
    for r in scaling:
        if r["technique"] not in techniques:
            techniques.append(r["technique"])
    series = [(t, [r for r in scaling if r["technique"] == t], "-o") for t in techniques]
    if clears:
        series.append(("colour+depth clear (left out of the frames)", clears, "--s"))
    left_labels = []
    sides = set()
    for name, mine, style in series:
        xs = [output_side(r["setting"]) for r in mine]
        ys = [r["ms_median"] for r in mine]
        sides.update(xs)
        left.plot(xs, ys, style, label=name, ms=5)
        left_labels += [(x, y, f"{y:.2f}") for x, y in zip(xs, ys)]
    left.set_xscale("log", base=2)
    left.set_yscale("log")
    left.set_xlabel("output side (pixels, square target)")
    left.set_ylabel("frame time (ms, median of the timed frames)")
    left.set_title("frame time against output resolution", fontsize=10)
    left.grid(True, which="both", color="0.9", lw=0.6)
    left.legend(fontsize=8)

    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, technique in enumerate(techniques):
        mine = [r for r in scaling if r["technique"] == technique and r["ratio"] is not None]
        if not mine or all(r["baseline"] == r["technique"] + " " + r["setting"] for r in mine):
            continue  # the baseline itself: 1.0 everywhere
        xs = [output_side(r["setting"]) for r in mine]
        ys = [r["ratio"] for r in mine]
        low = [r["ratio"] - (r["ratio_min"] if r["ratio_min"] is not None else r["ratio"]) for r in mine]
        high = [(r["ratio_max"] if r["ratio_max"] is not None else r["ratio"]) - r["ratio"] for r in mine]
        right.errorbar(xs, ys, yerr=[low, high], fmt="-o", capsize=3, ms=5, color=colours[i % len(colours)],
                       label=f"{technique} / {mine[0]['baseline'].split()[0]}")
        for x, y in zip(xs, ys):
            right.annotate(f"{y:.3f}", (x, y), xytext=(5, 4), textcoords="offset points", fontsize=7)
    right.axhline(1.0, color="0.5", lw=0.8, ls=":")
    right.set_xscale("log", base=2)
    right.set_xlabel("output side (pixels, square target)")
    right.set_ylabel("ms ratio, same rounds (bar: min-max over repeats)")
    right.set_title("ratio to the infinite cubemap at the same resolution", fontsize=10)
    right.grid(True, which="both", color="0.9", lw=0.6)
    if right.get_legend_handles_labels()[0]:
        right.legend(fontsize=8)
    for ax in (left, right):  # the sides themselves as ticks, not powers of two
        ax.set_xticks(sorted(sides))
        ax.set_xticklabels([str(side) for side in sorted(sides)])
        ax.xaxis.set_minor_locator(plt.NullLocator())
    if caption:
        fig.suptitle(caption, fontsize=10)
    fig.tight_layout()
    fig.canvas.draw()
    place_labels(left, fig, left_labels)
    path = os.path.join(out_dir, "scaling_resolution.png")
    fig.savefig(path)
    plt.close(fig)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("summary", help="speed_accuracy's summary.csv")
    parser.add_argument("out_dir", help="where the PNG files go")
    parser.add_argument("--caption", default="", help="a line under each title, e.g. the backend and renderer")
    args = parser.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")  # files only, no display
        import matplotlib.pyplot as plt
    except ImportError:
        print(f"plot_results.py: no matplotlib for {sys.executable} (Debian: python3-matplotlib); no plots drawn",
              file=sys.stderr)
        return 3
    rows = load(args.summary)
    written = [pareto_plot(plt, rows, effect, args.out_dir, args.caption)
               for effect in ("reflection", "refraction", "shadows")]
    written.append(scaling_plot(plt, rows, args.out_dir, args.caption))
    for path in written:
        if path:
            print(f"plot_results.py: wrote {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
