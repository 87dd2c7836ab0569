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

use crate::cluster::{self, CLUSTER_IS_ANGLE};
use crate::fmi::model::{DefaultExperiment, Values, Variable, VariableTable};
use crate::fmi::{Logger, Model, ModelFactory, ModelInfo, Status};
use crate::lpv::artifact::{Artifact, ControllerData, SchedulingBox};
use crate::lpv::augmented::Frame;
use crate::lpv::law::{self, ControlLaw, Inputs, LawCounts, Measurement, PI_BOX};
pub use crate::lpv::law::{schedule, schedule_rate, Schedule, DEFAULT_BOX_TOLERANCE, PI_D_MIN};
use crate::lpv::sampled::DEFAULT_RHO_TOLERANCE;
use crate::models::sha256_hex;
use std::path::Path;
use std::sync::Arc;

mod model;
mod page;
pub use model::{ControllerModel, Counts};
use page::{documentation, Wording};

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

#[derive(Debug)]
struct Vrs {
    strict: usize,
    box_tolerance: usize,
    tolerance: Option<usize>,
    x0: Vec<usize>,
    c_ref: [usize; 6],
    c: [usize; 6],
    v_cmd: [usize; 6],
    v_cmd_cluster: [usize; 6],
    e: [usize; 6],
    /// The robot velocities (rotating frame only).
    v: Option<[usize; 6]>,
    rho_d: usize,
    /// World frame: the heading in use; rotating frame: the heading rate in use.
    rho_second: usize,
    out_of_design: usize,
}

/// Everything static about one exported controller: its artifact and its description.
#[derive(Debug)]
pub struct ControllerSpec {
    pub artifact: Artifact,
    pub info: ModelInfo,
    /// The box the artifact's guarantee covers (the PI: `d >= PI_D_MIN`, any heading).
    pub scheduling_box: SchedulingBox,
    /// A rotating-frame design: scheduled on `(d, omega)`, any heading.
    pub rotating: bool,
    vrs: Vrs,
}

impl ControllerSpec {
    /// From the artifact's exact text (its hash enters the GUID).
    pub fn from_artifact_text(text: &str) -> Result<Self, String> {
        let artifact = Artifact::from_json(text)?;
        let rotating = matches!(&artifact.controller, ControllerData::Lpv(l) if l.model.frame == Frame::Rotating);
        let (n_states, sbox, is_lpv) = match &artifact.controller {
            ControllerData::Lpv(l) => (
                l.pairs.iter().map(|p| p.n).sum::<usize>(),
                l.scheduling_box,
                true,
            ),
            ControllerData::Pi(_) => (6, PI_BOX, false),
        };
        let words = Wording::new(is_lpv, rotating);
        let mut vars = vec![Variable::boolean_parameter(
            "strict_scheduling",
            false,
            words.strict,
        )];
        let mut bt = Variable::real_parameter(
            "box_tolerance",
            DEFAULT_BOX_TOLERANCE,
            None,
            words.box_tolerance,
        );
        bt.min = Some(0.0);
        bt.max = Some(1.0);
        vars.push(bt);
        if is_lpv {
            let mut t = Variable::real_parameter(
                "rho_tolerance",
                DEFAULT_RHO_TOLERANCE,
                None,
                words.rho_tolerance,
            );
            t.min = Some(0.0);
            t.max = Some(0.1);
            vars.push(t);
        }
        let x0_first = vars.len();
        for i in 1..=n_states {
            let desc = if is_lpv {
                format!("initial controller state {i} (subsystem coordinates [centre 8; shape 16], see the documentation; 0 = at rest)")
            } else {
                format!(
                    "initial integrator state {i}: int e of cluster channel {} (0 = at rest)",
                    CLUSTER[i - 1].0
                )
            };
            let mut v = Variable::real_parameter(&format!("x0[{i}]"), 0.0, None, &desc);
            if i == 1 {
                v.array_description = Some(if is_lpv {
                    format!("initial controller state, {n_states} values (subsystem coordinates [centre 8; shape 16], see the documentation; 0 = at rest)")
                } else {
                    format!("initial integrator states int e of the {n_states} cluster channels (0 = at rest)")
                });
            }
            vars.push(v);
        }
        let x0_idx: Vec<usize> = (x0_first..x0_first + n_states).collect();
        let c_ref_first = vars.len();
        for (n, u, _) in CLUSTER {
            let start = if n == "d" { 1.0 } else { 0.0 };
            vars.push(Variable::real_input(
                &format!("c_ref.{n}"),
                start,
                Some(u),
                &format!("reference of cluster variable {n}"),
            ));
        }
        let c_first = vars.len();
        for (n, u, _) in CLUSTER {
            let start = if n == "d" { 1.0 } else { 0.0 };
            vars.push(Variable::real_input(
                &format!("c.{n}"),
                start,
                Some(u),
                &format!("measured cluster variable {n} (the plant's c.{n})"),
            ));
        }
        let v_first = vars.len();
        if rotating {
            for (n, u) in ROBOT {
                vars.push(Variable::real_input(&format!("v.{n}"), 0.0, Some(u), &format!("measured robot velocity {n} (the plant's v.{n}): gives the heading rate omega")));
            }
        }
        let v_idx: Vec<usize> = if rotating {
            (v_first..v_first + 6).collect()
        } else {
            vec![]
        };
        let c_ref_idx: Vec<usize> = (c_ref_first..c_ref_first + 6).collect();
        let c_idx: Vec<usize> = (c_first..c_first + 6).collect();
        // The command depends on the heading (world frame: scheduling; rotating frame: the
        // rotation out) and on d; omega enters A_K only, so the state, not the output.
        let rho_idx = vec![c_first + cluster::idx::THETA_C, c_first + cluster::idx::D];
        // what the scheduling values and out_of_design depend on
        let mut sched_idx = rho_idx.clone();
        sched_idx.extend_from_slice(&v_idx);
        sched_idx.sort();
        // The LPV command depends on the inputs only through the scheduling (C_K(rho), D_K = 0);
        // the PI's has direct feedthrough of the error.
        let v_cmd_deps: Vec<usize> = if is_lpv {
            rho_idx.clone()
        } else {
            c_ref_idx.iter().chain(c_idx.iter()).copied().collect()
        };
        let mut outs = Vec::new();
        for (n, u) in ROBOT {
            let mut v = Variable::real_output(
                &format!("v_cmd.{n}"),
                Some(u),
                &format!("robot-space velocity command {n} (to the plant's v_cmd.{n})"),
            );
            v.output_dependencies = v_cmd_deps.clone();
            outs.push(v);
        }
        for (n, _, u) in CLUSTER {
            let mut v = Variable::real_output(
                &format!("v_cmd_cluster.{n}"),
                Some(u),
                &format!("cluster-space control action J v_cmd, channel {n}"),
            );
            let mut deps = v_cmd_deps.clone();
            for r in &rho_idx {
                if !deps.contains(r) {
                    deps.push(*r);
                }
            }
            deps.sort();
            v.output_dependencies = deps;
            outs.push(v);
        }
        for (k, (n, u, _)) in CLUSTER.iter().enumerate() {
            let wrap = if CLUSTER_IS_ANGLE[k] {
                ", wrapped to (-pi, pi]"
            } else {
                ""
            };
            let mut v = Variable::real_output(
                &format!("e.{n}"),
                Some(u),
                &format!("tracking error c_ref.{n} - c.{n}{wrap}"),
            );
            v.output_dependencies = vec![c_ref_idx[k], c_idx[k]];
            outs.push(v);
        }
        let mut v = Variable::real_output("rho_d", Some("m"), words.rho_d);
        v.output_dependencies = vec![c_first + cluster::idx::D];
        outs.push(v);
        if rotating {
            let mut v = Variable::real_output("rho_omega", Some("rad/s"), "scheduling value omega in use: the measured heading rate (theta_c row of J times v) clamped to the design box");
            v.output_dependencies = sched_idx.clone();
            outs.push(v);
        } else {
            let mut v = Variable::real_output("rho_theta_c", Some("rad"), words.rho_theta_c);
            v.output_dependencies = vec![c_first + cluster::idx::THETA_C];
            outs.push(v);
        }
        let mut v = Variable::boolean_output("out_of_design", words.out_of_design);
        v.output_dependencies = sched_idx.clone();
        outs.push(v);
        for v in outs.iter_mut() {
            // At initialisation the outputs follow from the inputs they depend on, and the
            // commands also from the initial state.
            let mut deps = v.output_dependencies.clone();
            if v.name.starts_with("v_cmd") {
                deps.extend_from_slice(&x0_idx);
            }
            deps.sort();
            v.initial_dependencies = deps;
        }
        vars.extend(outs);
        let table =
            VariableTable::new(vars).map_err(|e| format!("controller variable table: {e}"))?;
        let vr = |n: &str| table.vr_of(n).unwrap_or_else(|| panic!("no variable {n}")) as usize;
        let six = |prefix: &str, names: &[&str]| -> [usize; 6] {
            let mut a = [0; 6];
            for (k, n) in names.iter().enumerate() {
                a[k] = vr(&format!("{prefix}.{n}"));
            }
            a
        };
        let cn: Vec<&str> = CLUSTER.iter().map(|c| c.0).collect();
        let rn: Vec<&str> = ROBOT.iter().map(|c| c.0).collect();
        let vrs = Vrs {
            strict: vr("strict_scheduling"),
            box_tolerance: vr("box_tolerance"),
            tolerance: is_lpv.then(|| vr("rho_tolerance")),
            x0: (1..=n_states).map(|i| vr(&format!("x0[{i}]"))).collect(),
            c_ref: six("c_ref", &cn),
            c: six("c", &cn),
            v_cmd: six("v_cmd", &rn),
            v_cmd_cluster: six("v_cmd_cluster", &cn),
            e: six("e", &cn),
            v: rotating.then(|| six("v", &rn)),
            rho_d: vr("rho_d"),
            rho_second: vr(if rotating { "rho_omega" } else { "rho_theta_c" }),
            out_of_design: vr("out_of_design"),
        };
        let id = model_identifier(&artifact.name);
        let description = match &artifact.controller {
            ControllerData::Lpv(l) => {
                format!("{} (LPV, gamma = {:.4})", artifact.description, l.gamma)
            }
            ControllerData::Pi(_) => format!("{} (cluster-space PI)", artifact.description),
        };
        let info = ModelInfo {
            model_identifier: id.clone(),
            model_name: id,
            description,
            variables: table,
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 25.0,
                tolerance: None,
                step_size: 1e-3,
            },
            documentation_html: documentation(&artifact, &sbox),
            guid_salt: sha256_hex(text.as_bytes()),
            variable_step: true,
        };
        Ok(ControllerSpec {
            artifact,
            info,
            scheduling_box: sbox,
            rotating,
            vrs,
        })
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
            Ok(Box::new(ControllerModel::new(Arc::new(spec))?) as Box<dyn Model>)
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
