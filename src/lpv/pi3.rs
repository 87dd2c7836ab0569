//! The three-rover cluster-space PI at run time: the paper's PI law ([`PiLaw`]) on the nine
//! channels of [`ThreeRoverCluster`] (`xc, yc, theta_c, p, q, beta, phi1, phi2, phi3`),
//! `v_cluster = Kp e + Ki q`, `q' = e`, and the robot command `v_cmd = J^-1(r) v_cluster`
//! with the three-rover Jacobian inverse at the measured formation (`r = f^-1(c)`). Since
//! `J(r) J^-1(r) = I`, every cluster channel sees the same loop as the two-rover PI's: the
//! gains carry over channel by channel (`docs/clusters.md`, "Three-rover formations").
//!
//! Nothing of FMI: the FMU model (`models::controller::three`) keeps the last regular
//! `J^-1` for the measurements at which the chart is singular, and decides what a singular
//! measurement does (a warning and `out_of_design`, or an error with `strict_scheduling`).

use super::pi::PiLaw;
use crate::cluster::{ClusterDefinition, ThreeRoverCluster};
use nalgebra::{SMatrix, SVector};

/// The number of cluster channels (and of robot coordinates) of three rovers.
pub const N3: usize = 9;

/// `J^-1` of the three-rover cluster, rows robot coordinates, columns cluster variables.
pub type JInv3 = SMatrix<f64, N3, N3>;

/// What the law needs of one set of inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pi3Measurement {
    /// The wrapped cluster error `c_ref - c` (angles wrapped to (-pi, pi]).
    pub e: [f64; N3],
    /// The robot configuration `f^-1(c)` and `J^-1` there, or why the chart is singular at the
    /// measured `c` (the message names the quantity, its value and the reason).
    pub chart: Result<([f64; N3], JInv3), Singular>,
}

/// The measured formation is a singular configuration of the three-rover chart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Singular;

/// `J^-1` at a robot configuration `r` (nine coordinates).
pub fn j_inverse_at(r: &[f64; N3]) -> Result<JInv3, String> {
    let ji = ThreeRoverCluster
        .jacobian_inverse(r)
        .map_err(|e| e.to_string())?;
    Ok(JInv3::from_iterator(ji.iter().copied()))
}

/// The robot configuration of a measured cluster vector and `J^-1` there.
pub fn chart_at(c: &[f64; N3]) -> Result<([f64; N3], JInv3), String> {
    let r = ThreeRoverCluster.inverse(c).map_err(|e| e.to_string())?;
    let mut ra = [0.0; N3];
    ra.copy_from_slice(&r);
    Ok((ra, j_inverse_at(&ra)?))
}

/// The three-rover PI law and its integrator state.
#[derive(Debug, Clone, PartialEq)]
pub struct Pi3ControlLaw {
    pi: PiLaw<N3>,
    /// The integrator state before the last step (for [`Self::undo_step`]).
    old_q: Option<[f64; N3]>,
}

impl Pi3ControlLaw {
    pub fn new(kp: [f64; N3], ki: [f64; N3]) -> Self {
        Pi3ControlLaw {
            pi: PiLaw::new(kp, ki),
            old_q: None,
        }
    }

    /// The error and the chart at the measured `c`; a singular chart is reported by
    /// [`Pi3Measurement::chart`] with its reason (the second value).
    pub fn measure(
        &self,
        c_ref: &[f64; N3],
        c: &[f64; N3],
    ) -> Result<(Pi3Measurement, Option<String>), String> {
        let e = ThreeRoverCluster
            .error(c_ref, c)
            .map_err(|e| e.to_string())?;
        let mut ea = [0.0; N3];
        ea.copy_from_slice(&e);
        let (chart, why) = match chart_at(c) {
            Ok(x) => (Ok(x), None),
            Err(why) => (Err(Singular), Some(why)),
        };
        Ok((Pi3Measurement { e: ea, chart }, why))
    }

    /// `v_cluster = Kp e + Ki q` for the error `e`.
    pub fn v_cluster(&self, e: &[f64; N3]) -> [f64; N3] {
        self.pi.v_cluster(e)
    }

    /// `v_cmd = J^-1 v_cluster`.
    pub fn command(&self, e: &[f64; N3], j_inv: &JInv3) -> [f64; N3] {
        let v = j_inv * SVector::<f64, N3>::from_row_slice(&self.v_cluster(e));
        let mut out = [0.0; N3];
        out.copy_from_slice(v.as_slice());
        out
    }

    /// `q += h e`; on a non-finite result the state is unchanged and the error names it.
    pub fn step(&mut self, e: &[f64; N3], h: f64) -> Result<(), String> {
        let old = self.pi.q;
        self.pi.step(e, h);
        if let Some(k) = (0..N3).find(|&k| !self.pi.q[k].is_finite()) {
            let v = self.pi.q[k];
            self.pi.q = old;
            return Err(format!(
                "the integrator state q[{}] = {v} left the finite range",
                k + 1
            ));
        }
        self.old_q = Some(old);
        Ok(())
    }

    /// Takes back the last [`Self::step`].
    pub fn undo_step(&mut self) {
        if let Some(q) = self.old_q.take() {
            self.pi.q = q;
        }
    }

    pub fn state(&self) -> [f64; N3] {
        self.pi.q
    }

    pub fn set_state(&mut self, x: &[f64]) -> Result<(), String> {
        if x.len() != N3 {
            return Err(format!(
                "the three-rover PI state has {N3} values, got {}",
                x.len()
            ));
        }
        if let Some(k) = (0..N3).find(|&k| !x[k].is_finite()) {
            return Err(format!("x0[{}] = {} is not finite", k + 1, x[k]));
        }
        self.pi.q.copy_from_slice(x);
        self.old_q = None;
        Ok(())
    }
}
