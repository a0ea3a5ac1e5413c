#!/usr/bin/python3
"""Checks the installed Python reader (fipsph_output) on a real run folder.

usage: check_python_reader.py RUN_DIR MODULE_DIR

MODULE_DIR is where `cmake --install` put fipsph_output.py; the module must be imported from
there (not from the source tree). References: the run's own files, read independently:
diagnostics.csv has one row per step (step = 1, 2, ...), times increasing, as many rows as the
manifest's summary says steps; the manifest's status is completed; every frame of the .pvd
series exists, and each holds as many points as every per-point array has values, with finite
coordinates. Exit 0 when all hold, 1 otherwise (every failure is printed).
"""
import csv
import math
import os
import sys


def main():
    run_dir, module_dir = sys.argv[1], os.path.realpath(sys.argv[2])
    sys.path.insert(0, module_dir)
    import fipsph_output as fo

    failures = []

    def check(ok, what):
        if not ok:
            failures.append(what)

    where = os.path.realpath(os.path.dirname(fo.__file__))
    check(where == module_dir, f"fipsph_output imported from {where}, not the installed {module_dir}")

    d = fo.read_diagnostics(run_dir)
    with open(os.path.join(run_dir, "diagnostics.csv")) as f:
        rows = list(csv.reader(f))
    check(list(d.keys()) == rows[0], "read_diagnostics: columns differ from the file's header")
    n = len(rows) - 1
    check(all(len(v) == n for v in d.values()), "read_diagnostics: a column has not one value per row")
    check(n > 0 and list(d["step"]) == list(range(1, n + 1)), "read_diagnostics: steps are not 1..n")
    check(all(b > a for a, b in zip(d["time"], d["time"][1:])), "read_diagnostics: times do not increase")
    check(all(float(rows[1 + k][rows[0].index("time")]) == d["time"][k] for k in range(n)),
          "read_diagnostics: a time differs from the file's text")

    status, reason, summary = fo.read_manifest(run_dir)
    check(status == "completed", f"read_manifest: status {status!r} ({reason})")
    check(summary.get("steps") == n, f"read_manifest: steps {summary.get('steps')} against {n} rows")
    check(summary.get("simulated_time", 0.0) > 0.0, "read_manifest: no simulated_time")

    series = fo.read_series(run_dir)
    check(len(series) >= 2, f"read_series: {len(series)} frames")
    check(all(b[0] > a[0] for a, b in zip(series, series[1:])), "read_series: frame times do not increase")
    for t, path in series:
        check(os.path.isfile(path), f"read_series: {path} does not exist")
        frame = fo.read_vtu(path)
        pts = frame["points"]
        check(pts.ndim == 2 and pts.shape[1] == 3 and pts.shape[0] > 0, f"read_vtu {path}: points shape {pts.shape}")
        check(all(math.isfinite(float(x)) for x in pts.ravel()), f"read_vtu {path}: a coordinate is not finite")
        for name, values in frame.items():
            check(len(values) == pts.shape[0], f"read_vtu {path}: {name} has {len(values)} values for {pts.shape[0]} points")
    t_last, last = fo.frame_at(run_dir, series[-1][0] + 1.0)
    check(t_last == series[-1][0] and last["points"].shape == fo.read_vtu(series[-1][1])["points"].shape,
          "frame_at: not the last frame for a time past the end")

    for f in failures:
        print("FAIL:", f)
    print(f"python reader: {n} diagnostics rows, {len(series)} frames, {len(failures)} failures ({fo.__file__})")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
