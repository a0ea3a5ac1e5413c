#!/usr/bin/python3
"""How far apart runs drift whose PPE solves differ only within the tolerance.

usage: divergence.py RUN_ROOT OUT.png [CASE]

Reads the accuracy-cost runs of CASE (default ko: the Koshizuka & Oka dam break) in RUN_ROOT:
the default run and its ensemble (experiments/accuracy_cost/run.py, ENSEMBLE: the PPE tolerance a decade
either side, and the direct solver where the case has it as a variant). Plots, against time,
each run's leading front Z and continuous front less the default's, and its kinetic energy
relative to the default's, interpolated onto the default's sample times; prints the largest
differences and the time they first exceed 1e-3 (front) and 1e-3 (energy, relative).
"""
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import read_diagnostics  # noqa: E402


# per case: (column, relative?, axis label)
KEYS = {
    "ko": [("front_Z", False, "|Z - Z_default| (leading particle)"),
           ("front_Z_continuous", False, "|Z - Z_default| (continuous front)"),
           ("kinetic_energy", True, "|E_k - E_k,default| / E_k,default")],
    "drop": [("drop_a", False, "|a - a_default| [m]"), ("drop_b", False, "|b - b_default| [m]"),
             ("kinetic_energy", True, "|E_k - E_k,default| / E_k,default")],
}
KEYS["mm"] = KEYS["ko"]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    root, out = sys.argv[1], sys.argv[2]
    case = sys.argv[3] if len(sys.argv) > 3 else "ko"
    default = [p for p in glob.glob(os.path.join(root, f"{case}_*default*")) if os.path.isdir(p)]
    if not default:
        sys.exit(f"no {case} default run in {root}")
    others = sorted(p for p in glob.glob(os.path.join(root, f"{case}_ensemble_*")) if os.path.isdir(p) and ".partial-" not in p)
    others += sorted(p for p in glob.glob(os.path.join(root, f"{case}_direct*")) if os.path.isdir(p) and ".partial-" not in p)
    base = read_diagnostics(default[0])
    t0 = np.asarray(base["time"])
    keys = KEYS.get(case, KEYS["ko"])
    fig, axes = plt.subplots(len(keys), 1, figsize=(8, 3 * len(keys)), sharex=True)
    for run in others:
        d = read_diagnostics(run)
        t = np.asarray(d["time"])
        name = os.path.basename(run)[len(case) + 1:]
        sel = t0 <= t[-1]
        rows = []
        for ax, (key, rel, _) in zip(axes, keys):
            if key not in d or key not in base:
                continue
            mine = np.interp(t0[sel], t, np.asarray(d[key]))
            ref = np.asarray(base[key])[sel]
            diff = (mine - ref) / np.maximum(np.abs(ref), 1e-30) if rel else mine - ref
            ax.plot(t0[sel], np.abs(diff) + 1e-16, lw=1, label=name)
            over = np.nonzero(np.abs(diff) > 1e-3)[0]
            rows.append(f"{key}: max |diff| {np.max(np.abs(diff)):.3g}, > 1e-3 from t = "
                        + (f"{t0[sel][over[0]]:.3f} s" if len(over) else "never"))
        print(f"{name} ({len(t)} steps against {len(t0)}): " + "; ".join(rows))
    for ax, (_, _, label) in zip(axes, keys):
        ax.set_yscale("log")
        ax.set_ylabel(label, fontsize=8)
        ax.legend(fontsize=7)
    axes[-1].set_xlabel("t [s]")
    axes[0].set_title(f"{case}: runs that differ only in the PPE solve, against the default", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("figure:", out)


if __name__ == "__main__":
    main()
