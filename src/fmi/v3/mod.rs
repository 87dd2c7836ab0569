//! FMI 3.0 co-simulation: its words and state table ([`WORDS`], FMI 3.0 section 4.2.1) and its
//! numbering of the variables ([`layout`]: value references unique over all variables, arrays
//! grouped, section 2.4.7). The C ABI is [`super::capi3`], its types [`super::types3`].

pub mod layout;

use super::instance::{FmiVersion, Instance};
use super::model::VarType;
use super::state_machine::{Call, FmiState, E, I, INIT, SC, T};
use super::types::Status;
use super::values::{Addressing, Request};
use super::version::{StateNames, Words};

/// FMI 3.0: no StepFailed state; `fmi3Terminate` from Step Mode (Event Mode never being
/// entered); the asynchronous and status calls of 2.0 do not exist.
fn mask(c: Call) -> u32 {
    match c {
        Call::SetDebugLogging => I | INIT | SC | T | E,
        Call::SetupExperiment | Call::EnterInitializationMode => I,
        Call::ExitInitializationMode => INIT,
        Call::Terminate => SC,
        Call::Reset | Call::FmuState => I | INIT | SC | T | E,
        Call::Get | Call::DirectionalDerivative => INIT | SC | T | E,
        Call::Set => I | INIT | SC,
        Call::SetRealInputDerivatives => 0,
        Call::GetRealOutputDerivatives => SC | T | E,
        Call::DoStep => SC,
        Call::CancelStep | Call::GetStatus | Call::EventModeOnly => 0,
    }
}

/// FMI 3.0 in its own words.
pub const WORDS: Words = Words {
    standard: "FMI 3.0",
    prefix: "fmi3",
    set_debug_logging: "fmi3SetDebugLogging",
    enter_init: "fmi3EnterInitializationMode",
    exit_init: "fmi3ExitInitializationMode",
    do_step: "fmi3DoStep",
    terminate: "fmi3Terminate",
    reset: "fmi3Reset",
    get: "fmi3Get*",
    free_instance: "fmi3FreeInstance",
    experiment: "fmi3EnterInitializationMode",
    step_complete: "StepMode",
    vr_arg: "valueReferences",
    values_arg: "values",
    has_step_failed: false,
    mask,
    identity: "Instantiation token",
    value_references: |table| {
        let layout = table.layout3();
        layout.of_entry.iter().map(|&k| layout.vars[k].vr).collect()
    },
    // FMI 3.0 has no status inquiry: the step itself says that the FMU ends the simulation
    rewrites: &[
        (
            "fmi2GetBooleanStatus(fmi2Terminated)",
            "terminateSimulation",
        ),
        ("fmi2", "fmi3"),
    ],
    state: StateNames {
        get: "fmi3GetFMUState",
        set: "fmi3SetFMUState",
        free: "fmi3FreeFMUState",
        size: "fmi3SerializedFMUStateSize",
        serialize: "fmi3SerializeFMUState",
        deserialize: "fmi3DeserializeFMUState",
    },
    status: [
        "fmi3OK",
        "fmi3Warning",
        "fmi3Discard",
        "fmi3Error",
        "fmi3Fatal",
        "fmi3Fatal",
    ],
};

impl Instance {
    /// `fmi3EnterInitializationMode`: FMI 3.0 passes the experiment here.
    pub fn enter_initialization_mode3(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        let name = "fmi3EnterInitializationMode";
        if let Err(s) = self.check_state(Call::EnterInitializationMode, name) {
            return s;
        }
        match self.experiment(name, tolerance, start_time, stop_time) {
            Status::Ok => {}
            s => return s,
        }
        self.state = FmiState::InitializationMode;
        self.outputs_dirty = true;
        Status::Ok
    }
}

/// FMI 3.0 numbers the variables over all types, arrays grouped ([`layout`]): a value
/// reference stands for its array's elements, in order.
pub(crate) struct V3;

impl Addressing for V3 {
    const VERSION: FmiVersion = FmiVersion::Fmi3;
    fn slots(inst: &mut Instance, q: &Request) -> Result<(Vec<u32>, Vec<usize>), Status> {
        let fn_name = q.fn_name;
        inst.check_state(q.call, fn_name)?;
        let (sl, time_at) = slots(inst, fn_name, q.t, q.vrs, q.n_values)?;
        if q.call == Call::Set && !time_at.is_empty() {
            return Err(inst.fail(&format!(
                "{fn_name}: 'time' is the independent variable; it cannot be set (the importer sets the time through fmi3EnterInitializationMode and fmi3DoStep)"
            )));
        }
        Ok((sl, time_at))
    }
}

pub(crate) fn type_name3(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// The table slots behind FMI 3.0 value references of type `t`, arrays expanded, with the
/// total count checked against `n_values`; and the positions in the values where the
/// independent variable `time` was asked for (a get fills them in, a set is refused).
fn slots(
    inst: &mut Instance,
    fn_name: &str,
    t: VarType,
    vrs: &[u32],
    n_values: usize,
) -> Result<(Vec<u32>, Vec<usize>), Status> {
    // the instance's buffer: the getters and setters hand it back ([`give_back`])
    let mut out = std::mem::take(&mut inst.slot_buffer);
    out.clear();
    out.reserve(n_values);
    let layout = inst
        .layout3
        .as_ref()
        .expect("FMI 3.0 instances carry their layout");
    let table = &inst.model.info().variables;
    let mut time_at = Vec::new();
    let mut bad = None;
    for &vr in vrs {
        match layout.get(vr) {
            None => {
                bad = Some(format!(
                    "{fn_name}: value reference {vr} is not a variable of this model (valid: 0..{})",
                    layout.vars.len().saturating_sub(1)
                ));
                break;
            }
            Some(v) if v.independent => {
                if t != VarType::Real {
                    bad = Some(format!(
                        "{fn_name}: value reference {vr} is 'time', a Float64 variable, not {}",
                        type_name3(t)
                    ));
                    break;
                }
                time_at.push(out.len() + time_at.len());
            }
            Some(v) => {
                let first = &table.variables()[v.first];
                if first.vtype != t {
                    bad = Some(format!(
                        "{fn_name}: value reference {vr} is '{}', a {} variable, not {}",
                        v.name,
                        type_name3(first.vtype),
                        type_name3(t)
                    ));
                    break;
                }
                out.extend(
                    table.variables()[v.first..v.first + v.len]
                        .iter()
                        .map(|e| e.vr),
                );
            }
        }
    }
    let total = out.len() + time_at.len();
    if bad.is_none() && total != n_values {
        bad = Some(format!(
            "{fn_name}: nValues = {n_values}, but the {} value references hold {total} values",
            vrs.len()
        ));
    }
    match bad {
        Some(msg) => Err(inst.fail(&msg)),
        None => Ok((out, time_at)),
    }
}
