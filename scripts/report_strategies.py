#!/usr/bin/python3
"""The report of scripts/bench-strategies: report_strategies.py RESULTS DOC_RESULTS

Reads RESULTS/run.json (command, seed, commit, machine), RESULTS/maps/layouts.txt and
RESULTS/<batch>/<strategy>/summary.json; writes DOC_RESULTS/strategies.md, its plots
(strategies_*.png) and, in DOC_RESULTS/strategies/, the picture of every run that did not reach
99 % of the explorable area (with the cleaned merged map the pipeline ended on).
"""
import json
import os
import shutil
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MAX_PICTURES = 40  # failure pictures copied into the documentation


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def fmt(v, digits=1):
    return "-" if v is None else f"{v:.{digits}f}"


def load_batches(root):
    """{batch: {strategy: summary}} for every batch folder holding summaries."""
    batches = {}
    for batch in sorted(os.listdir(root)):
        path = os.path.join(root, batch)
        if batch == "maps" or not os.path.isdir(path):
            continue
        for strategy in sorted(os.listdir(path)):
            summary = os.path.join(path, strategy, "summary.json")
            if os.path.exists(summary):
                with open(summary) as f:
                    batches.setdefault(batch, {})[strategy] = json.load(f)
    return batches


def figures(runs):
    """The table's figures over runs (failed runs, with an error, are left out)."""
    ok = [r for r in runs if not r.get("error")]
    done = [r for r in ok if r["t99_s"] is not None]
    return {
        "runs": len(ok),
        "failed": len(runs) - len(ok),
        "reached": len(done),
        "ended_early": sum(1 for r in ok if r.get("ended_early")),
        "cap": sum(1 for r in ok if r["stuck"]),
        "never_done": sum(1 for r in ok if r.get("done_s") is None),
        "t90": median([r["t90_s"] for r in ok]),
        "t99": median([r["t99_s"] for r in done]),
        "distance": median([r["total_distance_m"] for r in done]),
        "bound": median([r["t99_over_bound"] for r in done]),
    }


def row(name, f):
    return (f"| {name} | {f['runs']} | {f['reached']} | {f['ended_early']} | {f['cap']} | "
            f"{f['never_done']} | "
            f"{fmt(f['t90'])} | {fmt(f['t99'])} | {fmt(f['distance'])} | {fmt(f['bound'], 2)} |")


HEADER = ("| {} | runs | reached 99 % | ended early | below 99 % at the cap | never said done | "
          "median T_90 [s] | median T_99 [s] | median total distance [m] | "
          "median T_99 / lower bound |\n"
          "|---|---|---|---|---|---|---|---|---|---|")


def why(run):
    """One line on why a run did not reach 99 %: how it ended and what its leftover says."""
    end = "hit the cap" if run["stuck"] else ("ended early" if run.get("ended_early") else "ended")
    left = run.get("leftover", {})
    reasons = ", ".join(f"{k} {v}" for k, v in left.get("by_reason", {}).items() if v)
    return (f"{end} at {run['end_s']:.0f} s with {100 * run['coverage']:.2f} %; "
            f"{left.get('cells', 0)} explorable cells unobserved ({reasons or 'none'})")


def plots(batches, strategies, doc):
    per = {s: [] for s in strategies}
    for by in batches.values():
        for s, summary in by.items():
            per[s].extend(summary["runs"])
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    names = [s for s in strategies if per[s]]
    share = [figures(per[s])["reached"] / max(1, figures(per[s])["runs"]) for s in names]
    ax[0].bar(names, share, color="#4c72b0")
    ax[0].set_ylim(0, 1.05)
    ax[0].set_ylabel("runs that reached 99 %")
    ratios = [[r["t99_over_bound"] for r in per[s] if r.get("t99_over_bound")] for s in names]
    ax[1].boxplot([v if v else [float("nan")] for v in ratios], labels=names, showfliers=True)
    ax[1].set_ylabel("T_99 / lower bound")
    for a in ax:
        a.tick_params(axis="x", rotation=20)
    fig.tight_layout()
    fig.savefig(os.path.join(doc, "strategies_overview.png"), dpi=110)
    plt.close(fig)


def main():
    root, doc = sys.argv[1], sys.argv[2]
    with open(os.path.join(root, "run.json")) as f:
        run = json.load(f)
    batches = load_batches(root)
    strategies = []
    for by in batches.values():
        strategies += [s for s in by if s not in strategies]
    os.makedirs(doc, exist_ok=True)
    pictures = os.path.join(doc, "strategies")
    shutil.rmtree(pictures, ignore_errors=True)
    os.makedirs(pictures)
    plots(batches, strategies, doc)

    layouts = []
    layouts_txt = os.path.join(root, "maps", "layouts.txt")
    if os.path.exists(layouts_txt):
        with open(layouts_txt) as f:
            layouts = [line.strip() for line in f if line.strip()]

    out = ["# Strategies on the evaluation set (`scripts/bench-strategies`)", ""]
    out.append(f"- command: `{run['command']}`")
    out.append(f"- commit: {run['commit']}; machine: {run['machine']}")
    out.append(f"- ran {run['started']} to {run['finished']}; "
               f"seed {run['seed']} (drawn when it ran)")
    out.append(f"- batches: {len(batches)} (map x robot count; starts close / far in turn, "
               "localisation noise in every third)")
    if layouts:
        out.append("- generated layouts (`make_maps --layout KIND --seed N`):")
        out += [f"  - {line}" for line in layouts]
    out += ["", "## All batches", "", HEADER.format("strategy")]
    for s in strategies:
        runs = [r for by in batches.values() if s in by for r in by[s]["runs"]]
        out.append(row(s, figures(runs)))
    out += ["", "![completion and T_99 over the lower bound](strategies_overview.png)", "",
            "## Per batch", "", HEADER.format("batch / strategy")]
    failures = []
    for batch, by in batches.items():
        for s in strategies:
            if s not in by:
                continue
            out.append(row(f"{batch} / {s}", figures(by[s]["runs"])))
            for r in by[s]["runs"]:
                if r.get("error") or r["t99_s"] is not None:
                    continue
                failures.append((batch, s, r))
    out += ["", "## Runs that did not reach 99 %", ""]
    if not failures:
        out.append("None.")
    for k, (batch, s, r) in enumerate(failures):
        line = f"- {batch} / {s}, seed {r['seed']}: {why(r)}"
        stem = os.path.join(root, batch, s, f"run_{r['seed']}")
        if k < MAX_PICTURES:
            for suffix in ("", "_pipeline"):
                src = f"{stem}{suffix}.png"
                if os.path.exists(src):
                    name = f"{batch}_{s}_{r['seed']}{suffix}.png"
                    shutil.copyfile(src, os.path.join(pictures, name))
                    line += f" [{'run' if not suffix else 'pipeline'}](strategies/{name})"
        out.append(line)
    if len(failures) > MAX_PICTURES:
        out.append(f"\n(pictures of the first {MAX_PICTURES}; "
                   "the others are in results/strategies/)")
    with open(os.path.join(doc, "strategies.md"), "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
