//! A fixed-step co-simulation master for any FMI 2.0 and FMI 3.0 co-simulation FMUs, on the
//! importer; it executes a [`Plan`] and knows no FMI version: a step's end is the importer's
//! [`StepOutcome`].
//!
//! Each communication point `t_k = t0 + k h`: the scenario's signals are set, the connections
//! are propagated (output -> input) in the plan's feedthrough order, one row is recorded (every
//! `output_interval`-th point, and the last), and every FMU steps from `t_k` to `t_k + h` with
//! its inputs held. An FMU that ends the simulation itself ([`StepOutcome::Terminated`]: FMI 2.0
//! `fmi2DoStep` returns fmi2Discard and `fmi2GetBooleanStatus(fmi2Terminated)` is true, as the
//! Reference-FMUs' `Stair` does; FMI 3.0 `terminateSimulation`) ends the run normally: the trace keeps every point up to the last completed one, and the result says
//! which FMU ended it and when.

use super::importer::{BaseType, Fmu, Slave, StepOutcome};
use super::plan::{plan, Member, Plan, Setting};
use super::scenario::Scenario;
pub use super::trace::Trace;
use jacobi::JacobiBuffers;
use std::path::Path;

mod jacobi;

/// One FMU in the run.
pub struct Participant {
    /// Its name in connections and error messages: the model identifier.
    pub name: String,
    pub fmu: Fmu,
    pub slave: Slave,
}

/// A log message an FMU emitted during the run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunMessage {
    pub time: f64,
    pub fmu: String,
    pub status: i32,
    pub message: String,
}

/// An FMU ended the simulation before the scenario's stop time.
#[derive(Debug, Clone, PartialEq)]
pub struct Termination {
    pub fmu: String,
    /// The communication point from which its step was discarded.
    pub time: f64,
    /// The time the FMU reached, if it says (FMI 2.0 `fmi2LastSuccessfulTime`, FMI 3.0
    /// `lastSuccessfulTime`).
    pub last_successful_time: Option<f64>,
}

pub struct RunResult {
    pub trace: Trace,
    /// FMUs with direct feedthrough are connected in a loop (propagation repeated, not solved).
    pub algebraic_loop: bool,
    /// Warnings and errors the FMUs logged (with the time of the call).
    pub messages: Vec<RunMessage>,
    /// Connections made (for the report).
    pub connections: Vec<String>,
    /// Set when an FMU ended the run itself.
    pub terminated: Option<Termination>,
}

/// When outputs travel to inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TransferOrder {
    /// Before the FMUs step, in direct-feedthrough order (an output that depends on an input
    /// is read after that input is set): one pass gives every FMU its inputs at `t_k`.
    Feedthrough,
    /// After all FMUs stepped, every connection at once (Jacobi), as libcosim's fixed-step
    /// algorithm does: an FMU with direct feedthrough then passes the inputs of the previous
    /// point on, one step late.
    Jacobi,
}

/// How a run proceeds and records.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// Record every k-th communication point (and always the last one); 1 = every point.
    pub output_interval: usize,
    pub transfer: TransferOrder,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            output_interval: 1,
            transfer: TransferOrder::Feedthrough,
        }
    }
}

/// Why a co-simulation did not run to its end (typed at the master's seam; the message says
/// which FMU, when and why).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MasterError {
    /// An FMU could not be loaded or instantiated.
    #[error("{0}")]
    Load(String),
    /// The scenario does not fit the FMUs (a signal, connection or parameter refused).
    #[error("{0}")]
    Plan(String),
    /// The run's options are invalid.
    #[error("{0}")]
    Options(String),
    /// An FMU call failed during initialisation or a step.
    #[error("{0}")]
    Call(String),
}

impl From<MasterError> for String {
    fn from(e: MasterError) -> String {
        e.to_string()
    }
}

/// Progress callback: `(steps done, steps in all)`.
pub type Progress<'a> = &'a mut dyn FnMut(usize, usize);

/// Loads and instantiates the FMUs (named by model identifier; a repeated one gets `_2`, ...).
pub fn load(paths: &[impl AsRef<Path>]) -> Result<Vec<Participant>, MasterError> {
    let named: Vec<(Option<String>, &Path)> = paths.iter().map(|p| (None, p.as_ref())).collect();
    load_named(&named)
}

/// Loads and instantiates the FMUs, each under the given name (an SSP component's) or, for
/// `None`, its model identifier.
pub fn load_named(fmus: &[(Option<String>, &Path)]) -> Result<Vec<Participant>, MasterError> {
    load_all(fmus).map_err(MasterError::Load)
}

fn load_all(fmus: &[(Option<String>, &Path)]) -> Result<Vec<Participant>, String> {
    let mut ps: Vec<Participant> = Vec::new();
    for (given, path) in fmus {
        let path: &Path = path;
        let fmu = Fmu::load(path).map_err(|e| e.to_string())?;
        let id = fmu
            .description
            .model_identifier()
            .ok_or_else(|| {
                format!(
                    "{}: not a co-simulation FMU (no <CoSimulation> element)",
                    path.display()
                )
            })?
            .to_string();
        let base = given.clone().unwrap_or(id);
        if given.is_some() && ps.iter().any(|p| p.name == base) {
            return Err(format!("two FMUs of the run are named '{base}'"));
        }
        let mut name = base.clone();
        let mut k = 2;
        while ps.iter().any(|p| p.name == name) {
            name = format!("{base}_{k}");
            k += 1;
        }
        let slave = fmu
            .instantiate(&name, false)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        ps.push(Participant { name, fmu, slave });
    }
    Ok(ps)
}

fn take_messages(ps: &[Participant], t: f64, into: &mut Vec<RunMessage>) {
    for p in ps {
        for r in p.slave.take_log() {
            into.push(RunMessage {
                time: t,
                fmu: p.name.clone(),
                status: r.status,
                message: r.message,
            });
        }
    }
}

fn call_err(p: &Participant, t: f64, e: impl std::fmt::Display) -> String {
    format!("{} at t = {t}: {e}", p.name)
}

/// Scratch buffers for the calls of one communication point (no allocation per step).
struct Scratch {
    real: Vec<f64>,
}

impl Scratch {
    fn real(&mut self, n: usize) -> &mut [f64] {
        if self.real.len() < n {
            self.real.resize(n, 0.0);
        }
        &mut self.real[..n]
    }
}

fn set_params(ps: &mut [Participant], plan: &Plan, t0: f64) -> Result<(), String> {
    for prm in &plan.params {
        let p = &mut ps[prm.participant];
        let vr = [prm.vr];
        let r = match &prm.value {
            Setting::Real(x) => p.slave.set_real(&vr, &[*x]),
            Setting::Integer(i) => p.slave.set_integer(&vr, &[*i]),
            Setting::Boolean(b) => p.slave.set_boolean(&vr, &[*b]),
            Setting::String(s) => p.slave.set_string(&vr, &[s.as_str()]),
        };
        r.map_err(|e| call_err(p, t0, e))?;
    }
    Ok(())
}

fn set_signals(
    ps: &mut [Participant],
    plan: &Plan,
    scenario: &Scenario,
    t: f64,
    now: &mut [f64],
) -> Result<(), String> {
    for (v, s) in now.iter_mut().zip(scenario.signals.values()) {
        *v = s.at(t);
    }
    for d in &plan.drives {
        let p = &mut ps[d.participant];
        p.slave
            .set_real(&[d.vr], &[now[d.signal]])
            .map_err(|e| call_err(p, t, e))?;
    }
    Ok(())
}

fn propagate(ps: &mut [Participant], plan: &Plan, t: f64, buf: &mut Scratch) -> Result<(), String> {
    let passes = if plan.algebraic_loop {
        ps.len().max(1)
    } else {
        1
    };
    for _pass in 0..passes {
        for l in &plan.links {
            match l.btype {
                BaseType::Real => {
                    let b = buf.real(l.from_vrs.len());
                    let p = &mut ps[l.from];
                    p.slave
                        .get_real_into(&l.from_vrs, b)
                        .map_err(|e| call_err(p, t, e))?;
                    let q = &mut ps[l.to];
                    q.slave
                        .set_real(&l.to_vrs, b)
                        .map_err(|e| call_err(q, t, e))?;
                }
                BaseType::Boolean => {
                    let p = &mut ps[l.from];
                    let v = p
                        .slave
                        .get_boolean(&l.from_vrs)
                        .map_err(|e| call_err(p, t, e))?;
                    let q = &mut ps[l.to];
                    q.slave
                        .set_boolean(&l.to_vrs, &v)
                        .map_err(|e| call_err(q, t, e))?;
                }
                BaseType::Integer => {
                    let p = &mut ps[l.from];
                    let v = p
                        .slave
                        .get_integer(&l.from_vrs)
                        .map_err(|e| call_err(p, t, e))?;
                    let q = &mut ps[l.to];
                    q.slave
                        .set_integer(&l.to_vrs, &v)
                        .map_err(|e| call_err(q, t, e))?;
                }
                BaseType::String => {}
            }
        }
    }
    Ok(())
}

fn record(
    ps: &mut [Participant],
    plan: &Plan,
    t: f64,
    now: &[f64],
    buf: &mut Scratch,
    data: &mut Vec<f64>,
) -> Result<(), String> {
    data.push(t);
    data.extend_from_slice(now);
    for g in &plan.record {
        let p = &mut ps[g.participant];
        match g.btype {
            BaseType::Real => {
                let b = buf.real(g.vrs.len());
                p.slave
                    .get_real_into(&g.vrs, b)
                    .map_err(|e| call_err(p, t, e))?;
                data.extend_from_slice(b);
            }
            BaseType::Boolean => {
                let v = p.slave.get_boolean(&g.vrs).map_err(|e| call_err(p, t, e))?;
                data.extend(v.iter().map(|&b| if b { 1.0 } else { 0.0 }));
            }
            BaseType::Integer => {
                let v = p.slave.get_integer(&g.vrs).map_err(|e| call_err(p, t, e))?;
                data.extend(v.iter().map(|&x| x as f64));
            }
            BaseType::String => {}
        }
    }
    Ok(())
}

/// Steps every FMU from `t`; `Ok(Some(..))` when one of them ended the simulation.
/// How a communication step ended.
enum Stepped {
    /// Every FMU took its step.
    Done,
    /// Every FMU took its step, and one asked to end the run after it (FMI 3.0
    /// `terminateSimulation` on a completed step): the point reached is recorded, then the run ends.
    DoneThenEnd(Termination),
    /// An FMU did not take its step and asked to end the run (fmi2Discard + fmi2Terminated,
    /// fmi3Discard + terminateSimulation).
    Ended(Termination),
}

fn step_all(
    ps: &mut [Participant],
    t: f64,
    h: f64,
    messages: &mut Vec<RunMessage>,
) -> Result<Stepped, String> {
    let mut end_after = None;
    for i in 0..ps.len() {
        let p = &mut ps[i];
        match p.slave.step(t, h) {
            Ok(StepOutcome::Taken { terminate, .. }) => {
                if end_after.is_none() && terminate {
                    end_after = Some(Termination {
                        fmu: p.name.clone(),
                        time: t + h,
                        last_successful_time: Some(t + h),
                    });
                }
            }
            Ok(StepOutcome::Discarded { reason }) => {
                take_messages(ps, t, messages);
                return Err(format!(
                    "{} at t = {t}: {reason}; a fixed-step master cannot shorten the step",
                    ps[i].name
                ));
            }
            Ok(StepOutcome::Terminated {
                last_successful_time,
            }) => {
                return Ok(Stepped::Ended(Termination {
                    fmu: p.name.clone(),
                    time: t,
                    last_successful_time,
                }));
            }
            Err(e) => {
                take_messages(ps, t, messages);
                return Err(format!("{} failed at t = {t}: {e}", e.function));
            }
        }
    }
    Ok(end_after.map_or(Stepped::Done, Stepped::DoneThenEnd))
}

/// Runs `scenario` over the loaded FMUs.
pub fn run(
    ps: &mut [Participant],
    scenario: &Scenario,
    options: RunOptions,
    progress: Option<Progress>,
) -> Result<RunResult, MasterError> {
    if options.output_interval == 0 {
        return Err(MasterError::Options(
            "output interval = 0: record every k-th point with k >= 1".into(),
        ));
    }
    let members: Vec<Member> = ps
        .iter()
        .map(|p| Member {
            name: &p.name,
            description: &p.fmu.description,
        })
        .collect();
    let plan = plan(&members, scenario).map_err(MasterError::Plan)?;
    drop(members);
    execute(ps, &plan, scenario, options, progress).map_err(MasterError::Call)
}

/// What a run carries from step to step: the trace's rows so far, the signals' values at the
/// current time, scratch space for the transfers and the FMUs' messages.
struct RunState {
    data: Vec<f64>,
    now: Vec<f64>,
    buf: Scratch,
    messages: Vec<RunMessage>,
}

/// Executes a plan: initialisation, the communication steps, termination.
fn execute(
    ps: &mut [Participant],
    plan: &Plan,
    scenario: &Scenario,
    options: RunOptions,
    mut progress: Option<Progress>,
) -> Result<RunResult, String> {
    let n = scenario.n_steps();
    let every = options.output_interval;
    let mut st = RunState {
        data: Vec::with_capacity((n / every + 2) * plan.columns.len()),
        messages: Vec::new(),
        buf: Scratch {
            real: vec![0.0; 64],
        },
        now: vec![0.0; scenario.signals.len()],
    };
    initialise(ps, plan, scenario, &mut st)?;
    let terminated = communicate(ps, plan, scenario, options, &mut progress, &mut st)?;
    let t_end = terminated.as_ref().map_or(scenario.stop_time, |e| e.time);
    for p in ps.iter_mut() {
        p.slave.terminate().map_err(|e| call_err(p, t_end, e))?;
    }
    take_messages(ps, t_end, &mut st.messages);
    Ok(RunResult {
        connections: plan.connection_names(),
        trace: Trace {
            columns: plan.columns.clone(),
            data: st.data,
        },
        algebraic_loop: plan.algebraic_loop,
        messages: st.messages,
        terminated,
    })
}

/// The initialisation: parameters, the experiment, the signals and the outputs propagated at
/// the start time inside the initialisation mode.
fn initialise(
    ps: &mut [Participant],
    plan: &Plan,
    scenario: &Scenario,
    st: &mut RunState,
) -> Result<(), String> {
    let (t0, stop) = (scenario.start_time, scenario.stop_time);
    set_params(ps, plan, t0)?;
    for p in ps.iter_mut() {
        p.slave
            .setup_experiment(None, t0, Some(stop))
            .map_err(|e| call_err(p, t0, e))?;
        p.slave
            .enter_initialization_mode()
            .map_err(|e| call_err(p, t0, e))?;
    }
    set_signals(ps, plan, scenario, t0, &mut st.now)?;
    propagate(ps, plan, t0, &mut st.buf)?;
    for p in ps.iter_mut() {
        p.slave
            .exit_initialization_mode()
            .map_err(|e| call_err(p, t0, e))?;
    }
    take_messages(ps, t0, &mut st.messages);
    Ok(())
}

/// Records the point `t` the FMUs reached: in Gauss-Seidel order once the signals and the
/// outputs are propagated to it, in Jacobi order as it stands (its transfer comes after).
fn record_reached(
    ps: &mut [Participant],
    plan: &Plan,
    scenario: &Scenario,
    t: f64,
    jacobi: bool,
    st: &mut RunState,
) -> Result<(), String> {
    if !jacobi {
        set_signals(ps, plan, scenario, t, &mut st.now)?;
        propagate(ps, plan, t, &mut st.buf)?;
    }
    record(ps, plan, t, &st.now, &mut st.buf, &mut st.data)
}

/// The communication steps from the start time to the stop time, or to the step after which
/// an FMU ends the run (returned).
fn communicate(
    ps: &mut [Participant],
    plan: &Plan,
    scenario: &Scenario,
    options: RunOptions,
    progress: &mut Option<Progress>,
    st: &mut RunState,
) -> Result<Option<Termination>, String> {
    let jacobi = options.transfer == TransferOrder::Jacobi;
    let (n, every, h) = (scenario.n_steps(), options.output_interval, scenario.step);
    let mut jacobi_buf = JacobiBuffers::new(plan);
    if jacobi {
        // the record at t_k is taken right after the step to t_k, before the transfer
        let t0 = scenario.start_time;
        set_signals(ps, plan, scenario, t0, &mut st.now)?;
        record(ps, plan, t0, &st.now, &mut st.buf, &mut st.data)?;
    }
    for k in 0..n {
        let t = scenario.time(k);
        set_signals(ps, plan, scenario, t, &mut st.now)?;
        if !jacobi {
            propagate(ps, plan, t, &mut st.buf)?;
            if k % every == 0 {
                record(ps, plan, t, &st.now, &mut st.buf, &mut st.data)?;
            }
        }
        match step_all(ps, t, h, &mut st.messages)? {
            Stepped::Done => {}
            Stepped::Ended(end) => {
                // keep the last completed point even when it falls between recorded ones
                if !jacobi && k % every != 0 {
                    record(ps, plan, t, &st.now, &mut st.buf, &mut st.data)?;
                }
                return Ok(Some(end));
            }
            Stepped::DoneThenEnd(end) => {
                // the point the step reached is the run's last: record it, then end
                record_reached(ps, plan, scenario, scenario.time(k + 1), jacobi, st)?;
                return Ok(Some(end));
            }
        }
        if jacobi {
            let t1 = scenario.time(k + 1);
            if (k + 1) % every == 0 || k + 1 == n {
                // the signals' values recorded are those the FMUs stepped with
                record(ps, plan, t1, &st.now, &mut st.buf, &mut st.data)?;
            }
            jacobi_buf.transfer(ps, plan, t1)?;
        }
        take_messages(ps, t, &mut st.messages);
        if let Some(cb) = progress.as_mut() {
            if k % 250 == 0 || k + 1 == n {
                cb(k + 1, n);
            }
        }
    }
    // the last point, reached by the last step (in Jacobi order recorded after it)
    if !jacobi {
        record_reached(ps, plan, scenario, scenario.time(n), false, st)?;
    }
    Ok(None)
}

/// Loads the FMUs and runs the scenario.
pub fn simulate(
    paths: &[impl AsRef<Path>],
    scenario: &Scenario,
    options: RunOptions,
    progress: Option<Progress>,
) -> Result<RunResult, MasterError> {
    let mut ps = load(paths)?;
    run(&mut ps, scenario, options, progress)
}
