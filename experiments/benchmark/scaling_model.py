#!/usr/bin/env python3
"""Weak- and strong-scaling model of the decomposed ISPH step (docs/performance.md, "Scaling
model"), from what was measured on this 2-core machine plus stated network assumptions.

  /usr/bin/python3 experiments/benchmark/scaling_model.py [docs/figures/scaling_model.png]

Prints the table of docs/performance.md and draws the figure. Every measured input names its
source; the network parameters cannot be measured on one 2-core machine and are assumptions
(typical of an InfiniBand cluster), varied in the figure's band.
"""
import math
import os
import sys

# ---- measured (docs/performance.md "Several MPI ranks", one rank, 160k dam break, medians of 8) --
PARTICLE_US = 0.124 + 0.240 + 0.851 + 0.129 + 0.967 + 0.195 + 0.128  # search..stabilisation [us/particle-step]
SETUP_US = 0.966                  # Tpetra matrix every step + MueLu every 5th [us/particle-step]
SOLVE_US = 3.150                  # PPE solve [us/particle-step] ...
ITERATIONS_160K = 8.6             # ... at this many BiCGStab iterations per step
ITER_US = SOLVE_US / ITERATIONS_160K  # one iteration (2 V-cycles + 2 matvecs) [us/particle]
# PPE iterations per step against N (performance.md, per-stage table): 8.4 (40k), 8.8 (160k),
# 9.8 (640k): +0.4 and +1.0 per factor 4; the model takes +0.7 per factor 4 (band: 0.4 to 1.0).
ITER_SLOPE, ITER_SLOPE_BAND = 0.7, (0.4, 1.0)
# MueLu hierarchy (verbosity medium, 163k and 646k unknowns, 1 and 2 ranks): coarsening 8.0-9.2
# per level, coarsest <= 100 rows ("coarse: max size"): 5 levels at both sizes.
COARSENING, COARSE_MAX = 9.0, 100
# Halo (2 ranks, 160k): 3,980 copies along one cut of about 590 particles: 6.76 layers
# (2 r_l + d = 2 x 2.88 d + d); 0.66 MB per step over them: 166 bytes per copy per step, in 5.3
# refreshes. A PPE matvec sends the unknowns within r_s = 2.4 d of a cut.
HALO_LAYERS, HALO_BYTES, REFRESHES = 6.76, 166.0, 5.3
PPE_LAYERS = 2.4
# A fixed cost per step and rank (Belos/Tpetra objects, small loops): the intercept of the
# one-core per-stage table (10,082 particles 22.7 ms, 39,762 78.7 ms a step: 3.7 ms), scaled by
# 3.0 to this table's machine (the same 160k step: 6.83 against 2.28 us): 11 ms.
FIXED_S = 3.7e-3 * 6.833 / 2.28
OBSERVER_EXCHANGES = 5            # diagnostics (2), guard, signal, reference: tiny all-to-all
IMBALANCE = 1.05                  # Zoltan2 multi-jagged balance (kPartitionImbalance)

# ---- assumed network (not measurable here) ----------------------------------------------------
ALPHA = 2e-6        # [s] one neighbour exchange (up to 8 neighbours, overlapped)
ALLREDUCE0 = 1.5e-6  # [s] per tree level of an allreduce: ALLREDUCE0 * log2(P)
BANDWIDTH = 1e9     # [B/s] per rank (a 25 GB/s NIC shared by ~24 ranks)
DOTS = 5            # BiCGStab global reductions per iteration
CHEB_EIG = 30       # power iterations per level of MueLu's Chebyshev set-up (every 5th step)


def levels(n_total):
    return 1 + max(0, math.ceil(math.log(n_total / COARSE_MAX, COARSENING)))


def iterations(n_total, slope=ITER_SLOPE):
    return ITERATIONS_160K + slope * max(0.0, math.log(n_total / 160e3, 4))


def step_time(n, p, slope=ITER_SLOPE, alpha=ALPHA):
    """Seconds per step of a rank holding n particles among p ranks (N = n p), and its parts."""
    n_total = n * p
    it = iterations(n_total, slope)
    lv = levels(n_total)
    compute = n * 1e-6 * (PARTICLE_US + SETUP_US + it * ITER_US) * (IMBALANCE if p > 1 else 1.0) + FIXED_S
    if p == 1:
        return compute, compute, 0.0, it
    side = math.sqrt(n)                      # particles along one side of a square subdomain
    halo = 4 * HALO_LAYERS * side + 4 * HALO_LAYERS ** 2
    allreduce = ALLREDUCE0 * math.log2(p)
    particles = REFRESHES * alpha + halo * HALO_BYTES / BANDWIDTH + OBSERVER_EXCHANGES * allreduce
    # a V-cycle: 5 exchanges per level above the coarsest, 10 (Chebyshev degree 10) on it
    vcycle = 5 * (lv - 1) + 10
    ppe_bytes = 4 * PPE_LAYERS * side * 8.0
    per_iteration = (2 * vcycle + 2) * alpha + 4 * ppe_bytes / BANDWIDTH + DOTS * allreduce
    setup = (CHEB_EIG * lv * (alpha + 2 * allreduce) + 3 * lv * alpha) / 5 + 2 * alpha + allreduce
    comm = particles + it * per_iteration + setup
    return compute + comm, compute, comm, it


def weak_efficiency(n, p, **kw):
    return step_time(n, 1)[0] / step_time(n, p, **kw)[0]


def ppe_weak_efficiency(n, p, **kw):
    """The PPE alone (set-up + solve), as Guo et al. report it."""
    t1 = n * 1e-6 * (SETUP_US + iterations(n) * ITER_US)
    total, compute, comm, it = step_time(n, p, **kw)
    tp = n * 1e-6 * (SETUP_US + it * ITER_US) * (IMBALANCE if p > 1 else 1.0) + comm
    return t1 / tp


def table():
    rows = ["| particles per rank | ranks | N | PPE iterations | MueLu levels | step [s] | of it communication | weak efficiency (step) | (PPE) |",
            "|---|---|---|---|---|---|---|---|---|"]
    for n in (1e4, 1e5, 1e6):
        for p in (1, 10, 100, 1000):
            t, c, m, it = step_time(n, p)
            rows.append(f"| {n:.0e} | {p} | {n * p:.0e} | {it:.1f} | {levels(n * p)} | {t:.3g} | {100 * m / t:.1f} % | "
                        f"{100 * weak_efficiency(n, p):.0f} % | {100 * ppe_weak_efficiency(n, p):.0f} % |")
    return "\n".join(rows)


def strong(n_total):
    """The first power-of-two rank count at which N particles run at less than half the ideal
    speed-up (strong-scaling efficiency T(N, 1) / (P T(N/P, P)) < 50 %), and what the step is made of there."""
    t1 = step_time(n_total, 1)[0]
    p = 1
    while p < 2 ** 30:
        t, c, m, _ = step_time(n_total / p, p)
        if t1 / (p * t) < 0.5:
            return p, n_total / p, t, m
        p *= 2
    return p, n_total / p, t, m


def figure(path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    # the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
    from fipsph_output import save_figure

    ranks = [2 ** k for k in range(0, 14)]
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for n, colour in ((1e4, "tab:red"), (1e5, "tab:orange"), (1e6, "tab:blue")):
        e = [100 * weak_efficiency(n, p) for p in ranks]
        lo = [100 * weak_efficiency(n, p, slope=ITER_SLOPE_BAND[1], alpha=4 * ALPHA) for p in ranks]
        hi = [100 * weak_efficiency(n, p, slope=ITER_SLOPE_BAND[0], alpha=ALPHA / 2) for p in ranks]
        a.semilogx(ranks, e, color=colour, label=f"{n:.0e} particles per rank (whole step)")
        a.fill_between(ranks, lo, hi, color=colour, alpha=0.15)
        a.semilogx(ranks, [100 * ppe_weak_efficiency(n, p) for p in ranks], color=colour, ls="--",
                   label=f"{n:.0e} per rank, PPE only")
    a.axhline(90, color="k", lw=0.8, ls=":")
    a.text(8e3, 91, "Guo et al. 2018: > 90 % PPE efficiency,\n> 1e8 particles (PETSc + BoomerAMG)", fontsize=7,
           ha="right", va="bottom")
    a.axvline(1000, color="grey", lw=0.6)
    a.set_xlabel("MPI ranks")
    a.set_ylabel("weak-scaling efficiency [%]")
    a.set_ylim(0, 105)
    a.set_title("weak scaling (model; band: iteration growth 0.4-1.0 per 4x, latency x0.5-4)", fontsize=9)
    a.legend(fontsize=7, loc="lower left")
    wide = [2 ** k for k in range(0, 21)]
    for n_total, colour in ((1e7, "tab:green"), (1e8, "tab:purple"), (1e9, "tab:blue")):
        t = [step_time(n_total / p, p) for p in wide]
        b.loglog(wide, [x[0] for x in t], color=colour, label=f"N = {n_total:.0e}: step")
        b.loglog(wide, [t[0][0] / p for p in wide], color=colour, lw=0.6, ls="--")
        b.loglog(wide[1:], [x[2] for x in t[1:]], color=colour, ls=":")
    b.axhline(FIXED_S, color="k", lw=0.8, ls="-.")
    b.text(1.2, FIXED_S * 1.3, "fixed cost per step and rank (measured intercept)", fontsize=7)
    b.set_xlabel("MPI ranks")
    b.set_ylabel("seconds per step")
    b.set_title("strong scaling (model): step (solid), ideal (dashed), communication (dotted)", fontsize=9)
    b.legend(fontsize=7)
    save_figure(fig, path)


if __name__ == "__main__":
    print(table())
    for n_total in (1e7, 1e8, 1e9):
        p, n, t, m = strong(n_total)
        print(f"N = {n_total:.0e}: below half the ideal speed-up from {p} ranks ({n:.0f} particles per rank; "
              f"step {1e3 * t:.1f} ms of which fixed {1e3 * FIXED_S:.1f} ms, communication {1e3 * m:.2f} ms)")
    if len(sys.argv) > 1:
        figure(sys.argv[1])
