//! Importing and co-simulating FMI 2.0 co-simulation FMUs natively: the model description and
//! the importer, scenario files, the plan of a run (connections, order, parameters), the
//! fixed-step master that executes it, traces and step-response metrics.

pub mod description;
pub mod importer;
pub mod master;
pub mod metrics;
pub mod plan;
pub mod scenario;
pub mod ssp;
pub mod trace;

pub use description::ModelDescription;
pub use importer::{CallError, Fmu, ImportError, LogRecord, Slave};
pub use master::{RunOptions, RunResult};
pub use scenario::Scenario;
pub use trace::Trace;
