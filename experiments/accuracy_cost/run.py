#!/usr/bin/python3
"""The accuracy-cost report (docs/performance.md): what each choice buys in error and costs in wall time.

usage: run.py RUN_ROOT [FIGURE_DIR] [--only CASE]

Sweeps, one parameter at a time around each case's default (runs already in RUN_ROOT are kept):
  drop     oscillating drop 1:1000, one period, against the exact ODE      error: period error
  column   two-phase hydrostatic column 1:100, 2 s, against p = rho g depth error: pressure L2
  mm       single-phase dam break, against Martin & Moyce                   error: max |Z - Z_MM|
  ko       the 1 m x 2 m dam break at d = 0.02 m (5,000 particles), 1 s: time to solution
           against the front error (Koshizuka & Oka's data are Martin & Moyce's at a = 1 m)
over resolution d, Courant number, PPE tolerance, Laplacian and stabilisation variants and the
interface treatment. Writes RUN_ROOT/accuracy_cost.csv, RUN_ROOT/accuracy_cost.md (the tables
of docs/performance.md, "Accuracy-cost report") and FIGURE_DIR/accuracy_cost.png (error against
wall time, Pareto front per case, numbered points with a key). Each case's default is also run
as a small ensemble (ENSEMBLE: the PPE tolerance a decade either side, or the direct solver);
the spread of its error is the band drawn on every point, and the Pareto front counts a run as
beaten only by one better by more than the band. Needs ./build/fipsph; 16.6 min
on one core with the ensembles (2026-12-22; 25 min without them on 2026-12-17, a slower day of
the same host).
"""
import csv
import math
import os
import re
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

# the checkout's own reader first (installed: cmake --install, or pip install experiments/python)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from fipsph_output import read_manifest  # noqa: E402

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
FIPSPH = os.environ.get("FIPSPH", os.path.join(TOP, "build", "fipsph"))
IA = "interface.options.interface_coefficient=interface_aware"

# case -> (scene, error key in the manifest summary, error label, base --set list, variants)
# a variant is (group, label, extra --set list)
CASES = {
    "drop": ("experiments/oscillating_drop/scene.yaml", "error.period_error", "period error",
             ["interface.model=plain_multiphase"],
             [("resolution", "d = 0.08 m", ["resolution=0.08", "lattice.origin=[0.04,0.04]"]),
              ("resolution", "d = 0.04 m (default)", []),
              ("courant", "Courant 0.05", ["time.courant=0.05"]),
              ("courant", "Courant 0.2", ["time.courant=0.2"]),
              ("tolerance", "tol 1e-6", ["solver.tolerance=1e-6"]),
              ("tolerance", "tol 1e-8", ["solver.tolerance=1e-8"]),
              ("treatment", "plain, interface-aware", [IA]),
              ("treatment", "FIP (flux_balance)", ["interface.model=fip"]),
              ("treatment", "single phase", ["interface.model=single_phase"])]),
    "column": ("experiments/hydrostatic_column/scene.yaml", "error.pressure_l2_error_max", "pressure L2 error (max over 2 s)",
               ["fluids.1.density=10"],
               [("treatment", "plain, harmonic (default)", ["interface.model=plain_multiphase"]),
                ("treatment", "plain, interface-aware", ["interface.model=plain_multiphase", IA]),
                ("treatment", "FIP (flux_balance)", ["interface.model=fip"]),
                ("treatment", "FIP split_source", ["interface.model=fip", "interface.options.row=split_source"]),
                ("treatment", "FIP flux_continuity", ["interface.model=fip", "interface.options.row=flux_continuity"]),
                ("resolution", "plain-IA, d = 0.04 m", ["interface.model=plain_multiphase", IA, "resolution=0.04"]),
                ("tolerance", "plain-IA, tol 1e-6", ["interface.model=plain_multiphase", IA, "solver.tolerance=1e-6"])]),
    "mm": ("experiments/dam_break/scene.yaml", "error.front_error_max", "max |Z - Z_MM|, T <= 2.5",
           ["time.end=0.28"],
           [("resolution", "a/d = 10", ["resolution=0.0146"]),
            ("resolution", "a/d = 20 (default)", []),
            ("resolution", "a/d = 40", ["resolution=0.00365"]),
            ("courant", "Courant 0.05", ["time.courant=0.05"]),
            ("courant", "Courant 0.2", ["time.courant=0.2"]),
            ("courant", "Courant 0.4", ["time.courant=0.4"]),
            ("courant", "Courant 0.4, ADS + ECS", ["time.courant=0.4", "scheme.stabilisation=ads", "scheme.ecs=true"]),
            ("tolerance", "tol 1e-4", ["solver.tolerance=1e-4"]),
            ("tolerance", "tol 1e-6", ["solver.tolerance=1e-6"]),
            ("laplacian", "surface_diagonal", ["scheme.laplacian_correction=surface_diagonal"]),
            ("laplacian", "none", ["scheme.laplacian_correction=none"]),
            ("stabilisation", "no DS", ["scheme.stabilisation=none"]),
            ("stabilisation", "ADS", ["scheme.stabilisation=ads"]),
            ("solver", "rebuild MueLu every step", ["solver.preconditioner_reuse=1"]),
            ("solver", "CG + MueLu", ["solver.method=CG"])]),
    "ko": ("experiments/dam_break_large/scene.yaml", "error.front_error_max", "max |Z - Z_KO| (Koshizuka & Oka front, T <= 2.5)",
           ["resolution=0.02", "time.end=1.0"],
           [("default", "BiCGStab + MueLu, reuse 5, Courant 0.1 (default)", []),
            ("solver", "rebuild MueLu every step", ["solver.preconditioner_reuse=1"]),
            ("solver", "BiCGStab + RILUK", ["solver.preconditioner=riluk"]),
            ("solver", "direct (Eigen LU)", ["solver.method=direct"]),
            ("courant", "Courant 0.2", ["time.courant=0.2"]),
            ("courant", "Courant 0.4", ["time.courant=0.4"]),
            ("courant", "Courant 0.4, ADS + ECS", ["time.courant=0.4", "scheme.stabilisation=ads", "scheme.ecs=true"]),
            ("resolution", "d = 0.04 m", ["resolution=0.04"])]),
}


# The ensemble of each case's default: the same run with the PPE tolerance
# changed, which should not change the answer beyond the tolerance. The spread of the error
# over the default and these runs is the band within which two variants are not told apart;
# the Pareto front counts a run as beaten only by one better by more than the band.
ENSEMBLE = {
    "drop": [("tol 1e-9", ["solver.tolerance=1e-9"]), ("tol 1e-11", ["solver.tolerance=1e-11"]),
             ("direct (Eigen LU)", ["solver.method=direct"])],
    "column": [("tol 1e-7", ["interface.model=plain_multiphase", "solver.tolerance=1e-7"]),
               ("tol 1e-9", ["interface.model=plain_multiphase", "solver.tolerance=1e-9"]),
               ("direct (Eigen LU)", ["interface.model=plain_multiphase", "solver.method=direct"])],
    "mm": [("tol 1e-7", ["solver.tolerance=1e-7"]), ("tol 1e-9", ["solver.tolerance=1e-9"]),
           ("direct (Eigen LU)", ["solver.method=direct"])],
    "ko": [("tol 1e-7", ["solver.tolerance=1e-7"]), ("tol 1e-9", ["solver.tolerance=1e-9"]),
           ("tol 1e-10", ["solver.tolerance=1e-10"])],
}


def slug(text):
    return re.sub(r"[^a-z0-9]+", "_", text.lower()).strip("_")


def summary(run_dir):
    status, _, values = read_manifest(run_dir)
    return values, status


def run_case(root, case, only):
    scene, key, label, base, variants = CASES[case]
    rows = []
    for group, name, extra in variants:
        out = os.path.join(root, f"{case}_{slug(name)}")
        if not os.path.isdir(out):
            cmd = [FIPSPH, "run", os.path.join(TOP, scene), "--out", out, "--quiet", "--set", "output.vtu=false"]
            for s in base + extra:
                cmd += ["--set", s]
            print(" ".join(cmd), flush=True)
            subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # a broken run is a result
        if not os.path.isdir(out):
            print(f"  {out}: no output (setup error?)")
            continue
        s, status = summary(out)
        rows.append({"case": case, "group": group, "variant": name, "status": status,
                     "error": s.get(key, math.nan), "wall_seconds": s.get("wall_seconds", math.nan),
                     "steps": s.get("steps", math.nan), "seconds_per_step": s.get("statistics.seconds_per_step", math.nan),
                     "simulated_time": s.get("simulated_time", math.nan)})
    return rows


def run_ensemble(root, case):
    """The errors of the default's ensemble members (ENSEMBLE), completed runs only."""
    scene, key, _, base, variants = CASES[case]
    default = next(extra for _, name, extra in variants if "(default)" in name)
    errors = []
    for name, extra in ENSEMBLE.get(case, []):
        out = os.path.join(root, f"{case}_ensemble_{slug(name)}")
        if not os.path.isdir(out):
            cmd = [FIPSPH, "run", os.path.join(TOP, scene), "--out", out, "--quiet", "--set", "output.vtu=false"]
            for s in base + default + extra:
                cmd += ["--set", s]
            print(" ".join(cmd), flush=True)
            subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if os.path.isdir(out):
            s, status = summary(out)
            if status == "completed" and math.isfinite(s.get(key, math.nan)):
                errors.append((name, s[key]))
    return errors


def cost_points(rows):
    """(wall time, error) per run; a run that broke is on no front (its error is of a part)."""
    return [(r["wall_seconds"], r["error"] if math.isfinite(r["error"]) and r["status"] == "completed" else math.inf)
            for r in rows]


def pareto(points, band=0.0):
    """Indices of the points no other point beats in wall time and in error by more than `band`
    (the ensemble's spread; 0: the plain Pareto front)."""
    front = []
    for i, (ti, ei) in enumerate(points):
        if not math.isfinite(ei):
            continue
        if not any(k != i and tk <= ti and ek < ei - band and (tk < ti or ek < ei) for k, (tk, ek) in enumerate(points)):
            front.append(i)
    return front


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--only")]
    only = [a.split("=", 1)[1] for a in sys.argv[1:] if a.startswith("--only=")]
    if not args:
        sys.exit(__doc__)
    root = args[0]
    figs = args[1] if len(args) > 1 else root
    os.makedirs(root, exist_ok=True)
    os.makedirs(figs, exist_ok=True)
    rows, bands = [], {}
    for case in CASES:
        if only and case not in only:
            continue
        rows += run_case(root, case, only)
        members = run_ensemble(root, case)
        default = next((r for r in rows if r["case"] == case and "(default)" in r["variant"]), None)
        errs = [e for _, e in members] + ([default["error"]] if default and math.isfinite(default["error"]) else [])
        bands[case] = (max(errs) - min(errs) if len(errs) > 1 else 0.0, members)
    with open(os.path.join(root, "accuracy_cost.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(root, "accuracy_cost.md"), "w") as f:
        for case in CASES:
            sel = [r for r in rows if r["case"] == case]
            if not sel:
                continue
            _, _, label, _, _ = CASES[case]
            band, members = bands.get(case, (0.0, []))
            front = set(pareto(cost_points(sel), band))
            f.write(f"\n**{case}** (error: {label})\n\nEnsemble of the default (PPE tolerance and solver only): "
                    + ", ".join(f"{n} {e:.3g}" for n, e in members)
                    + f"; band (max - min with the default) {band:.3g}.\n")
            f.write("\n| # | variant | group | status | error | wall [s] | steps | s / step | Pareto (within the band) |\n")
            f.write("|---|---|---|---|---|---|---|---|---|\n")
            for k, r in enumerate(sel):
                f.write(f"| {k + 1} | {r['variant']} | {r['group']} | {r['status']} | {r['error']:.3g} | {r['wall_seconds']:.1f} | "
                        f"{int(r['steps']) if math.isfinite(r['steps']) else '-'} | {r['seconds_per_step']:.4f} | "
                        f"{'yes' if k in front else ''} |\n")
    cases = [c for c in CASES if any(r["case"] == c for r in rows)]
    cols = 2 if len(cases) > 1 else 1
    rows_ = (len(cases) + cols - 1) // cols
    # Each point carries its row number (the "#" of accuracy_cost.md); the key beside the panel
    # names the variants, so labels of clustered points cannot overlap.
    fig, axes = plt.subplots(rows_, cols, figsize=(9.5 * cols, 5.0 * rows_), squeeze=False)
    for ax in axes.flat[len(cases):]:
        ax.set_visible(False)
    for ax, case in zip(axes.flat, cases):
        sel = [r for r in rows if r["case"] == case]
        number = {id(r): k + 1 for k, r in enumerate(sel)}
        groups = sorted({r["group"] for r in sel})
        for g, marker in zip(groups, "osD^v<>p*h"):
            pts = [r for r in sel if r["group"] == g]
            ax.scatter([r["wall_seconds"] for r in pts], [max(r["error"], 1e-12) if math.isfinite(r["error"]) else 1e3 for r in pts],
                       marker=marker, label=g, s=40)
            for r in pts:
                e = r["error"] if math.isfinite(r["error"]) else 1e3
                ax.annotate(str(number[id(r)]), (r["wall_seconds"], max(e, 1e-12)), fontsize=7, xytext=(3, 3),
                            textcoords="offset points")
        key = "\n".join(f"{number[id(r)]:2d}  {r['variant']}" + (" (broke)" if r["status"] == "broke" else "")
                         + (f"  {r['error']:.3g}" if math.isfinite(r["error"]) else "") for r in sel)
        ax.text(1.02, 1.0, key, transform=ax.transAxes, fontsize=7, va="top", ha="left", family="monospace")
        pts = cost_points(sel)
        band = bands.get(case, (0.0, []))[0]
        default = [r for r in sel if "(default)" in r["variant"] and math.isfinite(r["error"])]
        if band > 0.0 and default:  # the ensemble's spread, drawn where it was measured: the default
            e = default[0]["error"]
            ax.errorbar([default[0]["wall_seconds"]], [e], yerr=[[min(0.5 * band, 0.9 * e)], [0.5 * band]], fmt="none",
                        ecolor="k", lw=1.0, capsize=3, label=f"ensemble band {band:.2g}")
        front = sorted(pareto(pts, band), key=lambda k: pts[k][0])
        ax.plot([pts[k][0] for k in front], [max(pts[k][1], 1e-12) for k in front], "k-", lw=0.8,
                label="Pareto front (within the band)" if band > 0.0 else "Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel(CASES[case][2])
        ax.set_title(f"{case} (a broken run is drawn at error 1e3 if it has none)" if any(
            r["status"] == "broke" for r in sel) else case, fontsize=9)
        ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    out = os.path.join(figs, "accuracy_cost.png")
    fig.savefig(out, dpi=120)
    print("wrote", out, "and", os.path.join(root, "accuracy_cost.md"))


if __name__ == "__main__":
    main()
