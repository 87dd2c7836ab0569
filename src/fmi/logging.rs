//! Messages to the importer through its `fmi2CallbackLogger` (FMI 2.0) or its
//! `fmi3LogMessageCallback` (FMI 3.0).
//!
//! FMI 2.0's logger is a printf: the message is always passed as the argument of a `"%s"`
//! format, never as the format itself, so a `%` in a variable name or path can never be read as
//! a conversion by the importer's printf. FMI 3.0's callback takes the text as it is.

use super::model::LOG_CATEGORIES;
use super::types::*;
use super::types3::{fmi3InstanceEnvironment, fmi3LogMessageCallback};
use std::ffi::CString;

/// The importer's callback, of the version that instantiated us.
#[derive(Clone, Copy)]
pub enum Callback {
    Fmi2(fmi2CallbackLogger, fmi2ComponentEnvironment),
    Fmi3(fmi3LogMessageCallback, fmi3InstanceEnvironment),
}

/// The instance's logger: the importer's callback plus the enabled categories.
pub struct Logger {
    callback: Callback,
    instance_name: CString,
    logging_on: bool,
    enabled: Vec<bool>,
}

// The environment pointer is the importer's; it is only handed back to its own callback.
unsafe impl Send for Logger {}

fn category_index(name: &str) -> Option<usize> {
    LOG_CATEGORIES.iter().position(|c| c.name == name)
}

/// Turns arbitrary text into a C string (interior NULs become spaces).
pub fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

impl Logger {
    /// A logger for an FMI 2.0 instance.
    pub fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Self::with_callback(Callback::Fmi2(callback, env), instance_name, logging_on)
    }

    /// A logger for an FMI 3.0 instance.
    pub fn new3(
        callback: fmi3LogMessageCallback,
        env: fmi3InstanceEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Self::with_callback(Callback::Fmi3(callback, env), instance_name, logging_on)
    }

    fn with_callback(callback: Callback, instance_name: &str, logging_on: bool) -> Self {
        Logger {
            callback,
            instance_name: c_string(instance_name),
            logging_on,
            enabled: vec![true; LOG_CATEGORIES.len()],
        }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("")
    }

    /// `fmi2SetDebugLogging`: with no categories, `logging_on` applies to all of them
    /// (FMI 2.0 section 2.1.5). Unknown category names are an error naming the category.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[String],
    ) -> Result<(), String> {
        let mut idx = Vec::with_capacity(categories.len());
        for c in categories {
            match category_index(c) {
                Some(i) => idx.push(i),
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|c| c.name).collect();
                    return Err(format!(
                        "unknown log category '{c}'; this FMU declares {}",
                        known.join(", ")
                    ));
                }
            }
        }
        if idx.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = logging_on);
        } else {
            for i in idx {
                self.enabled[i] = logging_on;
            }
        }
        self.logging_on = self.enabled.iter().any(|&e| e);
        Ok(())
    }

    fn enabled(&self, category: &str) -> bool {
        let all = category_index("logAll")
            .map(|i| self.enabled[i])
            .unwrap_or(false);
        self.logging_on
            && (all
                || category_index(category)
                    .map(|i| self.enabled[i])
                    .unwrap_or(false))
    }

    /// Sends one message. Warnings, errors and fatal errors are always reported (FMI 2.0
    /// section 2.1.3: a call returning them has called the logger), so a refused call never
    /// goes unexplained; call traces only when logging is on for their category.
    pub fn log(&self, status: Status, category: &str, message: &str) {
        let always = matches!(status, Status::Warning | Status::Error | Status::Fatal);
        if !(always || self.enabled(category)) {
            return;
        }
        let cat = c_string(category);
        let msg = c_string(message);
        // SAFETY: the importer gave us this callback for exactly this call signature.
        match self.callback {
            Callback::Fmi2(Some(cb), env) => unsafe {
                cb(
                    env,
                    self.instance_name.as_ptr(),
                    status as fmi2Status,
                    cat.as_ptr(),
                    c"%s".as_ptr(),
                    msg.as_ptr(),
                );
            },
            Callback::Fmi3(Some(cb), env) => unsafe {
                // FMI 3.0 has no instance name argument: the message names the instance.
                let text = c_string(&format!("{}: {message}", self.instance_name()));
                cb(env, status as i32, cat.as_ptr(), text.as_ptr());
            },
            _ => {}
        }
    }

    pub fn warning(&self, message: &str) {
        self.log(Status::Warning, "logStatusWarning", message);
    }

    pub fn error(&self, message: &str) {
        self.log(Status::Error, "logStatusError", message);
    }

    pub fn fatal(&self, message: &str) {
        self.log(Status::Fatal, "logStatusFatal", message);
    }

    /// A call trace; the message is only built when `logCalls` is on (doStep is a hot path).
    pub fn call(&self, message: impl FnOnce() -> String) {
        if self.enabled("logCalls") {
            self.log(Status::Ok, "logCalls", &message());
        }
    }
}
