//! Importing and co-simulating FMI 2.0 co-simulation FMUs natively: the importer, scenario
//! files, the fixed-step master and step-response metrics of its traces.

pub mod description;
pub mod importer;
pub mod master;
pub mod metrics;
pub mod scenario;

pub use description::ModelDescription;
pub use importer::{CallError, Fmu, ImportError, LogRecord, Slave};
pub use master::{RunResult, Trace};
pub use scenario::Scenario;
