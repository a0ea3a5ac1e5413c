#!/usr/bin/python3
"""The README's figure is current: `fipsph ablate` on the built-in drop (what ./quickstart.sh run
runs) gives the numbers of docs/figures/quickstart_ablation.csv, the table the committed figure
was drawn from.

usage: quickstart_figure_current.py FIPSPH SOURCE_DIR WORK_DIR

Every column but the wall times must agree to 1e-9 relative (the runs are deterministic; the
margin is for printing). On a difference it names the column and gives the command that
regenerates the figure and its table. Exit 0 when current, 1 otherwise.
"""
import csv
import math
import os
import shutil
import subprocess
import sys

TIMING = {"seconds_per_step"}
REGENERATE = ("./build/fipsph ablate --out runs/quickstart && /usr/bin/python3 experiments/ablation/plot_ablation.py "
              "runs/quickstart docs/figures/quickstart_ablation.png && cp runs/quickstart/ablation.csv "
              "docs/figures/quickstart_ablation.csv")


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def same(a, b):
    try:
        x, y = float(a), float(b)
    except ValueError:
        return a == b
    if math.isnan(x) or math.isnan(y):
        return math.isnan(x) and math.isnan(y)
    return abs(x - y) <= 1e-9 * max(abs(x), abs(y)) or x == y


def main():
    fipsph, src, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.dirname(os.path.abspath(work)), exist_ok=True)
    subprocess.run([fipsph, "ablate", "--out", work, "--quiet"], check=True, stdout=subprocess.DEVNULL)
    now = rows(os.path.join(work, "ablation.csv"))
    committed = rows(os.path.join(src, "docs", "figures", "quickstart_ablation.csv"))
    problems = []
    if [r["model"] for r in now] != [r["model"] for r in committed]:
        problems.append(f"treatments {[r['model'] for r in now]} against {[r['model'] for r in committed]}")
    for r, c in zip(now, committed):
        if set(r) != set(c):
            problems.append(f"{r['model']}: columns differ ({sorted(set(r) ^ set(c))})")
            continue
        for k in r:
            if k not in TIMING and not same(r[k], c[k]):
                problems.append(f"{r['model']}: {k} = {r[k]} now, {c[k]} in the committed table")
    if not os.path.isfile(os.path.join(src, "docs", "figures", "quickstart_ablation.png")):
        problems.append("docs/figures/quickstart_ablation.png is missing")
    for p in problems:
        print("DIFFERS:", p)
    if problems:
        print("the README's figure is not current; regenerate it with:\n  " + REGENERATE)
        return 1
    print(f"the README's figure is current ({len(now)} treatments, every column but the wall times)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
