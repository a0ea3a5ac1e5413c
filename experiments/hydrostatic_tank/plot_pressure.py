#!/usr/bin/python3
"""Hydrostatic tank: pressure against depth at the last frame, with p = rho g (y_s - y),
and the speed ratio max|u| / sqrt(g H) over time.

usage: plot_pressure.py OUT.png RUN_DIR[:label] [RUN_DIR[:label] ...]
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import read_diagnostics, read_series, read_vtu  # noqa: E402


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    rho, g = 1000.0, 9.81
    for n, arg in enumerate(sys.argv[2:]):
        run, _, label = arg.partition(":")
        label = label or os.path.basename(run.rstrip("/"))
        t, path = read_series(run)[-1]
        f = read_vtu(path)
        fluid = f["kind"] == 0
        y, p = f["points"][fluid, 1], f["pressure"][fluid]
        ys = read_vtu(read_series(run)[0][1])["points"][fluid, 1].max()
        if n == 0:
            yy = np.linspace(y.min(), ys, 50)
            ax.plot(rho * g * (ys - yy), yy, "k-", lw=3, alpha=0.3, label="rho g (y_s - y)")
        ax.plot(p, y, ".", ms=3, label=f"{label}, t = {t:.2f} s")
        d = read_diagnostics(run)
        ax2.semilogy(d["time"], np.maximum(d["speed_ratio"], 1e-17), label=label)
    ax.set_xlabel("p [Pa]")
    ax.set_ylabel("y [m]")
    ax.legend()
    ax2.axhline(1e-3, color="0.5", ls="--", label="bound 1e-3")
    ax2.set_xlabel("t [s]")
    ax2.set_ylabel("max|u| / sqrt(g H)")
    ax2.legend()
    fig.suptitle("Hydrostatic tank, single phase, d = H/40")
    fig.tight_layout()
    fig.savefig(sys.argv[1], dpi=120)
    print("wrote", sys.argv[1])


if __name__ == "__main__":
    main()
