//! `TwoRoverPlant`: the formation of two rovers with their inner velocity loops.
//!
//! Inputs: the robot-space velocity command `v_cmd`. Outputs: the pose `r`, the velocity `v`
//! and the cluster variables `c = f(r)` (eqs. 3-7). Each communication step is advanced exactly
//! (see [`crate::plant`]).

use crate::cluster::{self, KinematicsError};
use crate::fmi::model::{DefaultExperiment, Variable, VariableTable};
use crate::fmi::unload::UnloadCell;
use crate::fmi::{Logger, Model, ModelFactory, ModelInfo, Status};
use crate::plant::{step_with, PlantParams, PlantState, StepCoefficients};
use std::path::Path;

pub const MODEL_IDENTIFIER: &str = "TwoRoverPlant";

const ROBOT: [(&str, &str, &str, &str); 6] = [
    ("x1", "m", "m/s", "rover 1 x position"),
    ("y1", "m", "m/s", "rover 1 y position"),
    ("theta1", "rad", "rad/s", "rover 1 heading"),
    ("x2", "m", "m/s", "rover 2 x position"),
    ("y2", "m", "m/s", "rover 2 y position"),
    ("theta2", "rad", "rad/s", "rover 2 heading"),
];

/// Cluster variables (eq. 4): name, unit, description.
pub const CLUSTER: [(&str, &str, &str); 6] = [
    ("xc", "m", "cluster centre x = (x1 + x2)/2"),
    ("yc", "m", "cluster centre y = (y1 + y2)/2"),
    (
        "theta_c",
        "rad",
        "cluster heading atan2(y1 - y2, x1 - x2), in (-pi, pi]",
    ),
    ("d", "m", "HALF the rover-to-rover distance"),
    (
        "phi1",
        "rad",
        "rover 1 heading relative to the cluster, theta1 - theta_c, in (-pi, pi]",
    ),
    (
        "phi2",
        "rad",
        "rover 2 heading relative to the cluster, theta2 - theta_c, in (-pi, pi]",
    ),
];

/// Value references, resolved once from the table by name.
struct Vrs {
    m: [usize; 2],
    inertia: [usize; 2],
    b: usize,
    b_theta: usize,
    k: usize,
    comp: usize,
    c0: [usize; 6],
    v_cmd: [usize; 6],
    r: [usize; 6],
    v: [usize; 6],
    c: [usize; 6],
}

struct PlantInfo {
    info: ModelInfo,
    vrs: Vrs,
}

fn build_info() -> PlantInfo {
    let mut vars = vec![
        Variable::real_parameter("m1", 1.0, Some("kg"), "mass of rover 1"),
        Variable::real_parameter("m2", 1.0, Some("kg"), "mass of rover 2"),
        Variable::real_parameter("I1", 0.1, Some("kg.m2"), "yaw inertia of rover 1"),
        Variable::real_parameter("I2", 0.1, Some("kg.m2"), "yaw inertia of rover 2"),
        Variable::real_parameter("b", 0.0, Some("N.s/m"), "viscous friction on translation (both rovers)"),
        Variable::real_parameter("b_theta", 0.0, Some("N.m.s/rad"), "viscous friction on rotation (both rovers)"),
        Variable::real_parameter("K", 20.0, Some("1/s"), "inner velocity-loop bandwidth: v/v_cmd = K/(s+K) per channel"),
        Variable::boolean_parameter(
            "friction_compensation",
            true,
            "the inner loop cancels the friction (Gamma = b v + A K (v_cmd - v)); if false, Gamma = A K (v_cmd - v)",
        ),
    ];
    let c0_start = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0];
    for (k, (n, u, d)) in CLUSTER.iter().enumerate() {
        let mut p = Variable::real_parameter(
            &format!("c0.{n}"),
            c0_start[k],
            Some(u),
            &format!("initial {d}"),
        );
        if *n == "d" {
            p.min = Some(cluster::D_MIN);
        }
        vars.push(p);
    }
    for (n, _, vu, d) in ROBOT {
        vars.push(Variable::real_input(
            &format!("v_cmd.{n}"),
            0.0,
            Some(vu),
            &format!("commanded velocity: {d} rate"),
        ));
    }
    for (n, u, _, d) in ROBOT {
        vars.push(Variable::real_output(&format!("r.{n}"), Some(u), d));
    }
    for (n, _, vu, d) in ROBOT {
        vars.push(Variable::real_output(
            &format!("v.{n}"),
            Some(vu),
            &format!("{d} rate"),
        ));
    }
    for (n, u, d) in CLUSTER {
        vars.push(Variable::real_output(&format!("c.{n}"), Some(u), d));
    }
    // Outputs depend on the state only (no direct feedthrough from v_cmd); initially, r and c
    // follow from the initial cluster pose, v starts at rest.
    let c0_idx: Vec<usize> = (0..6).map(|k| 8 + k).collect();
    for v in vars.iter_mut() {
        if v.name.starts_with("r.") || v.name.starts_with("c.") {
            v.initial_dependencies = c0_idx.clone();
        }
    }
    let table = VariableTable::new(vars).expect("plant variable table is valid");
    let vr = |n: &str| table.vr_of(n).unwrap_or_else(|| panic!("no variable {n}")) as usize;
    let names = |prefix: &str| -> [usize; 6] {
        let mut a = [0; 6];
        for (k, (n, ..)) in ROBOT.iter().enumerate() {
            a[k] = vr(&format!("{prefix}.{n}"));
        }
        a
    };
    let cnames = |prefix: &str| -> [usize; 6] {
        let mut a = [0; 6];
        for (k, (n, ..)) in CLUSTER.iter().enumerate() {
            a[k] = vr(&format!("{prefix}.{n}"));
        }
        a
    };
    let vrs = Vrs {
        m: [vr("m1"), vr("m2")],
        inertia: [vr("I1"), vr("I2")],
        b: vr("b"),
        b_theta: vr("b_theta"),
        k: vr("K"),
        comp: table.vr_of("friction_compensation").unwrap() as usize,
        c0: cnames("c0"),
        v_cmd: names("v_cmd"),
        r: names("r"),
        v: names("v"),
        c: cnames("c"),
    };
    let info = ModelInfo {
        model_identifier: MODEL_IDENTIFIER.into(),
        model_name: "TwoRoverPlant".into(),
        description: "Two planar rovers (rigid bodies, A_i = diag(m_i, m_i, I_i)) with their inner velocity loops v/v_cmd = K/(s+K); outputs the robot-space pose and the cluster-space variables".into(),
        variables: table,
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 25.0, tolerance: None, step_size: 1e-3 },
        documentation_html: DOC_HTML.into(),
        guid_salt: String::new(),
        variable_step: true,
    };
    PlantInfo { info, vrs }
}

static INFO_CELL: UnloadCell<PlantInfo> = UnloadCell::new(build_info);

fn plant_info() -> &'static PlantInfo {
    INFO_CELL.get(|| unsafe { INFO_CELL.release() })
}

/// The plant's static description (variables, GUID, documentation).
pub fn info() -> &'static ModelInfo {
    &plant_info().info
}

const DOC_HTML: &str = r#"
<h2>Equations</h2>
<p>Robot space <code>r = [x1, y1, theta1, x2, y2, theta2]</code> (paper eq. 1). Each rover is a planar rigid
body <code>A_i v' + b_i v = Gamma_i</code> with <code>A_i = diag(m_i, m_i, I_i)</code> (eqs. 11, 20-22) and
<code>v = r'</code>. The inner velocity loop (eqs. 14-17) applies
<code>Gamma = b_c v + A K (v_cmd - v)</code>, with <code>b_c = b</code> when <code>friction_compensation</code>
is true (the paper's law, giving <code>v/v_cmd = K/(s+K)</code> exactly) and <code>b_c = 0</code> otherwise.
Each channel is therefore</p>
<pre>r' = v,   v' = -a v + K v_cmd,   a = K + (b - b_c)/M   (M = m_i or I_i)</pre>
<p>Over a communication step of length h, with <code>v_cmd</code> held, the FMU advances this exactly:
<code>v(h) = e^{-ah} v0 + K g1 u</code>, <code>r(h) = r0 + g1 v0 + K g2 u</code> with
<code>g1 = (1 - e^{-ah})/a</code>, <code>g2 = (h - g1)/a</code> (evaluated without cancellation near a = 0).
One step of h equals n steps of h/n to rounding.</p>
<p>Cluster variables (eqs. 3-7): <code>xc = (x1+x2)/2</code>, <code>yc = (y1+y2)/2</code>,
<code>theta_c = atan2(y1-y2, x1-x2)</code>, <code>d = |p1 - p2|/2</code> (HALF the distance),
<code>phi_i = theta_i - theta_c</code> wrapped to (-pi, pi]. When the rovers coincide (d below 1e-9 m) the
heading is undefined: the FMU holds the last heading, reports d, and returns fmi2Warning.</p>
<p>The initial pose is given in cluster space (parameters <code>c0.*</code>, default d = 1 m,
theta_c = 0, centred at the origin) and mapped to robot space by the closed-form inverse kinematics.
The rovers start at rest.</p>
"#;

#[derive(Clone)]
pub struct TwoRoverPlant {
    values: crate::fmi::model::Values,
    params: PlantParams,
    state: PlantState,
    coeffs: Option<StepCoefficients>,
    last_theta_c: f64,
}

impl TwoRoverPlant {
    pub fn new() -> Self {
        TwoRoverPlant {
            values: info().variables.start_values(),
            params: PlantParams::default(),
            state: PlantState {
                r: [0.0; 6],
                v: [0.0; 6],
            },
            coeffs: None,
            last_theta_c: 0.0,
        }
    }

    fn read_params(&self) -> PlantParams {
        let v = &plant_info().vrs;
        let x = &self.values.real;
        PlantParams {
            m: [x[v.m[0]], x[v.m[1]]],
            inertia: [x[v.inertia[0]], x[v.inertia[1]]],
            b: x[v.b],
            b_theta: x[v.b_theta],
            k: x[v.k],
            friction_compensation: self.values.boolean[v.comp],
        }
    }

    /// Writes r, v and c; returns a warning text when the formation is singular.
    fn write_outputs(&mut self) -> Option<String> {
        let vrs = &plant_info().vrs;
        for k in 0..6 {
            self.values.real[vrs.r[k]] = self.state.r[k];
            self.values.real[vrs.v[k]] = self.state.v[k];
        }
        let (c, warn) = match cluster::forward(&self.state.r) {
            Ok(c) => {
                self.last_theta_c = c[cluster::idx::THETA_C];
                (c, None)
            }
            Err(KinematicsError::Singular { d }) => {
                let r = &self.state.r;
                let thc = self.last_theta_c;
                let c = [
                    0.5 * (r[0] + r[3]),
                    0.5 * (r[1] + r[4]),
                    thc,
                    d,
                    cluster::wrap_angle(r[2] - thc),
                    cluster::wrap_angle(r[5] - thc),
                ];
                (c, Some(format!("singular formation: the rovers coincide (d = {d:e} m); theta_c held at {thc} rad")))
            }
            Err(e) => (
                self.values_c(),
                Some(format!("cluster variables not updated: {e}")),
            ),
        };
        for k in 0..6 {
            self.values.real[vrs.c[k]] = c[k];
        }
        warn
    }

    fn values_c(&self) -> [f64; 6] {
        let mut c = [0.0; 6];
        for k in 0..6 {
            c[k] = self.values.real[plant_info().vrs.c[k]];
        }
        c
    }
}

impl Default for TwoRoverPlant {
    fn default() -> Self {
        Self::new()
    }
}

impl Model for TwoRoverPlant {
    fn info(&self) -> &ModelInfo {
        info()
    }
    fn values(&self) -> &crate::fmi::model::Values {
        &self.values
    }
    fn values_mut(&mut self) -> &mut crate::fmi::model::Values {
        &mut self.values
    }

    fn initialize(&mut self, _start_time: f64, log: &Logger) -> Result<(), String> {
        let params = self.read_params();
        params.validate()?;
        let mut c0 = [0.0; 6];
        for k in 0..6 {
            c0[k] = self.values.real[plant_info().vrs.c0[k]];
        }
        if c0[cluster::idx::D] < cluster::D_MIN {
            return Err(format!(
                "parameter c0.d = {} m: the initial half-distance must be at least {:e} m (the rovers may not start on top of each other)",
                c0[cluster::idx::D],
                cluster::D_MIN
            ));
        }
        let r0 = cluster::inverse(&c0).map_err(|e| format!("initial pose c0: {e}"))?;
        self.params = params;
        self.state = PlantState { r: r0, v: [0.0; 6] };
        self.coeffs = None;
        self.last_theta_c = c0[cluster::idx::THETA_C];
        if let Some(w) = self.write_outputs() {
            log.warning(&w);
        }
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64, log: &Logger) -> Result<Status, String> {
        let coeffs = match self.coeffs {
            Some(c) if c.h == h => c,
            _ => {
                let c = StepCoefficients::new(&self.params, h);
                self.coeffs = Some(c);
                c
            }
        };
        let mut u = [0.0; 6];
        for k in 0..6 {
            u[k] = self.values.real[plant_info().vrs.v_cmd[k]];
        }
        let next = step_with(&self.params, &coeffs, &self.state, &u);
        if !next.r.iter().chain(next.v.iter()).all(|x| x.is_finite()) {
            return Err(format!(
                "the state left the finite range over a step of {h} s (inputs too large?)"
            ));
        }
        self.state = next;
        Ok(match self.write_outputs() {
            Some(w) => {
                log.warning(&w);
                Status::Warning
            }
            None => Status::Ok,
        })
    }

    fn internal_state(&self) -> Vec<f64> {
        let mut s = Vec::with_capacity(13);
        s.extend_from_slice(&self.state.r);
        s.extend_from_slice(&self.state.v);
        s.push(self.last_theta_c);
        s
    }

    fn set_internal_state(&mut self, s: &[f64]) -> Result<(), String> {
        if s.len() != 13 {
            return Err(format!(
                "plant internal state has 13 values, got {}",
                s.len()
            ));
        }
        self.state.r.copy_from_slice(&s[0..6]);
        self.state.v.copy_from_slice(&s[6..12]);
        self.last_theta_c = s[12];
        // Parameters are part of the values; re-derive them so the restored state is whole.
        self.params = self.read_params();
        self.coeffs = None;
        Ok(())
    }

    fn clone_box(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}

pub struct PlantFactory;

impl ModelFactory for PlantFactory {
    fn name(&self) -> &str {
        "TwoRoverPlant"
    }
    fn try_instantiate(
        &self,
        guid: &str,
        _resources: Option<&Path>,
        _log: &Logger,
    ) -> Option<Result<Box<dyn Model>, String>> {
        (guid == info().guid()).then(|| Ok(Box::new(TwoRoverPlant::new()) as Box<dyn Model>))
    }
}
