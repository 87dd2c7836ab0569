//! The FMI 2.0 C API of a loaded binary: every function looked up at load time.

#![allow(non_snake_case)]

use super::slave::{Binding, Raw};
use super::*;

pub(super) type Fn0 = unsafe extern "C" fn() -> *const c_char;
pub(super) type FnC = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
pub(super) type FnGet<T> =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut T) -> fmi2Status;
pub(super) type FnSet<T> =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const T) -> fmi2Status;
pub(super) type FnStatus<T> =
    unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut T) -> fmi2Status;

function_table! {
    /// Every function of the FMI 2.0 co-simulation interface, resolved at load time.
    pub struct Fmi2Api {
        fmi2GetTypesPlatform: Fn0,
        fmi2GetVersion: Fn0,
        fmi2SetDebugLogging: unsafe extern "C" fn(
            fmi2Component,
            fmi2Boolean,
            usize,
            *const fmi2String,
        ) -> fmi2Status,
        fmi2Instantiate: unsafe extern "C" fn(
            fmi2String,
            fmi2Type,
            fmi2String,
            fmi2String,
            *const fmi2CallbackFunctions,
            fmi2Boolean,
            fmi2Boolean,
        ) -> fmi2Component,
        fmi2FreeInstance: unsafe extern "C" fn(fmi2Component),
        fmi2SetupExperiment: unsafe extern "C" fn(
            fmi2Component,
            fmi2Boolean,
            fmi2Real,
            fmi2Real,
            fmi2Boolean,
            fmi2Real,
        ) -> fmi2Status,
        fmi2EnterInitializationMode: FnC,
        fmi2ExitInitializationMode: FnC,
        fmi2Terminate: FnC,
        fmi2Reset: FnC,
        fmi2GetReal: FnGet<fmi2Real>,
        fmi2GetInteger: FnGet<fmi2Integer>,
        fmi2GetBoolean: FnGet<fmi2Boolean>,
        fmi2GetString: FnGet<fmi2String>,
        fmi2SetReal: FnSet<fmi2Real>,
        fmi2SetInteger: FnSet<fmi2Integer>,
        fmi2SetBoolean: FnSet<fmi2Boolean>,
        fmi2SetString: FnSet<fmi2String>,
        fmi2GetFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
        fmi2SetFMUstate: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status,
        fmi2FreeFMUstate: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
        fmi2SerializedFMUstateSize:
            unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status,
        fmi2SerializeFMUstate:
            unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
        fmi2DeSerializeFMUstate: unsafe extern "C" fn(
            fmi2Component,
            *const fmi2Byte,
            usize,
            *mut fmi2FMUstate,
        ) -> fmi2Status,
        fmi2GetDirectionalDerivative: unsafe extern "C" fn(
            fmi2Component,
            *const fmi2ValueReference,
            usize,
            *const fmi2ValueReference,
            usize,
            *const fmi2Real,
            *mut fmi2Real,
        ) -> fmi2Status,
        fmi2SetRealInputDerivatives: unsafe extern "C" fn(
            fmi2Component,
            *const fmi2ValueReference,
            usize,
            *const fmi2Integer,
            *const fmi2Real,
        ) -> fmi2Status,
        fmi2GetRealOutputDerivatives: unsafe extern "C" fn(
            fmi2Component,
            *const fmi2ValueReference,
            usize,
            *const fmi2Integer,
            *mut fmi2Real,
        ) -> fmi2Status,
        fmi2DoStep:
            unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
        fmi2CancelStep: FnC,
        fmi2GetStatus: FnStatus<fmi2Status>,
        fmi2GetRealStatus: FnStatus<fmi2Real>,
        fmi2GetIntegerStatus: FnStatus<fmi2Integer>,
        fmi2GetBooleanStatus: FnStatus<fmi2Boolean>,
        fmi2GetStringStatus: FnStatus<fmi2String>,
    }
}

/// The names of all FMI 2.0 co-simulation functions (those [`Fmi2Api::load`] looks up).
pub const FMI2_CS_FUNCTIONS: &[&str] = Fmi2Api::NAMES;

// ---------------------------------------------------------------------------------------------
// Loading an FMU

/// An FMI 2.0 instance's calls ([`Binding`]), with what its callbacks point at.
pub(super) struct Binding2 {
    pub(super) api: Arc<Fmi2Api>,
    pub(super) _env: Box<LogEnv>,
    pub(super) _callbacks: Box<fmi2CallbackFunctions>,
}

impl Binding for Binding2 {
    fn fmi2(&self) -> Option<&Fmi2Api> {
        Some(&self.api)
    }
    unsafe fn free(&self, c: *mut c_void) {
        (self.api.fmi2FreeInstance)(c)
    }
    unsafe fn set_debug_logging(&self, c: *mut c_void, on: bool, cats: &[*const c_char]) -> Raw {
        let r = (self.api.fmi2SetDebugLogging)(c, on as fmi2Boolean, cats.len(), cats.as_ptr());
        ("fmi2SetDebugLogging", r)
    }
    unsafe fn setup_experiment(
        &mut self,
        c: *mut c_void,
        (tolerance, start, stop): (Option<f64>, f64, Option<f64>),
    ) -> Option<Raw> {
        let r = (self.api.fmi2SetupExperiment)(
            c,
            tolerance.is_some() as fmi2Boolean,
            tolerance.unwrap_or(0.0),
            start,
            stop.is_some() as fmi2Boolean,
            stop.unwrap_or(0.0),
        );
        Some(("fmi2SetupExperiment", r))
    }
    unsafe fn enter_initialization_mode(&mut self, c: *mut c_void) -> Raw {
        let r = (self.api.fmi2EnterInitializationMode)(c);
        ("fmi2EnterInitializationMode", r)
    }
    unsafe fn exit_initialization_mode(&self, c: *mut c_void) -> Raw {
        let r = (self.api.fmi2ExitInitializationMode)(c);
        ("fmi2ExitInitializationMode", r)
    }
    unsafe fn terminate(&self, c: *mut c_void) -> Raw {
        ("fmi2Terminate", (self.api.fmi2Terminate)(c))
    }
    unsafe fn reset(&mut self, c: *mut c_void) -> Raw {
        ("fmi2Reset", (self.api.fmi2Reset)(c))
    }
    unsafe fn get_real(&self, c: *mut c_void, vrs: &[u32], out: &mut [f64]) -> Raw {
        let r = (self.api.fmi2GetReal)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
        ("fmi2GetReal", r)
    }
    unsafe fn set_real(&self, c: *mut c_void, vrs: &[u32], values: &[f64]) -> Raw {
        let r = (self.api.fmi2SetReal)(c, vrs.as_ptr(), vrs.len(), values.as_ptr());
        ("fmi2SetReal", r)
    }
    unsafe fn get_integer(&self, c: *mut c_void, vrs: &[u32], out: &mut [i32]) -> Raw {
        let r = (self.api.fmi2GetInteger)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
        ("fmi2GetInteger", r)
    }
    unsafe fn set_integer(&self, c: *mut c_void, vrs: &[u32], values: &[i32]) -> Raw {
        let r = (self.api.fmi2SetInteger)(c, vrs.as_ptr(), vrs.len(), values.as_ptr());
        ("fmi2SetInteger", r)
    }
    unsafe fn get_boolean(&self, c: *mut c_void, vrs: &[u32], out: &mut [bool]) -> Raw {
        let mut ints: Vec<fmi2Boolean> = vec![0; vrs.len()];
        let r = (self.api.fmi2GetBoolean)(c, vrs.as_ptr(), vrs.len(), ints.as_mut_ptr());
        for (o, &b) in out.iter_mut().zip(&ints) {
            *o = b != 0;
        }
        ("fmi2GetBoolean", r)
    }
    unsafe fn set_boolean(&self, c: *mut c_void, vrs: &[u32], values: &[bool]) -> Raw {
        let ints: Vec<fmi2Boolean> = values.iter().map(|&b| b as fmi2Boolean).collect();
        let r = (self.api.fmi2SetBoolean)(c, vrs.as_ptr(), vrs.len(), ints.as_ptr());
        ("fmi2SetBoolean", r)
    }
    unsafe fn set_string(&self, c: *mut c_void, vrs: &[u32], values: &[*const c_char]) -> Raw {
        let r = (self.api.fmi2SetString)(c, vrs.as_ptr(), vrs.len(), values.as_ptr());
        ("fmi2SetString", r)
    }
    unsafe fn do_step(&mut self, c: *mut c_void, t: f64, h: f64) -> Raw {
        ("fmi2DoStep", (self.api.fmi2DoStep)(c, t, h, FMI2_TRUE))
    }
    /// After fmi2Discard, `fmi2GetBooleanStatus(fmi2Terminated)` says whether the FMU ends the
    /// simulation, `fmi2GetRealStatus(fmi2LastSuccessfulTime)` where (FMI 2.0 section 4.2.3).
    unsafe fn step_end(
        &self,
        c: *mut c_void,
        status: Status,
        check: &dyn Fn(&'static str, i32) -> Result<Status, CallError>,
    ) -> Result<StepOutcome, CallError> {
        if status != Status::Discard {
            return Ok(StepOutcome::Taken {
                status,
                terminate: false,
            });
        }
        let mut ended: fmi2Boolean = FMI2_FALSE;
        let r = (self.api.fmi2GetBooleanStatus)(c, FMI2_TERMINATED, &mut ended);
        check("fmi2GetBooleanStatus", r)?;
        if ended == FMI2_FALSE {
            return Ok(StepOutcome::Discarded {
                reason: "fmi2DoStep returned fmi2Discard without asking to terminate (fmi2Terminated is false)".into(),
            });
        }
        let mut last: fmi2Real = 0.0;
        let r = (self.api.fmi2GetRealStatus)(c, FMI2_LAST_SUCCESSFUL_TIME, &mut last);
        Ok(StepOutcome::Terminated {
            last_successful_time: check("fmi2GetRealStatus", r).ok().map(|_| last),
        })
    }
    unsafe fn get_fmu_state(&self, c: *mut c_void, s: &mut *mut c_void) -> Raw {
        ("fmi2GetFMUstate", (self.api.fmi2GetFMUstate)(c, s))
    }
    unsafe fn set_fmu_state(&self, c: *mut c_void, s: *mut c_void) -> Raw {
        ("fmi2SetFMUstate", (self.api.fmi2SetFMUstate)(c, s))
    }
    unsafe fn free_fmu_state(&self, c: *mut c_void, s: &mut *mut c_void) -> Raw {
        ("fmi2FreeFMUstate", (self.api.fmi2FreeFMUstate)(c, s))
    }
    unsafe fn serialized_size(&self, c: *mut c_void, s: *mut c_void, n: &mut usize) -> Raw {
        let r = (self.api.fmi2SerializedFMUstateSize)(c, s, n);
        ("fmi2SerializedFMUstateSize", r)
    }
    unsafe fn serialize(&self, c: *mut c_void, s: *mut c_void, buf: &mut [u8]) -> Raw {
        let p = buf.as_mut_ptr() as *mut fmi2Byte;
        let r = (self.api.fmi2SerializeFMUstate)(c, s, p, buf.len());
        ("fmi2SerializeFMUstate", r)
    }
    unsafe fn deserialize(&self, c: *mut c_void, bytes: &[u8], s: &mut *mut c_void) -> Raw {
        let p = bytes.as_ptr() as *const fmi2Byte;
        let r = (self.api.fmi2DeSerializeFMUstate)(c, p, bytes.len(), s);
        ("fmi2DeSerializeFMUstate", r)
    }
}
