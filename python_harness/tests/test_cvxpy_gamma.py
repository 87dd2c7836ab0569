"""The synthesis LMIs re-solved by an independent modelling stack (cvxpy, the plant rebuilt in
numpy in python_harness/benchmarks/synth_cvxpy.py) with two solvers, SCS (first order) and
Clarabel (interior point), give the gamma_opt of `cluster-lpv synth` on the same small grid and
the same bound R, S <= 1000 I: none more than 1e-3 below it, none more than 3e-3 above. cvxpy is a test dependency (scripts/setup.sh).
Until the bisection (src/lpv/synth.rs) this was a known gap: the minimum-gamma objective alone
gave 2.07647 against SCS 2.07083 and Clarabel 2.07114 (2.7e-3). Takes about a minute."""

from __future__ import annotations

import importlib.util
import json
import subprocess

import pytest

from repo import REPO

import cvxpy  # noqa: E402,F401  (a test dependency: scripts/setup.sh installs it)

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


@pytest.mark.parametrize("solver", ["SCS", "CLARABEL"])
def test_cvxpy_gives_the_same_gamma_on_a_small_grid(tmp_path, tool, solver):
    spec = importlib.util.spec_from_file_location("synth_cvxpy", REPO / "python_harness/benchmarks/synth_cvxpy.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    # the benchmark's first two points are (d = 1, theta_c = 0) and (d = 1, theta_c = 90 deg)
    # SCS stops at 3e-6 (the benchmark's 1e-7 took 3x as long for a gamma 3e-5 away: 2.07004
    # at 1e-7, 2.06998 at 1e-6, 2.07013 at 3e-6, measured in one run)
    status, gamma_cvx, secs, npts = mod.solve("lpv1", 2, solver, 1e3, shape_only=True, scs_eps=3e-6)
    assert npts == 2 and status in ("optimal", "optimal_inaccurate"), status
    d = tmp_path / "small.toml"
    d.write_text(DESIGN)
    out = tmp_path / "small.json"
    subprocess.run([str(tool), "synth", "--quick", "--design", str(d), "--out", str(out)], check=True, capture_output=True)
    art = json.loads(out.read_text())
    shape = next(p for p in art["controller"]["pairs"] if p["subsystem"] == "Shape")
    rel = (gamma_cvx - shape["gamma_opt"]) / shape["gamma_opt"]
    # ours is attained (its pair checked by eigenvalues on both points), so the true minimum is
    # at most ours: an independent solve may stop above it, never far below. Measured: SCS
    # +2.9e-5 at eps 3e-6 (2.07013 against 2.07007; +4e-4, 2.07083, with older versions); Clarabel +1.7e-3 (2.07351; it was 2.07114 in an earlier
    # run of the same versions: interior-point solves of this ill-conditioned problem stop at
    # different points above the optimum).
    assert -1e-3 < rel < 3e-3, (solver, gamma_cvx, shape["gamma_opt"], rel)
