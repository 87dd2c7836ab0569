//! Property-based fuzzing of the C API through the libloading importer: random call sequences
//! with random arguments (invalid value references, NaN, infinite and huge values, zero,
//! negative and huge steps, calls in the wrong state, FMU-state save/restore/free and
//! corrupted serialisations, reset at any moment) on the plant and a controller FMU.
//!
//! Properties: nothing crashes or hangs (every call returns); every call that the FMI 2.0
//! co-simulation state machine forbids in the current state returns fmi2Error (the reference
//! state machines below, FMI 2.0 and FMI 3.0, are written from the standards' tables,
//! independently of src/fmi); and after a reset the instance behaves exactly like a fresh one.
//! The same sequences run against the FMI 3.0 FMUs: there `Setup` calls nothing (FMI 3.0 passes
//! the experiment to fmi3EnterInitializationMode), `CancelStep` is fmi3EnterStepMode (only
//! allowed in Event Mode, which these FMUs do not have), and there is no StepFailed state. Failing inputs are kept by
//! proptest under tests/fuzz_capi.proptest-regressions and replayed first on every run.
//!
//! The C builds (issue 24: the plant, the PI and the any-heading LPV2 compiled from their C99
//! sources by the exporter, `cluster-lpv c-build --target x86_64-linux`, in an FMI 2.0 FMU in
//! place of the Rust runtime) run the same sequences against the same reference state machine,
//! with fewer cases (each build is another implementation of the rules the Rust runtime's
//! fuzzing checks at length; these runs are in `cargo test`).

mod common;

use cluster_lpv::cosim::{Fmu, Slave};
use cluster_lpv::fmi::types::Status;
use cluster_lpv::fmi::FmiVersion;
use common::*;
use proptest::prelude::*;
use std::path::PathBuf;

#[derive(Debug, Clone, Copy, PartialEq)]
enum St {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

#[derive(Debug, Clone)]
enum Op {
    Setup { start: f64, stop: Option<f64> },
    EnterInit,
    ExitInit,
    DoStep { dt_off: f64, h: f64 },
    SetReal { var: usize, value: f64 },
    GetReal { var: usize },
    SetBoolean { var: usize, value: bool },
    GetBoolean { var: usize },
    Terminate,
    Reset,
    SaveState,
    RestoreState { idx: usize },
    FreeState { idx: usize },
    RoundTrip { idx: usize, flip: Option<usize> },
    CancelStep,
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(1.0),
        Just(-1.0),
        Just(0.3),
        Just(2.5),
        Just(1e300),
        Just(-1e300),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(1e-12),
        -10.0..10.0f64,
    ]
}

fn step() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(1e-3),
        Just(1e-3),
        Just(0.05),
        Just(0.0),
        Just(-1e-3),
        Just(f64::NAN),
        Just(1e30),
        Just(f64::INFINITY),
        Just(1e-300)
    ]
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        1 => (prop_oneof![Just(0.0), Just(1.0)], prop_oneof![Just(None), Just(Some(0.5)), Just(Some(100.0))]).prop_map(|(start, stop)| Op::Setup { start, stop }),
        1 => Just(Op::EnterInit),
        1 => Just(Op::ExitInit),
        4 => (prop_oneof![Just(0.0), Just(0.0), Just(0.5), Just(f64::NAN)], step()).prop_map(|(dt_off, h)| Op::DoStep { dt_off, h }),
        4 => (0usize..80, value()).prop_map(|(var, value)| Op::SetReal { var, value }),
        2 => (0usize..80).prop_map(|var| Op::GetReal { var }),
        1 => (0usize..4, any::<bool>()).prop_map(|(var, value)| Op::SetBoolean { var, value }),
        1 => (0usize..4).prop_map(|var| Op::GetBoolean { var }),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        1 => Just(Op::SaveState),
        1 => (0usize..4).prop_map(|idx| Op::RestoreState { idx }),
        1 => (0usize..4).prop_map(|idx| Op::FreeState { idx }),
        1 => (0usize..4, prop_oneof![Just(None), (0usize..400).prop_map(Some)]).prop_map(|(idx, flip)| Op::RoundTrip { idx, flip }),
        1 => Just(Op::CancelStep),
    ]
}

/// The reference: which calls the FMI 2.0 CS state machine allows in a state (standard,
/// section 4.2.4, the table of allowed calls; this runtime never enters StepInProgress).
fn allowed(op: &Op, s: St) -> bool {
    use St::*;
    match op {
        Op::Setup { .. } | Op::EnterInit => s == Instantiated,
        Op::ExitInit => s == Init,
        Op::DoStep { .. } => s == StepComplete,
        Op::SetReal { .. } | Op::SetBoolean { .. } => {
            matches!(s, Instantiated | Init | StepComplete)
        }
        Op::GetReal { .. } | Op::GetBoolean { .. } => {
            matches!(s, Init | StepComplete | StepFailed | Terminated | Error)
        }
        Op::Terminate => matches!(s, StepComplete | StepFailed),
        Op::Reset
        | Op::SaveState
        | Op::RestoreState { .. }
        | Op::FreeState { .. }
        | Op::RoundTrip { .. } => true,
        Op::CancelStep => false,
    }
}

/// The reference for FMI 3.0 (standard, section 4.2.1 and each function's "allowed in"; Event,
/// Configuration and Intermediate Update Mode are never entered by these FMUs).
fn allowed3(op: &Op, s: St) -> bool {
    use St::*;
    match op {
        Op::Setup { .. } => true, // no call: recorded for fmi3EnterInitializationMode
        Op::EnterInit => s == Instantiated,
        Op::ExitInit => s == Init,
        Op::DoStep { .. } => s == StepComplete,
        Op::SetReal { .. } | Op::SetBoolean { .. } => {
            matches!(s, Instantiated | Init | StepComplete)
        }
        Op::GetReal { .. } | Op::GetBoolean { .. } => {
            matches!(s, Init | StepComplete | Terminated | Error)
        }
        Op::Terminate => s == StepComplete,
        Op::Reset
        | Op::SaveState
        | Op::RestoreState { .. }
        | Op::FreeState { .. }
        | Op::RoundTrip { .. } => true,
        Op::CancelStep => false, // fmi3EnterStepMode: Event Mode only
    }
}

struct Saved {
    state: cluster_lpv::cosim::importer::FmuState,
    st: St,
    time: f64,
    stop: Option<f64>,
    bytes: Option<Vec<u8>>,
}

struct Harness {
    slave: Slave,
    st: St,
    time: f64,
    start: f64,
    stop: Option<f64>,
    saved: Vec<Saved>,
    reals: Vec<u32>,
    bools: Vec<u32>,
    /// FMI 3.0: the experiment recorded by `Setup`, used at `EnterInit`.
    fmi3: bool,
    pending: (f64, Option<f64>),
}

fn is_error(r: &Result<Status, cluster_lpv::cosim::CallError>) -> bool {
    matches!(r, Err(e) if e.status == Some(Status::Error))
}

impl Harness {
    fn new(fmu: &Fmu) -> Self {
        let md = &fmu.description.model_variables.vars;
        let reals = md
            .iter()
            .filter(|v| v.real.is_some())
            .map(|v| v.value_reference)
            .collect();
        let bools = md
            .iter()
            .filter(|v| v.boolean.is_some())
            .map(|v| v.value_reference)
            .collect();
        Harness {
            slave: fmu.instantiate("fuzz", false).unwrap(),
            st: St::Instantiated,
            time: 0.0,
            start: 0.0,
            stop: None,
            saved: vec![],
            reals,
            bools,
            fmi3: fmu.is_fmi3(),
            pending: (0.0, None),
        }
    }

    /// Applies one op; checks the state-machine property; updates the reference state.
    fn apply(&mut self, op: &Op) -> Result<(), String> {
        let ok_state = if self.fmi3 {
            allowed3(op, self.st)
        } else {
            allowed(op, self.st)
        };
        let vr_of = |list: &[u32], i: usize| list.get(i).copied().unwrap_or(10_000 + i as u32);
        let r: Result<Status, cluster_lpv::cosim::CallError> = match op {
            Op::Setup { start, stop } => self.slave.setup_experiment(None, *start, *stop),
            Op::EnterInit => self.slave.enter_initialization_mode(),
            Op::ExitInit => self.slave.exit_initialization_mode(),
            Op::DoStep { dt_off, h } => self.slave.do_step(self.time + dt_off, *h),
            Op::SetReal { var, value } => {
                self.slave.set_real(&[vr_of(&self.reals, *var)], &[*value])
            }
            Op::GetReal { var } => self.slave.get_real(&[vr_of(&self.reals, *var)]).map(|v| {
                assert!(v.iter().all(|x| !x.is_nan()), "a get returned NaN");
                Status::Ok
            }),
            Op::SetBoolean { var, value } => self
                .slave
                .set_boolean(&[vr_of(&self.bools, *var)], &[*value]),
            Op::GetBoolean { var } => self
                .slave
                .get_boolean(&[vr_of(&self.bools, *var)])
                .map(|_| Status::Ok),
            Op::Terminate => self.slave.terminate(),
            Op::Reset => self.slave.reset(),
            Op::SaveState => match self.slave.get_fmu_state() {
                Ok(s) => {
                    if self.saved.len() < 4 {
                        self.saved.push(Saved {
                            state: s,
                            st: self.st,
                            time: self.time,
                            stop: self.stop,
                            bytes: None,
                        });
                    } else {
                        self.slave.free_fmu_state(s).map_err(|e| e.to_string())?;
                    }
                    Ok(Status::Ok)
                }
                Err(e) => Err(e),
            },
            Op::RestoreState { idx } => match self.saved.get(*idx) {
                Some(s) => {
                    let r = self.slave.set_fmu_state(&s.state);
                    if r.is_ok() {
                        self.st = s.st;
                        self.time = s.time;
                        self.stop = s.stop;
                    }
                    r
                }
                None => return Ok(()),
            },
            Op::FreeState { idx } => {
                if *idx < self.saved.len() {
                    let s = self.saved.remove(*idx);
                    self.slave.free_fmu_state(s.state)
                } else {
                    return Ok(());
                }
            }
            Op::RoundTrip { idx, flip } => {
                let Some(s) = self.saved.get_mut(*idx) else {
                    return Ok(());
                };
                let bytes = match &s.bytes {
                    Some(b) => b.clone(),
                    None => match self.slave.serialize_fmu_state(&s.state) {
                        Ok(b) => {
                            s.bytes = Some(b.clone());
                            b
                        }
                        Err(e) => return Err(format!("serialising a valid state failed: {e}")),
                    },
                };
                let mut bad = bytes.clone();
                if let Some(f) = flip {
                    let i = f % bad.len();
                    bad[i] ^= 0x5a;
                }
                match self.slave.deserialize_fmu_state(&bad) {
                    Ok(st) => {
                        if flip.is_some() && bad != bytes {
                            return Err("a corrupted serialised state was accepted".into());
                        }
                        self.slave.free_fmu_state(st).map_err(|e| e.to_string())?;
                        Ok(Status::Ok)
                    }
                    Err(e) => {
                        if flip.is_none() {
                            return Err(format!("deserialising a valid state failed: {e}"));
                        }
                        Err(e)
                    }
                }
            }
            Op::CancelStep if self.fmi3 => {
                let c = self.slave.component();
                let st = unsafe { (self.slave.api3().unwrap().fmi3EnterStepMode)(c) };
                if st == 3 {
                    Err(cluster_lpv::cosim::CallError {
                        function: "fmi3EnterStepMode",
                        status: Some(Status::Error),
                        messages: vec![],
                    })
                } else {
                    Ok(Status::Ok)
                }
            }
            Op::CancelStep => {
                let c = self.slave.component();
                let st = unsafe { (self.slave.api().unwrap().fmi2CancelStep)(c) };
                if st == 3 {
                    Err(cluster_lpv::cosim::CallError {
                        function: "fmi2CancelStep",
                        status: Some(Status::Error),
                        messages: vec![],
                    })
                } else {
                    Ok(Status::Ok)
                }
            }
        };
        if !ok_state {
            if !is_error(&r) {
                return Err(format!(
                    "{op:?} in state {:?} must return {}, got {r:?}",
                    self.st,
                    if self.fmi3 { "fmi3Error" } else { "fmi2Error" }
                ));
            }
            self.st = St::Error;
            return Ok(());
        }
        match (&r, op) {
            (Err(_), Op::DoStep { dt_off, h }) => {
                let valid = *dt_off == 0.0
                    && h.is_finite()
                    && *h > 0.0
                    && self
                        .stop
                        .map_or(true, |s| self.time + h <= s + 1e-9 * s.abs().max(1.0));
                // FMI 3.0 has no StepFailed: a failed step is fmi3Error, the Error state
                self.st = if valid && !self.fmi3 {
                    St::StepFailed
                } else {
                    St::Error
                };
            }
            (Err(e), _) => {
                if e.status != Some(Status::Error) {
                    return Err(format!("{op:?}: unexpected {e}"));
                }
                self.st = St::Error;
            }
            (Ok(_), Op::Setup { start, stop }) if self.fmi3 => self.pending = (*start, *stop),
            (Ok(_), Op::Setup { start, stop }) => {
                self.start = *start;
                self.time = *start;
                self.stop = *stop;
            }
            (Ok(_), Op::EnterInit) => {
                if self.fmi3 {
                    (self.start, self.stop) = self.pending;
                    self.time = self.start;
                }
                self.st = St::Init
            }
            (Ok(_), Op::ExitInit) => self.st = St::StepComplete,
            (Ok(_), Op::DoStep { h, .. }) => self.time += h,
            (Ok(_), Op::Terminate) => self.st = St::Terminated,
            (Ok(_), Op::Reset) => {
                self.st = St::Instantiated;
                self.time = 0.0;
                self.start = 0.0;
                self.stop = None;
                self.pending = (0.0, None);
            }
            _ => {}
        }
        Ok(())
    }
}

/// A fixed, valid run: its outputs identify the instance's behaviour.
fn standard_run(fmu: &Fmu, s: &mut Slave) -> Vec<f64> {
    s.setup_experiment(None, 0.0, None).unwrap();
    s.enter_initialization_mode().unwrap();
    s.exit_initialization_mode().unwrap();
    let md = &fmu.description.model_variables.vars;
    let inputs: Vec<u32> = md
        .iter()
        .filter(|v| v.causality == "input" && v.real.is_some())
        .map(|v| v.value_reference)
        .collect();
    let outputs: Vec<u32> = md
        .iter()
        .filter(|v| v.causality == "output" && v.real.is_some())
        .map(|v| v.value_reference)
        .collect();
    let vals: Vec<f64> = (0..inputs.len())
        .map(|i| 0.1 * (i as f64 + 1.0) + if i % 6 == 3 { 1.0 } else { 0.0 })
        .collect();
    s.set_real(&inputs, &vals).unwrap();
    let mut out = Vec::new();
    for k in 0..10 {
        s.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        out.extend(s.get_real(&outputs).unwrap());
    }
    out
}

/// Half the sequences start initialised, so that stepping and the step-mode rules get
/// exercised, not only the refusals before initialisation.
fn sequence() -> impl Strategy<Value = Vec<Op>> {
    (any::<bool>(), proptest::collection::vec(op(), 1..40)).prop_map(|(init, ops)| {
        let mut v = if init {
            vec![
                Op::Setup {
                    start: 0.0,
                    stop: None,
                },
                Op::EnterInit,
                Op::ExitInit,
            ]
        } else {
            vec![]
        };
        v.extend(ops);
        v
    })
}

fn fuzz(fmu: &Fmu, ops: &[Op]) -> Result<(), TestCaseError> {
    let mut h = Harness::new(fmu);
    for op in ops {
        h.apply(op).map_err(TestCaseError::fail)?;
    }
    // After a reset the instance is as good as new.
    for s in std::mem::take(&mut h.saved) {
        let _ = h.slave.free_fmu_state(s.state);
    }
    h.slave
        .reset()
        .map_err(|e| TestCaseError::fail(format!("reset after the sequence: {e}")))?;
    let mut fresh = fmu.instantiate("fresh", false).unwrap();
    prop_assert_eq!(
        standard_run(fmu, &mut h.slave),
        standard_run(fmu, &mut fresh)
    );
    Ok(())
}

/// The FMI 2.0 FMU of the plant (`artifact` None) or of a preset controller with the C build of
/// its sources (zig, x86-64 Linux: the exporter's `c-build`) as its `linux64` library, packaged
/// once per process.
fn c_build_fmu(artifact: Option<&str>) -> PathBuf {
    use cluster_lpv::fmu::csource::{all_sources, build, controller::controller_sources};
    use cluster_lpv::models::controller::{export_as, ControllerSpec};
    let dir = std::env::temp_dir().join(format!("cluster-lpv-fuzz-c-{}", std::process::id()));
    let name = artifact.unwrap_or("plant");
    let text = artifact.map(|a| std::fs::read_to_string(artifact_path(a)).unwrap());
    let (id, files) = match &text {
        None => {
            let info = cluster_lpv::models::plant::info();
            (info.model_identifier.clone(), all_sources(info).unwrap())
        }
        Some(t) => {
            let spec = ControllerSpec::from_artifact_text(t).unwrap();
            let files = controller_sources(&spec).unwrap();
            (spec.info.model_identifier.clone(), files)
        }
    };
    let t = build::target("x86_64-linux").unwrap();
    let lib =
        build::compile(&files, &id, &t).unwrap_or_else(|e| panic!("the C build of {name}: {e}"));
    let out = dir.join(name);
    std::fs::create_dir_all(&out).unwrap();
    let so = out.join(format!("{id}.so"));
    std::fs::write(&so, lib).unwrap();
    match &text {
        None => cluster_lpv::fmu::write_fmu(
            &cluster_lpv::fmu::FmuContents {
                info: cluster_lpv::models::plant::info(),
                binary: &so,
                resources: vec![],
                fmi_version: FmiVersion::Fmi2,
            },
            &out,
        )
        .unwrap(),
        Some(t) => export_as(t, &so, &out, FmiVersion::Fmi2).unwrap().0,
    }
}

/// The C build of the plant (None) or of a preset, loaded once per process.
fn c_fmu(artifact: Option<&'static str>) -> &'static Fmu {
    static FMUS: std::sync::Mutex<Vec<(Option<&str>, &Fmu)>> = std::sync::Mutex::new(Vec::new());
    let mut fmus = FMUS.lock().unwrap();
    if let Some((_, f)) = fmus.iter().find(|(a, _)| *a == artifact) {
        return f;
    }
    let f: &'static Fmu = Box::leak(Box::new(Fmu::load(&c_build_fmu(artifact)).unwrap()));
    fmus.push((artifact, f));
    f
}

/// Found by the C builds' fuzzing: a state saved before initialisation holds parameters that
/// initialisation would refuse (a negative limit; any limit, for the LPV law's C build), and
/// deserialising it must not check them (the Rust model's `restored` checks them only for a
/// state saved after initialisation).
#[test]
fn c_builds_deserialise_a_state_saved_before_initialisation() {
    for (artifact, var, value) in [("pi", 1, -1.0), ("lpv2-any-heading", 2, 1.0)] {
        let ops = [
            Op::SetReal { var, value },
            Op::SaveState,
            Op::RoundTrip { idx: 0, flip: None },
        ];
        let fmu = c_fmu(Some(artifact));
        let reals = fmu.description.model_variables.vars.iter();
        let name = &reals.filter(|v| v.real.is_some()).nth(var).unwrap().name;
        assert!(
            name.starts_with("v_max"),
            "{artifact}: Real {var} is {name}"
        );
        fuzz(fmu, &ops).unwrap_or_else(|e| panic!("{artifact}: {e}"));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 60, max_shrink_iters: 2000, ..ProptestConfig::default() })]

    #[test]
    fn c_plant_survives_random_call_sequences(ops in sequence()) {
        fuzz(c_fmu(None), &ops)?;
    }

    #[test]
    fn c_pi_survives_random_call_sequences(ops in sequence()) {
        fuzz(c_fmu(Some("pi")), &ops)?;
    }

    #[test]
    fn c_lpv_survives_random_call_sequences(ops in sequence()) {
        fuzz(c_fmu(Some("lpv2-any-heading")), &ops)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, max_shrink_iters: 2000, ..ProptestConfig::default() })]

    #[test]
    fn plant_survives_random_call_sequences(ops in sequence()) {
        static FMU: std::sync::OnceLock<Fmu> = std::sync::OnceLock::new();
        let fmu = FMU.get_or_init(|| Fmu::load(&plant_fmu()).unwrap());
        fuzz(fmu, &ops)?;
    }

    #[test]
    fn controller_survives_random_call_sequences(ops in sequence()) {
        static FMU: std::sync::OnceLock<Fmu> = std::sync::OnceLock::new();
        let fmu = FMU.get_or_init(|| Fmu::load(&controller_fmu("lpv1")).unwrap());
        fuzz(fmu, &ops)?;
    }

    #[test]
    fn reference_survives_random_call_sequences(ops in sequence()) {
        static FMU: std::sync::OnceLock<Fmu> = std::sync::OnceLock::new();
        let fmu = FMU.get_or_init(|| Fmu::load(&reference_fmu()).unwrap());
        fuzz(fmu, &ops)?;
    }

    #[test]
    fn pi_survives_random_call_sequences(ops in sequence()) {
        static FMU: std::sync::OnceLock<Fmu> = std::sync::OnceLock::new();
        let fmu = FMU.get_or_init(|| Fmu::load(&controller_fmu("pi")).unwrap());
        fuzz(fmu, &ops)?;
    }

    #[test]
    fn fmi3_plant_survives_random_call_sequences(ops in sequence()) {
        static FMU: std::sync::OnceLock<Fmu> = std::sync::OnceLock::new();
        let fmu = FMU.get_or_init(|| Fmu::load(&fmi3(&plant_fmu())).unwrap());
        fuzz(fmu, &ops)?;
    }

    #[test]
    fn fmi3_controller_survives_random_call_sequences(ops in sequence()) {
        static FMU: std::sync::OnceLock<Fmu> = std::sync::OnceLock::new();
        let fmu = FMU.get_or_init(|| Fmu::load(&fmi3(&controller_fmu("lpv1"))).unwrap());
        fuzz(fmu, &ops)?;
    }

    #[test]
    fn fmi3_reference_survives_random_call_sequences(ops in sequence()) {
        static FMU: std::sync::OnceLock<Fmu> = std::sync::OnceLock::new();
        let fmu = FMU.get_or_init(|| Fmu::load(&fmi3(&reference_fmu())).unwrap());
        fuzz(fmu, &ops)?;
    }
}
