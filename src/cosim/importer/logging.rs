//! The importer's logger: the C shim that formats an FMU's messages, and what it records.

#![allow(non_snake_case)]

use super::*;

extern "C" {
    pub(super) fn clpv_importer_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

pub(super) unsafe extern "C" fn calloc_cb(n: usize, size: usize) -> *mut c_void {
    libc_calloc(n, size)
}
pub(super) unsafe extern "C" fn free_cb(p: *mut c_void) {
    libc_free(p)
}
extern "C" {
    #[link_name = "calloc"]
    pub(super) fn libc_calloc(n: usize, size: usize) -> *mut c_void;
    #[link_name = "free"]
    pub(super) fn libc_free(p: *mut c_void);
}

#[repr(C)]
pub(super) struct LogEnv {
    pub(super) sink:
        unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    pub(super) user: *mut c_void,
}

/// One message an FMU sent to the importer's logger.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    pub instance: String,
    pub status: i32,
    pub category: String,
    pub message: String,
}

pub(super) unsafe extern "C" fn log_sink(
    user: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let rec = LogRecord {
        instance: text(instance),
        status,
        category: text(category),
        message: text(message),
    };
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        record(&*(user as *const Mutex<Vec<LogRecord>>), rec)
    }));
}

/// A C string an FMU passed, as text (NULL: empty).
///
/// # Safety
/// `p` is NULL or a NUL-terminated string.
pub(super) unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

/// Records one message of an FMU, either version's.
pub(super) fn record(log: &Mutex<Vec<LogRecord>>, rec: LogRecord) {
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
}

// ---------------------------------------------------------------------------------------------
// A co-simulation slave
