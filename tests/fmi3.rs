//! The FMI 3.0 FMUs behave exactly like the FMI 2.0 ones: the same runtime behind the other C
//! ABI. Closed loops through the native master equal the FMI 2.0 ones bit for bit, for every
//! preset, in pure FMI 3.0 and mixed 2.0/3.0 systems; the FMI 3.0 specifics (the independent
//! variable, arrays, value references of the wrong type, the refused event-mode and Model
//! Exchange calls, `fmi3DoStep`'s output arguments, self-termination) do what the standard says.

mod common;

use cluster_lpv::cosim::{master, Fmu, Trace};
use cluster_lpv::fmi::types::Status;
use common::*;
use std::path::PathBuf;

fn run(fmus: &[PathBuf], scenario_name: &str) -> master::RunResult {
    let mut sc = scenario(scenario_name);
    sc.stop_time = sc.stop_time.min(6.0);
    if fmus
        .iter()
        .any(|f| f.to_string_lossy().contains("Reference_"))
    {
        sc.signals.clear(); // the reference FMU drives what the signals drove
    }
    sc.validate().unwrap();
    master::simulate(fmus, &sc, Default::default(), None)
        .unwrap_or_else(|e| panic!("{fmus:?}: {e}"))
}

fn assert_same(a: &Trace, b: &Trace, what: &str) {
    assert_eq!(a.columns, b.columns, "{what}: columns");
    assert_eq!(a.rows(), b.rows(), "{what}: rows");
    for c in &a.columns {
        let (x, y) = (a.column(c).unwrap(), b.column(c).unwrap());
        let same = x.iter().zip(&y).all(|(p, q)| p.to_bits() == q.to_bits());
        assert!(
            same,
            "{what}: column {c} differs between FMI 2.0 and FMI 3.0"
        );
    }
}

#[test]
fn closed_loops_equal_the_fmi2_ones_bit_for_bit() {
    for name in PRESETS {
        let (c2, p2) = (controller_fmu(name), plant_fmu());
        let (c3, p3) = (fmi3(&c2), fmi3(&p2));
        let r2 = run(&[c2.clone(), p2.clone()], "paper");
        let r3 = run(&[c3.clone(), p3.clone()], "paper");
        assert!(r2.trace.rows() > 5000);
        assert_eq!(r2.connections, r3.connections, "{name}");
        assert_same(&r2.trace, &r3.trace, name);
        // mixed systems: an FMI 3.0 controller with an FMI 2.0 plant and the other way round
        assert_same(&r2.trace, &run(&[c3, p2], "paper").trace, name);
        assert_same(&r2.trace, &run(&[c2, p3], "paper").trace, name);
    }
}

#[test]
fn the_reference_fmu_drives_the_loop_in_fmi3_too() {
    let r2 = run(
        &[reference_fmu(), controller_fmu("lpv2"), plant_fmu()],
        "paper",
    );
    let r3 = run(
        &[
            fmi3(&reference_fmu()),
            fmi3(&controller_fmu("lpv2")),
            fmi3(&plant_fmu()),
        ],
        "paper",
    );
    assert_same(&r2.trace, &r3.trace, "reference + LPV2 + plant");
}

#[test]
fn time_is_the_independent_variable_and_cannot_be_set() {
    let fmu = Fmu::load(&fmi3(&plant_fmu())).unwrap();
    let time = fmu.description.variable("time").expect("a time variable");
    assert_eq!(time.causality, "independent");
    assert_eq!(time.value_reference, 0);
    let mut s = started(&fmu);
    let x1 = fmu.vr("c.xc").unwrap();
    for k in 0..3 {
        s.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    let v = s.get_real(&[0, x1, 0]).unwrap();
    assert!((v[0] - 0.03).abs() < 1e-15 && v[2] == v[0], "{v:?}");
    let e = s.set_real(&[0], &[1.0]).unwrap_err();
    assert_eq!(e.status, Some(Status::Error));
    assert!(
        e.messages
            .iter()
            .any(|m| m.contains("'time' is the independent variable")),
        "{e}"
    );
}

#[test]
fn the_initial_state_is_one_array_variable() {
    let fmu = Fmu::load(&fmi3(&controller_fmu("lpv2"))).unwrap();
    let x0 = fmu.description.variable("x0").expect("x0 array");
    let n = x0.array_len.expect("x0 has a Dimension");
    assert_eq!(n, 24);
    let err = fmu.vr("x0[3]").unwrap_err().to_string();
    assert!(
        err.contains("element of the FMI 3.0 array variable 'x0'"),
        "{err}"
    );
    // the whole array is set and got with one value reference and n values
    let mut s = fmu.instantiate("arr", false).unwrap();
    let vals: Vec<f64> = (0..n).map(|i| 1e-3 * i as f64).collect();
    s.set_real(&[x0.value_reference], &vals).unwrap();
    s.initialize(0.0, None).unwrap();
    let mut back = vec![0.0; n];
    s.get_real_into(&[x0.value_reference], &mut back).unwrap();
    assert_eq!(back, vals);
    // a count that does not match the array is refused, naming both
    let e = s.set_real(&[x0.value_reference], &vals[..3]).unwrap_err();
    assert!(
        e.messages
            .iter()
            .any(|m| m.contains("nValues = 3") && m.contains("hold 24")),
        "{e}"
    );
    // the same initial state through FMI 2.0 scalars gives the same first command
    let fmu2 = Fmu::load(&controller_fmu("lpv2")).unwrap();
    let mut s2 = fmu2.instantiate("scalars", false).unwrap();
    let x0s: Vec<u32> = (1..=n)
        .map(|i| fmu2.vr(&format!("x0[{i}]")).unwrap())
        .collect();
    s2.set_real(&x0s, &vals).unwrap();
    s2.initialize(0.0, None).unwrap();
    let mut s3 = fmu.instantiate("arr2", false).unwrap();
    s3.set_real(&[x0.value_reference], &vals).unwrap();
    s3.initialize(0.0, None).unwrap();
    let v2 = vrs(&fmu2, "v_cmd", &ROBOT);
    let v3 = vrs(&fmu, "v_cmd", &ROBOT);
    assert_eq!(s2.get_real(&v2).unwrap(), s3.get_real(&v3).unwrap());
}

#[test]
fn a_value_reference_of_another_type_is_refused_naming_it() {
    let fmu = Fmu::load(&fmi3(&controller_fmu("lpv2"))).unwrap();
    let mut s = started(&fmu);
    let flag = fmu.vr("out_of_design").unwrap();
    let e = s.get_real(&[flag]).unwrap_err();
    assert!(
        e.messages
            .iter()
            .any(|m| m.contains("'out_of_design', a Boolean variable, not Float64")),
        "{e}"
    );
    let mut s = started(&fmu);
    assert_eq!(s.get_boolean(&[flag]).unwrap(), vec![false]);
    let e = s.get_real(&[100_000]).unwrap_err();
    assert!(
        e.messages
            .iter()
            .any(|m| m.contains("value reference 100000")),
        "{e}"
    );
}

#[test]
fn unsupported_calls_return_fmi3_error_with_the_reason() {
    let fmu = Fmu::load(&fmi3(&plant_fmu())).unwrap();
    let api = fmu.api3().unwrap();
    for (name, call) in [
        ("fmi3EnterStepMode", api.fmi3EnterStepMode),
        ("fmi3EnterEventMode", api.fmi3EnterEventMode),
    ] {
        let s = started(&fmu);
        let st = unsafe { call(s.component()) };
        assert_eq!(st, Status::Error as i32, "{name}");
        let log = s.take_log();
        assert!(
            log.iter()
                .any(|r| r.message.contains(name) && r.message.contains("hasEventMode = false")),
            "{name}: {log:?}"
        );
    }
    // Model Exchange is not offered: fmi3InstantiateModelExchange returns NULL with the reason
    let lib = unsafe {
        libloading::Library::new(
            fmu.unzipped_dir()
                .join("binaries/x86_64-linux/TwoRoverPlant.so"),
        )
    }
    .unwrap();
    type InstME = unsafe extern "C" fn(
        *const i8,
        *const i8,
        *const i8,
        u8,
        u8,
        *mut std::ffi::c_void,
        Option<unsafe extern "C" fn(*mut std::ffi::c_void, i32, *const i8, *const i8)>,
    ) -> *mut std::ffi::c_void;
    let f: libloading::Symbol<InstME> =
        unsafe { lib.get(b"fmi3InstantiateModelExchange\0") }.unwrap();
    let p = unsafe {
        f(
            c"me".as_ptr(),
            c"{x}".as_ptr(),
            std::ptr::null(),
            0,
            0,
            std::ptr::null_mut(),
            None,
        )
    };
    assert!(p.is_null());
}

#[test]
fn do_step_reports_its_outputs_and_self_termination() {
    let fmu = Fmu::load(&fmi3(&fmu_dir().join("Terminating.fmu"))).unwrap();
    let api = fmu.api3().unwrap();
    let mut s = fmu.instantiate("term", false).unwrap();
    let end = fmu.vr("end_time").unwrap();
    s.set_real(&[end], &[0.05]).unwrap();
    s.initialize(0.0, None).unwrap();
    let (mut ev, mut term, mut early, mut last) = (7u8, 7u8, 7u8, -1.0);
    let mut t = 0.0;
    let mut seen = None;
    for _ in 0..100 {
        let st = unsafe {
            (api.fmi3DoStep)(
                s.component(),
                t,
                0.01,
                1,
                &mut ev,
                &mut term,
                &mut early,
                &mut last,
            )
        };
        assert_eq!(
            (ev, early),
            (0, 0),
            "eventHandlingNeeded and earlyReturn are false"
        );
        if term == 1 {
            seen = Some((st, last, t));
            break;
        }
        assert_eq!(st, Status::Ok as i32);
        t += 0.01;
        assert!(
            (last - t).abs() < 1e-12,
            "lastSuccessfulTime {last} after a step to {t}"
        );
    }
    let (st, last, t) = seen.expect("the FMU asked to terminate");
    assert_eq!(st, Status::Discard as i32);
    assert_eq!(last, t, "the step not taken ends where it started");
    // still in Step Mode: fmi3Terminate is allowed
    s.terminate().unwrap();
    // and the native master ends the run there, as with the FMI 2.0 FMU
    let mut sc = cluster_lpv::cosim::Scenario::parse(
        "name = 'end'\nstop_time = 20.0\nstep = 1.0\n[parameters]\nend_time = 9\n",
    )
    .unwrap();
    sc.signals.clear();
    let r = master::simulate(
        &[fmi3(&fmu_dir().join("Terminating.fmu"))],
        &sc,
        Default::default(),
        None,
    )
    .expect("a self-terminating FMI 3.0 FMU ends the run normally");
    let end = r.terminated.expect("the run reports who ended it");
    assert_eq!(
        (end.fmu.as_str(), end.time, end.last_successful_time),
        ("Terminating", 9.0, Some(9.0))
    );
    assert_eq!(
        r.trace.column("time").unwrap(),
        (0..=9).map(f64::from).collect::<Vec<_>>()
    );
}

/// FMI 3.0 lets a completed step ask to end the run (fmi3OK with `terminateSimulation`): the
/// master records the point the step reached and ends there, with the same trace as when the
/// next step is refused (FMI 2.0's only way, and `Terminating`'s default).
#[test]
fn a_completed_step_that_asks_to_end_ends_the_run_after_it() {
    let fmu3 = fmi3(&fmu_dir().join("Terminating.fmu"));
    let fmu = Fmu::load(&fmu3).unwrap();
    let api = fmu.api3().unwrap();
    let mut s = fmu.instantiate("complete", false).unwrap();
    let (end, mode) = (
        fmu.vr("end_time").unwrap(),
        fmu.vr("complete_last_step").unwrap(),
    );
    s.set_real(&[end], &[0.03]).unwrap();
    s.set_boolean(&[mode], &[true]).unwrap();
    s.initialize(0.0, None).unwrap();
    let (mut ev, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
    let mut statuses = vec![];
    for k in 0..3 {
        let st = unsafe {
            (api.fmi3DoStep)(
                s.component(),
                k as f64 * 0.01,
                0.01,
                1,
                &mut ev,
                &mut term,
                &mut early,
                &mut last,
            )
        };
        statuses.push((st, term, last));
    }
    assert_eq!(statuses[2].0, Status::Ok as i32, "{statuses:?}");
    assert_eq!(
        statuses[2].1, 1,
        "the step reaching end_time asks to end: {statuses:?}"
    );
    assert!((statuses[2].2 - 0.03).abs() < 1e-15);
    assert_eq!(
        s.get_real(&[fmu.vr("y").unwrap()]).unwrap(),
        vec![statuses[2].2]
    );

    let run = |path: PathBuf, complete: bool| {
        let mut sc = cluster_lpv::cosim::Scenario::parse(&format!(
            "name = 'end'\nstop_time = 20.0\nstep = 1.0\n[parameters]\nend_time = 9\ncomplete_last_step = {complete}\n"
        ))
        .unwrap();
        sc.signals.clear();
        master::simulate(&[path], &sc, Default::default(), None).unwrap()
    };
    let base = run(fmu_dir().join("Terminating.fmu"), false);
    for (path, complete) in [(fmu3.clone(), true), (fmu3, false)] {
        let r = run(path.clone(), complete);
        let end = r.terminated.as_ref().expect("the run reports who ended it");
        assert_eq!(
            (end.fmu.as_str(), end.time),
            ("Terminating", 9.0),
            "{path:?} {complete}"
        );
        assert_same(&base.trace, &r.trace, "self-terminated run");
    }
    // FMI 2.0 has no way to say so on a completed step: that run goes on to its stop time
    let r = run(fmu_dir().join("Terminating.fmu"), true);
    assert!(r.terminated.is_none());
    assert_eq!(r.trace.rows(), 21);
}
