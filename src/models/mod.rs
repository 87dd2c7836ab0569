//! The FMU models: each one only says its variables, its equations and its step (in the manner
//! of the Modelica Association's Reference-FMUs), bridging the numerical core to the FMI layer.

pub mod controller;
pub mod feedthrough;
pub mod plant;
pub mod reference;
pub mod terminating;
pub mod vanderpol;
pub(crate) mod vr;

use crate::fmi::model::DefaultExperiment;
use crate::fmi::ModelFactory;
use sha2::{Digest, Sha256};
use std::path::Path;

/// The default experiment of the plants and the controllers: the paper's scenario, 25 s
/// (section III), at the 1 ms communication step the FMUs are verified at.
pub(crate) const PAPER_EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start_time: 0.0,
    stop_time: 25.0,
    tolerance: None,
    step_size: 1e-3,
};

/// The text of a model's resource file, for a factory: `None` when the resource folder or the
/// file is absent (the FMU is not this factory's), else the text or why it cannot be read.
pub(crate) fn resource_text(
    resources: Option<&Path>,
    file: &str,
    what: &str,
) -> Option<(std::path::PathBuf, Result<String, String>)> {
    let path = resources?.join(file);
    let bytes = match std::fs::read(&path) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return None,
        Err(e) => {
            let msg = format!("cannot read the {what} {}: {e}", path.display());
            return Some((path, Err(msg)));
        }
    };
    let text = String::from_utf8(bytes).map_err(|_| format!("{}: not UTF-8 text", path.display()));
    Some((path, text))
}

/// Packages an FMU whose model is defined by one resource file (its exact bytes, which enter
/// the GUID): the controller's artifact, the reference's scenario.
#[cfg(feature = "host")]
pub(crate) fn package_with_resource(
    info: &crate::fmi::ModelInfo,
    runtime: &Path,
    out_dir: &Path,
    file: &str,
    text: &str,
    fmi_version: crate::fmi::FmiVersion,
) -> Result<std::path::PathBuf, String> {
    crate::fmu::write_fmu(
        &crate::fmu::FmuContents {
            info,
            binary: runtime,
            resources: vec![(file.to_string(), text.as_bytes().to_vec())],
            fmi_version,
        },
        out_dir,
    )
}

/// Refuses a resource whose model has another GUID than the model description's.
pub(crate) fn check_guid(own: &str, guid: &str, what: &str, path: &Path) -> Result<(), String> {
    if own == guid {
        return Ok(());
    }
    Err(format!(
        "the {what} {} does not belong to this FMU: it gives GUID {own}, the model description {guid} (were the resources changed after export?)",
        path.display()
    ))
}

/// Every model this binary can instantiate.
pub fn factories() -> &'static [&'static dyn ModelFactory] {
    &[
        &plant::PlantFactory,
        &plant::FormationFactory(2),
        &plant::FormationFactory(3),
        &controller::ControllerFactory,
        &reference::ReferenceFactory,
        &feedthrough::FeedthroughFactory,
        &terminating::TerminatingFactory,
        &vanderpol::VanDerPolFactory,
    ]
}

/// Lower-case hex SHA-256 of `bytes` (the content hash an artifact's or scenario's GUID and
/// identity come from).
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}
