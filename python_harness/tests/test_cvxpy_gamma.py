"""If cvxpy is installed (it is not a dependency: the test command does not install it), the
synthesis LMIs re-solved by an independent modelling stack (cvxpy + SCS, the plant rebuilt in
numpy in python_harness/benchmarks/synth_cvxpy.py) give the same gamma_opt as
`cluster-lpv synth` on the same small grid, to 1e-3 relative. Takes about a minute."""

from __future__ import annotations

import importlib.util
import json
import subprocess

import pytest

from repo import REPO

cvxpy = pytest.importorskip("cvxpy")

DESIGN = """
name = "LPV1_small"
description = "LPV1 on d = 1 m, theta_c in {0, 90} deg (the cvxpy cross-check)"
kind = "lpv"
[plant]
K = 20.0
[weights.W1]
n0 = { c0 = 10.0 }
p = { c0 = 0.01 }
[weights.W2]
n1 = { c0 = 0.5 }
p = { c0 = 200.0 }
[grid]
d_logspace = [0.0, 0.0, 1]
theta_c_deg = [0.0, 90.0, 90.0]
"""


@pytest.mark.xfail(
    strict=True,
    reason="known gap (issues 3 and 5): on this 2-point grid cvxpy/SCS gives 2.07083, cvxpy/Clarabel 2.07114 and "
    "cluster-lpv 2.07647 (2.7e-3 relative). The bounded LMI optimum is not determined to 1e-3 by any of them: "
    "cluster-lpv's own answer moves by 3e-3 with solver settings (equilibration off: 2.07007, which then fails "
    "the independent verification on the any-heading design) and is not monotone in the bound "
    "(R, S <= 1e3, 3e3, 1e4 I: 2.0765, 2.0686, 2.0708; cvxpy/Clarabel 2.0711, 2.0720, 2.0724), because the "
    "optimum's Lyapunov pair is unbounded (tests/lti_optimum.rs)",
)
def test_cvxpy_gives_the_same_gamma_on_a_small_grid(tmp_path, tool):
    spec = importlib.util.spec_from_file_location("synth_cvxpy", REPO / "python_harness/benchmarks/synth_cvxpy.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    # the benchmark's first two points are (d = 1, theta_c = 0) and (d = 1, theta_c = 90 deg)
    status, gamma_cvx, secs, npts = mod.solve("lpv1", 2, "SCS", 1e3, shape_only=True)
    assert npts == 2 and status in ("optimal", "optimal_inaccurate"), status
    d = tmp_path / "small.toml"
    d.write_text(DESIGN)
    out = tmp_path / "small.json"
    subprocess.run([str(tool), "synth", "--quick", "--design", str(d), "--out", str(out)], check=True, capture_output=True)
    art = json.loads(out.read_text())
    shape = next(p for p in art["controller"]["pairs"] if p["subsystem"] == "Shape")
    rel = abs(gamma_cvx - shape["gamma_opt"]) / shape["gamma_opt"]
    assert rel < 1e-3, (gamma_cvx, shape["gamma_opt"], rel)
