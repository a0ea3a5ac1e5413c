"""The energy ledger of runs side by side: E - E0 and each stage's running sum against time.

  /usr/bin/python3 experiments/ablation/plot_ledger.py OUT.png RUN[:label] [RUN[:label] ...]

One panel per run: the total change E - E0 (black) and the running sums of the stages of
docs/method.md section 16 (body force, viscosity, pressure and its part outside the source's
control, stabilisation, shifting), in J/m; the title gives the largest rise over E0 and, when
the manifest has it, that rise over the available energy.
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import read_diagnostics, read_manifest, save_figure  # noqa: E402

STAGES = [("energy_body_force", "body force"), ("energy_viscosity", "viscosity"),
          ("energy_pressure", "pressure"), ("energy_pressure_rest", "pressure, outside the source"),
          ("energy_stabilisation", "stabilisation"), ("energy_shifting", "shifting")]


def available(run):
    _, _, summary = read_manifest(run)
    return summary.get("statistics.energy_available")


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out, runs = argv[1], argv[2:]
    fig, axes = plt.subplots(1, len(runs), figsize=(4.6 * len(runs), 3.8), squeeze=False, sharey=True)
    for ax, spec in zip(axes[0], runs):
        run, _, label = spec.partition(":")
        d = read_diagnostics(run)
        t = d["time"]
        change = np.cumsum(d["energy_change"])
        ax.plot(t, change, "k", lw=2, label="E - E0")
        for column, name in STAGES:
            if column in d and np.any(d[column] != 0.0):
                ax.plot(t, np.cumsum(d[column]), lw=1.2, label=name)
        rise = max(0.0, float(change.max()))
        avail = available(run)
        title = f"{label or os.path.basename(run)}\nmax rise {rise:.3g} J/m"
        if avail:
            title += f" ({100 * rise / avail:.2g} % of {avail:.3g} available)"
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("t [s]")
        ax.axhline(0.0, color="0.6", lw=0.6)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("running sum [J/m]")
    axes[0][-1].legend(fontsize=7, loc="best")
    fig.tight_layout()
    save_figure(fig, out)


if __name__ == "__main__":
    main(sys.argv)
