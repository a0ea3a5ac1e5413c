#!/usr/bin/python3
"""Oscillating drop: the measured semi-axes a(t), b(t) against the exact ODE, and their errors.

usage: plot_axes.py OUT.png RUN_DIR[:label] [RUN_DIR[:label] ...]
Each RUN_DIR is the output of `fipsph run` (or one treatment of `fipsph ablate`) on a
drop_ellipse scene: diagnostics.csv has drop_a, drop_b, drop_a_exact, drop_b_exact (docs/cases.md
3.2: a and b from the drop phase's second moments, normalised by their initial values). The
lower panel is (a - a_exact) / R and (b - b_exact) / R with R = drop_a at t = 0.
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import read_diagnostics  # noqa: E402


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = sys.argv[1]
    fig, (ax, axe) = plt.subplots(2, 1, figsize=(8, 7), sharex=True, gridspec_kw={"height_ratios": [2, 1.4]})
    exact_drawn = False
    for arg in sys.argv[2:]:
        run, _, label = arg.partition(":")
        d = read_diagnostics(run)
        t = np.asarray(d["time"])
        a, b = np.asarray(d["drop_a"]), np.asarray(d["drop_b"])
        ae, be = np.asarray(d["drop_a_exact"]), np.asarray(d["drop_b_exact"])
        R = ae[0] if len(ae) else 1.0
        if not exact_drawn:
            ax.plot(t, ae, "k-", lw=2.5, alpha=0.35, label="exact a, b")
            ax.plot(t, be, "k-", lw=2.5, alpha=0.35)
            exact_drawn = True
        name = label or os.path.basename(run.rstrip("/"))
        line, = ax.plot(t, a, lw=1, label=name)
        ax.plot(t, b, lw=1, ls="--", color=line.get_color())
        axe.plot(t, (a - ae) / R, lw=1, color=line.get_color())
        axe.plot(t, (b - be) / R, lw=1, ls="--", color=line.get_color())
    ax.set_ylabel("semi-axis [m] (a solid, b dashed)")
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi + 0.3 * (hi - lo))  # room for the key above the curves
    ax.legend(fontsize=8, loc="upper center", ncol=3)
    axe.axhline(0.0, color="k", lw=0.5)
    axe.set_ylabel("error / R")
    axe.set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("figure:", out)


if __name__ == "__main__":
    main()
