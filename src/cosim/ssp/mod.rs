//! SSP 1.0 (System Structure and Parameterization, Modelica Association): a closed loop of FMUs
//! as one standard package (`.ssp`, a zip with `SystemStructure.ssd`, the FMUs under
//! `resources/` and parameter values). [`write()`] makes one from our FMUs and a scenario;
//! [`read()`] turns any SSD within what this master can run into the same system description a
//! scenario file gives (components, explicit connections, parameters by component, default
//! experiment). What an SSD says that we cannot honour is an error naming the element;
//! graphical information and foreign annotations are ignored, as SSP allows.
//!
//! The communication step, which SSP 1.0 itself does not carry, is the annotation libcosim
//! (DNV's Open Simulation Platform engine) reads on `ssd:DefaultExperiment`:
//!
//! ```xml
//! <ssd:Annotations>
//!   <ssc:Annotation type="com.opensimulationplatform">
//!     <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.001"/></osp:Algorithm>
//!   </ssc:Annotation>
//! </ssd:Annotations>
//! ```

pub mod read;
pub mod write;
pub mod xml;

pub use read::{read, SspSystem};
pub use write::{write, SspComponent, SspPackage};

pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
pub const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// The annotation type that carries the communication step.
pub const OSP_ANNOTATION: &str = "com.opensimulationplatform";

/// The SSD's file name inside a package.
pub const SSD_FILE: &str = "SystemStructure.ssd";
