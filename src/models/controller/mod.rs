//! `ClusterLpv_<name>`: a synthesised controller (LPV or the PI baseline) as a co-simulation
//! model. Its artifact (`resources/controller.json`, see [`crate::lpv::artifact`]) decides the
//! model identifier, the GUID and the equations; the variables are the same for every LPV
//! design.
//!
//! Inputs: the cluster reference `c_ref` and the measured cluster variables `c`. Outputs: the
//! robot-space command `v_cmd` (to the plant), the cluster-space command `v_cmd_cluster = J v_cmd`
//! (the paper's "control action in cluster space"), the wrapped error `e = c_ref - c`, the
//! scheduling values in use and `out_of_design`.
//!
//! A rotating-frame artifact ([`crate::lpv::rotating`]) also reads the plant's robot
//! velocities `v` (the heading rate `omega` is measured through the Jacobian), schedules on
//! `(d, omega)`, turns the error into the rotating frame and the command back out, and outputs
//! `rho_omega` instead of `rho_theta_c`: it holds at every heading.
//!
//! What tells the kinds apart (the PI, the paper-window LPV controller, the any-heading one)
//! is said once per kind, by a companion of its run-time law ([`ControlLaw`]): its states,
//! the inputs it reads, what its outputs depend on, the words of its variables and its page.
//! The variable table, the value references and the page are built from that and name no
//! kind; `docs/conventions.md` lists the files a new kind touches.
//!
//! The three-rover PI (`"kind": "pi3"`, nine cluster channels) has its own variable table and
//! model (`three.rs`, [`Pi3Model`]): the table above and [`ControllerModel`]'s law, limits and
//! anti-windup are six-channel. [`ControllerSpec::instantiate`] picks the model.

use crate::fmi::model::{Values, VariableTable};
use crate::fmi::{Logger, Model, ModelFactory, ModelInfo, Status};
use crate::lpv::artifact::{Artifact, ControllerData, SchedulingBox};
use crate::lpv::law::{self, ControlLaw, Inputs, LawCounts, Measurement};
pub use crate::lpv::law::{schedule, schedule_rate, Schedule, DEFAULT_BOX_TOLERANCE, PI_D_MIN};
use crate::lpv::limited::LimitedLaw;
use crate::models::sha256_hex;
use std::path::Path;
use std::sync::Arc;

mod kind;
mod kinds;
mod model;
mod page;
mod three;
mod variables;
pub use model::{ControllerModel, Counts};
use page::documentation;
pub use three::Pi3Model;
use variables::Vrs;

/// The artifact's file name under `resources/`.
pub const ARTIFACT_RESOURCE: &str = "controller.json";

const ROBOT: [(&str, &str); 6] = [
    ("x1", "m/s"),
    ("y1", "m/s"),
    ("theta1", "rad/s"),
    ("x2", "m/s"),
    ("y2", "m/s"),
    ("theta2", "rad/s"),
];
const CLUSTER: [(&str, &str, &str); 6] = [
    ("xc", "m", "m/s"),
    ("yc", "m", "m/s"),
    ("theta_c", "rad", "rad/s"),
    ("d", "m", "m/s"),
    ("phi1", "rad", "rad/s"),
    ("phi2", "rad", "rad/s"),
];

/// The model identifier of a controller named `name`.
pub fn model_identifier(name: &str) -> String {
    format!("ClusterLpv_{name}")
}

/// Everything static about one exported controller: its artifact and its description.
#[derive(Debug)]
pub struct ControllerSpec {
    pub artifact: Artifact,
    pub info: ModelInfo,
    /// The box the artifact's guarantee covers (the PI: `d >= PI_D_MIN`, any heading).
    pub scheduling_box: SchedulingBox,
    /// A rotating-frame design: scheduled on `(d, omega)`, any heading; it reads the plant's
    /// robot velocities `v.*`.
    pub rotating: bool,
    layout: Layout,
}

/// The value references of the spec's variable table: the two-rover table of every
/// six-channel kind, or the three-rover PI's.
#[derive(Debug)]
enum Layout {
    Two(Arc<Vrs>),
    Three(Arc<three::Vrs3>),
}

impl ControllerSpec {
    /// From the artifact's exact text (its hash enters the GUID). The variables, their words,
    /// the state size and the page come from the artifact's kind of controller.
    pub fn from_artifact_text(text: &str) -> Result<Self, String> {
        let artifact = Artifact::from_json(text)?;
        let kind = kind::kind_of(&artifact);
        let (table, layout) = if matches!(artifact.controller, ControllerData::Pi3(_)) {
            let (t, v) = three::table(kind.as_ref())?;
            (t, Layout::Three(Arc::new(v)))
        } else {
            let (t, v) = variables::table(kind.as_ref())?;
            (t, Layout::Two(Arc::new(v)))
        };
        let id = model_identifier(&artifact.name);
        let info = ModelInfo {
            model_identifier: id.clone(),
            model_name: id,
            description: kind.description(),
            variables: table,
            default_experiment: super::PAPER_EXPERIMENT,
            documentation_html: documentation(&artifact, kind.as_ref()),
            guid_salt: sha256_hex(text.as_bytes()),
            variable_step: true,
        };
        let (scheduling_box, rotating) = (kind.scheduling_box(), kind.reads_robot_velocities());
        drop(kind);
        Ok(ControllerSpec {
            artifact,
            info,
            scheduling_box,
            rotating,
            layout,
        })
    }

    /// The number of robots the controller commands (2, or 3 for the three-rover PI).
    pub fn robots(&self) -> usize {
        match self.layout {
            Layout::Two(_) => 2,
            Layout::Three(_) => 3,
        }
    }

    /// The FMU model of this spec: [`ControllerModel`] (two rovers) or [`Pi3Model`].
    pub fn instantiate(self: &Arc<Self>) -> Result<Box<dyn Model>, String> {
        Ok(match &self.layout {
            Layout::Two(_) => Box::new(ControllerModel::new(self.clone())?),
            Layout::Three(v) => Box::new(Pi3Model::new(self.clone(), v.clone())?),
        })
    }

    /// The controller FMU's variable table (parameters, `x0`, inputs, outputs, in table
    /// order, with their value references), the one source of its get/set and of both model
    /// descriptions.
    pub fn variable_table(&self) -> &VariableTable {
        &self.info.variables
    }
}

/// Instantiates a controller FMU from its `resources/controller.json`.
pub struct ControllerFactory;

impl ModelFactory for ControllerFactory {
    fn name(&self) -> &str {
        "ClusterLpv_<name> (controller, from resources/controller.json)"
    }

    fn try_instantiate(
        &self,
        guid: &str,
        resources: Option<&Path>,
        _log: &Logger,
    ) -> Option<Result<Box<dyn Model>, String>> {
        let (path, text) =
            super::resource_text(resources, ARTIFACT_RESOURCE, "controller artifact")?;
        Some((|| {
            let spec = ControllerSpec::from_artifact_text(&text?)
                .map_err(|e| format!("{}: {e}", path.display()))?;
            super::check_guid(&spec.info.guid(), guid, "controller artifact", &path)?;
            Arc::new(spec).instantiate()
        })())
    }

    fn hint(&self, resources: Option<&Path>) -> Option<String> {
        Some(match resources {
            None => {
                "no resource location was given, so no controller artifact could be read".into()
            }
            Some(p) => format!(
                "no controller artifact at {}",
                p.join(ARTIFACT_RESOURCE).display()
            ),
        })
    }
}

#[cfg(feature = "host")]
/// Packages the controller FMU of an artifact (its exact text goes into `resources/`) into
/// `out_dir/ClusterLpv_<name>.fmu`, with the FMU runtime `runtime`.
pub fn export(
    artifact_text: &str,
    runtime: &Path,
    out_dir: &Path,
) -> Result<(std::path::PathBuf, ControllerSpec), String> {
    export_as(
        artifact_text,
        runtime,
        out_dir,
        crate::fmi::FmiVersion::Fmi2,
    )
}

#[cfg(feature = "host")]
/// [`export`] in either FMI version (FMI 3.0: `<id>-fmi3.fmu`).
pub fn export_as(
    artifact_text: &str,
    runtime: &Path,
    out_dir: &Path,
    fmi_version: crate::fmi::FmiVersion,
) -> Result<(std::path::PathBuf, ControllerSpec), String> {
    let spec = ControllerSpec::from_artifact_text(artifact_text)?;
    let path = super::package_with_resource(
        &spec.info,
        runtime,
        out_dir,
        ARTIFACT_RESOURCE,
        artifact_text,
        fmi_version,
    )?;
    Ok((path, spec))
}
