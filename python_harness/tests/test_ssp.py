"""The closed loop as an SSP package, checked by independent tools: fmpy reads and
schema-validates the SSD; DNV's libcosim runs the package (in a subprocess) and its trace of c.*
and v_cmd.* equals our native master's on the same package when our master transfers in
libcosim's (Jacobi) order, while our default feedthrough order differs by a measured amount
(the LPV schedule and the PI's feedthrough see the inputs one step later in libcosim); the fmpy
harness runs the package as the native master does; an SSD with the parameter values inline
reads the same."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cluster_lpv_harness import read_trace, run
from repo import REPO

CONTROLLERS = {"LPV2": "lpv2", "LPV2_any_heading": "lpv2-any-heading", "PI": "pi"}
VARS = [f"TwoRoverPlant.c.{c}" for c in ("xc", "yc", "theta_c", "d", "phi1", "phi2")]


@pytest.fixture(scope="module")
def packages(tool, tmp_path_factory):
    d = tmp_path_factory.mktemp("ssp")
    out = {}
    for name, preset in CONTROLLERS.items():
        p = d / f"paper_{preset}.ssp"
        subprocess.run([str(tool), "ssp", "--controller", str(REPO / "controllers" / f"{preset}.controller.json"), "--scenario", "paper", "--out", str(p)], check=True, capture_output=True)
        out[name] = p
    return out


def _native(tool, ssp: Path, out: Path, transfer: str):
    subprocess.run([str(tool), "cosim", "--ssp", str(ssp), "--transfer", transfer, "--out", str(out), "--quiet"], check=True, capture_output=True)
    return read_trace(out)


def test_fmpy_reads_and_validates_the_ssd(packages):
    from fmpy.ssp.ssd import read_ssd

    for name, p in packages.items():
        ssd = read_ssd(str(p), validate=True)
        assert [e.name for e in ssd.system.elements] == ["Reference_paper", f"ClusterLpv_{name}", "TwoRoverPlant"]
        assert len(ssd.system.connections) == (24 if "any_heading" in name else 18)


@pytest.mark.parametrize("name", sorted(CONTROLLERS))
def test_libcosim_runs_the_package_as_our_master_in_its_order(name, packages, tool, tmp_path):
    p = packages[name]
    ctrl = f"ClusterLpv_{name}"
    wanted = VARS + [f"{ctrl}.v_cmd.{r}" for r in ("x1", "y1", "theta1", "x2", "y2", "theta2")]
    out = tmp_path / "libcosim.csv"
    r = subprocess.run([sys.executable, str(Path(__file__).parent / "libcosim_runner.py"), str(p), str(out), "25000", *wanted], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    lc = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    jacobi = _native(tool, p, tmp_path / "jacobi.csv", "jacobi")
    feed = _native(tool, p, tmp_path / "feed.csv", "feedthrough")
    assert np.allclose(lc["time"], jacobi["time"][1:], atol=1e-12, rtol=0)
    worst_j, worst_f = 0.0, 0.0
    for w in wanted:
        col = w.split(".", 1)[1]
        ours = jacobi[col][1:]
        scale = max(1.0, float(np.max(np.abs(ours))))
        worst_j = max(worst_j, float(np.max(np.abs(lc[w] - ours))) / scale)
        worst_f = max(worst_f, float(np.max(np.abs(feed[col][1:] - ours))) / scale)
    print(f"{name}: libcosim vs native (Jacobi) {worst_j:.2e}; native feedthrough vs Jacobi {worst_f:.2e}")
    assert worst_j < 1e-9, f"libcosim and our master in the same order differ by {worst_j:.3e}"
    assert worst_f > 1e-6, "the transfer order should matter here"


def test_the_harness_runs_the_package_as_the_native_master(packages, tool, tmp_path):
    p = packages["LPV2_any_heading"]
    ours = run(p).trace
    native = _native(tool, p, tmp_path / "n.csv", "feedthrough")
    assert ours.dtype.names == native.dtype.names
    assert np.array_equal(ours, native)


def test_inline_parameter_values_read_the_same(packages, tmp_path):
    import zipfile

    unpacked = tmp_path / "inline"
    with zipfile.ZipFile(packages["PI"]) as z:
        z.extractall(unpacked)
    ssd = (unpacked / "SystemStructure.ssd").read_text()
    # every parameter binding's .ssv moved into the SSD, the files removed
    def inline(m):
        src = m.group(1)
        body = (unpacked / src).read_text().split("?>", 1)[1]
        (unpacked / src).unlink()
        return f"<ssd:ParameterBinding><ssd:ParameterValues>{body}</ssd:ParameterValues></ssd:ParameterBinding>"

    ssd2 = re.sub(r'<ssd:ParameterBinding source="([^"]+)"/>', inline, ssd)
    assert ssd2 != ssd and "source=\"resources/TwoRoverPlant.ssv\"" not in ssd2
    (unpacked / "SystemStructure.ssd").write_text(ssd2)
    a, b = run(unpacked).trace, run(packages["PI"]).trace
    assert np.array_equal(a, b)
