//! The controller FMU's model: the FMI bridge around one run-time control law.

use super::*;
use crate::lpv::antiwindup::Compensation;
use crate::lpv::saturation::{Allocation, Limits};

/// The controller FMU's model: the variables and the policy (strict scheduling, warnings,
/// `out_of_design`) around one run-time [`ControlLaw`], built once per instance.
pub struct ControllerModel {
    spec: Arc<ControllerSpec>,
    /// The spec's two-rover value references.
    vrs: Arc<Vrs>,
    values: Values,
    /// The artifact's law with the rovers' limits ([`LimitedLaw`]; none until initialised).
    law: LimitedLaw,
    /// The inputs of the last measurement, read in place (a struct of 18 values returned
    /// through a `Result` was copied three times per step).
    inputs: Inputs,
    /// The measurement of the current inputs, if it is still valid: taken when the instance
    /// refreshes the outputs (a get after a set) and reused by the step that follows, so each
    /// communication step measures once ([`Self::counts`]).
    measurement: Option<Measurement>,
    measurements: u64,
    /// The previous step's measurement was outside the box (one warning per excursion).
    outside: bool,
}

impl Clone for ControllerModel {
    fn clone(&self) -> Self {
        ControllerModel {
            spec: self.spec.clone(),
            vrs: self.vrs.clone(),
            values: self.values.clone(),
            law: self.law.clone(),
            inputs: self.inputs,
            measurement: self.measurement,
            measurements: self.measurements,
            outside: self.outside,
        }
    }
}

/// How much work a controller instance did: measurements of its inputs, and the law's
/// evaluations of its matrices and discretisations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Counts {
    pub measurements: u64,
    pub law: LawCounts,
}

impl ControllerModel {
    pub fn new(spec: Arc<ControllerSpec>) -> Result<Self, String> {
        let law = law::limited_law_for(&spec.artifact)?;
        let Layout::Two(vrs) = &spec.layout else {
            return Err(format!(
                "controller {}: a three-rover artifact has no two-rover model (Pi3Model)",
                spec.info.model_identifier
            ));
        };
        Ok(ControllerModel {
            vrs: vrs.clone(),
            values: spec.info.variables.start_values(),
            spec,
            law,
            inputs: Inputs {
                r: [0.0; 6],
                c: [0.0; 6],
                v: [0.0; 6],
            },
            measurement: None,
            measurements: 0,
            outside: false,
        })
    }

    pub fn counts(&self) -> Counts {
        Counts {
            measurements: self.measurements,
            law: self.law.counts(),
        }
    }

    /// Reads and checks the inputs into `self.inputs` (the robot velocities only for a
    /// rotating-frame law; zeros otherwise).
    fn read_inputs(&mut self) -> Result<(), String> {
        let (v, x, inp) = (&self.vrs, &self.values.real, &mut self.inputs);
        for (k, (n, ..)) in CLUSTER.iter().enumerate() {
            inp.r[k] = x[v.c_ref[k]];
            inp.c[k] = x[v.c[k]];
            if !inp.r[k].is_finite() {
                return Err(format!("input c_ref.{n} = {} is not finite", inp.r[k]));
            }
            if !inp.c[k].is_finite() {
                return Err(format!("input c.{n} = {} is not finite", inp.c[k]));
            }
        }
        if let Some(idx) = &v.v {
            for k in 0..6 {
                inp.v[k] = x[idx[k]];
                if !inp.v[k].is_finite() {
                    return Err(format!(
                        "input v.{} = {} is not finite",
                        ROBOT[k].0, inp.v[k]
                    ));
                }
            }
        }
        Ok(())
    }

    /// Reads and checks the inputs and lets the law measure (it re-evaluates its matrices if
    /// `rho` moved).
    fn measure(&mut self) -> Result<Measurement, String> {
        self.read_inputs()?;
        let tol = self.values.real[self.vrs.box_tolerance];
        self.measurements += 1;
        self.law.measure(&self.inputs, tol)
    }

    /// Writes every output from a measurement and the law's current state.
    fn write_outputs(&mut self, m: &Measurement) -> Result<(), String> {
        let a = self.law.allocated(m);
        let v_cmd = a.u;
        let vcl = m.j.apply(&v_cmd);
        if !(v_cmd.iter().all(|x| x.is_finite()) && vcl.iter().all(|x| x.is_finite())) {
            return Err("the controller output is not finite".into());
        }
        let vrs = &self.vrs;
        let x = &mut self.values.real;
        for k in 0..6 {
            x[vrs.v_cmd[k]] = v_cmd[k];
            x[vrs.v_cmd_cluster[k]] = vcl[k];
            x[vrs.e[k]] = m.e[k];
        }
        x[vrs.rho_d] = m.schedule.d;
        x[vrs.rho_second] = m.schedule.rho2;
        x[vrs.scale_shape] = a.alpha_shape;
        x[vrs.scale_pose] = a.alpha_pose;
        self.values.boolean[vrs.out_of_design] = m.schedule.outside;
        Ok(())
    }

    /// Measures the current inputs, writes every output and keeps the measurement.
    fn evaluate(&mut self) -> Result<Measurement, String> {
        self.measurement = None;
        let m = self.measure()?;
        self.write_outputs(&m)?;
        self.measurement = Some(m);
        Ok(m)
    }

    fn strict(&self) -> bool {
        self.values.boolean[self.vrs.strict]
    }

    /// What a step returns when the measurement leaves the box (`out_of_design_status`).
    fn out_of_design_status(&self) -> Status {
        match self.values.integer[self.vrs.out_of_design_status] {
            1 => Status::Warning,
            2 => Status::Discard,
            _ => Status::Ok,
        }
    }

    /// Checks `rho_tolerance` and gives it to the law (at initialisation and after a restore).
    fn apply_rho_tolerance(&mut self) -> Result<(), String> {
        if let Some(k) = self.vrs.tolerance {
            let tol = self.values.real[k];
            if !(0.0..=0.1).contains(&tol) {
                return Err(format!(
                    "parameter rho_tolerance = {tol} must be in [0, 0.1]"
                ));
            }
            self.law.set_rho_tolerance(tol);
        }
        Ok(())
    }

    /// Checks the parameters the law's limits, allocation and compensation come from, and
    /// configures the law with them (at initialisation and after a restore).
    fn apply_settings(&mut self) -> Result<(), String> {
        let vrs = &self.vrs;
        let bt = self.values.real[vrs.box_tolerance];
        if !(0.0..=1.0).contains(&bt) {
            return Err(format!("parameter box_tolerance = {bt} must be in [0, 1]"));
        }
        let r = |k: usize| self.values.real[vrs.limits[k]];
        let limits = Limits {
            v_translation: r(0),
            v_rotation: r(1),
            a_translation: r(2),
            a_rotation: r(3),
        }
        .validated()?;
        let allocation = Allocation::from_code(self.values.integer[vrs.allocation])?;
        let compensation = Compensation::from_code(
            self.values.integer[vrs.anti_windup],
            self.law.has_designed_compensator(),
        )?;
        let st = self.values.integer[vrs.out_of_design_status];
        if !(0..=2).contains(&st) {
            return Err(format!(
                "parameter out_of_design_status = {st} must be 0 (OK), 1 (Warning) or 2 (Discard)"
            ));
        }
        self.law.configure(limits, allocation, compensation);
        Ok(())
    }

    fn outside_message(&self, s: &Schedule) -> String {
        let b = self.law.scheduling_box();
        let (name, unit) = self.law.second_scheduling_value();
        let (c_d, rho2) = s.measured;
        format!(
            "measured rho = (d = {c_d:.6} m, {name} = {rho2:.6} {unit}) is outside the box the design's guarantee covers (d in [{}, {}] m, {name} in [{:.4}, {:.4}] {unit})",
            b.d_min, b.d_max, b.rho2_min, b.rho2_max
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
        // the instance sets a variable: the measurement no longer matches the inputs
        self.measurement = None;
        &mut self.values
    }

    fn initialize(&mut self, _start_time: f64, log: &Logger) -> Result<(), String> {
        let x0: Vec<f64> = self.vrs.x0.iter().map(|&k| self.values.real[k]).collect();
        self.apply_rho_tolerance()?;
        self.law
            .set_state(&x0)
            .map_err(|e| format!("parameters x0: {e}"))?;
        self.apply_settings()?;
        self.outside = false;
        let s = self.evaluate()?.schedule;
        if s.outside {
            let msg = self.outside_message(&s);
            if self.strict() {
                return Err(format!("{msg} (strict_scheduling)"));
            }
            log.warning(&format!(
                "at initialisation: {msg}; clamped to (d = {}, {} = {})",
                s.d,
                self.law.second_scheduling_value().0,
                s.rho2
            ));
            self.outside = true;
        }
        Ok(())
    }

    fn update_outputs(&mut self, _log: &Logger) -> Result<(), String> {
        self.evaluate().map(|_| ())
    }

    /// Measures the new inputs for the step without writing the outputs: the step writes them.
    fn prepare_step(&mut self, _log: &Logger) -> Result<(), String> {
        self.measurement = None;
        let m = self.measure()?;
        self.measurement = Some(m);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &Logger) -> Result<Status, String> {
        // After new inputs the instance calls prepare_step (or a get refreshed the outputs), so
        // the kept measurement is that of the current inputs; measured here only if none is
        // kept (after an FMU-state restore). Nothing below changes the state until the step is known good.
        let m = match self.measurement {
            Some(m) => m,
            None => self.evaluate()?,
        };
        let s = m.schedule;
        let mut status = Status::Ok;
        if s.outside {
            let msg = self.outside_message(&s);
            if self.strict() {
                return Err(format!("{msg} (strict_scheduling)"));
            }
            if !self.outside {
                log.warning(&format!("t = {t:.6}: {msg}; scheduling clamped to (d = {:.6}, {} = {:.6}) until it returns", s.d, self.law.second_scheduling_value().0, s.rho2));
                status = self.out_of_design_status();
                if status == Status::Discard {
                    // the step is not taken: the values stay at its start
                    return Ok(Status::Discard);
                }
            }
        }
        self.law.step(&m, h)?;
        // Outputs at t + h, with the inputs still those of the step (the importer's next
        // set refreshes them): only the state moved, so the measurement is reused.
        if let Err(err) = self.write_outputs(&m) {
            self.law.undo_step();
            let _ = self.write_outputs(&m);
            return Err(err);
        }
        self.outside = s.outside;
        Ok(status)
    }

    /// `[law state, law memory, outside flag]`.
    fn internal_state(&self) -> Vec<f64> {
        let mut s = self.law.state();
        s.extend(self.law.memory());
        s.push(if self.outside { 1.0 } else { 0.0 });
        s
    }

    fn set_internal_state(&mut self, s: &[f64]) -> Result<(), String> {
        let (nx, nm) = (self.law.state().len(), self.law.memory().len());
        if s.len() != nx + nm + 1 {
            return Err(format!(
                "controller state has {} values ({nx} states, {nm} of schedule memory, 1 flag), got {}",
                nx + nm + 1,
                s.len()
            ));
        }
        // the state is swapped, not the law; its matrices are re-evaluated at the saved rho
        self.law.set_state(&s[..nx])?;
        self.law.set_memory(&s[nx..nx + nm])?;
        self.measurement = None;
        self.outside = s[nx + nm] != 0.0;
        Ok(())
    }

    /// The limits, allocation, compensation and `rho_tolerance` are set from the parameters at
    /// initialisation; a state read back into another instance (one with other parameters,
    /// or not yet initialised) takes them from the restored values instead, and its last
    /// command must fit the restored limits.
    fn restored(&mut self, initialized: bool) -> Result<(), String> {
        if initialized {
            self.apply_rho_tolerance()?;
            self.apply_settings()?;
            self.law.check_memory()?;
        }
        Ok(())
    }

    fn clone_box(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
