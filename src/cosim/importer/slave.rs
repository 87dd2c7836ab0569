//! A safe wrapper over one FMU instance, FMI 2.0 or FMI 3.0: the same methods for both, so the
//! masters do not know which version they drive. Where the versions differ, the FMI 3.0 side
//! maps: `setup_experiment` records the experiment that `fmi3EnterInitializationMode` takes;
//! `fmi2Terminated` and `fmi2LastSuccessfulTime` are answered from the last `fmi3DoStep`'s
//! `terminateSimulation` and `lastSuccessfulTime`; an array variable is one value reference
//! with as many values as elements.

#![allow(non_snake_case)]

use super::*;

/// An opaque FMU state handed out by [`Slave::get_fmu_state`].
pub struct FmuState(*mut c_void);

pub(super) enum SlaveApi {
    V2 {
        api: Arc<Fmi2Api>,
        _env: Box<LogEnv>,
        _callbacks: Box<fmi2CallbackFunctions>,
    },
    V3 {
        api: Arc<Fmi3Api>,
        _env: Box<api3::Log3Env>,
        /// tolerance, start, stop of `setup_experiment`, passed at initialisation
        experiment: (Option<f64>, f64, Option<f64>),
        /// `terminateSimulation` and `lastSuccessfulTime` of the last `fmi3DoStep`
        last_step: (bool, f64),
    },
}

pub struct Slave {
    pub(super) api: SlaveApi,
    pub(super) _lib: Arc<Library>,
    pub(super) c: *mut c_void,
    pub(super) log: Arc<Mutex<Vec<LogRecord>>>,
}

// An FMU instance may be used from one thread at a time (FMI 2.0 and 3.0), which `&mut self`
// enforces.
unsafe impl Send for Slave {}

impl Drop for Slave {
    fn drop(&mut self) {
        match &self.api {
            SlaveApi::V2 { api, .. } => unsafe { (api.fmi2FreeInstance)(self.c) },
            SlaveApi::V3 { api, .. } => unsafe { (api.fmi3FreeInstance)(self.c) },
        }
    }
}

/// Calls the FMI 2.0 or the FMI 3.0 function with its arguments, and checks the status:
/// `call!(self, fmi2X(args2), fmi3X(args3))`.
macro_rules! call {
    ($self:ident, $f2:ident($($a2:expr),*), $f3:ident($($a3:expr),*)) => {
        match &$self.api {
            SlaveApi::V2 { api, .. } => {
                let r = unsafe { (api.$f2)($self.c, $($a2),*) };
                $self.check(stringify!($f2), r)
            }
            SlaveApi::V3 { api, .. } => {
                let r = unsafe { (api.$f3)($self.c, $($a3),*) };
                $self.check(stringify!($f3), r)
            }
        }
    };
}

impl Slave {
    /// The raw component / instance, for tests that drive the C API directly.
    pub fn component(&self) -> *mut c_void {
        self.c
    }

    /// The FMI 2.0 function table (`None` for an FMI 3.0 instance).
    pub fn api(&self) -> Option<&Fmi2Api> {
        match &self.api {
            SlaveApi::V2 { api, .. } => Some(api),
            SlaveApi::V3 { .. } => None,
        }
    }

    /// The FMI 3.0 function table (`None` for an FMI 2.0 instance).
    pub fn api3(&self) -> Option<&Fmi3Api> {
        match &self.api {
            SlaveApi::V3 { api, .. } => Some(api),
            SlaveApi::V2 { .. } => None,
        }
    }

    pub fn is_fmi3(&self) -> bool {
        matches!(self.api, SlaveApi::V3 { .. })
    }

    /// Log messages received so far (and clears them).
    pub fn take_log(&self) -> Vec<LogRecord> {
        self.log
            .lock()
            .map(|mut l| std::mem::take(&mut *l))
            .unwrap_or_default()
    }

    fn check(&self, function: &'static str, raw: i32) -> Result<Status, CallError> {
        match Status::from_raw(raw) {
            Some(s @ (Status::Ok | Status::Warning)) => Ok(s),
            // FMI 3.0 has no Pending: a 5 is an invalid status there
            Some(Status::Pending) if self.is_fmi3() => Err(CallError {
                function,
                status: None,
                messages: self.take_log().into_iter().map(|r| r.message).collect(),
            }),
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
            .map(|s| CString::new(s.replace('\0', "")).expect("no NUL left"))
            .collect();
        let p: Vec<*const c_char> = c.iter().map(|s| s.as_ptr()).collect();
        call!(
            self,
            fmi2SetDebugLogging(on as fmi2Boolean, p.len(), p.as_ptr()),
            fmi3SetDebugLogging(on as u8, p.len(), p.as_ptr())
        )
    }

    /// FMI 2.0: `fmi2SetupExperiment`. FMI 3.0: records the experiment for
    /// [`Slave::enter_initialization_mode`] (there is no such call; nothing is called).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Status, CallError> {
        match &mut self.api {
            SlaveApi::V2 { api, .. } => {
                let r = unsafe {
                    (api.fmi2SetupExperiment)(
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
            SlaveApi::V3 { experiment, .. } => {
                *experiment = (tolerance, start, stop);
                Ok(Status::Ok)
            }
        }
    }

    pub fn enter_initialization_mode(&mut self) -> Result<Status, CallError> {
        match &self.api {
            SlaveApi::V2 { api, .. } => {
                let r = unsafe { (api.fmi2EnterInitializationMode)(self.c) };
                self.check("fmi2EnterInitializationMode", r)
            }
            SlaveApi::V3 {
                api, experiment, ..
            } => {
                let (tol, start, stop) = *experiment;
                let r = unsafe {
                    (api.fmi3EnterInitializationMode)(
                        self.c,
                        tol.is_some() as u8,
                        tol.unwrap_or(0.0),
                        start,
                        stop.is_some() as u8,
                        stop.unwrap_or(0.0),
                    )
                };
                self.check("fmi3EnterInitializationMode", r)
            }
        }
    }

    pub fn exit_initialization_mode(&mut self) -> Result<Status, CallError> {
        call!(
            self,
            fmi2ExitInitializationMode(),
            fmi3ExitInitializationMode()
        )
    }

    /// setup, enter and exit initialisation in one go.
    pub fn initialize(&mut self, start: f64, stop: Option<f64>) -> Result<(), CallError> {
        self.setup_experiment(None, start, stop)?;
        self.enter_initialization_mode()?;
        self.exit_initialization_mode()?;
        Ok(())
    }

    pub fn terminate(&mut self) -> Result<Status, CallError> {
        call!(self, fmi2Terminate(), fmi3Terminate())
    }

    pub fn reset(&mut self) -> Result<Status, CallError> {
        let r = call!(self, fmi2Reset(), fmi3Reset());
        if let SlaveApi::V3 {
            experiment,
            last_step,
            ..
        } = &mut self.api
        {
            *experiment = (None, 0.0, None);
            *last_step = (false, 0.0);
        }
        r
    }

    /// Reals (FMI 3.0: Float64) into `out`. FMI 2.0: one value per reference; FMI 3.0: as many
    /// as the references hold (an array reference holds all its elements).
    pub fn get_real_into(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Status, CallError> {
        if !self.is_fmi3() {
            assert_eq!(vrs.len(), out.len());
        }
        call!(
            self,
            fmi2GetReal(vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
            fmi3GetFloat64(vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
        )
    }

    pub fn get_real(&mut self, vrs: &[u32]) -> Result<Vec<f64>, CallError> {
        let mut out = vec![0.0; vrs.len()];
        self.get_real_into(vrs, &mut out)?;
        Ok(out)
    }

    /// Reals (FMI 3.0: Float64); FMI 3.0 arrays take all their elements' values in order.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Status, CallError> {
        if !self.is_fmi3() {
            assert_eq!(vrs.len(), values.len());
        }
        call!(
            self,
            fmi2SetReal(vrs.as_ptr(), vrs.len(), values.as_ptr()),
            fmi3SetFloat64(vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len())
        )
    }

    pub fn get_integer(&mut self, vrs: &[u32]) -> Result<Vec<i32>, CallError> {
        let mut out = vec![0; vrs.len()];
        call!(
            self,
            fmi2GetInteger(vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
            fmi3GetInt32(vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
        )
        .map(|_| out)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, CallError> {
        call!(
            self,
            fmi2SetInteger(vrs.as_ptr(), vrs.len(), values.as_ptr()),
            fmi3SetInt32(vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len())
        )
    }

    pub fn get_boolean(&mut self, vrs: &[u32]) -> Result<Vec<bool>, CallError> {
        match &self.api {
            SlaveApi::V2 { api, .. } => {
                let mut out = vec![0; vrs.len()];
                let r = unsafe {
                    (api.fmi2GetBoolean)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
                };
                self.check("fmi2GetBoolean", r)
                    .map(|_| out.iter().map(|&b| b != 0).collect())
            }
            SlaveApi::V3 { api, .. } => {
                let mut out = vec![0u8; vrs.len()];
                let r = unsafe {
                    (api.fmi3GetBoolean)(
                        self.c,
                        vrs.as_ptr(),
                        vrs.len(),
                        out.as_mut_ptr(),
                        out.len(),
                    )
                };
                self.check("fmi3GetBoolean", r)
                    .map(|_| out.iter().map(|&b| b != 0).collect())
            }
        }
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<Status, CallError> {
        let v2: Vec<fmi2Boolean> = values.iter().map(|&b| b as fmi2Boolean).collect();
        let v3: Vec<u8> = values.iter().map(|&b| b as u8).collect();
        call!(
            self,
            fmi2SetBoolean(vrs.as_ptr(), vrs.len(), v2.as_ptr()),
            fmi3SetBoolean(vrs.as_ptr(), vrs.len(), v3.as_ptr(), v3.len())
        )
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<Status, CallError> {
        assert_eq!(vrs.len(), values.len());
        let owned: Vec<CString> = values
            .iter()
            .map(|v| CString::new(v.replace('\0', "")).expect("no NUL left"))
            .collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        call!(
            self,
            fmi2SetString(vrs.as_ptr(), vrs.len(), ptrs.as_ptr()),
            fmi3SetString(vrs.as_ptr(), vrs.len(), ptrs.as_ptr(), ptrs.len())
        )
    }

    /// `fmi2GetBooleanStatus(kind)`, e.g. [`FMI2_TERMINATED`] after a step returned fmi2Discard.
    /// FMI 3.0: `fmi2Terminated` is the last `fmi3DoStep`'s `terminateSimulation`.
    pub fn get_boolean_status(&mut self, kind: fmi2StatusKind) -> Result<bool, CallError> {
        match &self.api {
            SlaveApi::V2 { api, .. } => {
                let mut v: fmi2Boolean = FMI2_FALSE;
                let r = unsafe { (api.fmi2GetBooleanStatus)(self.c, kind, &mut v) };
                self.check("fmi2GetBooleanStatus", r)
                    .map(|_| v != FMI2_FALSE)
            }
            SlaveApi::V3 { last_step, .. } if kind == FMI2_TERMINATED => Ok(last_step.0),
            SlaveApi::V3 { .. } => Err(CallError {
                function: "fmi2GetBooleanStatus",
                status: None,
                messages: vec![format!(
                    "status kind {kind} has no FMI 3.0 counterpart (only fmi2Terminated, from fmi3DoStep)"
                )],
            }),
        }
    }

    /// `fmi2GetRealStatus(kind)`, e.g. [`FMI2_LAST_SUCCESSFUL_TIME`]. FMI 3.0: the last
    /// `fmi3DoStep`'s `lastSuccessfulTime`.
    pub fn get_real_status(&mut self, kind: fmi2StatusKind) -> Result<f64, CallError> {
        match &self.api {
            SlaveApi::V2 { api, .. } => {
                let mut v: fmi2Real = 0.0;
                let r = unsafe { (api.fmi2GetRealStatus)(self.c, kind, &mut v) };
                self.check("fmi2GetRealStatus", r).map(|_| v)
            }
            SlaveApi::V3 { last_step, .. } if kind == FMI2_LAST_SUCCESSFUL_TIME => Ok(last_step.1),
            SlaveApi::V3 { .. } => Err(CallError {
                function: "fmi2GetRealStatus",
                status: None,
                messages: vec![format!(
                    "status kind {kind} has no FMI 3.0 counterpart (only fmi2LastSuccessfulTime, from fmi3DoStep)"
                )],
            }),
        }
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Status, CallError> {
        match &mut self.api {
            SlaveApi::V2 { api, .. } => {
                let r = unsafe { (api.fmi2DoStep)(self.c, t, h, FMI2_TRUE) };
                self.check("fmi2DoStep", r)
            }
            SlaveApi::V3 { api, last_step, .. } => {
                let (mut event, mut terminate, mut early) = (0u8, 0u8, 0u8);
                let mut last = t;
                let r = unsafe {
                    (api.fmi3DoStep)(
                        self.c,
                        t,
                        h,
                        1,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    )
                };
                *last_step = (terminate != 0, last);
                self.check("fmi3DoStep", r)
            }
        }
    }

    /// Whether the last step, although it completed, asked to end the simulation after it
    /// (FMI 3.0 `terminateSimulation` with fmi3OK or fmi3Warning; FMI 2.0 has no such signal).
    pub fn terminate_requested(&self) -> bool {
        matches!(
            self.api,
            SlaveApi::V3 {
                last_step: (true, _),
                ..
            }
        )
    }

    pub fn get_fmu_state(&mut self) -> Result<FmuState, CallError> {
        let mut s: *mut c_void = std::ptr::null_mut();
        call!(self, fmi2GetFMUstate(&mut s), fmi3GetFMUState(&mut s)).map(|_| FmuState(s))
    }

    pub fn set_fmu_state(&mut self, s: &FmuState) -> Result<Status, CallError> {
        call!(self, fmi2SetFMUstate(s.0), fmi3SetFMUState(s.0))
    }

    pub fn free_fmu_state(&mut self, s: FmuState) -> Result<Status, CallError> {
        let mut p = s.0;
        call!(self, fmi2FreeFMUstate(&mut p), fmi3FreeFMUState(&mut p))
    }

    pub fn serialize_fmu_state(&mut self, s: &FmuState) -> Result<Vec<u8>, CallError> {
        let mut n = 0usize;
        call!(
            self,
            fmi2SerializedFMUstateSize(s.0, &mut n),
            fmi3SerializedFMUStateSize(s.0, &mut n)
        )?;
        let mut buf = vec![0u8; n];
        call!(
            self,
            fmi2SerializeFMUstate(s.0, buf.as_mut_ptr() as *mut fmi2Byte, n),
            fmi3SerializeFMUState(s.0, buf.as_mut_ptr(), n)
        )
        .map(|_| buf)
    }

    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<FmuState, CallError> {
        let mut s: *mut c_void = std::ptr::null_mut();
        call!(
            self,
            fmi2DeSerializeFMUstate(bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s),
            fmi3DeserializeFMUState(bytes.as_ptr(), bytes.len(), &mut s)
        )
        .map(|_| FmuState(s))
    }
}
