//! FMI 3.0 functions of capabilities these FMUs do not have (per-element dependencies,
//! derivatives, configuration mode, clocks, discrete-state updates, Model Exchange, Scheduled
//! Execution): exported, because importers resolve every function at load time, and each
//! refused with fmi3Error and the reason after the state check.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::{unsupported, with_instance};
use crate::fmi::abi::slice_arg;
use crate::fmi::instance::Call;
use crate::fmi::types::Status;
use crate::fmi::types3::*;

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
// Model Exchange and Scheduled Execution: exported because importers resolve every function of
// the standard at load time (fmpy does); an instance of these FMUs is always a co-simulation
// one, so each call is refused with fmi3Error and the reason.

unsafe fn other_interface(c: fmi3Instance, fn_name: &str, interface: &str) -> fmi3Status {
    with_instance(c, fn_name, |inst| {
        if inst.state == crate::fmi::instance::FmiState::Fatal {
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
