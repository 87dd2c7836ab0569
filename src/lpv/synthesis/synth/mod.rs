//! Gridded LPV gamma-performance synthesis with one constant Lyapunov pair (section II).
//!
//! 1. Minimum gamma: the LMIs of [`super::lmi`] on an active subset of the grid points with
//!    distinct plants; every point is then checked, the violated ones join the subset, and the
//!    SDP is solved again until no point is violated.
//! 2. The answer is bracketed by two certificates computed from that solve, nothing trusted of
//!    the solver's status (`minimum`, [`Bracket`]): above, a pair that meets every grid
//!    point's LMIs, checked by eigenvalues (the solve's pair, moved toward a centred pair as far
//!    as needed, and the level lowered as far as the pair allows); below, the solve's dual point
//!    completed into a certificate that no pair with `R, S <= beta I` exists at lower levels
//!    ([`super::sdp::DualCertificate`]).
//! 3. Back-off: at `gamma = backoff * gamma_opt` (default 1.2, as LPV toolboxes do) the pair
//!    `(R, S)` is re-solved to be centred (`[R I; I S] >= t I`, `t` maximal,
//!    `R, S <= backoff_beta I`), so that the explicit controller formula is well conditioned;
//!    again on all points. Its bound is separate from the search bound: the infimum may need a
//!    large pair, the shipped controller does not (docs/synthesis.md, 'The bound').

mod active_set;
mod antipodal;
mod minimum;
pub mod plants;

pub use antipodal::{antipodal_certificate, antipodal_explanation};
pub use minimum::{min_gamma_of_plants, Bracket};

use super::lmi;
use super::sdp::{self, Mode, SdpOutcome};
use crate::lpv::augmented::{DesignModel, GenPlant, Subsystem};
use crate::lpv::grid::{Grid, GridPoint};
use active_set::{initial_subset, worst_violation, PointLmis, Search};
use clarabel::solver::SolverStatus;
use minimum::{certifies, minimum};
use nalgebra::DMatrix;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SynthOptions {
    /// `gamma = backoff * gamma_opt` for the shipped controller.
    pub backoff: f64,
    /// Margin of every LMI: `L <= -eps I`.
    pub eps: f64,
    /// Bound `R, S <= beta I` (scaled coordinates) in the search for `gamma_opt`.
    pub beta: f64,
    /// Bound `R, S <= backoff_beta I` on the shipped (back-off) pair.
    pub backoff_beta: f64,
    /// Accepted from design files (`solver.gamma_tol`) for compatibility; unused since
    /// gamma_opt is no longer found by bisection.
    pub gamma_tol: f64,
    pub max_rounds: usize,
    pub add_per_round: usize,
    /// The rovers' limits (`[limits]` of the design file): with them, the anti-windup
    /// compensator is designed too ([`super::aw_design`]).
    pub limits: Option<crate::lpv::artifact::LimitsData>,
    /// Its guaranteed decay rate (1/s).
    pub aw_decay_rate: f64,
}

impl Default for SynthOptions {
    fn default() -> Self {
        SynthOptions {
            backoff: 1.2,
            eps: 1e-7,
            beta: 1e3,
            backoff_beta: 1e3,
            gamma_tol: 1e-4,
            max_rounds: 30,
            add_per_round: 4,
            limits: None,
            aw_decay_rate: 2.0,
        }
    }
}

/// One SDP solve, for the report.
#[derive(Debug, Clone)]
pub struct SolveRecord {
    pub phase: &'static str,
    pub active_points: usize,
    pub status: clarabel::solver::SolverStatus,
    /// The level solved at (the minimum found, for the minimum-gamma solves).
    pub gamma: f64,
    /// gamma (minimum-gamma solves) or the margin t (bisection and back-off).
    pub value: f64,
    /// The solver's dual bound on `value` ([`sdp::SdpOutcome::dual_bound`]).
    pub dual_bound: f64,
    /// The level below which the solve's dual point certifies that no pair exists
    /// ([`sdp::DualCertificate::infeasible_below`]; `-inf`: it certifies nothing).
    pub certified_below: f64,
    pub stats: sdp::SolveStats,
    pub worst_violation: f64,
}

#[derive(Debug, Clone)]
pub struct SynthResult {
    /// The grid's minimum gamma: the largest of the subsystems' upper ends (a level with a pair
    /// checked by eigenvalues on every grid point, [`Bracket`]).
    pub gamma_opt: f64,
    /// The certified lower end: no pair within the search bound meets the LMIs below it (a
    /// dual certificate, [`crate::lpv::sdp::DualCertificate`]).
    pub gamma_opt_lower: f64,
    /// The solver's estimate of the infimum (the largest of the subsystems').
    pub gamma_opt_estimate: f64,
    /// The bound the shipped pair was centred within: `backoff_beta`, or the search bound
    /// `beta` where a subsystem's centred pair needed more room.
    pub backoff_beta: f64,
    /// Subsystems whose shipped pair is the gamma_opt pair itself: the back-off solve could not
    /// centre one (its controller stands only on the verification).
    pub uncentred: Vec<Subsystem>,
    pub gamma: f64,
    pub subs: Vec<SubsystemSolution>,
    pub solves: Vec<SolveRecord>,
    /// Largest eigenvalue of the synthesis LMIs over all grid points at `gamma` (< 0).
    pub worst_synthesis_eig: f64,
    pub coupling_min_eig: f64,
}

/// Why a synthesis gave no controller (typed at the library seam; the CLI prints the message).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SynthError {
    /// The LMIs have no solution on the grid.
    #[error("infeasible: {reason}")]
    Infeasible { reason: String },
    /// The solver did not reach a solution: a failure, never a result.
    #[error("solver failure in the {phase} solve: Clarabel stopped with {status:?} after {iterations} iterations (no result is reported)")]
    Solver {
        phase: &'static str,
        status: SolverStatus,
        iterations: u32,
    },
    /// Two certificates contradict each other: a dual certificate says no pair exists below
    /// `lower`, yet a pair checked by eigenvalues holds at `upper < lower` (never seen).
    #[error("{phase}: the certificates contradict each other: no pair below {lower} by the dual certificate, but a pair verified at {upper}; the numerics are not to be trusted")]
    Bracket {
        phase: &'static str,
        lower: f64,
        upper: f64,
    },
    /// No solve gave a pair that holds on every grid point (checked by eigenvalues).
    #[error("{phase}: no Lyapunov pair the solver returned holds on every grid point (at gamma = {gamma:.6} the worst LMI eigenvalue is {worst:+.2e}): the solver could not reach a pair it can certify")]
    Unverified {
        phase: &'static str,
        gamma: f64,
        worst: f64,
    },
    /// Bad design data.
    #[error("design: {0}")]
    Design(String),
    /// The active-set loop did not converge.
    #[error("the active-set loop did not converge in {rounds} rounds (worst violation {worst:e})")]
    NotConverged { rounds: usize, worst: f64 },
}

/// Progress events for a progress bar.
pub enum Progress<'a> {
    Solving {
        phase: &'static str,
        round: usize,
        active: usize,
        total: usize,
    },
    Solved(&'a SolveRecord),
}

/// `AlmostSolved` (Clarabel's reduced-accuracy solution) is accepted: the minimum-gamma problem
/// approaches its infimum at the bound on `R, S`, where the last digits depend on the BLAS
/// summation order (seen with `OPENBLAS_NUM_THREADS=1`). It is recorded as such, and nothing is
/// trusted on it: every point is re-checked by eigenvalues, and the final controller is
/// verified independently of the solver. Any other status is a solver failure.
fn status_ok(s: SolverStatus) -> bool {
    matches!(s, SolverStatus::Solved | SolverStatus::AlmostSolved)
}

fn status_infeasible(s: SolverStatus) -> bool {
    matches!(
        s,
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible
    )
}

/// The Lyapunov pair of one subsystem.
#[derive(Debug, Clone)]
pub struct SubsystemSolution {
    pub subsystem: Subsystem,
    /// The subsystem's own minimum gamma: the upper end of its bracket ([`Bracket`]).
    pub gamma_opt: f64,
    /// The bracket's certified lower end.
    pub gamma_lower: f64,
    /// The solver's estimate of the infimum (not a certificate).
    pub gamma_estimate: f64,
    /// The pair that holds at `gamma_opt` (the shipped pair is the back-off's, `r`, `s`).
    pub opt_r: DMatrix<f64>,
    pub opt_s: DMatrix<f64>,
    pub r: DMatrix<f64>,
    pub s: DMatrix<f64>,
    /// Grid points whose LMIs were posed in the final solve (all others checked after it).
    pub active: Vec<GridPoint>,
    pub points: usize,
}

/// One subsystem's points and the active set of its search, kept from the minimum gamma to
/// the back-off.
struct SubsystemPoints {
    sub: Subsystem,
    pts: Vec<PointLmis>,
    active: Vec<usize>,
}

impl SubsystemPoints {
    fn search<'a>(
        &'a mut self,
        opts: &'a SynthOptions,
        solves: &'a mut Vec<SolveRecord>,
        progress: &'a mut dyn FnMut(Progress),
    ) -> Search<'a> {
        Search {
            n: self.sub.size() * 4,
            pts: &self.pts,
            active: &mut self.active,
            opts,
            solves,
            progress,
        }
    }
}

impl SubsystemSolution {
    /// A subsystem's bracket and shipped pair, with the points of its search.
    fn new(points: &SubsystemPoints, bracket: Bracket, (r, s): LyapunovPair) -> SubsystemSolution {
        let SubsystemPoints { sub, pts, active } = points;
        SubsystemSolution {
            subsystem: *sub,
            gamma_opt: bracket.upper,
            gamma_lower: bracket.lower,
            gamma_estimate: bracket.estimate,
            opt_r: bracket.r,
            opt_s: bracket.s,
            r,
            s,
            active: active.iter().map(|&i| pts[i].point).collect(),
            points: pts.len(),
        }
    }
}

/// Synthesises the Lyapunov pairs of both subsystems on the grid: `gamma_opt` is the larger
/// of the two minima, and both pairs are re-solved at `gamma = backoff * gamma_opt`.
pub fn synthesize(
    model: &DesignModel,
    grid: &Grid,
    opts: &SynthOptions,
    progress: &mut dyn FnMut(Progress),
) -> Result<SynthResult, SynthError> {
    sdp::single_threaded_blas();
    check_design(model, grid)?;
    let mut solves = Vec::new();
    let mut per_sub = Vec::new();
    for sub in Subsystem::ALL {
        let pts = distinct_points(model, grid, sub)?;
        let mut active = initial_subset(grid, &pts);
        if active.is_empty() {
            active.push(0);
        }
        let mut points = SubsystemPoints { sub, pts, active };
        let mut search = points.search(opts, &mut solves, &mut *progress);
        let bracket = subsystem_minimum(sub, grid, &mut search)?;
        per_sub.push((points, bracket));
    }
    let gamma_opt = per_sub.iter().map(|p| p.1.upper).fold(0.0, f64::max);
    let gamma_opt_lower = per_sub.iter().map(|p| p.1.lower).fold(0.0, f64::max);
    let gamma_opt_estimate = per_sub.iter().map(|p| p.1.estimate).fold(0.0, f64::max);
    let gamma = opts.backoff * gamma_opt;
    let mut subs = Vec::new();
    let mut worst = f64::NEG_INFINITY;
    let mut cmin = f64::INFINITY;
    let mut backoff_beta_used = opts.backoff_beta;
    let mut uncentred = Vec::new();
    for (mut points, bracket) in per_sub {
        let sub = points.sub;
        let mut search = points.search(opts, &mut solves, &mut *progress);
        let phase = match sub {
            Subsystem::Centre => "back-off (centre)",
            Subsystem::Shape => "back-off (shape)",
        };
        let (back, centring) = shipped_pair(phase, &mut search, &bracket, gamma)?;
        match centring {
            Centring::Within => {}
            Centring::Wide => backoff_beta_used = backoff_beta_used.max(opts.beta),
            Centring::Uncentred => uncentred.push(sub),
        }
        worst = worst.max(worst_violation(&points.pts, &back.0, &back.1, gamma));
        cmin = cmin.min(lmi::coupling_min_eig(&back.0, &back.1));
        subs.push(SubsystemSolution::new(&points, bracket, back));
    }
    Ok(SynthResult {
        gamma_opt,
        gamma_opt_lower,
        gamma_opt_estimate,
        gamma,
        backoff_beta: backoff_beta_used,
        uncentred,
        subs,
        solves,
        worst_synthesis_eig: worst,
        coupling_min_eig: cmin,
    })
}

/// The minimum gamma of subsystem `sub` on its points ([`minimum`]); an infeasibility is
/// explained by the grid's antipodal headings where it has any.
fn subsystem_minimum(
    sub: Subsystem,
    grid: &Grid,
    search: &mut Search,
) -> Result<Bracket, SynthError> {
    let phases = match sub {
        Subsystem::Centre => ("min-gamma (centre)", "anchor (centre)"),
        Subsystem::Shape => ("min-gamma (shape)", "anchor (shape)"),
    };
    minimum(phases, search).map_err(|e| match (e, antipodal_explanation(grid)) {
        (SynthError::Infeasible { reason }, Some(why)) => SynthError::Infeasible {
            reason: format!("{why} ({reason})"),
        },
        (e, _) => e,
    })
}

/// What needs no solver: an empty grid, a design the model refuses, and a heading grid whose
/// antipodal pairs prove the LMIs infeasible ([`antipodal_certificate`]).
fn check_design(model: &DesignModel, grid: &Grid) -> Result<(), SynthError> {
    if grid.is_empty() {
        return Err(SynthError::Design("the grid is empty".into()));
    }
    let (d0, d1) = grid.d_range();
    model.validate(d0, d1).map_err(SynthError::Design)?;
    if let Some((p, q, row)) = antipodal_certificate(model, grid) {
        let why = antipodal_explanation(grid).unwrap_or_default();
        return Err(SynthError::Infeasible {
            reason: format!(
                "{why} Certificate: at d = {:.3} m the {row} rows of the plant at theta_c = {:.0} deg and {:.0} deg are exact negatives, \
                 so the state-feedback LMI's {row} diagonal entries sum to zero for every Lyapunov matrix (checked without the solver).",
                p.d,
                p.rho2.to_degrees(),
                q.rho2.to_degrees()
            ),
        });
    }
    Ok(())
}

/// The LMIs of subsystem `sub` at the grid points, one per distinct plant.
fn distinct_points(
    model: &DesignModel,
    grid: &Grid,
    sub: Subsystem,
) -> Result<Vec<PointLmis>, SynthError> {
    let mut pts: Vec<PointLmis> = Vec::with_capacity(grid.len());
    let mut plants: Vec<GenPlant> = Vec::with_capacity(grid.len());
    for p in grid.points() {
        let g = model
            .subsystem_plant(sub, p.d, p.rho2)
            .map_err(|e| SynthError::Design(format!("grid point d = {}: {e}", p.d)))?;
        // Grid points with the same subsystem plant pose the same LMIs: one of them is
        // enough (the centre of a world-frame design does not depend on the heading). The
        // test is equality of the plant, not a property assumed of the subsystem: in the
        // rotating frame the centre turns with omega and every omega counts.
        if plants.contains(&g) {
            continue;
        }
        plants.push(g.clone());
        pts.push(PointLmis {
            point: p,
            x: lmi::x_lmi(&g),
            y: lmi::y_lmi(&g),
        });
    }
    Ok(pts)
}

/// A Lyapunov pair `(R, S)`.
type LyapunovPair = (DMatrix<f64>, DMatrix<f64>);

/// Where the shipped pair of a subsystem comes from ([`shipped_pair`]).
enum Centring {
    /// The back-off solve centred it within `backoff_beta`.
    Within,
    /// It needed the search bound `beta` to be centred.
    Wide,
    /// No centred pair: the gamma_opt pair itself.
    Uncentred,
}

/// The shipped pair of one subsystem (`phase` names its solves) at
/// `gamma = backoff * gamma_opt` (section II, step 3).
fn shipped_pair(
    phase: &'static str,
    search: &mut Search,
    bracket: &Bracket,
    gamma: f64,
) -> Result<(LyapunovPair, Centring), SynthError> {
    let opts = search.opts;
    let pts = search.pts;
    let beta = opts.backoff_beta;
    let eps = opts.eps;
    let mut back_off = |beta: f64| {
        // with equilibration first, without if Clarabel stops without a result. The centred
        // pair is not unique (the margin's maximum is flat), and which one the solver picks
        // shows in the transients: measured on LPV1 any heading, the equilibrated solve's
        // pair (margin 0.1410) settles the turning scenario's heading to 0.009 rad 3 s after
        // the turn, the unequilibrated one's (margin 0.1431) to 0.029 rad.
        search.phase_with_retry(
            phase,
            true,
            &|equilibrate| Mode::Backoff {
                gamma,
                eps,
                beta,
                equilibrate,
            },
            &|_| gamma,
        )
    };
    // The centred pair within backoff_beta; where it needs more room (small W2 gains:
    // cheap control needs a larger pair), within the search bound, where it always exists
    // (the gamma_opt pair meets the LMIs at gamma_opt < gamma); where Clarabel cannot
    // centre it there either, the gamma_opt pair itself, uncentred (the verification
    // decides whether its controller is good).
    let mut centring = Centring::Within;
    let mut centred = if_centred(back_off(beta))?;
    if centred.is_none() && opts.beta > beta {
        centred = if_centred(back_off(opts.beta))?;
        if centred.is_some() {
            centring = Centring::Wide;
        }
    }
    match centred {
        Some(o) => Ok(((o.r, o.s), centring)),
        None if lmi::coupling_min_eig(&bracket.r, &bracket.s) > 0.0
            && certifies(pts, &bracket.r, &bracket.s, gamma, opts.beta) =>
        {
            Ok(((bracket.r.clone(), bracket.s.clone()), Centring::Uncentred))
        }
        None => Err(SynthError::Infeasible {
            reason: format!(
                "the {phase} solve finds no centred pair with R, S <= {:e} I at gamma = {gamma:.6} \
                 ({} x gamma_opt), and the gamma_opt pair's coupling is singular: raise solver.backoff",
                beta.max(opts.beta),
                opts.backoff
            ),
        }),
    }
}

/// A back-off solve's pair if it is centred (margin `t >= 0`); none where the margin is
/// negative or Clarabel stopped without a result; any other error stands.
fn if_centred(solve: Result<SdpOutcome, SynthError>) -> Result<Option<SdpOutcome>, SynthError> {
    match solve {
        Ok(o) if o.value >= 0.0 => Ok(Some(o)),
        Ok(_) | Err(SynthError::Solver { .. }) => Ok(None),
        Err(e) => Err(e),
    }
}
