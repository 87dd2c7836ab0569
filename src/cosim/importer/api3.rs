//! The FMI 3.0 C API of a loaded binary: the common and co-simulation functions a master
//! drives, looked up at load time (a missing one is an error naming it). Model Exchange and
//! Scheduled Execution functions are not required: a co-simulation importer never calls them.

#![allow(non_snake_case)]

use super::slave::{Binding, Raw};
use super::*;
use crate::fmi::types3::*;

pub(super) type Fn3C = unsafe extern "C" fn(fmi3Instance) -> fmi3Status;
pub(super) type Fn3Get<T> = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *mut T,
    usize,
) -> fmi3Status;
pub(super) type Fn3Set<T> = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *const T,
    usize,
) -> fmi3Status;

function_table! {
    /// The FMI 3.0 functions this importer uses, resolved at load time.
    pub struct Fmi3Api {
        fmi3GetVersion: unsafe extern "C" fn() -> *const c_char,
        fmi3SetDebugLogging: unsafe extern "C" fn(
            fmi3Instance,
            fmi3Boolean,
            usize,
            *const fmi3String,
        ) -> fmi3Status,
        fmi3InstantiateCoSimulation: unsafe extern "C" fn(
            fmi3String,
            fmi3String,
            fmi3String,
            fmi3Boolean,
            fmi3Boolean,
            fmi3Boolean,
            fmi3Boolean,
            *const fmi3ValueReference,
            usize,
            fmi3InstanceEnvironment,
            fmi3LogMessageCallback,
            fmi3IntermediateUpdateCallback,
        ) -> fmi3Instance,
        fmi3FreeInstance: unsafe extern "C" fn(fmi3Instance),
        fmi3EnterInitializationMode: unsafe extern "C" fn(
            fmi3Instance,
            fmi3Boolean,
            fmi3Float64,
            fmi3Float64,
            fmi3Boolean,
            fmi3Float64,
        ) -> fmi3Status,
        fmi3ExitInitializationMode: Fn3C,
        fmi3EnterEventMode: Fn3C,
        fmi3Terminate: Fn3C,
        fmi3Reset: Fn3C,
        fmi3GetFloat64: Fn3Get<fmi3Float64>,
        fmi3GetInt32: Fn3Get<fmi3Int32>,
        fmi3GetBoolean: Fn3Get<fmi3Boolean>,
        fmi3GetString: Fn3Get<fmi3String>,
        fmi3SetFloat64: Fn3Set<fmi3Float64>,
        fmi3SetInt32: Fn3Set<fmi3Int32>,
        fmi3SetBoolean: Fn3Set<fmi3Boolean>,
        fmi3SetString: Fn3Set<fmi3String>,
        fmi3GetFMUState: unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status,
        fmi3SetFMUState: unsafe extern "C" fn(fmi3Instance, fmi3FMUState) -> fmi3Status,
        fmi3FreeFMUState: unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status,
        fmi3SerializedFMUStateSize:
            unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut usize) -> fmi3Status,
        fmi3SerializeFMUState:
            unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut fmi3Byte, usize) -> fmi3Status,
        fmi3DeserializeFMUState: unsafe extern "C" fn(
            fmi3Instance,
            *const fmi3Byte,
            usize,
            *mut fmi3FMUState,
        ) -> fmi3Status,
        fmi3EnterStepMode: Fn3C,
        fmi3DoStep: unsafe extern "C" fn(
            fmi3Instance,
            fmi3Float64,
            fmi3Float64,
            fmi3Boolean,
            *mut fmi3Boolean,
            *mut fmi3Boolean,
            *mut fmi3Boolean,
            *mut fmi3Float64,
        ) -> fmi3Status,
    }
}

/// What the FMI 3.0 logger callback is handed: the instance's name (FMI 3.0 passes none) and
/// the record list.
pub(super) struct Log3Env {
    pub(super) instance: String,
    pub(super) log: Arc<Mutex<Vec<LogRecord>>>,
}

/// The importer's `fmi3LogMessageCallback`: plain text, recorded like FMI 2.0 messages.
pub(super) unsafe extern "C" fn log3(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        if env.is_null() {
            return;
        }
        let e = &*(env as *const Log3Env);
        let rec = LogRecord {
            instance: e.instance.clone(),
            status,
            category: text(category),
            message: text(message),
        };
        record(&e.log, rec);
    }));
}

/// An FMI 3.0 instance's calls ([`Binding`]), with what its logger points at and what FMI 3.0
/// passes elsewhere than FMI 2.0.
pub(super) struct Binding3 {
    pub(super) api: Arc<Fmi3Api>,
    pub(super) _env: Box<Log3Env>,
    /// tolerance, start, stop of `setup_experiment`, passed at initialisation
    pub(super) experiment: (Option<f64>, f64, Option<f64>),
    /// `terminateSimulation` and `lastSuccessfulTime` of the last `fmi3DoStep`
    pub(super) last_step: (bool, f64),
}

impl Binding for Binding3 {
    fn fmi3(&self) -> Option<&Fmi3Api> {
        Some(&self.api)
    }
    unsafe fn free(&self, c: *mut c_void) {
        (self.api.fmi3FreeInstance)(c)
    }
    unsafe fn set_debug_logging(&self, c: *mut c_void, on: bool, cats: &[*const c_char]) -> Raw {
        let r = (self.api.fmi3SetDebugLogging)(c, on as u8, cats.len(), cats.as_ptr());
        ("fmi3SetDebugLogging", r)
    }
    unsafe fn setup_experiment(
        &mut self,
        _c: *mut c_void,
        experiment: (Option<f64>, f64, Option<f64>),
    ) -> Option<Raw> {
        self.experiment = experiment;
        None
    }
    unsafe fn enter_initialization_mode(&mut self, c: *mut c_void) -> Raw {
        let (tol, start, stop) = self.experiment;
        let r = (self.api.fmi3EnterInitializationMode)(
            c,
            tol.is_some() as u8,
            tol.unwrap_or(0.0),
            start,
            stop.is_some() as u8,
            stop.unwrap_or(0.0),
        );
        ("fmi3EnterInitializationMode", r)
    }
    unsafe fn exit_initialization_mode(&self, c: *mut c_void) -> Raw {
        let r = (self.api.fmi3ExitInitializationMode)(c);
        ("fmi3ExitInitializationMode", r)
    }
    unsafe fn terminate(&self, c: *mut c_void) -> Raw {
        ("fmi3Terminate", (self.api.fmi3Terminate)(c))
    }
    unsafe fn reset(&mut self, c: *mut c_void) -> Raw {
        let r = (self.api.fmi3Reset)(c);
        self.experiment = (None, 0.0, None);
        self.last_step = (false, 0.0);
        ("fmi3Reset", r)
    }
    unsafe fn get_real(&self, c: *mut c_void, vrs: &[u32], out: &mut [f64]) -> Raw {
        let (p, n) = (out.as_mut_ptr(), out.len());
        (
            "fmi3GetFloat64",
            (self.api.fmi3GetFloat64)(c, vrs.as_ptr(), vrs.len(), p, n),
        )
    }
    unsafe fn set_real(&self, c: *mut c_void, vrs: &[u32], values: &[f64]) -> Raw {
        let (p, n) = (values.as_ptr(), values.len());
        (
            "fmi3SetFloat64",
            (self.api.fmi3SetFloat64)(c, vrs.as_ptr(), vrs.len(), p, n),
        )
    }
    unsafe fn get_integer(&self, c: *mut c_void, vrs: &[u32], out: &mut [i32]) -> Raw {
        let (p, n) = (out.as_mut_ptr(), out.len());
        (
            "fmi3GetInt32",
            (self.api.fmi3GetInt32)(c, vrs.as_ptr(), vrs.len(), p, n),
        )
    }
    unsafe fn set_integer(&self, c: *mut c_void, vrs: &[u32], values: &[i32]) -> Raw {
        let (p, n) = (values.as_ptr(), values.len());
        (
            "fmi3SetInt32",
            (self.api.fmi3SetInt32)(c, vrs.as_ptr(), vrs.len(), p, n),
        )
    }
    unsafe fn get_boolean(&self, c: *mut c_void, vrs: &[u32], out: &mut [bool]) -> Raw {
        let mut bytes = vec![0u8; out.len()];
        let (p, n) = (bytes.as_mut_ptr(), bytes.len());
        let r = (self.api.fmi3GetBoolean)(c, vrs.as_ptr(), vrs.len(), p, n);
        for (o, &b) in out.iter_mut().zip(&bytes) {
            *o = b != 0;
        }
        ("fmi3GetBoolean", r)
    }
    unsafe fn set_boolean(&self, c: *mut c_void, vrs: &[u32], values: &[bool]) -> Raw {
        let bytes: Vec<u8> = values.iter().map(|&b| b as u8).collect();
        let (p, n) = (bytes.as_ptr(), bytes.len());
        (
            "fmi3SetBoolean",
            (self.api.fmi3SetBoolean)(c, vrs.as_ptr(), vrs.len(), p, n),
        )
    }
    unsafe fn set_string(&self, c: *mut c_void, vrs: &[u32], values: &[*const c_char]) -> Raw {
        let (p, n) = (values.as_ptr(), values.len());
        (
            "fmi3SetString",
            (self.api.fmi3SetString)(c, vrs.as_ptr(), vrs.len(), p, n),
        )
    }
    unsafe fn do_step(&mut self, c: *mut c_void, t: f64, h: f64) -> Raw {
        let (mut event, mut terminate, mut early) = (0u8, 0u8, 0u8);
        let mut last = t;
        let r = (self.api.fmi3DoStep)(
            c,
            t,
            h,
            1,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        );
        self.last_step = (terminate != 0, last);
        ("fmi3DoStep", r)
    }
    /// `fmi3DoStep`'s own outputs: `terminateSimulation` says whether the FMU ends the
    /// simulation (after a completed step, or instead of a discarded one), `lastSuccessfulTime`
    /// where (FMI 3.0 section 4.2.2).
    unsafe fn step_end(
        &self,
        _c: *mut c_void,
        status: Status,
        _check: &dyn Fn(&'static str, i32) -> Result<Status, CallError>,
    ) -> Result<StepOutcome, CallError> {
        let (terminate, last) = self.last_step;
        Ok(match status {
            Status::Discard if terminate => StepOutcome::Terminated {
                last_successful_time: Some(last),
            },
            Status::Discard => StepOutcome::Discarded {
                reason: "fmi3DoStep returned fmi3Discard without asking to terminate (terminateSimulation is false)".into(),
            },
            status => StepOutcome::Taken { status, terminate },
        })
    }
    unsafe fn get_fmu_state(&self, c: *mut c_void, s: &mut *mut c_void) -> Raw {
        ("fmi3GetFMUState", (self.api.fmi3GetFMUState)(c, s))
    }
    unsafe fn set_fmu_state(&self, c: *mut c_void, s: *mut c_void) -> Raw {
        ("fmi3SetFMUState", (self.api.fmi3SetFMUState)(c, s))
    }
    unsafe fn free_fmu_state(&self, c: *mut c_void, s: &mut *mut c_void) -> Raw {
        ("fmi3FreeFMUState", (self.api.fmi3FreeFMUState)(c, s))
    }
    unsafe fn serialized_size(&self, c: *mut c_void, s: *mut c_void, n: &mut usize) -> Raw {
        let r = (self.api.fmi3SerializedFMUStateSize)(c, s, n);
        ("fmi3SerializedFMUStateSize", r)
    }
    unsafe fn serialize(&self, c: *mut c_void, s: *mut c_void, buf: &mut [u8]) -> Raw {
        let r = (self.api.fmi3SerializeFMUState)(c, s, buf.as_mut_ptr(), buf.len());
        ("fmi3SerializeFMUState", r)
    }
    unsafe fn deserialize(&self, c: *mut c_void, bytes: &[u8], s: &mut *mut c_void) -> Raw {
        let r = (self.api.fmi3DeserializeFMUState)(c, bytes.as_ptr(), bytes.len(), s);
        ("fmi3DeserializeFMUState", r)
    }
}
