//! A general FMI 2.0 and FMI 3.0 co-simulation importer: unzips an `.fmu`, reads its model
//! description ([`super::description`], [`super::description3`]), loads
//! `binaries/linux64/<modelIdentifier>.so` (FMI 2.0) or `binaries/x86_64-linux/...` (FMI 3.0)
//! with libloading, looks up the functions (as tools do at load time) and drives instances
//! through one safe [`Slave`] wrapper whatever the version, so that masters mix both.
//! It works for any FMI 2.0 or 3.0 CS FMU, not only ours.
#![allow(non_snake_case)]

pub use super::description::{
    BaseType, CoSimulationXml, DefaultExperimentXml, ModelDescription, ScalarVariableXml,
};
use crate::fmi::types::*;
use crate::fmi::uri::path_to_file_uri;
use crate::fmi::FmiVersion;
use libloading::Library;
use std::ffi::{CStr, CString};
use std::fmt;
use std::os::raw::{c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// Declares a version's function table, `pub struct $api { $name: $type, ... }`, one field per
/// C function named as the standard names it, with `NAMES` (the functions, in order) and
/// `load` (each field the library's function of that name, by [`symbol`]). The versions list
/// their own functions; the lookup is written once.
macro_rules! function_table {
    ($(#[$meta:meta])* pub struct $api:ident { $($name:ident: $ty:ty,)* }) => {
        $(#[$meta])*
        pub struct $api {
            $(pub $name: $ty,)*
        }

        impl $api {
            /// The names of the table's functions, in the order of the table.
            pub const NAMES: &'static [&'static str] = &[$(stringify!($name)),*];

            /// Resolves every function; a missing one is an error naming it.
            ///
            /// # Safety
            /// The library must export the functions with their standard signatures.
            pub unsafe fn load(lib: &Library) -> Result<Self, ImportError> {
                Ok($api {
                    $($name: super::symbol(lib, concat!(stringify!($name), "\0"))?,)*
                })
            }
        }
    };
}

mod api;
mod api3;
mod logging;
mod slave;
pub use api::*;
pub use api3::Fmi3Api;
pub use logging::*;
pub use slave::*;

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
        let version = if self.function.starts_with("fmi3") {
            FmiVersion::Fmi3
        } else {
            FmiVersion::Fmi2
        };
        let name = |s: Status| s.name_in(version);
        write!(
            f,
            "{} returned {}",
            self.function,
            self.status.map(name).unwrap_or("an invalid status")
        )?;
        if !self.messages.is_empty() {
            write!(f, ": {}", self.messages.join(" | "))?;
        }
        Ok(())
    }
}
impl std::error::Error for CallError {}

/// How a communication step ended, in no version's words: the importer asks the FMU (FMI 2.0:
/// the status inquiries after fmi2Discard; FMI 3.0: `fmi3DoStep`'s own outputs), the master
/// reads only this.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The step was taken (OK or Warning); `terminate` when the FMU asks to end the simulation
    /// after it (FMI 3.0 `terminateSimulation` on a completed step; FMI 2.0 has no such signal).
    Taken { status: Status, terminate: bool },
    /// The step was not taken and the FMU does not end the simulation: a fixed-step master
    /// cannot go on. `reason` says so in the FMU's version's words.
    Discarded { reason: String },
    /// The step was not taken: the FMU ended the simulation, at `last_successful_time` where it
    /// says.
    Terminated { last_successful_time: Option<f64> },
}

// ---------------------------------------------------------------------------------------------
// The function table

/// The function table of a loaded binary, of its FMI version.
#[derive(Clone)]
pub(super) enum Api {
    V2(Arc<Fmi2Api>),
    V3(Arc<Fmi3Api>),
}

/// An unzipped, loaded FMU. Instances made from it keep the library loaded.
pub struct Fmu {
    pub path: PathBuf,
    pub description: ModelDescription,
    pub(super) dir: tempfile::TempDir,
    pub(super) api: Api,
    pub(super) lib: Arc<Library>,
}

/// The function `name` (NUL-terminated) of `lib`, as a `T` (a function pointer type).
///
/// # Safety
/// `T` must be the function's C signature.
pub(super) unsafe fn symbol<T: Copy>(lib: &Library, name: &str) -> Result<T, ImportError> {
    let s: libloading::Symbol<T> = lib.get(name.as_bytes()).map_err(|e| {
        ImportError(format!(
            "the FMU binary does not export {}: {e}",
            name.trim_end_matches('\0')
        ))
    })?;
    Ok(*s)
}

pub(super) fn unzip(fmu: &Path, dest: &Path) -> Result<(), ImportError> {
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
        let fmi3 = description.is_fmi3();
        if !(fmi3 || description.fmi_version == "2.0") {
            return Err(ImportError(format!(
                "{}: fmiVersion {} (2.0 and 3.0 are supported)",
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
        // FMI 3.0 section 2.5.1: platform tuples; FMI 2.0: linux64
        let platform = if fmi3 { "x86_64-linux" } else { "linux64" };
        let so = dir
            .path()
            .join("binaries")
            .join(platform)
            .join(format!("{id}.so"));
        // SAFETY: loading a shared library runs its initialisers; that is what importing an FMU is.
        let lib = unsafe { Library::new(&so) }
            .map_err(|e| ImportError(format!("cannot load {}: {e}", so.display())))?;
        let api = if fmi3 {
            Api::V3(Arc::new(unsafe { Fmi3Api::load(&lib)? }))
        } else {
            Api::V2(Arc::new(unsafe { Fmi2Api::load(&lib)? }))
        };
        Ok(Fmu {
            path: path.to_path_buf(),
            description,
            dir,
            api,
            lib: Arc::new(lib),
        })
    }

    /// The FMI 2.0 function table (`None` for an FMI 3.0 FMU).
    pub fn api(&self) -> Option<&Fmi2Api> {
        match &self.api {
            Api::V2(a) => Some(a),
            Api::V3(_) => None,
        }
    }

    /// The FMI 3.0 function table (`None` for an FMI 2.0 FMU).
    pub fn api3(&self) -> Option<&Fmi3Api> {
        match &self.api {
            Api::V3(a) => Some(a),
            Api::V2(_) => None,
        }
    }

    pub fn is_fmi3(&self) -> bool {
        matches!(self.api, Api::V3(_))
    }

    /// The `fmuResourceLocation` URI of the unzipped `resources/` folder.
    pub fn resource_uri(&self) -> String {
        let mut u = path_to_file_uri(&self.dir.path().join("resources"));
        u.push('/');
        u
    }

    /// The resources folder as the FMU's version wants it: a file URI (FMI 2.0
    /// `fmuResourceLocation`) or an absolute path with a trailing separator (FMI 3.0
    /// `resourcePath`).
    pub fn resource_location(&self) -> String {
        if self.is_fmi3() {
            let mut p = self.dir.path().join("resources").display().to_string();
            p.push(std::path::MAIN_SEPARATOR);
            p
        } else {
            self.resource_uri()
        }
    }

    pub fn unzipped_dir(&self) -> &Path {
        self.dir.path()
    }

    /// Value reference of a variable by name.
    pub fn vr(&self, name: &str) -> Result<u32, ImportError> {
        if let Some(v) = self.description.variable(name) {
            return Ok(v.value_reference);
        }
        // FMI 3.0 arrays: `x0[3]` is an element of the array variable `x0`
        if let Some(base) = name.split('[').next().filter(|b| b.len() < name.len()) {
            if let Some(v) = self.description.variable(base) {
                if let Some(n) = v.array_len {
                    return Err(ImportError(format!(
                        "{}: '{name}' is an element of the FMI 3.0 array variable '{base}' ({n} values, value reference {}); set or get the whole array",
                        self.description.model_name, v.value_reference
                    )));
                }
            }
        }
        Err(ImportError(format!(
            "{} has no variable '{name}'",
            self.description.model_name
        )))
    }

    pub fn vrs(&self, names: &[&str]) -> Result<Vec<u32>, ImportError> {
        names.iter().map(|n| self.vr(n)).collect()
    }

    /// Instantiates a co-simulation slave with the FMU's own GUID and resources.
    pub fn instantiate(&self, name: &str, logging_on: bool) -> Result<Slave, ImportError> {
        self.instantiate_with(
            name,
            &self.description.guid.clone(),
            Some(&self.resource_location()),
            logging_on,
        )
    }

    /// Instantiates with an explicit GUID (FMI 3.0: instantiation token) and resource location
    /// (FMI 2.0: a file URI; FMI 3.0: a path), for testing an FMU's checks.
    pub fn instantiate_with(
        &self,
        name: &str,
        guid: &str,
        resource_uri: Option<&str>,
        logging_on: bool,
    ) -> Result<Slave, ImportError> {
        let log = Arc::new(Mutex::new(Vec::new()));
        let api = match &self.api {
            Api::V2(a) => a.clone(),
            Api::V3(a) => {
                return self.instantiate3(a.clone(), log, name, guid, resource_uri, logging_on)
            }
        };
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
        let cname = c_string(name, "instance name")?;
        let cguid = c_string(guid, "GUID")?;
        let curi = resource_uri.map(|u| c_string(u, "URI")).transpose()?;
        let c = unsafe {
            (api.fmi2Instantiate)(
                cname.as_ptr(),
                FMI2_CO_SIMULATION,
                cguid.as_ptr(),
                ptr_or_null(&curi),
                &*callbacks,
                FMI2_FALSE,
                logging_on as fmi2Boolean,
            )
        };
        if c.is_null() {
            return Err(instantiation_failed("fmi2Instantiate", &log));
        }
        Ok(Slave {
            binding: Box::new(api::Binding2 {
                api,
                _env: env,
                _callbacks: callbacks,
            }),
            _lib: self.lib.clone(),
            c,
            log,
        })
    }

    fn instantiate3(
        &self,
        api: Arc<Fmi3Api>,
        log: Arc<Mutex<Vec<LogRecord>>>,
        name: &str,
        token: &str,
        resource_path: Option<&str>,
        logging_on: bool,
    ) -> Result<Slave, ImportError> {
        let env = Box::new(api3::Log3Env {
            instance: name.to_string(),
            log: log.clone(),
        });
        let cname = c_string(name, "instance name")?;
        let ctoken = c_string(token, "instantiation token")?;
        let cpath = resource_path
            .map(|u| c_string(u, "resource path"))
            .transpose()?;
        let c = unsafe {
            (api.fmi3InstantiateCoSimulation)(
                cname.as_ptr(),
                ctoken.as_ptr(),
                ptr_or_null(&cpath),
                0,
                logging_on as u8,
                0, // eventModeUsed: this importer steps without event handling
                0, // earlyReturnAllowed
                std::ptr::null(),
                0,
                &*env as *const api3::Log3Env as *mut c_void,
                Some(api3::log3),
                None,
            )
        };
        if c.is_null() {
            return Err(instantiation_failed("fmi3InstantiateCoSimulation", &log));
        }
        Ok(Slave {
            binding: Box::new(api3::Binding3 {
                api,
                _env: env,
                experiment: (None, 0.0, None),
                last_step: (false, 0.0),
            }),
            _lib: self.lib.clone(),
            c,
            log,
        })
    }
}

/// `text` as a C string; `what` names it in the error.
fn c_string(text: &str, what: &str) -> Result<CString, ImportError> {
    CString::new(text).map_err(|_| ImportError(format!("{what} has a NUL")))
}

/// The string's pointer, or NULL for none.
fn ptr_or_null(s: &Option<CString>) -> *const c_char {
    s.as_ref().map(|u| u.as_ptr()).unwrap_or(std::ptr::null())
}

/// The error of an instantiation `function` that returned NULL, with what the FMU logged.
fn instantiation_failed(function: &str, log: &Mutex<Vec<LogRecord>>) -> ImportError {
    let msgs: Vec<String> = log
        .lock()
        .map(|l| l.iter().map(|r: &LogRecord| r.message.clone()).collect())
        .unwrap_or_default();
    ImportError(format!("{function} returned NULL: {}", msgs.join(" | ")))
}

// The C shim (src/cosim/logger_shim.c).
