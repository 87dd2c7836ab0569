//! The synthesis LMIs of [`super::lmi`] posed as a sparse conic problem for Clarabel
//! (`min q'x  s.t.  A x + s = b,  s in K`, PSD triangle cones in Clarabel's scaled `svec`).
//!
//! Decision variables: `svec`-coordinates of `R` and `S` (basis `E_ii`, `E_ij + E_ji`), then
//! `gamma` (minimum-gamma solve) or the centring margin `t` (back-off solve).

mod certificate;

pub use certificate::DualCertificate;

use super::lmi::ProjectedLmi;
use certificate::certify;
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
    /// Solved without Ruiz equilibration: with it, Clarabel stopped 0.2-0.7 % above pairs that
    /// exist (the presets, and user designs with larger W2 gains; checked against pairs from an
    /// independent cvxpy formulation), reporting its own dual bound at the same level.
    MinGamma {
        eps: f64,
        beta: f64,
        /// Ruiz equilibration: off, unless a solve without it failed (the fallback).
        equilibrate: bool,
    },
    /// At fixed `gamma`, maximise the common margin `t`: every synthesis LMI `<= -t I` and
    /// `[R I; I S] >= t I`, with `R, S <= beta I`. This centres the pair: the LMIs hold with a
    /// margin that survives the congruence back to eq. (27), and `I - S R` stays well
    /// conditioned for the controller formula.
    Backoff {
        gamma: f64,
        eps: f64,
        beta: f64,
        /// Ruiz equilibration (the shipped back-off: on, off if that solve fails; the
        /// anchor of `synth::minimum`: off first).
        equilibrate: bool,
    },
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
    /// The bound of weak duality recomputed from the solver's dual point, independently of
    /// its status and its residual figures ([`DualCertificate`]).
    pub certificate: DualCertificate,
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
/// the minimum-gamma solve is posed without equilibration ([`Mode::MinGamma`]).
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

/// Asks OpenBLAS (if that is the BLAS linked) for one thread. Its threads spin in
/// `sched_yield` between the small LAPACK and BLAS calls of the synthesis and the verification:
/// with two cores and two tests at once, measured, they doubled the system time and took the
/// other test's core for nothing (the sweep: 19 s of system time in 21 s, none with one thread,
/// the same wall time). Another BLAS is left alone.
pub fn single_threaded_blas() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // SAFETY: `this()` opens the running program; the symbol, where present, is OpenBLAS's
        // `void openblas_set_num_threads(int)`.
        unsafe {
            let this = libloading::os::unix::Library::this();
            if let Ok(f) =
                this.get::<unsafe extern "C" fn(std::ffi::c_int)>(b"openblas_set_num_threads\0")
            {
                f(1);
            }
        }
    });
}

impl Mode {
    fn eps(&self) -> f64 {
        match *self {
            Mode::MinGamma { eps, .. } | Mode::Backoff { eps, .. } => eps,
        }
    }

    fn beta(&self) -> f64 {
        match *self {
            Mode::MinGamma { beta, .. } | Mode::Backoff { beta, .. } => beta,
        }
    }

    /// The level the LMIs are posed at (the back-off), `None` where it is the variable.
    fn gamma_fixed(&self) -> Option<f64> {
        match *self {
            Mode::MinGamma { .. } => None,
            Mode::Backoff { gamma, .. } => Some(gamma),
        }
    }

    /// The solver's tolerance and Ruiz equilibration ([`settings`]).
    fn tolerance_and_equilibration(&self) -> (f64, bool) {
        match *self {
            Mode::MinGamma { equilibrate, .. } => (1e-7, equilibrate),
            Mode::Backoff { equilibrate, .. } => (1e-6, equilibrate),
        }
    }
}

/// One solve's problem: the LMI pairs of the active points, the size of `R` and `S`, the mode,
/// and the cones in their row order: an X- and a Y-LMI per point (`offsets`, two per point),
/// the coupling `[R I; I S]`, the bounds on `R` and on `S`.
struct Posed<'a> {
    lmis: &'a [(&'a ProjectedLmi, &'a ProjectedLmi)],
    n: usize,
    mode: Mode,
    cones: Vec<SupportedConeT<f64>>,
    offsets: Vec<usize>,
    coupling_off: usize,
    bound_off: usize,
    rows: usize,
}

impl<'a> Posed<'a> {
    fn new(lmis: &'a [(&'a ProjectedLmi, &'a ProjectedLmi)], n: usize, mode: Mode) -> Self {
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
        Posed {
            lmis,
            n,
            mode,
            cones,
            offsets,
            coupling_off,
            bound_off,
            rows,
        }
    }

    /// `b = svec(-L0 - eps I - gamma Lg)` for every LMI cone (`gamma Lg` only at a fixed
    /// level), `svec([0 I; I 0])` in the coupling cone, `svec(beta I)` in the bound cones.
    fn constant_vector(&self) -> Vec<f64> {
        let n = self.n;
        let (eps, gamma_fixed, beta) = (self.mode.eps(), self.mode.gamma_fixed(), self.mode.beta());
        let mut b = vec![0.0; self.rows];
        for_each_lmi_entry(self.lmis, &self.offsets, |row, scale, a, bb, l| {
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
            b[self.coupling_off + sv(i, n + i)] = std::f64::consts::SQRT_2;
        }
        for i in 0..n {
            b[self.bound_off + sv(i, i)] = beta;
            b[self.bound_off + tri(n) + sv(i, i)] = beta;
        }
        b
    }

    /// `A` of `A x + s = b`, column by column: the `svec` coordinates of `R`, then of `S`,
    /// then the level.
    fn constraint_matrix(&self) -> CscMatrix<f64> {
        let n_vars = 2 * tri(self.n) + 1;
        let mut cols = Columns::new(n_vars);
        for which in 0..2 {
            for j in 0..self.n {
                for i in 0..=j {
                    self.lyapunov_column(&mut cols, (which, i, j));
                }
            }
        }
        self.level_column(&mut cols);
        CscMatrix::new(self.rows, n_vars, cols.colptr, cols.rowval, cols.nzval)
    }

    /// The column of the coordinate `(i, j)` of `R` (`which = 0`) or `S` (`which = 1`): its
    /// entries in the X-LMIs (or Y-LMIs) `G E_ij H' + H E_ij G'` ([`ProjectedLmi`]),
    /// `-svec(E_ij)` in the coupling cone's `R` (or `S`) block, `+svec(E_ij)` in its bound cone.
    fn lyapunov_column(&self, cols: &mut Columns, (which, i, j): (usize, usize, usize)) {
        let (n, r2) = (self.n, std::f64::consts::SQRT_2);
        for (k, (x, y)) in self.lmis.iter().enumerate() {
            let l = if which == 0 { x } else { y };
            let off = self.offsets[2 * k + which];
            let m = l.size();
            let (gi, hj, gj, hi) = (l.g.column(i), l.h.column(j), l.g.column(j), l.h.column(i));
            for bb in 0..m {
                for a in 0..=bb {
                    let mut v = gi[a] * hj[bb] + hj[a] * gi[bb];
                    if i != j {
                        v += gj[a] * hi[bb] + hi[a] * gj[bb];
                    }
                    let v = if a == bb { v } else { r2 * v };
                    cols.push(off + sv(a, bb), v);
                }
            }
        }
        let (ci, cj) = if which == 0 { (i, j) } else { (n + i, n + j) };
        let v = if i == j { -1.0 } else { -r2 };
        cols.push(self.coupling_off + sv(ci, cj), v);
        let v = if i == j { 1.0 } else { r2 };
        cols.push(self.bound_off + which * tri(n) + sv(i, j), v);
        cols.end_column();
    }

    /// The last variable's column: gamma's is `svec(Lg)` in every LMI cone; the margin t's is
    /// `+svec(I)` in every LMI cone and in the coupling cone.
    fn level_column(&self, cols: &mut Columns) {
        match self.mode {
            Mode::MinGamma { .. } => {
                for_each_lmi_entry(self.lmis, &self.offsets, |row, scale, a, bb, l| {
                    cols.push(row, scale * l.lg[(a, bb)])
                });
            }
            Mode::Backoff { .. } => {
                for (k, (x, y)) in self.lmis.iter().enumerate() {
                    for (w, l) in [x, y].into_iter().enumerate() {
                        let off = self.offsets[2 * k + w];
                        for i in 0..l.size() {
                            cols.push(off + sv(i, i), 1.0);
                        }
                    }
                }
                for i in 0..2 * self.n {
                    cols.push(self.coupling_off + sv(i, i), 1.0);
                }
            }
        }
        cols.end_column();
    }
}

/// A sparse matrix written column by column (zeros left out).
struct Columns {
    colptr: Vec<usize>,
    rowval: Vec<usize>,
    nzval: Vec<f64>,
}

impl Columns {
    fn new(n_cols: usize) -> Columns {
        let mut colptr = Vec::with_capacity(n_cols + 1);
        colptr.push(0);
        Columns {
            colptr,
            rowval: Vec::new(),
            nzval: Vec::new(),
        }
    }

    fn push(&mut self, r: usize, v: f64) {
        if v != 0.0 {
            self.rowval.push(r);
            self.nzval.push(v);
        }
    }

    fn end_column(&mut self) {
        self.colptr.push(self.rowval.len());
    }
}

/// Poses and solves the SDP for the LMI pairs `lmis` (one pair per active grid point).
pub fn solve(lmis: &[(&ProjectedLmi, &ProjectedLmi)], n: usize, mode: Mode) -> SdpOutcome {
    let nv = tri(n);
    let n_vars = 2 * nv + 1;
    let posed = Posed::new(lmis, n, mode);
    let b = posed.constant_vector();
    let a = posed.constraint_matrix();
    let nnz = a.nzval.len();
    let p = CscMatrix::zeros((n_vars, n_vars));
    let mut q = vec![0.0; n_vars];
    q[n_vars - 1] = match mode {
        Mode::MinGamma { .. } => 1.0,
        Mode::Backoff { .. } => -1.0,
    };
    let (tol, equilibrate) = mode.tolerance_and_equilibration();
    let cones = &posed.cones;
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, cones, settings(tol, equilibrate))
        .expect("well-formed conic problem");
    solver.solve();
    let sol = &solver.solution;
    let certificate = match mode {
        Mode::MinGamma { .. } => certify(&a, &b, &q, cones, &sol.z, mode.beta()),
        Mode::Backoff { .. } => DualCertificate::NONE,
    };
    let x = &sol.x;
    SdpOutcome {
        status: sol.status,
        r: super::lmi::unvec_sym(&x[0..nv], n),
        s: super::lmi::unvec_sym(&x[nv..2 * nv], n),
        value: x[n_vars - 1],
        dual_bound: match mode {
            Mode::MinGamma { .. } => sol.obj_val_dual,
            Mode::Backoff { .. } => -sol.obj_val_dual,
        },
        certificate,
        stats: SolveStats {
            iterations: sol.iterations,
            solve_time: sol.solve_time,
            r_prim: sol.r_prim,
            r_dual: sol.r_dual,
            n_vars,
            n_cones: cones.len(),
            n_rows: posed.rows,
            nnz,
        },
    }
}
