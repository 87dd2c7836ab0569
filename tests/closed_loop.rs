//! The paper's closed loop, co-simulated natively (controller FMU + plant FMU through the
//! libloading importer and the fixed-step master).

mod common;

use cluster_lpv::cosim::{master, metrics, Scenario, Trace};
use common::*;

fn run(ctrl: &str, sc: &Scenario) -> master::RunResult {
    master::simulate(
        &[controller_fmu(ctrl), plant_fmu()],
        sc,
        Default::default(),
        None,
    )
    .unwrap_or_else(|e| panic!("{ctrl}: {e}"))
}

fn with_step(h: f64) -> Scenario {
    let mut sc = scenario("paper");
    sc.step = h;
    sc.validate().unwrap();
    sc
}

/// Largest |a - b| of a column at the communication points both traces share.
fn max_diff_common(a: &Trace, b: &Trace, col: &str) -> f64 {
    let (ta, tb) = (a.column("time").unwrap(), b.column("time").unwrap());
    let (ya, yb) = (a.column(col).unwrap(), b.column(col).unwrap());
    let mut m: f64 = 0.0;
    let mut j = 0;
    for (i, t) in ta.iter().enumerate() {
        while j < tb.len() && tb[j] < t - 1e-9 {
            j += 1;
        }
        if j < tb.len() && (tb[j] - t).abs() < 1e-9 {
            m = m.max((ya[i] - yb[j]).abs());
        }
    }
    m
}

#[test]
fn default_connections_and_trace_columns() {
    let sc = scenario("paper");
    let r = run("lpv1", &sc);
    assert_eq!(r.connections.len(), 12, "{:?}", r.connections);
    assert!(r
        .connections
        .contains(&"ClusterLpv_LPV1.v_cmd.x1 -> TwoRoverPlant.v_cmd.x1".to_string()));
    assert!(r
        .connections
        .contains(&"TwoRoverPlant.c.theta_c -> ClusterLpv_LPV1.c.theta_c".to_string()));
    assert_eq!(r.trace.rows(), 25_001);
    for col in [
        "time",
        "c_ref.theta_c",
        "c.theta_c",
        "v_cmd_cluster.theta_c",
        "v_cmd.x1",
        "rho_d",
        "rho_theta_c",
        "out_of_design",
    ] {
        assert!(r.trace.column_index(col).is_some(), "no column {col}");
    }
    // the master drives the references exactly as the scenario says
    let t = r.trace.column("time").unwrap();
    let th = r.trace.column("c_ref.theta_c").unwrap();
    let i = t.iter().position(|&x| (x - 2.0).abs() < 1e-9).unwrap();
    assert_eq!(th[i], std::f64::consts::FRAC_PI_2);
    assert!(r.trace.data.iter().all(|x| x.is_finite()));
}

/// Every reference change is followed: at the end of each hold segment the error is below 8 %
/// of the step (measured: the 3 s theta_c pulses end 2.6-4 % short for the LPV designs, W1's
/// pole at 0.01 rad/s is not an integrator and the slow tail is real; the PI's d step is
/// still 6.3 % off when the next pulse starts 5 s later) and the loop is bounded.
#[test]
fn paper_scenario_is_stable_and_follows_every_reference_change() {
    let sc = scenario("paper");
    for ctrl in PRESETS {
        let r = run(ctrl, &sc);
        let ms = metrics::scenario_metrics(&r.trace, &sc).unwrap();
        assert_eq!(ms.len(), 5, "two pulses (up and down) and the d step");
        for m in &ms {
            let rel = (m.final_error / (m.to - m.from)).abs();
            assert!(
                rel < 0.08,
                "{ctrl}: {} step at {} s ends {:.2} % off",
                m.signal,
                m.t_step,
                rel * 100.0
            );
            // measured: paper window and PI 1.1-2.1 s; any heading 0.39-0.83 s
            assert!(
                m.rise_time.is_some_and(|r| r > 0.3 && r < 3.0),
                "{ctrl}: {m:?}"
            );
            assert!(m.overshoot_pct < 10.0, "{ctrl}: {m:?}");
        }
        // stable: after the last change the error decays; the last 2 s move little
        let t = r.trace.column("time").unwrap();
        let e = r.trace.column("e.theta_c").unwrap();
        let d = r.trace.column("e.d").unwrap();
        let at = |x: f64| t.iter().position(|&s| (s - x).abs() < 1e-9).unwrap();
        // (the any-heading designs have settled to under 1 mrad by 20 s: W1's slow tail)
        assert!(
            e[at(25.0)].abs() < e[at(20.0)].abs().max(1e-3),
            "{ctrl}: theta_c error decays: {} at 20 s, {} at 25 s",
            e[at(20.0)],
            e[at(25.0)]
        );
        // 7 s after the last change: LPV 0.05 deg, the PI (integral zero at 0.08 rad/s) 1.6 deg
        assert!(
            e[at(25.0)].abs() < 2.5f64.to_radians(),
            "{ctrl}: theta_c error {} rad at 25 s",
            e[at(25.0)]
        );
        // d: LPV 0.05 m, the PI 0.11 m at 25 s, of the 4 m step
        assert!(
            d[at(25.0)].abs() < 0.16,
            "{ctrl}: d error {} at the end",
            d[at(25.0)]
        );
        // References held at 0: the centre is decoupled from the shape exactly (it stays put);
        // the rovers' relative headings swing during the turns (paper-window LPV: up to 0.15
        // rad; any heading, turning twice as fast: up to 0.23 rad).
        for (col, bound) in [
            ("c.xc", 1e-9),
            ("c.yc", 1e-9),
            ("c.phi1", 0.3),
            ("c.phi2", 0.3),
        ] {
            let y = r.trace.column(col).unwrap();
            let m = y.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            assert!(m < bound, "{ctrl}: {col} (reference 0) reaches {m}");
        }
    }
}

/// Halving the communication step changes the traces by less than 2e-3 (in m, rad, m/s)
/// at the shared points: the only approximation is the zero-order hold of the exchanged
/// signals over a step, an O(h) effect.
#[test]
fn halving_the_communication_step_changes_little() {
    for ctrl in ["lpv1", "pi"] {
        let a = run(ctrl, &with_step(1e-3)).trace;
        let b = run(ctrl, &with_step(5e-4)).trace;
        let mut worst: (f64, &str) = (0.0, "");
        for col in ["c.xc", "c.yc", "c.theta_c", "c.d", "c.phi1", "c.phi2"] {
            let m = max_diff_common(&a, &b, col);
            if m > worst.0 {
                worst = (m, col);
            }
        }
        println!(
            "{ctrl}: halving the step: max change {:.3e} in {}",
            worst.0, worst.1
        );
        assert!(worst.0 < 2e-3, "{ctrl}: {worst:?}");
    }
}

/// The controller FMU driven at 50 ms (50x its default step) stays stable and bounded, and is
/// exact: with inputs piecewise constant on the 50 ms grid, 1 step of 50 ms and 50 steps of
/// 1 ms give the same outputs (to rounding). Inputs: the measurements and references of the
/// 1 ms closed-loop run, sampled every 50 ms.
#[test]
fn controller_fmu_at_fifty_times_its_step_is_exact_and_bounded() {
    use cluster_lpv::cosim::Fmu;
    let sc = scenario("paper");
    for ctrl in ["lpv1", "lpv2"] {
        let cl = run(ctrl, &sc).trace;
        let fmu = Fmu::load(&controller_fmu(ctrl)).unwrap();
        let ins: Vec<String> = names("c_ref", &CLUSTER)
            .into_iter()
            .chain(names("c", &CLUSTER))
            .collect();
        let in_vr: Vec<u32> = ins.iter().map(|n| fmu.vr(n).unwrap()).collect();
        let out_vr: Vec<u32> = names("v_cmd", &ROBOT)
            .iter()
            .map(|n| fmu.vr(n).unwrap())
            .collect();
        let cols: Vec<Vec<f64>> = ins.iter().map(|n| cl.column(n).unwrap()).collect();
        let drive = |sub: usize| -> Vec<f64> {
            let mut s = fmu.instantiate("c", false).unwrap();
            s.set_real(&[fmu.vr("rho_tolerance").unwrap()], &[0.0])
                .unwrap();
            s.initialize(0.0, None).unwrap();
            let h = 0.05 / sub as f64;
            let mut out = Vec::new();
            for k in 0..500 {
                let u: Vec<f64> = cols.iter().map(|c| c[k * 50]).collect(); // held over 50 ms
                s.set_real(&in_vr, &u).unwrap();
                for j in 0..sub {
                    let t = k as f64 * 0.05 + j as f64 * h;
                    s.do_step(t, h).unwrap();
                }
                out.extend(s.get_real(&out_vr).unwrap());
            }
            out
        };
        let coarse = drive(1);
        let fine = drive(50);
        let scale = fine.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let err = coarse
            .iter()
            .zip(&fine)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        println!("{ctrl}: 50 ms vs 50 x 1 ms: max |diff| {err:.2e} (outputs up to {scale:.3})");
        assert!(
            coarse.iter().all(|x| x.is_finite() && x.abs() < 100.0),
            "{ctrl}: bounded"
        );
        assert!(err <= 1e-9 * scale.max(1.0), "{ctrl}: {err:e}");
    }
}

/// The sampled-data closed loop (outputs exchanged every h, held in between) stays stable at
/// 20 ms, 20x the default, for every controller, and at 50 ms for the PI. At 50 ms the LPV
/// loops are unstable: that is the sampled-data limit of their bandwidth (the phi channels),
/// not the discretisation, which is exact (previous test).
#[test]
fn closed_loop_at_coarse_communication_steps() {
    for (ctrl, h) in [("lpv1", 0.02), ("lpv2", 0.02), ("pi", 0.02), ("pi", 0.05)] {
        let sc = with_step(h);
        let r = run(ctrl, &sc);
        assert!(r.trace.data.iter().all(|x| x.is_finite()), "{ctrl}");
        for m in metrics::scenario_metrics(&r.trace, &sc).unwrap() {
            let rel = (m.final_error / (m.to - m.from)).abs();
            assert!(
                rel < 0.08,
                "{ctrl} at h = {h}: {} step at {} s ends {:.1} % off",
                m.signal,
                m.t_step,
                rel * 100.0
            );
        }
        let v = r.trace.column("v_cmd.theta1").unwrap();
        assert!(
            v.iter().all(|x| x.abs() < 10.0),
            "{ctrl} at {h}: bounded command"
        );
    }
}

#[test]
fn trace_csv_round_trips() {
    let mut sc = scenario("paper");
    sc.stop_time = 0.5;
    let r = run("pi", &sc);
    let p = std::env::temp_dir().join(format!("clpv-trace-{}.csv", std::process::id()));
    r.trace.write_csv(&p).unwrap();
    let back = Trace::read_csv(&p).unwrap();
    assert_eq!(
        back, r.trace,
        "shortest round-trip formatting loses nothing"
    );
    std::fs::remove_file(&p).ok();
}

#[test]
fn master_reports_bad_scenarios_clearly() {
    let mut sc = scenario("paper");
    sc.signals.insert(
        "c_ref.nope".into(),
        cluster_lpv::cosim::scenario::Signal::Constant(1.0),
    );
    let e = master::simulate(
        &[controller_fmu("lpv1"), plant_fmu()],
        &sc,
        Default::default(),
        None,
    )
    .err()
    .unwrap();
    assert!(matches!(e, master::MasterError::Plan(_)), "{e:?}");
    let e = e.to_string();
    assert!(e.contains("'c_ref.nope' drives no input"), "{e}");

    let mut sc = scenario("paper");
    sc.connections.push([
        "TwoRoverPlant.c.d".into(),
        "ClusterLpv_LPV1.out_of_design".into(),
    ]);
    let e = master::simulate(
        &[controller_fmu("lpv1"), plant_fmu()],
        &sc,
        Default::default(),
        None,
    )
    .err()
    .unwrap();
    assert!(matches!(e, master::MasterError::Plan(_)), "{e:?}");
    let e = e.to_string();
    assert!(e.contains("is not an input"), "{e}");

    let mut sc = scenario("paper");
    sc.connections.push([
        "ClusterLpv_LPV1.out_of_design".into(),
        "TwoRoverPlant.v_cmd.x1".into(),
    ]);
    let e = master::simulate(
        &[controller_fmu("lpv1"), plant_fmu()],
        &sc,
        Default::default(),
        None,
    )
    .err()
    .unwrap();
    assert!(matches!(e, master::MasterError::Plan(_)), "{e:?}");
    let e = e.to_string();
    assert!(e.contains("incompatible types"), "{e}");

    let e = master::simulate(
        &[std::path::PathBuf::from("/nonexistent.fmu")],
        &scenario("paper"),
        Default::default(),
        None,
    )
    .err()
    .unwrap();
    assert!(matches!(e, master::MasterError::Load(_)), "{e:?}");
    let e = e.to_string();
    assert!(e.contains("/nonexistent.fmu"), "{e}");

    // the scenario seam's typed errors: the kind and the field, with the message
    use cluster_lpv::cosim::ScenarioError;
    let e = Scenario::parse("name = 'x'\nstop_time = 1.0\nstep = 0.3\n").unwrap_err();
    assert!(
        matches!(&e, ScenarioError::Invalid { field, .. } if field == "step"),
        "{e:?}"
    );
    assert!(e.to_string().contains("whole number of steps"), "{e}");
    let e = Scenario::parse("name = 'x'\nstop_time = 1.0\nbogus = 1\n").unwrap_err();
    assert!(matches!(e, ScenarioError::Syntax(_)), "{e:?}");
    assert!(e.to_string().contains("bogus"), "{e}");
    let e = Scenario::parse("name = 'x'\nstop_time = 1.0\n[signals]\n\"a\" = { kind = \"pulses\", start = [0.1], width = -1.0, low = 0.0, high = 1.0 }\n").unwrap_err();
    assert!(
        matches!(&e, ScenarioError::Invalid { field, .. } if field == "signals.\"a\""),
        "{e:?}"
    );
    assert!(e.to_string().contains("width"), "{e}");
    let e = Scenario::load(std::path::Path::new("/nonexistent/s.toml")).unwrap_err();
    assert!(matches!(e, ScenarioError::Read { .. }), "{e:?}");
}
