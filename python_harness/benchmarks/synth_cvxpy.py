"""The LPV synthesis LMIs posed with an independent modelling stack (cvxpy), side by side with
`cluster-lpv synth`.

The augmented plant is rebuilt here in numpy from the paper's equations (eq. 18, weights 28-31,
NOTES.md); nothing is read from the Rust code but the design's numbers. The LMIs are the same
elimination LMIs with one constant pair (R, S) (Gahinet & Apkarian 1994), posed on the FULL
24-state plant in the paper's coordinates (no decoupling, no scaling), on a subset of grid points.

    .venv/bin/pip install cvxpy
    .venv/bin/python python_harness/benchmarks/synth_cvxpy.py --design lpv1 --points 7

Prints gamma, solver status and wall time for cvxpy, then runs `cluster-lpv synth` on the same
design and prints its figures.
"""

from __future__ import annotations

import argparse
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]

DESIGNS = {
    # (W1 gain c0, c1), W1 pole, W2 gain, (W2 pole c0, c1)
    "lpv1": dict(k1=(10.0, 0.0), p1=0.01, k2=0.5, p2=(200.0, 0.0)),
    "lpv2": dict(k1=(5.0, 0.5), p1=0.01, k2=0.5, p2=(200.0, 20.0)),
}


def jacobian(d: float, th: float) -> np.ndarray:
    """df/dr from eqs. 5-7 (d = half distance), rows [xc yc thc d phi1 phi2], cols [x1 y1 th1 x2 y2 th2]."""
    s, c = np.sin(th), np.cos(th)
    a, b = s / (2 * d), c / (2 * d)
    return np.array([
        [0.5, 0, 0, 0.5, 0, 0],
        [0, 0.5, 0, 0, 0.5, 0],
        [-a, b, 0, a, -b, 0],
        [c / 2, s / 2, 0, -c / 2, -s / 2, 0],
        [a, -b, 1, -a, b, 0],
        [a, -b, 0, -a, b, 1],
    ])


def plant(des: dict, d: float, th: float, K: float = 20.0):
    I6, Z6 = np.eye(6), np.zeros((6, 6))
    k1 = des["k1"][0] + des["k1"][1] * d
    p1 = des["p1"]
    k2 = des["k2"]
    p2 = des["p2"][0] + des["p2"][1] * d
    A = np.block([
        [Z6, jacobian(d, th), Z6, Z6],
        [Z6, -K * I6, Z6, Z6],
        [-I6, Z6, -p1 * I6, Z6],
        [Z6, Z6, Z6, -p2 * I6],
    ])
    B1 = np.vstack([Z6, Z6, I6, Z6])
    B2 = np.vstack([Z6, K * I6, Z6, I6])
    C1 = np.block([[Z6, Z6, k1 * I6, Z6], [Z6, Z6, Z6, -k2 * p2 * I6]])
    D12 = np.vstack([Z6, k2 * I6])
    C2 = np.hstack([-I6, Z6, Z6, Z6])
    D21 = I6
    return A, B1, B2, C1, D12, C2, D21


SCALING = np.array([0.3, 2.0, 0.05, 1.0])  # per block [c, v, x_W1, x_W2], as STATE_SCALING


def robot_transform() -> np.ndarray:
    """Orthogonal [(v1+v2)/sqrt2, (v1-v2)/sqrt2, omega1, omega2] (rows), robot order x1 y1 th1 x2 y2 th2."""
    h = 1 / np.sqrt(2)
    return np.array([[h, 0, 0, h, 0, 0], [0, h, 0, 0, h, 0], [h, 0, 0, -h, 0, 0],
                     [0, h, 0, 0, -h, 0], [0, 0, 1, 0, 0, 0], [0, 0, 0, 0, 0, 1]])


def shape_plant(des: dict, d: float, th: float, K: float = 20.0):
    """The formation-shape subsystem (theta_c, d, phi1, phi2), decoupled and scaled as in the
    Rust synthesis, rebuilt here from the full plant: x~ = T^-1 Q x, u~ = T_v u."""
    A, B1, B2, C1, D12, C2, D21 = plant(des, d, th, K)
    tv = robot_transform()
    ch_c, ch_r = [2, 3, 4, 5], [2, 3, 4, 5]
    rows = []
    for blk, robot in [(0, False), (6, True), (12, False), (18, True)]:
        for ch in (ch_r if robot else ch_c):
            e = np.zeros(24)
            if robot:
                e[blk:blk + 6] = tv[ch]
            else:
                e[blk + ch] = 1.0
            rows.append(e)
    Q = np.array(rows)  # 16 x 24
    Tinv = np.diag(np.repeat(1 / SCALING, 4))
    P = Tinv @ Q
    Pinv = np.linalg.pinv(P)
    sel_z = ch_c + [6 + c for c in ch_r]  # z1 rows per cluster channel, z2 rows per (transformed) robot channel
    Tz = np.zeros((8, 12))
    for i, c in enumerate(ch_c):
        Tz[i, c] = 1.0
    for i, c in enumerate(ch_r):
        Tz[4 + i, 6:] = tv[c]
    Tw = np.zeros((4, 6))
    for i, c in enumerate(ch_c):
        Tw[i, c] = 1.0
    Tu = tv[ch_r]  # 4 x 6
    return (P @ A @ Pinv, P @ B1 @ Tw.T, P @ B2 @ Tu.T, Tz @ C1 @ Pinv, Tz @ D12 @ Tu.T, Tw @ C2 @ Pinv, Tw @ D21 @ Tw.T)


# Rotating planar pairs of the full 24-state plant (paper coordinates): the centre (xc, yc), each
# rover's planar velocity, their W1 and W2 states. In coordinates turning with the cluster the
# heading drops out and its rate enters as A(0, d) - omega S (docs/any-heading.md), S the
# rotation generator on each pair.
ROTATING_PAIRS = [(0, 1), (6, 7), (9, 10), (12, 13), (18, 19), (21, 22)]

SUBSYSTEM_CHANNELS = {"centre": [0, 1], "shape": [2, 3, 4, 5]}


def general_plant(w: dict, d: float, rho2: float, frame: str, K: float = 20.0):
    """The augmented plant for weights `w` = dict(n0=(c0, c1), p1=(c0, c1), n1=c0, p2=(c0, c1))
    (W1 = n0(d)/(s + p1(d)), W2 = n1 s/(s + p2(d))), in the world frame at heading rho2 or in the
    rotating frame at heading rate rho2."""
    k1 = w["n0"][0] + w["n0"][1] * d
    p1 = w["p1"][0] + w["p1"][1] * d
    k2 = w["n1"]
    p2 = w["p2"][0] + w["p2"][1] * d
    th = rho2 if frame == "world" else 0.0
    I6, Z6 = np.eye(6), np.zeros((6, 6))
    A = np.block([
        [Z6, jacobian(d, th), Z6, Z6],
        [Z6, -K * I6, Z6, Z6],
        [-I6, Z6, -p1 * I6, Z6],
        [Z6, Z6, Z6, -p2 * I6],
    ])
    if frame == "rotating":
        for i, j in ROTATING_PAIRS:
            A[i, j] += rho2
            A[j, i] -= rho2
    B1 = np.vstack([Z6, Z6, I6, Z6])
    B2 = np.vstack([Z6, K * I6, Z6, I6])
    C1 = np.block([[Z6, Z6, k1 * I6, Z6], [Z6, Z6, Z6, -k2 * p2 * I6]])
    D12 = np.vstack([Z6, k2 * I6])
    C2 = np.hstack([-I6, Z6, Z6, Z6])
    D21 = I6
    return A, B1, B2, C1, D12, C2, D21


def subsystem_plant(full, sub: str):
    """A decoupled subsystem of the full plant `full` (centre or shape), scaled as in the Rust
    synthesis: x~ = T^-1 Q x, u~ = T_v u (rebuilt here from the full plant, not read from Rust)."""
    A, B1, B2, C1, D12, C2, D21 = full
    tv = robot_transform()
    ch = SUBSYSTEM_CHANNELS[sub]
    m = len(ch)
    rows = []
    for blk, robot in [(0, False), (6, True), (12, False), (18, True)]:
        for c in ch:
            e = np.zeros(24)
            if robot:
                e[blk:blk + 6] = tv[c]
            else:
                e[blk + c] = 1.0
            rows.append(e)
    P = np.diag(np.repeat(1 / SCALING, m)) @ np.array(rows)
    Pinv = np.linalg.pinv(P)
    Tz = np.zeros((2 * m, 12))
    Tw = np.zeros((m, 6))
    for i, c in enumerate(ch):
        Tz[i, c] = 1.0
        Tz[m + i, 6:] = tv[c]
        Tw[i, c] = 1.0
    Tu = tv[ch]
    return (P @ A @ Pinv, P @ B1 @ Tw.T, P @ B2 @ Tu.T, Tz @ C1 @ Pinv, Tz @ D12 @ Tu.T, Tw @ C2 @ Pinv, Tw @ D21 @ Tw.T)


def min_gamma(plants, beta: float, eps: float = 1e-7):
    """cvxpy + Clarabel: the minimum gamma with one constant pair (R, S), R, S <= beta I, the
    elimination LMIs (Gahinet & Apkarian 1994) with margin eps at every plant. Returns
    (status, gamma, worst LMI eigenvalue of the returned pair, coupling min eigenvalue), the last
    two recomputed here with numpy. Clarabel runs without Ruiz equilibration: with it, it stops
    with a numerical error on these problems."""
    import cvxpy as cp

    n = plants[0][0].shape[0]
    R = cp.Variable((n, n), symmetric=True)
    S = cp.Variable((n, n), symmetric=True)
    g = cp.Variable()
    cons = [cp.bmat([[R, np.eye(n)], [np.eye(n), S]]) >> 0, R << beta * np.eye(n), S << beta * np.eye(n)]
    checks = []
    for A, B1, B2, C1, D12, C2, D21 in plants:
        nz, nw = C1.shape[0], B1.shape[1]
        NR = null(np.hstack([B2.T, D12.T]))
        NS = null(np.hstack([C2, D21]))
        PX = np.block([[NR, np.zeros((NR.shape[0], nw))], [np.zeros((nw, NR.shape[1])), np.eye(nw)]])
        PY = np.block([[NS, np.zeros((NS.shape[0], nz))], [np.zeros((nz, NS.shape[1])), np.eye(nz)]])

        def mx(R, g, A=A, C1=C1, B1=B1, nz=nz, nw=nw, bmat=np.block, eye=np.eye, zeros=np.zeros):
            return bmat([[A @ R + R @ A.T, R @ C1.T, B1], [C1 @ R, -g * eye(nz), zeros((nz, nw))],
                         [B1.T, zeros((nw, nz)), -g * eye(nw)]])

        def my(S, g, A=A, C1=C1, B1=B1, nz=nz, nw=nw, bmat=np.block, eye=np.eye, zeros=np.zeros):
            return bmat([[A.T @ S + S @ A, S @ B1, C1.T], [B1.T @ S, -g * eye(nw), zeros((nw, nz))],
                         [C1, zeros((nz, nw)), -g * eye(nz)]])

        LX = PX.T @ mx(R, g, bmat=cp.bmat) @ PX
        LY = PY.T @ my(S, g, bmat=cp.bmat) @ PY
        cons += [(LX + LX.T) / 2 << -eps * np.eye(LX.shape[0]), (LY + LY.T) / 2 << -eps * np.eye(LY.shape[0])]
        checks.append((PX, PY, mx, my))
    prob = cp.Problem(cp.Minimize(g), cons)
    # Clarabel without equilibration, then with it, then SCS: whichever returns first
    attempts = [dict(solver="CLARABEL", equilibrate_enable=False), dict(solver="CLARABEL"),
                dict(solver="SCS", eps=1e-9, max_iters=200000)]
    for i, opts in enumerate(attempts):
        try:
            prob.solve(**opts)
            break
        except cp.error.SolverError:
            if i == len(attempts) - 1:
                raise
    Rv, Sv, gv = (R.value + R.value.T) / 2, (S.value + S.value.T) / 2, float(g.value)
    worst = max(max(np.linalg.eigvalsh(PX.T @ mx(Rv, gv) @ PX).max(), np.linalg.eigvalsh(PY.T @ my(Sv, gv) @ PY).max())
                for PX, PY, mx, my in checks)
    coupling = np.linalg.eigvalsh(np.block([[Rv, np.eye(n)], [np.eye(n), Sv]])).min()
    return prob.status, gv, worst, coupling


def null(m: np.ndarray) -> np.ndarray:
    u, s, vt = np.linalg.svd(m)
    rank = int((s > 1e-10 * s.max()).sum())
    return vt[rank:].T


def regularised(plant_data, eps: float, states):
    """The plant with process noise of weight eps on `states` and a penalty of weight eps on
    them (w -> [w; n], x' = ... + eps n, z -> [z; eps x_states]): the attained-optimum variant
    of tests/lti_optimum.rs, built here from this file's own plant."""
    A, B1, B2, C1, D12, C2, D21 = plant_data
    n, k = A.shape[0], len(states)
    E = np.zeros((n, k))
    for j, i in enumerate(states):
        E[i, j] = eps
    B1 = np.hstack([B1, E])
    D21 = np.hstack([D21, np.zeros((D21.shape[0], k))])
    C1 = np.vstack([C1, E.T])
    D12 = np.vstack([D12, np.zeros((k, D12.shape[1]))])
    return A, B1, B2, C1, D12, C2, D21


def solve(design: str, n_points: int, solver: str, beta: float, shape_only: bool = False,
          variant: tuple[float, float, float] | None = None, scs_eps: float = 1e-7):
    """cvxpy's minimum gamma on the first `n_points` of the design grid, or, with
    `variant = (d, theta_c, eps)`, on the regularised shape subsystem at that one point.
    `scs_eps`: SCS's stopping tolerance (the benchmark's 1e-7; tests/test_cvxpy_gamma.py uses
    3e-6, measured 3x faster there and within 3e-5 of 1e-7's gamma)."""
    import cvxpy as cp

    des = DESIGNS[design]
    ds = np.logspace(0, 1, 10)
    ths = np.deg2rad(np.arange(0, 91, 15))
    # the same starting subset as the Rust active set: corners and centres
    pts = [(ds[0], ths[0]), (ds[0], ths[-1]), (ds[-1], ths[0]), (ds[-1], ths[-1]),
           (ds[0], ths[3]), (ds[-1], ths[3]), (ds[5], ths[3]), (ds[2], ths[1]), (ds[7], ths[5])][:n_points]
    n = 16 if shape_only else 24
    build = shape_plant if shape_only else plant
    if variant is not None:
        d_v, th_v, eps_v = variant
        pts, n = [(d_v, th_v)], 16
        # noise and penalty on the cluster and velocity states (the first 8 shape states)
        build = lambda des, d, th: regularised(shape_plant(des, d, th), eps_v, range(8))  # noqa: E731
    R = cp.Variable((n, n), symmetric=True)
    S = cp.Variable((n, n), symmetric=True)
    g = cp.Variable()
    cons = [cp.bmat([[R, np.eye(n)], [np.eye(n), S]]) >> 0]
    if beta > 0:
        # without a bound the infimum is approached with growing R, S and the solver stops
        # with a numerical error (as Clarabel.rs does on the same problem)
        cons += [R << beta * np.eye(n), S << beta * np.eye(n)]
    for d, th in pts:
        A, B1, B2, C1, D12, C2, D21 = build(des, d, th)
        nz, nw = C1.shape[0], B1.shape[1]
        NR = null(np.hstack([B2.T, D12.T]))
        NS = null(np.hstack([C2, D21]))
        MX = cp.bmat([
            [A @ R + R @ A.T, R @ C1.T, B1],
            [C1 @ R, -g * np.eye(nz), np.zeros((nz, nw))],
            [B1.T, np.zeros((nw, nz)), -g * np.eye(nw)],
        ])
        PX = np.block([[NR, np.zeros((NR.shape[0], nw))], [np.zeros((nw, NR.shape[1])), np.eye(nw)]])
        MY = cp.bmat([
            [A.T @ S + S @ A, S @ B1, C1.T],
            [B1.T @ S, -g * np.eye(nw), np.zeros((nw, nz))],
            [C1, np.zeros((nz, nw)), -g * np.eye(nz)],
        ])
        PY = np.block([[NS, np.zeros((NS.shape[0], nz))], [np.zeros((nz, NS.shape[1])), np.eye(nz)]])
        LX = PX.T @ MX @ PX
        LY = PY.T @ MY @ PY
        cons += [(LX + LX.T) / 2 << -1e-7 * np.eye(LX.shape[0]), (LY + LY.T) / 2 << -1e-7 * np.eye(LY.shape[0])]
    prob = cp.Problem(cp.Minimize(g), cons)
    t0 = time.perf_counter()
    opts = {"eps": scs_eps, "max_iters": 200000} if solver == "SCS" else {}
    if solver == "SCS" and variant is not None:
        # measured on the variant: this reaches 2e-4 of the interior-point answer in 15 s,
        # where the settings above stop "inaccurate" after 200000 iterations
        opts = {"eps_abs": 1e-9, "eps_rel": 1e-9, "max_iters": 20000}
    prob.solve(solver=solver, **opts)
    return prob.status, g.value, time.perf_counter() - t0, len(pts)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--design", default="lpv1", choices=sorted(DESIGNS))
    ap.add_argument("--points", type=int, default=7)
    ap.add_argument("--solver", default="CLARABEL")
    ap.add_argument("--beta", type=float, default=1e3, help="bound R, S <= beta I; 0: none")
    ap.add_argument("--shape", action="store_true",
                    help="pose only the decoupled, scaled formation-shape subsystem (as the Rust synthesis does)")
    ap.add_argument("--variant", type=float, nargs=3, metavar=("D", "THETA_C", "EPS"),
                    help="the attained-optimum variant: the shape subsystem at one point with noise and "
                         "penalty EPS on its cluster and velocity states; prints only 'gamma <value>'")
    ap.add_argument("--any-heading-w2-gain", type=float, metavar="N1",
                    help="designs/lpv2-any-heading.toml with W2's gain n1 = N1 (its 20 grid points, R, S <= 1e4 I): "
                         "the shape subsystem's minimum gamma with margin --eps, its pair checked by eigenvalues")
    ap.add_argument("--eps", type=float, default=1e-7, help="margin of every LMI (with --any-heading-w2-gain)")
    args = ap.parse_args(argv)
    try:
        import cvxpy  # noqa: F401
    except ImportError:
        print("cvxpy is not installed: .venv/bin/pip install cvxpy", file=sys.stderr)
        return 2
    if args.any_heading_w2_gain is not None:
        w = dict(n0=(5.0, 0.5), p1=(0.01, 0.0), n1=args.any_heading_w2_gain, p2=(200.0, 20.0))
        plants = [subsystem_plant(general_plant(w, d, om, "rotating"), "shape")
                  for d in np.logspace(0, 1, 10) for om in (-5.0, 5.0)]
        status, gamma, worst, coupling = min_gamma(plants, 1e4, args.eps)
        print(f"status {status}; gamma {gamma!r}; its pair: worst LMI eigenvalue {worst:+.3e}, coupling {coupling:+.3e}")
        return 0
    if args.variant:
        status, gamma, secs, _ = solve(args.design, 1, args.solver, args.beta, variant=tuple(args.variant))
        print(f"status {status}")
        print(f"gamma {float(gamma)!r}")
        return 0 if status in ("optimal", "optimal_inaccurate") else 1
    try:
        status, gamma, secs, npts = solve(args.design, args.points, args.solver, args.beta, args.shape)
    except Exception as e:  # a solver failure is reported as such
        print(f"cvxpy/{args.solver}: solver failure: {e}")
        return 1
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    what = "shape subsystem, 16 scaled states" if args.shape else "full 24-state plant"
    print(f"cvxpy/{args.solver}: {args.design} on {npts} grid points ({what}): "
          f"R, S <= {args.beta:g} I: status {status}, gamma {gamma}, {secs:.1f} s, peak {peak:.0f} MiB")
    exe = REPO / "target" / "release" / "cluster-lpv"
    if exe.exists():
        # the whole certified synthesis of the design (every subsystem's min-gamma bracket, the
        # controller formed and verified on the grid and the 3x denser one), in the same run
        t0 = time.perf_counter()
        out = subprocess.run([str(exe), "synth", "--design", str(REPO / "designs" / f"{args.design}.toml"),
                              "--out", "/tmp/bench-synth.json"], capture_output=True, text=True)
        synth_s = time.perf_counter() - t0
        for line in out.stdout.splitlines():
            if "gamma_opt" in line or "time" in line:
                print("cluster-lpv:", line.strip())
        print(f"cluster-lpv synth (whole, certified, verified): {synth_s:.1f} s; "
              f"cvxpy/{args.solver} one min-gamma solve / cluster-lpv synth = {secs / synth_s:.1f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
