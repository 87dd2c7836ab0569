//! The FMU models: each one only says its variables, its equations and its step (in the manner
//! of the Modelica Association's Reference-FMUs), bridging the numerical core to the FMI layer.

pub mod controller;
pub mod feedthrough;
pub mod plant;
pub mod reference;
pub mod terminating;

use crate::fmi::ModelFactory;

/// Every model this binary can instantiate.
pub fn factories() -> &'static [&'static dyn ModelFactory] {
    &[
        &plant::PlantFactory,
        &controller::ControllerFactory,
        &reference::ReferenceFactory,
        &feedthrough::FeedthroughFactory,
        &terminating::TerminatingFactory,
    ]
}
