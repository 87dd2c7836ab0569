//! The matrix exponential for the controller's zero-order-hold discretisation, in reusable
//! buffers: balancing (exact power-of-two similarity, Parlett & Reinsch), then Higham's
//! scaling and squaring with the [m/m] Pade approximant chosen from the 1-norm (N. J. Higham,
//! "The scaling and squaring method for the matrix exponential revisited", SIAM J. Matrix Anal.
//! Appl. 26(4), 2005, algorithm 2.3).
//!
//! Why not nalgebra's `exp`: it is the 2009 variant whose exact-norm estimates of `A^4, A^6,
//! A^8` cost several extra products, it allocates, and with static sizes it multiplies without
//! the blocked kernels (about 6 us per 20 x 20 product against 0.8 us for `gemm`). Balancing
//! cuts the norm of our controllers about tenfold, so one exponential over 1 ms is a degree-9
//! approximant without squaring. `tests` checks it against nalgebra's `exp`.

use nalgebra::DMatrix;

// Pade coefficients b_k (Higham 2005, eq. 2.7 / table 2.1) and the 1-norm bounds theta_m below
// which the [m/m] approximant is accurate to double precision.
const PADE3: [f64; 4] = [120.0, 60.0, 12.0, 1.0];
const PADE5: [f64; 6] = [30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0];
const PADE7: [f64; 8] = [
    17297280.0, 8648640.0, 1995840.0, 277200.0, 25200.0, 1512.0, 56.0, 1.0,
];
const PADE9: [f64; 10] = [
    17643225600.0,
    8821612800.0,
    2075673600.0,
    302702400.0,
    30270240.0,
    2162160.0,
    110880.0,
    3960.0,
    90.0,
    1.0,
];
const PADE13: [f64; 14] = [
    64764752532480000.0,
    32382376266240000.0,
    7771770303897600.0,
    1187353796428800.0,
    129060195264000.0,
    10559470521600.0,
    670442572800.0,
    33522128640.0,
    1323241920.0,
    40840800.0,
    960960.0,
    16380.0,
    182.0,
    1.0,
];
// Higham (2005), Table 2.3, as printed (more digits than an f64 holds).
#[allow(clippy::excessive_precision)]
const THETA: [(usize, f64); 4] = [
    (3, 1.495585217958292e-2),
    (5, 2.539398330063230e-1),
    (7, 9.504178996162932e-1),
    (9, 2.097847961257068),
];
const THETA13: f64 = 5.371920351148152;

/// The coefficients of the [m/m] approximant of degree `deg` (3, 5, 7 or 9).
fn pade_coefficients(deg: usize) -> &'static [f64] {
    match deg {
        3 => &PADE3,
        5 => &PADE5,
        7 => &PADE7,
        _ => &PADE9,
    }
}

/// Buffers for `exp` of `n x n` matrices.
#[derive(Debug, Clone)]
pub struct Expm {
    n: usize,
    a: DMatrix<f64>,
    a2: DMatrix<f64>,
    a4: DMatrix<f64>,
    a6: DMatrix<f64>,
    pow: DMatrix<f64>,
    u: DMatrix<f64>,
    v: DMatrix<f64>,
    w: DMatrix<f64>,
    x: DMatrix<f64>,
    scale: Vec<f64>,
    inv_scale: Vec<f64>,
    /// Rows `top..` of the argument are zero (Van Loan's augmented matrix `[A B; 0 0]`): the
    /// Pade denominator is block triangular and only its `top x top` block is factorised.
    top: usize,
    p: DMatrix<f64>,
    rhs: DMatrix<f64>,
    // top-row buffers (t x n) of the structured path
    p_v: DMatrix<f64>,
    p_w: DMatrix<f64>,
    p_pow: DMatrix<f64>,
    p_tmp: DMatrix<f64>,
}

// On the contiguous storage: nalgebra's element iterators do not vectorise.
fn add_scaled(dst: &mut DMatrix<f64>, src: &DMatrix<f64>, c: f64) {
    for (d, s) in dst.as_mut_slice().iter_mut().zip(src.as_slice()) {
        *d += c * s;
    }
}

/// `dst = A6 (c0 A6 + c1 A4 + c2 A2) + c3 A6 + c4 A4 + c5 A2 + c6 I` (the two halves of the
/// degree-13 Pade approximant), with `scratch` for the inner sum.
fn even_poly13(
    dst: &mut DMatrix<f64>,
    scratch: &mut DMatrix<f64>,
    a6: &DMatrix<f64>,
    a4: &DMatrix<f64>,
    a2: &DMatrix<f64>,
    c: [f64; 7],
) {
    scratch.fill(0.0);
    add_scaled(scratch, a6, c[0]);
    add_scaled(scratch, a4, c[1]);
    add_scaled(scratch, a2, c[2]);
    dst.gemm(1.0, a6, scratch, 0.0);
    add_scaled(dst, a6, c[3]);
    add_scaled(dst, a4, c[4]);
    add_scaled(dst, a2, c[5]);
    add_identity(dst, c[6]);
}

fn add_identity(dst: &mut DMatrix<f64>, c: f64) {
    for i in 0..dst.nrows() {
        dst[(i, i)] += c;
    }
}

impl Expm {
    pub fn new(n: usize) -> Self {
        Self::with_zero_rows(n, n)
    }

    /// For arguments whose rows `top..n` are zero, e.g. `[A B; 0 0]` with `A` of size `top`.
    pub fn with_zero_rows(n: usize, top: usize) -> Self {
        assert!(top <= n);
        let z = || DMatrix::zeros(n, n);
        Expm {
            n,
            a: z(),
            a2: z(),
            a4: z(),
            a6: z(),
            pow: z(),
            u: z(),
            v: z(),
            w: z(),
            x: z(),
            scale: vec![1.0; n],
            inv_scale: vec![1.0; n],
            top,
            p: DMatrix::zeros(top, top),
            rhs: DMatrix::zeros(top, n),
            p_v: DMatrix::zeros(top, n),
            p_w: DMatrix::zeros(top, n),
            p_pow: DMatrix::zeros(top, n),
            p_tmp: DMatrix::zeros(top, n),
        }
    }

    /// `exp(m)`, or `None` if `m` is not finite or the Pade denominator is singular.
    pub fn compute(&mut self, m: &DMatrix<f64>) -> Option<&DMatrix<f64>> {
        #[cfg(target_arch = "x86_64")]
        {
            if super::cpu::has_avx2_fma() {
                // SAFETY: the CPU supports the features the function is compiled for.
                return unsafe { self.compute_avx2(m) };
            }
        }
        self.compute_impl(m)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn compute_avx2(&mut self, m: &DMatrix<f64>) -> Option<&DMatrix<f64>> {
        self.compute_impl(m)
    }

    // Every step is `#[inline(always)]`: the target_feature copy above compiles them as one body.
    #[inline(always)]
    fn compute_impl(&mut self, m: &DMatrix<f64>) -> Option<&DMatrix<f64>> {
        let n = self.n;
        assert_eq!(m.shape(), (n, n));
        if m.rows(self.top, n - self.top).iter().any(|&x| x != 0.0) {
            return None; // not the structure this workspace was made for
        }
        // Balance, warm-started from the previous call's scaling (the controller changes
        // little between calls, so one or two sweeps suffice).
        super::balance::balance_warm(
            n,
            m.as_slice(),
            self.a.as_mut_slice(),
            &mut self.scale,
            &mut self.inv_scale,
        );
        let norm = self
            .a
            .as_slice()
            .chunks_exact(n)
            .map(|c| c.iter().map(|x| x.abs()).sum::<f64>())
            .fold(0.0, f64::max);
        if !norm.is_finite() {
            return None;
        }
        let t = self.top;
        if t < n {
            if let Some(&(deg, _)) = THETA.iter().find(|(_, th)| norm <= *th) {
                return self.pade_top_rows(deg);
            }
        }
        self.a2.gemm(1.0, &self.a, &self.a, 0.0);
        let squarings = self.pade_terms(norm);
        self.solve_and_square(squarings).then_some(&self.x)
    }

    /// Higham's algorithm 2.3, steps 1-2: the degree from the 1-norm of `A` (in `self.a`, with
    /// `A^2` in `self.a2`), for degree 13 the scaling `A / 2^s`; the approximant's odd part `U`
    /// and even part `V` into `self.u`, `self.v`. Returns the number of squarings `s`.
    #[inline(always)]
    fn pade_terms(&mut self, norm: f64) -> u32 {
        let mut squarings = 0;
        if let Some(&(deg, _)) = THETA.iter().find(|(_, t)| norm <= *t) {
            let b = pade_coefficients(deg);
            // U = A sum_{k even} b_{k+1} A^k, V = sum_{k even} b_k A^k
            // W (U before the final product with A) and V, from A^0 = I and A^2, A^4, ...
            self.w.fill(0.0);
            self.v.fill(0.0);
            add_identity(&mut self.v, b[0]);
            add_identity(&mut self.w, b[1]);
            self.pow.copy_from(&self.a2);
            let mut k = 2;
            loop {
                add_scaled(&mut self.v, &self.pow, b[k]);
                add_scaled(&mut self.w, &self.pow, b[k + 1]);
                if k + 2 > deg {
                    break;
                }
                self.x.gemm(1.0, &self.pow, &self.a2, 0.0);
                std::mem::swap(&mut self.x, &mut self.pow);
                k += 2;
            }
            self.u.gemm(1.0, &self.a, &self.w, 0.0);
        } else {
            squarings = ((norm / THETA13).log2().ceil()).max(0.0) as u32;
            let sc = 0.5f64.powi(squarings as i32);
            self.a.as_mut_slice().iter_mut().for_each(|x| *x *= sc);
            self.a2
                .as_mut_slice()
                .iter_mut()
                .for_each(|x| *x *= sc * sc);
            self.a4.gemm(1.0, &self.a2, &self.a2, 0.0);
            self.a6.gemm(1.0, &self.a4, &self.a2, 0.0);
            let b = &PADE13;
            // W = A6 (b13 A6 + b11 A4 + b9 A2) + b7 A6 + b5 A4 + b3 A2 + b1 I, U = A W
            even_poly13(
                &mut self.w,
                &mut self.pow,
                &self.a6,
                &self.a4,
                &self.a2,
                [b[13], b[11], b[9], b[7], b[5], b[3], b[1]],
            );
            self.u.gemm(1.0, &self.a, &self.w, 0.0);
            // V = A6 (b12 A6 + b10 A4 + b8 A2) + b6 A6 + b4 A4 + b2 A2 + b0 I
            even_poly13(
                &mut self.v,
                &mut self.pow,
                &self.a6,
                &self.a4,
                &self.a2,
                [b[12], b[10], b[8], b[6], b[4], b[2], b[0]],
            );
        }
        squarings
    }

    /// Steps 3-4: `(V - U) X = V + U` (for rows `top..` zero, block triangular: only the top
    /// block is factorised), `X` squared `squarings` times and the balancing undone, into
    /// `self.x`; `false` if `V - U` is singular.
    #[inline(always)]
    fn solve_and_square(&mut self, squarings: u32) -> bool {
        let (n, t) = (self.n, self.top);
        // (V - U) X = V + U
        for ((w, x), (v, u)) in self
            .w
            .as_mut_slice()
            .iter_mut()
            .zip(self.x.as_mut_slice().iter_mut())
            .zip(self.v.as_slice().iter().zip(self.u.as_slice()))
        {
            *w = v - u;
            *x = v + u;
        }
        if t == n {
            if !gauss_jordan_solve(&mut self.w, &mut self.x) {
                return false;
            }
        } else {
            // With rows t.. of the argument zero, U's are zero and V's are b0 [0 I], so
            // V - U = [P Q; 0 b0 I], V + U = [R1 R2; 0 b0 I] and X = [P^-1 R1, P^-1 (R2 - Q); 0 I].
            self.p.copy_from(&self.w.view((0, 0), (t, t)));
            self.rhs.copy_from(&self.x.view((0, 0), (t, n)));
            for j in t..n {
                for i in 0..t {
                    self.rhs[(i, j)] -= self.w[(i, j)];
                }
            }
            if !gauss_jordan_solve(&mut self.p, &mut self.rhs) {
                return false;
            }
            self.x.view_mut((0, 0), (t, n)).copy_from(&self.rhs);
            self.x.view_mut((t, 0), (n - t, n)).fill(0.0);
            for j in t..n {
                self.x[(j, j)] = 1.0;
            }
        }
        for _ in 0..squarings {
            self.pow.gemm(1.0, &self.x, &self.x, 0.0);
            std::mem::swap(&mut self.pow, &mut self.x);
        }
        // exp(A) = D exp(D^-1 A D) D^-1
        for (j, col) in self.x.as_mut_slice().chunks_exact_mut(n).enumerate() {
            let sj = 1.0 / self.scale[j]; // powers of two: exact
            for (x, si) in col.iter_mut().zip(&self.scale) {
                *x *= si * sj;
            }
        }
        true
    }

    /// The [m/m] Pade approximant without squaring for an argument `[A B; 0 0]` whose rows
    /// `top..` are zero (balanced, in `self.a`), working on the top `t` rows only: every power
    /// `A^k`, `k >= 1`, has zero bottom rows, so each product is `(t x t)(t x n)` instead of
    /// `(n x n)(n x n)`. With `W = b1 I + sum b_(k+1) A^k` and `V = b0 I + sum b_k A^k`:
    /// `U_top = A_tt W_top + b1 [0 A_top,t..]`, `V_bottom = b0 [0 I]`, `U_bottom = 0`, and
    /// `(V - U) X = V + U` gives `X_top = P^-1 [V_tt + U_tt, 2 U_top,t..]`, `P = V_tt - U_tt`.
    #[inline(always)]
    fn pade_top_rows(&mut self, deg: usize) -> Option<&DMatrix<f64>> {
        let (n, t) = (self.n, self.top);
        let b = pade_coefficients(deg);
        let at = self.a.rows(0, t);
        // a2 (top rows) = A_top[:, :t] A_top
        self.rhs.gemm(1.0, &at.columns(0, t), &at, 0.0); // rhs: scratch for A^2_top
        let vt = &mut self.p_v;
        let wt = &mut self.p_w;
        vt.fill(0.0);
        wt.fill(0.0);
        for i in 0..t {
            vt[(i, i)] = b[0];
            wt[(i, i)] = b[1];
        }
        self.p_pow.copy_from(&self.rhs);
        let mut k = 2;
        loop {
            for ((v, w), x) in vt
                .as_mut_slice()
                .iter_mut()
                .zip(wt.as_mut_slice().iter_mut())
                .zip(self.p_pow.as_slice())
            {
                *v += b[k] * x;
                *w += b[k + 1] * x;
            }
            if k + 2 > deg {
                break;
            }
            self.p_tmp
                .gemm(1.0, &self.p_pow.columns(0, t), &self.rhs, 0.0);
            std::mem::swap(&mut self.p_tmp, &mut self.p_pow);
            k += 2;
        }
        // U_top = A_tt W_top + b1 [0 | A_top[:, t..]]
        let ut = &mut self.p_tmp;
        ut.gemm(1.0, &at.columns(0, t), &*wt, 0.0);
        {
            // column-major slices: column j of the t-row buffers is [j t, (j + 1) t)
            let (ut, vt) = (ut.as_mut_slice(), vt.as_slice());
            let a = self.a.as_slice();
            let (p, rhs) = (self.p.as_mut_slice(), self.rhs.as_mut_slice());
            for j in t..n {
                for (u, x) in ut[j * t..(j + 1) * t].iter_mut().zip(&a[j * n..j * n + t]) {
                    *u += b[1] * x;
                }
            }
            for k in 0..t * t {
                p[k] = vt[k] - ut[k];
                rhs[k] = vt[k] + ut[k];
            }
            for k in t * t..t * n {
                rhs[k] = 2.0 * ut[k];
            }
        }
        if !gauss_jordan_solve(&mut self.p, &mut self.rhs) {
            return None;
        }
        self.unbalance_top_rows();
        Some(&self.x)
    }

    /// `exp = D [X_top; 0 I] D^-1` into `self.x`, column by column, from `X_top` in `self.rhs`.
    #[inline(always)]
    fn unbalance_top_rows(&mut self) {
        let (n, t) = (self.n, self.top);
        let (x, rhs) = (self.x.as_mut_slice(), self.rhs.as_slice());
        for j in 0..n {
            let col = &mut x[j * n..(j + 1) * n];
            let sj = self.inv_scale[j];
            for ((xi, r), si) in col[..t]
                .iter_mut()
                .zip(&rhs[j * t..(j + 1) * t])
                .zip(&self.scale)
            {
                *xi = r * si * sj;
            }
            col[t..].fill(0.0);
            if j >= t {
                col[j] = 1.0; // D's factors cancel on the identity block
            }
        }
    }
}

/// Solves `A X = B` in place (`A` is destroyed, `B` overwritten by `X`) by Gauss-Jordan
/// elimination with partial pivoting on `[A | B]`. For the small systems here (16 x 16 with
/// 20 right-hand sides) it beats LU with substitutions: every update is a full-length column
/// axpy on the column-major storage, which vectorises, where the substitutions' loops shrink
/// to nothing. `false` if `A` is singular.
pub fn gauss_jordan_solve(a: &mut DMatrix<f64>, b: &mut DMatrix<f64>) -> bool {
    let n = a.nrows();
    let m = b.ncols();
    #[cfg(target_arch = "x86_64")]
    {
        if super::cpu::has_avx2_fma() {
            // SAFETY: the CPU supports the features the function is compiled for.
            return unsafe { gauss_jordan_avx2(n, m, a.as_mut_slice(), b.as_mut_slice()) };
        }
    }
    gauss_jordan(n, m, a.as_mut_slice(), b.as_mut_slice())
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn gauss_jordan_avx2(n: usize, m: usize, a: &mut [f64], b: &mut [f64]) -> bool {
    gauss_jordan(n, m, a, b)
}

#[inline(always)]
fn gauss_jordan(n: usize, m: usize, a: &mut [f64], b: &mut [f64]) -> bool {
    let mut l = [0.0f64; 64];
    assert!(n <= l.len(), "gauss_jordan_solve: systems up to 64 x 64");
    for k in 0..n {
        let (mut p, mut best) = (k, a[k + k * n].abs());
        for i in k + 1..n {
            let v = a[i + k * n].abs();
            if v > best {
                best = v;
                p = i;
            }
        }
        if best == 0.0 || !best.is_finite() {
            return false;
        }
        if p != k {
            for j in k..n {
                a.swap(k + j * n, p + j * n);
            }
            for j in 0..m {
                b.swap(k + j * n, p + j * n);
            }
        }
        // multipliers: column k with its pivot row scaled out and zeroed
        let inv = 1.0 / a[k + k * n];
        let l = &mut l[..n];
        l.copy_from_slice(&a[k * n..(k + 1) * n]);
        l[k] = 0.0;
        let eliminate = |col: &mut [f64]| {
            let f = col[k] * inv;
            col[k] = f;
            if f != 0.0 {
                for (x, li) in col.iter_mut().zip(l.iter()) {
                    *x -= f * li;
                }
            }
        };
        for col in a[(k + 1) * n..].chunks_exact_mut(n) {
            eliminate(col);
        }
        for col in b.chunks_exact_mut(n) {
            eliminate(col);
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against nalgebra's `exp` (an independent implementation, the 2009 variant), over norms
    /// that select every branch, squaring included.
    #[test]
    fn matches_nalgebra_on_every_branch() {
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let mut ex = Expm::new(20);
        let mut branches = std::collections::BTreeSet::new();
        for &scale in &[
            1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.05, 0.1, 0.5, 1.0, 3.0, 10.0,
        ] {
            let mut a = DMatrix::zeros(20, 20);
            for j in 0..20 {
                for i in 0..20 {
                    // badly scaled rows and columns, like the controllers
                    a[(i, j)] = rnd() * scale * 10f64.powi((i as i32 % 4) - (j as i32 % 3));
                }
                a[(j, j)] -= scale * 5.0; // keep exp(a) finite
            }
            let theirs = a.clone().exp();
            let ours = ex.compute(&a).unwrap().clone();
            let err = (&ours - &theirs).abs().max() / theirs.abs().max().max(1e-300);
            assert!(err < 1e-11, "scale {scale}: relative difference {err:e}");
            let mut b = a.clone();
            let mut d = vec![1.0; 20];
            super::super::balance::balance_in_place(20, b.as_mut_slice(), &mut d);
            let norm = (0..20)
                .map(|j| b.column(j).iter().map(|x| x.abs()).sum::<f64>())
                .fold(0.0, f64::max);
            branches.insert(
                THETA
                    .iter()
                    .find(|(_, t)| norm <= *t)
                    .map(|(m, _)| *m)
                    .unwrap_or(13),
            );
        }
        assert!(branches.len() >= 4, "branches exercised: {branches:?}");
    }

    /// The block-triangular path gives the same exponential as the general one.
    #[test]
    fn zero_rows_structure_is_exploited_exactly() {
        let (n, m) = (16, 4);
        let mut aug = DMatrix::zeros(n + m, n + m);
        for j in 0..n + m {
            for i in 0..n {
                aug[(i, j)] = (((i * 7 + j * 13) % 17) as f64 - 8.0)
                    * 0.05
                    * if j < n {
                        10f64.powi(i as i32 % 3 - 1)
                    } else {
                        1.0
                    };
            }
        }
        for &s in &[1e-3, 0.3, 2.0, 30.0] {
            let a = &aug * s;
            let full = Expm::new(n + m).compute(&a).unwrap().clone();
            let mut blk = Expm::with_zero_rows(n + m, n);
            let b = blk.compute(&a).unwrap().clone();
            let err = (&full - &b).abs().max() / full.abs().max();
            assert!(err < 1e-12, "scale {s}: {err:e}");
            // warm-started balancing: same answer on a second call
            assert_eq!(blk.compute(&a).unwrap().clone(), b);
        }
        let mut bad = aug.clone();
        bad[(n + 1, 0)] = 1.0;
        assert!(
            Expm::with_zero_rows(n + m, n).compute(&bad).is_none(),
            "structure is checked"
        );
    }

    #[test]
    fn semigroup_and_zero() {
        let a = DMatrix::from_fn(10, 10, |i, j| {
            if i == j {
                -3.0
            } else {
                ((i * 3 + j) % 5) as f64 * 0.2 - 0.4
            }
        });
        let mut ex = Expm::new(10);
        let e1 = ex.compute(&a).unwrap().clone();
        let e_half = ex.compute(&(&a * 0.5)).unwrap().clone();
        assert!((&e_half * &e_half - &e1).abs().max() < 1e-13);
        let z = ex.compute(&DMatrix::zeros(10, 10)).unwrap().clone();
        assert_eq!(z, DMatrix::identity(10, 10));
        let mut bad = a.clone();
        bad[(0, 0)] = f64::NAN;
        assert!(ex.compute(&bad).is_none());
    }
}
