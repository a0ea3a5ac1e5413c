#!/usr/bin/python3
"""Figure of an ablation (`fipsph ablate ... --out DIR`), one line per treatment over time:
the energy drift, the case's error against its reference (every diagnostics column X with an
exact column X_exact: |X - X_exact| / max |X_exact|; the mixed particles when the reference has
none), the volume error and the PPE iterations; below them each treatment's particles at the
end of its run (fluid only, coloured by phase).

usage: plot_ablation.py DIR [OUT.png]      (default OUT: DIR/ablation.png)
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
from fipsph_output import frame_at, read_diagnostics  # noqa: E402


def folder(root, model):
    return os.path.join(root, model.replace(":", "_").replace("+", "_").replace("=", "_"))


def error_panel(d):
    """(title, values) of the case's error against time, or None."""
    pairs = [c for c in d if c + "_exact" in d]
    if not pairs:
        return None
    c = pairs[0]
    exact = d[c + "_exact"]
    scale = np.max(np.abs(exact)) if len(exact) else 1.0
    return f"error of {c}: |{c} - exact| / max |exact|", np.abs(d[c] - exact) / (scale if scale > 0 else 1.0)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(root, "ablation.png")
    with open(os.path.join(root, "ablation.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["ran"] == "1"]
    if not rows:
        sys.exit(f"{root}/ablation.csv: no treatment ran")
    ncol = max(4, len(rows))
    fig = plt.figure(figsize=(3.2 * ncol, 6.6))
    grid = fig.add_gridspec(2, ncol, height_ratios=[1.0, 1.25])
    lines = [fig.add_subplot(grid[0, k]) for k in range(4)]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    snapshots = []
    for n, row in enumerate(rows):
        run = folder(root, row["model"])
        d = read_diagnostics(run)
        colour = colours[n % len(colours)]
        label = row["model"] + ("" if row["completed"] == "1" else f" (broke at {float(row['simulated_time']):.3g} s)")
        err = error_panel(d)
        panels = [("energy drift (E - E0)/|E0|", d.get("energy_drift")),
                  err if err else ("particles mixed into another phase", d.get("mixed_particles")),
                  ("max |n/n0 - 1| (volume error)", d.get("volume_error_max")),
                  ("PPE iterations per step", d.get("ppe_iterations"))]
        for ax, (title, values) in zip(lines, panels):
            if values is not None:
                ax.plot(d["time"], values, color=colour, label=label, lw=1.0)
            ax.set_title(title, fontsize=9)
            ax.set_xlabel("t [s]")
        t, frame = frame_at(run, float(d["time"][-1]) if len(d["time"]) else 0.0)
        snapshots.append((row["model"], t, frame, colour))
    # a blow-up would flatten every other curve: clip the energy panel (the label says when a
    # run broke); the PPE iterations on a log scale (a failed solve is 1e3 times a good one)
    lo, hi = lines[0].get_ylim()
    lines[0].set_ylim(max(lo, -1.0), min(hi, 1.0))
    lines[3].set_yscale("log")
    lines[0].legend(fontsize=7)
    boxes = [f["points"][f["kind"] == 0] for _, _, f, _ in snapshots]
    allp = np.vstack([b for b in boxes if len(b)]) if any(len(b) for b in boxes) else np.zeros((1, 3))
    lo_xy, hi_xy = allp[:, :2].min(axis=0), allp[:, :2].max(axis=0)
    pad = 0.05 * max(hi_xy - lo_xy)
    for k, ((model, t, frame, colour), pts) in enumerate(zip(snapshots, boxes)):
        ax = fig.add_subplot(grid[1, k])
        phase = frame["phase"][frame["kind"] == 0]
        ax.scatter(pts[:, 0], pts[:, 1], c=phase, cmap="coolwarm", s=2, linewidths=0, vmin=0, vmax=max(1, phase.max()))
        ax.set_xlim(lo_xy[0] - pad, hi_xy[0] + pad)
        ax.set_ylim(lo_xy[1] - pad, hi_xy[1] + pad)
        ax.set_aspect("equal")
        ax.set_title(f"{model}, t = {t:.3g} s", fontsize=9, color=colour)
        ax.tick_params(labelsize=7)
    fig.suptitle(f"Ablation: {os.path.basename(os.path.normpath(root))} (identical initial particles)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print("wrote", out)


if __name__ == "__main__":
    main()
