"""The three-rover cluster-space PI with three holonomic rovers, sampled as a fixed-step
co-simulation master runs it, as an independent numpy model written from docs/clusters.md
("Three-rover formations"): it shares no code and no number with the Rust crate.

At each communication point t_k = k h the references c_ref(t_k) are read from the scenario's
signals, the plant's cluster vector c_k = f(r_k) (`cluster3.forward`), the wrapped error
e_k = c_ref(t_k) - c_k (angles wrapped), and the command

    v_cluster = Kp e_k + Ki q_k,     v_cmd = J^-1(c_k) v_cluster

(`cluster3.jacobian_inverse`, differentiated from the closed inverse). Over the step both the
plant and the integrators q_{k+1} = q_k + h e_k advance with v_cmd and e_k held. The plant is
the default ThreeRoverPlant (holonomic, nominal bodies, friction compensated, no limits, noise
or delay), whose every channel is r' = v, v' = K (v_cmd - v) (docs/fmus.md), advanced here in
closed form: with a = exp(-K h), v+ = u + (v - u) a, r+ = r + u h + (v - u)(1 - a)/K.

The gains are the rule's, not read from an artifact: the two-rover PI's Kp and Ki (its
artifact's tuning: Kp matches LPV1's theta_c rise time, Ki = Kp^2 / 10) on every channel.
"""

from __future__ import annotations

import numpy as np

from . import cluster3

# the two-rover PI preset's gains (docs/results.md), on all nine channels
KP = 0.8172
KI = 0.06678


def signal(spec, t: float) -> float:
    """A scenario signal (a number, or a dict as the scenario file writes it) at time t."""
    if not isinstance(spec, dict):
        return float(spec)
    kind = spec["kind"]
    if kind == "step":
        return spec["to"] if t >= spec["t"] else spec["from"]
    if kind == "ramp":
        t0, t1, a, b = spec["t0"], spec["t1"], spec["from"], spec["to"]
        if t <= t0:
            return a
        if t >= t1:
            return b
        return a + (b - a) * (t - t0) / (t1 - t0)
    if kind == "pulses":
        starts = spec["start"] if isinstance(spec["start"], list) else [spec["start"]]
        on = any(s <= t < s + spec["width"] for s in starts)
        return spec["high"] if on else spec["low"]
    raise ValueError(f"signal kind {kind!r}: not one of step, ramp, pulses")


def simulate(signals: dict, c0, t_stop: float, h: float, kp=KP, ki=KI, k_inner: float = 20.0):
    """The sampled loop from rest at f^-1(c0): times (n + 1), c (n + 1 x 9), e and v_cmd
    (n + 1 x 9, the last at t_stop from the final state), from `signals` keyed
    "c_ref.<name>"."""
    a = np.exp(-k_inner * h)
    kp, ki = np.broadcast_to(kp, (9,)), np.broadcast_to(ki, (9,))
    n = int(round(t_stop / h))
    r, v, q = cluster3.inverse(c0), np.zeros(9), np.zeros(9)
    ts, cs, es, us = [], [], [], []
    for k in range(n + 1):
        t = k * h
        cref = np.array([signal(signals[f"c_ref.{name}"], t) for name in cluster3.NAMES_C])
        c = cluster3.forward(r)
        e = cref - c
        e[cluster3.ANGLE_C] = cluster3.wrap(e[cluster3.ANGLE_C])
        u = cluster3.jacobian_inverse(c) @ (kp * e + ki * q)
        ts.append(t)
        cs.append(c)
        es.append(e)
        us.append(u)
        if k < n:
            r, v = r + u * h + (v - u) * (1 - a) / k_inner, u + (v - u) * a
            q = q + h * e
    return np.array(ts), np.array(cs), np.array(es), np.array(us)
