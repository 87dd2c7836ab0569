"""Frozen-rho H-infinity norms of the closed loop, computed independently of the Rust code:
the generalised plant of eq. (24) built here in the paper's coordinates (24 states, robot-space
command, no subsystem decomposition, no scaling), the controller from the artifact by the
reference model, the norm by a frequency sweep refined by the Hamiltonian bisection test
(Boyd, Balakrishnan & Kabamba 1989). The artifact's gamma bounds the L2 gain for all rho, so
every frozen norm must lie below it."""

from __future__ import annotations

import numpy as np
import pytest

from cluster_lpv_reference import controller, kinematics

from conftest import artifact_path

POINTS = [(1.0, 0.0), (2.7, 0.4), (3.3, 0.77), (5.5, 1.1), (10.0, np.pi / 2), (1.4, 1.5)]


def generalised_plant(ctl, d, thc):
    k = ctl.k
    a1, c1, d1 = controller.weight_ss(ctl.w1, d)
    a2, c2, d2 = controller.weight_ss(ctl.w2, d)
    I, Z = np.eye(6), np.zeros((6, 6))
    J = kinematics.jacobian(d, thc)
    A = np.block([[Z, J, Z, Z], [Z, -k * I, Z, Z], [-I, Z, a1 * I, Z], [Z, Z, Z, a2 * I]])
    B1 = np.vstack([Z, Z, I, Z])
    B2 = np.vstack([Z, k * I, Z, I])
    C1 = np.block([[-d1 * I, Z, c1 * I, Z], [Z, Z, Z, c2 * I]])
    D11 = np.vstack([d1 * I, Z])
    D12 = np.vstack([Z, d2 * I])
    C2 = np.hstack([-I, Z, Z, Z])
    D21 = I
    return A, B1, B2, C1, C2, D11, D12, D21


def closed_loop(ctl, d, thc):
    A, B1, B2, C1, C2, D11, D12, D21 = generalised_plant(ctl, d, thc)
    AK, BK, CK = ctl.matrices(*ctl.schedule(d, thc))
    Acl = np.block([[A, B2 @ CK], [BK @ C2, AK]])
    Bcl = np.vstack([B1, BK @ D21])
    Ccl = np.hstack([C1, D12 @ CK])
    return Acl, Bcl, Ccl, D11


def sigma_max(A, B, C, D, w):
    n = A.shape[0]
    return np.linalg.svd(C @ np.linalg.solve(1j * w * np.eye(n) - A, B) + D, compute_uv=False)[0]


def has_imaginary_eigenvalue(A, B, C, D, g):
    R = g * g * np.eye(D.shape[1]) - D.T @ D
    S = g * g * np.eye(D.shape[0]) - D @ D.T
    Ri = np.linalg.inv(R)
    F = A + B @ Ri @ D.T @ C
    H = np.block([[F, g * B @ Ri @ B.T], [-g * C.T @ np.linalg.inv(S) @ C, -F.T]])
    ev = np.linalg.eigvals(H)
    return bool(np.any(np.abs(ev.real) < 1e-9 * max(1.0, np.abs(ev).max())))


def hinf_norm(A, B, C, D):
    ws = np.logspace(-5, 5, 600)
    lo = max(sigma_max(A, B, C, D, w) for w in ws)
    hi = lo * 2
    while has_imaginary_eigenvalue(A, B, C, D, hi):
        hi *= 2
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        if has_imaginary_eigenvalue(A, B, C, D, mid):
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-6 * hi:
            break
    return lo, hi


@pytest.mark.parametrize("name", ["LPV1", "LPV2"])
def test_frozen_loops_are_stable_with_hinf_norm_below_gamma(name):
    art = controller.load_artifact(artifact_path(name))
    ctl = controller.make(art)
    gamma = art["controller"]["gamma"]
    norms = []
    for d, thc in POINTS:
        A, B, C, D = closed_loop(ctl, d, thc)
        assert np.linalg.eigvals(A).real.max() < 0, f"{name} unstable at d = {d}, thc = {thc}"
        lo, hi = hinf_norm(A, B, C, D)
        assert hi < gamma, f"{name}: ||T_zw|| = {hi:.4f} >= gamma = {gamma:.4f} at d = {d}, thc = {thc}"
        assert not has_imaginary_eigenvalue(A, B, C, D, gamma)
        norms.append(hi)
    # a meaningful check: the norms are of the order of gamma, not trivially small
    assert max(norms) > 0.3 * gamma, norms


def test_reference_controller_reproduces_the_synthesis_record():
    """The record in the artifact (H-infinity norm at the worst eq. 27 point, from the Rust
    verifier) agrees with this independent computation."""
    for name in ["LPV1", "LPV2"]:
        art = controller.load_artifact(artifact_path(name))
        v = art["controller"]["verification"]
        d, thc = v["check_worst_at"]
        ctl = controller.make(art)
        lo, hi = hinf_norm(*closed_loop(ctl, d, thc))
        assert abs(hi - v["hinf_at_worst"]) < 1e-3 * v["hinf_at_worst"], (name, hi, v["hinf_at_worst"])


def _turn(n, pairs, th):
    T = np.eye(n)
    c, s = np.cos(th), np.sin(th)
    for i, j in pairs:
        T[i, i], T[i, j], T[j, i], T[j, j] = c, -s, s, c
    return T


# planar pairs of the 24 plant states [c, v, x_W1, x_W2]: centre, each rover's velocity, their
# weight states
PLANT_PAIRS = [(0, 1), (6, 7), (9, 10), (12, 13), (18, 19), (21, 22)]


@pytest.mark.parametrize("name", ["LPV1_any_heading", "LPV2_any_heading"])
def test_any_heading_frozen_loops_meet_gamma_at_every_heading_and_steady_turn(name):
    """The any-heading designs, with this file's own world-frame plant: at frozen headings all
    round the circle (omega = 0; the controller with the run time's rotations: error turned by
    -theta_c in, command by +theta_c out), and in steady turns (omega != 0, the rotating-frame
    plant A(0) - omega S built here), stable with ||T_zw|| < gamma."""
    art = controller.load_artifact(artifact_path(name))
    ctl = controller.make(art)
    gamma = art["controller"]["gamma"]
    wmax = art["controller"]["scheduling_box"]["rho2_max"]
    norms = []
    for d in (1.0, 3.3, 10.0):
        for thc in np.radians([-135.0, -90.0, 0.0, 45.0, 180.0]):
            A, B1, B2, C1, C2, D11, D12, D21 = generalised_plant(ctl, d, thc)
            AK, BK, CK = ctl.matrices(d, 0.0)
            BK = BK @ _turn(6, [(0, 1)], -thc)
            CK = _turn(6, [(0, 1), (3, 4)], thc) @ CK
            Acl = np.block([[A, B2 @ CK], [BK @ C2, AK]])
            M = (Acl, np.vstack([B1, BK @ D21]), np.hstack([C1, D12 @ CK]), D11)
            assert np.linalg.eigvals(Acl).real.max() < 0, (name, d, thc)
            norms.append(hinf_norm(*M)[1])
        for omega in (-wmax, 0.5 * wmax, wmax):
            A, B1, B2, C1, C2, D11, D12, D21 = generalised_plant(ctl, d, 0.0)
            for i, j in PLANT_PAIRS:
                A[i, j] += omega  # A - omega S, S = [[0, -1], [1, 0]] per pair
                A[j, i] -= omega
            AK, BK, CK = ctl.matrices(d, omega)
            Acl = np.block([[A, B2 @ CK], [BK @ C2, AK]])
            assert np.linalg.eigvals(Acl).real.max() < 0, (name, d, omega)
            norms.append(hinf_norm(Acl, np.vstack([B1, BK @ D21]), np.hstack([C1, D12 @ CK]), D11)[1])
    assert max(norms) < gamma, (max(norms), gamma)
    assert max(norms) > 0.3 * gamma, norms
