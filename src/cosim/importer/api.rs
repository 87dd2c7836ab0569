//! The FMI 2.0 C API of a loaded binary: every function looked up at load time.

#![allow(non_snake_case)]

use super::*;

pub(super) type Fn0 = unsafe extern "C" fn() -> *const c_char;
pub(super) type FnC = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
pub(super) type FnGet<T> =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut T) -> fmi2Status;
pub(super) type FnSet<T> =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const T) -> fmi2Status;
pub(super) type FnStatus<T> =
    unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut T) -> fmi2Status;

/// Every function of the FMI 2.0 co-simulation interface, resolved at load time.
pub struct Fmi2Api {
    pub fmi2GetTypesPlatform: Fn0,
    pub fmi2GetVersion: Fn0,
    pub fmi2SetDebugLogging:
        unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    pub fmi2Instantiate: unsafe extern "C" fn(
        fmi2String,
        fmi2Type,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> fmi2Component,
    pub fmi2FreeInstance: unsafe extern "C" fn(fmi2Component),
    pub fmi2SetupExperiment: unsafe extern "C" fn(
        fmi2Component,
        fmi2Boolean,
        fmi2Real,
        fmi2Real,
        fmi2Boolean,
        fmi2Real,
    ) -> fmi2Status,
    pub fmi2EnterInitializationMode: FnC,
    pub fmi2ExitInitializationMode: FnC,
    pub fmi2Terminate: FnC,
    pub fmi2Reset: FnC,
    pub fmi2GetReal: FnGet<fmi2Real>,
    pub fmi2GetInteger: FnGet<fmi2Integer>,
    pub fmi2GetBoolean: FnGet<fmi2Boolean>,
    pub fmi2GetString: FnGet<fmi2String>,
    pub fmi2SetReal: FnSet<fmi2Real>,
    pub fmi2SetInteger: FnSet<fmi2Integer>,
    pub fmi2SetBoolean: FnSet<fmi2Boolean>,
    pub fmi2SetString: FnSet<fmi2String>,
    pub fmi2GetFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    pub fmi2SetFMUstate: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status,
    pub fmi2FreeFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    pub fmi2SerializedFMUstateSize:
        unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status,
    pub fmi2SerializeFMUstate:
        unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
    pub fmi2DeSerializeFMUstate: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2Byte,
        usize,
        *mut fmi2FMUstate,
    ) -> fmi2Status,
    pub fmi2GetDirectionalDerivative: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2ValueReference,
        usize,
        *const fmi2Real,
        *mut fmi2Real,
    ) -> fmi2Status,
    pub fmi2SetRealInputDerivatives: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Integer,
        *const fmi2Real,
    ) -> fmi2Status,
    pub fmi2GetRealOutputDerivatives: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Integer,
        *mut fmi2Real,
    ) -> fmi2Status,
    pub fmi2DoStep:
        unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
    pub fmi2CancelStep: FnC,
    pub fmi2GetStatus: FnStatus<fmi2Status>,
    pub fmi2GetRealStatus: FnStatus<fmi2Real>,
    pub fmi2GetIntegerStatus: FnStatus<fmi2Integer>,
    pub fmi2GetBooleanStatus: FnStatus<fmi2Boolean>,
    pub fmi2GetStringStatus: FnStatus<fmi2String>,
}

/// The names of all FMI 2.0 co-simulation functions.
pub const FMI2_CS_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

impl Fmi2Api {
    /// Resolves every function; a missing one is an error naming it.
    ///
    /// # Safety
    /// The library must export the FMI 2.0 functions with their standard signatures.
    pub unsafe fn load(lib: &Library) -> Result<Self, ImportError> {
        macro_rules! sym {
            ($name:ident) => {{
                let s: libloading::Symbol<_> = lib
                    .get(concat!(stringify!($name), "\0").as_bytes())
                    .map_err(|e| {
                        ImportError(format!(
                            "the FMU binary does not export {}: {e}",
                            stringify!($name)
                        ))
                    })?;
                *s
            }};
        }
        Ok(Fmi2Api {
            fmi2GetTypesPlatform: sym!(fmi2GetTypesPlatform),
            fmi2GetVersion: sym!(fmi2GetVersion),
            fmi2SetDebugLogging: sym!(fmi2SetDebugLogging),
            fmi2Instantiate: sym!(fmi2Instantiate),
            fmi2FreeInstance: sym!(fmi2FreeInstance),
            fmi2SetupExperiment: sym!(fmi2SetupExperiment),
            fmi2EnterInitializationMode: sym!(fmi2EnterInitializationMode),
            fmi2ExitInitializationMode: sym!(fmi2ExitInitializationMode),
            fmi2Terminate: sym!(fmi2Terminate),
            fmi2Reset: sym!(fmi2Reset),
            fmi2GetReal: sym!(fmi2GetReal),
            fmi2GetInteger: sym!(fmi2GetInteger),
            fmi2GetBoolean: sym!(fmi2GetBoolean),
            fmi2GetString: sym!(fmi2GetString),
            fmi2SetReal: sym!(fmi2SetReal),
            fmi2SetInteger: sym!(fmi2SetInteger),
            fmi2SetBoolean: sym!(fmi2SetBoolean),
            fmi2SetString: sym!(fmi2SetString),
            fmi2GetFMUstate: sym!(fmi2GetFMUstate),
            fmi2SetFMUstate: sym!(fmi2SetFMUstate),
            fmi2FreeFMUstate: sym!(fmi2FreeFMUstate),
            fmi2SerializedFMUstateSize: sym!(fmi2SerializedFMUstateSize),
            fmi2SerializeFMUstate: sym!(fmi2SerializeFMUstate),
            fmi2DeSerializeFMUstate: sym!(fmi2DeSerializeFMUstate),
            fmi2GetDirectionalDerivative: sym!(fmi2GetDirectionalDerivative),
            fmi2SetRealInputDerivatives: sym!(fmi2SetRealInputDerivatives),
            fmi2GetRealOutputDerivatives: sym!(fmi2GetRealOutputDerivatives),
            fmi2DoStep: sym!(fmi2DoStep),
            fmi2CancelStep: sym!(fmi2CancelStep),
            fmi2GetStatus: sym!(fmi2GetStatus),
            fmi2GetRealStatus: sym!(fmi2GetRealStatus),
            fmi2GetIntegerStatus: sym!(fmi2GetIntegerStatus),
            fmi2GetBooleanStatus: sym!(fmi2GetBooleanStatus),
            fmi2GetStringStatus: sym!(fmi2GetStringStatus),
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Loading an FMU
