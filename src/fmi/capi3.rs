//! The FMI 3.0 co-simulation C ABI, exported unprefixed from the same cdylib as FMI 2.0.
//!
//! A thin layer over the same [`Instance`] and models as [`super::capi`]: it resolves FMI 3.0
//! value references (unique over all variables, arrays grouped: [`super::model::Layout3`]) to
//! the table's slots, checks every count, and calls the same methods. Every function of the
//! common and co-simulation interfaces is exported (FMI 3.0 sections 2.3 and 4.2); the ones
//! this runtime does not support (other variable types, clocks, configuration and event mode,
//! derivatives, dependencies) return fmi3Error with the reason logged, after the state check.
//! `fmi3InstantiateModelExchange` and `fmi3InstantiateScheduledExecution` return NULL with the
//! reason: these FMUs implement co-simulation only; the Model Exchange and Scheduled Execution
//! functions are exported too (importers resolve them all at load time) and refuse every call.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::abi::{self, c_str_opt, slice_arg, slice_arg_mut, StateNames};
use super::instance::{Call, FmiVersion, Instance};
use super::instantiate_model;
use super::logging::Logger;
use super::model::VarType;
use super::types::Status;
use super::types3::*;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

unsafe fn with_instance(
    c: fmi3Instance,
    fn_name: &str,
    f: impl FnOnce(&mut Instance) -> Status,
) -> fmi3Status {
    abi::with_instance(c, FmiVersion::Fmi3, fn_name, f)
}

const STATE_NAMES: StateNames = StateNames {
    get: "fmi3GetFMUState",
    set: "fmi3SetFMUState",
    free: "fmi3FreeFMUState",
    size: "fmi3SerializedFMUStateSize",
    serialize: "fmi3SerializeFMUState",
    deserialize: "fmi3DeserializeFMUState",
};

fn type_name3(t: VarType) -> &'static str {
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
    let layout = inst
        .layout3
        .as_ref()
        .expect("FMI 3.0 instances carry their layout");
    let table = &inst.model.info().variables;
    let mut out = Vec::with_capacity(n_values);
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

/// [`slots`] for a set: the independent variable cannot be set.
fn set_slots(
    inst: &mut Instance,
    fn_name: &str,
    t: VarType,
    vrs: &[u32],
    n_values: usize,
) -> Result<Vec<u32>, Status> {
    let (sl, time_at) = slots(inst, fn_name, t, vrs, n_values)?;
    if !time_at.is_empty() {
        return Err(inst.fail(&format!(
            "{fn_name}: 'time' is the independent variable; it cannot be set (the importer sets the time through fmi3EnterInitializationMode and fmi3DoStep)"
        )));
    }
    Ok(sl)
}

/// [`slots`] for a get of a type that has no independent variable.
fn get_slots(
    inst: &mut Instance,
    fn_name: &str,
    t: VarType,
    vrs: &[u32],
    n_values: usize,
) -> Result<Vec<u32>, Status> {
    slots(inst, fn_name, t, vrs, n_values).map(|(sl, _)| sl)
}

/// Refuses a value reference list for a type this runtime has no variables of.
fn refuse_type(inst: &mut Instance, fn_name: &str, call: Call, vrs: &[u32]) -> Status {
    if let Err(s) = inst.check_state(call, fn_name) {
        return s;
    }
    match vrs.first() {
        None => Status::Ok,
        Some(&vr) => {
            let what = inst
                .layout3
                .as_ref()
                .and_then(|l| l.get(vr))
                .map(|v| {
                    let t = if v.independent {
                        VarType::Real
                    } else {
                        inst.model.info().variables.variables()[v.first].vtype
                    };
                    format!("'{}', a {} variable", v.name, type_name3(t))
                })
                .unwrap_or_else(|| "not a variable of this model".into());
            inst.fail(&format!(
                "{fn_name}: value reference {vr} is {what}; this model has no variables of this type"
            ))
        }
    }
}

/// The body of a get or set of a type this runtime has no variables of.
unsafe fn no_such_type(
    c: fmi3Instance,
    fn_name: &str,
    call: Call,
    vrs: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    with_instance(c, fn_name, |inst| {
        match slice_arg(inst, fn_name, "valueReferences", vrs, nvr) {
            Ok(vrs) => refuse_type(inst, fn_name, call, vrs),
            Err(s) => s,
        }
    })
}

/// A function of a capability this FMU declares absent: the state check, then fmi3Error.
unsafe fn unsupported(c: fmi3Instance, fn_name: &str, call: Call, why: &str) -> fmi3Status {
    with_instance(c, fn_name, |inst| {
        if inst.state == super::instance::FmiState::Fatal {
            return inst
                .check_state(call, fn_name)
                .err()
                .unwrap_or(Status::Fatal);
        }
        if !inst.allows(call) {
            let state = inst.state.name_in(FmiVersion::Fmi3);
            return inst.fail(&format!(
                "{fn_name} is not allowed in state {state} (FMI 3.0 co-simulation state machine): {why}"
            ));
        }
        inst.fail(&format!("{fn_name}: {why}"))
    })
}

// ---------------------------------------------------------------------------------------------
// Inquiry, logging, instantiation

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    VERSION3.as_ptr() as *const c_char
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    with_instance(instance, "fmi3SetDebugLogging", |inst| {
        let cats = match slice_arg(
            inst,
            "fmi3SetDebugLogging",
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
                None => return inst.fail("fmi3SetDebugLogging: a category name is NULL"),
            }
        }
        inst.set_debug_logging(loggingOn != FMI3_FALSE, &names)
    })
}

/// The resources folder from `resourcePath`: FMI 3.0 passes a native absolute path with a
/// trailing separator (not a URI as FMI 2.0 did).
fn resource_dir(p: &str) -> Result<PathBuf, String> {
    let path = PathBuf::from(p);
    if !path.is_absolute() {
        return Err(format!(
            "resourcePath '{p}' is not an absolute path (FMI 3.0 section 2.3.1)"
        ));
    }
    Ok(path)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = c_str_opt(instanceName).unwrap_or_default();
        let logger = Logger::new3(
            logMessage,
            instanceEnvironment,
            &name,
            loggingOn != FMI3_FALSE,
        );
        let refuse = |msg: &str| {
            logger.error(&format!("fmi3InstantiateCoSimulation: {msg}"));
            std::ptr::null_mut()
        };
        if name.trim().is_empty() {
            return refuse("instanceName must be a non-empty string");
        }
        if eventModeUsed != FMI3_FALSE {
            return refuse(
                "eventModeUsed = true, but this FMU has no event mode (hasEventMode = false)",
            );
        }
        if nRequiredIntermediateVariables > 0 {
            let first = if requiredIntermediateVariables.is_null() {
                "NULL".to_string()
            } else {
                (*requiredIntermediateVariables).to_string()
            };
            return refuse(&format!(
                "{nRequiredIntermediateVariables} required intermediate variables (first: {first}), but this FMU provides no intermediate update (providesIntermediateUpdate = false)"
            ));
        }
        let Some(token) = c_str_opt(instantiationToken) else {
            return refuse("instantiationToken is NULL");
        };
        let resources = match c_str_opt(resourcePath) {
            None => None,
            Some(p) => match resource_dir(&p) {
                Ok(d) => Some(d),
                Err(e) => return refuse(&e),
            },
        };
        let model = match instantiate_model(&token, resources.as_deref(), &logger) {
            Ok(m) => m,
            Err(e) => return refuse(&e.replace("fmuGUID", "instantiationToken")),
        };
        logger.call(|| {
            format!(
                "fmi3InstantiateCoSimulation: instance '{name}' of {} created",
                model.info().model_identifier
            )
        });
        abi::register(Instance::with_version(model, logger, FmiVersion::Fmi3)) as fmi3Instance
    }));
    result.unwrap_or(std::ptr::null_mut())
}

unsafe fn refuse_instantiate(
    fn_name: &str,
    instanceName: fmi3String,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    interface: &str,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let name = c_str_opt(instanceName).unwrap_or_default();
        let logger = Logger::new3(
            logMessage,
            instanceEnvironment,
            &name,
            loggingOn != FMI3_FALSE,
        );
        logger.error(&format!(
            "{fn_name}: this FMU implements Co-Simulation only, not {interface}; use fmi3InstantiateCoSimulation"
        ));
    }));
    std::ptr::null_mut()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    refuse_instantiate(
        "fmi3InstantiateModelExchange",
        instanceName,
        loggingOn,
        instanceEnvironment,
        logMessage,
        "Model Exchange",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    refuse_instantiate(
        "fmi3InstantiateScheduledExecution",
        instanceName,
        loggingOn,
        instanceEnvironment,
        logMessage,
        "Scheduled Execution",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    abi::free_instance(instance, "fmi3FreeInstance")
}

// ---------------------------------------------------------------------------------------------
// Initialisation, termination, reset

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    with_instance(instance, "fmi3EnterInitializationMode", |inst| {
        inst.enter_initialization_mode3(
            (toleranceDefined != FMI3_FALSE).then_some(tolerance),
            startTime,
            (stopTimeDefined != FMI3_FALSE).then_some(stopTime),
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3ExitInitializationMode", |inst| {
        inst.exit_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(
        instance,
        "fmi3EnterEventMode",
        Call::EventModeOnly,
        "not supported: this FMU has no event mode (hasEventMode = false)",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3Terminate", |inst| inst.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    with_instance(instance, "fmi3Reset", |inst| inst.reset())
}

// ---------------------------------------------------------------------------------------------
// Getting and setting values

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let f = "fmi3GetFloat64";
    with_instance(instance, f, |inst| {
        let vrs = match slice_arg(
            inst,
            f,
            "valueReferences",
            valueReferences,
            nValueReferences,
        ) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let out = match slice_arg_mut(inst, f, "values", values, nValues) {
            Ok(s) => s,
            Err(s) => return s,
        };
        if let Err(s) = inst.check_state(Call::Get, f) {
            return s;
        }
        let (sl, time_at) = match slots(inst, f, VarType::Real, vrs, nValues) {
            Ok(x) => x,
            Err(s) => return s,
        };
        if time_at.is_empty() {
            return inst.get_real(f, &sl, out);
        }
        let mut vals = vec![0.0; sl.len()];
        let s = inst.get_real(f, &sl, &mut vals);
        if s == Status::Ok {
            let mut it = vals.into_iter();
            for (k, o) in out.iter_mut().enumerate() {
                *o = if time_at.contains(&k) {
                    inst.time
                } else {
                    it.next().unwrap_or(f64::NAN)
                };
            }
        }
        s
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let f = "fmi3SetFloat64";
    with_instance(instance, f, |inst| {
        let vrs = match slice_arg(
            inst,
            f,
            "valueReferences",
            valueReferences,
            nValueReferences,
        ) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let vals = match slice_arg(inst, f, "values", values, nValues) {
            Ok(s) => s,
            Err(s) => return s,
        };
        if let Err(s) = inst.check_state(Call::Set, f) {
            return s;
        }
        match set_slots(inst, f, VarType::Real, vrs, nValues) {
            Ok(sl) => inst.set_real(f, &sl, vals),
            Err(s) => s,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    let f = "fmi3GetInt32";
    with_instance(instance, f, |inst| {
        let vrs = match slice_arg(
            inst,
            f,
            "valueReferences",
            valueReferences,
            nValueReferences,
        ) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let out = match slice_arg_mut(inst, f, "values", values, nValues) {
            Ok(s) => s,
            Err(s) => return s,
        };
        if let Err(s) = inst.check_state(Call::Get, f) {
            return s;
        }
        match get_slots(inst, f, VarType::Integer, vrs, nValues) {
            Ok(sl) => inst.get_integer(f, &sl, out),
            Err(s) => s,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    let f = "fmi3SetInt32";
    with_instance(instance, f, |inst| {
        let vrs = match slice_arg(
            inst,
            f,
            "valueReferences",
            valueReferences,
            nValueReferences,
        ) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let vals = match slice_arg(inst, f, "values", values, nValues) {
            Ok(s) => s,
            Err(s) => return s,
        };
        if let Err(s) = inst.check_state(Call::Set, f) {
            return s;
        }
        match set_slots(inst, f, VarType::Integer, vrs, nValues) {
            Ok(sl) => inst.set_integer(f, &sl, vals),
            Err(s) => s,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    let f = "fmi3GetBoolean";
    with_instance(instance, f, |inst| {
        let vrs = match slice_arg(
            inst,
            f,
            "valueReferences",
            valueReferences,
            nValueReferences,
        ) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let out = match slice_arg_mut(inst, f, "values", values, nValues) {
            Ok(s) => s,
            Err(s) => return s,
        };
        if let Err(s) = inst.check_state(Call::Get, f) {
            return s;
        }
        let sl = match get_slots(inst, f, VarType::Boolean, vrs, nValues) {
            Ok(sl) => sl,
            Err(s) => return s,
        };
        let mut ints = vec![0i32; sl.len()];
        let s = inst.get_boolean(f, &sl, &mut ints);
        if s == Status::Ok {
            for (o, &b) in out.iter_mut().zip(&ints) {
                *o = (b != 0) as fmi3Boolean;
            }
        }
        s
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    let f = "fmi3SetBoolean";
    with_instance(instance, f, |inst| {
        let vrs = match slice_arg(
            inst,
            f,
            "valueReferences",
            valueReferences,
            nValueReferences,
        ) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let vals = match slice_arg(inst, f, "values", values, nValues) {
            Ok(s) => s,
            Err(s) => return s,
        };
        if let Err(s) = inst.check_state(Call::Set, f) {
            return s;
        }
        match set_slots(inst, f, VarType::Boolean, vrs, nValues) {
            Ok(sl) => {
                // bytes other than 0 and 1 are refused by set_boolean, with the value named
                let ints: Vec<i32> = vals.iter().map(|&b| b as i32).collect();
                inst.set_boolean(f, &sl, &ints)
            }
            Err(s) => s,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    let f = "fmi3GetString";
    with_instance(instance, f, |inst| {
        let vrs = match slice_arg(
            inst,
            f,
            "valueReferences",
            valueReferences,
            nValueReferences,
        ) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let out = match slice_arg_mut(inst, f, "values", values, nValues) {
            Ok(s) => s,
            Err(s) => return s,
        };
        if let Err(s) = inst.check_state(Call::Get, f) {
            return s;
        }
        let sl = match get_slots(inst, f, VarType::String, vrs, nValues) {
            Ok(sl) => sl,
            Err(s) => return s,
        };
        match inst.get_string(f, &sl) {
            Ok(ptrs) => {
                out.copy_from_slice(&ptrs);
                Status::Ok
            }
            Err(s) => s,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    let f = "fmi3SetString";
    with_instance(instance, f, |inst| {
        let vrs = match slice_arg(
            inst,
            f,
            "valueReferences",
            valueReferences,
            nValueReferences,
        ) {
            Ok(s) => s,
            Err(s) => return s,
        };
        let ptrs = match slice_arg(inst, f, "values", values, nValues) {
            Ok(s) => s,
            Err(s) => return s,
        };
        if let Err(s) = inst.check_state(Call::Set, f) {
            return s;
        }
        let sl = match set_slots(inst, f, VarType::String, vrs, nValues) {
            Ok(sl) => sl,
            Err(s) => return s,
        };
        let mut vals = Vec::with_capacity(ptrs.len());
        for &p in ptrs {
            match c_str_opt(p) {
                Some(s) => vals.push(s),
                None => return inst.fail("fmi3SetString: a value is NULL"),
            }
        }
        inst.set_string(f, &sl, &vals)
    })
}

// Getters and setters of the types this runtime has no variables of: the state and the counts
// are checked, then any value reference is refused naming the variable's real type. Written
// out, not by a macro, so that cbindgen sees every exported function.

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3Float32,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3GetFloat32",
        Call::Get,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3Float32,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3SetFloat32",
        Call::Set,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3Int8,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3GetInt8",
        Call::Get,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3Int8,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3SetInt8",
        Call::Set,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3UInt8,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3GetUInt8",
        Call::Get,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3UInt8,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3SetUInt8",
        Call::Set,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3Int16,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3GetInt16",
        Call::Get,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3Int16,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3SetInt16",
        Call::Set,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3UInt16,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3GetUInt16",
        Call::Get,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3UInt16,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3SetUInt16",
        Call::Set,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3UInt32,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3GetUInt32",
        Call::Get,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3UInt32,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3SetUInt32",
        Call::Set,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3Int64,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3GetInt64",
        Call::Get,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3Int64,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3SetInt64",
        Call::Set,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3UInt64,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3GetUInt64",
        Call::Get,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3UInt64,
    _nValues: usize,
) -> fmi3Status {
    no_such_type(
        instance,
        "fmi3SetUInt64",
        Call::Set,
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    _values: *mut fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    let f = "fmi3GetBinary";
    with_instance(instance, f, |inst| {
        match slice_arg(
            inst,
            f,
            "valueReferences",
            valueReferences,
            nValueReferences,
        ) {
            Ok(vrs) => refuse_type(inst, f, Call::Get, vrs),
            Err(s) => s,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    _values: *const fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    let f = "fmi3SetBinary";
    with_instance(instance, f, |inst| {
        match slice_arg(
            inst,
            f,
            "valueReferences",
            valueReferences,
            nValueReferences,
        ) {
            Ok(vrs) => refuse_type(inst, f, Call::Set, vrs),
            Err(s) => s,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    let f = "fmi3GetClock";
    with_instance(instance, f, |inst| {
        match slice_arg(
            inst,
            f,
            "valueReferences",
            valueReferences,
            nValueReferences,
        ) {
            Ok(vrs) => refuse_type(inst, f, Call::Get, vrs),
            Err(s) => s,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    let f = "fmi3SetClock";
    with_instance(instance, f, |inst| {
        match slice_arg(
            inst,
            f,
            "valueReferences",
            valueReferences,
            nValueReferences,
        ) {
            Ok(vrs) => refuse_type(inst, f, Call::Set, vrs),
            Err(s) => s,
        }
    })
}

// ---------------------------------------------------------------------------------------------
// Dependencies, FMU state, derivatives, configuration, clocks, discrete states

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    _valueReference: fmi3ValueReference,
    _nDependencies: *mut usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetNumberOfVariableDependencies",
        Call::Get,
        "not provided (providesPerElementDependencies = false); the dependencies are in ModelStructure",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    _dependent: fmi3ValueReference,
    _elementIndicesOfDependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _elementIndicesOfIndependents: *mut usize,
    _dependencyKinds: *mut fmi3DependencyKind,
    _nDependencies: usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetVariableDependencies",
        Call::Get,
        "not provided (providesPerElementDependencies = false); the dependencies are in ModelStructure",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    with_instance(instance, STATE_NAMES.get, |inst| {
        abi::get_state(inst, &STATE_NAMES, FMUState)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    with_instance(instance, STATE_NAMES.set, |inst| {
        abi::set_state(inst, &STATE_NAMES, FMUState)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    with_instance(instance, STATE_NAMES.free, |inst| {
        abi::free_state(inst, &STATE_NAMES, FMUState)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    with_instance(instance, STATE_NAMES.size, |inst| {
        abi::serialized_size(inst, &STATE_NAMES, FMUState, size)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    with_instance(instance, STATE_NAMES.serialize, |inst| {
        abi::serialize(inst, &STATE_NAMES, FMUState, serializedState, size)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    with_instance(instance, STATE_NAMES.deserialize, |inst| {
        abi::deserialize(inst, &STATE_NAMES, serializedState, size, FMUState)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetDirectionalDerivative",
        Call::DirectionalDerivative,
        "not provided (providesDirectionalDerivatives = false)",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetAdjointDerivative",
        Call::DirectionalDerivative,
        "not provided (providesAdjointDerivatives = false)",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(
        instance,
        "fmi3EnterConfigurationMode",
        Call::EventModeOnly,
        "not supported: this FMU has no structural parameters",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(
        instance,
        "fmi3ExitConfigurationMode",
        Call::EventModeOnly,
        "not supported: this FMU has no structural parameters, so never is in Configuration Mode",
    )
}

/// The body of the clock functions: this FMU has no clocks.
unsafe fn no_clocks(
    c: fmi3Instance,
    fn_name: &str,
    vrs: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    with_instance(c, fn_name, |inst| {
        match slice_arg(inst, fn_name, "valueReferences", vrs, nvr) {
            Ok(vrs) => {
                let what = match vrs.first() {
                    Some(vr) => format!("value reference {vr} is not a clock"),
                    None => "nothing to do".into(),
                };
                inst.fail(&format!("{fn_name}: this FMU has no clocks ({what})"))
            }
            Err(s) => s,
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _intervals: *mut fmi3Float64,
    _qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    no_clocks(
        instance,
        "fmi3GetIntervalDecimal",
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
    _qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    no_clocks(
        instance,
        "fmi3GetIntervalFraction",
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _shifts: *mut fmi3Float64,
) -> fmi3Status {
    no_clocks(
        instance,
        "fmi3GetShiftDecimal",
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
) -> fmi3Status {
    no_clocks(
        instance,
        "fmi3GetShiftFraction",
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _intervals: *const fmi3Float64,
) -> fmi3Status {
    no_clocks(
        instance,
        "fmi3SetIntervalDecimal",
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
) -> fmi3Status {
    no_clocks(
        instance,
        "fmi3SetIntervalFraction",
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _shifts: *const fmi3Float64,
) -> fmi3Status {
    no_clocks(
        instance,
        "fmi3SetShiftDecimal",
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
) -> fmi3Status {
    no_clocks(
        instance,
        "fmi3SetShiftFraction",
        valueReferences,
        nValueReferences,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    unsupported(
        instance,
        "fmi3EvaluateDiscreteStates",
        Call::EventModeOnly,
        "not provided (providesEvaluateDiscreteStates = false)",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    _discreteStatesNeedUpdate: *mut fmi3Boolean,
    _terminateSimulation: *mut fmi3Boolean,
    _nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    _valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    _nextEventTimeDefined: *mut fmi3Boolean,
    _nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3UpdateDiscreteStates",
        Call::EventModeOnly,
        "only allowed in Event Mode, which this FMU does not have (hasEventMode = false)",
    )
}

// ---------------------------------------------------------------------------------------------
// Co-simulation

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(
        instance,
        "fmi3EnterStepMode",
        Call::EventModeOnly,
        "only allowed in Event Mode, which this FMU does not have (hasEventMode = false); it is in Step Mode after fmi3ExitInitializationMode",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _nValues: usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetOutputDerivatives",
        Call::GetRealOutputDerivatives,
        "not supported (maxOutputDerivativeOrder = 0)",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    with_instance(instance, "fmi3DoStep", |inst| {
        for (p, what) in [
            (eventHandlingNeeded.is_null(), "eventHandlingNeeded"),
            (terminateSimulation.is_null(), "terminateSimulation"),
            (earlyReturn.is_null(), "earlyReturn"),
            (lastSuccessfulTime.is_null(), "lastSuccessfulTime"),
        ] {
            if p {
                if let Err(s) = inst.check_state(Call::DoStep, "fmi3DoStep") {
                    return s;
                }
                return inst.fail(&format!("fmi3DoStep: {what} is NULL"));
            }
        }
        let r = inst.step(
            currentCommunicationPoint,
            communicationStepSize,
            noSetFMUStatePriorToCurrentPoint != FMI3_FALSE,
        );
        *eventHandlingNeeded = FMI3_FALSE;
        *earlyReturn = FMI3_FALSE;
        *terminateSimulation = r.terminate as fmi3Boolean;
        *lastSuccessfulTime = r.last_successful_time;
        r.status
    })
}

// ---------------------------------------------------------------------------------------------
// Model Exchange and Scheduled Execution: exported because importers resolve every function of
// the standard at load time (fmpy does); an instance of these FMUs is always a co-simulation
// one, so each call is refused with fmi3Error and the reason.

unsafe fn other_interface(c: fmi3Instance, fn_name: &str, interface: &str) -> fmi3Status {
    with_instance(c, fn_name, |inst| {
        if inst.state == super::instance::FmiState::Fatal {
            return inst
                .check_state(Call::EventModeOnly, fn_name)
                .err()
                .unwrap_or(Status::Fatal);
        }
        inst.fail(&format!(
            "{fn_name} belongs to {interface}; this is a Co-Simulation instance (fmi3InstantiateCoSimulation)"
        ))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    other_interface(instance, "fmi3EnterContinuousTimeMode", "Model Exchange")
}

#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    _enterEventMode: *mut fmi3Boolean,
    _terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    other_interface(instance, "fmi3CompletedIntegratorStep", "Model Exchange")
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, _time: fmi3Float64) -> fmi3Status {
    other_interface(instance, "fmi3SetTime", "Model Exchange")
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    _continuousStates: *const fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    other_interface(instance, "fmi3SetContinuousStates", "Model Exchange")
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    _derivatives: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    other_interface(
        instance,
        "fmi3GetContinuousStateDerivatives",
        "Model Exchange",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    _eventIndicators: *mut fmi3Float64,
    _nEventIndicators: usize,
) -> fmi3Status {
    other_interface(instance, "fmi3GetEventIndicators", "Model Exchange")
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    _continuousStates: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    other_interface(instance, "fmi3GetContinuousStates", "Model Exchange")
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    _nominals: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    other_interface(
        instance,
        "fmi3GetNominalsOfContinuousStates",
        "Model Exchange",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    _nEventIndicators: *mut usize,
) -> fmi3Status {
    other_interface(instance, "fmi3GetNumberOfEventIndicators", "Model Exchange")
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    _nContinuousStates: *mut usize,
) -> fmi3Status {
    other_interface(
        instance,
        "fmi3GetNumberOfContinuousStates",
        "Model Exchange",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    _clockReference: fmi3ValueReference,
    _activationTime: fmi3Float64,
) -> fmi3Status {
    other_interface(
        instance,
        "fmi3ActivateModelPartition",
        "Scheduled Execution",
    )
}
