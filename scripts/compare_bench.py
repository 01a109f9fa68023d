#!/usr/bin/env python3
"""Compares two speed_accuracy summary.csv files: the same rows (effect,
technique, setting) in the same order, the same columns, the error cells
equal, and how far each timing ratio moved.

    scripts/compare_bench.py OLD.csv NEW.csv [--tolerance 0.10]

Exits 1 if the rows, the columns or any error cell differ; ratios are
reported (median and largest relative change, and every row past the
tolerance) but do not fail it, since they move with the machine's load.
"""
import argparse
import csv
import statistics
import sys


def load(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, list(reader)


def key(row):
    return (row["effect"], row["technique"], row["setting"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--tolerance", type=float, default=0.10, help="relative ratio change to list (0.10 = 10%%)")
    args = parser.parse_args()
    old_columns, old = load(args.old)
    new_columns, new = load(args.new)
    failed = False
    if old_columns != new_columns:
        print(f"columns differ: {old_columns} vs {new_columns}")
        failed = True
    old_keys, new_keys = [key(r) for r in old], [key(r) for r in new]
    if old_keys != new_keys:
        failed = True
        for k in sorted(set(old_keys) - set(new_keys)):
            print("only in old:", k)
        for k in sorted(set(new_keys) - set(old_keys)):
            print("only in new:", k)
        if set(old_keys) == set(new_keys):
            print("same rows, in another order")
    print(f"rows: {len(old)} old, {len(new)} new, {'the same' if old_keys == new_keys else 'DIFFERENT'}")
    by_key = {key(r): r for r in new}
    changes = []
    for r in old:
        s = by_key.get(key(r))
        if s is None:
            continue
        for column in ("mean_err", "p99_err", "baseline"):
            if r[column] != s[column]:
                print(f"{column} differs: {key(r)}: {r[column]} -> {s[column]}")
                failed = True
        if r["ratio"] and s["ratio"] and float(r["ratio"]) > 0:
            changes.append((abs(float(s["ratio"]) / float(r["ratio"]) - 1.0), key(r), r["ratio"], s["ratio"]))
    if changes:
        moved = [c[0] for c in changes]
        print(f"ratios: median change {100 * statistics.median(moved):.1f}%, largest {100 * max(moved):.1f}% "
              f"over {len(changes)} timed rows")
        for change, k, a, b in sorted(changes, reverse=True):
            if change > args.tolerance:
                print(f"  {100 * change:5.1f}%  {' / '.join(k)}: {a} -> {b}")
    print("errors and rows: " + ("DIFFER" if failed else "identical"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
