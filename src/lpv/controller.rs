//! The LPV controller `K(rho)` (eq. 25) at ANY `rho`, from the constant Lyapunov pair.
//!
//! Formula: the linearising change of variables of Scherer, Gahinet & Chilali (IEEE TAC 42(7),
//! 1997) and Gahinet & Chilali / Gahinet & Apkarian (1994), completed explicitly. Given `R, S`
//! satisfying the two elimination LMIs at `rho` (see [`super::lmi`]) and `D11 = 0`, choose
//!
//! ```text
//! D^ = 0
//! C^ = -(D12'D12)^-1 (gamma B2' + D12' C1 R)          (optimal state feedback for X = gamma R^-1)
//! B^ = -(gamma C2' + S B1 D21') (D21 D21')^-1          (optimal filter gain for Y = gamma S^-1)
//! A^ = -A' - [ (S B1 + B^ D21) B1' + C1' (C1 R + D12 C^) ] / gamma
//! ```
//!
//! With these, the change-of-variables LMI (the closed-loop LMI (27) after the congruence
//! `diag(Pi1, I, I)`) has, after a Schur complement on `(w, z)`, the two diagonal blocks equal
//! to the completed-square forms of the elimination LMIs (negative definite where those hold)
//! and a ZERO off-diagonal block, so it is negative definite: eq. (27) holds with the constant
//!
//! ```text
//! P = [ S    N      ]      N = I - S R      (M = I in  M N' = I - R S)
//!     [ N'  -N' R   ]
//! ```
//!
//! The controller follows by inverting the change of variables:
//! `C_K = C^`, `B_K = N^-1 B^`, `A_K = N^-1 (A^ - B^ C2 R - S B2 C^ - S A R)`, `D_K = 0`.
//! Only `A(rho)` and `C1(rho)` change with `rho`; [`CentralController::evaluate`] works in
//! preallocated buffers and allocates nothing.

use super::plant::{
    robot_transform, state_transform, DesignModel, GenPlant, Subsystem, NU, NX, NY,
};
use nalgebra::DMatrix;

/// Controller state-space matrices `(A_K, B_K, C_K, D_K)`.
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerMatrices {
    pub ak: DMatrix<f64>,
    pub bk: DMatrix<f64>,
    pub ck: DMatrix<f64>,
    pub dk: DMatrix<f64>,
}

impl ControllerMatrices {
    /// The full controller: 24 states, from `e` (6) to `v_cmd` (6).
    pub fn zeros() -> Self {
        Self::zeros_sized(NX, NY, NU)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct FormulaError(pub String);

impl std::fmt::Display for FormulaError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// The rho-independent data of one subsystem's controller, and scratch buffers.
#[derive(Debug, Clone, PartialEq)]
pub struct CentralController {
    pub gamma: f64,
    r: DMatrix<f64>,
    s: DMatrix<f64>,
    n_inv: DMatrix<f64>,
    b_hat: DMatrix<f64>,
    /// `(S B1 + B^ D21) B1'`, constant.
    t1: DMatrix<f64>,
    /// `-(D12'D12)^-1 gamma B2'`, constant part of `C^`.
    c_hat0: DMatrix<f64>,
    /// `-(D12'D12)^-1 D12'`, multiplies `C1 R`.
    c_hat_c1: DMatrix<f64>,
    /// `B^ C2 R`, constant.
    bc2r: DMatrix<f64>,
    /// `S B2`, constant.
    sb2: DMatrix<f64>,
    // scratch
    c1r: DMatrix<f64>,
    z: DMatrix<f64>,
    tmp: DMatrix<f64>,
    a_hat: DMatrix<f64>,
}

impl CentralController {
    /// Builds the constant parts from `(R, S)`, `gamma` and the rho-independent plant data
    /// (`B1, B2, C2, D12, D21`, taken from any frozen plant `g`).
    pub fn new(
        r: &DMatrix<f64>,
        s: &DMatrix<f64>,
        gamma: f64,
        g: &GenPlant,
    ) -> Result<Self, FormulaError> {
        let n = r.nrows();
        let nz = g.c1.nrows();
        let r12 = g.d12.transpose() * &g.d12;
        let r12_inv = r12
            .try_inverse()
            .ok_or_else(|| FormulaError("D12'D12 is singular".into()))?;
        let r21 = &g.d21 * g.d21.transpose();
        let r21_inv = r21
            .try_inverse()
            .ok_or_else(|| FormulaError("D21 D21' is singular".into()))?;
        let nmat = DMatrix::<f64>::identity(n, n) - s * r;
        let n_inv = nmat.try_inverse().ok_or_else(|| {
            FormulaError(
                "I - S R is singular: the coupling condition [R I; I S] > 0 is tight".into(),
            )
        })?;
        let b_hat = -((g.c2.transpose() * gamma + s * &g.b1 * g.d21.transpose()) * &r21_inv);
        let t1 = (s * &g.b1 + &b_hat * &g.d21) * g.b1.transpose();
        let c_hat0 = -(&r12_inv * g.b2.transpose() * gamma);
        let c_hat_c1 = -(&r12_inv * g.d12.transpose());
        let bc2r = &b_hat * &g.c2 * r;
        let sb2 = s * &g.b2;
        Ok(CentralController {
            gamma,
            r: r.clone(),
            s: s.clone(),
            n_inv,
            b_hat,
            t1,
            c_hat0,
            c_hat_c1,
            bc2r,
            sb2,
            c1r: DMatrix::zeros(nz, n),
            z: DMatrix::zeros(nz, n),
            tmp: DMatrix::zeros(n, n),
            a_hat: DMatrix::zeros(n, n),
        })
    }

    /// Writes `K(rho)` for the frozen plant `g` (= `G(rho)`) into `out`. Allocates nothing.
    pub fn evaluate(&mut self, g: &GenPlant, out: &mut ControllerMatrices) {
        let gi = 1.0 / self.gamma;
        // C^ = c_hat0 + c_hat_c1 C1 R
        self.c1r.gemm(1.0, &g.c1, &self.r, 0.0);
        out.ck.copy_from(&self.c_hat0);
        out.ck.gemm(1.0, &self.c_hat_c1, &self.c1r, 1.0);
        // z-part: C1 R + D12 C^
        self.z.copy_from(&self.c1r);
        self.z.gemm(1.0, &g.d12, &out.ck, 1.0);
        // A^ = -A' - (t1 + C1' (C1 R + D12 C^)) / gamma
        g.a.transpose_to(&mut self.a_hat);
        for (x, t) in self.a_hat.as_mut_slice().iter_mut().zip(self.t1.as_slice()) {
            *x = -*x - gi * t;
        }
        self.a_hat.gemm_tr(-gi, &g.c1, &self.z, 1.0);
        // tmp = A^ - B^ C2 R - S B2 C^ - S A R
        for (x, t) in self
            .a_hat
            .as_mut_slice()
            .iter_mut()
            .zip(self.bc2r.as_slice())
        {
            *x -= t;
        }
        self.a_hat.gemm(-1.0, &self.sb2, &out.ck, 1.0);
        self.tmp.gemm(1.0, &g.a, &self.r, 0.0); // A R
        let (s, tmp) = (&self.s, &self.tmp);
        self.a_hat.gemm(-1.0, s, tmp, 1.0);
        // A_K = N^-1 (...), B_K = N^-1 B^
        out.ak.gemm(1.0, &self.n_inv, &self.a_hat, 0.0);
        out.bk.gemm(1.0, &self.n_inv, &self.b_hat, 0.0);
        out.dk.fill(0.0);
    }

    /// `(S, N, W)` of the closed-loop Lyapunov matrix `P = [S N; N' W]`.
    pub fn lyapunov_blocks(&self) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        let n = self.r.nrows();
        let nmat = DMatrix::<f64>::identity(n, n) - &self.s * &self.r;
        let w = -(nmat.transpose() * &self.r);
        (self.s.clone(), nmat, w)
    }
}

impl ControllerMatrices {
    /// Zero matrices of a controller with `nk` states, `ny` inputs and `nu` outputs.
    pub fn zeros_sized(nk: usize, ny: usize, nu: usize) -> Self {
        ControllerMatrices {
            ak: DMatrix::zeros(nk, nk),
            bk: DMatrix::zeros(nk, ny),
            ck: DMatrix::zeros(nu, nk),
            dk: DMatrix::zeros(nu, ny),
        }
    }
}

/// The whole LPV controller: one central controller per decoupled subsystem (see
/// [`super::plant::robot_transform`]), assembled into the 24-state controller from the cluster
/// error `e` (paper coordinates) to the robot-space command `v_cmd`. Controller state ordering:
/// `[centre (8); shape (16)]`.
#[derive(Debug, Clone)]
pub struct LpvController {
    model: DesignModel,
    gamma: f64,
    parts: Vec<(Subsystem, CentralController)>,
    plants: Vec<GenPlant>,
    kmats: Vec<ControllerMatrices>,
    /// The plant each part's `kmats` were computed for, and whether the last
    /// [`LpvController::evaluate_parts`] changed them.
    evaluated: Vec<Option<GenPlant>>,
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
        for (sub, r, s) in pairs {
            let n = sub.size() * 4;
            if r.shape() != (n, n) || s.shape() != (n, n) {
                return Err(FormulaError(format!("{sub:?}: R and S must be {n} x {n}")));
            }
            let g = model
                .subsystem_plant(*sub, 1.0, 0.0)
                .map_err(|e| FormulaError(e.to_string()))?;
            parts.push((*sub, CentralController::new(r, s, gamma, &g)?));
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
            evaluated: vec![None; np],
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

    /// The robot-velocity transform `T_v` (see [`robot_transform`]): `v_cmd = T_v' u~`.
    pub fn robot_transform(&self) -> &nalgebra::Matrix6<f64> {
        &self.t_v
    }

    /// Each subsystem's controller at `rho = (d, theta_c)`, from its cluster-error channels to
    /// its transformed robot channels `u~` (see [`Subsystem::channels`]). A part whose plant
    /// did not change (the centre never depends on the heading, nor on `d` when the weights
    /// are constant) is not recomputed; [`Self::last_changed`] says which were. Allocates
    /// nothing after the first call.
    pub fn evaluate_parts(
        &mut self,
        d: f64,
        thc: f64,
    ) -> Result<&[ControllerMatrices], crate::cluster::KinematicsError> {
        for (k, (sub, cc)) in self.parts.iter_mut().enumerate() {
            self.model
                .fill_subsystem(*sub, d, thc, &mut self.plants[k])?;
            let same = self.evaluated[k].as_ref() == Some(&self.plants[k]);
            self.changed[k] = !same;
            if !same {
                cc.evaluate(&self.plants[k], &mut self.kmats[k]);
                match &mut self.evaluated[k] {
                    Some(g) => {
                        for (dst, src) in [
                            (&mut g.a, &self.plants[k].a),
                            (&mut g.c1, &self.plants[k].c1),
                            (&mut g.b1, &self.plants[k].b1),
                            (&mut g.b2, &self.plants[k].b2),
                            (&mut g.c2, &self.plants[k].c2),
                        ] {
                            dst.copy_from(src);
                        }
                    }
                    slot => *slot = Some(self.plants[k].clone()),
                }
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

    /// `K(rho)` at `rho = (d, theta_c)`, into `out` (24 states, from `e` to `v_cmd`).
    /// Allocates nothing.
    pub fn evaluate(
        &mut self,
        d: f64,
        thc: f64,
        out: &mut ControllerMatrices,
    ) -> Result<(), crate::cluster::KinematicsError> {
        out.ak.fill(0.0);
        out.bk.fill(0.0);
        out.ck.fill(0.0);
        out.dk.fill(0.0);
        let mut off = 0;
        for (k, (sub, cc)) in self.parts.iter_mut().enumerate() {
            self.model
                .fill_subsystem(*sub, d, thc, &mut self.plants[k])?;
            cc.evaluate(&self.plants[k], &mut self.kmats[k]);
            self.evaluated[k] = None; // kmats now hold this rho, not evaluate_parts' cache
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
        let n = NX;
        let mut s_s = DMatrix::zeros(n, n);
        let mut n_s = DMatrix::zeros(n, n);
        let mut w_s = DMatrix::zeros(n, n);
        let mut off = 0;
        for (_, cc) in &self.parts {
            let (s, nm, w) = cc.lyapunov_blocks();
            let m = s.nrows();
            s_s.view_mut((off, off), (m, m)).copy_from(&s);
            n_s.view_mut((off, off), (m, m)).copy_from(&nm);
            w_s.view_mut((off, off), (m, m)).copy_from(&w);
            off += m;
        }
        // subsystem (scaled) states from the paper's: x~ = T^-1 Q x
        let q = super::plant::scaling_inverse() * state_transform();
        let mut p = DMatrix::zeros(2 * n, 2 * n);
        p.view_mut((0, 0), (n, n))
            .copy_from(&(q.transpose() * &s_s * &q));
        p.view_mut((0, n), (n, n))
            .copy_from(&(q.transpose() * &n_s));
        p.view_mut((n, 0), (n, n))
            .copy_from(&(n_s.transpose() * &q));
        p.view_mut((n, n), (n, n)).copy_from(&w_s);
        p
    }
}
