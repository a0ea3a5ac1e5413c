#!/usr/bin/python3
"""Figure of an ablation (`fipsph ablate ... --out DIR`): per treatment, over time, the energy
drift, the volume error, the particles mixed into another phase and the PPE iterations.

usage: plot_ablation.py DIR [OUT.png]      (default OUT: DIR/ablation.png)
"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

try:  # the installed reader (cmake --install, or pip install experiments/python)
    import fipsph_output  # noqa: F401
except ImportError:  # a source checkout: experiments/python
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import read_diagnostics  # noqa: E402


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(root, "ablation.png")
    with open(os.path.join(root, "ablation.csv")) as f:
        rows = list(csv.DictReader(f))
    panels = [("energy_drift", "energy drift (E - E0)/|E0|"), ("volume_error_max", "max |n/n0 - 1|"),
              ("mixed_particles", "particles mixed into another phase"), ("ppe_iterations", "PPE iterations")]
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for row in rows:
        if row["ran"] != "1":
            continue
        d = read_diagnostics(os.path.join(root, row["model"].replace(":", "_").replace("+", "_").replace("=", "_")))
        label = row["model"] + ("" if row["completed"] == "1" else f" (broke at {float(row['simulated_time']):.3g} s)")
        for ax, (col, title) in zip(axes.flat, panels):
            if col in d:
                ax.plot(d["time"], d[col], label=label)
            ax.set_title(title)
    for ax in axes[1]:
        ax.set_xlabel("t [s]")
    # a blow-up would flatten every other curve: clip the energy panel (the label says when a
    # run broke), and show the PPE iterations on a log scale (a failed solve is 1e3 times a good one)
    lo, hi = axes[0][0].get_ylim()
    axes[0][0].set_ylim(max(lo, -1.0), min(hi, 1.0))
    axes[1][1].set_yscale("log")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2, fontsize=8)
    fig.suptitle(f"Ablation: {os.path.basename(os.path.normpath(root))}")
    fig.tight_layout(rect=(0, 0.04 + 0.025 * ((len(labels) + 1) // 2), 1, 1))
    fig.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    main()
