//! The FMI 3.0 C API of a loaded binary: the common and co-simulation functions a master
//! drives, looked up at load time (a missing one is an error naming it). Model Exchange and
//! Scheduled Execution functions are not required: a co-simulation importer never calls them.

#![allow(non_snake_case)]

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

/// The FMI 3.0 functions this importer uses, resolved at load time.
pub struct Fmi3Api {
    pub fmi3GetVersion: unsafe extern "C" fn() -> *const c_char,
    pub fmi3SetDebugLogging:
        unsafe extern "C" fn(fmi3Instance, fmi3Boolean, usize, *const fmi3String) -> fmi3Status,
    pub fmi3InstantiateCoSimulation: unsafe extern "C" fn(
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
    pub fmi3FreeInstance: unsafe extern "C" fn(fmi3Instance),
    pub fmi3EnterInitializationMode: unsafe extern "C" fn(
        fmi3Instance,
        fmi3Boolean,
        fmi3Float64,
        fmi3Float64,
        fmi3Boolean,
        fmi3Float64,
    ) -> fmi3Status,
    pub fmi3ExitInitializationMode: Fn3C,
    pub fmi3EnterEventMode: Fn3C,
    pub fmi3Terminate: Fn3C,
    pub fmi3Reset: Fn3C,
    pub fmi3GetFloat64: Fn3Get<fmi3Float64>,
    pub fmi3GetInt32: Fn3Get<fmi3Int32>,
    pub fmi3GetBoolean: Fn3Get<fmi3Boolean>,
    pub fmi3GetString: Fn3Get<fmi3String>,
    pub fmi3SetFloat64: Fn3Set<fmi3Float64>,
    pub fmi3SetInt32: Fn3Set<fmi3Int32>,
    pub fmi3SetBoolean: Fn3Set<fmi3Boolean>,
    pub fmi3SetString: Fn3Set<fmi3String>,
    pub fmi3GetFMUState: unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status,
    pub fmi3SetFMUState: unsafe extern "C" fn(fmi3Instance, fmi3FMUState) -> fmi3Status,
    pub fmi3FreeFMUState: unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status,
    pub fmi3SerializedFMUStateSize:
        unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut usize) -> fmi3Status,
    pub fmi3SerializeFMUState:
        unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut fmi3Byte, usize) -> fmi3Status,
    pub fmi3DeserializeFMUState:
        unsafe extern "C" fn(fmi3Instance, *const fmi3Byte, usize, *mut fmi3FMUState) -> fmi3Status,
    pub fmi3EnterStepMode: Fn3C,
    pub fmi3DoStep: unsafe extern "C" fn(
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

impl Fmi3Api {
    /// Resolves every function; a missing one is an error naming it.
    ///
    /// # Safety
    /// The library must export the FMI 3.0 functions with their standard signatures.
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
        Ok(Fmi3Api {
            fmi3GetVersion: sym!(fmi3GetVersion),
            fmi3SetDebugLogging: sym!(fmi3SetDebugLogging),
            fmi3InstantiateCoSimulation: sym!(fmi3InstantiateCoSimulation),
            fmi3FreeInstance: sym!(fmi3FreeInstance),
            fmi3EnterInitializationMode: sym!(fmi3EnterInitializationMode),
            fmi3ExitInitializationMode: sym!(fmi3ExitInitializationMode),
            fmi3EnterEventMode: sym!(fmi3EnterEventMode),
            fmi3Terminate: sym!(fmi3Terminate),
            fmi3Reset: sym!(fmi3Reset),
            fmi3GetFloat64: sym!(fmi3GetFloat64),
            fmi3GetInt32: sym!(fmi3GetInt32),
            fmi3GetBoolean: sym!(fmi3GetBoolean),
            fmi3GetString: sym!(fmi3GetString),
            fmi3SetFloat64: sym!(fmi3SetFloat64),
            fmi3SetInt32: sym!(fmi3SetInt32),
            fmi3SetBoolean: sym!(fmi3SetBoolean),
            fmi3SetString: sym!(fmi3SetString),
            fmi3GetFMUState: sym!(fmi3GetFMUState),
            fmi3SetFMUState: sym!(fmi3SetFMUState),
            fmi3FreeFMUState: sym!(fmi3FreeFMUState),
            fmi3SerializedFMUStateSize: sym!(fmi3SerializedFMUStateSize),
            fmi3SerializeFMUState: sym!(fmi3SerializeFMUState),
            fmi3DeserializeFMUState: sym!(fmi3DeserializeFMUState),
            fmi3EnterStepMode: sym!(fmi3EnterStepMode),
            fmi3DoStep: sym!(fmi3DoStep),
        })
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
        let s = |p: *const c_char| {
            if p.is_null() {
                String::new()
            } else {
                CStr::from_ptr(p).to_string_lossy().into_owned()
            }
        };
        let rec = LogRecord {
            instance: e.instance.clone(),
            status,
            category: s(category),
            message: s(message),
        };
        if let Ok(mut l) = e.log.lock() {
            // debugging aid: every FMU log message also to stderr (docs/environment.md)
            if std::env::var_os("CLUSTER_LPV_ECHO_FMU_LOG").is_some() {
                eprintln!(
                    "[{}] {} {}: {}",
                    rec.instance, rec.status, rec.category, rec.message
                );
            }
            l.push(rec);
        }
    }));
}
