#!/usr/bin/python3
"""Hysing et al.'s test case 1: what each treatment and stabilisation buys in error for its cost.

usage: plot_accuracy_cost.py OUT.png ROOT [STABS]
ROOT holds the runs of run.sh (caseC_MODEL_STAB_D); STABS, a comma-separated list (ds, dspos,
split, jump), keeps only those runs (default: every run). For every finished test case 1 run, the
largest of the three benchmark errors (minimum circularity, maximum rise velocity, centroid at
t = 3 s; each |relative error| against the paper's target) against the run's wall time, one
line per treatment and stabilisation through its resolutions (marked R / d), and the 2 % band
of the benchmark's bound. Also prints the table of docs/results-surface-tension.md
("Accuracy against cost"). Wall times are one run per core on a 2-core machine, two runs at a
time: compare within a factor of about 1.5.
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.ticker

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import read_manifest, save_figure  # noqa: E402

RADIUS = 0.25  # [m]
LABEL = {"plain_multiphase": "plain multiphase", "fip": "FIP", "ds": "DS", "dspos": "DS on positions",
         "split": "split DS",
         "jump": "split DS + Laplace jump"}
ERRORS = ("circularity_min_error", "rise_velocity_max_error", "centroid_y_final_error")


def finished_runs(root):
    """(model, stab, d) -> the manifest summary of each completed test case 1 run under root."""
    runs = {}
    for name in sorted(os.listdir(root)):
        parts = name.split("_")
        if not name.startswith("case1_") or ".partial-" in name:
            continue
        path = os.path.join(root, name)
        if not os.path.isfile(os.path.join(path, "manifest.yaml")):
            continue
        d = float(parts[-1])
        stab = parts[-2]
        model = "_".join(parts[1:-2])
        status, _, summary = read_manifest(path)
        if status != "completed":
            continue
        runs[(model, stab, d)] = summary
    return runs


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    out, root = sys.argv[1], sys.argv[2]
    runs = finished_runs(root)
    if len(sys.argv) == 4:
        keep = sys.argv[3].split(",")
        unknown = [k for k in keep if k not in LABEL]
        if unknown:
            sys.exit(f"STABS: {', '.join(unknown)} not one of ds, dspos, split, jump")
        runs = {k: v for k, v in runs.items() if k[1] in keep}
    if not runs:
        sys.exit(f"no finished test case 1 runs in {root}")
    fig, ax = plt.subplots(figsize=(9.5, 5.0))
    print("| treatment | stabilisation | R / d | wall [s] | steps | circ. / vel. / centroid error | largest |")
    print("|---|---|---|---|---|---|---|")
    for (model, stab) in sorted({(m, s) for (m, s, _) in runs}):
        pts = []
        for d in sorted({d for (m, s, d) in runs if (m, s) == (model, stab)}, reverse=True):
            m = runs[(model, stab, d)]
            errs = [float(m[f"error.{k}"]) for k in ERRORS]
            worst = max(abs(e) for e in errs)
            wall = float(m["wall_seconds"])
            pts.append((wall, worst, RADIUS / d))
            print(f"| {LABEL[model]} | {LABEL[stab]} | {RADIUS / d:.0f} | {wall:.0f} | {int(m['steps'])} | "
                  + " / ".join(f"{100 * e:+.1f} %" for e in errs) + f" | {100 * worst:.1f} % |")
        ax.plot([p[0] for p in pts], [100 * p[1] for p in pts], "o-", label=f"{LABEL[model]}, {LABEL[stab]}")
        for wall, worst, r in pts:
            ax.annotate(f"{r:.0f}", (wall, 100 * worst), textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.axhline(2.0, color="k", lw=0.8, ls="--", label="the benchmark's 2 % bound")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time of the run [s] (one core)")
    ax.set_ylabel("largest of the three target errors [%]")
    ax.set_title("Hysing test case 1: error against cost (points marked R / d)")
    ax.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    save_figure(fig, out)


if __name__ == "__main__":
    main()
