//! The three-rover PI's FMU model (`ClusterLpv_PI3`): its variable table and the FMI bridge
//! around [`Pi3ControlLaw`]. The variables connect by name to `ThreeRoverPlant`'s: the
//! controller reads `c_ref.*` (the master's) and `c.*` (the plant's nine cluster outputs) and
//! writes `v_cmd.{x1, y1, theta1, ..., theta3}` (the plant's inputs), as the two-rover PI does
//! with `TwoRoverPlant`. Besides: `v_cmd_cluster.*` (`= J v_cmd = v_cluster`), the wrapped
//! error `e.*` and `out_of_design` (the measured formation is singular). No limits and no
//! anti-windup yet (the two-rover laws' `LimitedLaw` is six-channel).

use super::kind::ControllerKind;
use super::variables::error_variable;
use super::ControllerSpec;
use crate::fmi::model::{Values, Variable, VariableTable};
use crate::fmi::{Logger, Model, ModelInfo, Status};
use crate::lpv::artifact::ControllerData;
use crate::lpv::pi3::{JInv3, Pi3ControlLaw, Pi3Measurement, N3};
use crate::models::vr::{BoolVr, IntVr, RealVr, TableBuilder};
use std::f64::consts::PI;
use std::sync::Arc;

/// The three-rover cluster variables: name, unit, rate unit, start (the plant's default
/// `c0`: the equilateral triangle of side 2 m).
pub(super) const CLUSTER3: [(&str, &str, &str, f64); N3] = [
    ("xc", "m", "m/s", 0.0),
    ("yc", "m", "m/s", 0.0),
    ("theta_c", "rad", "rad/s", 0.0),
    ("p", "m", "m/s", 2.0),
    ("q", "m", "m/s", 2.0),
    ("beta", "rad", "rad/s", PI / 3.0),
    ("phi1", "rad", "rad/s", 0.0),
    ("phi2", "rad", "rad/s", 0.0),
    ("phi3", "rad", "rad/s", 0.0),
];
/// Which of them are angles (their errors are wrapped).
const IS_ANGLE: [bool; N3] = [false, false, true, false, false, true, true, true, true];
/// The robot coordinates (the plant's `v_cmd.*` names) and their rate units.
const ROBOT3: [(&str, &str); N3] = [
    ("x1", "m/s"),
    ("y1", "m/s"),
    ("theta1", "rad/s"),
    ("x2", "m/s"),
    ("y2", "m/s"),
    ("theta2", "rad/s"),
    ("x3", "m/s"),
    ("y3", "m/s"),
    ("theta3", "rad/s"),
];

/// The value references the three-rover model reads and writes.
#[derive(Debug)]
pub(super) struct Vrs3 {
    strict: BoolVr,
    out_of_design_status: IntVr,
    x0: [RealVr; N3],
    c_ref: [RealVr; N3],
    c: [RealVr; N3],
    v_cmd: [RealVr; N3],
    v_cmd_cluster: [RealVr; N3],
    e: [RealVr; N3],
    out_of_design: BoolVr,
}

/// Nine Real variables and their table positions.
fn nine(
    b: &mut TableBuilder,
    mut var: impl FnMut(usize) -> Variable,
) -> ([RealVr; N3], [usize; N3]) {
    let (mut vr, mut at) = ([RealVr(0); N3], [0; N3]);
    for k in 0..N3 {
        at[k] = b.next_position();
        vr[k] = b.real(var(k));
    }
    (vr, at)
}

fn output(mut v: Variable, deps: Vec<usize>, x0: Option<&[usize]>) -> Variable {
    let mut init = deps.clone();
    if let Some(x0) = x0 {
        init.extend_from_slice(x0);
    }
    init.sort();
    v.output_dependencies = deps;
    v.initial_dependencies = init;
    v
}

/// The three-rover PI's variable table: parameters, `x0[1..9]`, inputs, outputs.
pub(super) fn table(kind: &dyn ControllerKind) -> Result<(VariableTable, Vrs3), String> {
    let words = kind.wording();
    let mut b = TableBuilder::default();
    let strict = b.boolean(Variable::boolean_parameter(
        "strict_scheduling",
        false,
        words.strict,
    ));
    let mut st = Variable::integer_parameter("out_of_design_status", 0, words.out_of_design_status);
    st.min = Some(0.0);
    st.max = Some(2.0);
    let out_of_design_status = b.integer(st);
    let (x0, x0_at) = nine(&mut b, |k| {
        let i = k + 1;
        let mut v = Variable::real_parameter(&format!("x0[{i}]"), 0.0, None, &kind.state_text(i));
        if i == 1 {
            v.array_description = Some(kind.states_text());
        }
        v
    });
    let (c_ref, c_ref_at) = nine(&mut b, |k| {
        let (n, u, _, s) = CLUSTER3[k];
        Variable::real_input(
            &format!("c_ref.{n}"),
            s,
            Some(u),
            &format!("reference of cluster variable {n}"),
        )
    });
    let (c, c_at) = nine(&mut b, |k| {
        let (n, u, _, s) = CLUSTER3[k];
        Variable::real_input(
            &format!("c.{n}"),
            s,
            Some(u),
            &format!("measured cluster variable {n} (the plant's c.{n})"),
        )
    });
    let outputs = Outputs3::add(&mut b, words.out_of_design, &c_ref_at, &c_at, &x0_at);
    let table = b
        .build()
        .map_err(|e| format!("three-rover controller variable table: {e}"))?;
    Ok((
        table,
        Vrs3 {
            strict,
            out_of_design_status,
            x0,
            c_ref,
            c,
            v_cmd: outputs.v_cmd,
            v_cmd_cluster: outputs.v_cmd_cluster,
            e: outputs.e,
            out_of_design: outputs.out_of_design,
        },
    ))
}

/// The outputs' value references.
struct Outputs3 {
    v_cmd: [RealVr; N3],
    v_cmd_cluster: [RealVr; N3],
    e: [RealVr; N3],
    out_of_design: BoolVr,
}

impl Outputs3 {
    /// Adds the outputs to the table, with their dependencies on the inputs at the table
    /// positions `c_ref_at`, `c_at` (and initially on the state `x0_at`): the commands on every
    /// input, an error on its two inputs, `out_of_design` (described by `out_of_design_text`)
    /// on the formation's shape.
    fn add(
        b: &mut TableBuilder,
        out_of_design_text: &str,
        c_ref_at: &[usize; N3],
        c_at: &[usize; N3],
        x0_at: &[usize; N3],
    ) -> Self {
        let all: Vec<usize> = c_ref_at.iter().chain(c_at.iter()).copied().collect();
        let (v_cmd, _) = nine(b, |k| {
            let (n, u) = ROBOT3[k];
            let v = Variable::real_output(
                &format!("v_cmd.{n}"),
                Some(u),
                &format!("robot-space velocity command {n} (to the plant's v_cmd.{n})"),
            );
            output(v, all.clone(), Some(x0_at))
        });
        let (v_cmd_cluster, _) = nine(b, |k| {
            let (n, _, u, _) = CLUSTER3[k];
            let v = Variable::real_output(
                &format!("v_cmd_cluster.{n}"),
                Some(u),
                &format!("cluster-space control action J v_cmd = Kp e + Ki q, channel {n}"),
            );
            output(v, all.clone(), Some(x0_at))
        });
        let (e, _) = nine(b, |k| {
            let (n, u, _, _) = CLUSTER3[k];
            let v = error_variable(n, u, IS_ANGLE[k]);
            output(v, vec![c_ref_at[k], c_at[k]], None)
        });
        // the chart is singular by the shape alone (p, q, beta)
        let shape = vec![c_at[3], c_at[4], c_at[5]];
        let out_of_design = b.boolean(output(
            Variable::boolean_output("out_of_design", out_of_design_text),
            shape,
            None,
        ));
        Outputs3 {
            v_cmd,
            v_cmd_cluster,
            e,
            out_of_design,
        }
    }
}

/// The three-rover PI's FMU model.
#[derive(Clone)]
pub struct Pi3Model {
    spec: Arc<ControllerSpec>,
    vrs: Arc<Vrs3>,
    values: Values,
    law: Pi3ControlLaw,
    /// The last regular formation measured and `J^-1` there (applied while the chart is
    /// singular).
    last: Option<([f64; N3], JInv3)>,
    /// The previous step's measurement was singular (one warning per excursion).
    outside: bool,
}

impl Pi3Model {
    pub(super) fn new(spec: Arc<ControllerSpec>, vrs: Arc<Vrs3>) -> Result<Self, String> {
        let ControllerData::Pi3(p) = &spec.artifact.controller else {
            return Err(format!(
                "controller {}: not a three-rover PI artifact (kind 'pi3')",
                spec.info.model_identifier
            ));
        };
        let law = Pi3ControlLaw::new(p.kp, p.ki);
        Ok(Pi3Model {
            values: spec.info.variables.start_values(),
            spec,
            vrs,
            law,
            last: None,
            outside: false,
        })
    }

    fn inputs(&self) -> Result<([f64; N3], [f64; N3]), String> {
        let (v, x) = (&self.vrs, &self.values.real);
        let (mut r, mut c) = ([0.0; N3], [0.0; N3]);
        for (k, (n, ..)) in CLUSTER3.iter().enumerate() {
            r[k] = x[v.c_ref[k]];
            c[k] = x[v.c[k]];
            if !r[k].is_finite() {
                return Err(format!("input c_ref.{n} = {} is not finite", r[k]));
            }
            if !c[k].is_finite() {
                return Err(format!("input c.{n} = {} is not finite", c[k]));
            }
        }
        Ok((r, c))
    }

    /// Measures the inputs; the `J^-1` to apply (the measured one, or the last regular one
    /// while singular) and why the measured chart is singular (if it is).
    fn measure(&mut self) -> Result<(Pi3Measurement, JInv3, Option<String>), String> {
        let (r, c) = self.inputs()?;
        let (m, why) = self.law.measure(&r, &c)?;
        let j_inv = match (&m.chart, &self.last) {
            (Ok((rr, ji)), _) => {
                self.last = Some((*rr, *ji));
                *ji
            }
            (Err(_), Some((_, ji))) => *ji,
            (Err(_), None) => {
                return Err(format!(
                    "{} and no regular formation was measured before",
                    why.unwrap_or_default()
                ))
            }
        };
        Ok((m, j_inv, why))
    }

    fn write_outputs(&mut self, m: &Pi3Measurement, j_inv: &JInv3) -> Result<(), String> {
        let v_cmd = self.law.command(&m.e, j_inv);
        let vcl = self.law.v_cluster(&m.e);
        if !(v_cmd.iter().all(|x| x.is_finite()) && vcl.iter().all(|x| x.is_finite())) {
            return Err("the controller output is not finite".into());
        }
        let (vrs, x) = (&self.vrs, &mut self.values.real);
        for k in 0..N3 {
            x[vrs.v_cmd[k]] = v_cmd[k];
            x[vrs.v_cmd_cluster[k]] = vcl[k];
            x[vrs.e[k]] = m.e[k];
        }
        self.values.boolean[vrs.out_of_design] = m.chart.is_err();
        Ok(())
    }

    fn strict(&self) -> bool {
        self.values.boolean[self.vrs.strict]
    }
}

impl Model for Pi3Model {
    fn info(&self) -> &ModelInfo {
        &self.spec.info
    }
    fn values(&self) -> &Values {
        &self.values
    }
    fn values_mut(&mut self) -> &mut Values {
        &mut self.values
    }

    fn initialize(&mut self, _start_time: f64, _log: &Logger) -> Result<(), String> {
        let x0: Vec<f64> = self.vrs.x0.iter().map(|&k| self.values.real[k]).collect();
        self.law
            .set_state(&x0)
            .map_err(|e| format!("parameters x0: {e}"))?;
        let st = self.values.integer[self.vrs.out_of_design_status];
        if !(0..=2).contains(&st) {
            return Err(format!(
                "parameter out_of_design_status = {st} must be 0 (OK), 1 (Warning) or 2 (Discard)"
            ));
        }
        self.last = None;
        self.outside = false;
        let (m, j_inv, _) = self
            .measure()
            .map_err(|e| format!("at initialisation the measured formation is singular: {e}"))?;
        self.write_outputs(&m, &j_inv)
    }

    fn update_outputs(&mut self, _log: &Logger) -> Result<(), String> {
        let (m, j_inv, _) = self.measure()?;
        self.write_outputs(&m, &j_inv)
    }

    fn do_step(&mut self, t: f64, h: f64, log: &Logger) -> Result<Status, String> {
        let last = self.last;
        let (m, j_inv, why) = self.measure()?;
        let mut status = Status::Ok;
        if let Some(why) = &why {
            if self.strict() {
                self.last = last;
                return Err(format!("t = {t:.6}: {why} (strict_scheduling)"));
            }
            if !self.outside {
                log.warning(&format!(
                    "t = {t:.6}: {why}; the PI applies J^-1 of the last regular formation until it returns"
                ));
                status = match self.values.integer[self.vrs.out_of_design_status] {
                    1 => Status::Warning,
                    2 => Status::Discard,
                    _ => Status::Ok,
                };
                if status == Status::Discard {
                    return Ok(Status::Discard);
                }
            }
        }
        self.law.step(&m.e, h)?;
        if let Err(err) = self.write_outputs(&m, &j_inv) {
            self.law.undo_step();
            self.last = last;
            let _ = self.write_outputs(&m, &j_inv);
            return Err(err);
        }
        self.outside = why.is_some();
        Ok(status)
    }

    /// `[q (9), the last regular formation r (9, zeros if none), 1 if there is one, outside]`.
    fn internal_state(&self) -> Vec<f64> {
        let mut s = self.law.state().to_vec();
        match &self.last {
            Some((r, _)) => {
                s.extend_from_slice(r);
                s.push(1.0);
            }
            None => {
                s.extend_from_slice(&[0.0; N3]);
                s.push(0.0);
            }
        }
        s.push(if self.outside { 1.0 } else { 0.0 });
        s
    }

    fn set_internal_state(&mut self, s: &[f64]) -> Result<(), String> {
        let n = 2 * N3 + 2;
        if s.len() != n {
            return Err(format!(
                "three-rover controller state has {n} values ({N3} integrator states, {N3} of the last regular formation, 2 flags), got {}",
                s.len()
            ));
        }
        self.law.set_state(&s[..N3])?;
        self.last = if s[2 * N3] != 0.0 {
            let mut r = [0.0; N3];
            r.copy_from_slice(&s[N3..2 * N3]);
            let ji = crate::lpv::pi3::j_inverse_at(&r)
                .map_err(|e| format!("the saved last regular formation: {e}"))?;
            Some((r, ji))
        } else {
            None
        };
        self.outside = s[2 * N3 + 1] != 0.0;
        Ok(())
    }

    fn clone_box(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
