//! Plant realism, checked against what the formulas predict: an inner loop tuned for 1 kg
//! driving 2 kg is the loop with K/2; the speed and acceleration limits hold and their stepping
//! stays exact (one long step equals many short ones); the measurement noise is reproducible
//! from its seed and has the stated spread; a delay shows the measurement of n steps before;
//! an FMU state restored mid-run continues identically. Off by default (the other test files
//! hold the default plant to the paper's).

mod common;

use cluster_lpv::cosim::{Fmu, Slave};

const V_CMD: [&str; 6] = [
    "v_cmd.x1",
    "v_cmd.y1",
    "v_cmd.theta1",
    "v_cmd.x2",
    "v_cmd.y2",
    "v_cmd.theta2",
];

fn outputs(f: &Fmu) -> Vec<u32> {
    f.description
        .model_variables
        .vars
        .iter()
        .filter(|v| v.causality == "output")
        .map(|v| v.value_reference)
        .collect()
}

/// A plant instance with the given Real and Integer parameters, initialised at t = 0.
fn plant(f: &Fmu, reals: &[(&str, f64)], ints: &[(&str, i32)]) -> Slave {
    let mut s = f.instantiate("p", false).unwrap();
    for (n, v) in reals {
        s.set_real(&[f.vr(n).unwrap()], &[*v]).unwrap();
    }
    for (n, v) in ints {
        s.set_integer(&[f.vr(n).unwrap()], &[*v]).unwrap();
    }
    s.initialize(0.0, None).unwrap();
    s
}

/// A command that switches sign and size every 0.3 s (all six channels).
fn command(t: f64) -> [f64; 6] {
    let k = (t / 0.3).floor();
    let sgn = if k as i64 % 2 == 0 { 1.0 } else { -1.0 };
    [
        3.0 * sgn,
        -2.0 * sgn,
        1.5 * sgn,
        -4.0 * sgn,
        2.5 * sgn,
        -sgn,
    ]
}

/// Runs `n` steps of `h`; returns every output after every step.
fn drive(f: &Fmu, s: &mut Slave, n: usize, h: f64) -> Vec<Vec<f64>> {
    let u = f.vrs(&V_CMD).unwrap();
    let out = outputs(f);
    let mut rows = vec![s.get_real(&out).unwrap()];
    for k in 0..n {
        let t = k as f64 * h;
        s.set_real(&u, &command(t)).unwrap();
        s.do_step(t, h).unwrap();
        rows.push(s.get_real(&out).unwrap());
    }
    rows
}

fn max_diff(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| x.iter().zip(y).map(|(p, q)| (p - q).abs()))
        .fold(0.0, f64::max)
}

#[test]
fn a_loop_tuned_for_half_the_mass_is_the_loop_with_half_the_gain() {
    let f = Fmu::load(&common::plant_fmu()).unwrap();
    let heavy = [("m1", 2.0), ("m2", 2.0), ("I1", 0.2), ("I2", 0.2)];
    let mut a = nominal(&f, &heavy);
    let mut b = plant(&f, &[("K", 10.0)], &[]);
    let d = max_diff(
        &drive(&f, &mut a, 2000, 1e-3),
        &drive(&f, &mut b, 2000, 1e-3),
    );
    assert!(d < 1e-12, "mismatched loop vs K/2: {d}");
    // and it is not the nominal loop
    let mut c = plant(&f, &[], &[]);
    let mut a2 = nominal(&f, &heavy);
    assert!(
        max_diff(
            &drive(&f, &mut a2, 500, 1e-3),
            &drive(&f, &mut c, 500, 1e-3)
        ) > 1e-3
    );
    // without inner_loop_nominal the loop knows the true body: the mass has no effect (the paper)
    let mut p = plant(&f, &heavy, &[]);
    let mut q = plant(&f, &[], &[]);
    assert_eq!(drive(&f, &mut p, 500, 1e-3), drive(&f, &mut q, 500, 1e-3));
}

/// A plant whose inner loop is tuned for the nominal body (the defaults: 1 kg, 0.1 kg m^2).
fn nominal(f: &Fmu, reals: &[(&str, f64)]) -> Slave {
    let mut s = f.instantiate("nominal", false).unwrap();
    s.set_boolean(&[f.vr("inner_loop_nominal").unwrap()], &[true])
        .unwrap();
    for (n, v) in reals {
        s.set_real(&[f.vr(n).unwrap()], &[*v]).unwrap();
    }
    s.initialize(0.0, None).unwrap();
    s
}

#[test]
fn limits_hold_and_stay_exact() {
    let f = Fmu::load(&common::plant_fmu()).unwrap();
    let lim = [
        ("v_max_translation", 1.0),
        ("v_max_rotation", 0.5),
        ("a_max_translation", 2.0),
        ("a_max_rotation", 1.0),
    ];
    let vel = f
        .vrs(&["v.x1", "v.y1", "v.theta1", "v.x2", "v.y2", "v.theta2"])
        .unwrap();
    let u = f.vrs(&V_CMD).unwrap();
    let mut s = plant(&f, &lim, &[]);
    let h = 1e-3;
    let mut prev = s.get_real(&vel).unwrap();
    for k in 0..3000 {
        let t = k as f64 * h;
        s.set_real(&u, &command(t)).unwrap();
        s.do_step(t, h).unwrap();
        let v = s.get_real(&vel).unwrap();
        for j in 0..6 {
            let (vmax, amax) = if j % 3 == 2 { (0.5, 1.0) } else { (1.0, 2.0) };
            assert!(
                v[j].abs() <= vmax + 1e-12,
                "speed {} > {vmax} at t = {t}",
                v[j]
            );
            assert!(
                (v[j] - prev[j]).abs() / h <= amax * (1.0 + 1e-9),
                "acceleration {} > {amax}",
                (v[j] - prev[j]) / h
            );
        }
        prev = v;
    }
    // a command held over 50 ms: one step of 50 ms equals 50 steps of 1 ms
    let out = outputs(&f);
    let mut one = plant(&f, &lim, &[]);
    let mut many = plant(&f, &lim, &[]);
    for k in 0..20 {
        let t0 = k as f64 * 0.05;
        let cmd = command(t0 * 7.0);
        one.set_real(&u, &cmd).unwrap();
        one.do_step(t0, 0.05).unwrap();
        many.set_real(&u, &cmd).unwrap();
        for i in 0..50 {
            many.do_step(t0 + i as f64 * 1e-3, 1e-3).unwrap();
        }
        let (a, b) = (one.get_real(&out).unwrap(), many.get_real(&out).unwrap());
        let d = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        assert!(
            d < 1e-11,
            "one step vs 50 steps differ by {d} at t = {}",
            t0 + 0.05
        );
    }
}

#[test]
fn noise_is_reproducible_and_has_its_spread() {
    let f = Fmu::load(&common::plant_fmu()).unwrap();
    let noisy = [("noise_position", 0.01), ("noise_heading", 0.002)];
    let run = |seed: i32| {
        let mut s = plant(&f, &noisy, &[("noise_seed", seed)]);
        drive(&f, &mut s, 20_000, 1e-3)
    };
    let (a, b, c) = (run(7), run(7), run(8));
    assert_eq!(a, b, "the same seed gives the same noise");
    assert!(max_diff(&a, &c) > 1e-3, "another seed gives other noise");
    let mut clean = plant(&f, &[], &[]);
    let truth = drive(&f, &mut clean, 20_000, 1e-3);
    // r.* are the first six outputs: the noise is their difference from the clean run
    for (j, sigma) in [(0, 0.01), (2, 0.002), (4, 0.01)] {
        let e: Vec<f64> = a.iter().zip(&truth).map(|(x, y)| x[j] - y[j]).collect();
        let n = e.len() as f64;
        let mean = e.iter().sum::<f64>() / n;
        let sd = (e.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n).sqrt();
        assert!(
            mean.abs() < 4.0 * sigma / n.sqrt(),
            "channel {j}: mean {mean}"
        );
        assert!(
            (sd / sigma - 1.0).abs() < 0.03,
            "channel {j}: sd {sd} for sigma {sigma}"
        );
    }
    // v.* carry no noise
    assert!(a.iter().zip(&truth).all(|(x, y)| x[6..12] == y[6..12]));
}

#[test]
fn a_delay_shows_the_measurement_of_n_steps_before() {
    let f = Fmu::load(&common::plant_fmu()).unwrap();
    let mut d = plant(&f, &[], &[("delay_steps", 5)]);
    let mut c = plant(&f, &[], &[]);
    let (delayed, clean) = (drive(&f, &mut d, 400, 1e-3), drive(&f, &mut c, 400, 1e-3));
    for k in 0..delayed.len() {
        let want = &clean[k.saturating_sub(5)];
        assert_eq!(&delayed[k], want, "point {k}");
    }
}

#[test]
fn a_restored_state_continues_noise_and_delay_identically() {
    let f = Fmu::load(&common::plant_fmu()).unwrap();
    let setup = |s: &str| {
        plant(
            &f,
            &[("noise_position", 0.01), ("a_max_translation", 3.0)],
            &[("delay_steps", 3), ("noise_seed", s.len() as i32)],
        )
    };
    let mut a = setup("ab");
    let _ = drive(&f, &mut a, 100, 1e-3);
    let state = a.get_fmu_state().unwrap();
    let bytes = a.serialize_fmu_state(&state).unwrap();
    let rest_a = drive_from(&f, &mut a, 100, 200);
    let mut b = setup("ab");
    let st = b.deserialize_fmu_state(&bytes).unwrap();
    b.set_fmu_state(&st).unwrap();
    let rest_b = drive_from(&f, &mut b, 100, 200);
    assert_eq!(rest_a, rest_b);
}

fn drive_from(f: &Fmu, s: &mut Slave, from: usize, to: usize) -> Vec<Vec<f64>> {
    let u = f.vrs(&V_CMD).unwrap();
    let out = outputs(f);
    (from..to)
        .map(|k| {
            let t = k as f64 * 1e-3;
            s.set_real(&u, &command(t)).unwrap();
            s.do_step(t, 1e-3).unwrap();
            s.get_real(&out).unwrap()
        })
        .collect()
}

#[test]
fn bad_realism_parameters_are_named() {
    let f = Fmu::load(&common::plant_fmu()).unwrap();
    for (reals, ints, needle) in [
        (
            vec![("m1_nom", 0.0)],
            vec![],
            "parameter m1_nom = 0 must be finite and > 0",
        ),
        (
            vec![("a_max_rotation", -1.0)],
            vec![],
            "parameter a_max_rotation = -1 must be finite and >= 0",
        ),
        (
            vec![("noise_heading", -0.1)],
            vec![],
            "parameter noise_heading = -0.1",
        ),
        (
            vec![],
            vec![("delay_steps", -2)],
            "parameter delay_steps = -2",
        ),
        (vec![("b_nom", 100.0)], vec![], "over-compensates"),
    ] {
        let mut s = f.instantiate("bad", false).unwrap();
        s.set_boolean(&[f.vr("inner_loop_nominal").unwrap()], &[true])
            .unwrap();
        for (n, v) in &reals {
            s.set_real(&[f.vr(n).unwrap()], &[*v]).unwrap();
        }
        for (n, v) in &ints {
            s.set_integer(&[f.vr(n).unwrap()], &[*v]).unwrap();
        }
        let e = s.initialize(0.0, None).expect_err(needle);
        assert!(e.to_string().contains(needle), "'{e}' lacks '{needle}'");
    }
}
