//! The synthesis LMIs of gridded gamma-performance with one constant Lyapunov pair, in the
//! elimination form of Gahinet & Apkarian (1994), as affine functions of the decision
//! variables `(R, S, gamma)`:
//!
//! ```text
//! [N_R 0; 0 I]' [ A R + R A'  R C1'   B1   ] [N_R 0; 0 I]  < 0     N_R = ker [B2' D12']
//!               [ C1 R        -g I    D11  ]
//!               [ B1'         D11'    -g I ]
//!
//! [N_S 0; 0 I]' [ A' S + S A  S B1    C1'  ] [N_S 0; 0 I]  < 0     N_S = ker [C2  D21]
//!               [ B1' S       -g I    D11' ]
//!               [ C1          D11     -g I ]
//!
//! [ R  I ]
//! [ I  S ]  >= 0
//! ```
//!
//! one pair of blocks per grid point. They are eq. (27) with the controller eliminated. This
//! module holds the dense numerics only; [`super::sdp`] poses them for the conic solver.

use crate::lpv::augmented::GenPlant;
use nalgebra::{DMatrix, DVector};

/// Orthonormal basis of the kernel of `m` (columns), from the eigenvectors of `m' m`.
pub fn kernel_basis(m: &DMatrix<f64>) -> DMatrix<f64> {
    let n = m.ncols();
    let mtm = m.transpose() * m;
    let scale = mtm.norm().max(1.0);
    let eig = mtm.symmetric_eigen();
    let idx: Vec<usize> = (0..n)
        .filter(|&i| eig.eigenvalues[i].abs() < 1e-10 * scale)
        .collect();
    let mut k = DMatrix::zeros(n, idx.len());
    for (c, &i) in idx.iter().enumerate() {
        k.set_column(c, &eig.eigenvectors.column(i));
    }
    k
}

/// One projected LMI `L(R or S, gamma) = L0 + gamma Lg + sum_ij v_ij (g_i h_j' + h_j g_i' + ...)`.
#[derive(Debug, Clone)]
pub struct ProjectedLmi {
    /// Projected `G` (size m x n): the variable enters as `G V H' + H V G'`.
    pub g: DMatrix<f64>,
    pub h: DMatrix<f64>,
    pub l0: DMatrix<f64>,
    pub lg: DMatrix<f64>,
}

impl ProjectedLmi {
    pub fn size(&self) -> usize {
        self.l0.nrows()
    }

    /// The LMI's matrix at `(V, gamma)`.
    pub fn at(&self, v: &DMatrix<f64>, gamma: f64) -> DMatrix<f64> {
        let gvh = &self.g * v * self.h.transpose();
        &self.l0 + &self.lg * gamma + &gvh + gvh.transpose()
    }
}

fn blockdiag(a: &DMatrix<f64>, k: usize) -> DMatrix<f64> {
    let mut p = DMatrix::zeros(a.nrows() + k, a.ncols() + k);
    p.view_mut((0, 0), (a.nrows(), a.ncols())).copy_from(a);
    for i in 0..k {
        p[(a.nrows() + i, a.ncols() + i)] = 1.0;
    }
    p
}

/// The `R` (state-feedback) LMI at one frozen plant.
pub fn x_lmi(g: &GenPlant) -> ProjectedLmi {
    let (n, nw, nz, nu) = (g.a.nrows(), g.b1.ncols(), g.c1.nrows(), g.b2.ncols());
    let mut bd = DMatrix::zeros(nu, n + nz);
    bd.view_mut((0, 0), (nu, n)).copy_from(&g.b2.transpose());
    bd.view_mut((0, n), (nu, nz)).copy_from(&g.d12.transpose());
    let nr = kernel_basis(&bd);
    let p = blockdiag(&nr, nw);
    let m = n + nz + nw;
    let mut gm = DMatrix::zeros(m, n);
    gm.view_mut((0, 0), (n, n)).copy_from(&g.a);
    gm.view_mut((n, 0), (nz, n)).copy_from(&g.c1);
    let mut hm = DMatrix::zeros(m, n);
    hm.view_mut((0, 0), (n, n)).fill_with_identity();
    let mut l0 = DMatrix::zeros(m, m);
    l0.view_mut((0, n + nz), (n, nw)).copy_from(&g.b1);
    l0.view_mut((n + nz, 0), (nw, n))
        .copy_from(&g.b1.transpose());
    l0.view_mut((n, n + nz), (nz, nw)).copy_from(&g.d11);
    l0.view_mut((n + nz, n), (nw, nz))
        .copy_from(&g.d11.transpose());
    let mut lg = DMatrix::zeros(m, m);
    for i in n..m {
        lg[(i, i)] = -1.0;
    }
    let pt = p.transpose();
    ProjectedLmi {
        g: &pt * gm,
        h: &pt * hm,
        l0: &pt * l0 * &p,
        lg: &pt * lg * &p,
    }
}

/// The `S` (filtering) LMI at one frozen plant.
pub fn y_lmi(g: &GenPlant) -> ProjectedLmi {
    let (n, nw, nz, ny) = (g.a.nrows(), g.b1.ncols(), g.c1.nrows(), g.c2.nrows());
    let mut cd = DMatrix::zeros(ny, n + nw);
    cd.view_mut((0, 0), (ny, n)).copy_from(&g.c2);
    cd.view_mut((0, n), (ny, nw)).copy_from(&g.d21);
    let ns = kernel_basis(&cd);
    let p = blockdiag(&ns, nz);
    let m = n + nw + nz;
    let mut gm = DMatrix::zeros(m, n);
    gm.view_mut((0, 0), (n, n)).copy_from(&g.a.transpose());
    gm.view_mut((n, 0), (nw, n)).copy_from(&g.b1.transpose());
    let mut hm = DMatrix::zeros(m, n);
    hm.view_mut((0, 0), (n, n)).fill_with_identity();
    let mut l0 = DMatrix::zeros(m, m);
    l0.view_mut((0, n + nw), (n, nz))
        .copy_from(&g.c1.transpose());
    l0.view_mut((n + nw, 0), (nz, n)).copy_from(&g.c1);
    l0.view_mut((n, n + nw), (nw, nz))
        .copy_from(&g.d11.transpose());
    l0.view_mut((n + nw, n), (nz, nw)).copy_from(&g.d11);
    let mut lg = DMatrix::zeros(m, m);
    for i in n..m {
        lg[(i, i)] = -1.0;
    }
    let pt = p.transpose();
    ProjectedLmi {
        g: &pt * gm,
        h: &pt * hm,
        l0: &pt * l0 * &p,
        lg: &pt * lg * &p,
    }
}

/// Smallest eigenvalue of `[R I; I S]`.
pub fn coupling_min_eig(r: &DMatrix<f64>, s: &DMatrix<f64>) -> f64 {
    let n = r.nrows();
    let mut m = DMatrix::zeros(2 * n, 2 * n);
    m.view_mut((0, 0), (n, n)).copy_from(r);
    m.view_mut((n, n), (n, n)).copy_from(s);
    for i in 0..n {
        m[(i, n + i)] = 1.0;
        m[(n + i, i)] = 1.0;
    }
    let sym = (&m + m.transpose()) * 0.5;
    sym.symmetric_eigenvalues().min()
}

/// `svec` in Clarabel's convention: upper triangle, column by column, off-diagonals times
/// sqrt(2) (so that `<svec A, svec B> = trace(A B)`).
pub fn svec(m: &DMatrix<f64>) -> DVector<f64> {
    let n = m.nrows();
    let mut v = DVector::zeros(n * (n + 1) / 2);
    let r2 = std::f64::consts::SQRT_2;
    let mut k = 0;
    for j in 0..n {
        for i in 0..=j {
            v[k] = if i == j {
                m[(i, i)]
            } else {
                r2 * 0.5 * (m[(i, j)] + m[(j, i)])
            };
            k += 1;
        }
    }
    v
}

/// The symmetric matrix of variable coordinates `v` (basis `E_ii`, `E_ij + E_ji`).
pub fn unvec_sym(v: &[f64], n: usize) -> DMatrix<f64> {
    let mut m = DMatrix::zeros(n, n);
    let mut k = 0;
    for j in 0..n {
        for i in 0..=j {
            m[(i, j)] = v[k];
            m[(j, i)] = v[k];
            k += 1;
        }
    }
    m
}
