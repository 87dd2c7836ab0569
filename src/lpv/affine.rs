//! `K(rho)` assembled from blocks computed once per controller: what the controller FMU does
//! at every re-evaluation.
//!
//! The subsystem plant is affine in its scheduled values `v(rho)` ([`PlantValues`]: the
//! Jacobian block, the weights' numbers, the rotation rate), and in the controller formula
//! (module [`super::central`], Scherer, Gahinet & Chilali 1997 completed explicitly)
//!
//! ```text
//! A_K = Kc - N^-1 dA' - (N^-1 S) dA R + T(C1),      C_K = C^(C1)
//! T(C1) = -(N^-1 C1' (C1 R + D12 C^)) / gamma - (N^-1 S B2) C^,   C^ = c^0 + c^1 C1 R
//! ```
//!
//! `A` enters linearly and `C1` quadratically. With `v = v0 + delta` around the reference point
//! the controller was built at, and `E_k`, `F_k` the patterns of value `k` in `A` and `C1`
//! (`A = A0 + sum delta_k E_k`, `C1 = C1_0 + sum delta_k F_k`, exact: every entry of the plant
//! is a constant or one value times a constant):
//!
//! ```text
//! A_K = A_K0 + sum_k delta_k P_k + sum_l delta_l L_l + sum_{l <= l'} delta_l delta_l' Q_ll'
//! C_K = C^0  + sum_l delta_l G_l
//! P_k  = -N^-1 E_k' - (N^-1 S) E_k R
//! G_l  = c^1 F_l R,   H_l = F_l R + D12 G_l,   Z0 = C1_0 R + D12 C^0
//! L_l  = -(N^-1 F_l' Z0 + N^-1 C1_0' H_l) / gamma - (N^-1 S B2) G_l
//! Q_ll = -N^-1 F_l' H_l / gamma,   Q_ll' = -N^-1 (F_l' H_l' + F_l'' H_l) / gamma
//! ```
//!
//! so an evaluation is a few contiguous `n x n` multiply-adds (one per value that moved),
//! where the rearranged formula ([`CentralController::evaluate`]) scatters rank-one updates
//! over rows and columns and multiplies the `C1` terms out each time. The values whose pattern
//! reaches `B`, `C2` or a `D` matrix must not move (a valid design keeps `D11 = 0` and `D12`
//! constant); if one does, [`AffineK::evaluate`] says so and the caller uses the formula.

use super::augmented::{DesignModel, GenPlant, PlantValues, Subsystem, N_VALUES};
use super::central::{CentralController, ControllerMatrices, FormulaError, FormulaPieces};
use nalgebra::DMatrix;

/// The blocks of one subsystem's controller around its reference values.
#[derive(Debug, Clone, PartialEq)]
// The fields are read by the C exporter (src/fmu/csource/controller.rs), which writes them
// into the C sources as tables.
pub struct AffineK {
    pub(crate) v0: PlantValues,
    pub(crate) ak0: DMatrix<f64>,
    pub(crate) ck0: DMatrix<f64>,
    pub(crate) bk: DMatrix<f64>,
    /// Values whose patterns reach `B`, `C2` or a `D` matrix: outside these blocks.
    pub(crate) fixed: Vec<usize>,
    /// `(k, P_k)` for the values in `A`.
    pub(crate) a_terms: Vec<(usize, DMatrix<f64>)>,
    /// `(l, L_l, G_l)` for the values in `C1`.
    pub(crate) c_terms: Vec<(usize, DMatrix<f64>, DMatrix<f64>)>,
    /// `(l, l', Q_ll')`, `l <= l'`.
    pub(crate) q_terms: Vec<(usize, usize, DMatrix<f64>)>,
}

/// `y += alpha x` on contiguous storage.
#[inline(always)]
fn axpy(y: &mut DMatrix<f64>, alpha: f64, x: &DMatrix<f64>) {
    for (y, x) in y.as_mut_slice().iter_mut().zip(x.as_slice()) {
        *y += alpha * x;
    }
}

/// Does value `k`'s pattern (the plant `g` at the unit values `e_k`) reach `B`, `C2` or a `D`
/// matrix, outside the blocks?
fn reaches_outside(g: &GenPlant, zero: &GenPlant) -> bool {
    [
        (&g.b1, &zero.b1),
        (&g.b2, &zero.b2),
        (&g.c2, &zero.c2),
        (&g.d11, &zero.d11),
        (&g.d12, &zero.d12),
        (&g.d21, &zero.d21),
    ]
    .iter()
    .any(|(x, z)| x != z)
}

/// A value `l` in `C1`: `(l, F_l, G_l, H_l, L_l)` (the module's head).
type C1Term = (
    usize,
    DMatrix<f64>,
    DMatrix<f64>,
    DMatrix<f64>,
    DMatrix<f64>,
);

/// `(l, l', Q_ll')` for every pair `l <= l'` of values in `C1`: `A_K`'s terms quadratic in the
/// values, `Q_ll = -N^-1 F_l' H_l / gamma`, `Q_ll' = -N^-1 (F_l' H_l' + F_l'' H_l) / gamma`.
fn quadratic_terms(c_list: &[C1Term], f: &FormulaPieces) -> Vec<(usize, usize, DMatrix<f64>)> {
    let gi = 1.0 / f.gamma;
    let mut q_terms = Vec::new();
    for (i, (l, fl, _, hl, _)) in c_list.iter().enumerate() {
        for (l2, fl2, _, hl2, _) in &c_list[i..] {
            let q = if l == l2 {
                -(f.n_inv * fl.transpose() * hl) * gi
            } else {
                -(f.n_inv * (fl.transpose() * hl2 + fl2.transpose() * hl)) * gi
            };
            q_terms.push((*l, *l2, q));
        }
    }
    q_terms
}

impl AffineK {
    /// The blocks of `cc`, the controller of subsystem `sub` of `model` built at the plant of
    /// the values `v0`.
    pub fn new(
        model: &DesignModel,
        sub: Subsystem,
        cc: &CentralController,
        v0: &PlantValues,
    ) -> Result<Self, FormulaError> {
        let m = sub.size();
        let plant = |v: &PlantValues| {
            let mut g = GenPlant::zeros(m);
            model.fill_values(sub, v, &mut g);
            g
        };
        let g0 = plant(v0);
        let f = cc.pieces();
        if g0.a != *f.a0 || g0.c1 != *f.c10 {
            return Err(FormulaError(
                "the affine blocks need the plant the controller was built at".into(),
            ));
        }
        let zero = plant(&[0.0; N_VALUES]);
        let gi = 1.0 / f.gamma;
        let z0 = &g0.c1 * f.r + &g0.d12 * f.c_hat_0;
        let mut fixed = Vec::new();
        let mut a_terms = Vec::new();
        let mut c_list: Vec<C1Term> = Vec::new();
        for k in 0..N_VALUES {
            let mut unit = [0.0; N_VALUES];
            unit[k] = 1.0;
            let g = plant(&unit);
            if reaches_outside(&g, &zero) {
                fixed.push(k);
            }
            let e = &g.a - &zero.a;
            if e.iter().any(|x| *x != 0.0) {
                let p = -(f.n_inv * e.transpose()) - f.nis * &e * f.r;
                a_terms.push((k, p));
            }
            let fl = &g.c1 - &zero.c1;
            if fl.iter().any(|x| *x != 0.0) {
                let gl = f.c_hat_c1 * &fl * f.r;
                let hl = &fl * f.r + &g0.d12 * &gl;
                let ll = -((f.n_inv * fl.transpose() * &z0 + f.n_inv * g0.c1.transpose() * &hl)
                    * gi)
                    - f.nisb2 * &gl;
                c_list.push((k, fl, gl, hl, ll));
            }
        }
        let q_terms = quadratic_terms(&c_list, &f);
        Ok(AffineK {
            v0: *v0,
            ak0: f.k0.clone(),
            ck0: f.c_hat_0.clone(),
            bk: f.bk0.clone(),
            fixed,
            a_terms,
            c_terms: c_list
                .into_iter()
                .map(|(l, _, gl, _, ll)| (l, ll, gl))
                .collect(),
            q_terms,
        })
    }

    /// Writes `K` for the values `v` into `out`; allocates nothing. `false` (and `out`
    /// untouched) if a value outside the blocks moved: evaluate the formula instead.
    pub fn evaluate(&self, v: &PlantValues, out: &mut ControllerMatrices) -> bool {
        if self.fixed.iter().any(|&k| v[k] != self.v0[k]) {
            return false;
        }
        #[cfg(target_arch = "x86_64")]
        {
            if crate::linalg::cpu::has_avx2_fma() {
                // SAFETY: the CPU supports the features the function is compiled for.
                unsafe { self.assemble_avx2(v, out) };
                return true;
            }
        }
        self.assemble(v, out);
        true
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn assemble_avx2(&self, v: &PlantValues, out: &mut ControllerMatrices) {
        self.assemble(v, out)
    }

    #[inline(always)]
    fn assemble(&self, v: &PlantValues, out: &mut ControllerMatrices) {
        let delta = |k: usize| v[k] - self.v0[k];
        out.ak.copy_from(&self.ak0);
        out.ck.copy_from(&self.ck0);
        out.bk.copy_from(&self.bk);
        out.dk.fill(0.0);
        for (k, p) in &self.a_terms {
            let dk = delta(*k);
            if dk != 0.0 {
                axpy(&mut out.ak, dk, p);
            }
        }
        for (l, ll, gl) in &self.c_terms {
            let dl = delta(*l);
            if dl != 0.0 {
                axpy(&mut out.ak, dl, ll);
                axpy(&mut out.ck, dl, gl);
            }
        }
        for (l, l2, q) in &self.q_terms {
            let dd = delta(*l) * delta(*l2);
            if dd != 0.0 {
                axpy(&mut out.ak, dd, q);
            }
        }
    }

    /// How many `n x n` blocks a full evaluation may add (for the documentation and tests).
    pub fn blocks(&self) -> usize {
        self.a_terms.len() + self.c_terms.len() + self.q_terms.len()
    }
}
