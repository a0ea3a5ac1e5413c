#!/usr/bin/python3
"""Energy and a second diagnostics column against time for several runs, one figure.

usage: plot_runs.py [--available] OUT.png TITLE COLUMN LABEL=RUN_DIR [LABEL=RUN_DIR ...]

Top panel: E(t) / E0 = 1 + energy_drift (the dashed line is E0: no case plotted here has an
energy source, so a curve above it is energy the scheme created); with --available,
(E - E0) / energy_available (the manifest's statistics.energy_available), the scale on which
a rise is judged when E0 is much larger than what the flow can release. Bottom panel: COLUMN of
diagnostics.csv (e.g. front_x, volume_error_mean, ppe_iterations;
max_* columns on a log scale). A run that broke (or was stopped before its end) ends with
an x and its label says when. Used for the figures of docs/results-hard-cases.md
(gl_stabilisation_*.png, gl_resolutions.png).
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import read_diagnostics, read_manifest, save_figure  # noqa: E402


def main():
    args = sys.argv[1:]
    available = bool(args) and args[0] == "--available"
    if available:
        args = args[1:]
    if len(args) < 4:
        sys.exit(__doc__)
    out, title, column = args[:3]
    runs = []
    for arg in args[3:]:
        if "=" not in arg:
            sys.exit(f"plot_runs.py: '{arg}' is not LABEL=RUN_DIR")
        label, run = arg.rsplit("=", 1)  # a label may contain "=" ("d = 1 m")
        if not os.path.isdir(run):
            print(f"plot_runs.py: no run at {run}: skipped")
            continue
        runs.append((label, run))
    if not runs:
        sys.exit("plot_runs.py: no runs to plot")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.5, 6.5), sharex=True)
    for label, run in runs:
        d = read_diagnostics(run)
        status, _, summary = read_manifest(run)
        t = d["time"]
        if available:
            scale = summary.get("statistics.energy_available", float("nan"))
            if not scale > 0.0:
                sys.exit(f"plot_runs.py: {run}/manifest.yaml has no positive statistics.energy_available")
            energy = (d["total_energy"] - (d["total_energy"][0] - d["energy_change"][0])) / scale
        else:
            energy = 1.0 + d["energy_drift"]
        broke = status != "completed"
        # a manifest still saying "running" is a run that was stopped from outside
        ended = "stopped" if status == "running" else "broke"
        name = f"{label} ({ended} at {t[-1]:.2f} s)" if broke else label
        line, = top.plot(t, energy, lw=1.0, label=name)
        if column not in d:
            sys.exit(f"plot_runs.py: {run}/diagnostics.csv has no column '{column}'")
        bottom.plot(t, d[column], lw=1.0, color=line.get_color())
        if broke:
            top.plot(t[-1], energy[-1], "x", color=line.get_color(), ms=8)
            bottom.plot(t[-1], d[column][-1], "x", color=line.get_color(), ms=8)
    if available:
        top.axhline(0.0, color="k", ls="--", lw=0.8)
        top.set_ylabel("(E - E0) / available energy")
    else:
        top.axhline(1.0, color="k", ls="--", lw=0.8)
        top.set_ylabel("E / E0")
        lo, hi = top.get_ylim()
        top.set_ylim(max(lo, 0.0), min(hi, 1.5))  # a blow-up would hide the rest; its x still shows
    top.legend(fontsize=7)
    top.set_title(title, fontsize=9)
    bottom.set_xlabel("t [s]")
    bottom.set_ylabel(column)
    if column.startswith("max_"):  # a blow-up spans decades: show them all
        bottom.set_yscale("log")
    save_figure(fig, out, dpi=120)


if __name__ == "__main__":
    main()
