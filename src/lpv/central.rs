//! One subsystem's central LPV controller `K(rho)` (eq. 25) at ANY `rho`, from the constant
//! Lyapunov pair. The whole controller, both subsystems assembled, is [`super::controller`].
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
//! preallocated buffers and allocates nothing. It evaluates the same formula rearranged around
//! the plant at the reference point `rho0` it was built with:
//!
//! ```text
//! A_K = Kc - N^-1 dA' - (N^-1 S) dA R - (N^-1 C1' (C1 R + D12 C^)) / gamma - (N^-1 S B2) C^
//! Kc  = N^-1 (-A0' - t1 / gamma - B^ C2 R) - (N^-1 S) A0 R,        dA = A(rho) - A(rho0)
//! ```
//!
//! `dA` is sparse (the Jacobian block, the weight poles, the rotation terms), so the two
//! `n x n x n` products of `A R` and `S A R` become a few rank-one updates, and when `C1` does not
//! change (weights independent of `d`) the last two terms are constant too. `B_K = N^-1 B^` is
//! constant. [`CentralController::evaluate_dense`] keeps the direct formula for the tests.

use super::augmented::{GenPlant, NU, NX, NY};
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

/// The constant pieces of one subsystem's formula, for the blocks of [`super::affine`].
pub(crate) struct FormulaPieces<'a> {
    pub gamma: f64,
    pub r: &'a DMatrix<f64>,
    pub n_inv: &'a DMatrix<f64>,
    pub nis: &'a DMatrix<f64>,
    pub nisb2: &'a DMatrix<f64>,
    pub c_hat_c1: &'a DMatrix<f64>,
    pub k0: &'a DMatrix<f64>,
    pub c_hat_0: &'a DMatrix<f64>,
    pub bk0: &'a DMatrix<f64>,
    pub a0: &'a DMatrix<f64>,
    pub c10: &'a DMatrix<f64>,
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
    /// The plant at the reference point: `A0`, `C1_0`.
    a0: DMatrix<f64>,
    c10: DMatrix<f64>,
    /// `N^-1 (-A0' - t1 / gamma - B^ C2 R) - N^-1 S A0 R`.
    k_const: DMatrix<f64>,
    /// `A_K` at the reference point (`k_const` plus the `C1_0` terms).
    k0: DMatrix<f64>,
    /// `C^` at the reference point.
    c_hat_0: DMatrix<f64>,
    /// `N^-1 S`, `N^-1 S B2`, `B_K = N^-1 B^`.
    nis: DMatrix<f64>,
    nisb2: DMatrix<f64>,
    bk0: DMatrix<f64>,
    // scratch
    c1r: DMatrix<f64>,
    z: DMatrix<f64>,
    tmp: DMatrix<f64>,
    a_hat: DMatrix<f64>,
    nic1t: DMatrix<f64>,
    /// `C1_0 R` and `N^-1 C1_0'`.
    c10r: DMatrix<f64>,
    nic1t0: DMatrix<f64>,
    /// `(dA R)'`: column `i` holds row `i` of `dA R` (only the rows where `dA` has entries).
    dar: DMatrix<f64>,
    dar_rows: Vec<bool>,
}

/// `c += alpha a b` (column-major), allocation-free.
fn mul_add(c: &mut DMatrix<f64>, alpha: f64, a: &DMatrix<f64>, b: &DMatrix<f64>) {
    let (m, k) = (a.nrows(), a.ncols());
    debug_assert_eq!((b.nrows(), c.nrows(), c.ncols()), (k, m, b.ncols()));
    crate::linalg::kernels::mul_add(c.as_mut_slice(), alpha, a.as_slice(), b.as_slice(), m, k)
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
        let nis = &n_inv * s;
        let k_const = &n_inv * (-g.a.transpose() - &t1 / gamma - &bc2r) - &nis * &g.a * r;
        let nisb2 = &n_inv * &sb2;
        let bk0 = &n_inv * &b_hat;
        let nu = g.b2.ncols();
        let mut cc = CentralController {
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
            a0: g.a.clone(),
            c10: g.c1.clone(),
            k0: k_const.clone(),
            k_const,
            c_hat_0: DMatrix::zeros(nu, n),
            nis,
            nisb2,
            bk0,
            c1r: DMatrix::zeros(nz, n),
            z: DMatrix::zeros(nz, n),
            tmp: DMatrix::zeros(n, n),
            a_hat: DMatrix::zeros(n, n),
            nic1t: DMatrix::zeros(n, nz),
            c10r: &g.c1 * r,
            nic1t0: DMatrix::zeros(n, nz),
            dar: DMatrix::zeros(n, n),
            dar_rows: vec![false; n],
        };
        cc.nic1t0 = &cc.n_inv * g.c1.transpose();
        let mut k0 = cc.k_const.clone();
        let mut ch = DMatrix::zeros(nu, n);
        cc.c1_terms(&g.c1, &g.d12, &mut k0, &mut ch);
        cc.k0 = k0;
        cc.c_hat_0 = ch;
        Ok(cc)
    }

    pub(crate) fn pieces(&self) -> FormulaPieces<'_> {
        FormulaPieces {
            gamma: self.gamma,
            r: &self.r,
            n_inv: &self.n_inv,
            nis: &self.nis,
            nisb2: &self.nisb2,
            c_hat_c1: &self.c_hat_c1,
            k0: &self.k0,
            c_hat_0: &self.c_hat_0,
            bk0: &self.bk0,
            a0: &self.a0,
            c10: &self.c10,
        }
    }

    /// Adds the `C1`-dependent terms `-(N^-1 C1' (C1 R + D12 C^)) / gamma - (N^-1 S B2) C^` to
    /// `ak` and writes `C^` into `ck`. `C1 R` and `N^-1 C1'` are updated from their values at
    /// the reference point entry by entry of `C1 - C1_0` (a few weight gains). Allocates nothing.
    fn c1_terms(
        &mut self,
        c1: &DMatrix<f64>,
        d12: &DMatrix<f64>,
        ak: &mut DMatrix<f64>,
        ck: &mut DMatrix<f64>,
    ) {
        let gi = 1.0 / self.gamma;
        let (n, nz) = (self.n_inv.nrows(), c1.nrows());
        self.c1r.copy_from(&self.c10r);
        self.nic1t.copy_from(&self.nic1t0);
        let (c1s, c10) = (c1.as_slice(), self.c10.as_slice());
        let (rr, ninv) = (self.r.as_slice(), self.n_inv.as_slice());
        let (c1r, nic1t) = (self.c1r.as_mut_slice(), self.nic1t.as_mut_slice());
        for m in 0..n {
            for l in 0..nz {
                let delta = c1s[l + m * nz] - c10[l + m * nz];
                if delta != 0.0 {
                    // row l of C1 R += delta R[m, :] (= R[:, m], R symmetric)
                    for (k, y) in rr[m * n..(m + 1) * n].iter().enumerate() {
                        c1r[l + k * nz] += delta * y;
                    }
                    // column l of N^-1 C1' += delta N^-1[:, m]
                    for (x, y) in nic1t[l * n..(l + 1) * n]
                        .iter_mut()
                        .zip(&ninv[m * n..(m + 1) * n])
                    {
                        *x += delta * y;
                    }
                }
            }
        }
        // small products by our own loops: nalgebra's gemm hands products of this size to
        // matrixmultiply, which allocates packing buffers on every call
        ck.copy_from(&self.c_hat0);
        mul_add(ck, 1.0, &self.c_hat_c1, &self.c1r);
        self.z.copy_from(&self.c1r);
        mul_add(&mut self.z, 1.0, d12, ck);
        mul_add(ak, -gi, &self.nic1t, &self.z);
        mul_add(ak, -1.0, &self.nisb2, ck);
    }

    /// Writes `K(rho)` for the frozen plant `g` (= `G(rho)`) into `out`, by the rearranged
    /// formula of the module documentation. Allocates nothing.
    pub fn evaluate(&mut self, g: &GenPlant, out: &mut ControllerMatrices) {
        #[cfg(target_arch = "x86_64")]
        {
            if crate::linalg::cpu::has_avx2_fma() {
                // SAFETY: the CPU supports the features the function is compiled for.
                return unsafe { self.evaluate_avx2(g, out) };
            }
        }
        self.evaluate_impl(g, out)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn evaluate_avx2(&mut self, g: &GenPlant, out: &mut ControllerMatrices) {
        self.evaluate_impl(g, out)
    }

    #[inline(always)]
    fn evaluate_impl(&mut self, g: &GenPlant, out: &mut ControllerMatrices) {
        let n = self.r.nrows();
        if g.c1 == self.c10 {
            out.ak.copy_from(&self.k0);
            out.ck.copy_from(&self.c_hat_0);
        } else {
            out.ak.copy_from(&self.k_const);
            self.c1_terms(&g.c1, &g.d12, &mut out.ak, &mut out.ck);
        }
        // dA = A - A0, entry by entry (column-major slices throughout): -N^-1 dA' is a column
        // update per entry; the rows of dA R are kept transposed (R is symmetric, so row i of
        // dA R is sum_j dA_ij R[:, j]), one contiguous column per touched row.
        self.dar_rows.iter_mut().for_each(|x| *x = false);
        let (ga, a0) = (g.a.as_slice(), self.a0.as_slice());
        let ninv = self.n_inv.as_slice();
        let rr = self.r.as_slice();
        let ak = out.ak.as_mut_slice();
        let dar = self.dar.as_mut_slice();
        for j in 0..n {
            for i in 0..n {
                let delta = ga[i + j * n] - a0[i + j * n];
                if delta != 0.0 {
                    // (dA')(j, i) = delta: column i of N^-1 dA' is delta N^-1[:, j]
                    for (x, y) in ak[i * n..(i + 1) * n]
                        .iter_mut()
                        .zip(&ninv[j * n..(j + 1) * n])
                    {
                        *x -= delta * y;
                    }
                    let col = &mut dar[i * n..(i + 1) * n];
                    if !self.dar_rows[i] {
                        self.dar_rows[i] = true;
                        col.fill(0.0);
                    }
                    for (x, y) in col.iter_mut().zip(&rr[j * n..(j + 1) * n]) {
                        *x += delta * y;
                    }
                }
            }
        }
        // -(N^-1 S) dA R: for each touched row i, column c of A_K -= (dA R)(i, c) (N^-1 S)[:, i]
        let nis = self.nis.as_slice();
        for i in 0..n {
            if self.dar_rows[i] {
                let nis_i = &nis[i * n..(i + 1) * n];
                for c in 0..n {
                    let x = dar[c + i * n];
                    if x != 0.0 {
                        for (y, z) in ak[c * n..(c + 1) * n].iter_mut().zip(nis_i) {
                            *y -= x * z;
                        }
                    }
                }
            }
        }
        out.bk.copy_from(&self.bk0);
        out.dk.fill(0.0);
    }

    /// [`Self::evaluate`] by the direct formula (all products dense): the tests' yardstick.
    pub fn evaluate_dense(&mut self, g: &GenPlant, out: &mut ControllerMatrices) {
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

/// The constant closed-loop Lyapunov matrix of eq. (27) of a controller assembled from
/// decoupled subsystems, in coordinates `(x, x_K)`: each part's `P = [S N; N' -N' R]`
/// ([`CentralController::lyapunov_blocks`]) placed block diagonally (controller state in the
/// parts' order), the plant block taken back to `x` through the subsystem states `x~ = q x`.
pub fn assembled_lyapunov<'a>(
    parts: impl Iterator<Item = &'a CentralController>,
    q: &DMatrix<f64>,
) -> DMatrix<f64> {
    let n = q.nrows();
    let (mut s_s, mut n_s, mut w_s) = (
        DMatrix::zeros(n, n),
        DMatrix::zeros(n, n),
        DMatrix::zeros(n, n),
    );
    let mut off = 0;
    for cc in parts {
        let (s, nm, w) = cc.lyapunov_blocks();
        let m = s.nrows();
        s_s.view_mut((off, off), (m, m)).copy_from(&s);
        n_s.view_mut((off, off), (m, m)).copy_from(&nm);
        w_s.view_mut((off, off), (m, m)).copy_from(&w);
        off += m;
    }
    let mut p = DMatrix::zeros(2 * n, 2 * n);
    p.view_mut((0, 0), (n, n))
        .copy_from(&(q.transpose() * &s_s * q));
    let qn = q.transpose() * &n_s;
    p.view_mut((n, 0), (n, n)).copy_from(&qn.transpose());
    p.view_mut((0, n), (n, n)).copy_from(&qn);
    p.view_mut((n, n), (n, n)).copy_from(&w_s);
    p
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
