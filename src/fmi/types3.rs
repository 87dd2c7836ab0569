//! C types of the FMI 3.0 interface (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`).
//!
//! The names match the standard's C names so that cbindgen writes prototypes in the standard's
//! own types (`cbindgen.toml` excludes these aliases; they come from the headers).
//! `fmi3Boolean` is C's `bool`: it is received as a byte, so a value other than 0 or 1 coming
//! from an importer is refused with a message instead of being undefined behaviour in Rust.
#![allow(non_camel_case_types, non_snake_case)]

use std::os::raw::{c_char, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
pub type fmi3Clock = u8;

/// `fmi3Status`, `fmi3DependencyKind` and `fmi3IntervalQualifier` are C enums, carried as ints
/// (an out-of-range value from an importer is then never undefined behaviour).
pub type fmi3Status = i32;
pub type fmi3DependencyKind = i32;
pub type fmi3IntervalQualifier = i32;

pub const FMI3_TRUE: fmi3Boolean = 1;
pub const FMI3_FALSE: fmi3Boolean = 0;

/// `fmi3LogMessageCallback`: plain text, not a format (FMI 3.0 section 2.3.1).
pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>;
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;

/// `fmi3Version` as returned by `fmi3GetVersion`.
pub const VERSION3: &[u8] = b"3.0\0";
