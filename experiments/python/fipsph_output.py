"""Readers for fipsph output: diagnostics.csv, the .pvd series and VTU frames.

Used by the plot scripts in experiments/. Only numpy is needed (Debian: python3-numpy, which
python3-matplotlib pulls in). Run the scripts with /usr/bin/python3 (Debian's Python).
"""
import csv
import os
import re
import struct

import numpy as np

_VTK_TYPES = {"Float64": "<f8", "Float32": "<f4", "Int32": "<i4", "Int64": "<i8", "UInt8": "u1"}


def read_diagnostics(run_dir):
    """diagnostics.csv as a dict of column name -> numpy array."""
    with open(os.path.join(run_dir, "diagnostics.csv")) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array([[float(v) for v in r] for r in rows[1:]])
    if data.size == 0:
        data = np.zeros((0, len(header)))
    return {name: data[:, k] for k, name in enumerate(header)}


def read_series(run_dir):
    """[(time, path of the frame)] from the run's .pvd file."""
    pvd = [f for f in os.listdir(run_dir) if f.endswith(".pvd")][0]
    text = open(os.path.join(run_dir, pvd)).read()
    return [(float(t), os.path.join(run_dir, f))
            for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)]


def read_vtu(path):
    """A frame as a dict: 'points' (N x 3) and every point-data array by name."""
    raw = open(path, "rb").read()
    start = raw.index(b"<AppendedData")
    base = raw.index(b"_", start) + 1
    header = raw[:start].decode()
    out = {}
    for m in re.finditer(r"<DataArray([^>]*)>", header):
        attrs = m.group(1)
        if 'format="appended"' not in attrs:
            continue
        name = re.search(r'Name="([^"]*)"', attrs).group(1)
        dtype = _VTK_TYPES[re.search(r'type="([^"]*)"', attrs).group(1)]
        offset = int(re.search(r'offset="(\d+)"', attrs).group(1))
        ncomp = int((re.search(r'NumberOfComponents="(\d+)"', attrs) or [None, "1"])[1])
        nbytes = struct.unpack("<Q", raw[base + offset:base + offset + 8])[0]
        values = np.frombuffer(raw[base + offset + 8:base + offset + 8 + nbytes], dtype=dtype)
        out["points" if name == "Points" else name] = values.reshape(-1, ncomp) if ncomp > 1 else values
    return out


def frame_at(run_dir, time):
    """The frame whose time is closest to `time` [s]: (its time, its arrays)."""
    series = read_series(run_dir)
    t, path = min(series, key=lambda e: abs(e[0] - time))
    return t, read_vtu(path)


def read_manifest(run_dir):
    """(status, reason, summary) of a run's manifest.yaml, without PyYAML: status is
    'completed', 'broke', 'failed' or 'running'; summary maps each key of its summary block
    to a float (.nan and .inf included) where the value is a number."""
    status, reason, summary, inside = "unknown", "", {}, False
    for line in open(os.path.join(run_dir, "manifest.yaml")):
        if line.startswith("status:"):
            status = line.split(":", 1)[1].strip().strip('"')
        elif line.startswith("reason:"):
            reason = line.split(":", 1)[1].strip().strip('"')
        elif line.startswith("summary:"):
            inside = True
        elif inside:
            m = re.match(r'\s+"([^"]+)":\s*(.*)', line)
            if not m:
                inside = False
                continue
            v = m.group(2).strip()
            try:
                summary[m.group(1)] = float({".nan": "nan", ".inf": "inf", "-.inf": "-inf"}.get(v, v))
            except ValueError:
                pass
    return status, reason, summary


def save_figure(fig, path, dpi=120):
    """Lays out, writes and closes a matplotlib figure, and says where it went."""
    import matplotlib.pyplot as plt
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    print("wrote", path)
