#!/usr/bin/env python3
"""Do two runs of one scene on different MPI rank counts (or one resumed) give the same answer?
(docs/parallel.md, sections 4 and 5)

  compare_ranks.py RUN_A RANKS_A RUN_B RANKS_B TOLERANCE PARTICLE_TOLERANCE [REST]

Checks, and prints each measured difference:
- each run's manifest.yaml says `mpi_ranks:` its RANKS;
- both took the same number of steps; diagnostics.csv has the same columns;
- energies, momentum, max speed and the reference's columns agree over every step to
  TOLERANCE, relative to the column's largest magnitude over the run (a momentum component:
  to the larger component's, as one may vanish by symmetry) (the PPE tolerance is
  what the runs may differ by: docs/parallel.md, section 3);
- the same frames at times that agree to TOLERANCE of the last (the time step follows the
  speed); the last frame holds every particle once (the same global ids), with the same kinds
  and phases, at the same positions to TOLERANCE of the largest coordinate, and the same
  velocities and pressures to PARTICLE_TOLERANCE of the largest velocity component / pressure:
  one particle's velocity or pressure is more sensitive than the integrals (dam break, 0.1 s:
  one rank at PPE tolerance 1e-10 against one rank at 1e-12 differs by 2.1e-5 / 1.9e-5 there,
  two ranks against one by 2.0e-5 / 1.8e-5).
With REST (a scene at rest, the hydrostatic tank): the velocities are round-off, so instead of
being compared with each other (the pressures still are), both runs' hydrostatic columns (pressure_l2_error,
speed_ratio, max_displacement_over_d) must stay below REST at every step, and a column whose
two runs differ by less than REST agrees (round-off columns, as a closed tank's volume error).
Exit 0 when all hold, 1 otherwise. numpy (python3-numpy) and the repo's own readers.
"""
import os
import re
import sys

import numpy as np

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "experiments", "python"))
from fipsph_output import read_diagnostics, read_series, read_vtu  # noqa: E402

# a dimensionless ratio of sums over a support of ~50 particles that is exact up to rounding
# lies within ~50 machine epsilons of its exact value; below this it is round-off
ROUND_OFF = 1e-12
COLUMNS = ["kinetic_energy", "potential_energy", "total_energy", "momentum_x", "momentum_y", "max_speed",
           "volume_error_mean", "volume_error_max"]


def ranks_of(run):
    text = open(os.path.join(run, "manifest.yaml")).read()
    m = re.search(r"^mpi_ranks: (\d+)$", text, re.M)
    return int(m.group(1)) if m else None


def main():
    one, ranks_one, many, ranks = sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4])
    tol, velocity_tol = float(sys.argv[5]), float(sys.argv[6])
    rest = float(sys.argv[7]) if len(sys.argv) > 7 else None
    failures = []

    def check(ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            failures.append(what)

    check(ranks_of(one) == ranks_one, f"{one}: mpi_ranks {ranks_of(one)} ({ranks_one} expected)")
    check(ranks_of(many) == ranks, f"{many}: mpi_ranks {ranks_of(many)} ({ranks} expected)")
    a, b = read_diagnostics(one), read_diagnostics(many)
    check(list(a) == list(b), "the same diagnostics columns")
    na, nb = len(a["step"]), len(b["step"])
    check(na == nb and na > 0, f"steps: {na} and {nb}")
    if na != nb or na == 0:
        return 1
    # the reference's columns and the per-fluid ones
    reference = [c for c in a if c.startswith(("front_", "pressure_l2", "speed_ratio", "max_displacement", "drop_",
                                               "interface_spread", "kinetic_energy_", "density_mismatch", "bubble",
                                               "light_clusters"))]
    compared = COLUMNS + reference
    if rest is not None:
        moving = ("kinetic_energy", "momentum_", "max_speed", "speed_ratio", "max_displacement", "pressure_l2")
        compared = [c for c in compared if not c.startswith(moving)]
        for c in ("pressure_l2_error", "speed_ratio", "max_displacement_over_d"):
            worst = max(np.max(np.abs(a[c])), np.max(np.abs(b[c])))
            check(worst <= rest, f"{c}: at most {worst:.2e} on either rank count (at rest: below {rest:g})")
    for c in compared:
        x, y = a[c], b[c]
        finite = np.isfinite(x) & np.isfinite(y)
        check(np.array_equal(np.isfinite(x), np.isfinite(y)), f"{c}: finite at the same steps")
        scale = np.max(np.abs(x[finite])) if finite.any() else 0.0
        if c.startswith("momentum_"):
            # a component may be zero by symmetry (round-off): relative to the momentum's size,
            # or, when both vanish (the drop), to the momentum the flow's kinetic energy has at
            # its top speed, 2 E_k / u_max (<= M u_max)
            scale = max(np.max(np.abs(a["momentum_x"])), np.max(np.abs(a["momentum_y"])),
                        np.max(2.0 * a["kinetic_energy"] / np.maximum(a["max_speed"], 1e-300)))
        if c == "density_mismatch_max" and max(np.max(np.abs(x)), np.max(np.abs(y))) <= ROUND_OFF:
            # FIP's smoothed density is the particle's own by construction (FIP eq. 5): a ratio of
            # sums over the support, round-off on both runs
            check(True, f"{c}: round-off on both runs (below {ROUND_OFF:g})")
            continue
        absolute = np.max(np.abs(x[finite] - y[finite])) if finite.any() else 0.0
        diff = absolute / scale if scale > 0 else 0.0
        if rest is not None and absolute <= rest:
            # at rest a column may be round-off (a closed tank's volume error, 1e-12): it agrees
            # when both are below REST, whatever their ratio
            check(True, f"{c}: largest difference {absolute:.2e} (at rest: below {rest:g})")
            continue
        check(diff <= tol, f"{c}: largest difference {diff:.2e} of its largest magnitude (tolerance {tol:g})")
    sa, sb = read_series(one), read_series(many)
    end = max(abs(sa[-1][0]), 1e-300) if sa else 1.0
    check(len(sa) == len(sb) and all(abs(p[0] - q[0]) <= tol * end for p, q in zip(sa, sb)),
          f"frames: {len(sa)} and {len(sb)} at the same times")
    if not sa or len(sa) != len(sb):
        return 1
    fa, fb = read_vtu(sa[-1][1]), read_vtu(sb[-1][1])
    ia, ib = np.argsort(fa["gid"]), np.argsort(fb["gid"])
    gids = np.array_equal(fa["gid"][ia], fb["gid"][ib]) and len(np.unique(fb["gid"])) == len(fb["gid"])
    check(gids, f"last frame: {len(fa['gid'])} and {len(fb['gid'])} particles, every global id once")
    if not gids:
        return 1
    check(np.array_equal(fb["gid"], np.sort(fb["gid"])), "the gathered frame is in global-id order")
    for name in ("kind", "phase"):
        check(np.array_equal(fa[name][ia], fb[name][ib]), f"last frame: the same {name} of every particle")
    pos = np.max(np.abs(fa["points"][ia, :2] - fb["points"][ib, :2])) / np.max(np.abs(fa["points"][:, :2]))
    check(pos <= tol, f"last frame: positions differ by {pos:.2e} of the largest coordinate")
    vel = np.max(np.abs(fa["velocity"][ia] - fb["velocity"][ib])) / max(np.max(np.abs(fa["velocity"])), 1e-300)
    if rest is None:
        check(vel <= velocity_tol,
              f"last frame: velocities differ by {vel:.2e} of the largest component (tolerance {velocity_tol:g})")
    pressure = np.max(np.abs(fa["pressure"][ia] - fb["pressure"][ib])) / max(np.max(np.abs(fa["pressure"])), 1e-300)
    check(pressure <= velocity_tol,
          f"last frame: pressures differ by {pressure:.2e} of the largest pressure (tolerance {velocity_tol:g})")
    print("the same answer" if not failures else f"{len(failures)} check(s) failed")
    return 0 if not failures else 1


if __name__ == "__main__":
    sys.exit(main())
