//! The minimum-gamma solve's dual point made a certificate: weak duality, with the residual of
//! the solver's point removed exactly where it would cost most ([`certify`]).

use super::{sv, tri};
use clarabel::algebra::CscMatrix;
use clarabel::solver::SupportedConeT;
use nalgebra::{DMatrix, DVector};

/// What the minimum-gamma solve's dual point proves, whatever the solver reported about it
/// (weak duality, see `certify`): no pair with `R, S <= beta I` meets the posed LMIs with
/// margin `eps` below `gamma_lower`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DualCertificate {
    /// The certified lower bound on gamma (`-inf` if the point proves nothing).
    pub gamma_lower: f64,
    /// What the residual left after the completion costs the bound (rounding, about 1e-10).
    pub residual_cost: f64,
}

impl DualCertificate {
    pub(super) const NONE: DualCertificate = DualCertificate {
        gamma_lower: f64::NEG_INFINITY,
        residual_cost: f64::INFINITY,
    };

    /// The level below which no pair meets the LMIs with margin `eps` (`-inf`: none certified).
    pub fn infeasible_below(&self) -> f64 {
        self.gamma_lower
    }
}

/// A cone block of Clarabel's scaled `svec` (upper triangle by columns, off-diagonals times
/// sqrt 2) as a symmetric matrix, and back.
fn block_to_mat(blk: &[f64], m: usize) -> DMatrix<f64> {
    let r2 = std::f64::consts::SQRT_2;
    let mut mat = DMatrix::zeros(m, m);
    for b in 0..m {
        for a in 0..=b {
            let v = if a == b {
                blk[sv(a, b)]
            } else {
                blk[sv(a, b)] / r2
            };
            mat[(a, b)] = v;
            mat[(b, a)] = v;
        }
    }
    mat
}

fn mat_to_block(mat: &DMatrix<f64>, blk: &mut [f64]) {
    let r2 = std::f64::consts::SQRT_2;
    for b in 0..mat.nrows() {
        for a in 0..=b {
            blk[sv(a, b)] = if a == b {
                mat[(a, a)]
            } else {
                r2 * 0.5 * (mat[(a, b)] + mat[(b, a)])
            };
        }
    }
}

/// `(X+, X-)`: the positive and negative parts of a symmetric matrix, `X = X+ - X-`.
fn psd_parts(x: &DMatrix<f64>) -> (DMatrix<f64>, DMatrix<f64>) {
    let e = x.clone().symmetric_eigen();
    let v = &e.eigenvectors;
    let pos = v * DMatrix::from_diagonal(&e.eigenvalues.map(|l| l.max(0.0))) * v.transpose();
    let neg = v * DMatrix::from_diagonal(&e.eigenvalues.map(|l| (-l).max(0.0))) * v.transpose();
    (pos, neg)
}

/// The Frobenius-nearest point of each PSD cone (eigenvalues clipped at 0), in place.
fn project_psd(z: &mut [f64], cones: &[SupportedConeT<f64>]) {
    let mut off = 0;
    for c in cones {
        let SupportedConeT::PSDTriangleConeT(m) = *c else {
            unreachable!("only PSD cones are posed")
        };
        let t = tri(m);
        let mat = block_to_mat(&z[off..off + t], m);
        if mat.symmetric_eigenvalues().iter().any(|&l| l < 0.0) {
            mat_to_block(&psd_parts(&mat).0, &mut z[off..off + t]);
        }
        off += t;
    }
}

/// `r = q + A'z`.
fn dual_residual(a: &CscMatrix<f64>, q: &[f64], z: &[f64]) -> Vec<f64> {
    let mut r = q.to_vec();
    for (j, rj) in r.iter_mut().enumerate() {
        for k in a.colptr[j]..a.colptr[j + 1] {
            *rj += a.nzval[k] * z[a.rowval[k]];
        }
    }
    r
}

/// The residual of the `R` (or `S`) coordinates as a matrix `M` with `r'x = tr(M R)`
/// (coordinates in the basis `E_ii`, `E_ij + E_ji`: `M_ii = r_ii`, `M_ij = r_ij / 2`).
fn residual_matrix(r: &[f64], n: usize) -> DMatrix<f64> {
    crate::lpv::synthesis::lmi::unvec_sym(r, n)
        .map_with_location(|i, j, x| if i == j { x } else { 0.5 * x })
}

/// Weak duality made rigorous for `min q'x s.t. A x + s = b, s in K` (K a product of PSD
/// cones, self-dual): for any `z` in K and any feasible `x`,
/// `q'x = r'x - b'z + z's >= -b'z + r'x`, `r = A'z + q`.
///
/// The solver's `z` is first projected onto K. Its residual in the `R` and `S` coordinates,
/// about 1e-5 on these problems whatever the reported status, would cost `beta |r|` (the pair
/// can be as large as `beta I`): too much. It is removed exactly instead, by completing the
/// dual of the coupling and bound cones, which enter those coordinates as `-Z_c11 + Z_bR`
/// (likewise `S`): with `M` the residual matrix and `X = Z_bR - M`, the bound's dual becomes
/// `X+` and `Z_c11` grows by `X-` (both stay PSD, and `X+ - (Z_c11 + X-) = Z_bR - Z_c11 - M`).
/// What that costs is the change of `beta tr(Z_bR)` in `b'z`; it can be a gain where the
/// bound is active. What rounding leaves is bounded by `beta` times the negative part of the
/// residual matrix (`0 <= R, S <= beta I` on the feasible set). The level variable's residual
/// is kept exactly: `gamma (1 - r_gamma) >= -b'z - cost`.
pub(super) fn certify(
    a: &CscMatrix<f64>,
    b: &[f64],
    q: &[f64],
    cones: &[SupportedConeT<f64>],
    z: &[f64],
    beta: f64,
) -> DualCertificate {
    if z.iter().any(|x| !x.is_finite()) {
        return DualCertificate::NONE;
    }
    let mut zp = z.to_vec();
    project_psd(&mut zp, cones);
    let mut best = complete_and_bound(a, b, q, &zp, beta);
    // Alternating projections between the dual's affine set {A'z = -q} (least squares) and
    // the cones: each round's point is completed and bounded anew, and the best bound kept
    // (every one is a certificate). They shrink the residual the completion pays for.
    let Some(ata_chol) = normal_matrix(a).cholesky() else {
        return best;
    };
    let dense_a = dense(a);
    for _ in 0..12 {
        let r = DVector::from_vec(dual_residual(a, q, &zp));
        let y = ata_chol.solve(&r);
        let dz = &dense_a * y;
        for (x, d) in zp.iter_mut().zip(dz.iter()) {
            *x -= d;
        }
        project_psd(&mut zp, cones);
        let c = complete_and_bound(a, b, q, &zp, beta);
        if c.gamma_lower > best.gamma_lower {
            best = c;
        }
    }
    best
}

fn dense(a: &CscMatrix<f64>) -> DMatrix<f64> {
    let mut d = DMatrix::zeros(a.m, a.n);
    for j in 0..a.n {
        for k in a.colptr[j]..a.colptr[j + 1] {
            d[(a.rowval[k], j)] = a.nzval[k];
        }
    }
    d
}

/// `A'A` (dense; `A` has a few hundred columns).
fn normal_matrix(a: &CscMatrix<f64>) -> DMatrix<f64> {
    let d = dense(a);
    d.transpose() * &d
}

/// The bound of a dual point already in the cones, after removing its residual in the `R` and
/// `S` coordinates by completing the coupling and bound duals (see [`certify`]).
fn complete_and_bound(
    a: &CscMatrix<f64>,
    b: &[f64],
    q: &[f64],
    z: &[f64],
    beta: f64,
) -> DualCertificate {
    let mut zp = z.to_vec();
    let n_vars = q.len();
    let nv = (n_vars - 1) / 2;
    let n = ((((8 * nv + 1) as f64).sqrt() - 1.0) / 2.0).round() as usize;
    // the last three cones: coupling (2n), bound on R (n), bound on S (n)
    let rows = b.len();
    let (off_c, off_br, off_bs) = (
        rows - tri(2 * n) - 2 * tri(n),
        rows - 2 * tri(n),
        rows - tri(n),
    );
    let r = dual_residual(a, q, &zp);
    let mut zc = block_to_mat(&zp[off_c..off_br], 2 * n);
    for (which, off_b) in [(0usize, off_br), (1, off_bs)] {
        let m = residual_matrix(&r[which * nv..(which + 1) * nv], n);
        let zb = block_to_mat(&zp[off_b..off_b + tri(n)], n);
        let (plus, minus) = psd_parts(&(zb - m));
        mat_to_block(&plus, &mut zp[off_b..off_b + tri(n)]);
        let mut blk = zc.view_mut((which * n, which * n), (n, n));
        blk += minus;
    }
    mat_to_block(&zc, &mut zp[off_c..off_br]);
    let r = dual_residual(a, q, &zp);
    let neg = |m: &DMatrix<f64>| {
        m.symmetric_eigenvalues()
            .iter()
            .map(|l| (-l).max(0.0))
            .sum::<f64>()
    };
    let rs_cost =
        beta * (neg(&residual_matrix(&r[..nv], n)) + neg(&residual_matrix(&r[nv..2 * nv], n)));
    let bz: f64 = b.iter().zip(&zp).map(|(x, y)| x * y).sum();
    let bz_abs: f64 = b.iter().zip(&zp).map(|(x, y)| (x * y).abs()).sum();
    // rounding of the sums above, bounded generously
    let cost = rs_cost + 4.0 * (b.len() as f64) * f64::EPSILON * bz_abs;
    let r_last = r[n_vars - 1];
    if 1.0 - r_last > 0.0 {
        DualCertificate {
            gamma_lower: (-bz - cost) / (1.0 - r_last),
            residual_cost: cost,
        }
    } else {
        DualCertificate::NONE
    }
}
