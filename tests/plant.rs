//! The rover plant's exact step (NOTES: inner loop Gamma = b v + A K (v_cmd - v)).
#![allow(clippy::needless_range_loop)] // per-channel loops as in the equations

use cluster_lpv::plant::{step, PlantParams, PlantState};
use proptest::prelude::*;

fn state() -> impl Strategy<Value = PlantState> {
    (
        prop::array::uniform6(-5.0..5.0f64),
        prop::array::uniform6(-3.0..3.0f64),
    )
        .prop_map(|(r, v)| PlantState { r, v })
}

fn params() -> impl Strategy<Value = PlantParams> {
    (
        0.2..5.0f64,
        0.2..5.0f64,
        0.01..1.0f64,
        0.01..1.0f64,
        0.0..3.0f64,
        0.0..1.0f64,
        0.5..50.0f64,
        any::<bool>(),
    )
        .prop_map(|(m1, m2, i1, i2, b, bt, k, comp)| PlantParams {
            m: [m1, m2],
            inertia: [i1, i2],
            b,
            b_theta: bt,
            k,
            friction_compensation: comp,
            ..PlantParams::default()
        })
}

/// Independent reference: classical RK4 on r' = v, M v' = Gamma - b v with the inner-loop law.
fn rk4(p: &PlantParams, s: &PlantState, u: &[f64; 6], h: f64, n: usize) -> PlantState {
    let mass = [p.m[0], p.m[0], p.inertia[0], p.m[1], p.m[1], p.inertia[1]];
    let fric = [p.b, p.b, p.b_theta, p.b, p.b, p.b_theta];
    let f = |v: &[f64; 6]| -> [f64; 6] {
        let mut a = [0.0; 6];
        for k in 0..6 {
            let comp = if p.friction_compensation {
                fric[k] * v[k]
            } else {
                0.0
            };
            let gamma = comp + mass[k] * p.k * (u[k] - v[k]);
            a[k] = (gamma - fric[k] * v[k]) / mass[k];
        }
        a
    };
    let mut r = s.r;
    let mut v = s.v;
    let dt = h / n as f64;
    for _ in 0..n {
        let k1v = f(&v);
        let k1r = v;
        let v2: [f64; 6] = std::array::from_fn(|k| v[k] + 0.5 * dt * k1v[k]);
        let k2v = f(&v2);
        let k2r = v2;
        let v3: [f64; 6] = std::array::from_fn(|k| v[k] + 0.5 * dt * k2v[k]);
        let k3v = f(&v3);
        let k3r = v3;
        let v4: [f64; 6] = std::array::from_fn(|k| v[k] + dt * k3v[k]);
        let k4v = f(&v4);
        let k4r = v4;
        for k in 0..6 {
            r[k] += dt / 6.0 * (k1r[k] + 2.0 * k2r[k] + 2.0 * k3r[k] + k4r[k]);
            v[k] += dt / 6.0 * (k1v[k] + 2.0 * k2v[k] + 2.0 * k3v[k] + k4v[k]);
        }
    }
    PlantState { r, v }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    #[test]
    fn one_step_equals_n_substeps(p in params(), s in state(), u in prop::array::uniform6(-2.0..2.0f64), h in 1e-4..0.5f64, n in 2usize..64) {
        let one = step(&p, &s, &u, h);
        let mut many = s;
        for _ in 0..n { many = step(&p, &many, &u, h / n as f64); }
        for k in 0..6 {
            prop_assert!((one.r[k] - many.r[k]).abs() <= 1e-12 * (1.0 + one.r[k].abs()), "r[{k}]: {} vs {}", one.r[k], many.r[k]);
            prop_assert!((one.v[k] - many.v[k]).abs() <= 1e-12 * (1.0 + one.v[k].abs()), "v[{k}]: {} vs {}", one.v[k], many.v[k]);
        }
    }

    #[test]
    fn exact_step_matches_fine_rk4(p in params(), s in state(), u in prop::array::uniform6(-2.0..2.0f64), h in 1e-3..0.2f64) {
        let exact = step(&p, &s, &u, h);
        let reference = rk4(&p, &s, &u, h, 2000);
        for k in 0..6 {
            prop_assert!((exact.r[k] - reference.r[k]).abs() <= 1e-9, "r[{k}]");
            prop_assert!((exact.v[k] - reference.v[k]).abs() <= 1e-9, "v[{k}]");
        }
    }
}

#[test]
fn paper_inner_loop_is_first_order_lag() {
    // v/v_cmd = 20/(s+20) from rest: v(t) = u (1 - e^{-20 t}), r(t) = r0 + u (t - (1 - e^{-20 t})/20).
    let p = PlantParams::default();
    let s0 = PlantState {
        r: [1.0, 0.0, 0.0, -1.0, 0.0, 0.0],
        v: [0.0; 6],
    };
    let u = [0.5, -0.25, 0.1, 0.0, 0.3, -0.2];
    let t = 0.37;
    let s = step(&p, &s0, &u, t);
    for k in 0..6 {
        let v = u[k] * (1.0 - (-20.0 * t).exp());
        let r = s0.r[k] + u[k] * (t - (1.0 - (-20.0 * t).exp()) / 20.0);
        assert!((s.v[k] - v).abs() < 1e-14);
        assert!((s.r[k] - r).abs() < 1e-14);
    }
}

#[test]
fn friction_cancels_only_with_compensation() {
    let s0 = PlantState {
        r: [0.0; 6],
        v: [0.0; 6],
    };
    let u = [1.0; 6];
    let with = PlantParams {
        b: 2.0,
        b_theta: 0.1,
        ..PlantParams::default()
    };
    let without = PlantParams {
        friction_compensation: false,
        ..with.clone()
    };
    let ideal = step(&PlantParams::default(), &s0, &u, 5.0);
    let a = step(&with, &s0, &u, 5.0);
    let b = step(&without, &s0, &u, 5.0);
    assert!((a.v[0] - ideal.v[0]).abs() < 1e-14);
    // Without compensation the loop droops to K m / (K m + b) = 20 / 22.
    assert!((b.v[0] - 20.0 / 22.0).abs() < 1e-9, "{}", b.v[0]);
}
