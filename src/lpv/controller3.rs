//! The whole three-rover LPV controller `K(rho)` (eq. 25, nine channels) at any scheduling
//! point: one central controller per decoupled subsystem ([`super::central`], the formula of
//! Scherer, Gahinet & Chilali 1997), assembled into the 36-state controller from the cluster
//! error `e` (paper coordinates, rotating frame) to the robot-space command `v_cmd`, through the
//! constant transforms of [`super::augmented3`]: `e~ = T_c e`, `v_cmd = T_v' u~`.

use super::augmented3::{
    cluster_transform, robot_transform, scaling_inverse, state_transform, DesignModel3, Point3,
    Subsystem3, M3, NX3,
};
use super::central::{CentralController, ControllerMatrices, FormulaError};
use nalgebra::DMatrix;

/// The three-rover controller: the three subsystems' central controllers, controller state
/// `[centre (8); shape (20); headings (8)]`.
#[derive(Debug, Clone)]
pub struct Lpv3Controller {
    model: DesignModel3,
    gamma: f64,
    parts: Vec<(Subsystem3, CentralController)>,
    kmats: Vec<ControllerMatrices>,
    tc: DMatrix<f64>,
    tv: DMatrix<f64>,
}

impl Lpv3Controller {
    /// From each subsystem's Lyapunov pair (in [`Subsystem3::ALL`] order) and the level
    /// `gamma` they were solved for.
    pub fn new(
        model: &DesignModel3,
        gamma: f64,
        pairs: &[(Subsystem3, DMatrix<f64>, DMatrix<f64>)],
    ) -> Result<Self, FormulaError> {
        let order: Vec<Subsystem3> = pairs.iter().map(|p| p.0).collect();
        if order != Subsystem3::ALL {
            return Err(FormulaError(format!(
                "the three-rover controller needs the pairs of {:?}, in that order (got {order:?})",
                Subsystem3::ALL
            )));
        }
        // any point of the box gives the rho-independent data (B1, B2, C2, D12, D21)
        let reference = Point3 {
            s: 2.0,
            kappa: 1.0,
            beta: std::f64::consts::FRAC_PI_3,
            omega: 0.0,
        };
        let mut parts = Vec::new();
        let mut kmats = Vec::new();
        for (sub, r, s) in pairs {
            let n = 4 * sub.size();
            if r.shape() != (n, n) || s.shape() != (n, n) {
                return Err(FormulaError(format!(
                    "{}: R and S must be {n} x {n}",
                    sub.name()
                )));
            }
            let g = model
                .subsystem_plant(*sub, &reference)
                .map_err(|e| FormulaError(e.to_string()))?;
            parts.push((*sub, CentralController::new(r, s, gamma, &g)?));
            kmats.push(ControllerMatrices::zeros_sized(n, sub.size(), sub.size()));
        }
        Ok(Lpv3Controller {
            model: model.clone(),
            gamma,
            parts,
            kmats,
            tc: cluster_transform(),
            tv: robot_transform(),
        })
    }

    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    pub fn model(&self) -> &DesignModel3 {
        &self.model
    }

    /// `K(rho)` at `pt` (36 states, from `e` to `v_cmd`, rotating frame) into `out`
    /// ([`ControllerMatrices::zeros_sized`]`(36, 9, 9)`).
    pub fn evaluate(
        &mut self,
        pt: &Point3,
        out: &mut ControllerMatrices,
    ) -> Result<(), crate::cluster::ClusterError> {
        out.ak.fill(0.0);
        out.bk.fill(0.0);
        out.ck.fill(0.0);
        out.dk.fill(0.0);
        let mut off = 0;
        for ((sub, cc), km) in self.parts.iter_mut().zip(self.kmats.iter_mut()) {
            let g = self.model.subsystem_plant(*sub, pt)?;
            cc.evaluate(&g, km);
            let n = km.ak.nrows();
            let ch = sub.channels();
            out.ak.view_mut((off, off), (n, n)).copy_from(&km.ak);
            // the subsystem reads e~ = T_c e (its rows) and writes u~ (its rows of T_v)
            let rows_c = self.tc.rows(ch.start, ch.len());
            let rows_v = self.tv.rows(ch.start, ch.len());
            out.bk
                .view_mut((off, 0), (n, M3))
                .copy_from(&(&km.bk * rows_c));
            out.ck
                .view_mut((0, off), (M3, n))
                .copy_from(&(rows_v.transpose() * &km.ck));
            off += n;
        }
        Ok(())
    }

    /// The constant closed-loop Lyapunov matrix of eq. (27) in coordinates `(x in the paper's
    /// order, x_K)`, from the subsystems' pairs: `P = [S N; N' -N' R]` per subsystem
    /// ([`CentralController::lyapunov_blocks`]), the plant block taken back through
    /// `x~ = T^-1 Q x`.
    pub fn closed_loop_lyapunov(&self) -> DMatrix<f64> {
        let q = scaling_inverse() * state_transform();
        super::central::assembled_lyapunov(self.parts.iter().map(|(_, cc)| cc), &q)
    }
}

/// Zero matrices of the whole three-rover controller (36 states, 9 inputs, 9 outputs).
pub fn zero_matrices() -> ControllerMatrices {
    ControllerMatrices::zeros_sized(NX3, M3, M3)
}
