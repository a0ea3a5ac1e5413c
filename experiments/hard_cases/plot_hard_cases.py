#!/usr/bin/python3
"""Figures of the hard cases (the FIP paper's Figs. 2-4) from the project's own runs.

usage: plot_hard_cases.py FIGURE_DIR RUN_ROOT

RUN_ROOT holds the runs written by experiments/hard_cases/run.sh:
  drop_plain_multiphase, drop_fip            oscillating drop 1:1000
  bubbles_plain_multiphase, bubbles_fip      merging rising bubbles 1000:100
  gl_single_phase, gl_fip, gl_plain_multiphase, gl_plain_ia   gas-liquid dam break 1:1000
A missing run is skipped with a note. A run that broke is drawn up to its break, and the
panels after it say when it broke: the figure never hides a failure.
Writes hard_drop_snapshots.png, hard_drop_energy.png, hard_bubbles.png, hard_gl_dam_break.png
and hard_gl_front.png into FIGURE_DIR.
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import read_diagnostics, read_manifest, read_series, read_vtu, save_figure  # noqa: E402

LABEL = {"plain_multiphase": "plain multiphase", "fip": "FIP", "single_phase": "single phase",
         "plain_ia": "plain, interface-aware"}


def manifest_status(run):
    status, reason, _ = read_manifest(run)
    return status, reason


def end_time(run):
    return read_diagnostics(run)["time"][-1]


def frame_near(run, t):
    """The frame nearest to t, or None when the run ended (broke) before t - 0.05 s."""
    series = read_series(run)
    if series[-1][0] < t - 0.05:
        return None
    tf, path = min(series, key=lambda e: abs(e[0] - t))
    return tf, read_vtu(path)


def broke_panel(ax, run, t):
    status, _ = manifest_status(run)
    ax.text(0.5, 0.5, f"no state at t = {t:g} s:\nrun {status} at t = {end_time(run):.2f} s",
            ha="center", va="center", transform=ax.transAxes, fontsize=10, color="firebrick")
    ax.set_xticks([]), ax.set_yticks([])


def plot_series(ax, runs, value):
    """value(diagnostics) against time for each (treatment, run); an x where a run broke."""
    for m, run in runs:
        d = read_diagnostics(run)
        status, _ = manifest_status(run)
        y = value(d)
        line, = ax.plot(d["time"], y, label=f"{LABEL[m]} ({status} at t = {d['time'][-1]:.2f} s)")
        if status == "broke":
            ax.plot(d["time"][-1], y[-1], "x", color=line.get_color(), ms=9)


def scatter(ax, f, field, mask, vmin=None, vmax=None, cmap="viridis", s=1.0):
    pts = f["points"]
    walls = f["kind"] != 0
    ax.scatter(pts[walls, 0], pts[walls, 1], s=0.3, c="0.75", linewidths=0)
    sc = ax.scatter(pts[mask, 0], pts[mask, 1], s=s, c=f[field][mask], cmap=cmap, vmin=vmin, vmax=vmax,
                    linewidths=0)
    ax.set_aspect("equal")
    return sc


# ---- oscillating drop ---------------------------------------------------------------------------
def drop_figures(figdir, root):
    runs = [(m, os.path.join(root, "drop_" + m)) for m in ("plain_multiphase", "fip")]
    runs = [(m, r) for m, r in runs if os.path.isdir(r)]
    if not runs:
        print("no drop runs: skipped")
        return
    # two early times (FIP's drop at d = 0.02 m breaks at 1.93 s), half way and the end of the
    # longest run
    tend = max(end_time(r) for _, r in runs)
    times = [1.0, 1.9, round(tend / 2, 1), np.floor(tend * 10) / 10]
    fig, axes = plt.subplots(2 * len(runs), len(times), figsize=(3.0 * len(times), 2.9 * 2 * len(runs)),
                             squeeze=False)
    for k, (m, run) in enumerate(runs):
        for c, t in enumerate(times):
            got = frame_near(run, t)
            for row, field, cmap, lim in ((2 * k, "density", "coolwarm", (0.0, 1000.0)),
                                          (2 * k + 1, "pressure", "viridis", (None, None))):
                ax = axes[row][c]
                if got is None:
                    broke_panel(ax, run, t)
                    continue
                tf, f = got
                fluid = f["kind"] == 0
                sc = scatter(ax, f, field, fluid, *lim, cmap=cmap, s=1.5)
                ax.set_xlim(-1.6, 1.6), ax.set_ylim(-1.6, 1.6)
                ax.set_title(f"{LABEL[m]}, {field}, t = {tf:.2f} s", fontsize=8)
                fig.colorbar(sc, ax=ax, shrink=0.7)
    save_figure(fig, os.path.join(figdir, "hard_drop_snapshots.png"), dpi=110)

    fig, ax = plt.subplots(figsize=(7, 4))
    plot_series(ax, runs, lambda d: d["total_energy"] / d["total_energy"][0])
    ax.axhline(1.0, color="0.5", lw=0.8, ls=":")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("E / E0 (kinetic + central-force potential)")
    ax.set_ylim(0.9, 1.5)
    ax.legend()
    ax.set_title("oscillating drop 1:1000: total energy (x = the guard stopped the run)")
    save_figure(fig, os.path.join(figdir, "hard_drop_energy.png"), dpi=120)


# ---- rising bubbles -----------------------------------------------------------------------------
def bubble_figure(figdir, root):
    runs = [(m, os.path.join(root, "bubbles_" + m)) for m in ("plain_multiphase", "fip")]
    runs = [(m, r) for m, r in runs if os.path.isdir(r)]
    if not runs:
        print("no bubble runs: skipped")
        return
    tend = max(end_time(r) for _, r in runs)
    times = list(np.linspace(0.0, tend, 5))
    fig, axes = plt.subplots(len(runs), len(times), figsize=(2.3 * len(times), 4.2 * len(runs)), squeeze=False)
    for k, (m, run) in enumerate(runs):
        d = read_diagnostics(run)
        for c, t in enumerate(times):
            ax = axes[k][c]
            got = frame_near(run, t)
            if got is None:
                broke_panel(ax, run, t)
                continue
            tf, f = got
            fluid = f["kind"] == 0
            pts, light = f["points"], fluid & (f["phase"] == 1)
            heavy = fluid & (f["phase"] == 0)
            ax.scatter(pts[f["kind"] != 0, 0], pts[f["kind"] != 0, 1], s=0.3, c="0.75", linewidths=0)
            ax.scatter(pts[heavy, 0], pts[heavy, 1], s=0.5, c="#9ecae1", linewidths=0)
            ax.scatter(pts[light, 0], pts[light, 1], s=1.5, c="firebrick", linewidths=0)
            ax.set_aspect("equal")
            upto = d["time"] <= tf + 1e-12
            for b, col in (("bubble1", "k"), ("bubble2", "lime")):
                if b + "_x" in d:
                    ax.plot(d[b + "_x"][upto], d[b + "_y"][upto], "-", color=col, lw=1.2)
            ax.set_title(f"{LABEL[m]}\nt = {tf:.2f} s", fontsize=8)
            ax.set_xticks([])
    fig.suptitle("merging bubbles 1000:100: liquid (blue), bubbles (red), centroid paths (black: lower bubble, green: upper)",
                 fontsize=9)
    save_figure(fig, os.path.join(figdir, "hard_bubbles.png"), dpi=120)


# ---- gas-liquid dam break -----------------------------------------------------------------------
def dam_break_figures(figdir, root):
    models = ("single_phase", "fip", "plain_multiphase", "plain_ia")
    runs = [(m, os.path.join(root, "gl_" + m)) for m in models]
    runs = [(m, r) for m, r in runs if os.path.isdir(r)]
    if not runs:
        print("no gas-liquid dam break runs: skipped")
        return
    # the FIP paper's comparison: FIP against the conventional scheme (single phase if either is missing)
    shown = [(m, r) for m, r in runs if m in ("fip", "plain_multiphase")]
    if len(shown) < 2:
        shown = [(m, r) for m, r in runs if m in ("single_phase", "fip")]
    times = [7.4, 9.4]
    fig, axes = plt.subplots(len(shown), len(times) + 1, figsize=(5.0 * (len(times) + 1), 2.6 * len(shown)),
                             squeeze=False)
    for k, (m, run) in enumerate(shown):
        series = read_series(run)
        for c, t in enumerate(times + [None]):
            ax = axes[k][c]
            if t is None:   # the last state the run reached (its failing state when it broke)
                tf, path = series[-1]
                f = read_vtu(path)
            else:
                got = frame_near(run, t)
                if got is None:
                    broke_panel(ax, run, t)
                    continue
                tf, f = got
            water = (f["kind"] == 0) & (f["phase"] == 0)
            size = float(np.clip(4000.0 / max(1, water.sum()), 0.8, 20.0))   # ~ one particle's area
            sc = scatter(ax, f, "pressure", water, 0.0, 1000.0 * 9.81 * 10.0, s=size)
            ax.set_ylim(-2.0, 22.0)
            ax.set_title(f"{LABEL[m]}, water, t = {tf:.2f} s" + (" (last frame)" if t is None else ""), fontsize=9)
            fig.colorbar(sc, ax=ax, shrink=0.8, label="p [Pa]")
    save_figure(fig, os.path.join(figdir, "hard_gl_dam_break.png"), dpi=110)

    fig, ax = plt.subplots(figsize=(7, 4))
    plot_series(ax, runs, lambda d: d["front_x"])
    ax.set_xlabel("t [s]")
    ax.set_ylabel("water front x [m]")
    ax.legend(fontsize=8)
    ax.set_title("gas-liquid dam break 1:1000, H = 10 m: front (x = the guard stopped the run)", fontsize=9)
    save_figure(fig, os.path.join(figdir, "hard_gl_front.png"), dpi=120)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    figdir, root = sys.argv[1:]
    os.makedirs(figdir, exist_ok=True)
    drop_figures(figdir, root)
    bubble_figure(figdir, root)
    dam_break_figures(figdir, root)


if __name__ == "__main__":
    main()
