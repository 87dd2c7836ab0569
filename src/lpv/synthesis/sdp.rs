//! The synthesis LMIs of [`super::lmi`] posed as a sparse conic problem for Clarabel
//! (`min q'x  s.t.  A x + s = b,  s in K`, PSD triangle cones in Clarabel's scaled `svec`).
//!
//! Decision variables: `svec`-coordinates of `R` and `S` (basis `E_ii`, `E_ij + E_ji`), then
//! `gamma` (minimum-gamma solve) or the centring margin `t` (back-off solve).

use super::lmi::ProjectedLmi;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::DMatrix;

/// What to solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mode {
    /// Minimise gamma subject to the LMIs with margin `eps` (`L <= -eps I`) and `R, S <= beta I`
    /// (the bound makes the infimum attained: without it the optimum can lie at infinity).
    MinGamma { eps: f64, beta: f64 },
    /// At fixed `gamma`, maximise the common margin `t`: every synthesis LMI `<= -t I` and
    /// `[R I; I S] >= t I`, with `R, S <= beta I`. This centres the pair: the LMIs hold with a
    /// margin that survives the congruence back to eq. (27), and `I - S R` stays well
    /// conditioned for the controller formula.
    Backoff { gamma: f64, eps: f64, beta: f64 },
    /// The feasibility test of the bisection on gamma: the problem of `Backoff`, solved to
    /// 1e-8 without Ruiz equilibration. Measured on LPV1 (7 points, `beta` = 100): with
    /// equilibration the maximal margin comes out up to 4e-4 below a margin the minimum-gamma
    /// pair attains, while the duality gap reads 1e-6 (the equilibrated residuals hide it);
    /// without, the margin is concave in gamma as it must be, and 3e-6 at the minimum-gamma
    /// level.
    Margin { gamma: f64, eps: f64, beta: f64 },
}

/// Size and effort of one conic solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveStats {
    pub iterations: u32,
    pub solve_time: f64,
    pub r_prim: f64,
    pub r_dual: f64,
    pub n_vars: usize,
    pub n_cones: usize,
    pub n_rows: usize,
    pub nnz: usize,
}

#[derive(Debug, Clone)]
pub struct SdpOutcome {
    pub status: SolverStatus,
    pub r: DMatrix<f64>,
    pub s: DMatrix<f64>,
    /// gamma (MinGamma) or t (Backoff).
    pub value: f64,
    /// The dual objective turned into a bound on `value` (weak duality, up to the dual
    /// residual): a lower bound on gamma (MinGamma) or an upper bound on t (Backoff), valid for
    /// the LMIs posed. A negative t bound certifies that no pair meets the LMIs with margin eps.
    pub dual_bound: f64,
    pub stats: SolveStats,
}

/// Calls `f(row, a, b, lmi)` for every upper-triangle entry `(a, b)` of every LMI cone, with the
/// cone's row offset applied; `scale` is sqrt(2) off the diagonal (Clarabel's svec).
fn for_each_lmi_entry(
    lmis: &[(&ProjectedLmi, &ProjectedLmi)],
    offsets: &[usize],
    mut f: impl FnMut(usize, f64, usize, usize, &ProjectedLmi),
) {
    let r2 = std::f64::consts::SQRT_2;
    for (k, (x, y)) in lmis.iter().enumerate() {
        for (w, l) in [x, y].into_iter().enumerate() {
            let off = offsets[2 * k + w];
            for bb in 0..l.size() {
                for a in 0..=bb {
                    f(off + sv(a, bb), if a == bb { 1.0 } else { r2 }, a, bb, l);
                }
            }
        }
    }
}

fn tri(n: usize) -> usize {
    n * (n + 1) / 2
}

/// Row offset of entry (a, b), a <= b, within a cone of size n (column-major upper triangle).
#[inline]
fn sv(a: usize, b: usize) -> usize {
    b * (b + 1) / 2 + a
}

/// Solver settings that proved robust on these problems: tight tolerances, equilibration,
/// more iterations than the default, and reduced-accuracy fallbacks reported as such.
/// `tol` is the gap/feasibility tolerance: 1e-7 for the minimum-gamma solve; the back-off solve
/// only needs a centred feasible point (checked afterwards on every grid point), so 1e-6;
/// the bisection's margin test 1e-8 and no equilibration ([`Mode::Margin`]).
pub fn settings(tol: f64, equilibrate: bool) -> DefaultSettings<f64> {
    DefaultSettingsBuilder::default()
        .verbose(false)
        .max_iter(300)
        .tol_gap_abs(tol)
        .tol_gap_rel(tol)
        .tol_feas(tol)
        .tol_infeas_abs(1e-8)
        .tol_infeas_rel(1e-8)
        .equilibrate_enable(equilibrate)
        .equilibrate_max_iter(20)
        .static_regularization_enable(true)
        .iterative_refinement_enable(true)
        .presolve_enable(false)
        // faer's supernodal LDL factors the dense PSD scaling blocks at BLAS-like speed;
        // the default QDLDL is 30x slower on these problems. CLUSTER_LPV_KKT=qdldl picks
        // Clarabel's default instead (for comparing solvers; docs/environment.md).
        .direct_solve_method(
            std::env::var("CLUSTER_LPV_KKT").unwrap_or_else(|_| "faer".to_string()),
        )
        .max_threads(1)
        .build()
        .expect("valid Clarabel settings")
}

/// Poses and solves the SDP for the LMI pairs `lmis` (one pair per active grid point).
pub fn solve(lmis: &[(&ProjectedLmi, &ProjectedLmi)], n: usize, mode: Mode) -> SdpOutcome {
    let nv = tri(n);
    let n_vars = 2 * nv + 1;
    let (eps, gamma_fixed) = match mode {
        Mode::MinGamma { eps, .. } => (eps, None),
        Mode::Backoff { gamma, eps, .. } | Mode::Margin { gamma, eps, .. } => (eps, Some(gamma)),
    };
    // Cone layout.
    let mut cones: Vec<SupportedConeT<f64>> = Vec::new();
    let mut offsets = Vec::new();
    let mut rows = 0usize;
    for (x, y) in lmis {
        for l in [x, y] {
            offsets.push(rows);
            cones.push(SupportedConeT::PSDTriangleConeT(l.size()));
            rows += tri(l.size());
        }
    }
    let coupling_off = rows;
    cones.push(SupportedConeT::PSDTriangleConeT(2 * n));
    rows += tri(2 * n);
    let bound_off = rows;
    cones.push(SupportedConeT::PSDTriangleConeT(n));
    cones.push(SupportedConeT::PSDTriangleConeT(n));
    rows += 2 * tri(n);
    let beta = match mode {
        Mode::MinGamma { beta, .. } | Mode::Backoff { beta, .. } | Mode::Margin { beta, .. } => {
            beta
        }
    };
    let r2 = std::f64::consts::SQRT_2;

    // b = svec(-L0 - eps I - gamma Lg (if gamma fixed)) for every LMI cone.
    let mut b = vec![0.0; rows];
    for_each_lmi_entry(lmis, &offsets, |row, scale, a, bb, l| {
        let mut v = -l.l0[(a, bb)];
        if let Some(g) = gamma_fixed {
            v -= g * l.lg[(a, bb)];
        }
        if a == bb {
            v -= eps;
        }
        b[row] = scale * v;
    });
    // coupling: s = svec([R I; I S]) (- t svec(I))
    for i in 0..n {
        b[coupling_off + sv(i, n + i)] = r2;
    }
    for i in 0..n {
        b[bound_off + sv(i, i)] = beta;
        b[bound_off + tri(n) + sv(i, i)] = beta;
    }

    // A, column by column.
    let mut colptr = Vec::with_capacity(n_vars + 1);
    let mut rowval: Vec<usize> = Vec::new();
    let mut nzval: Vec<f64> = Vec::new();
    colptr.push(0);
    let push = |rowval: &mut Vec<usize>, nzval: &mut Vec<f64>, r: usize, v: f64| {
        if v != 0.0 {
            rowval.push(r);
            nzval.push(v);
        }
    };
    for which in 0..2 {
        for j in 0..n {
            for i in 0..=j {
                // LMI cones of this variable's kind (X-LMIs for R, Y-LMIs for S).
                for (k, (x, y)) in lmis.iter().enumerate() {
                    let l = if which == 0 { x } else { y };
                    let off = offsets[2 * k + which];
                    let m = l.size();
                    let (gi, hj, gj, hi) =
                        (l.g.column(i), l.h.column(j), l.g.column(j), l.h.column(i));
                    for bb in 0..m {
                        for a in 0..=bb {
                            let mut v = gi[a] * hj[bb] + hj[a] * gi[bb];
                            if i != j {
                                v += gj[a] * hi[bb] + hi[a] * gj[bb];
                            }
                            let v = if a == bb { v } else { r2 * v };
                            push(&mut rowval, &mut nzval, off + sv(a, bb), v);
                        }
                    }
                }
                // coupling cone: -svec(E_ij) in the R or S block
                let (ci, cj) = if which == 0 { (i, j) } else { (n + i, n + j) };
                let v = if i == j { -1.0 } else { -r2 };
                push(&mut rowval, &mut nzval, coupling_off + sv(ci, cj), v);
                // bound cones: +svec(E_ij)
                let v = if i == j { 1.0 } else { r2 };
                push(
                    &mut rowval,
                    &mut nzval,
                    bound_off + which * tri(n) + sv(i, j),
                    v,
                );
                colptr.push(rowval.len());
            }
        }
    }
    // last variable: gamma (columns = svec(Lg)) or t (+svec(I) in the coupling cone)
    match mode {
        Mode::MinGamma { .. } => {
            for_each_lmi_entry(lmis, &offsets, |row, scale, a, bb, l| {
                push(&mut rowval, &mut nzval, row, scale * l.lg[(a, bb)])
            });
        }
        Mode::Backoff { .. } | Mode::Margin { .. } => {
            for (k, (x, y)) in lmis.iter().enumerate() {
                for (w, l) in [x, y].into_iter().enumerate() {
                    let off = offsets[2 * k + w];
                    for i in 0..l.size() {
                        push(&mut rowval, &mut nzval, off + sv(i, i), 1.0);
                    }
                }
            }
            for i in 0..2 * n {
                push(&mut rowval, &mut nzval, coupling_off + sv(i, i), 1.0);
            }
        }
    }
    colptr.push(rowval.len());
    let nnz = nzval.len();
    let a = CscMatrix::new(rows, n_vars, colptr, rowval, nzval);
    let p = CscMatrix::zeros((n_vars, n_vars));
    let mut q = vec![0.0; n_vars];
    q[n_vars - 1] = match mode {
        Mode::MinGamma { .. } => 1.0,
        Mode::Backoff { .. } | Mode::Margin { .. } => -1.0,
    };
    let (tol, equilibrate) = match mode {
        Mode::MinGamma { .. } => (1e-7, true),
        Mode::Backoff { .. } => (1e-6, true),
        Mode::Margin { .. } => (1e-8, false),
    };
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings(tol, equilibrate))
        .expect("well-formed conic problem");
    solver.solve();
    let sol = &solver.solution;
    let x = &sol.x;
    let r = super::lmi::unvec_sym(&x[0..nv], n);
    let s = super::lmi::unvec_sym(&x[nv..2 * nv], n);
    SdpOutcome {
        status: sol.status,
        r,
        s,
        value: x[n_vars - 1],
        dual_bound: match mode {
            Mode::MinGamma { .. } => sol.obj_val_dual,
            Mode::Backoff { .. } | Mode::Margin { .. } => -sol.obj_val_dual,
        },
        stats: SolveStats {
            iterations: sol.iterations,
            solve_time: sol.solve_time,
            r_prim: sol.r_prim,
            r_dual: sol.r_dual,
            n_vars,
            n_cones: cones.len(),
            n_rows: rows,
            nnz,
        },
    }
}
