//! SSP (System Structure and Parameterization, Modelica Association) 1.0 and 2.0: a closed
//! loop of FMUs as one standard package (`.ssp`, a zip with `SystemStructure.ssd`, the FMUs
//! under `resources/` and parameter values). [`write()`] makes one from our FMUs and a
//! scenario: SSP 1.0 with FMI 2.0 FMUs (what libcosim and fmpy read) or SSP 2.0 with FMI 3.0
//! ones; [`read()`] turns any SSD of either version within what this master can run into the
//! same system description a scenario file gives (components, explicit connections, parameters
//! by component, default experiment). What an SSD says that we cannot honour is an error
//! naming the element; graphical information, meta data and foreign annotations are ignored,
//! as SSP allows. SSP 2.0 keeps SSP 1.0's namespaces (`http://ssp-standard.org/SSP1/...`): the
//! `version` attribute tells them apart.
//!
//! All SSP writing lives here: [`write()`] packs any FMUs and connections it is given (it knows
//! model descriptions, nothing of our models), and [`export`] assembles our closed loop (the
//! controller, plant and reference FMUs of [`crate::models`], connected by the plan of
//! [`crate::cosim::plan`]) and hands it to [`write()`]. The numerics below know nothing of either.
//!
//! SSP has no communication step (`ssd:DefaultExperiment` holds start and stop only). We write
//! it in the annotation libcosim (DNV's Open Simulation Platform engine) reads on
//! `ssd:DefaultExperiment`:
//!
//! ```xml
//! <ssd:Annotations>
//!   <ssc:Annotation type="com.opensimulationplatform">
//!     <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.001"/></osp:Algorithm>
//!   </ssc:Annotation>
//! </ssd:Annotations>
//! ```
//!
//! and read it from there, from OMSimulator's `oms:FixedStepMaster stepSize` on the system, or
//! from the FMUs' own `DefaultExperiment stepSize` when they all give the same one.

pub mod export;
pub mod read;
pub mod write;
pub mod xml;

pub use export::{export_loop, export_loop_as};
pub use read::{read, SspSystem};
pub use write::{write, SspComponent, SspPackage, SspVersion};

pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
pub const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
/// OpenModelica's OMSimulator annotations (its schema's location serves as the namespace).
pub const NS_OMS: &str =
    "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";

/// The annotation type that carries the communication step.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";
/// The annotation type of OMSimulator's settings (its master and step among them).
pub const OMS_ANNOTATION: &str = "org.openmodelica";

/// The SSD's file name inside a package.
pub const SSD_FILE: &str = "SystemStructure.ssd";
