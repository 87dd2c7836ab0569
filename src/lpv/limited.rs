//! A control law that knows the rovers' limits: any [`ControlLaw`] wrapped with the allocation
//! of [`super::saturation`] and the compensation of [`super::antiwindup`]. With no limit set it
//! passes everything through unchanged, bit for bit.

use super::antiwindup::{AwGain, Compensation, Deviation};
use super::artifact::SchedulingBox;
use super::law::{ControlLaw, Inputs, LawCounts, Measurement};
use super::saturation::{allocate, Allocated, Allocation, Limits};
use crate::cluster::{wrap_angle, CLUSTER_IS_ANGLE};

/// The command applied during the last step and the step's length.
type Last = Option<([f64; 6], f64)>;

/// The wrapped law and what it needs to make its command fit and not wind up.
pub struct LimitedLaw {
    inner: Box<dyn ControlLaw>,
    limits: Limits,
    allocation: Allocation,
    compensation: Compensation,
    /// The designed compensator's gain (artifacts synthesised with limits).
    gain: Option<AwGain>,
    /// The inner loop's bandwidth `K` of the plant copy (1/s).
    k_inner: f64,
    xi: Deviation,
    /// The command applied during the last step and the step's length (acceleration limits).
    last: Last,
    /// What [`ControlLaw::undo_step`] restores.
    undo: Option<(Deviation, Last)>,
}

impl Clone for LimitedLaw {
    fn clone(&self) -> Self {
        LimitedLaw {
            inner: self.inner.clone_law(),
            limits: self.limits,
            allocation: self.allocation,
            compensation: self.compensation,
            gain: self.gain.clone(),
            k_inner: self.k_inner,
            xi: self.xi,
            last: self.last,
            undo: self.undo,
        }
    }
}

impl LimitedLaw {
    /// `inner` without limits (set them with [`Self::configure`]); `gain` the designed
    /// compensator if the artifact has one, `k_inner` the plant copy's inner-loop bandwidth.
    pub fn new(inner: Box<dyn ControlLaw>, gain: Option<AwGain>, k_inner: f64) -> Self {
        LimitedLaw {
            inner,
            limits: Limits::NONE,
            allocation: Allocation::Priority,
            compensation: Compensation::None,
            gain,
            k_inner,
            xi: Deviation::default(),
            last: None,
            undo: None,
        }
    }

    pub fn has_designed_compensator(&self) -> bool {
        self.gain.is_some()
    }

    /// Sets the limits, the allocation and the compensation (before the first step).
    pub fn configure(
        &mut self,
        limits: Limits,
        allocation: Allocation,
        compensation: Compensation,
    ) {
        self.limits = limits;
        self.allocation = allocation;
        self.compensation = if compensation == Compensation::ModelRecovery && self.gain.is_none() {
            Compensation::BackCalculation
        } else {
            compensation
        };
    }

    /// The restored memory fits the limits now set: the last command (where the acceleration
    /// limits start from) inside the speed box. A command outside it was not made by this law
    /// under these limits, and the box of the next step would be empty.
    pub fn check_memory(&self) -> Result<(), String> {
        if let Some((u, _)) = &self.last {
            let speed = self.limits.feasible(None);
            if let Some(k) = (0..6).find(|&k| !(speed.lo[k]..=speed.hi[k]).contains(&u[k])) {
                return Err(format!(
                    "the last command in the controller memory, channel {} = {}, is outside the speed limit {} of this instance",
                    k + 1,
                    u[k],
                    speed.hi[k]
                ));
            }
        }
        Ok(())
    }

    fn active(&self) -> bool {
        !self.limits.is_none()
    }

    /// The command the law wants (its own, plus the compensator's feedback) made to fit.
    pub fn allocated(&self, m: &Measurement) -> Allocated {
        let mut u_d = self.inner.command(m);
        if !self.active() {
            return Allocated {
                u: u_d,
                alpha_shape: 1.0,
                alpha_pose: 1.0,
            };
        }
        if let (Compensation::ModelRecovery, Some(g)) = (self.compensation, &self.gain) {
            if !self.xi.is_zero() {
                let v = g.feedback(&self.xi, m.plant_j.sin_cos());
                for k in 0..6 {
                    u_d[k] += v[k];
                }
            }
        }
        // the speed limits: allocated from the origin, each part along its direction
        let speed = self.limits.feasible(None);
        let a = allocate(&u_d, &m.plant_j, &speed, &[0.0; 6], self.allocation);
        // the acceleration limits: from the command applied during the last step towards that
        // one, as far as they allow (both ends inside the speed box, so the whole way is).
        // Before the first step no step length is known to bound the change by: the command is
        // zero, what rovers at rest hold (the plant's default start).
        if !self.limits.limits_acceleration() {
            return a;
        }
        match self.last {
            None => Allocated {
                u: [0.0; 6],
                alpha_shape: 0.0,
                alpha_pose: 0.0,
            },
            Some((last, h)) => {
                let rate = self.limits.feasible(Some((&last, h)));
                let mut delta = [0.0; 6];
                for k in 0..6 {
                    delta[k] = a.u[k] - last[k];
                }
                let beta = rate.max_fraction(&last, &delta);
                let mut u = [0.0; 6];
                for k in 0..6 {
                    u[k] = last[k] + beta * delta[k];
                }
                Allocated {
                    u: rate.clamp(&u),
                    alpha_shape: a.alpha_shape * beta,
                    alpha_pose: a.alpha_pose * beta,
                }
            }
        }
    }

    /// The deviation of the plant from the unconstrained loop (zero without limits).
    pub fn deviation(&self) -> &Deviation {
        &self.xi
    }
}

impl ControlLaw for LimitedLaw {
    fn second_scheduling_value(&self) -> (&'static str, &'static str) {
        self.inner.second_scheduling_value()
    }

    fn scheduling_box(&self) -> &SchedulingBox {
        self.inner.scheduling_box()
    }

    fn measure(&mut self, inputs: &Inputs, box_tolerance: f64) -> Result<Measurement, String> {
        self.inner.measure(inputs, box_tolerance)
    }

    fn command(&self, m: &Measurement) -> [f64; 6] {
        self.allocated(m).u
    }

    fn step(&mut self, m: &Measurement, h: f64) -> Result<(), String> {
        if !self.active() {
            return self.inner.step(m, h);
        }
        let u = self.allocated(m).u;
        let u_c = self.inner.command(m);
        let mut du = [0.0; 6];
        for k in 0..6 {
            du[k] = u[k] - u_c[k];
        }
        self.undo = Some((self.xi, self.last));
        match self.compensation {
            Compensation::None => self.inner.step(m, h)?,
            Compensation::BackCalculation => {
                self.inner.step(m, h)?;
                let gain = (h / self.inner.tracking_time()).min(1.0);
                self.inner.back_calculate(m, &du, gain);
            }
            Compensation::ModelRecovery => {
                // the controller sees the output of the unconstrained plant: e + xi_c
                let mut m2 = *m;
                for k in 0..6 {
                    m2.e[k] += self.xi.c[k];
                    if CLUSTER_IS_ANGLE[k] {
                        m2.e[k] = wrap_angle(m2.e[k]); // as every error the controller sees
                    }
                }
                self.inner.step(&m2, h)?;
                self.xi.step(&m.plant_j, &du, self.k_inner, h);
                if !self.xi.values().iter().all(|x| x.is_finite()) {
                    self.inner.undo_step();
                    self.xi = self.undo.take().map(|u| u.0).unwrap_or_default();
                    return Err("the anti-windup deviation left the finite range".into());
                }
            }
        }
        self.last = Some((u, h));
        Ok(())
    }

    fn undo_step(&mut self) {
        self.inner.undo_step();
        if let Some((xi, last)) = self.undo.take() {
            self.xi = xi;
            self.last = last;
        }
    }

    fn back_calculate(&mut self, m: &Measurement, du: &[f64; 6], gain: f64) {
        self.inner.back_calculate(m, du, gain);
    }

    fn tracking_time(&self) -> f64 {
        self.inner.tracking_time()
    }

    fn state(&self) -> Vec<f64> {
        self.inner.state()
    }

    /// Sets the law's state; the deviation and the last command start afresh (an FMU-state
    /// restore then sets them through [`Self::set_memory`]).
    fn set_state(&mut self, x: &[f64]) -> Result<(), String> {
        self.inner.set_state(x)?;
        self.xi = Deviation::default();
        self.last = None;
        self.undo = None;
        Ok(())
    }

    /// `[inner memory, xi (12), last command (6), its step length]` (NaN for no last command).
    fn memory(&self) -> Vec<f64> {
        let mut m = self.inner.memory();
        m.extend_from_slice(&self.xi.values());
        match self.last {
            Some((u, h)) => {
                m.extend_from_slice(&u);
                m.push(h);
            }
            None => m.extend_from_slice(&[f64::NAN; 7]),
        }
        m
    }

    fn set_memory(&mut self, m: &[f64]) -> Result<(), String> {
        let ni = self.inner.memory().len();
        if m.len() != ni + 19 {
            return Err(format!(
                "controller memory has {} values ({ni} of the law, 12 of the anti-windup deviation, 7 of the last command), got {}",
                ni + 19,
                m.len()
            ));
        }
        self.inner.set_memory(&m[..ni])?;
        self.xi = Deviation::from_values(&m[ni..ni + 12])?;
        let (u, h) = (&m[ni + 12..ni + 18], m[ni + 18]);
        self.last = if h.is_nan() && u.iter().all(|x| x.is_nan()) {
            None
        } else if h.is_finite() && h > 0.0 && u.iter().all(|x| x.is_finite()) {
            let mut a = [0.0; 6];
            a.copy_from_slice(u);
            Some((a, h))
        } else {
            return Err("the last command in the controller memory must be finite with a positive step, or all NaN".into());
        };
        self.undo = None;
        Ok(())
    }

    fn set_rho_tolerance(&mut self, tolerance: f64) {
        self.inner.set_rho_tolerance(tolerance);
    }

    fn counts(&self) -> LawCounts {
        self.inner.counts()
    }

    fn clone_law(&self) -> Box<dyn ControlLaw> {
        Box::new(self.clone())
    }
}
