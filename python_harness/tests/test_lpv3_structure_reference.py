"""The structure the three-rover H-infinity design rests on (docs/clusters.md, "the scheduled
H-infinity design"), checked with the independent numpy cluster model
(python_harness/reference/cluster3.py) and transforms written here from the documentation, not
read from the Rust side (tests/lpv3_plant_decouples_exactly.rs checks the Rust plant itself):

- with the mean / difference changes of coordinates, T_c J T_v' is block diagonal, the centre
  block is I / sqrt 3 and the heading-difference block I;
- at a fixed ratio q/p and angle beta, J at theta_c = 0 is affine in 1 / sqrt(p q);
- J(theta_c) = T J(0) R' (the rotating frame removes the heading).
"""

from __future__ import annotations

import numpy as np

from cluster_lpv_reference import cluster3 as k


def _mean_and_differences() -> np.ndarray:
    return np.array([[1.0, 1, 1], [1, -1, 0], [1, 1, -2]]) / np.sqrt([[3.0], [2], [6]])


def _transforms() -> tuple[np.ndarray, np.ndarray]:
    md = _mean_and_differences()
    tc = np.eye(9)
    tc[6:, 6:] = md  # phi1..3 -> their mean and two differences
    tv = np.zeros((9, 9))
    # rows: mean x, mean y, (1-2) x, (1-2) y, (1+2-2*3) x, (1+2-2*3) y, turn rates' three
    for row, (comb, coord) in enumerate([(0, 0), (0, 1), (1, 0), (1, 1), (2, 0), (2, 1)]):
        tv[row, [coord, 3 + coord, 6 + coord]] = md[comb]
    tv[6:, [2, 5, 8]] = md
    return tc, tv


def _jacobian(theta_c, s, kappa, beta) -> np.ndarray:
    p, q = s / np.sqrt(kappa), s * np.sqrt(kappa)
    return k.jacobian(k.inverse([0.3, -0.2, theta_c, p, q, beta, 0.1, -0.4, 0.2]))


def _samples(n=500, seed=2626):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        s, kappa, beta = rng.uniform(0.3, 10), np.exp(rng.uniform(-1.1, 1.1)), rng.uniform(-3, 3)
        if np.sqrt(1 / kappa + kappa + 2 * np.cos(beta)) > 0.15:  # |P1 - G| > 0.05 s
            out.append((s, kappa, beta))
    return out


def test_transformed_jacobian_is_block_diagonal_with_constant_centre_and_headings():
    tc, tv = _transforms()
    assert abs(tv @ tv.T - np.eye(9)).max() < 1e-15 and abs(tc @ tc.T - np.eye(9)).max() < 1e-15
    worst = 0.0
    for s, kappa, beta in _samples():
        jt = tc @ _jacobian(0.0, s, kappa, beta) @ tv.T
        want = np.zeros((9, 9))
        want[:2, :2] = np.eye(2) / np.sqrt(3)
        want[2:7, 2:7] = jt[2:7, 2:7]
        want[7:, 7:] = np.eye(2)
        worst = max(worst, abs(jt - want).max() / abs(jt).max())
    assert worst < 1e-12, worst


def test_jacobian_is_affine_in_the_inverse_size():
    rng = np.random.default_rng(7)
    worst = 0.0
    for s, kappa, beta in _samples(200):
        s1, s2 = s * rng.uniform(0.2, 0.9), s * rng.uniform(1.1, 5)
        lam = (1 / s - 1 / s1) / (1 / s2 - 1 / s1)
        j1, j2 = _jacobian(0.0, s1, kappa, beta), _jacobian(0.0, s2, kappa, beta)
        j = _jacobian(0.0, s, kappa, beta)
        worst = max(worst, abs(j - (j1 + lam * (j2 - j1))).max() / abs(j).max())
    assert worst < 1e-12, worst
    # and not affine in s itself (so the statement has content)
    s1, s, s2 = 1.0, 2.0, 4.0
    j1, j, j2 = (_jacobian(0.0, x, 1.0, 1.0) for x in (s1, s, s2))
    assert abs(j - (j1 + (s - s1) / (s2 - s1) * (j2 - j1))).max() > 1e-2


def test_heading_drops_out_in_the_rotating_frame():
    def rot(pairs, th):
        t = np.eye(9)
        c, sn = np.cos(th), np.sin(th)
        for i, j in pairs:
            t[i, i], t[i, j], t[j, i], t[j, j] = c, -sn, sn, c
        return t

    rng = np.random.default_rng(11)
    worst = 0.0
    for s, kappa, beta in _samples(200):
        th = rng.uniform(-np.pi, np.pi)
        world = _jacobian(th, s, kappa, beta)
        turned = rot([(0, 1)], th) @ _jacobian(0.0, s, kappa, beta) @ rot([(0, 1), (3, 4), (6, 7)], th).T
        worst = max(worst, abs(world - turned).max() / abs(world).max())
    assert worst < 1e-12, worst
