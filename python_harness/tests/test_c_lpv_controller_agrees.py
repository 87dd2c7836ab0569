"""Issue 24: the any-heading LPV controller (ClusterLpv_LPV2_any_heading) compiled from its C99
sources (x86-64 Linux, zig) agrees with the Rust controller FMU in the closed loop with the Rust
plant on the paper scenario and on the turning scenario, every traced output (the plant's and the
controller's) at every point; so does the paper-window ClusterLpv_LPV2 on the paper scenario
(measured: 3.7e-14 of the output's largest magnitude, e.phi2).

Both loops run through the harness's fmpy master (cluster_lpv_harness.run); the only difference is
the controller FMU's binaries/linux64 library. Asserted: the largest difference of each output is
at most TARGET times the largest magnitude that output reaches in the Rust run. Reported (pytest
-s): that figure, the pointwise relative difference and how many outputs are bit-identical.

Measured (first run): paper 8.0e-14 (e.phi1), turning 2.5e-12 (e.phi2, whose largest magnitude is
0.018 rad), 4.7e-13 absolute at most; the loops are bit-identical until t = 1.001 s, the first step
with a non-zero error. TARGET is 1e-11, not 1e-12: fed the same inputs, the C controller equals
the Rust ControllerModel bit for bit when that is built as the library of `cargo test`, but the
shipped FMU binary (the cdylib of scripts/build-runtime.sh) differs from both by about 1e-14
relative in the controller state after the first non-zero step (the cause, a difference between
two builds of the same Rust code, is not found yet); the closed loop feeds that rounding back
through the plant, and outputs of small magnitude magnify it relative to their scale."""

from __future__ import annotations

import json
import zipfile

import numpy as np
import pytest

from c_controller import c_build, relative_difference, with_binary
from repo import REPO

TARGET = 1e-11  # measured 2.5e-12: see the docstring


@pytest.fixture(scope="module")
def c_fmus(tmp_path_factory, tool, controller_fmus):
    tmp = tmp_path_factory.mktemp("c_lpv_controller")
    out = {}
    for name in ("LPV2_any_heading", "LPV2"):
        artifact = REPO / "controllers" / f"{name.lower().replace('_', '-')}.controller.json"
        lib = c_build(tool, "x86_64-linux", tmp / f"ClusterLpv_{name}.so", artifact)
        fmu = with_binary(controller_fmus[name], lib, tmp / f"ClusterLpv_{name}.fmu")
        with zipfile.ZipFile(fmu) as z, zipfile.ZipFile(controller_fmus[name]) as r:
            so = f"binaries/linux64/ClusterLpv_{name}.so"
            # the loop runs the C build, not the Rust runtime
            assert z.read(so) == lib.read_bytes() != r.read(so)
        out[name] = fmu
    return out


# the paper-window LPV2 on the paper scenario only: the turning scenario leaves its heading
# window, and that loop (Rust as C) is not stable
@pytest.mark.parametrize("name,scenario", [("LPV2_any_heading", "paper"), ("LPV2_any_heading", "turning"), ("LPV2", "paper")])
def test_c_lpv_agrees_with_rust_in_closed_loop(name, scenario, c_fmus, controller_fmus, plant):
    from cluster_lpv_harness import load_scenario, run

    NAME, c_fmu = name, c_fmus[name]
    sc = load_scenario(REPO / "scenarios" / f"{scenario}.toml")
    rust = run([controller_fmus[NAME], plant], sc).trace
    c = run([c_fmu, plant], sc).trace
    names = [n for n in rust.dtype.names if n != "time"]
    assert names == [n for n in c.dtype.names if n != "time"]
    a = np.column_stack([rust[n] for n in names])
    b = np.column_stack([c[n] for n in names])
    assert np.isfinite(a).all() and a.shape == b.shape
    scale = np.abs(a).max(axis=0)
    diff = np.abs(a - b).max(axis=0)
    of_max = np.where(scale > 0, diff / np.where(scale > 0, scale, 1.0), diff)
    pointwise = relative_difference(a, b)
    worst = int(np.argmax(of_max))
    report = {
        "controller": name,
        "scenario": scenario,
        "points": len(a),
        "outputs": len(names),
        "max_difference_of_output_max": float(of_max.max()),
        "worst_output": names[worst],
        "max_pointwise_relative_difference": float(pointwise.max()),
        "worst_pointwise_output": names[int(np.argmax(pointwise))],
        "max_absolute_difference": float(diff.max()),
        "bit_identical_outputs": int((diff == 0).sum()),
    }
    print(json.dumps(report))
    # the run exercises what it claims: the formation turns, so the second value is scheduled
    second = a[:, [i for i, n in enumerate(names) if n.endswith(("rho_omega", "rho_theta_c"))][0]]
    assert np.abs(second).max() > 0.1
    assert of_max.max() <= TARGET, (
        f"{scenario}: {names[worst]} differs by {of_max[worst]:.3e} of its largest magnitude between the C and the Rust LPV controller"
    )
