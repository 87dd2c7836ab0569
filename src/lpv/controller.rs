//! The whole LPV controller `K(rho)` (eq. 25) at any `rho`: one central controller per
//! decoupled subsystem ([`super::central`], the formula of Scherer, Gahinet & Chilali 1997),
//! evaluated from its precomputed blocks ([`super::affine`]) and assembled into the 24-state
//! controller. The formula's pieces are re-exported here under their old paths.

use super::affine::AffineK;
use super::augmented::{
    robot_transform, state_transform, DesignModel, GenPlant, PlantValues, Subsystem,
};
pub use super::central::{CentralController, ControllerMatrices, FormulaError};
use nalgebra::DMatrix;

/// The whole LPV controller: one central controller per decoupled subsystem (see
/// [`super::augmented::robot_transform`]), assembled into the 24-state controller from the cluster
/// error `e` (paper coordinates) to the robot-space command `v_cmd`. Controller state ordering:
/// `[centre (8); shape (16)]`.
#[derive(Debug, Clone)]
pub struct LpvController {
    model: DesignModel,
    gamma: f64,
    parts: Vec<(Subsystem, CentralController)>,
    plants: Vec<GenPlant>,
    kmats: Vec<ControllerMatrices>,
    /// Each part's blocks ([`super::affine`]; shared by clones: they never change).
    affine: Vec<std::sync::Arc<AffineK>>,
    /// The plant values each part's `kmats` were computed for, and whether the last
    /// [`LpvController::evaluate_parts`] changed them.
    evaluated: Vec<PlantValues>,
    evaluated_valid: Vec<bool>,
    changed: Vec<bool>,
    t_v: nalgebra::Matrix6<f64>,
}

impl LpvController {
    /// From the Lyapunov pair of each subsystem and the level `gamma` they were solved for.
    pub fn new(
        model: &DesignModel,
        gamma: f64,
        pairs: &[(Subsystem, DMatrix<f64>, DMatrix<f64>)],
    ) -> Result<Self, FormulaError> {
        if pairs.len() != 2 || pairs[0].0 != Subsystem::Centre || pairs[1].0 != Subsystem::Shape {
            return Err(FormulaError(
                "the controller needs the centre and shape pairs, in that order".into(),
            ));
        }
        let mut parts = Vec::new();
        let mut plants = Vec::new();
        let mut kmats = Vec::new();
        let mut affine = Vec::new();
        let mut evaluated = Vec::new();
        for (sub, r, s) in pairs {
            let n = sub.size() * 4;
            if r.shape() != (n, n) || s.shape() != (n, n) {
                return Err(FormulaError(format!("{sub:?}: R and S must be {n} x {n}")));
            }
            let g = model
                .subsystem_plant(*sub, 1.0, 0.0)
                .map_err(|e| FormulaError(e.to_string()))?;
            let cc = CentralController::new(r, s, gamma, &g)?;
            let j0 = model
                .scheduled_jacobian(1.0, 0.0)
                .map_err(|e| FormulaError(e.to_string()))?;
            let v0 = model.subsystem_values(*sub, &j0, 1.0, 0.0);
            affine.push(std::sync::Arc::new(AffineK::new(model, *sub, &cc, &v0)?));
            evaluated.push(v0);
            parts.push((*sub, cc));
            plants.push(g);
            kmats.push(ControllerMatrices::zeros_sized(n, sub.size(), sub.size()));
        }
        let np = parts.len();
        Ok(LpvController {
            model: model.clone(),
            gamma,
            parts,
            plants,
            kmats,
            affine,
            evaluated,
            evaluated_valid: vec![false; np],
            changed: vec![true; np],
            t_v: robot_transform(),
        })
    }

    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    pub fn model(&self) -> &DesignModel {
        &self.model
    }

    /// The decoupled subsystems, in controller-state order.
    pub fn subsystems(&self) -> impl Iterator<Item = Subsystem> + '_ {
        self.parts.iter().map(|(s, _)| *s)
    }

    /// Each part's precomputed blocks, in controller-state order (for the C exporter).
    #[cfg(feature = "host")]
    pub(crate) fn affine_blocks(&self) -> &[std::sync::Arc<AffineK>] {
        &self.affine
    }

    /// The robot-velocity transform `T_v` (see [`robot_transform`]): `v_cmd = T_v' u~`.
    pub fn robot_transform(&self) -> &nalgebra::Matrix6<f64> {
        &self.t_v
    }

    /// Each subsystem's controller at `rho = (d, rho2)`, from its cluster-error channels to
    /// its transformed robot channels `u~` (see [`Subsystem::channels`]). A part whose plant
    /// did not change (the centre never depends on the heading, nor on `d` when the weights
    /// are constant) is not recomputed; [`Self::last_changed`] says which were. Allocates
    /// nothing after the first call.
    pub fn evaluate_parts(
        &mut self,
        d: f64,
        rho2: f64,
    ) -> Result<&[ControllerMatrices], crate::cluster::KinematicsError> {
        let jt = self.model.scheduled_jacobian(d, rho2)?;
        for (k, (sub, cc)) in self.parts.iter_mut().enumerate() {
            let v = self.model.subsystem_values(*sub, &jt, d, rho2);
            let same = self.evaluated_valid[k] && self.evaluated[k] == v;
            self.changed[k] = !same;
            if !same {
                if !self.affine[k].evaluate(&v, &mut self.kmats[k]) {
                    self.model.fill_values(*sub, &v, &mut self.plants[k]);
                    cc.evaluate(&self.plants[k], &mut self.kmats[k]);
                }
                self.evaluated[k] = v;
                self.evaluated_valid[k] = true;
            }
        }
        Ok(&self.kmats)
    }

    /// The parts' matrices as the last [`Self::evaluate_parts`] left them.
    pub fn evaluate_parts_cached(&self) -> &[ControllerMatrices] {
        &self.kmats
    }

    /// Which parts the last [`Self::evaluate_parts`] recomputed.
    pub fn last_changed(&self) -> &[bool] {
        &self.changed
    }

    /// `K(rho)` at `rho = (d, rho2)`, into `out` (24 states, from `e` to `v_cmd`).
    /// Allocates nothing.
    pub fn evaluate(
        &mut self,
        d: f64,
        rho2: f64,
        out: &mut ControllerMatrices,
    ) -> Result<(), crate::cluster::KinematicsError> {
        out.ak.fill(0.0);
        out.bk.fill(0.0);
        out.ck.fill(0.0);
        out.dk.fill(0.0);
        let mut off = 0;
        for (k, (sub, cc)) in self.parts.iter_mut().enumerate() {
            self.model
                .fill_subsystem(*sub, d, rho2, &mut self.plants[k])?;
            cc.evaluate(&self.plants[k], &mut self.kmats[k]);
            self.evaluated_valid[k] = false; // kmats now hold this rho, not evaluate_parts' cache
            let km = &self.kmats[k];
            let (rows, cols) = sub.channels();
            let n = km.ak.nrows();
            for i in 0..n {
                for j in 0..n {
                    out.ak[(off + i, off + j)] = km.ak[(i, j)];
                }
                for (jj, &ych) in rows.iter().enumerate() {
                    out.bk[(off + i, ych)] = km.bk[(i, jj)];
                }
            }
            // u = T_v' u~, u~ rows of this subsystem = its robot channels
            for r in 0..6 {
                for (ii, &uch) in cols.iter().enumerate() {
                    let t = self.t_v[(uch, r)];
                    if t != 0.0 {
                        for j in 0..n {
                            out.ck[(r, off + j)] += t * km.ck[(ii, j)];
                        }
                    }
                }
            }
            off += n;
        }
        Ok(())
    }

    /// The constant closed-loop Lyapunov matrix of eq. (27), in coordinates
    /// `(x in the paper's order, x_K)`, built from the subsystems' `(R, S)`.
    pub fn closed_loop_lyapunov(&self) -> DMatrix<f64> {
        // subsystem (scaled) states from the paper's: x~ = T^-1 Q x
        let q = super::augmented::scaling_inverse() * state_transform();
        super::central::assembled_lyapunov(self.parts.iter().map(|(_, cc)| cc), &q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lpv::artifact::{Artifact, ControllerData};

    /// The rearranged formula and the assembled blocks ([`super::super::affine`]) equal the
    /// direct formula for every committed preset (world and rotating frame, constant and
    /// d-dependent weights), across the box and beyond it.
    #[test]
    fn fast_evaluation_equals_the_direct_formula() {
        for name in ["lpv1", "lpv2", "lpv1-any-heading", "lpv2-any-heading"] {
            let text = std::fs::read_to_string(format!(
                "{}/controllers/{name}.controller.json",
                env!("CARGO_MANIFEST_DIR")
            ))
            .unwrap();
            let ControllerData::Lpv(l) = Artifact::from_json(&text).unwrap().controller else {
                panic!()
            };
            let k = l.controller().unwrap();
            for (idx, (sub, mut cc)) in k.parts.clone().into_iter().enumerate() {
                let m = sub.size();
                let mut g = GenPlant::zeros(m);
                let mut fast = ControllerMatrices::zeros_sized(4 * m, m, m);
                let mut dense = fast.clone();
                let mut blocks = fast.clone();
                assert!(k.affine[idx].blocks() > 0, "{name} {sub:?}: no blocks");
                let mut worst: f64 = 0.0;
                for (d, second) in [
                    (1.0, 0.0),
                    (1.0, 0.3),
                    (2.7, -1.2),
                    (9.9, 4.5),
                    (0.5, 3.0),
                    (15.0, -5.0),
                ] {
                    l.model.fill_subsystem(sub, d, second, &mut g).unwrap();
                    cc.evaluate(&g, &mut fast);
                    cc.evaluate_dense(&g, &mut dense);
                    let jt = l.model.scheduled_jacobian(d, second).unwrap();
                    let v = l.model.subsystem_values(sub, &jt, d, second);
                    assert!(k.affine[idx].evaluate(&v, &mut blocks), "{name} {sub:?}");
                    for (a, b) in [
                        (&fast.ak, &dense.ak),
                        (&fast.bk, &dense.bk),
                        (&fast.ck, &dense.ck),
                        (&blocks.ak, &dense.ak),
                        (&blocks.bk, &dense.bk),
                        (&blocks.ck, &dense.ck),
                    ] {
                        let scale = b.abs().max().max(1.0);
                        worst = worst.max((a - b).abs().max() / scale);
                    }
                }
                assert!(worst < 1e-11, "{name} {sub:?}: {worst:e}");
            }
        }
    }
}
