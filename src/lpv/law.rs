//! The run-time control laws behind one seam, [`ControlLaw`]: what a controller FMU runs at
//! every communication step, and nothing of FMI. A law measures (schedules on the design box
//! and computes the error and the Jacobian once), gives the world-frame robot command for its
//! state, and advances its state over a step with the error held. Each kind of controller is one
//! implementation: [`LpvLaw`] (the gridded LPV controller, world or rotating frame: the frame is
//! handled here and nowhere else) and [`PiControlLaw`] (the paper's cluster-space PI).
//! [`law_for`] builds the one an artifact describes; a new controller type is one more
//! implementation and one more artifact variant, and its FMU interface one companion
//! implementation in the models layer (docs/conventions.md, 'Adding a controller kind').

use super::artifact::{Artifact, ControllerData, SchedulingBox};
use super::augmented::Frame;
use super::pi::PiLaw;
use super::rotating;
use super::sampled::{SampledLpv, DEFAULT_RHO_TOLERANCE};
use crate::cluster;
use nalgebra::Vector6;
use std::f64::consts::PI;

/// `J^-1` of the PI (and the heading-rate measurement) is evaluated at `d` floored to this (m):
/// a collapsed formation must not make the measurement fail.
pub const PI_D_MIN: f64 = 1e-3;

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

/// The heading clamped into `[lo, hi]` (angles wrap), and how far outside it was.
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
    let (t, t_out) = clamp_heading(theta_c, b.rho2_min, b.rho2_max);
    let t_side = (b.rho2_max - b.rho2_min).max(0.0);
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
    let w = omega.clamp(b.rho2_min, b.rho2_max);
    let w_side = (b.rho2_max - b.rho2_min).max(0.0);
    Schedule {
        d: dd,
        rho2: w,
        outside: d_out || (w - omega).abs() > tol * w_side,
        measured: (d, omega),
    }
}

/// What a controller reads at a communication point (cluster order for `r` and `c`, robot
/// order for `v`, the robot velocities, which only a rotating-frame law uses).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    pub r: [f64; 6],
    pub c: [f64; 6],
    pub v: [f64; 6],
}

/// Everything the outputs and the step need from one set of inputs, computed once
/// ([`ControlLaw::measure`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    pub schedule: Schedule,
    /// The wrapped cluster error `r - c`.
    pub e: [f64; 6],
    /// `J` at the heading in use (for the cluster-space command; the PI's `J^-1` too).
    pub j: cluster::Jacobian,
    /// `J` of the measured formation (`d` floored to [`PI_D_MIN`]): the plant's kinematics,
    /// for the allocation and the anti-windup's plant copy ([`super::limited`]).
    pub plant_j: cluster::Jacobian,
}

/// How much work a law did (for the tests that count it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LawCounts {
    /// Evaluations of the scheduled matrices (`K(rho)`).
    pub evaluations: u64,
    /// Discretisations over a step (matrix exponentials `Phi, Gamma` formed, per subsystem).
    pub discretisations: u64,
    /// Subsystem steps taken by the exponential's action on the state, without forming the
    /// discrete matrices (the first step after `K(rho)` changed).
    pub actions: u64,
}

/// One run-time control law. Errors are one-line messages naming the value and the reason.
pub trait ControlLaw: Send {
    /// `(d, theta_c)` or `(d, omega)`: the second scheduling value's name and unit.
    fn second_scheduling_value(&self) -> (&'static str, &'static str);
    /// The box the guarantee covers.
    fn scheduling_box(&self) -> &SchedulingBox;
    /// Checks nothing about finiteness (the caller has): schedules on the design box with
    /// tolerance `box_tolerance` (re-evaluating the law's matrices if `rho` moved), computes
    /// the error and the Jacobian.
    fn measure(&mut self, inputs: &Inputs, box_tolerance: f64) -> Result<Measurement, String>;
    /// The world-frame robot command of the current state for that measurement.
    fn command(&self, m: &Measurement) -> [f64; 6];
    /// Advances the state over `h` with the measurement's error held. On `Err` the state is
    /// unchanged.
    fn step(&mut self, m: &Measurement, h: f64) -> Result<(), String>;
    /// Takes back the last [`Self::step`].
    fn undo_step(&mut self);
    /// Back-calculation after a step ([`super::antiwindup`]): the command applied during it
    /// differed from the law's by `du` (world frame); move the state so that the law's command
    /// approaches the applied one, by the fraction `gain = h / T_t`. Not undone by
    /// [`Self::undo_step`] (the wrapper keeps the state to undo it).
    fn back_calculate(&mut self, m: &Measurement, du: &[f64; 6], gain: f64);
    /// The tracking time `T_t` of [`Self::back_calculate`] (s).
    fn tracking_time(&self) -> f64;
    fn state(&self) -> Vec<f64>;
    /// Sets the state and forgets the scheduled matrices (the next measurement re-evaluates
    /// them, as a fresh law would): the FMU-state restore swaps the state, not the law.
    fn set_state(&mut self, x: &[f64]) -> Result<(), String>;
    /// What decides the next steps besides [`Self::state`] (the scheduled point, the steps
    /// taken with the current matrices), so that an FMU state restored in another instance
    /// continues bit for bit; fixed length per law (none for the PI).
    fn memory(&self) -> Vec<f64> {
        Vec::new()
    }
    /// Takes back [`Self::memory`] (after [`Self::set_state`]).
    fn set_memory(&mut self, m: &[f64]) -> Result<(), String> {
        if m.is_empty() {
            Ok(())
        } else {
            Err(format!(
                "this law keeps no schedule memory, got {} values",
                m.len()
            ))
        }
    }
    /// The relative change of `rho` below which the matrices are kept (LPV only).
    fn set_rho_tolerance(&mut self, _tolerance: f64) {}
    fn counts(&self) -> LawCounts {
        LawCounts::default()
    }
    fn clone_law(&self) -> Box<dyn ControlLaw>;
}

/// The law an artifact describes, wrapped with what makes its command fit the rovers' limits
/// ([`super::limited::LimitedLaw`]; no limit until it is configured).
pub fn limited_law_for(artifact: &Artifact) -> Result<super::limited::LimitedLaw, String> {
    let (gain, k_inner) = match &artifact.controller {
        ControllerData::Lpv(l) => (
            l.anti_windup.as_ref().map(|aw| super::antiwindup::AwGain {
                k: aw.gain.clone(),
                rotating: l.model.frame == Frame::Rotating,
            }),
            l.model.k,
        ),
        // the plant's default inner loop; the PI has no designed compensator
        ControllerData::Pi(_) => (None, 20.0),
        ControllerData::Pi3(_) => return Err(THREE_ROVER.into()),
    };
    Ok(super::limited::LimitedLaw::new(
        law_for(artifact)?,
        gain,
        k_inner,
    ))
}

/// The law an artifact describes.
pub fn law_for(artifact: &Artifact) -> Result<Box<dyn ControlLaw>, String> {
    Ok(match &artifact.controller {
        ControllerData::Lpv(l) => Box::new(LpvLaw {
            k: SampledLpv::new(l.controller()?, DEFAULT_RHO_TOLERANCE),
            sbox: l.scheduling_box,
            rotating: l.model.frame == Frame::Rotating,
        }),
        ControllerData::Pi(p) => Box::new(PiControlLaw {
            pi: PiLaw::new(p.kp, p.ki),
            sbox: PI_BOX,
            old_q: None,
        }),
        ControllerData::Pi3(_) => return Err(THREE_ROVER.into()),
    })
}

/// Why a three-rover artifact has no six-channel law: its law is [`super::pi3::Pi3ControlLaw`].
const THREE_ROVER: &str = "controller kind 'pi3' is the three-rover PI (nine cluster channels): it has no two-rover law; its run-time law is lpv::pi3::Pi3ControlLaw";

/// The PI's "box": any heading, `d >= PI_D_MIN`.
pub const PI_BOX: SchedulingBox = SchedulingBox {
    d_min: PI_D_MIN,
    d_max: f64::INFINITY,
    rho2_min: -PI,
    rho2_max: PI,
};

/// The gridded LPV controller sampled with exact ZOH steps ([`SampledLpv`]); in a rotating
/// frame it schedules on the measured heading rate and turns the error by `-theta_c` in and
/// the command by `+theta_c` out.
#[derive(Debug, Clone)]
pub struct LpvLaw {
    k: SampledLpv,
    sbox: SchedulingBox,
    rotating: bool,
}

impl LpvLaw {
    pub fn sampled(&self) -> &SampledLpv {
        &self.k
    }
}

impl ControlLaw for LpvLaw {
    fn second_scheduling_value(&self) -> (&'static str, &'static str) {
        if self.rotating {
            ("omega", "rad/s")
        } else {
            ("theta_c", "rad")
        }
    }

    fn scheduling_box(&self) -> &SchedulingBox {
        &self.sbox
    }

    fn measure(&mut self, inp: &Inputs, box_tolerance: f64) -> Result<Measurement, String> {
        let (d, theta_c) = (inp.c[cluster::idx::D], inp.c[cluster::idx::THETA_C]);
        let schedule = if self.rotating {
            // one sin/cos of the measured heading for the heading rate, the Jacobian and both
            // rotations
            let jm = cluster::Jacobian::at(d.max(PI_D_MIN), theta_c)
                .map_err(|e| format!("the heading rate cannot be measured: {e}"))?;
            let w = rotating::heading_rate_of(&jm, &inp.v);
            let schedule = schedule_rate(&self.sbox, d, w, box_tolerance);
            (
                schedule,
                jm.with_d(schedule.d).map_err(|e| e.to_string())?,
                jm,
            )
        } else {
            let schedule = schedule(&self.sbox, d, theta_c, box_tolerance);
            // the Jacobian at the heading the law uses: the scheduled one
            let j = cluster::Jacobian::at(schedule.d, schedule.rho2).map_err(|e| e.to_string())?;
            let jm = if schedule.d == d && schedule.rho2 == theta_c {
                j
            } else {
                cluster::Jacobian::at(d.max(PI_D_MIN), theta_c).map_err(|e| e.to_string())?
            };
            (schedule, j, jm)
        };
        let (schedule, j, plant_j) = schedule;
        self.k
            .schedule(schedule.d, schedule.rho2)
            .map_err(|e| e.to_string())?;
        let e = cluster::cluster_error(&inp.r, &inp.c);
        Ok(Measurement {
            schedule,
            e,
            j,
            plant_j,
        })
    }

    fn command(&self, m: &Measurement) -> [f64; 6] {
        let mut v_cmd = [0.0; 6];
        self.k.output(&mut v_cmd);
        if self.rotating {
            v_cmd = rotating::command_to_world(&v_cmd, m.j.sin_cos());
        }
        v_cmd
    }

    fn step(&mut self, m: &Measurement, h: f64) -> Result<(), String> {
        // the error the state equation takes: in the rotating frame turned by -theta_c
        let e_law = if self.rotating {
            rotating::error_to_rotating(&m.e, m.j.sin_cos())
        } else {
            m.e
        };
        self.k.step(&e_law, h).map_err(|e| e.to_string())
    }

    fn undo_step(&mut self) {
        self.k.undo_step();
    }

    fn back_calculate(&mut self, m: &Measurement, du: &[f64; 6], gain: f64) {
        // in the law's coordinates: each rover's planar pair turned by -theta_c
        let du_law = if self.rotating {
            let (s, c) = m.j.sin_cos();
            rotating::command_to_world(du, (-s, c))
        } else {
            *du
        };
        self.k.back_calculate(&du_law, gain);
    }

    /// The inner loop's time constant `1/K`: the command follows the applied one about as fast
    /// as the plant follows the command.
    fn tracking_time(&self) -> f64 {
        1.0 / self.k.controller().model().k
    }

    fn state(&self) -> Vec<f64> {
        self.k.state()
    }

    fn set_state(&mut self, x: &[f64]) -> Result<(), String> {
        self.k.set_state(x)?;
        self.k.forget_schedule();
        Ok(())
    }

    fn memory(&self) -> Vec<f64> {
        self.k.memory()
    }

    fn set_memory(&mut self, m: &[f64]) -> Result<(), String> {
        self.k.set_memory(m).map_err(|e| e.to_string())
    }

    fn set_rho_tolerance(&mut self, tolerance: f64) {
        self.k.set_tolerance(tolerance);
    }

    fn counts(&self) -> LawCounts {
        let (evaluations, discretisations, actions) = self.k.counts();
        LawCounts {
            evaluations,
            discretisations,
            actions,
        }
    }

    fn clone_law(&self) -> Box<dyn ControlLaw> {
        Box::new(self.clone())
    }
}

/// The paper's cluster-space PI: `v_cluster = Kp e + Ki q`, `q' = e`, `v_cmd = J^-1 v_cluster`
/// with `J^-1` at the measured pose (`d` floored to [`PI_D_MIN`]).
#[derive(Debug, Clone)]
pub struct PiControlLaw {
    pi: PiLaw,
    sbox: SchedulingBox,
    /// The integrator state before the last step (for [`ControlLaw::undo_step`]).
    old_q: Option<[f64; 6]>,
}

impl ControlLaw for PiControlLaw {
    fn second_scheduling_value(&self) -> (&'static str, &'static str) {
        ("theta_c", "rad")
    }

    fn scheduling_box(&self) -> &SchedulingBox {
        &self.sbox
    }

    fn measure(&mut self, inp: &Inputs, box_tolerance: f64) -> Result<Measurement, String> {
        let (d, theta_c) = (inp.c[cluster::idx::D], inp.c[cluster::idx::THETA_C]);
        let schedule = schedule(&self.sbox, d, theta_c, box_tolerance);
        let e = cluster::cluster_error(&inp.r, &inp.c);
        let j = cluster::Jacobian::at(schedule.d, schedule.rho2).map_err(|e| e.to_string())?;
        Ok(Measurement {
            schedule,
            e,
            j,
            plant_j: j,
        })
    }

    fn command(&self, m: &Measurement) -> [f64; 6] {
        let vc = self.pi.v_cluster(&m.e);
        let v = m.j.inverse() * Vector6::from_row_slice(&vc);
        let mut v_cmd = [0.0; 6];
        v_cmd.copy_from_slice(v.as_slice());
        v_cmd
    }

    fn step(&mut self, m: &Measurement, h: f64) -> Result<(), String> {
        let old = self.pi.q;
        self.pi.step(&m.e, h);
        if let Some(v) = self.pi.q.iter().copied().find(|v| !v.is_finite()) {
            self.pi.q = old;
            return Err(format!("the integrator state {v} left the finite range"));
        }
        self.old_q = Some(old);
        Ok(())
    }

    fn undo_step(&mut self) {
        if let Some(q) = self.old_q.take() {
            self.pi.q = q;
        }
    }

    /// `q += gain J du / K_i` per cluster channel: the cluster-space command `K_p e + K_i q`
    /// approaches the applied one.
    fn back_calculate(&mut self, m: &Measurement, du: &[f64; 6], gain: f64) {
        let dc = m.j.apply(du);
        for k in 0..6 {
            if self.pi.ki[k] != 0.0 {
                self.pi.q[k] += gain * dc[k] / self.pi.ki[k];
            }
        }
    }

    /// The integral time `T_i = K_p / K_i` of the slowest channel (Astrom & Hagglund's choice
    /// for a PI).
    fn tracking_time(&self) -> f64 {
        (0..6)
            .filter(|&k| self.pi.ki[k] > 0.0)
            .map(|k| self.pi.kp[k] / self.pi.ki[k])
            .fold(0.0, f64::max)
            .max(1e-3)
    }

    fn state(&self) -> Vec<f64> {
        self.pi.q.to_vec()
    }

    fn set_state(&mut self, x: &[f64]) -> Result<(), String> {
        if x.len() != 6 {
            return Err(format!("PI state has 6 values, got {}", x.len()));
        }
        if let Some(v) = x.iter().find(|v| !v.is_finite()) {
            return Err(format!("{v} is not finite"));
        }
        self.pi.q.copy_from_slice(x);
        self.old_q = None;
        Ok(())
    }

    fn clone_law(&self) -> Box<dyn ControlLaw> {
        Box::new(self.clone())
    }
}
