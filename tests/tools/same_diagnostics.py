#!/usr/bin/env python3
"""Behaviour lock for refactoring: are two sets of runs the same, column by column?

A refactoring that must not change behaviour is checked by running the test suite before and
after and comparing every run's diagnostics.csv: every column except the wall-time ones
(names ending in `_seconds`) must be identical as text, i.e. bitwise (the CSV writes doubles
with 17 significant digits, docs/output.md).

  same_diagnostics.py record BUILD/test-output BASELINE   # copy each run's diagnostics.csv
  same_diagnostics.py compare BASELINE BUILD/test-output  # exit 0: identical; 1: not
  same_diagnostics.py compare --allow-added-columns BASELINE BUILD/test-output
                                                          # new columns (a new diagnostic) are
                                                          # listed but not a difference
  same_diagnostics.py same-run RUN_A RUN_B                # two run folders: diagnostics,
                                                          # every frame (bytes) and the .pvd

`record` only creates BASELINE (it refuses a folder that exists: never overwrite a baseline).
`compare` lists, per run, the columns that differ with the first step where they do, the runs
missing on either side, and a one-line verdict. Unfinished runs (`*.partial-*`) are skipped.
Standard library only.
"""
import csv
import os
import shutil
import sys


def runs(folder):
    """Run name -> path of its diagnostics.csv, for the finished runs directly under folder."""
    found = {}
    for name in sorted(os.listdir(folder)):
        path = os.path.join(folder, name, "diagnostics.csv")
        if ".partial-" not in name and os.path.isfile(path):
            found[name] = path
    return found


def is_timing(column):
    return column.endswith("_seconds")


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return [], []
    return rows[0], rows[1:]


def compare_run(base_path, new_path, allow_added=False):
    """List of human-readable differences (empty: identical outside the timing columns)."""
    bh, brows = read(base_path)
    nh, nrows = read(new_path)
    problems = []
    bcols = [c for c in bh if not is_timing(c)]
    ncols = [c for c in nh if not is_timing(c)]
    if bcols != ncols:
        missing = [c for c in bcols if c not in ncols]
        added = [c for c in ncols if c not in bcols]
        if missing or not allow_added or [c for c in ncols if c in bcols] != bcols:
            problems.append(f"columns differ (missing {missing}, added {added})")
    if len(brows) != len(nrows):
        problems.append(f"{len(brows)} rows before, {len(nrows)} after")
    for c in bcols:
        if c not in nh:
            continue
        bi, ni = bh.index(c), nh.index(c)
        for r, (b, n) in enumerate(zip(brows, nrows)):
            if b[bi] != n[ni]:
                step = b[0] if b else r
                problems.append(f"{c}: first differs at row {r} (step {step}): {b[bi]} -> {n[ni]}")
                break
    return problems


def record(source, dest):
    if os.path.exists(dest):
        sys.exit(f"same_diagnostics: '{dest}' exists; a baseline is never overwritten "
                 "(choose a new folder)")
    found = runs(source)
    if not found:
        sys.exit(f"same_diagnostics: no finished run with a diagnostics.csv under '{source}'")
    for name, path in found.items():
        os.makedirs(os.path.join(dest, name))
        shutil.copy2(path, os.path.join(dest, name, "diagnostics.csv"))
    print(f"recorded {len(found)} runs into {dest}")
    return 0


def compare(base, new, allow_added=False):
    b, n = runs(base), runs(new)
    if not b:
        sys.exit(f"same_diagnostics: no baseline runs under '{base}'")
    different = identical = 0
    for name in sorted(set(b) | set(n)):
        if name not in n:
            print(f"MISSING  {name} (in the baseline, not in {new})")
            different += 1
        elif name not in b:
            print(f"NEW      {name} (not in the baseline; not compared)")
        elif problems := compare_run(b[name], n[name], allow_added):
            different += 1
            print(f"DIFFERS  {name}")
            for p in problems:
                print(f"         {p}")
        else:
            identical += 1
            print(f"same     {name}")
    print(f"{identical} of {len(b)} baseline runs identical outside the timing columns")
    return 1 if different else 0


def same_run(a, b):
    """Two run folders (e.g. a resumed run and the uninterrupted one): the same diagnostics
    outside the timing columns, the same frame files byte for byte, the same .pvd series."""
    problems = compare_run(os.path.join(a, "diagnostics.csv"), os.path.join(b, "diagnostics.csv"))
    def frames(run):
        folder = os.path.join(run, "frames")
        return sorted(os.listdir(folder)) if os.path.isdir(folder) else []
    fa, fb = frames(a), frames(b)
    if fa != fb:
        problems.append(f"frames differ: {len(fa)} in {a}, {len(fb)} in {b}")
    for name in sorted(set(fa) & set(fb)):
        with open(os.path.join(a, "frames", name), "rb") as x, open(os.path.join(b, "frames", name), "rb") as y:
            if x.read() != y.read():
                problems.append(f"frame {name} differs")
    pa = sorted(f for f in os.listdir(a) if f.endswith(".pvd"))
    pb = sorted(f for f in os.listdir(b) if f.endswith(".pvd"))
    if pa != pb:
        problems.append(f"series differ: {pa} / {pb}")
    for name in sorted(set(pa) & set(pb)):
        with open(os.path.join(a, name)) as x, open(os.path.join(b, name)) as y:
            if x.read() != y.read():
                problems.append(f"series {name} differs")
    for p in problems:
        print(f"DIFFERS  {p}")
    rows = len(read(os.path.join(a, "diagnostics.csv"))[1])
    print(f"{'same' if not problems else 'NOT the same'}: {a} and {b} ({rows} rows, {len(fa)} frames)")
    return 1 if problems else 0


def main(argv):
    allow_added = "--allow-added-columns" in argv
    argv = [a for a in argv if a != "--allow-added-columns"]
    if allow_added and (len(argv) < 2 or argv[1] != "compare"):
        sys.exit("same_diagnostics: --allow-added-columns goes with compare only")
    if len(argv) != 4 or argv[1] not in ("record", "compare", "same-run"):
        sys.exit(__doc__)
    if argv[1] == "same-run":
        return same_run(argv[2], argv[3])
    return record(argv[2], argv[3]) if argv[1] == "record" else compare(argv[2], argv[3], allow_added)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
