#!/usr/bin/python3
"""Dam-break front Z = x_front / a against T = t sqrt(2 g / a), with Martin & Moyce (1952) and
two published inviscid computations of the same column (dashed).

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

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import read_diagnostics  # noqa: E402

# Martin & Moyce (1952), a = 2.25 in, n^2 = 2 (docs/cases.md 3.5)
MM_T = [0.410, 0.855, 1.189, 1.424, 1.633, 1.827, 1.980, 2.194, 2.310, 2.499, 2.631, 2.825, 2.961, 3.093]
MM_Z = [1.109, 1.222, 1.438, 1.670, 1.894, 2.110, 2.334, 2.569, 2.777, 3.002, 3.229, 3.442, 3.679, 3.893]
# Computed fronts of the same column (docs/results-single-phase.md, "Against computations"):
# the MPS run of Koshizuka & Oka (Nucl. Sci. Eng. 123, 1996), as digitised in PySPH's
# pysph/examples/db_exp_data.py; the SPH run of Violeau (Fluid Mechanics and the SPH Method,
# OUP 2012, p. 484), as digitised in SmoothedParticles.jl's examples/reference/dambreak_X_Violeau.csv.
KO_MPS_T = [0.227, 0.416, 0.591, 0.778, 0.958, 1.095, 1.226, 1.381, 1.536, 1.684, 1.858, 2.043, 2.278, 2.451,
            2.604, 2.752, 2.943]
KO_MPS_Z = [1.019, 1.091, 1.205, 1.351, 1.512, 1.637, 1.771, 1.931, 2.100, 2.268, 2.480, 2.707, 3.004, 3.251,
            3.481, 3.700, 3.997]
VIOLEAU_T = [0.116, 0.369, 0.611, 0.843, 1.056, 1.369, 1.601, 1.813, 1.995, 2.187, 2.369, 2.530, 2.682, 2.833,
             2.934, 3.005]
VIOLEAU_Z = [1.007, 1.080, 1.218, 1.385, 1.573, 1.885, 2.139, 2.386, 2.611, 2.850, 3.097, 3.322, 3.525, 3.750,
             3.902, 3.989]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = sys.argv[1]
    fig, (ax, axe) = plt.subplots(2, 1, figsize=(7, 7), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1.3]})
    ax.plot(MM_T, MM_Z, "ko", label="Martin & Moyce (1952)")
    ax.fill_between(MM_T, np.array(MM_Z) - 0.15, np.array(MM_Z) + 0.15, color="0.85",
                    label="experiment +- 0.15")
    ax.plot(KO_MPS_T, KO_MPS_Z, "k--", lw=0.9, label="MPS, Koshizuka & Oka (1996)")
    ax.plot(VIOLEAU_T, VIOLEAU_Z, "k:", lw=1.2, label="SPH, Violeau (2012)")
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
