#!/usr/bin/python3
"""Standing capillary wave: the mode's amplitude a(t) against Prosperetti's initial-value solution.

usage: plot_wave.py OUT.png RUN_DIR[:label] [RUN_DIR[:label] ...]
Each RUN_DIR is a `fipsph run` of a capillary-wave scene (docs/cases.md 3.10; reference
interfacial_wave, no gravity, surface tension, one kinematic viscosity): diagnostics.csv has
wave_amplitude. The exact curve per run is Prosperetti's (Phys. Fluids 24 (1981) 1217, eq. 22)
for two unbounded fluids of equal kinematic viscosity released from rest, with the run's
densities, viscosity, sigma, k = pi / L and a0 (from the manifest), its inviscid frequency the
box's (finite depth, wave_period_exact); the dotted curve is the inviscid a0 cos(omega0 t).
Needs python3-scipy (a complex erfc).
"""
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy.special import erfc

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import read_diagnostics, read_manifest, save_figure  # noqa: E402


def scene_numbers(run):
    """(rho1, rho2, nu, L) from the resolved scene in the run's manifest."""
    text = open(os.path.join(run, "manifest.yaml")).read()
    scene = text[text.index("\nscene:"):]
    rho = [float(v) for v in re.findall(r"\n\s+density: ([0-9.eE+-]+)", scene)]
    mu = [float(v) for v in re.findall(r"\n\s+viscosity: ([0-9.eE+-]+)", scene)]
    box = re.search(r"box: \{min: \[([0-9.eE+-]+), [^\]]*\], max: \[([0-9.eE+-]+),", scene)
    return rho[0], rho[1], mu[0] / rho[0], float(box.group(2)) - float(box.group(1))


def prosperetti(t, a0, omega0, nu, k, rho1, rho2):
    """a(t) of Prosperetti's solution, released from rest."""
    b = rho1 * rho2 / (rho1 + rho2) ** 2
    q = np.sqrt(nu) * k
    w2 = omega0 ** 2
    z = np.roots([1.0, -4.0 * b * q, 2.0 * (1.0 - 6.0 * b) * q * q, 4.0 * (1.0 - 3.0 * b) * q ** 3,
                  (1.0 - 4.0 * b) * q ** 4 + w2])
    a = 4.0 * (1.0 - 4.0 * b) * q ** 4 / (8.0 * (1.0 - 4.0 * b) * q ** 4 + w2) * a0 * erfc(q * np.sqrt(t))
    for i in range(4):
        Z = np.prod([z[j] - z[i] for j in range(4) if j != i])
        a = a + z[i] / Z * w2 * a0 / (z[i] ** 2 - q * q) * np.exp((z[i] ** 2 - q * q) * t) * erfc(z[i] * np.sqrt(t))
    return np.real(a)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = sys.argv[1]
    fig, ax = plt.subplots(figsize=(11, 4.5))
    drawn = set()  # the reference curves already drawn: runs of one case share theirs
    for n, arg in enumerate(sys.argv[2:]):
        run, _, label = arg.partition(":")
        label = label or os.path.basename(run.rstrip("/"))
        d = read_diagnostics(run)
        _, _, s = read_manifest(run)
        rho1, rho2, nu, L = scene_numbers(run)
        a0, T0 = s["error.wave_amplitude_initial"], s["error.wave_period_exact"]
        t = np.linspace(0.0, d["time"][-1], 600)
        color = f"C{n}"
        ax.plot(d["time"], d["wave_amplitude"] / a0, color=color, lw=1.3,
                label=f"{label}: period {s['error.wave_period']:.3f} s, damping {s.get('error.wave_damping_rate', np.nan):.3f} 1/s")
        key = (round(rho1, 9), round(rho2, 9), round(nu, 12), round(L, 9), round(T0, 6), round(t[-1], 3))
        if key in drawn:
            continue
        drawn.add(key)
        ax.plot(t, prosperetti(t, a0, 2 * np.pi / T0, nu, np.pi / L, rho1, rho2) / a0, "--", color=color, lw=0.9,
                label=f"Prosperetti (1981), {rho1:g}:{rho2:g}: period {s['error.wave_period_viscous']:.3f} s, "
                      f"damping {s['error.wave_damping_rate_exact']:.3f} 1/s")
        ax.plot(t, np.cos(2 * np.pi * t / T0), ":", color=color, lw=0.7)
    ax.axhline(0.0, color="0.6", lw=0.5)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("a / a0")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_title("Standing capillary wave: mode amplitude (dotted: inviscid)", fontsize=10)
    save_figure(fig, out, dpi=120)


if __name__ == "__main__":
    main()
