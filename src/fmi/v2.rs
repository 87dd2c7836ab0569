//! FMI 2.0 co-simulation: its words and state table ([`WORDS`], FMI 2.0 section 4.2.4) and
//! the status inquiries only it has (`fmi2Get*Status`, section 4.2.3). The C ABI is
//! [`super::capi`], its types [`super::types`].

use super::instance::Instance;
use super::state_machine::{Call, E, I, INIT, SC, SF, T};
use super::types::{Status, FMI2_DO_STEP_STATUS, FMI2_LAST_SUCCESSFUL_TIME, FMI2_TERMINATED};
use super::values::{Addressing, Request};
use super::version::{FmiVersion, StateNames, Words};

/// The allowed states of each call in FMI 2.0 (the co-simulation table of section 4.2.4).
fn mask(c: Call) -> u32 {
    match c {
        Call::SetDebugLogging => I | INIT | SC | SF | T | E,
        Call::SetupExperiment | Call::EnterInitializationMode => I,
        Call::ExitInitializationMode => INIT,
        Call::Terminate => SC | SF,
        Call::Reset | Call::FmuState => I | INIT | SC | SF | T | E,
        Call::Get | Call::DirectionalDerivative => INIT | SC | SF | T | E,
        Call::Set => I | INIT | SC,
        Call::SetRealInputDerivatives => I | INIT | SC,
        Call::GetRealOutputDerivatives => SC | SF | T | E,
        Call::DoStep => SC,
        Call::CancelStep => 0, // only in StepInProgress, which this FMU never enters
        Call::GetStatus => SC | SF | T,
        Call::EventModeOnly => 0,
    }
}

/// FMI 2.0 in its own words.
pub const WORDS: Words = Words {
    standard: "FMI 2.0",
    prefix: "fmi2",
    set_debug_logging: "fmi2SetDebugLogging",
    enter_init: "fmi2EnterInitializationMode",
    exit_init: "fmi2ExitInitializationMode",
    do_step: "fmi2DoStep",
    terminate: "fmi2Terminate",
    reset: "fmi2Reset",
    get: "fmi2Get*",
    free_instance: "fmi2FreeInstance",
    experiment: "fmi2SetupExperiment",
    step_complete: "StepComplete",
    vr_arg: "vr",
    values_arg: "value",
    has_step_failed: true,
    mask,
    identity: "GUID",
    value_references: |table| table.variables().iter().map(|v| v.vr).collect(),
    rewrites: &[],
    state: StateNames {
        get: "fmi2GetFMUstate",
        set: "fmi2SetFMUstate",
        free: "fmi2FreeFMUstate",
        size: "fmi2SerializedFMUstateSize",
        serialize: "fmi2SerializeFMUstate",
        deserialize: "fmi2DeSerializeFMUstate",
    },
    status: [
        "fmi2OK",
        "fmi2Warning",
        "fmi2Discard",
        "fmi2Error",
        "fmi2Fatal",
        "fmi2Pending",
    ],
};

impl Instance {
    /// `fmi2SetupExperiment` (FMI 2.0 section 2.1.6).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        if let Err(s) = self.check_state(Call::SetupExperiment, "fmi2SetupExperiment") {
            return s;
        }
        self.experiment("fmi2SetupExperiment", tolerance, start_time, stop_time)
    }

    /// `fmi2GetRealStatus`: only `fmi2LastSuccessfulTime`.
    pub fn status_real(&mut self, kind: i32) -> Result<f64, Status> {
        self.check_state(Call::GetStatus, "fmi2GetRealStatus")?;
        if kind == FMI2_LAST_SUCCESSFUL_TIME {
            Ok(self.time)
        } else {
            Err(self.fail(&format!("fmi2GetRealStatus: status kind {kind} has no Real value (only fmi2LastSuccessfulTime)")))
        }
    }

    /// `fmi2GetStatus`: only `fmi2DoStepStatus`.
    pub fn status(&mut self, kind: i32) -> Result<Status, Status> {
        self.check_state(Call::GetStatus, "fmi2GetStatus")?;
        if kind == FMI2_DO_STEP_STATUS {
            Ok(self.last_step_status)
        } else {
            Err(self.fail(&format!(
                "fmi2GetStatus: status kind {kind} has no fmi2Status value (only fmi2DoStepStatus)"
            )))
        }
    }

    /// `fmi2GetBooleanStatus`: only `fmi2Terminated`.
    pub fn status_boolean(&mut self, kind: i32) -> Result<bool, Status> {
        self.check_state(Call::GetStatus, "fmi2GetBooleanStatus")?;
        if kind == FMI2_TERMINATED {
            Ok(self.model.terminated())
        } else {
            Err(self.fail(&format!("fmi2GetBooleanStatus: status kind {kind} has no Boolean value (only fmi2Terminated)")))
        }
    }
}

/// FMI 2.0 numbers the variables per base type: a value reference is the table slot itself,
/// one value each (section 2.2.7).
pub(crate) struct V2;

impl Addressing for V2 {
    const VERSION: FmiVersion = FmiVersion::Fmi2;
    fn slots(inst: &mut Instance, q: &Request) -> Result<(Vec<u32>, Vec<usize>), Status> {
        // the instance's methods check the state and the value references
        let mut out = std::mem::take(&mut inst.slot_buffer);
        out.clear();
        out.extend_from_slice(q.vrs);
        Ok((out, Vec::new()))
    }
}
