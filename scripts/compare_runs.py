#!/usr/bin/python3
"""Markdown table comparing batches of tmrrt_explore runs:
compare_runs.py [--final] ROOT NAME [NAME ...]

Reads ROOT/NAME/summary.json; the first NAME is the reference for the ratios. Means and standard
deviations are over the runs that reached 99 % coverage. With --final the table compares the end
of every run instead (final coverage, done time, distance, aborts, timeouts: means over all runs),
for batches in which few runs reach 99 %."""
import json
import math
import os
import sys


def mean_std(values):
    values = [v for v in values if v is not None]
    if not values:
        return float("nan"), float("nan")
    m = sum(values) / len(values)
    s = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1)) if len(values) > 1 else 0.0
    return m, s


def final_table(rows):
    print("| batch | runs | stuck | final coverage (of every cell seen) |"
          " time the system declared done [s] | total distance [m] |"
          " goals aborted by the navigator | goal timeouts |")
    print("|---|---|---|---|---|---|---|---|")
    for name, runs in rows:
        def mean(key):
            return mean_std([r.get(key) for r in runs])[0]
        stuck = sum(1 for r in runs if r["stuck"])
        print(f"| {name} | {len(runs)} | {stuck} | {mean('coverage'):.3f} "
              f"({mean('seen_coverage'):.3f}) | {mean('done_s'):.0f} | "
              f"{mean('total_distance_m'):.1f} | {mean('aborted'):.1f} | {mean('timeouts'):.1f} |")


def main():
    args = sys.argv[1:]
    final = bool(args) and args[0] == "--final"
    if final:
        args = args[1:]
    root, names = args[0], args[1:]
    rows = []
    for name in names:
        runs = json.load(open(os.path.join(root, name, "summary.json")))["runs"]
        rows.append((name, [r for r in runs if "error" not in r]))
    if final:
        final_table(rows)
        return
    ref_t = mean_std([r["t99_s"] for r in rows[0][1]])[0]
    ref_d = mean_std([r["total_distance_m"] for r in rows[0][1] if r["completed"]])[0]
    print("| batch | runs | completed (99 %) | stuck | T_99 [s] | T_99 / first |"
          " total distance [m] | distance / first | final coverage |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, runs in rows:
        t, ts = mean_std([r["t99_s"] for r in runs])
        d, ds = mean_std([r["total_distance_m"] for r in runs if r["completed"]])
        c, _ = mean_std([r["coverage"] for r in runs])
        done = sum(1 for r in runs if r["completed"])
        stuck = sum(1 for r in runs if r["stuck"])
        rt = t / ref_t if ref_t and not math.isnan(t) else float("nan")
        rd = d / ref_d if ref_d and not math.isnan(d) else float("nan")
        print(f"| {name} | {len(runs)} | {done} | {stuck} | {t:.1f} +- {ts:.1f} | {rt:.3f} | "
              f"{d:.1f} +- {ds:.1f} | {rd:.3f} | {c:.4f} |")


if __name__ == "__main__":
    main()
