#!/usr/bin/python3
"""Hysing et al.'s rising bubble: the benchmark quantities in time and their convergence in d.

usage: plot_hysing.py OUT.png ROOT [CASE]
ROOT holds the runs of run.sh, one folder caseC_MODEL_STAB_D each (C the test case, 1 or 2;
MODEL plain_multiphase or fip; STAB ds or dspos, the stabilisation; D the spacing [m]). CASE (default 1) picks the test case plotted. Top:
the centroid's height, the mean rise velocity and the circularity against t, every run; the
paper's target values of test case 1 as crosses (its curves are not reproduced here). Bottom:
the relative error of the three target quantities against d (test case 1) and the contour's
area change. Also prints the table of docs/results-surface-tension.md.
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
LABEL = {"plain_multiphase": "plain multiphase", "fip": "FIP", "ds": "DS", "dspos": "DS on positions"}
COLOR = {("plain_multiphase", "ds"): "C0", ("plain_multiphase", "dspos"): "C2", ("fip", "ds"): "C3",
         ("fip", "dspos"): "C1"}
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
        if len(parts) < 4 or parts[0] != "case" + case or not os.path.isfile(os.path.join(path, "manifest.yaml")):
            continue
        model, stab, d = "_".join(parts[1:-2]), parts[-2], float(parts[-1])
        status, _, summary = read_manifest(path)
        runs[(model, stab, d)] = (path, status, summary)
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5))
    axy, axv, axc = axes[0]
    axe, axa, axs = axes[1]
    print("| treatment | stabilisation | R / d | status | min circularity (t) | max rise velocity (t) | centroid at t = 3 | "
          "errors: circ. / vel. / centroid | max area change | steps | wall |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for (model, stab), color in COLOR.items():
        keys = sorted((k for k in runs if k[0] == model and k[1] == stab), key=lambda k: -k[2])
        if not keys:
            continue
        name = "%s, %s" % (LABEL[model], LABEL[stab])
        ds, errs, areas = [], {"circularity": [], "velocity": [], "centroid": []}, []
        for n, k in enumerate(keys):
            path, status, s = runs[k]
            rd = RADIUS / k[2]
            dg = read_diagnostics(path)
            style = (":", "--", "-")[min(n, 2)] if len(keys) == 3 else ("--", "-")[min(n, 1)]
            label = "%s, R = %.0f d" % (name, rd)
            axy.plot(dg["time"], dg["bubble_centroid_y"], style, color=color, lw=1, label=label)
            axv.plot(dg["time"], dg["bubble_rise_velocity"], style, color=color, lw=1, label=label)
            axc.plot(dg["time"], dg["bubble_circularity"], style, color=color, lw=1, label=label)
            ds.append(k[2])
            errs["circularity"].append(s.get("error.circularity_min_error", np.nan))
            errs["velocity"].append(s.get("error.rise_velocity_max_error", np.nan))
            errs["centroid"].append(s.get("error.centroid_y_final_error", np.nan))
            areas.append(s.get("error.bubble_area_change_max", np.nan))
            print("| %s | %s | %.0f | %s | %.4f (%.2f s) | %.4f (%.2f s) | %.4f | %+.1f / %+.1f / %+.1f %% | %.1f %% | %d | %.0f s |" % (
                LABEL[model], LABEL[stab], rd, status, s.get("error.circularity_min", np.nan),
                s.get("error.circularity_min_time", np.nan), s.get("error.rise_velocity_max", np.nan),
                s.get("error.rise_velocity_max_time", np.nan), s.get("error.centroid_y_final", np.nan),
                100 * errs["circularity"][-1], 100 * errs["velocity"][-1], 100 * errs["centroid"][-1],
                100 * areas[-1], s.get("steps", 0), s.get("wall_seconds", np.nan)))
        if case == "1":
            for q, marker in (("circularity", "o"), ("velocity", "s"), ("centroid", "^")):
                axe.loglog(ds, np.abs(errs[q]), marker + "-", color=color, label="%s: %s" % (name, q))
        axa.semilogx(ds, 100 * np.array(areas), "o-", color=color, label=name)
    if case == "1":
        axy.plot(*TARGETS["centroid"], "kx", ms=10, mew=2, label="Hysing et al. 2009, y(3)")
        axv.plot(*TARGETS["velocity"], "kx", ms=10, mew=2, label="Hysing et al. 2009, max")
        axc.plot(*TARGETS["circularity"], "kx", ms=10, mew=2, label="Hysing et al. 2009, min")
    for ax, ylabel, title in ((axy, "y_c [m]", "centroid"), (axv, "v_c [m/s]", "mean rise velocity"),
                              (axc, "circularity [-]", "circularity")):
        ax.set_xlabel("t [s]")
        ax.set_ylabel(ylabel)
        ax.set_title("test case %s: %s" % (case, title))
        ax.legend(fontsize=7)
    axe.set_xlabel("d [m]")
    axe.set_ylabel("|relative error| against the target")
    axe.set_title("convergence in d (test case 1's targets)")
    axe.legend(fontsize=7)
    axa.set_xlabel("d [m]")
    axa.set_ylabel("max |A / A0 - 1| [%]")
    axa.set_title("the contour's area")
    axa.legend(fontsize=7)
    # the final shapes: the bubble's particles in the last frame of each treatment's finest run
    for (model, stab), color in COLOR.items():
        keys = sorted((k for k in runs if k[0] == model and k[1] == stab), key=lambda k: k[2])
        if not keys:
            continue
        path = runs[keys[0]][0]
        t, frame = frame_at(path, 3.0)
        fluid = (frame["kind"] == 0) & (frame["phase"] == 1)
        axs.scatter(frame["points"][fluid, 0], frame["points"][fluid, 1], s=0.3, color=color,
                    label="%s, %s, R = %.0f d, t = %.2f s" % (LABEL[model], LABEL[stab], RADIUS / keys[0][2], t))
    axs.set_aspect("equal")
    axs.set_xlabel("x [m]")
    axs.set_ylabel("y [m]")
    axs.set_title("the bubble's particles at the end")
    axs.legend(fontsize=7, markerscale=10)
    fig.tight_layout()
    save_figure(fig, out)


if __name__ == "__main__":
    main()
