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
use crate::lpv::pi::PiLaw;
use crate::lpv::plant::Frame;
use crate::lpv::rotating;
use crate::lpv::sampled::{SampledLpv, DEFAULT_RHO_TOLERANCE};
use sha2::{Digest, Sha256};
use std::f64::consts::PI;
use std::path::Path;
use std::sync::Arc;

/// The artifact's file name under `resources/`.
pub const ARTIFACT_RESOURCE: &str = "controller.json";

/// The PI has no design box, but `J^-1` needs `d > 0`: below this it is clamped.
pub const PI_D_MIN: f64 = 1e-3;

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

fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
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
            ControllerData::Pi(_) => (
                6,
                SchedulingBox {
                    d_min: PI_D_MIN,
                    d_max: f64::INFINITY,
                    theta_c_min: -PI,
                    theta_c_max: PI,
                },
                false,
            ),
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
            vars.push(Variable::real_parameter(
                &format!("x0[{i}]"),
                0.0,
                None,
                &desc,
            ));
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

fn documentation(a: &Artifact, b: &SchedulingBox) -> String {
    let mut s = String::new();
    s.push_str(&format!(
        "<h2>Controller {}</h2>\n<p>{}</p>\n<p>Artifact format {} version {}; design file SHA-256 <code>{}</code>. \
         The artifact is in <code>resources/{ARTIFACT_RESOURCE}</code>; its SHA-256 enters the GUID, so an FMU whose \
         resources were changed after export refuses to instantiate.</p>\n",
        esc(&a.name),
        esc(&a.description),
        a.format,
        a.version,
        a.design_hash
    ));
    match &a.controller {
        ControllerData::Lpv(l) => {
            let w = |f: &crate::lpv::weights::FirstOrderWeight| {
                format!(
                    "({} + {} d) s + ({} + {} d) over s + ({} + {} d)",
                    f.n1.c0, f.n1.c1, f.n0.c0, f.n0.c1, f.p.c0, f.p.c1
                )
            };
            let rotating = l.model.frame == Frame::Rotating;
            let (model_line, grid_line, guarantee) = if rotating {
                (
                    "in coordinates turning with the cluster (rotating frame): c' = J(d, 0) v - omega S c, v' = K (v_cmd - v) - omega S v (S rotates each planar pair), rho = (d, omega), omega = theta_c'".to_string(),
                    format!("d = {:?} m; omega at the vertices {:?} rad/s", l.grid.d, l.grid.theta_c),
                    format!(
                        "for every trajectory of (d, omega) inside the box d in [{}, {}] m, omega in [{:.4}, {:.4}] rad/s, at EVERY heading theta_c",
                        b.d_min, b.d_max, b.theta_c_min, b.theta_c_max
                    ),
                )
            } else {
                (
                    "c' = J(rho) v, v' = K (v_cmd - v), rho = (d, theta_c)".to_string(),
                    format!("d = {:?} m; theta_c = {:?} rad", l.grid.d, l.grid.theta_c),
                    format!(
                        "for every trajectory of rho inside the box d in [{}, {}] m, theta_c in [{:.4}, {:.4}] rad, of any rate",
                        b.d_min, b.d_max, b.theta_c_min, b.theta_c_max
                    ),
                )
            };
            s.push_str(&format!(
                "<h3>Design (paper section II)</h3>\n<ul>\n<li>Design model (eq. 18): {model_line}, K = {} 1/s.</li>\n\
                 <li>W1 (on e, every channel): {}</li>\n<li>W2 (on v_cmd, every channel): {}</li>\n\
                 <li>Grid: {grid_line}.</li>\n\
                 <li>gamma_opt = {:.6}; the controller is computed at gamma = {:.6} (back-off {}).</li>\n\
                 <li>Guarantee (eq. 27, one constant Lyapunov matrix): {guarantee}.</li>\n</ul>\n",
                l.model.k,
                w(&l.model.w1),
                w(&l.model.w2),
                l.gamma_opt,
                l.gamma,
                l.backoff,
            ));
            if let Some(v) = &l.verification {
                s.push_str(&format!(
                    "<p>Verified independently of the solver: largest eigenvalue of eq. (27) {:.3e} on the {} design points and {:.3e} on {} check points; \
                     all frozen loops stable: {}; all frozen H-infinity norms below gamma: {}.</p>\n",
                    v.design_worst_eq27, v.design_grid_points, v.check_worst_eq27, v.check_grid_points, v.all_stable, v.all_hinf_below_gamma
                ));
            }
            if rotating {
                s.push_str(
                    "<h3>Run time</h3>\n<p>e = c_ref - c (angles wrapped to (-pi, pi]); omega = J_theta_c(c.d, c.theta_c) v (the theta_c row \
                     of the Jacobian times the measured robot velocities); rho = (c.d, omega) clamped to the box. e_r = e with (xc, yc) \
                     turned by -theta_c; x_K' = A_K(rho) x_K + B_K(rho) e_r, u_r = C_K(rho) x_K, v_cmd = u_r with each rover's (x, y) \
                     turned by +theta_c (theta_c = the measured c.theta_c, not clamped: every heading is covered). \
                     Over a communication step rho, theta_c and e are held and the state is advanced by the exact zero-order-hold \
                     discretisation of the rotating-frame controller, recomputed when h changes or rho moves more than rho_tolerance.</p>\n",
                );
            } else {
                s.push_str(
                "<h3>Run time</h3>\n<p>e = c_ref - c (angles wrapped to (-pi, pi]); rho = (c.d, c.theta_c) clamped to the box. \
                 x_K' = A_K(rho) x_K + B_K(rho) e, v_cmd = C_K(rho) x_K (D_K = 0), v_cmd_cluster = J(rho) v_cmd. \
                 Over a communication step rho and e are held and the state is advanced by the exact zero-order-hold \
                 discretisation [Phi Gamma; 0 I] = exp([A_K B_K; 0 0] h), recomputed when h changes or rho moves more than \
                 rho_tolerance; exact for any step size. The 24 controller states are [centre (8); shape (16)] in the \
                 scaled coordinates of the decoupled subsystems.</p>\n",
            );
            }
        }
        ControllerData::Pi(p) => {
            s.push_str(&format!(
                "<h3>Law</h3>\n<p>v_cluster = Kp e + Ki q, q' = e (per cluster channel), v_cmd = J^-1(rho) v_cluster, with Kp = {:?}, Ki = {:?}. \
                 Tuning: {}. J^-1 is evaluated at d clamped to at least {PI_D_MIN} m. With e held over a step, q advances exactly.</p>\n",
                p.kp,
                p.ki,
                esc(&p.tuning)
            ));
        }
    }
    let rotating =
        matches!(&a.controller, ControllerData::Lpv(l) if l.model.frame == Frame::Rotating);
    let words = Wording::new(matches!(a.controller, ControllerData::Lpv(_)), rotating);
    s.push_str(&format!(
        "<h3>Out-of-range policy</h3>\n<p>{}</p>\n",
        words.policy
    ));
    s
}

/// What the policy variables mean for each kind of controller: the PI has no design box (only
/// the floor on d below which J^-1 is singular), a paper-window design a box in (d, theta_c),
/// an any-heading design a box in (d, omega) at every heading.
struct Wording {
    strict: &'static str,
    box_tolerance: &'static str,
    rho_tolerance: &'static str,
    rho_d: &'static str,
    rho_theta_c: &'static str,
    out_of_design: &'static str,
    policy: &'static str,
}

impl Wording {
    fn new(is_lpv: bool, rotating: bool) -> Self {
        match (is_lpv, rotating) {
            (false, _) => Wording {
                strict: "if true, a measured d below 0.001 m (where the inverse Jacobian J^-1 the PI applies is singular) makes fmi2DoStep return fmi2Error; if false (default) J^-1 is evaluated at d = 0.001 m, out_of_design is raised and one warning is logged per excursion. The PI is not scheduled: every heading and every larger d are in its range",
                box_tolerance: "a measured d below 0.001 m by at most this fraction of 0.001 m is floored without raising out_of_design",
                rho_tolerance: "",
                rho_d: "the d at which J and J^-1 are evaluated: the measured c.d, floored at 0.001 m",
                rho_theta_c: "the heading at which J and J^-1 are evaluated: the measured c.theta_c (the PI is not scheduled, nothing is clamped)",
                out_of_design: "true while the measured d is below 0.001 m, where J^-1 is singular (the PI has no design range beyond that)",
                policy: "The PI is not scheduled and holds no guarantee region: it needs only J^-1, singular at d = 0. A measured d below 0.001 m is floored there; further out than box_tolerance times 0.001 m, out_of_design is true and one warning is logged (fmi2DoStep returns fmi2Warning) each time; with strict_scheduling = true fmi2DoStep returns fmi2Error instead. Non-finite inputs are an error. No output is ever NaN.",
            },
            (true, false) => Wording {
                strict: "if true, a measured scheduling value (d, theta_c) outside the design box makes fmi2DoStep return fmi2Error; if false (default) it is clamped to the box (theta_c to the nearer end of its heading window), out_of_design is raised and one warning is logged per excursion",
                box_tolerance: "a measurement outside the design box by at most this fraction of the box's side (per parameter) is clamped without raising out_of_design",
                rho_tolerance: "K(rho) and its discretisation are recomputed when rho moves more than this from where they were computed (relative in d, radians in theta_c)",
                rho_d: "scheduling value d in use (the measured c.d clamped to the design box)",
                rho_theta_c: "scheduling value theta_c in use (the measured c.theta_c clamped to the heading window of the design)",
                out_of_design: "true while the measured (d, theta_c) is outside the box the design's guarantee covers",
                policy: "Outside the box the guarantee covers, by default the scheduling values are clamped \
                    (theta_c to the nearer end of its window, measured around the circle); when the measurement is further out than \
                    box_tolerance times the box's side, out_of_design is true and one warning is logged (fmi2DoStep returns fmi2Warning) \
                    each time it leaves the box. With strict_scheduling = true, fmi2DoStep returns fmi2Error instead. \
                    Non-finite inputs are an error. No output is ever NaN.",
            },
            (true, true) => Wording {
                strict: "if true, a measured (d, omega) outside the design box (the d range and |omega| <= omega_max; every heading is inside) makes fmi2DoStep return fmi2Error; if false (default) d and omega are clamped to the box, out_of_design is raised and one warning is logged per excursion",
                box_tolerance: "a measurement outside the design box by at most this fraction of the box's side (per parameter, d and omega) is clamped without raising out_of_design",
                rho_tolerance: "K(rho) and its discretisation are recomputed when rho moves more than this from where they were computed (relative in d, rad/s in omega)",
                rho_d: "scheduling value d in use (the measured c.d clamped to the design box)",
                rho_theta_c: "",
                out_of_design: "true while the measured (d, omega) is outside the box the design's guarantee covers (the heading itself is never outside)",
                policy: "The guarantee covers every heading; outside its box in (d, omega) (the d range and |omega| <= omega_max) \
                    by default d and omega are clamped; when the measurement is further out than box_tolerance times the box's side, \
                    out_of_design is true and one warning is logged (fmi2DoStep returns fmi2Warning) each time it leaves the box. \
                    With strict_scheduling = true, fmi2DoStep returns fmi2Error instead. \
                    Non-finite inputs are an error. No output is ever NaN.",
            },
        }
    }
}

/// Clamps `theta` into the window `[lo, hi]`; outside, to the end nearer around the circle.
/// Returns the clamped value and how far outside (rad) `theta` was.
fn clamp_heading(theta: f64, lo: f64, hi: f64) -> (f64, f64) {
    if hi - lo >= 2.0 * PI - 1e-12 {
        return (theta, 0.0);
    }
    let x = (theta - lo).rem_euclid(2.0 * PI); // 0 .. 2pi from lo
    let width = hi - lo;
    if x <= width {
        return (lo + x, 0.0);
    }
    let above = x - width; // past hi
    let below = 2.0 * PI - x; // short of lo
    if above <= below {
        (hi, above)
    } else {
        (lo, below)
    }
}

/// Measurements outside the box by at most this fraction of the box's side are clamped
/// without raising `out_of_design` (the paper's scenario starts on the box's corner, and
/// transients dip micrometres below it).
pub const DEFAULT_BOX_TOLERANCE: f64 = 1e-3;

/// The scheduling values in use and whether the measurement was outside the box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Schedule {
    pub d: f64,
    /// The second scheduling value: `theta_c` (world frame) or `omega` (rotating frame).
    pub rho2: f64,
    pub outside: bool,
    /// The measured `(d, rho2)` before clamping (for the messages).
    pub measured: (f64, f64),
}

/// `d` clamped into the box, and whether it was further out than `tol` times the box's side
/// (`d_min` for a box open above).
fn schedule_d(b: &SchedulingBox, d: f64, tol: f64) -> (f64, bool) {
    let dd = d.clamp(b.d_min, b.d_max);
    let side = if b.d_max.is_finite() {
        b.d_max - b.d_min
    } else {
        b.d_min
    };
    (dd, (dd - d).abs() > tol * side)
}

/// Clamps the measured `(d, theta_c)` into the box; `outside` when it was further out than
/// `tol` times the box's side in either parameter.
pub fn schedule(b: &SchedulingBox, d: f64, theta_c: f64, tol: f64) -> Schedule {
    let (dd, d_out) = schedule_d(b, d, tol);
    let (t, t_out) = clamp_heading(theta_c, b.theta_c_min, b.theta_c_max);
    let t_side = (b.theta_c_max - b.theta_c_min).max(0.0);
    Schedule {
        d: dd,
        rho2: t,
        outside: d_out || t_out > tol * t_side,
        measured: (d, theta_c),
    }
}

/// [`schedule`] for a rotating-frame design: `(d, omega)`, both clamped into their intervals.
pub fn schedule_rate(b: &SchedulingBox, d: f64, omega: f64, tol: f64) -> Schedule {
    let (dd, d_out) = schedule_d(b, d, tol);
    let w = omega.clamp(b.theta_c_min, b.theta_c_max);
    let w_side = (b.theta_c_max - b.theta_c_min).max(0.0);
    Schedule {
        d: dd,
        rho2: w,
        outside: d_out || (w - omega).abs() > tol * w_side,
        measured: (d, omega),
    }
}

/// What the outputs need from the inputs, computed once per step ([`ControllerModel::measure`]).
struct Measurement {
    s: Schedule,
    /// The wrapped error, and the one the controller's state equation takes (rotating frame:
    /// turned by `-theta_c`).
    e: [f64; 6],
    e_core: [f64; 6],
    /// The measured heading.
    thc: f64,
    /// `J` at the heading in use, and the PI's `J^-1`.
    j: nalgebra::Matrix6<f64>,
    jinv: Option<nalgebra::Matrix6<f64>>,
}

// One per instance: the LPV variant's size does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
enum Core {
    Lpv(SampledLpv),
    Pi(PiLaw),
}

#[derive(Clone)]
pub struct ControllerModel {
    spec: Arc<ControllerSpec>,
    values: Values,
    core: Core,
    /// The previous step's measurement was outside the box (one warning per excursion).
    outside: bool,
}

impl ControllerModel {
    pub fn new(spec: Arc<ControllerSpec>) -> Result<Self, String> {
        let core = match &spec.artifact.controller {
            ControllerData::Lpv(l) => {
                Core::Lpv(SampledLpv::new(l.controller()?, DEFAULT_RHO_TOLERANCE))
            }
            ControllerData::Pi(p) => Core::Pi(PiLaw::new(p.kp, p.ki)),
        };
        Ok(ControllerModel {
            values: spec.info.variables.start_values(),
            spec,
            core,
            outside: false,
        })
    }

    /// The measured robot velocities (rotating frame; zeros otherwise).
    fn velocities(&self) -> Result<[f64; 6], String> {
        let mut v = [0.0; 6];
        if let Some(idx) = &self.spec.vrs.v {
            for k in 0..6 {
                v[k] = self.values.real[idx[k]];
                if !v[k].is_finite() {
                    return Err(format!("input v.{} = {} is not finite", ROBOT[k].0, v[k]));
                }
            }
        }
        Ok(v)
    }

    fn inputs(&self) -> Result<([f64; 6], [f64; 6]), String> {
        let v = &self.spec.vrs;
        let mut r = [0.0; 6];
        let mut c = [0.0; 6];
        for k in 0..6 {
            r[k] = self.values.real[v.c_ref[k]];
            c[k] = self.values.real[v.c[k]];
        }
        for (k, (n, ..)) in CLUSTER.iter().enumerate() {
            if !r[k].is_finite() {
                return Err(format!("input c_ref.{n} = {} is not finite", r[k]));
            }
            if !c[k].is_finite() {
                return Err(format!("input c.{n} = {} is not finite", c[k]));
            }
        }
        Ok((r, c))
    }

    /// The measured scheduling values: `(d, theta_c)`, or `(d, omega)` for a rotating design.
    fn measured_rho(&self, c: &[f64; 6]) -> Result<(f64, f64), String> {
        let (d, thc) = (c[cluster::idx::D], c[cluster::idx::THETA_C]);
        if self.spec.rotating {
            // d floored as for the PI's J^-1: a collapsed formation (far outside the box, and
            // reported as such) must not make the measurement fail
            let w = rotating::heading_rate(d.max(PI_D_MIN), thc, &self.velocities()?)
                .map_err(|e| format!("the heading rate cannot be measured: {e}"))?;
            Ok((d, w))
        } else {
            Ok((d, thc))
        }
    }

    /// Reads and checks the inputs, schedules (re-evaluating `K(rho)` if `rho` moved) and
    /// computes what the outputs need besides the controller state.
    fn measure(&mut self) -> Result<Measurement, String> {
        let (r, c) = self.inputs()?;
        let tol = self.values.real[self.spec.vrs.box_tolerance];
        let (d_meas, rho2) = self.measured_rho(&c)?;
        let thc = c[cluster::idx::THETA_C];
        let s = if self.spec.rotating {
            schedule_rate(&self.spec.scheduling_box, d_meas, rho2, tol)
        } else {
            schedule(&self.spec.scheduling_box, d_meas, rho2, tol)
        };
        // the heading for the Jacobian: the scheduled one (world) or the measured one (rotating)
        let j_thc = if self.spec.rotating { thc } else { s.rho2 };
        let e = cluster::cluster_error(&r, &c);
        let mut e_core = e;
        let mut jinv = None;
        match &mut self.core {
            Core::Lpv(k) => {
                k.schedule(s.d, s.rho2).map_err(|e| e.to_string())?;
                if self.spec.rotating {
                    e_core = rotating::error_to_rotating(&e, thc);
                }
            }
            Core::Pi(_) => {
                jinv = Some(cluster::jacobian_inverse_at(s.d, j_thc).map_err(|e| e.to_string())?);
            }
        }
        let j = cluster::jacobian_at(s.d, j_thc).map_err(|e| e.to_string())?;
        Ok(Measurement {
            s,
            e,
            e_core,
            thc,
            j,
            jinv,
        })
    }

    /// Writes every output from a measurement and the current controller state.
    fn write_outputs(&mut self, m: &Measurement) -> Result<(), String> {
        let mut v_cmd = [0.0; 6];
        match &self.core {
            Core::Lpv(k) => {
                k.output(&mut v_cmd);
                if self.spec.rotating {
                    v_cmd = rotating::command_to_world(&v_cmd, m.thc);
                }
            }
            Core::Pi(p) => {
                let vc = p.v_cluster(&m.e);
                let jinv = m.jinv.as_ref().expect("the PI's measurement holds J^-1");
                let v = jinv * nalgebra::Vector6::from_row_slice(&vc);
                v_cmd.copy_from_slice(v.as_slice());
            }
        }
        let vcl = m.j * nalgebra::Vector6::from_row_slice(&v_cmd);
        if !(v_cmd.iter().all(|x| x.is_finite()) && vcl.iter().all(|x| x.is_finite())) {
            return Err("the controller output is not finite".into());
        }
        let vrs = &self.spec.vrs;
        let x = &mut self.values.real;
        for k in 0..6 {
            x[vrs.v_cmd[k]] = v_cmd[k];
            x[vrs.v_cmd_cluster[k]] = vcl[k];
            x[vrs.e[k]] = m.e[k];
        }
        x[vrs.rho_d] = m.s.d;
        x[vrs.rho_second] = m.s.rho2;
        self.values.boolean[vrs.out_of_design] = m.s.outside;
        Ok(())
    }

    /// Computes every output from the current inputs and state.
    fn evaluate(&mut self) -> Result<Measurement, String> {
        let m = self.measure()?;
        self.write_outputs(&m)?;
        Ok(m)
    }

    fn strict(&self) -> bool {
        self.values.boolean[self.spec.vrs.strict]
    }

    /// Name and unit of the second scheduling value.
    fn rho2_label(&self) -> (&'static str, &'static str) {
        if self.spec.rotating {
            ("omega", "rad/s")
        } else {
            ("theta_c", "rad")
        }
    }

    fn outside_message(&self, s: &Schedule) -> String {
        let b = &self.spec.scheduling_box;
        let (name, unit) = self.rho2_label();
        let (c_d, rho2) = s.measured;
        format!(
            "measured rho = (d = {c_d:.6} m, {name} = {rho2:.6} {unit}) is outside the box the design's guarantee covers (d in [{}, {}] m, {name} in [{:.4}, {:.4}] {unit})",
            b.d_min, b.d_max, b.theta_c_min, b.theta_c_max
        )
    }
}

impl Model for ControllerModel {
    fn info(&self) -> &ModelInfo {
        &self.spec.info
    }
    fn values(&self) -> &Values {
        &self.values
    }
    fn values_mut(&mut self) -> &mut Values {
        &mut self.values
    }

    fn initialize(&mut self, _start_time: f64, log: &Logger) -> Result<(), String> {
        let vrs = &self.spec.vrs;
        let x0: Vec<f64> = vrs.x0.iter().map(|&k| self.values.real[k]).collect();
        let spec = self.spec.clone();
        match &mut self.core {
            Core::Lpv(k) => {
                let tol = self.values.real[vrs.tolerance.expect("LPV has rho_tolerance")];
                if !(0.0..=0.1).contains(&tol) {
                    return Err(format!(
                        "parameter rho_tolerance = {tol} must be in [0, 0.1]"
                    ));
                }
                let mut fresh = SampledLpv::new(spec.artifact_lpv_controller()?, tol);
                fresh
                    .set_state(&x0)
                    .map_err(|e| format!("parameters x0: {e}"))?;
                *k = fresh;
            }
            Core::Pi(p) => {
                if let Some(v) = x0.iter().find(|v| !v.is_finite()) {
                    return Err(format!("parameters x0: {v} is not finite"));
                }
                p.q.copy_from_slice(&x0);
            }
        }
        let bt = self.values.real[vrs.box_tolerance];
        if !(0.0..=1.0).contains(&bt) {
            return Err(format!("parameter box_tolerance = {bt} must be in [0, 1]"));
        }
        self.outside = false;
        let s = self.evaluate()?.s;
        if s.outside {
            let msg = self.outside_message(&s);
            if self.strict() {
                return Err(format!("{msg} (strict_scheduling)"));
            }
            log.warning(&format!(
                "at initialisation: {msg}; clamped to (d = {}, {} = {})",
                s.d,
                self.rho2_label().0,
                s.rho2
            ));
            self.outside = true;
        }
        Ok(())
    }

    fn update_outputs(&mut self, _log: &Logger) -> Result<(), String> {
        self.evaluate().map(|_| ())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &Logger) -> Result<Status, String> {
        // Nothing below changes the state until the step is known to be good; the outputs
        // computed first are those of the current inputs, as a get would give.
        let m = self.evaluate()?;
        let (s, e) = (m.s, m.e_core);
        let mut status = Status::Ok;
        if s.outside {
            let msg = self.outside_message(&s);
            if self.strict() {
                return Err(format!("{msg} (strict_scheduling)"));
            }
            if !self.outside {
                log.warning(&format!("t = {t:.6}: {msg}; scheduling clamped to (d = {:.6}, {} = {:.6}) until it returns", s.d, self.rho2_label().0, s.rho2));
                status = Status::Warning;
            }
        }
        let old_q = match &mut self.core {
            Core::Lpv(k) => {
                k.step(&e, h).map_err(|e| e.to_string())?;
                None
            }
            Core::Pi(p) => {
                let old = p.q;
                p.step(&e, h);
                if let Some(v) = p.q.iter().copied().find(|v| !v.is_finite()) {
                    p.q = old;
                    return Err(format!("the integrator state {v} left the finite range"));
                }
                Some(old)
            }
        };
        // Outputs at t + h, with the inputs still those of the step (the importer's next
        // set refreshes them): only the state moved, so the measurement is reused.
        if let Err(err) = self.write_outputs(&m) {
            match (&mut self.core, old_q) {
                (Core::Lpv(k), _) => k.undo_step(),
                (Core::Pi(p), Some(q)) => p.q = q,
                _ => {}
            }
            let _ = self.write_outputs(&m);
            return Err(err);
        }
        let was_outside = self.outside;
        self.outside = s.outside;
        if s.outside && !was_outside {
            return Ok(Status::Warning);
        }
        Ok(status)
    }

    fn internal_state(&self) -> Vec<f64> {
        let mut s = match &self.core {
            Core::Lpv(k) => k.state(),
            Core::Pi(p) => p.q.to_vec(),
        };
        s.push(if self.outside { 1.0 } else { 0.0 });
        s
    }

    fn set_internal_state(&mut self, s: &[f64]) -> Result<(), String> {
        let (flag, x) = s.split_last().ok_or("empty controller state")?;
        let tol = self.spec.vrs.tolerance.map(|k| self.values.real[k]);
        match &mut self.core {
            Core::Lpv(k) => {
                // A fresh core re-evaluates K at the next call, deterministically.
                let mut fresh = SampledLpv::new(
                    self.spec.artifact_lpv_controller()?,
                    tol.unwrap_or(DEFAULT_RHO_TOLERANCE),
                );
                fresh.set_state(x)?;
                *k = fresh;
            }
            Core::Pi(p) => {
                if x.len() != 6 {
                    return Err(format!("PI state has 6 values, got {}", x.len()));
                }
                p.q.copy_from_slice(x);
            }
        }
        self.outside = *flag != 0.0;
        Ok(())
    }

    fn clone_box(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}

impl ControllerSpec {
    fn artifact_lpv_controller(&self) -> Result<crate::lpv::controller::LpvController, String> {
        match &self.artifact.controller {
            ControllerData::Lpv(l) => l.controller(),
            ControllerData::Pi(_) => Err("not an LPV artifact".into()),
        }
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
    let spec = ControllerSpec::from_artifact_text(artifact_text)?;
    let path = super::package_with_resource(
        &spec.info,
        runtime,
        out_dir,
        ARTIFACT_RESOURCE,
        artifact_text,
    )?;
    Ok((path, spec))
}
