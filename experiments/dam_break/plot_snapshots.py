#!/usr/bin/python3
"""Snapshots of a run: fluid particles coloured by a field, walls in grey.

usage: plot_snapshots.py OUT.png RUN_DIR FIELD t1 [t2 ...]
FIELD is a point array of the frames (pressure, n_over_n0, free_surface, ...); each t is a
simulated time [s] (the nearest frame is shown).
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import frame_at  # noqa: E402


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    out, run, field = sys.argv[1:4]
    times = [float(t) for t in sys.argv[4:]]
    fig, axes = plt.subplots(1, len(times), figsize=(4.2 * len(times), 3.6), squeeze=False)
    for ax, t in zip(axes[0], times):
        tf, f = frame_at(run, t)
        pts, kind = f["points"], f["kind"]
        fluid = kind == 0
        ax.scatter(pts[~fluid, 0], pts[~fluid, 1], s=1, c="0.6")
        sc = ax.scatter(pts[fluid, 0], pts[fluid, 1], s=2, c=f[field][fluid], cmap="viridis")
        ax.set_aspect("equal")
        ax.set_title(f"t = {tf:.3f} s")
        fig.colorbar(sc, ax=ax, shrink=0.7, label=field)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
