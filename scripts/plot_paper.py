#!/usr/bin/python3
"""Table and plots of the paper reproduction (scripts/bench-paper).

Reads results/paper/<map>/<strategy>/summary.json and coverage.csv, and
results/paper/sweep/rp_dist_<m>/summary.json; writes into results/paper/:
  table.md                         mean +- std of T_99 and distance, stuck runs, change vs rrt
  violin_<metric>.png              one violin per strategy and map, red dotted line at the mean
  coverage_<map>.png               mean coverage over time per strategy
  rp_dist_sweep.png                T_99 and distance against rp_dist on map_b
Stuck runs (99 % coverage not reached within the time cap) have no T_99; they are counted and left
out of the means, as the paper re-ran its stuck runs.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STRATEGIES = ["rrt", "tmrrt", "tmrrt_code", "greedy", "utility"]
MAPS = ["map_a", "map_b"]
# The paper's means (Lau et al. 2022, Sec. IV-A; anchors.md). Distances are most likely per robot.
PAPER = {
    ("map_a", "rrt"): (184.88, 36.54),
    ("map_a", "tmrrt"): (138.52, 22.11),
    ("map_b", "rrt"): (449.08, 88.77),
    ("map_b", "tmrrt"): (359.96, 60.07),
}


def load(path):
    with open(path) as f:
        return json.load(f)


def mean_std(values):
    values = [v for v in values if v is not None and not math.isnan(v)]
    if not values:
        return float("nan"), float("nan"), 0
    m = sum(values) / len(values)
    s = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1)) if len(values) > 1 else 0.0
    return m, s, len(values)


def metrics(summary):
    runs = summary["runs"]
    done = [r for r in runs if r["t99_s"] is not None]  # reached 99 % coverage
    return {
        "t99": [r["t99_s"] for r in done],
        "total": [r["total_distance_m"] for r in done],
        "per_robot": [r["total_distance_m"] / max(1, len(r["distance_m"])) for r in done],
        "stuck": sum(1 for r in runs if r["stuck"]),
        "incomplete": sum(1 for r in runs if r["t99_s"] is None and not r["stuck"]),
        "n": len(runs),
        "ratio_bound": [r["t99_s"] / r["lower_bound_s"] for r in done if r.get("lower_bound_s")],
        "coverage": [r["coverage"] for r in runs],
    }


def fmt(m, s):
    return "n/a" if math.isnan(m) else f"{m:.1f} +- {s:.1f}"


def change(x, base):
    """The paper's figure ((rrt - x) / x) and the plain ratio x / rrt."""
    if math.isnan(x) or math.isnan(base) or x == 0 or base == 0:
        return "n/a"
    return f"{100.0 * (base - x) / x:+.1f} % (ratio {x / base:.3f})"


def table(root, data):
    lines = [
        "Means +- standard deviations over the runs that reached 99 % coverage. 'stuck': hit the",
        "time cap below 99 %; 'ended early': the system declared itself done below 99 % "
        "(mean final",
        "coverage of all runs in the last column). 'vs rrt' gives the paper's figure "
        "((rrt - x) / x,",
        "positive = better than rrt) and the plain ratio x / rrt. Paper values: Lau et al. 2022,",
        "Sec. IV-A (Gazebo, gmapping, move_base with TEB), distances most likely per robot.",
        "",
        "| map | strategy | runs | stuck | ended early | T_99 [s] | T_99 vs rrt |"
        " distance per robot [m] | distance vs rrt | total distance [m] | T_99 / lower bound |"
        " final coverage | paper T [s] | paper distance [m] |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for mp in MAPS:
        base = data.get((mp, "rrt"))
        base_t = mean_std(base["t99"])[0] if base else float("nan")
        base_d = mean_std(base["per_robot"])[0] if base else float("nan")
        for st in STRATEGIES:
            d = data.get((mp, st))
            if d is None:
                continue
            t, ts, _ = mean_std(d["t99"])
            pr, prs, _ = mean_std(d["per_robot"])
            tot, tots, _ = mean_std(d["total"])
            rb, _, _ = mean_std(d["ratio_bound"])
            paper_t, paper_d = PAPER.get((mp, st), (None, None))
            cov, _, _ = mean_std(d["coverage"])
            lines.append(
                f"| {mp} | {st} | {d['n']} | {d['stuck']} | {d['incomplete']} | {fmt(t, ts)} | "
                f"{'-' if st == 'rrt' else change(t, base_t)} | {fmt(pr, prs)} | "
                f"{'-' if st == 'rrt' else change(pr, base_d)} | {fmt(tot, tots)} | "
                f"{'n/a' if math.isnan(rb) else f'{rb:.2f}'} | {cov:.4f} | "
                f"{paper_t if paper_t else '-'} | {paper_d if paper_d else '-'} |")
    lines.append("")
    lines.append("Paper's figures: map A duration 33.46 %, distance 65.26 %; "
                 "map B 24.76 %, 47.78 %.")
    with open(os.path.join(root, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def violins(root, data):
    for key, label in [("t99", "T_99 [s]"), ("per_robot", "distance per robot [m]"),
                       ("total", "total distance [m]")]:
        fig, axes = plt.subplots(1, len(MAPS), figsize=(5 * len(MAPS), 4))
        for ax, mp in zip(axes, MAPS):
            names, series = [], []
            for st in STRATEGIES:
                d = data.get((mp, st))
                if d and d[key]:
                    names.append(st)
                    series.append(d[key])
            if series:
                parts = ax.violinplot(series, showextrema=True)
                for i, s in enumerate(series, start=1):
                    m = sum(s) / len(s)
                    ax.hlines(m, i - 0.3, i + 0.3, colors="red", linestyles="dotted")
                ax.set_xticks(range(1, len(names) + 1))
                ax.set_xticklabels(names)
                del parts
            ax.set_title(mp)
            ax.set_ylabel(label)
        fig.tight_layout()
        fig.savefig(os.path.join(root, f"violin_{key}.png"), dpi=110)
        plt.close(fig)


def coverage_curves(root):
    for mp in MAPS:
        fig, ax = plt.subplots(figsize=(6, 4))
        for st in STRATEGIES:
            path = os.path.join(root, mp, st, "coverage.csv")
            if not os.path.exists(path):
                continue
            by_time = {}
            with open(path) as f:
                for row in csv.DictReader(f):
                    t = round(float(row["t_s"]))
                    by_time.setdefault(t, []).append(float(row["coverage"]))
            times = sorted(by_time)
            ax.plot(times, [sum(by_time[t]) / len(by_time[t]) for t in times], label=st)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("mean coverage")
        ax.set_ylim(0, 1.02)
        ax.set_title(f"{mp}: coverage over time")
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(root, f"coverage_{mp}.png"), dpi=110)
        plt.close(fig)


def sweep(root):
    base = os.path.join(root, "sweep")
    if not os.path.isdir(base):
        return
    points = []
    for name in os.listdir(base):
        if not name.startswith("rp_dist_"):
            continue
        d = metrics(load(os.path.join(base, name, "summary.json")))
        points.append((float(name[len("rp_dist_"):]), d))
    points.sort(key=lambda p: p[0])
    if not points:
        return
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    xs = [p[0] for p in points]
    for ax, key, label in [(a1, "t99", "T_99 [s]"), (a2, "per_robot", "distance per robot [m]")]:
        ms = [mean_std(p[1][key]) for p in points]
        ax.errorbar(xs, [m[0] for m in ms], yerr=[m[1] for m in ms], marker="o", capsize=3)
        ax.set_xlabel("rp_dist [m]")
        ax.set_ylabel(label)
        ax.set_title(f"map_b, tmrrt: {label} vs rp_dist")
    fig.tight_layout()
    fig.savefig(os.path.join(root, "rp_dist_sweep.png"), dpi=110)
    plt.close(fig)
    with open(os.path.join(root, "table.md"), "a") as f:
        f.write("\n## rp_dist sweep on map_b (tmrrt)\n\n"
                "| rp_dist [m] | runs | reached 99 % | T_99 [s] |"
                " distance per robot [m] | final coverage |\n|---|---|---|---|---|---|\n")
        for x, d in points:
            f.write(f"| {x:g} | {d['n']} | {len(d['t99'])} | {fmt(*mean_std(d['t99'])[:2])} | "
                    f"{fmt(*mean_std(d['per_robot'])[:2])} | {mean_std(d['coverage'])[0]:.4f} |\n")


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "results/paper"
    data = {}
    for mp in MAPS:
        for st in STRATEGIES:
            path = os.path.join(root, mp, st, "summary.json")
            if os.path.exists(path):
                data[(mp, st)] = metrics(load(path))
    table(root, data)
    violins(root, data)
    coverage_curves(root)
    sweep(root)


if __name__ == "__main__":
    main()
