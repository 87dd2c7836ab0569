"""Traces as numpy structured arrays, read from and written to CSV (the format the Rust
master writes: a header row of variable names, then one row per communication point)."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np


def read_trace(path: str | Path) -> np.ndarray:
    """Reads a trace CSV into a structured array whose fields are the column names."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no trace at {path}")
    with path.open(newline="") as f:
        header = next(csv.reader(f))
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[1] != len(header):
        raise ValueError(f"{path}: {data.shape[1]} columns of data, {len(header)} names in the header")
    out = np.empty(data.shape[0], dtype=[(h, "f8") for h in header])
    for j, h in enumerate(header):
        out[h] = data[:, j]
    return out


def write_trace(trace: np.ndarray, path: str | Path) -> None:
    """Writes a structured array as CSV (repr of each float: round-trips exactly)."""
    names = trace.dtype.names
    with Path(path).open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        for row in trace:
            w.writerow([repr(float(row[n])) for n in names])
