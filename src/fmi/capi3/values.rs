//! FMI 3.0 getters and setters: value references resolved to the table's slots (arrays
//! expanded, the independent variable `time` answered from the instance), counts checked, the
//! same instance methods as FMI 2.0 called. Types these models have no variables of are
//! refused naming the variable's real type.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::with_instance;
use crate::fmi::abi::{c_str_opt, slice_arg, slice_arg_mut};
use crate::fmi::instance::{Call, Instance};
use crate::fmi::model::VarType;
use crate::fmi::types::Status;
use crate::fmi::types3::*;

pub(super) fn type_name3(t: VarType) -> &'static str {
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

/// Returns a slot list to the instance for the next call.
fn give_back(inst: &mut Instance, slots: Vec<u32>) {
    inst.slot_buffer = slots;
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
            let s = inst.get_real(f, &sl, out);
            give_back(inst, sl);
            return s;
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
            Ok(sl) => {
                let s = inst.set_real(f, &sl, vals);
                give_back(inst, sl);
                s
            }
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
