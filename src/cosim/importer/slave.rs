//! A safe wrapper over one FMU instance.

#![allow(non_snake_case)]

use super::*;

/// An opaque FMU state handed out by [`Slave::get_fmu_state`].
pub struct FmuState(fmi2FMUstate);

pub struct Slave {
    pub(super) api: Arc<Fmi2Api>,
    pub(super) _lib: Arc<Library>,
    pub(super) c: fmi2Component,
    pub(super) _env: Box<LogEnv>,
    pub(super) _callbacks: Box<fmi2CallbackFunctions>,
    pub(super) log: Arc<Mutex<Vec<LogRecord>>>,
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
