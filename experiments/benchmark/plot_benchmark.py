#!/usr/bin/python3
"""Figures of the benchmark (experiments/benchmark/run.sh) from its CSV files.

usage: plot_benchmark.py BENCH_DIR FIGURE_DIR
Writes bench_scaling.png (cost per particle-step by stage against N, and the whole step of each
case with its fitted exponent), bench_solvers.png (iterations and time per unknown of every
solver/preconditioner pair on PPEs of real steps) and bench_reuse.png (preconditioner reuse).
"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import save_figure  # noqa: E402

STAGES = ["neighbour search", "effects", "geometry", "model prepare", "ppe assembly", "solver setup",
          "ppe solve", "corrector", "stabilisation", "diagnostics", "output"]


def rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def exponent(n, sec):
    return np.polyfit(np.log(n), np.log(sec), 1)[0]


def scaling(bench, figs):
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
    r = rows(os.path.join(bench, "stages_dam_break.csv"))
    if r:
        n = np.array([float(x["fluid_particles"]) for x in r])
        bottom = np.zeros(len(r))
        for s in STAGES:
            v = np.array([float(x["us_" + s]) for x in r])
            ax1.bar(np.arange(len(r)), v, bottom=bottom, label=s)
            bottom += v
        ax1.set_xticks(np.arange(len(r)), [f"{int(k):,}" for k in n])
        ax1.set_xlabel("fluid particles N")
        ax1.set_ylabel("us per particle-step")
        ax1.set_title("single-phase dam break: cost per stage (one frame per step)")
        ax1.set_ylim(0, bottom.max() * 1.55)   # room for the legend above the bars
        ax1.legend(fontsize=7, ncol=3, loc="upper center")
    for name, label in (("dam_break", "single-phase dam break"), ("drop_plain", "drop 1:1000, plain multiphase"),
                        ("drop_fip", "drop 1:1000, FIP")):
        r = rows(os.path.join(bench, f"stages_{name}.csv"))
        if not r:
            continue
        n = np.array([float(x["fluid_particles"]) for x in r])
        us = np.array([float(x["us_total"]) for x in r])
        sec = np.array([float(x["seconds_per_step"]) for x in r])
        b = exponent(n, sec) if len(r) > 1 else float("nan")
        ax2.plot(n, us, "o-", label=f"{label} (cost ~ N^{b:.2f})")
    ax2.axhline(2.0, color="0.4", ls=":", lw=1)
    ax2.text(1.1e4, 2.05, "target, 2 us", fontsize=8, color="0.3")
    ax2.set_xscale("log")
    ax2.set_xlabel("fluid particles N")
    ax2.set_ylabel("us per particle-step (whole step)")
    ax2.set_ylim(bottom=0)
    ax2.legend(fontsize=8)
    ax2.set_title("whole step against N")
    save_figure(fig, os.path.join(figs, "bench_scaling.png"), dpi=120)


def solvers(bench, figs):
    data = rows(os.path.join(bench, "solvers_dam_break.csv")) + rows(os.path.join(bench, "solvers_dam_break_160k.csv"))
    if not data:
        return
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
    pairs = sorted({(x["method"], x["preconditioner"]) for x in data})
    for m, p in pairs:
        sel = [x for x in data if x["method"] == m and x["preconditioner"] == p and x["start"] == "previous"
               and x["converged"] == "1"]
        if not sel:
            continue
        n = [float(x["unknowns"]) for x in sel]
        it = [float(x["iterations"]) for x in sel]
        us = [1e6 * (float(x["setup_seconds"]) + float(x["solve_seconds"])) / float(x["unknowns"]) for x in sel]
        # colour: preconditioner; line and marker: Krylov method
        colour = {"jacobi": "tab:gray", "sgs": "tab:blue", "riluk": "tab:green", "muelu": "tab:red"}.get(p, "k")
        style = {"CG": ("o", "-"), "GMRES": ("s", ":"), "BICGSTAB": ("^", "--")}.get(m, ("x", "-"))
        for ax, y in ((ax1, it), (ax2, us)):
            ax.plot(n, y, marker=style[0], ls=style[1], color=colour, label=f"{m} + {p}")
    for ax, yl in ((ax1, "iterations to 1e-8"), (ax2, "setup + solve, us per unknown")):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("unknowns")
        ax.set_ylabel(yl)
    ax1.legend(fontsize=7, ncol=2)
    ax1.set_title("dam-break PPE of a real step, warm start")
    ax2.set_title("cost per unknown (one rank)")
    save_figure(fig, os.path.join(figs, "bench_solvers.png"), dpi=120)


def reuse(bench, figs):
    ks, setup, solve, total, it = [], [], [], [], []
    for k in (1, 2, 5, 10, 20):
        r = rows(os.path.join(bench, f"stages_dam_break_reuse{k}.csv"))
        if not r:
            continue
        ks.append(k)
        setup.append(float(r[0]["us_solver setup"]))
        solve.append(float(r[0]["us_ppe solve"]))
        total.append(float(r[0]["us_total"]))
        it.append(float(r[0]["ppe_iterations"]))
    if not ks:
        return
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    ax.plot(ks, setup, "o-", label="solver setup")
    ax.plot(ks, solve, "s-", label="PPE solve")
    ax.plot(ks, total, "^-", label="whole step")
    for k, t, i in zip(ks, total, it):
        ax.annotate(f"{i:.1f} it.", (k, t), textcoords="offset points", xytext=(0, 6), fontsize=7, ha="center")
    ax.set_xscale("log")
    ax.set_xticks(ks, [str(k) for k in ks])
    ax.set_xlabel("rebuild the MueLu hierarchy every k solves")
    ax.set_ylabel("us per particle-step")
    ax.set_ylim(bottom=0)
    ax.legend()
    ax.set_title(f"preconditioner reuse, single-phase dam break, N = {int(float(r[0]['fluid_particles'])):,}", fontsize=9)
    save_figure(fig, os.path.join(figs, "bench_reuse.png"), dpi=120)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    bench, figs = sys.argv[1:]
    os.makedirs(figs, exist_ok=True)
    scaling(bench, figs)
    solvers(bench, figs)
    reuse(bench, figs)


if __name__ == "__main__":
    main()
