"""The three-rover PI (ClusterLpv_PI3) with ThreeRoverPlant on the triangle scenario, FMI 2.0 and
3.0, through the fmpy master: the trace equals the native master's bit for bit (`cluster-lpv
cosim`), and agrees with the independent numpy loop of cluster_lpv_reference.pi3_loop (its own
kinematics, plant step and gains rule; no number of the Rust side), to rounding."""

from __future__ import annotations

import subprocess
import tomllib

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from cluster_lpv_harness import fmu_path, read_trace, run
from cluster_lpv_reference import cluster3, pi3_loop
from repo import REPO

SCENARIO = REPO / "scenarios/triangle.toml"


@pytest.fixture(scope="module")
def reference():
    sc = tomllib.loads(SCENARIO.read_text())
    c0 = [sc["parameters"][f"c0.{n}"] for n in cluster3.NAMES_C]
    return pi3_loop.simulate(sc["signals"], c0, sc["stop_time"], sc["step"])


@pytest.mark.parametrize("suffix", ["", "-fmi3"])
def test_fmpy_equals_native_and_the_numpy_reference(tool, tmp_path, reference, suffix):
    fmus = [fmu_path(f"ClusterLpv_PI3{suffix}"), fmu_path(f"ThreeRoverPlant{suffix}")]
    for f in fmus:
        assert validate_fmu(str(f)) == [], f
    ours = run(fmus, SCENARIO).trace
    out = tmp_path / "native.csv"
    subprocess.run([str(tool), "cosim", "--fmu", str(fmus[0]), "--fmu", str(fmus[1]), "--scenario", str(SCENARIO), "--out", str(out), "--quiet"], check=True, capture_output=True)
    native = read_trace(out)
    assert native.dtype.names == ours.dtype.names
    for c in native.dtype.names:
        assert np.array_equal(native[c], ours[c]), (c, float(np.abs(native[c] - ours[c]).max()))
    t, c, e, u = reference
    assert np.allclose(ours["time"], t, rtol=0, atol=1e-12)
    for k, n in enumerate(cluster3.NAMES_C):
        assert np.abs(ours[f"c.{n}"] - c[:, k]).max() < 1e-9, n
        assert np.abs(ours[f"e.{n}"] - e[:, k]).max() < 1e-9, n
    for k, n in enumerate(["x1", "y1", "theta1", "x2", "y2", "theta2", "x3", "y3", "theta3"]):
        assert np.abs(ours[f"v_cmd.{n}"] - u[:, k]).max() < 1e-9, n
    assert not ours["out_of_design"].any()
