"""The FMUs against the independent reference model (python_harness/reference, numpy/scipy;
provenance of the stored traces: tests/reference/README.md)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from cluster_lpv_harness import parse_scenario, read_trace, run
from repo import REPO
from cluster_lpv_reference import closed_loop, controller, kinematics

from conftest import CONTROLLERS, artifact_path

# Tolerances of the fmpy co-simulation (1 ms, sampled-data: every exchanged signal is held
# over a step) against the CONTINUOUS-time reference, maximum absolute error at the reference's
# 20 ms points. Measured: c, e, rho_d 3.0e-3 (LPV1), 3.1e-3 (LPV2), 1.7e-3 (PI); commands
# 2.7e-2 (LPV1; the controllers' fast modes see the 1 ms hold), 1.9e-2 (LPV2), 2.0e-3 (PI).
# Any heading (faster loops, larger commands): c, e, rho_d 5.1e-3 / 6.4e-3 (LPV1 / LPV2),
# commands 3.9e-2 / 4.7e-2, rho_omega 5.2e-2 / 5.0e-2 (the heading rate changes by up to
# 30 rad/s^2 in the 90 deg steps); the turning scenario: c 5.5e-3 / 6.7e-3, commands 3.4e-2 /
# 4.2e-2, rho_omega 5.1e-3 / 4.9e-3. Halving the step halves them (O(h); measured for LPV2 any
# heading: 6.4e-3 -> 3.2e-3). The sampled-data test below is the tight one.
ANY = {"c": 1e-2, "e": 1e-2, "rho_d": 1e-2, "rho_omega": 8e-2, "v_cmd": 8e-2, "v_cmd_cluster": 8e-2}
TOL = {
    "LPV1_any_heading": ANY,
    "LPV2_any_heading": ANY,
    "LPV1": {"c": 5e-3, "e": 5e-3, "rho_d": 5e-3, "rho_theta_c": 2e-3, "v_cmd": 5e-2, "v_cmd_cluster": 5e-2},
    "LPV2": {"c": 5e-3, "e": 5e-3, "rho_d": 5e-3, "rho_theta_c": 2e-3, "v_cmd": 5e-2, "v_cmd_cluster": 5e-2},
    "PI": {"c": 3e-3, "e": 3e-3, "rho_d": 3e-3, "rho_theta_c": 1e-3, "v_cmd": 4e-3, "v_cmd_cluster": 3e-3},
}


@pytest.mark.parametrize("ctrl", CONTROLLERS)
def test_paper_scenario_matches_the_continuous_reference(fmpy_runs, ctrl):
    ref = read_trace(REPO / f"tests/reference/paper_{ctrl.lower()}.csv")
    tr = fmpy_runs[ctrl].trace
    i = np.searchsorted(tr["time"], ref["time"] - 1e-9)
    assert np.allclose(tr["time"][i], ref["time"], atol=1e-9)
    worst = {}
    for col in ref.dtype.names[1:]:
        err = float(np.abs(tr[col][i] - ref[col]).max())
        group = col.split(".")[0]
        assert err <= TOL[ctrl][group], f"{ctrl} {col}: {err:.3e} > {TOL[ctrl][group]:.1e}"
        worst[group] = max(worst.get(group, 0.0), err)
    # and the loop actually moved: the reference is not trivially matched
    assert np.abs(ref["c.theta_c"]).max() > 1.4 and np.abs(ref["c.d"]).max() > 4.5


@pytest.mark.parametrize("ctrl", ["LPV1_any_heading", "LPV2_any_heading"])
def test_turning_scenario_matches_the_continuous_reference(controller_fmus, plant, ctrl):
    """Issue 7's turning scenario (2.5 turns, the d step mid-turn) against the reference
    model's continuous loop, with its own rotating-frame controller code."""
    from cluster_lpv_harness import load_scenario

    ref = read_trace(REPO / f"tests/reference/turning_{ctrl.lower()}.csv")
    tr = run([controller_fmus[ctrl], plant], load_scenario(REPO / "scenarios/turning.toml")).trace
    i = np.searchsorted(tr["time"], ref["time"] - 1e-9)
    for col in ref.dtype.names[1:]:
        err = float(np.abs(tr[col][i] - ref[col]).max())
        assert err <= ANY[col.split(".")[0]], f"{ctrl} {col}: {err:.3e}"
    assert np.unwrap(ref["c.theta_c"])[-1] > 4.9 * np.pi and np.abs(ref["rho_omega"]).max() > 0.7


@pytest.mark.parametrize("ctrl", ["LPV1", "PI", "LPV1_any_heading"])
def test_sampled_data_reference_matches_to_rounding(fmpy_runs, paper, ctrl):
    """The same loop as the co-simulation (measurement sampled, command and error held over
    each 1 ms step), integrated by solve_ivp step by step from the reference model, over the
    first theta_c pulse's onset: the FMUs agree to ~1e-8 (LPV: K(rho) is re-evaluated when rho
    moves 1e-4, the reference at every step)."""
    ctl = controller.make(controller.load_artifact(artifact_path(ctrl)))
    ts, cs = closed_loop.simulate_sampled(ctl, paper, 0.0, 1.5, 1e-3)
    tr = fmpy_runs[ctrl].trace
    i = np.searchsorted(tr["time"], ts - 1e-9)
    err = max(float(np.abs(tr[f"c.{n}"][i] - cs[:, j]).max()) for j, n in enumerate(closed_loop.CLUSTER))
    assert err < (5e-8 if ctrl != "PI" else 1e-11), err
    assert np.abs(cs[:, 2]).max() > 0.1, "the heading moved in the window"


PLANT_SCENARIO = """
name = "plant-open-loop"
stop_time = 3.0
step = 0.001
[signals]
"v_cmd.x1" = { kind = "pulses", start = [0.2, 1.5], width = 0.6, low = 0.0, high = 0.8 }
"v_cmd.y1" = { kind = "step", t = 0.5, from = 0.1, to = -0.3 }
"v_cmd.theta1" = 0.4
"v_cmd.x2" = { kind = "step", t = 1.0, from = 0.0, to = -0.5 }
"v_cmd.y2" = 0.2
"v_cmd.theta2" = { kind = "pulses", start = [0.7], width = 1.1, low = -0.2, high = 0.6 }
[parameters]
"c0.d" = 1.5
"c0.theta_c" = 0.3
"""


def test_plant_alone_matches_the_reference_plant(plant):
    sc = parse_scenario(PLANT_SCENARIO)
    tr = run([plant], sc).trace
    # reference: r' = v, v' = K (v_cmd - v), inputs piecewise constant, solve_ivp per segment
    c0 = np.array([0.0, 0.0, 0.3, 1.5, 0.0, 0.0])
    y = np.concatenate([kinematics.inverse(c0), np.zeros(6)])
    names = [f"v_cmd.{n}" for n in closed_loop.ROBOT]
    events = sorted({e for s in sc.signals.values() for e in s.events()} | {0.0, sc.stop_time})
    t_chk = tr["time"][::50]
    got = {}
    for a, b in zip(events[:-1], events[1:]):
        u = np.array([sc.signals[n].at(a) for n in names])
        sel = t_chk[(t_chk >= a - 1e-12) & (t_chk <= b + 1e-12)]
        sol = solve_ivp(lambda t, z: np.concatenate([z[6:], 20.0 * (u - z[6:])]), (a, b), y, method="DOP853", rtol=1e-12, atol=1e-13, t_eval=np.clip(sel, a, b))
        for t, z in zip(sel, sol.y.T):
            got.setdefault(round(t, 9), kinematics.forward(z[:6]))
        y = solve_ivp(lambda t, z: np.concatenate([z[6:], 20.0 * (u - z[6:])]), (a, b), y, method="DOP853", rtol=1e-12, atol=1e-13).y[:, -1]
    worst = 0.0
    for k, t in enumerate(t_chk):
        c = got[round(t, 9)]
        row = tr[k * 50]
        for j, n in enumerate(closed_loop.CLUSTER):
            worst = max(worst, abs(row[f"c.{n}"] - c[j]))
    assert worst < 1e-9, worst
    assert abs(tr["c.theta_c"][-1] - 0.3) > 0.1, "the formation turned"


CONTROLLER_SCENARIO = """
name = "controller-open-loop"
stop_time = 2.0
step = 0.001
[signals]
"c_ref.xc" = { kind = "step", t = 0.3, from = 0.0, to = 0.5 }
"c_ref.yc" = 0.0
"c_ref.theta_c" = { kind = "pulses", start = [0.1], width = 1.0, low = 0.2, high = 0.9 }
"c_ref.d" = 3.0
"c_ref.phi1" = 0.1
"c_ref.phi2" = 0.0
"c.xc" = 0.0
"c.yc" = 0.1
"c.theta_c" = { kind = "step", t = 0.8, from = 0.3, to = 0.6 }
"c.d" = { kind = "step", t = 1.2, from = 2.0, to = 4.0 }
"c.phi1" = 0.0
"c.phi2" = 0.05
"""


# robot velocities for the any-heading controllers (they measure the heading rate from them):
# the heading rate moves between about -1 and 2 rad/s
VELOCITIES = """
"v.x1" = 0.1
"v.y1" = { kind = "step", t = 0.5, from = 0.8, to = -0.6 }
"v.theta1" = 0.3
"v.x2" = -0.2
"v.y2" = { kind = "step", t = 1.4, from = -0.8, to = 0.5 }
"v.theta2" = 0.0
"""


@pytest.mark.parametrize("ctrl", CONTROLLERS)
def test_controller_alone_matches_the_reference_controller(controller_fmus, ctrl):
    rotating = "any_heading" in ctrl
    sc = parse_scenario(CONTROLLER_SCENARIO + (VELOCITIES if rotating else ""))
    tr = run([controller_fmus[ctrl]], sc).trace
    ctl = controller.make(controller.load_artifact(artifact_path(ctrl)))
    assert ctl.rotating == rotating
    events = sorted({e for s in sc.signals.values() for e in s.events()} | {0.0, sc.stop_time})
    x = np.zeros(ctl.n_states)
    worst, scale = 0.0, 0.0
    for a, b in zip(events[:-1], events[1:]):
        cref = np.array([sc.signals[f"c_ref.{n}"].at(a) for n in closed_loop.CLUSTER])
        c = np.array([sc.signals[f"c.{n}"].at(a) for n in closed_loop.CLUSTER])
        e = closed_loop.cluster_error(cref, c)
        vel = np.array([sc.signals[f"v.{n}"].at(a) for n in closed_loop.ROBOT]) if rotating else None
        f = lambda t, z: closed_loop.controller_derivative(ctl, c, e, z, vel)
        # rows on [a, b): the row at t_k shows the outputs for the inputs set at t_k, so the
        # row at an event already belongs to the next segment
        ks = [k for k, t in enumerate(tr["time"]) if a - 1e-9 <= t < b - 1e-9 and k % 20 == 0]
        sol = solve_ivp(f, (a, b), x, method="DOP853", rtol=1e-12, atol=1e-14, t_eval=np.clip([tr["time"][k] for k in ks], a, b), dense_output=True)
        for k, z in zip(ks, sol.y.T):
            v, _, _ = closed_loop.command(ctl, c, e, z, vel)
            got = np.array([tr[f"v_cmd.{n}"][k] for n in closed_loop.ROBOT])
            worst = max(worst, float(np.abs(got - v).max()))
            scale = max(scale, float(np.abs(v).max()))
        x = sol.sol(b)
    assert scale > 0.05, "the command moved"
    # rounding accumulated over 2000 exact-ZOH steps: measured 4e-8 on outputs of 4 (LPV1)
    assert worst < 1e-7 * max(scale, 1.0), (worst, scale)
