//! Importing and co-simulating FMI 2.0 co-simulation FMUs natively.

pub mod importer;

pub use importer::{CallError, Fmu, ImportError, LogRecord, ModelDescription, Slave};
