#!/usr/bin/python3
"""Dam-break front Z = x_front / a against T = t sqrt(2 g / a), with Martin & Moyce (1952).

usage: plot_front.py OUT.png RUN_DIR[:label] [RUN_DIR[:label] ...]
Each RUN_DIR is the output of `fipsph run` on a martin_moyce scene (diagnostics.csv has the
front_T and front_Z columns).
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "common"))
from fipsph_output import read_diagnostics  # noqa: E402

# Martin & Moyce (1952), a = 2.25 in, n^2 = 2 (docs/cases.md 3.5)
MM_T = [0.410, 0.855, 1.189, 1.424, 1.633, 1.827, 1.980, 2.194, 2.310, 2.499, 2.631, 2.825, 2.961, 3.093]
MM_Z = [1.109, 1.222, 1.438, 1.670, 1.894, 2.110, 2.334, 2.569, 2.777, 3.002, 3.229, 3.442, 3.679, 3.893]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = sys.argv[1]
    fig, (ax, axe) = plt.subplots(2, 1, figsize=(7, 7), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1.3]})
    ax.plot(MM_T, MM_Z, "ko", label="Martin & Moyce (1952)")
    ax.fill_between(MM_T, np.array(MM_Z) - 0.15, np.array(MM_Z) + 0.15, color="0.85",
                    label="experiment +- 0.15")
    for arg in sys.argv[2:]:
        run, _, label = arg.partition(":")
        d = read_diagnostics(run)
        T, Z = d["front_T"], d["front_Z"]
        line, = ax.plot(T, Z, label=label or os.path.basename(run.rstrip("/")))
        reached = [k for k, t in enumerate(MM_T) if t <= T[-1]]
        err = [np.interp(MM_T[k], T, Z) - MM_Z[k] for k in reached]
        axe.plot([MM_T[k] for k in reached], err, "o-", color=line.get_color())
    axe.axhline(0.15, color="0.5", ls="--")
    axe.axhline(-0.15, color="0.5", ls="--")
    axe.axvline(2.5, color="0.7", ls=":")
    axe.set_xlabel("T = t sqrt(2 g / a)")
    axe.set_ylabel("Z_sim - Z_MM")
    ax.set_ylabel("Z = x_front / a")
    ax.set_xlim(0, 3.3)
    ax.set_ylim(1, 4.1)
    ax.legend(loc="upper left")
    ax.set_title("Single-phase dam break, n^2 = 2: surge front")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
