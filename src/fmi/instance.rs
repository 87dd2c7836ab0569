//! One FMU instance: the FMI 2.0 or FMI 3.0 co-simulation state machine around a [`Model`].
//! The model does not know which version calls it; the instance knows its version only through
//! the version's [`Words`] ([`super::version`]): the state tables (which differ a little: FMI
//! 3.0 has no StepFailed state, no `fmi3SetupExperiment` and reports termination through
//! `fmi3DoStep`) and the names of the calls in its messages. The calls only one version has
//! are in [`super::v2`] and [`super::v3`], the typed get/set family in `values.rs`.
//!
//! Every public method is one FMI call, already past the C boundary's pointer checks. A call the
//! state machine does not allow returns `Status::Error` and logs which call, in which state; any
//! `Status::Error` puts the instance in the standard's Error state, from which only the calls the
//! standard allows there (get, reset, set/get FMU state, free) are accepted. Arguments are
//! validated before anything changes, so a refused call leaves the model's values as they were.

use super::logging::Logger;
use super::model::{Layout3, ModelInfo, SetPhase, Values, VarType};
use super::state;
pub use super::state_machine::{Call, FmiState};
use super::types::Status;
pub use super::version::FmiVersion;
use super::version::Words;
use std::collections::HashSet;
use std::ffi::CString;

/// Model behaviour: each model only says its variables (in [`ModelInfo`]), its equations and
/// its step. The instance does the rest.
pub trait Model: Send {
    fn info(&self) -> &ModelInfo;
    fn values(&self) -> &Values;
    fn values_mut(&mut self) -> &mut Values;
    /// `fmi2ExitInitializationMode`: parameters and inputs are final; validate them, set up
    /// the internal state and compute the outputs.
    fn initialize(&mut self, start_time: f64, log: &Logger) -> Result<(), String>;
    /// Recomputes outputs that depend directly on inputs (called before a get after a set).
    fn update_outputs(&mut self, _log: &Logger) -> Result<(), String> {
        Ok(())
    }
    /// Called before a step when inputs were set since the outputs were last brought up to
    /// date: takes in what the step needs of the new inputs. The step writes every output at
    /// `t + h`, so a model may skip writing them here (the default brings them up to date,
    /// [`Self::update_outputs`]); if the step is not taken, the next get refreshes them.
    fn prepare_step(&mut self, log: &Logger) -> Result<(), String> {
        self.update_outputs(log)
    }
    /// Advances from `t` to `t + h` with inputs held, and writes the outputs at `t + h`.
    /// `Ok(Status::Warning)` after a logged warning. On `Err` the model's values must be those
    /// from before the call.
    fn do_step(&mut self, t: f64, h: f64, log: &Logger) -> Result<Status, String>;
    /// Internal state beyond the variable values (for FMU state save/restore/serialise).
    fn internal_state(&self) -> Vec<f64>;
    fn set_internal_state(&mut self, s: &[f64]) -> Result<(), String>;
    /// After a state was read back from bytes into a copy of this model (its values and
    /// [`Self::set_internal_state`]): `initialized` says whether the saved instance had left
    /// initialisation, so its parameters were validated. A model that derives settings from
    /// its parameters at initialisation derives them again here from the restored values; the
    /// default has nothing to derive.
    fn restored(&mut self, _initialized: bool) -> Result<(), String> {
        Ok(())
    }
    fn clone_box(&self) -> Box<dyn Model>;
    /// Whether the model has asked to end the simulation (`fmi2GetBooleanStatus(fmi2Terminated)`).
    /// A model that does so returns `Ok(Status::Discard)` from the step it does not take, with
    /// its values left at the step's start.
    fn terminated(&self) -> bool {
        false
    }
}

/// What `fmi3DoStep` reports besides its status.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    pub status: Status,
    /// The model asks to end the simulation (`terminateSimulation`).
    pub terminate: bool,
    /// The time reached (`lastSuccessfulTime`): the end of the step, or its start when the step
    /// was not taken.
    pub last_successful_time: f64,
}

/// A saved FMU state (`fmi2FMUstate` points at one of these).
pub struct SavedState {
    pub(crate) model: Box<dyn Model>,
    pub(crate) fmi_state: FmiState,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) outputs_dirty: bool,
}

pub struct Instance {
    pub(crate) version: FmiVersion,
    /// FMI 3.0 only: the variables as FMI 3.0 numbers them (arrays grouped).
    pub(crate) layout3: Option<Layout3>,
    /// FMI 3.0: the table slots of a get or set, kept between calls so that the per-step calls
    /// do not allocate.
    pub(crate) slot_buffer: Vec<u32>,
    pub(crate) logger: Logger,
    pub(crate) state: FmiState,
    pub(crate) model: Box<dyn Model>,
    /// The model as freshly instantiated, for `fmi2Reset`.
    fresh: Box<dyn Model>,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) outputs_dirty: bool,
    pub(crate) last_step_status: Status,
    /// FMU states this instance handed out: a pointer not in here is refused, never read.
    pub(crate) saved_states: HashSet<usize>,
    /// Strings returned by `fmi2GetString`, valid until the next call (FMI 2.0 section 2.1.7).
    pub(crate) string_buffer: Vec<CString>,
}

/// Relative tolerance when comparing `currentCommunicationPoint` with the instance's time:
/// importers accumulate `t += h` in floating point, so exact equality would be too strict.
const TIME_RTOL: f64 = 1e-9;

impl Instance {
    /// An FMI 2.0 instance.
    pub fn new(model: Box<dyn Model>, logger: Logger) -> Self {
        Self::with_version(model, logger, FmiVersion::Fmi2)
    }

    pub fn with_version(model: Box<dyn Model>, logger: Logger, version: FmiVersion) -> Self {
        let fresh = model.clone_box();
        let layout3 = (version == FmiVersion::Fmi3).then(|| model.info().variables.layout3());
        Instance {
            version,
            layout3,
            slot_buffer: Vec::new(),
            logger,
            state: FmiState::Instantiated,
            model,
            fresh,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            outputs_dirty: true,
            last_step_status: Status::Ok,
            saved_states: HashSet::new(),
            string_buffer: Vec::new(),
        }
    }

    /// The words of the instance's version, for its messages.
    pub(crate) fn words(&self) -> &'static Words {
        self.version.words()
    }

    pub fn info(&self) -> &ModelInfo {
        self.model.info()
    }

    /// Whether `call` is allowed in the current state (no side effect).
    pub fn allows(&self, call: Call) -> bool {
        self.state != FmiState::Fatal && call.mask(self.version) & self.state.bit() != 0
    }

    /// Checks that `call` is allowed now; if not, logs and enters the Error state.
    pub fn check_state(&mut self, call: Call, fn_name: &str) -> Result<(), Status> {
        if self.state == FmiState::Fatal {
            self.logger.fatal(&format!(
                "{fn_name}: the instance is in state Fatal after an earlier fatal error; only {} is possible",
                self.words().free_instance
            ));
            return Err(Status::Fatal);
        }
        if call.mask(self.version) & self.state.bit() == 0 {
            let msg = format!(
                "{fn_name} is not allowed in state {} ({} co-simulation state machine)",
                self.state.name_in(self.version),
                self.version.standard()
            );
            return Err(self.fail(&msg));
        }
        Ok(())
    }

    /// Logs an error and moves to the Error state (after fmi2Error / fmi3Error the simulation
    /// can only go on through a set FMU state or a reset).
    pub fn fail(&mut self, msg: &str) -> Status {
        self.logger.error(msg);
        self.state = FmiState::Error;
        Status::Error
    }

    pub fn fatal(&mut self, msg: &str) -> Status {
        self.logger.fatal(msg);
        self.state = FmiState::Fatal;
        Status::Fatal
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status {
        let name = self.words().set_debug_logging;
        if let Err(s) = self.check_state(Call::SetDebugLogging, name) {
            return s;
        }
        match self.logger.set_debug_logging(on, categories) {
            Ok(()) => Status::Ok,
            Err(e) => self.fail(&format!("{name}: {e}")),
        }
    }

    /// The experiment's tolerance, start and stop time, validated (`fmi2SetupExperiment`, or
    /// the arguments of `fmi3EnterInitializationMode`).
    pub(super) fn experiment(
        &mut self,
        fn_name: &str,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        self.logger.call(|| {
            format!(
            "{fn_name}(tolerance={tolerance:?}, startTime={start_time}, stopTime={stop_time:?})"
        )
        });
        if !start_time.is_finite() {
            return self.fail(&format!(
                "{fn_name}: startTime = {start_time} is not finite"
            ));
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return self.fail(&format!(
                    "{fn_name}: tolerance = {tol} must be finite and > 0"
                ));
            }
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return self.fail(&format!(
                    "{fn_name}: stopTime = {stop} must be finite and >= startTime = {start_time}"
                ));
            }
        }
        self.start_time = start_time;
        self.time = start_time;
        self.stop_time = stop_time;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        let name = self.words().enter_init;
        if let Err(s) = self.check_state(Call::EnterInitializationMode, name) {
            return s;
        }
        self.logger.call(|| format!("{name}()"));
        self.state = FmiState::InitializationMode;
        self.outputs_dirty = true;
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        let name = self.words().exit_init;
        if let Err(s) = self.check_state(Call::ExitInitializationMode, name) {
            return s;
        }
        self.logger.call(|| format!("{name}()"));
        let backup = self.model.clone_box();
        match self.model.initialize(self.start_time, &self.logger) {
            Ok(()) => {
                self.state = FmiState::StepComplete;
                self.outputs_dirty = false;
                Status::Ok
            }
            Err(e) => {
                self.model = backup;
                self.fail(&format!("{name}: {e}"))
            }
        }
    }

    /// Brings the outputs up to date with the inputs (lazy: only after a set).
    fn refresh_outputs(&mut self) -> Result<(), Status> {
        if !self.outputs_dirty {
            return Ok(());
        }
        // In Instantiated and InitializationMode the outputs are computed at exit; before, a
        // get of an output returns its (not yet computed) current value.
        if self.state == FmiState::InitializationMode {
            let backup = self.model.clone_box();
            if let Err(e) = self.model.initialize(self.start_time, &self.logger) {
                self.model = backup;
                let name = self.words().get;
                return Err(self.fail(&format!(
                    "{name}: cannot evaluate the model during initialisation: {e}"
                )));
            }
            // initialize() may be called again at exit; it recomputes from the same parameters.
        } else if let Err(e) = self.model.update_outputs(&self.logger) {
            let name = self.words().get;
            return Err(self.fail(&format!("{name}: {e}")));
        }
        self.outputs_dirty = false;
        Ok(())
    }

    fn check_vrs(&mut self, fn_name: &str, t: VarType, vrs: &[u32]) -> Result<(), Status> {
        let n = self.model.info().variables.count(t);
        if let Some(bad) = vrs.iter().find(|&&vr| vr as usize >= n) {
            let msg = format!(
                "{fn_name}: value reference {bad} is not a {t:?} variable of this model (valid: 0..{})",
                n.saturating_sub(1)
            );
            return Err(self.fail(&msg));
        }
        Ok(())
    }

    /// Common part of every fmi2Get*: state, value references, fresh outputs.
    pub fn prepare_get(&mut self, fn_name: &str, t: VarType, vrs: &[u32]) -> Result<(), Status> {
        self.check_state(Call::Get, fn_name)?;
        self.check_vrs(fn_name, t, vrs)?;
        if matches!(
            self.state,
            FmiState::InitializationMode | FmiState::StepComplete
        ) {
            self.refresh_outputs()?;
        }
        Ok(())
    }

    /// Common part of every fmi2Set*: state, value references and writability of each one.
    pub fn prepare_set(&mut self, fn_name: &str, t: VarType, vrs: &[u32]) -> Result<(), Status> {
        self.check_state(Call::Set, fn_name)?;
        self.check_vrs(fn_name, t, vrs)?;
        let phase = match self.state {
            FmiState::Instantiated => SetPhase::Instantiated,
            FmiState::InitializationMode => SetPhase::Initialization,
            _ => SetPhase::Step,
        };
        for &vr in vrs {
            let v = self
                .model
                .info()
                .variables
                .get(t, vr)
                .expect("checked above");
            if !v.settable(phase) {
                let msg = format!(
                    "{fn_name}: variable '{}' (causality {:?}, variability {:?}) cannot be set in state {}",
                    v.name,
                    v.causality,
                    v.variability,
                    self.state.name_in(self.version)
                );
                return Err(self.fail(&msg));
            }
        }
        Ok(())
    }

    /// `fmi2DoStep`.
    pub fn do_step(&mut self, t: f64, h: f64, no_set_prior: bool) -> Status {
        self.step(t, h, no_set_prior).status
    }

    /// One communication step, for either version. FMI 2.0: a step not taken (fmi2Discard)
    /// or failed inside the model leaves the instance in StepFailed, where the master may ask
    /// `fmi2GetBooleanStatus(fmi2Terminated)` and `fmi2LastSuccessfulTime`. FMI 3.0 has no
    /// such state: fmi3Discard keeps Step Mode and reports `terminateSimulation` and
    /// `lastSuccessfulTime` directly; a model failure is fmi3Error (the Error state).
    /// Everything a step checks before the model steps: the state, the step size, the time,
    /// the stop time; and the inputs taken in.
    fn check_step(&mut self, t: f64, h: f64, no_set_prior: bool) -> Result<(), Status> {
        let name = self.words().do_step;
        self.check_state(Call::DoStep, name)?;
        self.logger.call(|| format!(
            "{name}(currentCommunicationPoint={t}, communicationStepSize={h}, noSetFMUStatePriorToCurrentPoint={no_set_prior})"
        ));
        // `!(h > 0)` and not `h <= 0`: a NaN step must be refused too.
        if !(h > 0.0 && h.is_finite()) {
            return Err(self.fail(&format!(
                "{name}: communicationStepSize = {h} must be finite and > 0"
            )));
        }
        let tol = TIME_RTOL * self.time.abs().max(1.0);
        if !(t.is_finite() && (t - self.time).abs() <= tol) {
            return Err(self.fail(&format!(
                "{name}: currentCommunicationPoint = {t} does not match the instance's time {}",
                self.time
            )));
        }
        if let Some(stop) = self.stop_time {
            let tol_stop = TIME_RTOL * stop.abs().max(1.0);
            if self.time + h > stop + tol_stop {
                let declared = self.words().experiment;
                return Err(self.fail(&format!(
                    "{name}: a step of {h} from {} goes past the stop time {stop} declared in {declared}",
                    self.time
                )));
            }
        }
        if self.outputs_dirty {
            // the outputs stay marked stale: the step writes them, a discarded step does not
            if let Err(e) = self.model.prepare_step(&self.logger) {
                return Err(self.fail(&format!("{name}: {e}")));
            }
        }
        Ok(())
    }

    pub fn step(&mut self, t: f64, h: f64, no_set_prior: bool) -> StepReport {
        let name = self.words().do_step;
        if let Err(s) = self.check_step(t, h, no_set_prior) {
            return StepReport {
                status: s,
                terminate: false,
                last_successful_time: self.time,
            };
        }
        let report = |status, inst: &Self| StepReport {
            status,
            terminate: false,
            last_successful_time: inst.time,
        };
        let step_failed = self.words().has_step_failed;
        match self.model.do_step(self.time, h, &self.logger) {
            Ok(Status::Discard) => {
                // the step was not taken: the values stay at the step's start
                if step_failed {
                    self.state = FmiState::StepFailed;
                }
                self.last_step_status = Status::Discard;
                StepReport {
                    status: Status::Discard,
                    terminate: self.model.terminated(),
                    last_successful_time: self.time,
                }
            }
            Ok(status) => {
                self.time += h;
                self.outputs_dirty = false;
                self.last_step_status = status;
                StepReport {
                    status,
                    terminate: self.model.terminated(),
                    last_successful_time: self.time,
                }
            }
            Err(e) if !step_failed => {
                let s = self.fail(&format!("{name} at t = {}: {e}", self.time));
                report(s, self)
            }
            Err(e) => {
                self.logger
                    .error(&format!("{name} at t = {}: {e}", self.time));
                self.state = FmiState::StepFailed;
                self.last_step_status = Status::Error;
                report(Status::Error, self)
            }
        }
    }

    pub fn terminate(&mut self) -> Status {
        let name = self.words().terminate;
        if let Err(s) = self.check_state(Call::Terminate, name) {
            return s;
        }
        self.logger.call(|| format!("{name}()"));
        self.state = FmiState::Terminated;
        Status::Ok
    }

    /// `fmi2Reset`: back to the freshly instantiated state with start values (section 2.1.6).
    pub fn reset(&mut self) -> Status {
        let name = self.words().reset;
        if let Err(s) = self.check_state(Call::Reset, name) {
            return s;
        }
        self.logger.call(|| format!("{name}()"));
        self.model = self.fresh.clone_box();
        self.state = FmiState::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.outputs_dirty = true;
        self.last_step_status = Status::Ok;
        Status::Ok
    }

    pub fn save_state(&self) -> SavedState {
        SavedState {
            model: self.model.clone_box(),
            fmi_state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            outputs_dirty: self.outputs_dirty,
        }
    }

    pub fn restore_state(&mut self, s: &SavedState) {
        self.model = s.model.clone_box();
        self.state = s.fmi_state;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.outputs_dirty = s.outputs_dirty;
    }

    pub fn serialize_state(&self, s: &SavedState) -> Vec<u8> {
        state::serialize(self.model.info(), s)
    }

    pub fn deserialize_state(&self, bytes: &[u8]) -> Result<SavedState, String> {
        let saved = state::deserialize(self.model.as_ref(), bytes)?;
        if !self.words().has_step_failed && saved.fmi_state == FmiState::StepFailed {
            return Err(format!(
                "the state was saved by an FMI 2.0 instance in StepFailed, a state {} does not have",
                self.words().standard
            ));
        }
        Ok(saved)
    }
}
