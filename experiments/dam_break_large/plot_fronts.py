#!/usr/bin/python3
"""The dam-break front of fipsph and of SPlisHSPlasH's DFSPH on the same column, with the
experiment and an inviscid computation, in the column's units (Z = x / a, T = t sqrt(2 g / a),
a = 1 m).

usage: plot_fronts.py OUT.png DFSPH_CSV RUN_DIR:label [RUN_DIR:label ...]
DFSPH_CSV: dfsph_fronts.csv (its rows with the volume-map walls, water's viscosity and CFL 1 are
drawn: open markers at DFSPH's default tolerances, filled at 0.01 %). Each RUN_DIR is a
`fipsph run` of scene.yaml at some resolution (diagnostics.csv's front_T and front_Z).
"""
import csv
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "dam_break"))
from fipsph_output import read_diagnostics, save_figure  # noqa: E402
from plot_front import KO_MPS_T, KO_MPS_Z, MM_T, MM_Z  # noqa: E402

G = 9.81  # [m/s^2]
A = 1.0   # column width [m]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out, table = sys.argv[1:3]
    fig, ax = plt.subplots(figsize=(7, 5.5))
    ax.plot(MM_T, MM_Z, "ko", label="Martin & Moyce (1952)")
    ax.plot(KO_MPS_T, KO_MPS_Z, "k--", lw=0.9, label="MPS, Koshizuka & Oka (1996)")
    for arg in sys.argv[3:]:
        run, _, label = arg.partition(":")
        d = read_diagnostics(run)
        ax.plot(d["front_T"], d["front_Z"], lw=1.2, label=label or os.path.basename(run.rstrip("/")))
    times = [0.2, 0.3, 0.4, 0.5, 0.6]
    T = [t * math.sqrt(2.0 * G / A) for t in times]
    rows = [r for r in csv.reader(l for l in open(table) if not l.startswith("#"))]
    header, rows = rows[0], rows[1:]
    col = {name: k for k, name in enumerate(header)}
    markers = {"0.02": "s", "0.01": "^", "0.005": "D"}
    for r in rows:
        if r[col["boundary"]] != "volume_map" or r[col["nu"]] != "1e-6" or r[col["cfl"]] != "1":
            continue
        default = r[col["max_error"]] == "0.05" and r[col["max_error_v"]] == "0.1"
        tight = r[col["max_error"]] == "0.01" and r[col["max_error_v"]] == "0.01"
        if not (default or tight):
            continue
        Z = [float(r[col[f"x_{t}"]]) / A for t in times]
        ax.plot(T, Z, markers.get(r[col["spacing"]], "o"), color="C3", mfc="C3" if tight else "none", ms=6,
                label=f"DFSPH, spacing {r[col['spacing']]} m, tolerances "
                      + ("0.01 % / 0.01 %" if tight else "0.05 % / 0.1 % (default)"))
    ax.set_xlabel("T = t sqrt(2 g / a)")
    ax.set_ylabel("Z = x_front / a")
    ax.set_xlim(0.5, 3.0)
    ax.set_ylim(1.0, 3.8)
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title("Dam break, 1 m x 2 m column: fipsph and DFSPH fronts", fontsize=10)
    save_figure(fig, out, dpi=120)


if __name__ == "__main__":
    main()
