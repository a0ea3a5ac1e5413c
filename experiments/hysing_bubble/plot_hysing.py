#!/usr/bin/python3
"""Hysing et al.'s rising bubble: the benchmark quantities in time and their convergence in d.

usage: plot_hysing.py OUT.png ROOT [CASE]
ROOT holds the runs of run.sh, one folder caseC_MODEL_STAB_D each (C the test case, 1 or 2;
MODEL plain_multiphase or fip; STAB ds, dspos or split, the stabilisation; D the spacing [m]; the
jump runs, STAB jump, are left out: plot_forms.py draws them).
CASE (default 1) picks the test case plotted. Top: the centroid's height, the mean rise
velocity of the default DS and of split DS at every resolution (the stall), then the rise
velocity and the circularity of each treatment's finest run; bottom: its centroid, the errors
of test case 1's three target quantities against R / d, and the bubble's particles in the last
frame of each finest run. The paper's target values as crosses (its curves are not reproduced
here). Also prints the table of docs/results-surface-tension.md.
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import frame_at, read_diagnostics, read_manifest, save_figure  # noqa: E402

RADIUS = 0.25  # [m]
LABEL = {"plain_multiphase": "plain multiphase", "fip": "FIP", "ds": "DS", "dspos": "DS on positions",
         "split": "split DS",
         "jump": "split DS + Laplace jump"}
COLOR = {("plain_multiphase", "ds"): "C0", ("plain_multiphase", "dspos"): "C2", ("plain_multiphase", "split"): "C4",
         ("fip", "ds"): "C3", ("fip", "dspos"): "C1", ("fip", "split"): "C6"}
# Hysing et al. (2009), test case 1: the target reference values and their times
TARGETS = {"circularity": (1.9, 0.9013), "velocity": (0.9213, 0.2417), "centroid": (3.0, 1.0813)}


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    out, root = sys.argv[1], sys.argv[2]
    case = sys.argv[3] if len(sys.argv) == 4 else "1"
    runs = {}
    for name in sorted(os.listdir(root)):
        parts = name.split("_")
        path = os.path.join(root, name)
        if (len(parts) < 4 or parts[0] != "case" + case or ".partial-" in name
                or not os.path.isfile(os.path.join(path, "manifest.yaml"))):
            continue
        model, stab, d = "_".join(parts[1:-2]), parts[-2], float(parts[-1])
        status, _, summary = read_manifest(path)
        runs[(model, stab, d)] = (path, status, summary)
    fig, axes = plt.subplots(2, 3, figsize=(16, 9.5))
    axr, axv, axc = axes[0]
    axy, axe, axs = axes[1]
    print("| treatment | stabilisation | R / d | status | min circularity (t) | max rise velocity (t) | centroid at the end | "
          "errors: circ. / vel. / centroid | max area change | steps | wall |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for (model, stab), color in COLOR.items():
        keys = sorted((k for k in runs if k[0] == model and k[1] == stab), key=lambda k: -k[2])
        if not keys:
            continue
        name = "%s, %s" % (LABEL[model], LABEL[stab])
        rds, errs = [], {"circularity": [], "velocity": [], "centroid": []}
        for n, k in enumerate(keys):
            path, status, s = runs[k]
            rd = RADIUS / k[2]
            dg = read_diagnostics(path)
            finest = n == len(keys) - 1
            label = "%s, R = %.0f d" % (name, rd)
            if model == "plain_multiphase" and stab == "ds":
                # the default at every resolution: how the stall deepens as d shrinks
                axr.plot(dg["time"], dg["bubble_rise_velocity"], ("-", "--", ":")[len(keys) - 1 - n], color=color,
                         lw=0.8, label=label)
            if finest:
                axv.plot(dg["time"], dg["bubble_rise_velocity"], "-", color=color, lw=0.7, label=label)
                axc.plot(dg["time"], dg["bubble_circularity"], "-", color=color, lw=1, label=label)
                axy.plot(dg["time"], dg["bubble_centroid_y"], "-", color=color, lw=1, label=label)
            if stab == "split" and model == "plain_multiphase":
                axr.plot(dg["time"], dg["bubble_rise_velocity"], ("-", "--", ":")[len(keys) - 1 - n], color=color,
                         lw=0.8, label=label)
            broke = s.get("statistics.broke_at", np.nan)
            # a run that broke has no values to converge: in the table, not in the plot
            rds.append(rd if np.isnan(broke) else np.nan)
            errs["circularity"].append(s.get("error.circularity_min_error", np.nan))
            errs["velocity"].append(s.get("error.rise_velocity_max_error", np.nan))
            errs["centroid"].append(s.get("error.centroid_y_final_error", np.nan))
            print("| %s | %s | %.0f | %s | %.4f (%.2f s) | %.4f (%.2f s) | %.4f | %s / %s / %s %% | %.1f %% | %d | %.0f s |" % (
                LABEL[model], LABEL[stab], rd, status if np.isnan(broke) else "broke at %.2f s" % broke,
                s.get("error.circularity_min", np.nan), s.get("error.circularity_min_time", np.nan),
                s.get("error.rise_velocity_max", np.nan), s.get("error.rise_velocity_max_time", np.nan),
                s.get("error.centroid_y_final", np.nan), percent(errs["circularity"][-1]),
                percent(errs["velocity"][-1]), percent(errs["centroid"][-1]),
                100 * s.get("error.bubble_area_change_max", np.nan), s.get("steps", 0), s.get("wall_seconds", np.nan)))
        if case == "1" and not all(np.isnan(rds)):
            for q, marker in (("circularity", "o"), ("velocity", "s"), ("centroid", "^")):
                axe.plot(rds, 100 * np.array(errs[q]), marker + "-", color=color, label="%s: %s" % (name, q))
    if case == "1":
        for ax in (axr, axv):
            ax.plot(*TARGETS["velocity"], "kx", ms=10, mew=2, label="Hysing et al. 2009, max")
        axy.plot(*TARGETS["centroid"], "kx", ms=10, mew=2, label="Hysing et al. 2009, y(3)")
        axc.plot(*TARGETS["circularity"], "kx", ms=10, mew=2, label="Hysing et al. 2009, min")
    axr.set_title("test case %s: rise velocity, default DS and split DS at each R / d" % case)
    axv.set_title("test case %s: rise velocity, finest run of each" % case)
    axc.set_title("test case %s: circularity, finest run of each" % case)
    axy.set_title("test case %s: centroid, finest run of each" % case)
    for ax, ylabel in ((axr, "v_c [m/s]"), (axv, "v_c [m/s]"), (axc, "circularity [-]"), (axy, "y_c [m]")):
        ax.set_xlabel("t [s]")
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=6.5)
    # a run that broke may end in a spike: keep the axes on the flow's range
    axr.set_ylim(0.0, 0.32)
    axv.set_ylim(0.0, 0.32)
    axc.set_ylim(max(0.5, axc.get_ylim()[0]), 1.005)
    axe.axhline(0.0, color="k", lw=0.8)
    for bound in (-2, 2):
        axe.axhline(bound, color="0.6", lw=0.8, ls=":")
    axe.set_xscale("log", base=2)
    axe.set_xticks([10, 20, 40], ["10", "20", "40"])
    axe.set_xlabel("R / d")
    axe.set_ylabel("error against the target [%]")
    axe.set_title("test case 1's targets against the resolution")
    if axe.lines:
        axe.legend(fontsize=5.5, ncol=2)
    else:
        axe.set_visible(False)  # no targets: test case 2
    # the final shapes: the bubble's particles in the last frame of each treatment's finest run
    for (model, stab), color in COLOR.items():
        keys = sorted((k for k in runs if k[0] == model and k[1] == stab), key=lambda k: k[2])
        if not keys:
            continue
        t, frame = frame_at(runs[keys[0]][0], 3.0)
        fluid = (frame["kind"] == 0) & (frame["phase"] == 1)
        axs.scatter(frame["points"][fluid, 0], frame["points"][fluid, 1], s=0.2, color=color,
                    label="%s, %s, R = %.0f d, t = %.2f s" % (LABEL[model], LABEL[stab], RADIUS / keys[0][2], t))
    axs.set_aspect("equal")
    axs.set_xlabel("x [m]")
    axs.set_ylabel("y [m]")
    axs.set_title("the bubble's particles in the last frame")
    axs.legend(fontsize=6.5, markerscale=12)
    save_figure(fig, out)


def percent(v):
    return "-" if np.isnan(v) else "%+.1f" % (100 * v)


if __name__ == "__main__":
    main()
