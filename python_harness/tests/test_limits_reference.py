"""Claim (docs/limits.md): under the rovers' limits the controller FMUs make their command fit
(prioritised or directional allocation, with acceleration limits the move from the last command)
and keep their state consistent with it (back-calculation, the designed model-recovery
compensator) exactly as documented: the fmpy co-simulation equals the independent reference
model's sampled-data loop (python_harness/reference/limits.py, numpy/scipy written from the
documented equations; computed here, nothing stored) to rounding.

The paper's scenario (its first 19 s at h = 1 ms: every event of it, see STOP) with
v_max_translation = 1 m/s and v_max_rotation = 2 rad/s on both FMUs (plant and controller), the
controller's rho_tolerance = 0 (K(rho) at the measured rho every step, as the reference).
Measured (over the whole 25 s, 25,001 communication points, before the test was cut to 19 s;
`pytest -s -n 0` prints each case's figures), maximum absolute difference (values up to 5.3 m, 2
m/s; the controller's own command up to 27 m/s); the scales also divided by 1 + their
sensitivity (below):

| case | c, e | v, v_cmd | command_scale_* | / (1 + sensitivity) |
| --- | --- | --- | --- | --- |
| LPV2 any heading limited, anti_windup 0 | 6.1e-13 | 1.8e-12 | 1.5e-9 (sensitivity 1.3e7) | 8.5e-13 |
| anti_windup 1 (back-calculation) | 6.1e-13 | 3.2e-12 | 1.9e-8 (1.7e8) | 8.1e-13 |
| anti_windup 2 (designed compensator) | 3.0e-13 | 2.0e-12 | 1.7e-9 (1.5e7) | 9.8e-13 |
| anti_windup 2, allocation 2 (directional) | 3.1e-13 | 2.1e-12 | 2.0e-12 | 1.0e-12 |
| PI, anti_windup 1 | 1.3e-13 | 1.3e-13 | 3.6e-10 (3.2e6) | 6.4e-14 |
| anti_windup 2, a_max 2 m/s2 and 4 rad/s2 | 3.1e-13 | 1.7e-12 | 1.5e-10 (2.2e2) | 2.0e-12 |

So the tolerance 1e-9 (absolute) has a margin of 300 over the worst figure, while anything but
rounding shows far above it: at the default rho_tolerance 1e-4 (K(rho) kept while rho moves less)
the anti_windup 2 case differs by 4.1e-6 in c and 3.2e-5 in v_cmd, and the three anti-windup
modes differ from each other by 0.99 to 2.35 m. The command_scale outputs are compared within
`1e-9 (1 + sensitivity)`: where a part's binding channel sits on a face the previous part put it
on, the factor is (room left, known to rounding) / (the part's component there), so where that
component is tiny the factor is ill-conditioned while the command is not (t = 10.074 s with
anti_windup 1: the pose part's x1 component is 5.9e-9 m/s on x1 = 1 m/s, the FMU's factor
1.9e-8 and the reference's 0, the commands equal to 3e-13); the reference computes the
sensitivity, 1/|that component|.

Time, measured on a busy 2-core machine: each case 3-5 s through fmpy and 20-60 s for the
reference (in two worker processes, single-threaded BLAS: OpenBLAS's threads made scipy's
30 x 30 expm a hundred times slower there); the whole file 2 min 16 s at 25 s (the reference's time is proportional to the horizon).
"""

from __future__ import annotations

import multiprocessing
import os
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

from cluster_lpv_harness import fmu_path, load_scenario, parse_scenario, run
from cluster_lpv_reference import limits as L
from cluster_lpv_reference.closed_loop import CLUSTER, ROBOT
from repo import REPO

from conftest import artifact_path

PAPER = REPO / "scenarios/paper.toml"
SPEED = L.Limits(v_max_translation=1.0, v_max_rotation=2.0)
ACCEL = L.Limits(v_max_translation=1.0, v_max_rotation=2.0, a_max_translation=2.0, a_max_rotation=4.0)
LIMITED = "LPV2_any_heading_limited"
# id -> (controller, anti_windup, allocation, limits)
CASES = {
    "lpv2-aw0": (LIMITED, 0, 1, SPEED),
    "lpv2-aw1": (LIMITED, 1, 1, SPEED),
    "lpv2-aw2": (LIMITED, 2, 1, SPEED),
    "lpv2-aw2-directional": (LIMITED, 2, 2, SPEED),
    "pi-aw1": ("PI", 1, 1, SPEED),
    "lpv2-aw2-accel": (LIMITED, 2, 1, ACCEL),
}
TOL = 1e-9
# The paper scenario up to 19 s: every event of it (the heading pulses at 1 s and 15 s, 3 s wide,
# the d step at 10 s) and the second pulse's return, at d = 5 m where the limits cut hardest; the
# last 6 s (settling at rest) add reference time, not a new situation.
STOP = 19.0


@pytest.fixture(scope="module")
def references():
    """Every case's reference loop, computed in two worker processes while the tests run the
    FMUs (BLAS single-threaded in the workers: set before they import numpy)."""
    keys = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
    saved = {k: os.environ.get(k) for k in keys}
    os.environ.update({k: "1" for k in keys})
    try:
        pool = ProcessPoolExecutor(max_workers=2, mp_context=multiprocessing.get_context("spawn"))
        futures = {
            cid: pool.submit(L.run_case, str(artifact_path(ctrl)), str(PAPER), lim, alloc, aw, t_stop=STOP)
            for cid, (ctrl, aw, alloc, lim) in CASES.items()
        }
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
    yield futures
    pool.shutdown(cancel_futures=True)


@pytest.fixture(scope="module")
def fmu_traces(plant):
    """Each case's fmpy co-simulation, run once."""
    done = {}

    def get(case):
        if case not in done:
            done[case] = fmu_trace(plant, *CASES[case])
        return done[case]

    return get


def fmu_trace(plant, ctrl, aw, alloc, lim):
    sc = load_scenario(PAPER)
    sc.stop_time = STOP
    sc.parameters.update(lim.parameters())
    sc.parameters.update({"anti_windup": aw, "allocation": alloc})
    if ctrl != "PI":
        sc.parameters["rho_tolerance"] = 0.0
    return run([fmu_path(f"ClusterLpv_{ctrl}"), plant], sc).trace


@pytest.mark.parametrize("case", list(CASES))
def test_fmu_equals_the_sampled_reference_under_limits(references, fmu_traces, case):
    ctrl, aw, alloc, lim = CASES[case]
    tr = fmu_traces(case)
    ref = references[case].result()
    assert len(tr) == len(ref["time"]) == round(STOP / 1e-3) + 1
    assert np.allclose(tr["time"], ref["time"], atol=1e-9)
    worst = {}
    for group, names in (("c", CLUSTER), ("e", CLUSTER), ("v", ROBOT), ("v_cmd", ROBOT)):
        for n in names:
            col = f"{group}.{n}"
            err = np.abs(tr[col] - ref[col])
            k = int(np.argmax(err))
            assert err[k] <= TOL, f"{case} {col}: {err[k]:.3e} at t = {ref['time'][k]:.3f}"
            worst[group] = max(worst.get(group, 0.0), float(err[k]))
    scaled = {}
    for part in ("shape", "pose"):
        col = f"command_scale_{part}"
        err = np.abs(tr[col] - ref[col])
        bound = TOL * (1.0 + ref[f"sensitivity_{part}"])
        k = int(np.argmax(err / bound))
        scaled[part] = (float(err.max()), float((err / (1.0 + ref[f"sensitivity_{part}"])).max()))
        assert err[k] <= bound[k], f"{case} {col}: {err[k]:.3e} at t = {ref['time'][k]:.3f} (sensitivity {ref[f'sensitivity_{part}'][k]:.3e})"
    print(f"{case}: c, e {max(worst['c'], worst['e']):.1e}; v, v_cmd {max(worst['v'], worst['v_cmd']):.1e}; "
          f"command_scale {max(x[0] for x in scaled.values()):.1e}, / (1 + sensitivity) {max(x[1] for x in scaled.values()):.1e}")
    # the FMU's command fits at every output (docs/limits.md: checked at every output)
    u = np.column_stack([tr[f"v_cmd.{n}"] for n in ROBOT])
    assert np.all(np.abs(u) <= lim.speed), f"{case}: a command beyond the speed limits"
    if lim.limits_acceleration:
        step = np.abs(np.diff(u, axis=0)) / (lim.acceleration * 1e-3)
        assert step.max() <= 1 + 1e-9, f"{case}: a command change beyond a_max h ({step.max()})"
    # the limits mattered: the controller's own command is far outside them, and cut
    u_c = np.column_stack([ref[f"u_c.{n}"] for n in ROBOT])
    assert np.abs(u_c).max() > 2.0 and tr["command_scale_pose"].min() < 0.5, case
    assert np.abs(ref["c.theta_c"]).max() > 1.4 and ref["c.d"].max() > 4.5, f"{case}: the loop moved"
    if aw == 2:
        assert np.abs(ref["xi"]).max() > 0.1, f"{case}: the compensator's deviation was exercised"


def test_the_anti_windup_modes_are_told_apart(references):
    """The comparison discriminates: the three modes' references differ by far more than TOL."""
    refs = {aw: references[f"lpv2-aw{aw}"].result() for aw in (0, 1, 2)}
    for a, b in ((0, 1), (0, 2), (1, 2)):
        diff = max(float(np.abs(refs[a][f"c.{n}"] - refs[b][f"c.{n}"]).max()) for n in CLUSTER)
        assert diff > 1e6 * TOL, (a, b, diff)


# What docs/limits.md says of the acceleration limits, on the FMUs' own traces.


def test_the_plants_acceleration_limit_acts_only_through_the_inner_loops_lag(fmu_traces):
    """docs/limits.md: the command ramps no faster than a_max h per step; with it held over
    each step the inner loop lags the ramp by about (a_max/K)(1 + K h/2), so the plant's demand
    K |v_cmd - v| reaches a little over a_max at step starts (measured 1.018 a_max at h = 1 ms,
    6682 of 25001 steps), never the hundreds of a_max of an unaware controller's steps."""
    tr = fmu_traces("lpv2-aw2-accel")
    u = np.column_stack([tr[f"v_cmd.{n}"] for n in ROBOT])
    v = np.column_stack([tr[f"v.{n}"] for n in ROBOT])
    demanded = 20.0 * np.abs(u - v) / ACCEL.acceleration  # the plant's K = 20
    assert demanded.max() <= 1.05, f"K |v_cmd - v| / a_max = {demanded.max():.4f}"
    du = np.abs(np.diff(u, axis=0)) / (ACCEL.acceleration * 1e-3)
    assert du.max() <= 1 + 1e-9, f"|change of v_cmd per step| / (a_max h) = {du.max():.6f}"


FIRST_STEP = """
name = "first-step"
stop_time = 0.005
step = 0.001
[signals]
"c_ref.d" = 3.0
[parameters]
"c0.d" = 1.0
"v_max_translation" = 1.0
"v_max_rotation" = 2.0
"a_max_translation" = 2.0
"a_max_rotation" = 4.0
"anti_windup" = 1
"""


def test_the_first_command_respects_the_acceleration_limit(plant):
    """Before the first step no step length bounds the change: the command is zero (the PI's
    would be Kp e, 1 m/s here after the speed limit, 500 a_max h from the rovers at rest)."""
    tr = run([fmu_path("ClusterLpv_PI"), plant], parse_scenario(FIRST_STEP)).trace
    u0 = np.array([tr[f"v_cmd.{n}"][0] for n in ROBOT])
    assert np.all(np.abs(u0) <= ACCEL.acceleration * 1e-3 * (1 + 1e-12)), u0
