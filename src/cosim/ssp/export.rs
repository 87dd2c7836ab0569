//! The closed loop as one standard artifact: a controller artifact, the plant and a scenario
//! become an SSP package (written by [`super::write()`]) holding the controller FMU, the plant FMU and
//! the scenario's reference FMU ([`crate::models::reference`]), connected as our master
//! connects them (outputs to inputs of the same name: the reference's `c_ref.*`, the plant's
//! `c.*` and `v.*` to the controller, its `v_cmd.*` to the plant; the scenario's explicit
//! connections too), with the scenario's parameters bound to the components that have them and
//! its start, stop and step as the default experiment. Components are named by model
//! identifier, as our master names them, so the scenario's qualified names keep their meaning.
//!
//! SSP 1.0 (the default) holds the FMI 2.0 FMUs: it is the version libcosim and fmpy read, and
//! SSP 1.0 knows no FMI 3.0. SSP 2.0 holds the FMI 3.0 FMUs (`X-fmi3.fmu`), for FMI 3.0 tools;
//! the two run to the same trace, because the FMI 3.0 FMUs equal the FMI 2.0 ones bit for bit.

use super::{write, SspComponent, SspPackage, SspVersion};
use crate::cosim::plan::{plan, Member, Plan, Setting};
use crate::cosim::scenario::Scenario;
use crate::cosim::ModelDescription;
use crate::fmi::FmiVersion;
use crate::fmu;
use crate::models;
use std::path::{Path, PathBuf};

/// Writes `out` (an SSP 1.0 `.ssp` with the FMI 2.0 FMUs) for the controller artifact
/// `artifact_text` and the scenario (its exact text, which the reference FMU carries), with the
/// FMU runtime `runtime`.
pub fn export_loop(
    artifact_text: &str,
    scenario_text: &str,
    runtime: &Path,
    out: &Path,
) -> Result<SspPackage, String> {
    export_loop_as(artifact_text, scenario_text, runtime, out, SspVersion::V1)
}

/// [`export_loop`] in either SSP version: SSP 2.0 packs the FMI 3.0 FMUs.
pub fn export_loop_as(
    artifact_text: &str,
    scenario_text: &str,
    runtime: &Path,
    out: &Path,
    version: SspVersion,
) -> Result<SspPackage, String> {
    let scenario = Scenario::parse(scenario_text)?;
    let fmi_version = match version {
        SspVersion::V1 => FmiVersion::Fmi2,
        SspVersion::V2 => FmiVersion::Fmi3,
    };
    let dir = tempfile::Builder::new()
        .prefix("cluster-lpv-ssp-fmus-")
        .tempdir()
        .map_err(|e| format!("temporary folder: {e}"))?;
    let fmus = loop_fmus(
        artifact_text,
        scenario_text,
        runtime,
        dir.path(),
        fmi_version,
    )?;
    let descriptions: Vec<ModelDescription> = fmus
        .iter()
        .map(|f| ModelDescription::read_from_fmu(f))
        .collect::<Result<_, _>>()?;
    let names: Vec<String> = descriptions
        .iter()
        .map(|d| d.model_identifier().unwrap_or_default().to_string())
        .collect();
    let members: Vec<Member> = names
        .iter()
        .zip(&descriptions)
        .map(|(n, d)| Member {
            name: n,
            description: d,
        })
        .collect();
    // the reference FMU now drives what the master's signals drove
    let mut system = scenario.clone();
    system.signals.clear();
    let p = plan(&members, &system)?;
    let connections = loop_connections(&p, &names);
    let mut components: Vec<SspComponent> = fmus
        .iter()
        .zip(descriptions)
        .zip(&names)
        .map(|((f, d), n)| SspComponent {
            name: n.clone(),
            fmu: f.clone(),
            description: d,
            parameters: Vec::new(),
        })
        .collect();
    for prm in &p.params {
        components[prm.participant]
            .parameters
            .push((prm.variable.clone(), prm.value.clone()));
    }
    bind_signal_fields(&mut components[0])?;
    let package = SspPackage {
        version,
        system_name: scenario.name.clone(),
        description: scenario.description.clone(),
        components,
        connections,
        start_time: scenario.start_time,
        stop_time: scenario.stop_time,
        step: scenario.step,
    };
    write(&package, out)?;
    Ok(package)
}

/// The plan's links as the SSD's connections, one per connected variable, components by name.
fn loop_connections(p: &Plan, names: &[String]) -> Vec<((String, String), (String, String))> {
    let mut connections = Vec::new();
    for l in &p.links {
        for (x, y) in &l.variables {
            connections.push((
                (names[l.from].clone(), x.clone()),
                (names[l.to].clone(), y.clone()),
            ));
        }
    }
    connections
}

/// The loop's FMUs in `dir`, in component order: the scenario's reference, the controller, the
/// plant.
fn loop_fmus(
    artifact_text: &str,
    scenario_text: &str,
    runtime: &Path,
    dir: &Path,
    fmi_version: FmiVersion,
) -> Result<Vec<PathBuf>, String> {
    let (ctrl, _) = models::controller::export_as(artifact_text, runtime, dir, fmi_version)?;
    let plant = fmu::write_fmu(
        &fmu::FmuContents {
            info: models::plant::info(),
            binary: runtime,
            resources: vec![],
            fmi_version,
        },
        dir,
    )?;
    let (reference, _) = models::reference::export_as(scenario_text, runtime, dir, fmi_version)?;
    Ok(vec![reference, ctrl, plant])
}

/// The signals' fields, bound too, so that a user edits the references in the package's .ssv
/// like any other parameter: every parameter of the reference component at its start value.
fn bind_signal_fields(reference: &mut SspComponent) -> Result<(), String> {
    for v in &reference.description.model_variables.vars {
        if v.causality == "parameter" {
            let start = v
                .type_xml()
                .and_then(|t| t.start.as_deref())
                .and_then(|x| x.parse::<f64>().ok())
                .ok_or_else(|| format!("{}.{} has no Real start value", reference.name, v.name))?;
            reference
                .parameters
                .push((v.name.clone(), Setting::Real(start)));
        }
    }
    Ok(())
}
