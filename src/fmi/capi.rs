//! The FMI 2.0 co-simulation C ABI, exported unprefixed from the cdylib.
//!
//! Each function: checks its pointers (an `fmi2Component` this library did not hand out, or has
//! already freed, is refused without being read), turns C arrays into slices, calls the
//! [`Instance`] method, and catches any Rust panic so that none crosses the C boundary (a panic
//! puts the instance in the Fatal state and is reported through the logger). The boundary's
//! shared parts are in `fmi/abi.rs`; the FMI 3.0 ABI is [`super::capi3`].
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::abi::{self, c_str_opt, slice_arg, slice_arg_mut, StateNames};
use super::instance::{FmiVersion, Instance};
use super::logging::Logger;
use super::types::*;
use super::{instantiate_model, uri};
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Runs `f` on the FMI 2.0 instance behind `c` ([`abi::with_instance`]).
unsafe fn with_instance(
    c: fmi2Component,
    fn_name: &str,
    f: impl FnOnce(&mut Instance) -> Status,
) -> fmi2Status {
    abi::with_instance(c, FmiVersion::Fmi2, fn_name, f)
}

const STATE_NAMES: StateNames = StateNames {
    get: "fmi2GetFMUstate",
    set: "fmi2SetFMUstate",
    free: "fmi2FreeFMUstate",
    size: "fmi2SerializedFMUstateSize",
    serialize: "fmi2SerializeFMUstate",
    deserialize: "fmi2DeSerializeFMUstate",
};

// ---------------------------------------------------------------------------------------------
// Inquiry, logging, instantiation

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    TYPES_PLATFORM.as_ptr() as *const c_char
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    VERSION.as_ptr() as *const c_char
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance(c, "fmi2SetDebugLogging", |inst| {
        let cats = match slice_arg(
            inst,
            "fmi2SetDebugLogging",
            "categories",
            categories,
            nCategories,
        ) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let mut names = Vec::with_capacity(cats.len());
        for &p in cats {
            match c_str_opt(p) {
                Some(n) => names.push(n),
                None => return inst.fail("fmi2SetDebugLogging: a category name is NULL"),
            }
        }
        inst.set_debug_logging(loggingOn != FMI2_FALSE, &names)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        let cb = *functions;
        let name = c_str_opt(instanceName).unwrap_or_default();
        let logger = Logger::new(
            cb.logger,
            cb.componentEnvironment,
            &name,
            loggingOn != FMI2_FALSE,
        );
        if instanceName.is_null() || name.is_empty() {
            logger.error("fmi2Instantiate: instanceName must be a non-empty string");
            return std::ptr::null_mut();
        }
        if fmuType != FMI2_CO_SIMULATION {
            logger.error(&format!(
                "fmi2Instantiate: fmuType {fmuType} requested, but this FMU implements only fmi2CoSimulation ({FMI2_CO_SIMULATION})"
            ));
            return std::ptr::null_mut();
        }
        let Some(guid) = c_str_opt(fmuGUID) else {
            logger.error("fmi2Instantiate: fmuGUID is NULL");
            return std::ptr::null_mut();
        };
        let resources = match c_str_opt(fmuResourceLocation) {
            None => None,
            Some(u) => match uri::file_uri_to_path(&u) {
                Ok(p) => Some(p),
                Err(e) => {
                    logger.error(&format!("fmi2Instantiate: {e}"));
                    return std::ptr::null_mut();
                }
            },
        };
        let model = match instantiate_model(&guid, resources.as_deref(), &logger) {
            Ok(m) => m,
            Err(e) => {
                logger.error(&format!("fmi2Instantiate: {e}"));
                return std::ptr::null_mut();
            }
        };
        logger.call(|| {
            format!(
                "fmi2Instantiate: instance '{name}' of {} created",
                model.info().model_identifier
            )
        });
        abi::register(Instance::new(model, logger)) as fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    abi::free_instance(c, "fmi2FreeInstance")
}

// ---------------------------------------------------------------------------------------------
// Initialisation, termination, reset

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(
            (toleranceDefined != FMI2_FALSE).then_some(tolerance),
            startTime,
            (stopTimeDefined != FMI2_FALSE).then_some(stopTime),
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2EnterInitializationMode", |inst| {
        inst.enter_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2ExitInitializationMode", |inst| {
        inst.exit_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Terminate", |inst| inst.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Reset", |inst| inst.reset())
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values

unsafe fn get_values<T>(
    c: fmi2Component,
    fn_name: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    get: fn(&mut Instance, &str, &[u32], &mut [T]) -> Status,
) -> fmi2Status {
    with_instance(c, fn_name, |inst| {
        let vrs = match slice_arg(inst, fn_name, "vr", vr, nvr) {
            Ok(s) => s,
            Err(s) => return s,
        };
        match slice_arg_mut(inst, fn_name, "value", value, nvr) {
            Ok(out) => get(inst, fn_name, vrs, out),
            Err(s) => s,
        }
    })
}

unsafe fn set_values<T>(
    c: fmi2Component,
    fn_name: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    set: fn(&mut Instance, &str, &[u32], &[T]) -> Status,
) -> fmi2Status {
    with_instance(c, fn_name, |inst| {
        let vrs = match slice_arg(inst, fn_name, "vr", vr, nvr) {
            Ok(s) => s,
            Err(s) => return s,
        };
        match slice_arg(inst, fn_name, "value", value, nvr) {
            Ok(vals) => set(inst, fn_name, vrs, vals),
            Err(s) => s,
        }
    })
}

// Written out (not by a macro) so that cbindgen sees every exported function.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values(c, "fmi2GetReal", vr, nvr, value, Instance::get_real)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values(c, "fmi2GetInteger", vr, nvr, value, Instance::get_integer)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values(c, "fmi2GetBoolean", vr, nvr, value, Instance::get_boolean)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values(c, "fmi2SetReal", vr, nvr, value, Instance::set_real)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values(c, "fmi2SetInteger", vr, nvr, value, Instance::set_integer)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values(c, "fmi2SetBoolean", vr, nvr, value, Instance::set_boolean)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    with_instance(c, "fmi2GetString", |inst| {
        let vrs = match slice_arg(inst, "fmi2GetString", "vr", vr, nvr) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let out = match slice_arg_mut(inst, "fmi2GetString", "value", value, nvr) {
            Ok(s) => s,
            Err(s) => return s,
        };
        match inst.get_string("fmi2GetString", vrs) {
            Ok(ptrs) => {
                out.copy_from_slice(&ptrs);
                Status::Ok
            }
            Err(s) => s,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    with_instance(c, "fmi2SetString", |inst| {
        let vrs = match slice_arg(inst, "fmi2SetString", "vr", vr, nvr) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let ptrs = match slice_arg(inst, "fmi2SetString", "value", value, nvr) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let mut vals = Vec::with_capacity(ptrs.len());
        for &p in ptrs {
            match c_str_opt(p) {
                Some(s) => vals.push(s),
                None => return inst.fail("fmi2SetString: a value is NULL"),
            }
        }
        inst.set_string("fmi2SetString", vrs, &vals)
    })
}

// ---------------------------------------------------------------------------------------------
// FMU state: get, set, free, serialise

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, STATE_NAMES.get, |inst| {
        abi::get_state(inst, &STATE_NAMES, FMUstate)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    with_instance(c, STATE_NAMES.set, |inst| {
        abi::set_state(inst, &STATE_NAMES, FMUstate)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, STATE_NAMES.free, |inst| {
        abi::free_state(inst, &STATE_NAMES, FMUstate)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with_instance(c, STATE_NAMES.size, |inst| {
        abi::serialized_size(inst, &STATE_NAMES, FMUstate, size)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with_instance(c, STATE_NAMES.serialize, |inst| {
        abi::serialize(
            inst,
            &STATE_NAMES,
            FMUstate,
            serializedState as *mut u8,
            size,
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, STATE_NAMES.deserialize, |inst| {
        abi::deserialize(
            inst,
            &STATE_NAMES,
            serializedState as *const u8,
            size,
            FMUstate,
        )
    })
}

// ---------------------------------------------------------------------------------------------
// Derivatives: not provided (capability flags false in the model description)

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2GetDirectionalDerivative", |inst| {
        if let Err(s) = inst.check_state(
            super::instance::Call::DirectionalDerivative,
            "fmi2GetDirectionalDerivative",
        ) {
            return s;
        }
        inst.fail(
            "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative = false)",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2SetRealInputDerivatives", |inst| {
        if let Err(s) = inst.check_state(
            super::instance::Call::SetRealInputDerivatives,
            "fmi2SetRealInputDerivatives",
        ) {
            return s;
        }
        inst.fail("fmi2SetRealInputDerivatives: not supported (canInterpolateInputs = false); inputs are held over each step")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2GetRealOutputDerivatives", |inst| {
        if let Err(s) = inst.check_state(
            super::instance::Call::GetRealOutputDerivatives,
            "fmi2GetRealOutputDerivatives",
        ) {
            return s;
        }
        inst.fail("fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder = 0)")
    })
}

// ---------------------------------------------------------------------------------------------
// Stepping and status

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    with_instance(c, "fmi2DoStep", |inst| {
        inst.do_step(
            currentCommunicationPoint,
            communicationStepSize,
            noSetFMUStatePriorToCurrentPoint != FMI2_FALSE,
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2CancelStep", |inst| {
        match inst.check_state(super::instance::Call::CancelStep, "fmi2CancelStep") {
            Err(s) => s,
            Ok(()) => Status::Ok,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    with_instance(c, "fmi2GetStatus", |inst| {
        if value.is_null() {
            return inst.fail("fmi2GetStatus: value is NULL");
        }
        match inst.status(s) {
            Ok(v) => {
                *value = v as fmi2Status;
                Status::Ok
            }
            Err(e) => e,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, "fmi2GetRealStatus", |inst| {
        if value.is_null() {
            return inst.fail("fmi2GetRealStatus: value is NULL");
        }
        match inst.status_real(s) {
            Ok(v) => {
                *value = v;
                Status::Ok
            }
            Err(e) => e,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance(c, "fmi2GetIntegerStatus", |inst| {
        if let Err(e) = inst.check_state(super::instance::Call::GetStatus, "fmi2GetIntegerStatus") {
            return e;
        }
        inst.fail(&format!(
            "fmi2GetIntegerStatus: status kind {s} has no Integer value in FMI 2.0"
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(c, "fmi2GetBooleanStatus", |inst| {
        if value.is_null() {
            return inst.fail("fmi2GetBooleanStatus: value is NULL");
        }
        match inst.status_boolean(s) {
            Ok(v) => {
                *value = v as fmi2Boolean;
                Status::Ok
            }
            Err(e) => e,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    with_instance(c, "fmi2GetStringStatus", |inst| {
        if let Err(e) = inst.check_state(super::instance::Call::GetStatus, "fmi2GetStringStatus") {
            return e;
        }
        inst.fail(&format!(
            "fmi2GetStringStatus: status kind {s}: there is no pending asynchronous step (fmi2DoStep never returns fmi2Pending)"
        ))
    })
}
