//! The scenario-reference FMU gives the scenario reader's signal values: at the shared fixture's
//! times (tests/fixtures/signals.toml, stepped to with variable steps through the C ABI), and
//! at every communication point of the shipped scenarios when a master runs it; its signal
//! fields are parameters a user can change, checked as the reader checks them.

mod common;

use cluster_lpv::cosim::{master, Fmu, RunOptions, Scenario};
use cluster_lpv::models::reference;

fn export(text: &str, dir: &std::path::Path) -> std::path::PathBuf {
    let runtime = cluster_lpv::fmu::runtime::locate_runtime(None).unwrap();
    reference::export(text, &runtime, dir).unwrap().0
}

#[test]
fn the_fixture_values_at_the_fixture_times() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/signals.toml");
    let doc: toml::Table = std::fs::read_to_string(path).unwrap().parse().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let f = |v: &toml::Value| v.as_float().or(v.as_integer().map(|i| i as f64)).unwrap();
    for (i, case) in doc["case"].as_array().unwrap().iter().enumerate() {
        let name = case["name"].as_str().unwrap();
        let times: Vec<f64> = case["times"].as_array().unwrap().iter().map(f).collect();
        let values: Vec<f64> = case["values"].as_array().unwrap().iter().map(f).collect();
        let mut sc = toml::Table::new();
        sc.insert("name".into(), format!("case{i}").into());
        sc.insert("start_time".into(), times[0].into());
        sc.insert("stop_time".into(), (times[times.len() - 1] + 1.0).into());
        sc.insert(
            "step".into(),
            (times[times.len() - 1] + 1.0 - times[0]).into(),
        );
        let mut sigs = toml::Table::new();
        sigs.insert("x".into(), case["signal"].clone());
        sc.insert("signals".into(), toml::Value::Table(sigs));
        let fmu = Fmu::load(&export(&toml::to_string(&sc).unwrap(), dir.path())).unwrap();
        let vr = fmu.vr("x").unwrap();
        let mut s = fmu.instantiate("ref", false).unwrap();
        s.initialize(times[0], None).unwrap();
        assert_eq!(
            s.get_real(&[vr]).unwrap()[0],
            values[0],
            "{name} at t = {}",
            times[0]
        );
        for k in 1..times.len() {
            s.do_step(times[k - 1], times[k] - times[k - 1]).unwrap();
            assert_eq!(
                s.get_real(&[vr]).unwrap()[0],
                values[k],
                "{name} at t = {}",
                times[k]
            );
        }
    }
}

#[test]
fn a_master_sees_the_readers_values_at_every_point() {
    let dir = tempfile::tempdir().unwrap();
    for (name, text) in cluster_lpv::cosim::scenario::SHIPPED {
        let sc = Scenario::parse(text).unwrap();
        let fmu = export(text, dir.path());
        let mut alone = sc.clone();
        alone.signals.clear();
        alone.parameters.clear();
        let r = master::simulate(&[fmu], &alone, RunOptions::default(), None).unwrap();
        let t = r.trace.column("time").unwrap();
        for (key, sig) in &sc.signals {
            let y = r.trace.column(key).unwrap();
            for (k, (&tk, &yk)) in t.iter().zip(&y).enumerate() {
                let want = sig.at(tk);
                // steps and pulses exactly; a ramp evaluated at t_k + h vs t0 + (k+1) h to rounding
                assert!(
                    (yk - want).abs() <= 1e-12 * want.abs().max(1.0),
                    "{name} {key} at point {k} (t = {tk}): {yk} vs {want}"
                );
            }
        }
    }
}

#[test]
fn signal_fields_are_parameters_checked_at_initialisation() {
    let dir = tempfile::tempdir().unwrap();
    let text = cluster_lpv::cosim::scenario::SHIPPED[0].1;
    let fmu = Fmu::load(&export(text, dir.path())).unwrap();
    // a wider pulse: the reference stays high longer
    let (w, y) = (
        fmu.vr("c_ref.theta_c.width").unwrap(),
        fmu.vr("c_ref.theta_c").unwrap(),
    );
    let mut s = fmu.instantiate("ref", false).unwrap();
    s.set_real(&[w], &[5.0]).unwrap();
    s.initialize(0.0, None).unwrap();
    let mut t = 0.0;
    while t < 4.5 - 1e-12 {
        s.do_step(t, 0.5).unwrap();
        t += 0.5;
    }
    assert!(
        s.get_real(&[y]).unwrap()[0] > 1.5,
        "a 5 s pulse from 1 s is high at 4.5 s"
    );
    // a width of 0 is refused at initialisation, with the field named
    let mut s = fmu.instantiate("bad", false).unwrap();
    s.set_real(&[w], &[0.0]).unwrap();
    let e = s
        .initialize(0.0, None)
        .expect_err("width 0 must be refused");
    assert!(
        e.to_string()
            .contains("signals.\"c_ref.theta_c\".width = 0 must be positive"),
        "{e}"
    );
}
