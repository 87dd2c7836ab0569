//! One zero-order-hold step without forming the discrete matrices: the action of the
//! exponential on one vector,
//!
//! ```text
//! [x(t+h); e] = exp(M) [x(t); e],     M = [A h  B h; 0 0]     (Van Loan's augmented matrix)
//! ```
//!
//! by the truncated Taylor series with `s` sub-steps, `T_m(M / s)^s [x; e]`, the degree `m` and
//! `s` chosen from the 1-norm of the balanced `M` so that the backward error is below the unit
//! roundoff, with the early termination test of A. H. Al-Mohy and N. J. Higham, "Computing the
//! action of the matrix exponential, with an application to exponential integrators", SIAM J.
//! Sci. Comput. 33(2), 2011 (algorithm 3.2; `theta_m` for double precision from N. J. Higham and
//! A. H. Al-Mohy, "Computing matrix functions", Acta Numerica 19, 2010, table A.3).
//!
//! Why: when `rho` moves every step, `K(rho)` changes every step and its `Phi, Gamma` would
//! serve one step only. Forming them (see [`super::expm`]) costs about six `(n x n)(n x n+m)`
//! products and a solve with `n + m` right-hand sides; the action costs about twenty
//! matrix-vector products. The 1-norm bounds the quantities `||M^p||^(1/p)` the method
//! needs, so the choice is conservative; balancing first (an exact power-of-two similarity)
//! cuts the norm of our controllers about tenfold.

use nalgebra::DMatrix;

/// `(m, theta_m)`: the Taylor degree `m` is accurate to double precision for `||M / s||_1 <=
/// theta_m` (Higham & Al-Mohy 2010, table A.3, as printed there).
const THETA: [(usize, f64); 35] = [
    (1, 2.29e-16),
    (2, 2.58e-8),
    (3, 1.39e-5),
    (4, 3.40e-4),
    (5, 2.40e-3),
    (6, 9.07e-3),
    (7, 2.38e-2),
    (8, 5.00e-2),
    (9, 8.96e-2),
    (10, 1.44e-1),
    (11, 2.14e-1),
    (12, 3.00e-1),
    (13, 4.00e-1),
    (14, 5.14e-1),
    (15, 6.41e-1),
    (16, 7.81e-1),
    (17, 9.31e-1),
    (18, 1.09),
    (19, 1.26),
    (20, 1.44),
    (21, 1.62),
    (22, 1.82),
    (23, 2.01),
    (24, 2.22),
    (25, 2.43),
    (26, 2.64),
    (27, 2.86),
    (28, 3.08),
    (29, 3.31),
    (30, 3.54),
    (35, 4.70),
    (40, 6.00),
    (45, 7.20),
    (50, 8.50),
    (55, 9.90),
];

/// Above this many matrix-vector products the action costs more than forming `Phi, Gamma`
/// once (about six products of `n x (n + m)` and a solve): the caller forms them instead.
pub const MAX_PRODUCTS: usize = 120;

/// The degree `m` and the number of sub-steps `s` minimising the products `m s` for a
/// balanced 1-norm `norm` (the smallest `m` among equals); `(0, 0)` for a zero matrix.
pub fn degree_and_substeps(norm: f64) -> (usize, usize) {
    if norm == 0.0 {
        return (0, 0);
    }
    let mut best = (usize::MAX, 0, 0);
    for &(m, theta) in &THETA {
        let s = (norm / theta).ceil().max(1.0);
        let cost = (m as f64) * s;
        if cost < best.0 as f64 {
            best = (cost as usize, m, s as usize);
        }
    }
    (best.1, best.2)
}

/// Why the action was not taken.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ActionError {
    /// It would take more than [`MAX_PRODUCTS`] products (`||M||` too large): form the
    /// discrete matrices instead.
    TooCostly { products: usize },
    /// The argument, the state or the input is not finite.
    NotFinite,
    /// The result is not finite (the state left the finite range).
    ResultNotFinite,
}

/// Buffers for the action on `[A h B h; 0 0]` with `A` of size `n` and `B` of `m` columns.
#[derive(Debug, Clone)]
pub struct ZohAction {
    n: usize,
    /// The balanced augmented matrix, `(n + m) x (n + m)`, column-major, and its top `n`
    /// rows (the others are zero) as an `n x (n + m)` matrix.
    bal: DMatrix<f64>,
    top: DMatrix<f64>,
    scale: Vec<f64>,
    inv_scale: Vec<f64>,
    /// The sub-step's start `b`, the sum `f`, the current term and the next (length `n + m`;
    /// the bottom `m` entries of the terms after the first are zero).
    b: Vec<f64>,
    f: Vec<f64>,
    term: Vec<f64>,
    next: Vec<f64>,
}

impl ZohAction {
    pub fn new(n: usize, m: usize) -> Self {
        let nm = n + m;
        ZohAction {
            n,
            bal: DMatrix::zeros(nm, nm),
            top: DMatrix::zeros(n, nm),
            scale: vec![1.0; nm],
            inv_scale: vec![1.0; nm],
            b: vec![0.0; nm],
            f: vec![0.0; nm],
            term: vec![0.0; nm],
            next: vec![0.0; nm],
        }
    }

    /// `x_next = Phi x + Gamma e` for the augmented argument `aug = [A h B h; 0 0]` (rows `n..`
    /// zero, as [`crate::lpv::sampled::augmented_argument`] fills it). Nothing is written on `Err`.
    pub fn apply(
        &mut self,
        aug: &DMatrix<f64>,
        x: &[f64],
        e: &[f64],
        x_next: &mut [f64],
    ) -> Result<(), ActionError> {
        #[cfg(target_arch = "x86_64")]
        {
            if super::cpu::has_avx2_fma() {
                // SAFETY: the CPU supports the features the function is compiled for.
                return unsafe { self.apply_avx2(aug, x, e, x_next) };
            }
        }
        self.apply_impl(aug, x, e, x_next)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn apply_avx2(
        &mut self,
        aug: &DMatrix<f64>,
        x: &[f64],
        e: &[f64],
        x_next: &mut [f64],
    ) -> Result<(), ActionError> {
        self.apply_impl(aug, x, e, x_next)
    }

    // Every step is `#[inline(always)]`: the target_feature copy above compiles them as one body.
    #[inline(always)]
    fn apply_impl(
        &mut self,
        aug: &DMatrix<f64>,
        x: &[f64],
        e: &[f64],
        x_next: &mut [f64],
    ) -> Result<(), ActionError> {
        let n = self.n;
        let nm = self.b.len();
        assert_eq!(aug.shape(), (nm, nm), "ZohAction: argument size");
        assert_eq!((x.len(), e.len(), x_next.len()), (n, nm - n, n));
        if !aug.iter().chain(x).chain(e).all(|v| v.is_finite()) {
            return Err(ActionError::NotFinite);
        }
        super::balance::balance_warm(
            nm,
            aug.as_slice(),
            self.bal.as_mut_slice(),
            &mut self.scale,
            &mut self.inv_scale,
        );
        let mut norm = 0.0f64;
        for (dst, src) in self
            .top
            .as_mut_slice()
            .chunks_exact_mut(n)
            .zip(self.bal.as_slice().chunks_exact(nm))
        {
            dst.copy_from_slice(&src[..n]);
            norm = norm.max(dst.iter().map(|v| v.abs()).sum::<f64>());
        }
        let (deg, s) = degree_and_substeps(norm);
        if deg * s > MAX_PRODUCTS {
            return Err(ActionError::TooCostly { products: deg * s });
        }
        // b = D^-1 [x; e] (exp(M) = D exp(D^-1 M D) D^-1)
        for ((b, v), r) in self
            .b
            .iter_mut()
            .zip(x.iter().chain(e))
            .zip(&self.inv_scale)
        {
            *b = v * r;
        }
        self.taylor_substeps(deg, s);
        if !self.b[..n].iter().all(|v| v.is_finite()) {
            return Err(ActionError::ResultNotFinite);
        }
        for ((y, b), d) in x_next.iter_mut().zip(&self.b[..n]).zip(&self.scale) {
            *y = b * d;
        }
        Ok(())
    }

    /// `b <- T_deg(M / s)^s b`: `s` sub-steps of the Taylor series truncated at degree `deg`,
    /// each stopped early once two consecutive terms fall below the unit roundoff of the sum
    /// (Al-Mohy & Higham's test, algorithm 3.2), with `M`'s top rows in `self.top`.
    #[inline(always)]
    fn taylor_substeps(&mut self, deg: usize, s: usize) {
        let (n, nm) = (self.n, self.b.len());
        let top = self.top.as_slice();
        let tol = f64::EPSILON / 2.0; // the unit roundoff 2^-53
        let inv_s = 1.0 / s as f64;
        for _ in 0..s {
            self.f.copy_from_slice(&self.b);
            self.term.copy_from_slice(&self.b);
            let mut c1 = inf_norm(&self.b[..n]);
            for j in 1..=deg {
                // next = M term / (s j): the first term has the held input below, later ones
                // have zero bottom rows, so their products need only the first n columns
                let used = if j == 1 { nm } else { n };
                let c = inv_s / j as f64;
                for t in &mut self.term[..used] {
                    *t *= c;
                }
                let next = &mut self.next[..n];
                super::kernels::mat_vec(next, &top[..used * n], &self.term[..used]);
                self.term[..n].copy_from_slice(next);
                self.term[n..].fill(0.0);
                for (f, t) in self.f[..n].iter_mut().zip(next.iter()) {
                    *f += t;
                }
                let c2 = inf_norm(next);
                if c1 + c2 <= tol * inf_norm(&self.f[..n]) {
                    break;
                }
                c1 = c2;
            }
            self.b[..n].copy_from_slice(&self.f[..n]);
        }
    }
}

fn inf_norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::expm::Expm;

    fn argument(n: usize, m: usize, scale: f64, seed: u64) -> DMatrix<f64> {
        let mut seed = seed;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let mut aug = DMatrix::zeros(n + m, n + m);
        for j in 0..n + m {
            for i in 0..n {
                // badly scaled rows and columns, like the controllers
                aug[(i, j)] = rnd() * scale * 10f64.powi((i as i32 % 4) - (j as i32 % 3));
            }
            if j < n {
                aug[(j, j)] -= 3.0 * scale;
            }
        }
        aug
    }

    /// Against the Pade exponential (an independent method: rational approximant and a
    /// solve, where this is a polynomial), over norms that pick one to many sub-steps.
    #[test]
    fn matches_the_formed_exponential() {
        let (n, m) = (16, 4);
        let mut ex = Expm::with_zero_rows(n + m, n);
        let mut substeps = std::collections::BTreeSet::new();
        let mut refused = 0;
        for (k, &scale) in [1e-6, 1e-4, 1e-3, 3e-3, 0.01, 0.015, 0.02, 0.025, 0.03, 0.1]
            .iter()
            .enumerate()
        {
            // fresh buffers: the balancing starts from D = I, as below
            let mut act = ZohAction::new(n, m);
            let aug = argument(n, m, scale, 7 + k as u64);
            let mut bal = aug.clone();
            let mut d = vec![1.0; n + m];
            crate::linalg::balance::balance_in_place(n + m, bal.as_mut_slice(), &mut d);
            let norm = (0..n + m)
                .map(|j| bal.column(j).iter().map(|v| v.abs()).sum::<f64>())
                .fold(0.0, f64::max);
            let (deg, s) = degree_and_substeps(norm);
            let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin()).collect();
            let e: Vec<f64> = (0..m).map(|i| 1.0 - 0.3 * i as f64).collect();
            let full = ex.compute(&aug).unwrap().clone();
            let xe: Vec<f64> = x.iter().chain(&e).copied().collect();
            let want: Vec<f64> = (0..n)
                .map(|i| (0..n + m).map(|j| full[(i, j)] * xe[j]).sum())
                .collect();
            let mut got = vec![0.0; n];
            if deg * s > MAX_PRODUCTS {
                assert_eq!(
                    act.apply(&aug, &x, &e, &mut got),
                    Err(ActionError::TooCostly { products: deg * s })
                );
                refused += 1;
                continue;
            }
            act.apply(&aug, &x, &e, &mut got).unwrap();
            let big = want.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let err = want
                .iter()
                .zip(&got)
                .fold(0.0f64, |a, (w, g)| a.max((w - g).abs()))
                / big;
            assert!(err < 1e-12, "scale {scale}: relative difference {err:e}");
            substeps.insert(s);
            println!("scale {scale}: norm {norm:.3}, {deg} x {s}, error {err:.1e}");
        }
        assert!(
            substeps.len() >= 2,
            "sub-step counts exercised: {substeps:?}"
        );
        assert!(refused >= 1, "the cost limit was not exercised");
    }

    #[test]
    fn zero_argument_is_the_identity_and_bad_input_is_refused() {
        let (n, m) = (8, 2);
        let mut act = ZohAction::new(n, m);
        let x: Vec<f64> = (0..n).map(|i| i as f64 - 3.0).collect();
        let mut got = vec![0.0; n];
        act.apply(&DMatrix::zeros(n + m, n + m), &x, &[1.0, 2.0], &mut got)
            .unwrap();
        assert_eq!(got, x);
        let mut huge = argument(n, m, 1.0, 3);
        huge *= 1e4;
        assert!(matches!(
            act.apply(&huge, &x, &[1.0, 2.0], &mut got),
            Err(ActionError::TooCostly { .. })
        ));
        let mut nan = argument(n, m, 1.0, 3);
        nan[(0, 0)] = f64::NAN;
        assert_eq!(
            act.apply(&nan, &x, &[1.0, 2.0], &mut got),
            Err(ActionError::NotFinite)
        );
        assert_eq!(got, x, "nothing written on Err");
    }

    #[test]
    fn degree_choice_minimises_the_products() {
        assert_eq!(degree_and_substeps(0.0), (0, 0));
        // below theta_5 five terms do
        assert_eq!(degree_and_substeps(2.0e-3), (5, 1));
        // 2.0 <= theta_23 = 2.01: one step of degree 23 beats any split
        assert_eq!(degree_and_substeps(2.0), (23, 1));
        // 40: 5 x 50 (250 products) beats 5 x 55, 6 x 45 and 7 x 40
        assert_eq!(degree_and_substeps(40.0), (50, 5));
    }
}
