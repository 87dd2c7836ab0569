//! A general FMI 2.0 co-simulation importer: unzips an `.fmu`, reads its model description
//! ([`super::description`]), loads `binaries/linux64/<modelIdentifier>.so` with libloading, looks up every fmi2 function
//! (as tools do at load time) and drives instances through a safe [`Slave`] wrapper.
//! It works for any FMI 2.0 CS FMU, not only ours.
#![allow(non_snake_case)]

pub use super::description::{
    BaseType, CoSimulationXml, DefaultExperimentXml, ModelDescription, ScalarVariableXml,
};
use crate::fmi::types::*;
use crate::fmi::uri::path_to_file_uri;
use libloading::Library;
use std::ffi::{CStr, CString};
use std::fmt;
use std::os::raw::{c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

// ---------------------------------------------------------------------------------------------
// Errors

#[derive(Debug, Clone)]
pub struct ImportError(pub String);

impl fmt::Display for ImportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for ImportError {}

/// A call that returned fmi2Error or fmi2Fatal (or fmi2Discard/Pending where not expected).
#[derive(Debug, Clone)]
pub struct CallError {
    pub function: &'static str,
    pub status: Option<Status>,
    /// The log messages the FMU emitted during the failing call.
    pub messages: Vec<String>,
}

impl fmt::Display for CallError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} returned {}",
            self.function,
            self.status.map(|s| s.name()).unwrap_or("an invalid status")
        )?;
        if !self.messages.is_empty() {
            write!(f, ": {}", self.messages.join(" | "))?;
        }
        Ok(())
    }
}
impl std::error::Error for CallError {}

// ---------------------------------------------------------------------------------------------
// The function table

type Fn0 = unsafe extern "C" fn() -> *const c_char;
type FnC = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type FnGet<T> =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut T) -> fmi2Status;
type FnSet<T> =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const T) -> fmi2Status;
type FnStatus<T> = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut T) -> fmi2Status;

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

/// An unzipped, loaded FMU. Instances made from it keep the library loaded.
pub struct Fmu {
    pub path: PathBuf,
    pub description: ModelDescription,
    dir: tempfile::TempDir,
    api: Arc<Fmi2Api>,
    lib: Arc<Library>,
}

fn unzip(fmu: &Path, dest: &Path) -> Result<(), ImportError> {
    let f = std::fs::File::open(fmu)
        .map_err(|e| ImportError(format!("cannot open {}: {e}", fmu.display())))?;
    let mut zip = zip::ZipArchive::new(f)
        .map_err(|e| ImportError(format!("{} is not a valid FMU (zip): {e}", fmu.display())))?;
    for i in 0..zip.len() {
        let mut entry = zip
            .by_index(i)
            .map_err(|e| ImportError(format!("zip entry {i}: {e}")))?;
        let Some(rel) = entry.enclosed_name() else {
            return Err(ImportError(format!(
                "zip entry '{}' escapes the FMU folder",
                entry.name()
            )));
        };
        let out = dest.join(rel);
        if entry.is_dir() {
            std::fs::create_dir_all(&out).map_err(|e| ImportError(e.to_string()))?;
            continue;
        }
        if let Some(p) = out.parent() {
            std::fs::create_dir_all(p).map_err(|e| ImportError(e.to_string()))?;
        }
        let mut w = std::fs::File::create(&out).map_err(|e| ImportError(e.to_string()))?;
        std::io::copy(&mut entry, &mut w)
            .map_err(|e| ImportError(format!("unzip {}: {e}", out.display())))?;
    }
    Ok(())
}

impl Fmu {
    /// Unzips `path` into a temporary folder, parses its description and loads its binary.
    pub fn load(path: &Path) -> Result<Fmu, ImportError> {
        let dir = tempfile::Builder::new()
            .prefix("cluster-lpv-fmu-")
            .tempdir()
            .map_err(|e| ImportError(format!("temporary folder: {e}")))?;
        unzip(path, dir.path())?;
        let xml =
            std::fs::read_to_string(dir.path().join("modelDescription.xml")).map_err(|e| {
                ImportError(format!("{}: no modelDescription.xml: {e}", path.display()))
            })?;
        let description = ModelDescription::parse(&xml).map_err(ImportError)?;
        if description.fmi_version != "2.0" {
            return Err(ImportError(format!(
                "{}: fmiVersion {} (only 2.0 is supported)",
                path.display(),
                description.fmi_version
            )));
        }
        let id = description
            .model_identifier()
            .ok_or_else(|| {
                ImportError(format!(
                    "{}: not a co-simulation FMU (no <CoSimulation>)",
                    path.display()
                ))
            })?
            .to_string();
        let so = dir
            .path()
            .join("binaries")
            .join("linux64")
            .join(format!("{id}.so"));
        // SAFETY: loading a shared library runs its initialisers; that is what importing an FMU is.
        let lib = unsafe { Library::new(&so) }
            .map_err(|e| ImportError(format!("cannot load {}: {e}", so.display())))?;
        let api = unsafe { Fmi2Api::load(&lib)? };
        Ok(Fmu {
            path: path.to_path_buf(),
            description,
            dir,
            api: Arc::new(api),
            lib: Arc::new(lib),
        })
    }

    pub fn api(&self) -> &Fmi2Api {
        &self.api
    }

    /// The `fmuResourceLocation` URI of the unzipped `resources/` folder.
    pub fn resource_uri(&self) -> String {
        let mut u = path_to_file_uri(&self.dir.path().join("resources"));
        u.push('/');
        u
    }

    pub fn unzipped_dir(&self) -> &Path {
        self.dir.path()
    }

    /// Value reference of a variable by name.
    pub fn vr(&self, name: &str) -> Result<u32, ImportError> {
        self.description
            .variable(name)
            .map(|v| v.value_reference)
            .ok_or_else(|| {
                ImportError(format!(
                    "{} has no variable '{name}'",
                    self.description.model_name
                ))
            })
    }

    pub fn vrs(&self, names: &[&str]) -> Result<Vec<u32>, ImportError> {
        names.iter().map(|n| self.vr(n)).collect()
    }

    /// Instantiates a co-simulation slave with the FMU's own GUID and resources.
    pub fn instantiate(&self, name: &str, logging_on: bool) -> Result<Slave, ImportError> {
        self.instantiate_with(
            name,
            &self.description.guid.clone(),
            Some(&self.resource_uri()),
            logging_on,
        )
    }

    /// Instantiates with an explicit GUID and resource location (for testing an FMU's checks).
    pub fn instantiate_with(
        &self,
        name: &str,
        guid: &str,
        resource_uri: Option<&str>,
        logging_on: bool,
    ) -> Result<Slave, ImportError> {
        let log = Arc::new(Mutex::new(Vec::new()));
        let env = Box::new(LogEnv {
            sink: log_sink,
            user: Arc::as_ptr(&log) as *mut c_void,
        });
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(clpv_importer_logger),
            allocateMemory: Some(calloc_cb),
            freeMemory: Some(free_cb),
            stepFinished: None,
            componentEnvironment: &*env as *const LogEnv as *mut c_void,
        });
        let cname =
            CString::new(name).map_err(|_| ImportError("instance name has a NUL".into()))?;
        let cguid = CString::new(guid).map_err(|_| ImportError("GUID has a NUL".into()))?;
        let curi = resource_uri
            .map(|u| CString::new(u).map_err(|_| ImportError("URI has a NUL".into())))
            .transpose()?;
        let c = unsafe {
            (self.api.fmi2Instantiate)(
                cname.as_ptr(),
                FMI2_CO_SIMULATION,
                cguid.as_ptr(),
                curi.as_ref()
                    .map(|u| u.as_ptr())
                    .unwrap_or(std::ptr::null()),
                &*callbacks,
                FMI2_FALSE,
                logging_on as fmi2Boolean,
            )
        };
        if c.is_null() {
            let msgs: Vec<String> = log
                .lock()
                .map(|l| l.iter().map(|r: &LogRecord| r.message.clone()).collect())
                .unwrap_or_default();
            return Err(ImportError(format!(
                "fmi2Instantiate returned NULL: {}",
                msgs.join(" | ")
            )));
        }
        Ok(Slave {
            api: self.api.clone(),
            _lib: self.lib.clone(),
            c,
            _env: env,
            _callbacks: callbacks,
            log,
        })
    }
}

// The C shim (src/cosim/logger_shim.c).
extern "C" {
    fn clpv_importer_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

unsafe extern "C" fn calloc_cb(n: usize, size: usize) -> *mut c_void {
    libc_calloc(n, size)
}
unsafe extern "C" fn free_cb(p: *mut c_void) {
    libc_free(p)
}
extern "C" {
    #[link_name = "calloc"]
    fn libc_calloc(n: usize, size: usize) -> *mut c_void;
    #[link_name = "free"]
    fn libc_free(p: *mut c_void);
}

#[repr(C)]
struct LogEnv {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    user: *mut c_void,
}

/// One message an FMU sent to the importer's logger.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    pub instance: String,
    pub status: i32,
    pub category: String,
    pub message: String,
}

unsafe extern "C" fn log_sink(
    user: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let s = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    let rec = LogRecord {
        instance: s(instance),
        status,
        category: s(category),
        message: s(message),
    };
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let log = &*(user as *const Mutex<Vec<LogRecord>>);
        if let Ok(mut l) = log.lock() {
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

// ---------------------------------------------------------------------------------------------
// A co-simulation slave

/// An opaque FMU state handed out by [`Slave::get_fmu_state`].
pub struct FmuState(fmi2FMUstate);

pub struct Slave {
    api: Arc<Fmi2Api>,
    _lib: Arc<Library>,
    c: fmi2Component,
    _env: Box<LogEnv>,
    _callbacks: Box<fmi2CallbackFunctions>,
    log: Arc<Mutex<Vec<LogRecord>>>,
}

// An FMU instance may be used from one thread at a time (FMI 2.0), which `&mut self` enforces.
unsafe impl Send for Slave {}

impl Drop for Slave {
    fn drop(&mut self) {
        unsafe { (self.api.fmi2FreeInstance)(self.c) }
    }
}

impl Slave {
    /// The raw component, for tests that drive the C API directly.
    pub fn component(&self) -> fmi2Component {
        self.c
    }
    pub fn api(&self) -> &Fmi2Api {
        &self.api
    }

    /// Log messages received so far (and clears them).
    pub fn take_log(&self) -> Vec<LogRecord> {
        self.log
            .lock()
            .map(|mut l| std::mem::take(&mut *l))
            .unwrap_or_default()
    }

    fn check(&self, function: &'static str, raw: fmi2Status) -> Result<Status, CallError> {
        match Status::from_raw(raw) {
            Some(s @ (Status::Ok | Status::Warning)) => Ok(s),
            other => Err(CallError {
                function,
                status: other,
                messages: self.take_log().into_iter().map(|r| r.message).collect(),
            }),
        }
    }

    pub fn set_debug_logging(
        &mut self,
        on: bool,
        categories: &[&str],
    ) -> Result<Status, CallError> {
        let c: Vec<CString> = categories
            .iter()
            .map(|s| CString::new(*s).unwrap())
            .collect();
        let p: Vec<*const c_char> = c.iter().map(|s| s.as_ptr()).collect();
        let r = unsafe {
            (self.api.fmi2SetDebugLogging)(self.c, on as fmi2Boolean, p.len(), p.as_ptr())
        };
        self.check("fmi2SetDebugLogging", r)
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Status, CallError> {
        let r = unsafe {
            (self.api.fmi2SetupExperiment)(
                self.c,
                tolerance.is_some() as fmi2Boolean,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", r)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<Status, CallError> {
        let r = unsafe { (self.api.fmi2EnterInitializationMode)(self.c) };
        self.check("fmi2EnterInitializationMode", r)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<Status, CallError> {
        let r = unsafe { (self.api.fmi2ExitInitializationMode)(self.c) };
        self.check("fmi2ExitInitializationMode", r)
    }

    /// setup, enter and exit initialisation in one go.
    pub fn initialize(&mut self, start: f64, stop: Option<f64>) -> Result<(), CallError> {
        self.setup_experiment(None, start, stop)?;
        self.enter_initialization_mode()?;
        self.exit_initialization_mode()?;
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<Status, CallError> {
        let r = unsafe { (self.api.fmi2Terminate)(self.c) };
        self.check("fmi2Terminate", r)
    }

    pub fn reset(&mut self) -> Result<Status, CallError> {
        let r = unsafe { (self.api.fmi2Reset)(self.c) };
        self.check("fmi2Reset", r)
    }

    pub fn get_real_into(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Status, CallError> {
        assert_eq!(vrs.len(), out.len());
        let r =
            unsafe { (self.api.fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", r)
    }

    pub fn get_real(&mut self, vrs: &[u32]) -> Result<Vec<f64>, CallError> {
        let mut out = vec![0.0; vrs.len()];
        self.get_real_into(vrs, &mut out)?;
        Ok(out)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Status, CallError> {
        assert_eq!(vrs.len(), values.len());
        let r = unsafe { (self.api.fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", r)
    }

    pub fn get_integer(&mut self, vrs: &[u32]) -> Result<Vec<i32>, CallError> {
        let mut out = vec![0; vrs.len()];
        let r =
            unsafe { (self.api.fmi2GetInteger)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetInteger", r).map(|_| out)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, CallError> {
        let r =
            unsafe { (self.api.fmi2SetInteger)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetInteger", r)
    }

    pub fn get_boolean(&mut self, vrs: &[u32]) -> Result<Vec<bool>, CallError> {
        let mut out = vec![0; vrs.len()];
        let r =
            unsafe { (self.api.fmi2GetBoolean)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetBoolean", r)
            .map(|_| out.iter().map(|&b| b != 0).collect())
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<Status, CallError> {
        let v: Vec<fmi2Boolean> = values.iter().map(|&b| b as fmi2Boolean).collect();
        let r = unsafe { (self.api.fmi2SetBoolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) };
        self.check("fmi2SetBoolean", r)
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<Status, CallError> {
        assert_eq!(vrs.len(), values.len());
        let owned: Vec<CString> = values
            .iter()
            .map(|v| CString::new(v.replace('\0', "")).expect("no NUL left"))
            .collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        let r = unsafe { (self.api.fmi2SetString)(self.c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) };
        self.check("fmi2SetString", r)
    }

    /// `fmi2GetBooleanStatus(kind)`, e.g. [`FMI2_TERMINATED`] after a step returned fmi2Discard.
    pub fn get_boolean_status(&mut self, kind: fmi2StatusKind) -> Result<bool, CallError> {
        let mut v: fmi2Boolean = FMI2_FALSE;
        let r = unsafe { (self.api.fmi2GetBooleanStatus)(self.c, kind, &mut v) };
        self.check("fmi2GetBooleanStatus", r)
            .map(|_| v != FMI2_FALSE)
    }

    /// `fmi2GetRealStatus(kind)`, e.g. [`FMI2_LAST_SUCCESSFUL_TIME`].
    pub fn get_real_status(&mut self, kind: fmi2StatusKind) -> Result<f64, CallError> {
        let mut v: fmi2Real = 0.0;
        let r = unsafe { (self.api.fmi2GetRealStatus)(self.c, kind, &mut v) };
        self.check("fmi2GetRealStatus", r).map(|_| v)
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Status, CallError> {
        let r = unsafe { (self.api.fmi2DoStep)(self.c, t, h, FMI2_TRUE) };
        self.check("fmi2DoStep", r)
    }

    pub fn get_fmu_state(&mut self) -> Result<FmuState, CallError> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let r = unsafe { (self.api.fmi2GetFMUstate)(self.c, &mut s) };
        self.check("fmi2GetFMUstate", r).map(|_| FmuState(s))
    }

    pub fn set_fmu_state(&mut self, s: &FmuState) -> Result<Status, CallError> {
        let r = unsafe { (self.api.fmi2SetFMUstate)(self.c, s.0) };
        self.check("fmi2SetFMUstate", r)
    }

    pub fn free_fmu_state(&mut self, s: FmuState) -> Result<Status, CallError> {
        let mut p = s.0;
        let r = unsafe { (self.api.fmi2FreeFMUstate)(self.c, &mut p) };
        self.check("fmi2FreeFMUstate", r)
    }

    pub fn serialize_fmu_state(&mut self, s: &FmuState) -> Result<Vec<u8>, CallError> {
        let mut n = 0usize;
        let r = unsafe { (self.api.fmi2SerializedFMUstateSize)(self.c, s.0, &mut n) };
        self.check("fmi2SerializedFMUstateSize", r)?;
        let mut buf = vec![0u8; n];
        let r = unsafe {
            (self.api.fmi2SerializeFMUstate)(self.c, s.0, buf.as_mut_ptr() as *mut fmi2Byte, n)
        };
        self.check("fmi2SerializeFMUstate", r).map(|_| buf)
    }

    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<FmuState, CallError> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let r = unsafe {
            (self.api.fmi2DeSerializeFMUstate)(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut s,
            )
        };
        self.check("fmi2DeSerializeFMUstate", r)
            .map(|_| FmuState(s))
    }
}
