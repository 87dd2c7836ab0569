//! `ClusterLpv_<name>`: a synthesised controller (LPV or the PI baseline) as a co-simulation
//! model. Its artifact (`resources/controller.json`, see [`crate::lpv::artifact`]) decides the
//! model identifier, the GUID and the equations; the variables are the same for every LPV
//! design.
//!
//! Inputs: the cluster reference `c_ref` and the measured cluster variables `c`. Outputs: the
//! robot-space command `v_cmd` (to the plant), the cluster-space command `v_cmd_cluster = J v_cmd`
//! (the paper's "control action in cluster space"), the wrapped error `e = c_ref - c`, the
//! scheduling values in use and `out_of_design`.

use crate::cluster::{self, CLUSTER_IS_ANGLE};
use crate::fmi::model::{DefaultExperiment, Values, Variable, VariableTable};
use crate::fmi::{Logger, Model, ModelFactory, ModelInfo, Status};
use crate::lpv::artifact::{Artifact, ControllerData, SchedulingBox};
use crate::lpv::pi::PiLaw;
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
    rho_d: usize,
    rho_theta_c: usize,
    out_of_design: usize,
}

/// Everything static about one exported controller: its artifact and its description.
#[derive(Debug)]
pub struct ControllerSpec {
    pub artifact: Artifact,
    pub info: ModelInfo,
    /// The box the artifact's guarantee covers (the PI: `d >= PI_D_MIN`, any heading).
    pub scheduling_box: SchedulingBox,
    vrs: Vrs,
}

fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

impl ControllerSpec {
    /// From the artifact's exact text (its hash enters the GUID).
    pub fn from_artifact_text(text: &str) -> Result<Self, String> {
        let artifact = Artifact::from_json(text)?;
        if let ControllerData::Lpv(l) = &artifact.controller {
            if l.model.frame != crate::lpv::plant::Frame::World {
                return Err("this artifact is a rotating-frame design (scheduled on d and the heading rate): the controller FMU does not support it yet".into());
            }
        }
        let (n_states, sbox, is_lpv) = match &artifact.controller {
            ControllerData::Lpv(l) => (l.pairs.iter().map(|p| p.n).sum::<usize>(), l.scheduling_box, true),
            ControllerData::Pi(_) => (
                6,
                SchedulingBox { d_min: PI_D_MIN, d_max: f64::INFINITY, theta_c_min: -PI, theta_c_max: PI },
                false,
            ),
        };
        let mut vars = vec![Variable::boolean_parameter(
            "strict_scheduling",
            false,
            "if true, a measured scheduling value outside the design box makes fmi2DoStep return fmi2Error; if false (default) it is clamped to the box, out_of_design is raised and one warning is logged per excursion",
        )];
        let mut bt = Variable::real_parameter(
            "box_tolerance",
            DEFAULT_BOX_TOLERANCE,
            None,
            "a measurement outside the design box by at most this fraction of the box's side (per parameter) is clamped without raising out_of_design",
        );
        bt.min = Some(0.0);
        bt.max = Some(1.0);
        vars.push(bt);
        if is_lpv {
            let mut t = Variable::real_parameter(
                "rho_tolerance",
                DEFAULT_RHO_TOLERANCE,
                None,
                "K(rho) and its discretisation are recomputed when rho moves more than this from where they were computed (relative in d, radians in theta_c)",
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
                format!("initial integrator state {i}: int e of cluster channel {} (0 = at rest)", CLUSTER[i - 1].0)
            };
            vars.push(Variable::real_parameter(&format!("x0[{i}]"), 0.0, None, &desc));
        }
        let x0_idx: Vec<usize> = (x0_first..x0_first + n_states).collect();
        let c_ref_first = vars.len();
        for (n, u, _) in CLUSTER {
            let start = if n == "d" { 1.0 } else { 0.0 };
            vars.push(Variable::real_input(&format!("c_ref.{n}"), start, Some(u), &format!("reference of cluster variable {n}")));
        }
        let c_first = vars.len();
        for (n, u, _) in CLUSTER {
            let start = if n == "d" { 1.0 } else { 0.0 };
            vars.push(Variable::real_input(&format!("c.{n}"), start, Some(u), &format!("measured cluster variable {n} (the plant's c.{n})")));
        }
        let c_ref_idx: Vec<usize> = (c_ref_first..c_ref_first + 6).collect();
        let c_idx: Vec<usize> = (c_first..c_first + 6).collect();
        let rho_idx = vec![c_first + cluster::idx::THETA_C, c_first + cluster::idx::D];
        // The LPV command depends on the inputs only through the scheduling (C_K(rho), D_K = 0);
        // the PI's has direct feedthrough of the error.
        let v_cmd_deps: Vec<usize> = if is_lpv {
            rho_idx.clone()
        } else {
            c_ref_idx.iter().chain(c_idx.iter()).copied().collect()
        };
        let mut outs = Vec::new();
        for (n, u) in ROBOT {
            let mut v = Variable::real_output(&format!("v_cmd.{n}"), Some(u), &format!("robot-space velocity command {n} (to the plant's v_cmd.{n})"));
            v.output_dependencies = v_cmd_deps.clone();
            outs.push(v);
        }
        for (n, _, u) in CLUSTER {
            let mut v = Variable::real_output(&format!("v_cmd_cluster.{n}"), Some(u), &format!("cluster-space control action J v_cmd, channel {n}"));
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
            let wrap = if CLUSTER_IS_ANGLE[k] { ", wrapped to (-pi, pi]" } else { "" };
            let mut v = Variable::real_output(&format!("e.{n}"), Some(u), &format!("tracking error c_ref.{n} - c.{n}{wrap}"));
            v.output_dependencies = vec![c_ref_idx[k], c_idx[k]];
            outs.push(v);
        }
        let mut v = Variable::real_output("rho_d", Some("m"), "scheduling value d in use (the measured c.d clamped to the design box)");
        v.output_dependencies = vec![c_first + cluster::idx::D];
        outs.push(v);
        let mut v = Variable::real_output("rho_theta_c", Some("rad"), "scheduling value theta_c in use (the measured c.theta_c clamped to the design box)");
        v.output_dependencies = vec![c_first + cluster::idx::THETA_C];
        outs.push(v);
        let mut v = Variable::boolean_output("out_of_design", "true while the measured scheduling values are outside the box the design's guarantee covers");
        v.output_dependencies = rho_idx.clone();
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
        let table = VariableTable::new(vars).map_err(|e| format!("controller variable table: {e}"))?;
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
            rho_d: vr("rho_d"),
            rho_theta_c: vr("rho_theta_c"),
            out_of_design: vr("out_of_design"),
        };
        let id = model_identifier(&artifact.name);
        let description = match &artifact.controller {
            ControllerData::Lpv(l) => format!("{} (LPV, gamma = {:.4})", artifact.description, l.gamma),
            ControllerData::Pi(_) => format!("{} (cluster-space PI)", artifact.description),
        };
        let info = ModelInfo {
            model_identifier: id.clone(),
            model_name: id,
            description,
            variables: table,
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 25.0, tolerance: None, step_size: 1e-3 },
            documentation_html: documentation(&artifact, &sbox),
            guid_salt: sha256_hex(text.as_bytes()),
            variable_step: true,
        };
        Ok(ControllerSpec { artifact, info, scheduling_box: sbox, vrs })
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
            s.push_str(&format!(
                "<h3>Design (paper section II)</h3>\n<ul>\n<li>Design model (eq. 18): c' = J(rho) v, v' = K (v_cmd - v), K = {} 1/s, rho = (d, theta_c).</li>\n\
                 <li>W1 (on e, every channel): {}</li>\n<li>W2 (on v_cmd, every channel): {}</li>\n\
                 <li>Grid: d = {:?} m; theta_c = {:?} rad.</li>\n\
                 <li>gamma_opt = {:.6}; the controller is computed at gamma = {:.6} (back-off {}).</li>\n\
                 <li>Guarantee (eq. 27, one constant Lyapunov matrix): for every trajectory of rho inside the box \
                 d in [{}, {}] m, theta_c in [{:.4}, {:.4}] rad, of any rate.</li>\n</ul>\n",
                l.model.k,
                w(&l.model.w1),
                w(&l.model.w2),
                l.grid.d,
                l.grid.theta_c,
                l.gamma_opt,
                l.gamma,
                l.backoff,
                b.d_min,
                b.d_max,
                b.theta_c_min,
                b.theta_c_max
            ));
            if let Some(v) = &l.verification {
                s.push_str(&format!(
                    "<p>Verified independently of the solver: largest eigenvalue of eq. (27) {:.3e} on the {} design points and {:.3e} on {} check points; \
                     all frozen loops stable: {}; all frozen H-infinity norms below gamma: {}.</p>\n",
                    v.design_worst_eq27, v.design_grid_points, v.check_worst_eq27, v.check_grid_points, v.all_stable, v.all_hinf_below_gamma
                ));
            }
            s.push_str(
                "<h3>Run time</h3>\n<p>e = c_ref - c (angles wrapped to (-pi, pi]); rho = (c.d, c.theta_c) clamped to the box. \
                 x_K' = A_K(rho) x_K + B_K(rho) e, v_cmd = C_K(rho) x_K (D_K = 0), v_cmd_cluster = J(rho) v_cmd. \
                 Over a communication step rho and e are held and the state is advanced by the exact zero-order-hold \
                 discretisation [Phi Gamma; 0 I] = exp([A_K B_K; 0 0] h), recomputed when h changes or rho moves more than \
                 rho_tolerance; exact for any step size. The 24 controller states are [centre (8); shape (16)] in the \
                 scaled coordinates of the decoupled subsystems.</p>\n",
            );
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
    s.push_str(
        "<h3>Out-of-range policy</h3>\n<p>Outside the box the guarantee covers, by default the scheduling values are clamped \
         (theta_c to the nearer end of its window, measured around the circle); when the measurement is further out than \
         box_tolerance times the box's side, out_of_design is true and one warning is logged (fmi2DoStep returns fmi2Warning) \
         each time it leaves the box. With strict_scheduling = true, \
         fmi2DoStep returns fmi2Error instead. Non-finite inputs are an error. No output is ever NaN.</p>\n",
    );
    s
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
    pub theta_c: f64,
    pub outside: bool,
}

/// Clamps the measured `(d, theta_c)` into the box; `outside` when it was further out than
/// `tol` times the box's side in either parameter.
pub fn schedule(b: &SchedulingBox, d: f64, theta_c: f64, tol: f64) -> Schedule {
    let dd = d.clamp(b.d_min, b.d_max);
    let (t, t_out) = clamp_heading(theta_c, b.theta_c_min, b.theta_c_max);
    let d_side = if b.d_max.is_finite() { b.d_max - b.d_min } else { b.d_min };
    let t_side = (b.theta_c_max - b.theta_c_min).max(0.0);
    let outside = (dd - d).abs() > tol * d_side || t_out > tol * t_side;
    Schedule { d: dd, theta_c: t, outside }
}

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
            ControllerData::Lpv(l) => Core::Lpv(SampledLpv::new(l.controller()?, DEFAULT_RHO_TOLERANCE)),
            ControllerData::Pi(p) => Core::Pi(PiLaw::new(p.kp, p.ki)),
        };
        Ok(ControllerModel { values: spec.info.variables.start_values(), spec, core, outside: false })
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

    /// Computes every output from the current inputs and state; returns the schedule and error.
    fn evaluate(&mut self) -> Result<(Schedule, [f64; 6]), String> {
        let (r, c) = self.inputs()?;
        let tol = self.values.real[self.spec.vrs.box_tolerance];
        let s = schedule(&self.spec.scheduling_box, c[cluster::idx::D], c[cluster::idx::THETA_C], tol);
        let e = cluster::cluster_error(&r, &c);
        let mut v_cmd = [0.0; 6];
        match &mut self.core {
            Core::Lpv(k) => {
                k.schedule(s.d, s.theta_c).map_err(|e| e.to_string())?;
                k.output(&mut v_cmd);
            }
            Core::Pi(p) => {
                let vc = p.v_cluster(&e);
                let jinv = cluster::jacobian_inverse_at(s.d, s.theta_c).map_err(|e| e.to_string())?;
                let v = jinv * nalgebra::Vector6::from_row_slice(&vc);
                v_cmd.copy_from_slice(v.as_slice());
            }
        }
        let j = cluster::jacobian_at(s.d, s.theta_c).map_err(|e| e.to_string())?;
        let vcl = j * nalgebra::Vector6::from_row_slice(&v_cmd);
        if !(v_cmd.iter().all(|x| x.is_finite()) && vcl.iter().all(|x| x.is_finite())) {
            return Err("the controller output is not finite".into());
        }
        let vrs = &self.spec.vrs;
        let x = &mut self.values.real;
        for k in 0..6 {
            x[vrs.v_cmd[k]] = v_cmd[k];
            x[vrs.v_cmd_cluster[k]] = vcl[k];
            x[vrs.e[k]] = e[k];
        }
        x[vrs.rho_d] = s.d;
        x[vrs.rho_theta_c] = s.theta_c;
        self.values.boolean[vrs.out_of_design] = s.outside;
        Ok((s, e))
    }

    fn strict(&self) -> bool {
        self.values.boolean[self.spec.vrs.strict]
    }

    fn outside_message(&self, c_d: f64, c_thc: f64) -> String {
        let b = &self.spec.scheduling_box;
        format!(
            "measured rho = (d = {c_d:.6} m, theta_c = {c_thc:.6} rad) is outside the box the design's guarantee covers (d in [{}, {}] m, theta_c in [{:.4}, {:.4}] rad)",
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
                    return Err(format!("parameter rho_tolerance = {tol} must be in [0, 0.1]"));
                }
                let mut fresh = SampledLpv::new(spec.artifact_lpv_controller()?, tol);
                fresh.set_state(&x0).map_err(|e| format!("parameters x0: {e}"))?;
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
        let (s, _) = self.evaluate()?;
        if s.outside {
            let (_, c) = self.inputs()?;
            let msg = self.outside_message(c[cluster::idx::D], c[cluster::idx::THETA_C]);
            if self.strict() {
                return Err(format!("{msg} (strict_scheduling)"));
            }
            log.warning(&format!("at initialisation: {msg}; clamped to (d = {}, theta_c = {})", s.d, s.theta_c));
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
        let (s, e) = self.evaluate()?;
        let mut status = Status::Ok;
        if s.outside {
            let (_, c) = self.inputs()?;
            let msg = self.outside_message(c[cluster::idx::D], c[cluster::idx::THETA_C]);
            if self.strict() {
                return Err(format!("{msg} (strict_scheduling)"));
            }
            if !self.outside {
                log.warning(&format!("t = {t:.6}: {msg}; scheduling clamped to (d = {:.6}, theta_c = {:.6}) until it returns", s.d, s.theta_c));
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
        // set refreshes them).
        if let Err(err) = self.evaluate() {
            match (&mut self.core, old_q) {
                (Core::Lpv(k), _) => k.undo_step(),
                (Core::Pi(p), Some(q)) => p.q = q,
                _ => {}
            }
            let _ = self.evaluate();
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
                let mut fresh = SampledLpv::new(self.spec.artifact_lpv_controller()?, tol.unwrap_or(DEFAULT_RHO_TOLERANCE));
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

    fn try_instantiate(&self, guid: &str, resources: Option<&Path>, _log: &Logger) -> Option<Result<Box<dyn Model>, String>> {
        let path = resources?.join(ARTIFACT_RESOURCE);
        let text = match std::fs::read(&path) {
            Ok(b) => b,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return None,
            Err(e) => return Some(Err(format!("cannot read the controller artifact {}: {e}", path.display()))),
        };
        Some((|| {
            let text = String::from_utf8(text).map_err(|_| format!("{}: not UTF-8 text", path.display()))?;
            let spec = ControllerSpec::from_artifact_text(&text).map_err(|e| format!("{}: {e}", path.display()))?;
            let own = spec.info.guid();
            if own != guid {
                return Err(format!(
                    "the controller artifact {} does not belong to this FMU: it gives GUID {own}, the model description {guid} (were the resources changed after export?)",
                    path.display()
                ));
            }
            Ok(Box::new(ControllerModel::new(Arc::new(spec))?) as Box<dyn Model>)
        })())
    }

    fn hint(&self, resources: Option<&Path>) -> Option<String> {
        Some(match resources {
            None => "no resource location was given, so no controller artifact could be read".into(),
            Some(p) => format!("no controller artifact at {}", p.join(ARTIFACT_RESOURCE).display()),
        })
    }
}

/// Packages the controller FMU of an artifact (its exact text goes into `resources/`) into
/// `out_dir/ClusterLpv_<name>.fmu`, with the FMU runtime `runtime`.
pub fn export(artifact_text: &str, runtime: &Path, out_dir: &Path) -> Result<(std::path::PathBuf, ControllerSpec), String> {
    let spec = ControllerSpec::from_artifact_text(artifact_text)?;
    let path = crate::fmu::write_fmu(
        &crate::fmu::FmuContents {
            info: &spec.info,
            binary: runtime,
            resources: vec![(ARTIFACT_RESOURCE.to_string(), artifact_text.as_bytes().to_vec())],
        },
        out_dir,
    )?;
    Ok((path, spec))
}
