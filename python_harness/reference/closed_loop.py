"""The closed loop in continuous time: plant (``r' = v``, ``v' = K (v_cmd - v)`` per channel:
the paper's inner velocity loop with friction compensated, eqs. 14-17) and controller, with the
scenario's references, integrated by ``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-10,
atol 1e-12), restarted at every change of a reference so that no step straddles a jump."""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from .controller import CLUSTER_PAIRS, Lpv, Pi, turn
from .kinematics import ANGLE, forward, inverse, jacobian, wrap

CLUSTER = ["xc", "yc", "theta_c", "d", "phi1", "phi2"]
ROBOT = ["x1", "y1", "theta1", "x2", "y2", "theta2"]
RTOL, ATOL = 1e-10, 1e-12


def cluster_error(cref, c):
    e = np.asarray(cref, dtype=float) - c
    return np.where(ANGLE, wrap(e), e)


ROBOT_PAIRS = [(0, 1), (3, 4)]  # each rover's planar command


def command(ctrl, c, e, xk, v=None):
    """(v_cmd, v_cmd_cluster, rho) of the controller at the measured c, error e, state xk and
    (rotating designs) robot velocities v."""
    rho = ctrl.schedule(c[3], c[2], v)
    # the Jacobian at the heading in use: the scheduled one, or the measured one when rotating
    J = jacobian(rho[0], c[2] if ctrl.rotating else rho[1])
    if isinstance(ctrl, Lpv):
        _, _, CK = ctrl.matrices(*rho)
        u = CK @ xk
        if ctrl.rotating:
            u = turn(u, ROBOT_PAIRS, c[2])
    else:
        u = np.linalg.solve(J, ctrl.kp * e + ctrl.ki * xk)
    return u, J @ u, rho


def controller_input(ctrl, c, e):
    """The error the controller's state equation takes: turned into the rotating frame."""
    return turn(e, CLUSTER_PAIRS, -c[2]) if ctrl.rotating else e


def controller_derivative(ctrl, c, e, xk, v=None):
    if isinstance(ctrl, Lpv):
        AK, BK, _ = ctrl.matrices(*ctrl.schedule(c[3], c[2], v))
        return AK @ xk + BK @ controller_input(ctrl, c, e)
    return e


def _segments(scenario, t0, t1):
    ev = sorted({e for s in scenario.signals.values() for e in s.events() if t0 < e < t1})
    pts = [t0] + ev + [t1]
    return list(zip(pts[:-1], pts[1:]))


def _cref(scenario, t):
    return np.array([scenario.signals[f"c_ref.{n}"].at(t) if f"c_ref.{n}" in scenario.signals else 0.0 for n in CLUSTER])


def simulate(ctrl: Lpv | Pi, scenario, k_plant: float = 20.0, out_step: float = 0.02):
    """Continuous-time closed loop over the scenario; returns a dict of columns sampled every
    `out_step` (time, c.*, e.*, v_cmd.*, v_cmd_cluster.*, rho_d, rho_theta_c or rho_omega).
    References may ramp (the turning scenario): they are evaluated at each t."""
    c0 = np.array([scenario.parameters.get(f"c0.{n}", 1.0 if n == "d" else 0.0) for n in CLUSTER])
    y = np.concatenate([inverse(c0), np.zeros(6), np.zeros(ctrl.n_states)])
    t0, t1 = scenario.start_time, scenario.stop_time
    n_out = int(round((t1 - t0) / out_step))
    t_out = t0 + out_step * np.arange(n_out + 1)
    states = np.empty((n_out + 1, y.size))
    filled = np.zeros(n_out + 1, dtype=bool)
    for a, b in _segments(scenario, t0, t1):
        def f(t, y, a=a):
            r, v, xk = y[:6], y[6:12], y[12:]
            c = forward(r)
            # on [a, b) steps and pulses are constant (their value at a, so that a jump at b is
            # not seen early), ramps move
            e = cluster_error(_cref(scenario, a if t < a + 1e-12 else min(t, b - 1e-9)), c)
            vcmd, _, _ = command(ctrl, c, e, xk, v)
            return np.concatenate([v, k_plant * (vcmd - v), controller_derivative(ctrl, c, e, xk, v)])

        sel = (t_out >= a - 1e-12) & (t_out <= b + 1e-12) & ~filled
        sol = solve_ivp(f, (a, b), y, method="DOP853", rtol=RTOL, atol=ATOL, t_eval=t_out[sel], dense_output=False)
        if not sol.success:
            raise RuntimeError(f"solve_ivp failed on [{a}, {b}]: {sol.message}")
        states[sel] = sol.y.T
        filled |= sel
        y = sol.y[:, -1] if sel.any() and np.isclose(t_out[sel][-1], b) else _advance(f, a, b, y)
    cols = {"time": t_out}
    rho2 = "rho_omega" if ctrl.rotating else "rho_theta_c"
    out = {k: np.empty(n_out + 1) for k in [f"{p}.{n}" for p in ("c", "e", "v_cmd_cluster") for n in CLUSTER] + [f"v_cmd.{n}" for n in ROBOT] + ["rho_d", rho2]}
    for i, (t, y) in enumerate(zip(t_out, states)):
        c = forward(y[:6])
        e = cluster_error(_cref(scenario, t), c)
        v, vcl, rho = command(ctrl, c, e, y[12:], y[6:12])
        for j, n in enumerate(CLUSTER):
            out[f"c.{n}"][i], out[f"e.{n}"][i], out[f"v_cmd_cluster.{n}"][i] = c[j], e[j], vcl[j]
        for j, n in enumerate(ROBOT):
            out[f"v_cmd.{n}"][i] = v[j]
        out["rho_d"][i], out[rho2][i] = rho
    cols.update(out)
    return cols


def _advance(f, a, b, y):
    sol = solve_ivp(f, (a, b), y, method="DOP853", rtol=RTOL, atol=ATOL)
    return sol.y[:, -1]


def simulate_sampled(ctrl: Lpv | Pi, scenario, t_start: float, t_stop: float, h: float, k_plant: float = 20.0):
    """The sampled-data loop of a co-simulation at communication step h, integrated with
    solve_ivp step by step: at each t_k the measurement c(t_k) and reference are sampled, the
    controller output v_cmd(t_k) is held for the plant, the error e(t_k) and rho are held for
    the controller. Starts from rest at t_start (use a window where the loop starts at rest).
    Returns (times, c at the communication points)."""
    c0 = np.array([scenario.parameters.get(f"c0.{n}", 1.0 if n == "d" else 0.0) for n in CLUSTER])
    y = np.concatenate([inverse(c0), np.zeros(6), np.zeros(ctrl.n_states)])
    n = int(round((t_stop - t_start) / h))
    ts, cs = [], []
    for k in range(n + 1):
        t = t_start + k * h
        c = forward(y[:6])
        ts.append(t)
        cs.append(c)
        if k == n:
            break
        e = cluster_error(_cref(scenario, t), c)
        vcmd, _, rho = command(ctrl, c, e, y[12:], y[6:12])
        if isinstance(ctrl, Lpv):
            AK, BK, _ = ctrl.matrices(*rho)
            ek = controller_input(ctrl, c, e)
            fk = lambda t, x: AK @ x + BK @ ek
        else:
            fk = lambda t, x: e
        def f(t, z):
            return np.concatenate([z[6:12], k_plant * (vcmd - z[6:12]), fk(t, z[12:])])
        sol = solve_ivp(f, (t, t + h), y, method="DOP853", rtol=RTOL, atol=ATOL)
        y = sol.y[:, -1]
    return np.array(ts), np.array(cs)
