#!/usr/bin/python3
"""Standing interfacial wave: the mode's amplitude a(t) against linear theory, and the energy.

usage: plot_wave.py OUT.png RUN_DIR[:label] [RUN_DIR[:label] ...]
Each RUN_DIR is the output of `fipsph run` (or one treatment of `fipsph ablate`) on an
interfacial_wave scene (docs/cases.md 3.6): diagnostics.csv has wave_amplitude (the measured
mode amplitude a) and wave_amplitude_exact (a0 cos(omega t)). Upper panel: a / a0 against
t / T (T the linear period, from the manifest); lower panel: (E - E0) over the available
potential energy (statistics.energy_available: E0 less the least energy the particles could
have), which an energy-conserving scheme keeps at or below 0.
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


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = sys.argv[1]
    fig, (ax, axe) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True, gridspec_kw={"height_ratios": [2, 1.3]})
    exact_drawn = False
    for arg in sys.argv[2:]:
        run, _, label = arg.partition(":")
        d = read_diagnostics(run)
        status, reason, summary = read_manifest(run)
        T = summary.get("error.wave_period_exact", float("nan"))
        available = summary.get("statistics.energy_available", float("nan"))
        t = np.asarray(d["time"]) / T
        a, ae = np.asarray(d["wave_amplitude"]), np.asarray(d["wave_amplitude_exact"])
        a0 = ae[0] if len(ae) else 1.0
        if not exact_drawn:
            ax.plot(t, ae / a0, "k-", lw=2.5, alpha=0.35, label="linear theory")
            exact_drawn = True
        name = label or os.path.basename(run.rstrip("/"))
        err = summary.get("error.wave_period_error", float("nan"))
        name += f" (period {100 * err:.2f} %)" if np.isfinite(err) else f" ({status})"
        line, = ax.plot(t, a / a0, lw=1, label=name)
        E = np.asarray(d["total_energy"])
        axe.plot(t, (E - E[0]) / available, lw=1, color=line.get_color())
    ax.set_ylabel("a / a0")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.legend(fontsize=8, loc="lower left")
    axe.axhline(0.0, color="k", lw=0.5)
    axe.set_ylabel("(E - E0) / available")
    axe.set_xlabel("t / T (T: linear period)")
    save_figure(fig, out, dpi=110)


if __name__ == "__main__":
    main()
