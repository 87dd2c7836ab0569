//! The committed three-rover H-infinity controller (controllers/three/lpv3-any-heading.controller.json)
//! closes the loop on the three rovers of the paper's plant (`r' = v`, `v' = K (v_cmd - v)`,
//! eq. 17, stepped exactly with the command held) on scenarios/triangle.toml, sampled at
//! 1 ms: the controller as a run time would use it (scheduled on the measured
//! `s = sqrt(p q)`, `q/p`, `beta` and the heading rate `omega = J_theta_c v`, each clamped into
//! the box; the error's `(xc, yc)` turned by `-theta_c` in, each rover's planar command by
//! `+theta_c` out; its state stepped exactly with the error held). It tracks the translation,
//! the quarter turn and the flattening to `beta = 150` deg with errors of the moving channels a
//! fraction of the three-rover PI's on the same loop (the PI3 preset's gains,
//! `v_cmd = J^-1 (Kp e + Ki q)`), settles after the last ramp, keeps the side lengths and the
//! headings within a few millimetres and milliradians, and stays inside the design box. Numerics only: no controller FMU runs this design yet.

use cluster_lpv::cluster::{ClusterDefinition, ThreeRoverCluster};
use cluster_lpv::linalg::expm::Expm;
use cluster_lpv::lpv::artifact::{Artifact, ControllerData};
use cluster_lpv::lpv::artifact3::Artifact3;
use cluster_lpv::lpv::augmented3::{Point3, CLUSTER_PAIRS3, ROBOT_PAIRS3};
use cluster_lpv::lpv::controller3::zero_matrices;
use cluster_lpv::lpv::rotating::rotation;
use cluster_lpv::signals::scenario::Scenario;
use nalgebra::{DMatrix, DVector};
use std::path::Path;

/// The controllers' sampling step (s): the scenario's 10 ms is coarse for the H-infinity
/// controller's fast modes, as for the two-rover designs (run at 1 ms in the paper scenario).
const STEP: f64 = 1e-3;

const NAMES: [&str; 9] = [
    "xc", "yc", "theta_c", "p", "q", "beta", "phi1", "phi2", "phi3",
];

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A controller of the loop: the robot command for the measured formation, then its step.
trait Law {
    fn command(&mut self, c_ref: &[f64], r: &[f64], v: &[f64], h: f64) -> DVector<f64>;
}

struct Lpv3 {
    a: Artifact3,
    k: cluster_lpv::lpv::controller3::Lpv3Controller,
    x: DVector<f64>,
    expm: Expm,
}

impl Law for Lpv3 {
    fn command(&mut self, c_ref: &[f64], r: &[f64], v: &[f64], h: f64) -> DVector<f64> {
        let c = ThreeRoverCluster.forward(r).unwrap();
        let e = ThreeRoverCluster.error(c_ref, &c).unwrap();
        let j = ThreeRoverCluster.jacobian(r).unwrap();
        let omega = (j.row(2) * DVector::from_column_slice(v))[(0, 0)];
        let b = &self.a.scheduling_box;
        let p = Point3::of_shape(c[3], c[4], c[5], omega);
        let pt = Point3 {
            s: p.s.clamp(b.s_min, b.s_max),
            kappa: p.kappa.clamp(1.0 / b.kappa_max, b.kappa_max),
            beta: p.beta.clamp(b.beta_min, b.beta_max),
            omega: p.omega.clamp(-b.omega_max, b.omega_max),
        };
        let mut km = zero_matrices();
        self.k.evaluate(&pt, &mut km).unwrap();
        let th = c[2];
        let e_r = rotation(9, &CLUSTER_PAIRS3, -th) * DVector::from_vec(e);
        let u = rotation(9, &ROBOT_PAIRS3, th) * (&km.ck * &self.x);
        // the state over the step with e_r held: [x; e]' = [A B; 0 0] [x; e]
        let n = km.ak.nrows();
        let mut m = DMatrix::zeros(n + 9, n + 9);
        m.view_mut((0, 0), (n, n)).copy_from(&(&km.ak * h));
        m.view_mut((0, n), (n, 9)).copy_from(&(&km.bk * h));
        let phi = self.expm.compute(&m).unwrap();
        self.x = phi.view((0, 0), (n, n)) * &self.x + phi.view((0, n), (n, 9)) * e_r;
        u
    }
}

struct Pi3 {
    kp: [f64; 9],
    ki: [f64; 9],
    q: [f64; 9],
}

impl Law for Pi3 {
    fn command(&mut self, c_ref: &[f64], r: &[f64], _v: &[f64], h: f64) -> DVector<f64> {
        let c = ThreeRoverCluster.forward(r).unwrap();
        let e = ThreeRoverCluster.error(c_ref, &c).unwrap();
        let vc = DVector::from_fn(9, |i, _| self.kp[i] * e[i] + self.ki[i] * self.q[i]);
        for (q, e) in self.q.iter_mut().zip(&e) {
            *q += h * e;
        }
        ThreeRoverCluster.jacobian_inverse(r).unwrap() * vc
    }
}

/// Runs the loop; the errors `c_ref - c` at every communication point, and the largest `beta`.
fn run(law: &mut dyn Law, sc: &Scenario, k: f64) -> (Vec<f64>, Vec<[f64; 9]>, f64) {
    let c0: Vec<f64> = NAMES
        .iter()
        .map(|n| sc.parameters[&format!("c0.{n}")].as_real().unwrap())
        .collect();
    let mut r = ThreeRoverCluster.inverse(&c0).unwrap();
    let mut v = vec![0.0; 9];
    let h = STEP;
    let steps = ((sc.stop_time - sc.start_time) / h).round() as usize;
    let (mut ts, mut errs, mut beta_max) = (Vec::new(), Vec::new(), 0.0f64);
    let decay = (-k * h).exp();
    for i in 0..=steps {
        let t = sc.start_time + i as f64 * h;
        let c_ref: Vec<f64> = NAMES
            .iter()
            .map(|n| sc.signals[&format!("c_ref.{n}")].at(t))
            .collect();
        let c = ThreeRoverCluster.forward(&r).unwrap();
        let e = ThreeRoverCluster.error(&c_ref, &c).unwrap();
        ts.push(t);
        errs.push(std::array::from_fn(|i| e[i]));
        beta_max = beta_max.max(c[5]);
        if i == steps {
            break;
        }
        let u = law.command(&c_ref, &r, &v, h);
        // the exact step of r' = v, v' = K (u - v) with u held
        for j in 0..9 {
            let dv = v[j] - u[j];
            r[j] += u[j] * h + dv * (1.0 - decay) / k;
            v[j] = u[j] + dv * decay;
        }
    }
    (ts, errs, beta_max)
}

fn max_err(t: &[f64], e: &[[f64; 9]], ch: usize, t0: f64, t1: f64) -> f64 {
    t.iter()
        .zip(e)
        .filter(|(t, _)| (t0..=t1).contains(*t))
        .map(|(_, e)| e[ch].abs())
        .fold(0.0, f64::max)
}

#[test]
fn the_three_rover_hinf_controller_tracks_the_triangle_faster_than_the_pi() {
    let sc = Scenario::load(&root().join("scenarios/triangle.toml")).unwrap();
    let text =
        std::fs::read_to_string(root().join("controllers/three/lpv3-any-heading.controller.json"))
            .unwrap();
    let a = Artifact3::from_json(&text).unwrap();
    let k_inner = a.model.k;
    let mut lpv = Lpv3 {
        k: a.controller().unwrap(),
        x: DVector::zeros(36),
        expm: Expm::new(45),
        a,
    };
    let (t, e_lpv, beta_max) = run(&mut lpv, &sc, k_inner);
    let pi = std::fs::read_to_string(root().join("controllers/pi3.controller.json")).unwrap();
    let ControllerData::Pi3(g) = Artifact::from_json(&pi).unwrap().controller else {
        panic!("controllers/pi3.controller.json is not a PI3 artifact")
    };
    let mut pi = Pi3 {
        kp: g.kp,
        ki: g.ki,
        q: [0.0; 9],
    };
    let (_, e_pi, _) = run(&mut pi, &sc, k_inner);
    let mut report = String::new();
    for (ch, name) in NAMES.iter().enumerate() {
        let (lpv_motion, pi_motion) = (
            max_err(&t, &e_lpv, ch, 0.0, 22.0),
            max_err(&t, &e_pi, ch, 0.0, 22.0),
        );
        let (lpv_end, pi_end) = (
            max_err(&t, &e_lpv, ch, 27.0, 32.0),
            max_err(&t, &e_pi, ch, 27.0, 32.0),
        );
        report += &format!("{name}: motion {lpv_motion:.3e} (PI3 {pi_motion:.3e}), 27-32 s {lpv_end:.3e} (PI3 {pi_end:.3e})\n");
    }
    println!("{report}beta max {:.2} deg", beta_max.to_degrees());
    // the channels the scenario moves: measured 0.23 (xc, yc), 0.58 (theta_c) and 0.51 (beta)
    // times the PI's largest error during the motion; 5-10 s after the last ramp 0.09-0.38
    // times the PI's, within 2.3 % of the move (beta's slow tail, the W1 pole at 0.01 rad/s)
    for (ch, moved) in [
        (0, 4.0),
        (1, 2.0),
        (2, std::f64::consts::FRAC_PI_2),
        (5, std::f64::consts::FRAC_PI_2),
    ] {
        let (l, p) = (
            max_err(&t, &e_lpv, ch, 0.0, 22.0),
            max_err(&t, &e_pi, ch, 0.0, 22.0),
        );
        assert!(
            l < 0.7 * p,
            "{}: {l} against the PI's {p}\n{report}",
            NAMES[ch]
        );
        let (l, p) = (
            max_err(&t, &e_lpv, ch, 27.0, 32.0),
            max_err(&t, &e_pi, ch, 27.0, 32.0),
        );
        assert!(
            l < 0.5 * p && l < 0.03 * moved,
            "{}: {l} (PI {p})\n{report}",
            NAMES[ch]
        );
    }
    // the others stay small throughout: the side lengths (measured 8.3 mm, twice the PI's
    // 4.3 mm: the price of the faster shape) and the headings (3.0 mrad)
    for (ch, bound) in [(3, 0.015), (4, 0.015), (6, 0.01), (7, 0.01), (8, 0.01)] {
        let l = max_err(&t, &e_lpv, ch, 0.0, 32.0);
        assert!(l < bound, "{}: {l}\n{report}", NAMES[ch]);
    }
    assert!(
        beta_max < 165f64.to_radians(),
        "the loop left the box: beta {beta_max}"
    );
}
