//! Scenario files and the master, as a user meets them: every bad input is one line naming the
//! field and the reason; Boolean, Integer and String parameters reach the FMUs in their own
//! type; an FMU that ends the simulation itself ends the run normally with the trace up to that
//! point; `output_interval` records every k-th point.

mod common;

use cluster_lpv::cosim::scenario::ParamValue;
use cluster_lpv::cosim::{master, RunOptions, Scenario};
use common::*;

fn err(text: &str) -> String {
    let e = Scenario::parse(text)
        .expect_err("must be refused")
        .to_string();
    assert_eq!(e.lines().count(), 1, "one line: {e}");
    e
}

const HEAD: &str = "name = 'x'\nstop_time = 1.0\n";

#[test]
fn bad_signals_name_the_signal_the_field_and_the_reason() {
    let e = err(&format!(
        "{HEAD}[signals]\n\"c_ref.d\" = {{ kind = 'stair', t = 1.0 }}\n"
    ));
    assert!(e.contains("signals.\"c_ref.d\".kind = \"stair\": unknown signal kind (one of step | pulses | ramp)"), "{e}");
    let e = err(&format!(
        "{HEAD}[signals]\n\"c_ref.d\" = {{ kind = 'step', t = 1.0, to = 2.0 }}\n"
    ));
    assert!(
        e.contains("signals.\"c_ref.d\": missing field 'from' (a step signal needs t, from, to)"),
        "{e}"
    );
    let e = err(&format!("{HEAD}[signals]\n\"c_ref.d\" = {{ kind = 'step', t = 1.0, from = 0.0, to = 2.0, width = 3.0 }}\n"));
    assert!(
        e.contains("signals.\"c_ref.d\".width: not a field of a step signal"),
        "{e}"
    );
    let e = err(&format!("{HEAD}[signals]\n\"c_ref.d\" = {{ t = 1.0 }}\n"));
    assert!(e.contains("missing field 'kind'"), "{e}");
    let e = err(&format!("{HEAD}[signals]\n\"c_ref.d\" = 'high'\n"));
    assert!(e.contains("a signal is a number or a table"), "{e}");
    let e = err(&format!("{HEAD}[signals]\n\"c_ref.d\" = {{ kind = 'pulses', start = [1.0, 'a'], width = 1.0, low = 0.0, high = 1.0 }}\n"));
    assert!(
        e.contains("signals.\"c_ref.d\".start: \"a\" is not a number"),
        "{e}"
    );
    let e = err(&format!("{HEAD}typo = 3\n"));
    assert!(
        e.contains("line 3") && e.contains("unknown field `typo`"),
        "{e}"
    );
}

#[test]
fn parameters_keep_their_type() {
    let sc = Scenario::parse(&format!(
        "{HEAD}[parameters]\nstrict_scheduling = true\n\"c0.d\" = 2\nr = 0.5\nlabel = 'a'\n"
    ))
    .unwrap();
    assert_eq!(
        sc.parameters["strict_scheduling"],
        ParamValue::Boolean(true)
    );
    assert_eq!(sc.parameters["c0.d"], ParamValue::Integer(2));
    assert_eq!(sc.parameters["r"], ParamValue::Real(0.5));
    assert_eq!(sc.parameters["label"], ParamValue::String("a".into()));
    let e = err(&format!("{HEAD}[parameters]\nx = [1.0]\n"));
    assert!(
        e.contains("parameters.\"x\" = [1.0]: a parameter is a number, true/false or a string"),
        "{e}"
    );
}

fn with_params(base: &str, params: &[(&str, ParamValue)]) -> Scenario {
    let mut sc = scenario(base);
    for (k, v) in params {
        sc.parameters.insert(k.to_string(), v.clone());
    }
    sc
}

#[test]
fn a_boolean_parameter_reaches_the_fmu() {
    // strict scheduling: the paper-window LPV1 in the turning scenario leaves its heading window
    // at 3.9 s; strict, that is an error of fmi2DoStep instead of a clamp and a warning
    let mut sc = with_params(
        "turning",
        &[("strict_scheduling", ParamValue::Boolean(true))],
    );
    sc.stop_time = 6.0;
    let e = master::simulate(
        &[controller_fmu("lpv1"), plant_fmu()],
        &sc,
        RunOptions::default(),
        None,
    )
    .err()
    .expect("strict scheduling must stop the run");
    assert!(matches!(e, master::MasterError::Call(_)), "{e:?}");
    let e = e.to_string();
    assert!(e.contains("fmi2DoStep"), "{e}");
    sc.parameters
        .insert("strict_scheduling".into(), ParamValue::Boolean(false));
    let r = master::simulate(
        &[controller_fmu("lpv1"), plant_fmu()],
        &sc,
        RunOptions::default(),
        None,
    )
    .unwrap();
    assert!(
        r.messages.iter().any(|m| m.message.contains("outside")),
        "{:?}",
        r.messages
    );
}

#[test]
fn a_parameter_of_the_wrong_type_is_refused_by_name() {
    let sc = with_params("paper", &[("strict_scheduling", ParamValue::Real(1.5))]);
    let e = master::simulate(
        &[controller_fmu("lpv2"), plant_fmu()],
        &sc,
        RunOptions::default(),
        None,
    )
    .err()
    .unwrap();
    assert!(matches!(e, master::MasterError::Plan(_)), "{e:?}");
    let e = e.to_string();
    assert!(
        e.contains("parameters.\"strict_scheduling\" = 1.5: ClusterLpv_LPV2.strict_scheduling is a Boolean parameter, give true or false"),
        "{e}"
    );
    let sc = with_params("paper", &[("c0.d", ParamValue::Boolean(true))]);
    let e = master::simulate(
        &[controller_fmu("lpv2"), plant_fmu()],
        &sc,
        RunOptions::default(),
        None,
    )
    .err()
    .unwrap()
    .to_string();
    assert!(e.contains("is a Real parameter, give a number"), "{e}");
}

fn terminating_run(interval: usize) -> master::RunResult {
    let mut sc =
        Scenario::parse("name = 'end'\nstop_time = 20.0\nstep = 1.0\n[parameters]\nend_time = 9\n")
            .unwrap();
    sc.signals.clear();
    master::simulate(
        &[fmu_dir().join("Terminating.fmu")],
        &sc,
        RunOptions {
            output_interval: interval,
            ..Default::default()
        },
        None,
    )
    .expect("a self-terminating FMU ends the run normally")
}

#[test]
fn a_self_terminating_fmu_ends_the_run_with_the_trace_so_far() {
    let r = terminating_run(1);
    let end = r.terminated.as_ref().expect("the run reports who ended it");
    assert_eq!(end.fmu, "Terminating");
    assert_eq!(end.time, 9.0);
    assert_eq!(end.last_successful_time, Some(9.0));
    let t = r.trace.column("time").unwrap();
    let y = r.trace.column("y").unwrap();
    assert_eq!(t, (0..=9).map(f64::from).collect::<Vec<_>>());
    assert_eq!(y, t, "y = t up to the end");
}

#[test]
fn output_interval_records_every_kth_point_and_the_last() {
    let r = terminating_run(4);
    assert_eq!(r.trace.column("time").unwrap(), vec![0.0, 4.0, 8.0, 9.0]);
    let sc = scenario("paper");
    let full = master::simulate(
        &[controller_fmu("pi"), plant_fmu()],
        &sc,
        RunOptions::default(),
        None,
    )
    .unwrap();
    let thin = master::simulate(
        &[controller_fmu("pi"), plant_fmu()],
        &sc,
        RunOptions {
            output_interval: 7,
            ..Default::default()
        },
        None,
    )
    .unwrap();
    let w = full.trace.columns.len();
    assert_eq!(thin.trace.columns, full.trace.columns);
    let n = full.trace.rows();
    let kept: Vec<usize> = (0..n).filter(|k| k % 7 == 0 || *k == n - 1).collect();
    assert_eq!(thin.trace.rows(), kept.len());
    for (i, &k) in kept.iter().enumerate() {
        assert_eq!(
            thin.trace.data[i * w..(i + 1) * w],
            full.trace.data[k * w..(k + 1) * w],
            "row {k}"
        );
    }
}

#[test]
fn shipped_scenarios_load_by_name() {
    let sc = Scenario::load(std::path::Path::new("turning")).unwrap();
    assert_eq!(sc.name, "turning");
    assert_eq!(sc, scenario("turning"));
    let e = Scenario::load(std::path::Path::new("nosuch"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("no such scenario file (shipped scenarios: paper, turning, triangle)"),
        "{e}"
    );
}
