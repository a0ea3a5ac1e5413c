#!/usr/bin/python3
"""Hysing's test case 1, runs side by side: rise velocity, circularity and centroid in time.

usage: plot_forms.py OUT.png LABEL=RUN [LABEL=RUN ...]
Each RUN is an output folder of `fipsph run experiments/hysing_bubble/case1.yaml ...`; LABEL
names it in the legend (e.g. "jump, R = 20 d"). The paper's three target values are drawn as
crosses; the points of the reference velocity curve are the values read off it that
docs/results-surface-tension.md lists. Also prints each run's three target errors.
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import read_diagnostics, read_manifest, save_figure  # noqa: E402

# Hysing et al. (2009), test case 1: the target values and their times
TARGETS = {"circularity": (1.9, 0.9013), "velocity": (0.9213, 0.2417), "centroid": (3.0, 1.0813)}
# the reference rise velocity read off its figure (docs/results-surface-tension.md) [s], [m/s]
REFERENCE_VELOCITY = [(0.3, 0.140), (0.4, 0.170), (0.5, 0.197), (0.6, 0.218), (0.7, 0.231), (0.8, 0.239),
                      (0.9, 0.242), (1.0, 0.241)]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = sys.argv[1]
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
    for k, arg in enumerate(sys.argv[2:]):
        label, run = arg.rsplit("=", 1)  # a label may hold "=", a path does not
        d = read_diagnostics(run)
        t = d["time"]
        style = dict(color=f"C{k}", lw=1.2, label=label)
        ax[0].plot(t, d["bubble_rise_velocity"], **style)
        ax[1].plot(t, d["bubble_circularity"], **style)
        ax[2].plot(t, d["bubble_centroid_y"], **style)
        _, _, summary = read_manifest(run)
        errors = [summary.get("error." + key) for key in ("circularity_min_error", "rise_velocity_max_error", "centroid_y_final_error")]
        print(f"{label}: errors circularity / velocity / centroid = "
              + " / ".join("-" if e is None else f"{100 * float(e):+.1f} %" for e in errors))
    ax[0].plot(*zip(*REFERENCE_VELOCITY), "k.", label="reference curve (read off)")
    for a, key in zip(ax, ("velocity", "circularity", "centroid")):
        a.plot(*TARGETS[key], "kx", ms=9, mew=2, label="target value")
        a.set_xlabel("t [s]")
        a.grid(alpha=0.3)
    ax[0].set_ylabel("mean rise velocity [m/s]")
    ax[1].set_ylabel("circularity")
    ax[2].set_ylabel("centroid height [m]")
    ax[1].set_ylim(0.85, 1.005)
    ax[0].legend(fontsize=8)
    fig.suptitle("Hysing test case 1")
    fig.tight_layout()
    save_figure(fig, out)


if __name__ == "__main__":
    main()
