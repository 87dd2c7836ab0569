//! Gridded LPV gamma-performance synthesis with one constant Lyapunov pair (section II).
//!
//! 1. Minimum gamma: the LMIs of [`super::lmi`] on an active subset of the grid; every grid
//!    point is then checked, the violated ones join the subset, and the SDP is solved again
//!    until no point of the grid is violated (the final answer holds on ALL points).
//! 2. Bisection: the minimum-gamma objective is nearly flat at its infimum (approached as the
//!    Lyapunov pair grows towards the bound `R, S <= beta I`), so its last digits depend on the
//!    solver path and need not fall when `beta` grows. `gamma_opt` is therefore fixed by
//!    bisection on feasibility problems (maximal margin `t` at fixed gamma): the upper end is a
//!    level with a pair checked by eigenvalues on every grid point, the lower end a level where
//!    the LMIs of a subset of the points already have no solution (a subset's infeasibility is
//!    the grid's). The answer is the upper end, within `gamma_tol` of the lower; it cannot rise
//!    when the feasible set grows (larger `beta`) beyond that width.
//! 3. Back-off: at `gamma = backoff * gamma_opt` (default 1.2, as LPV toolboxes do) the pair
//!    `(R, S)` is re-solved to be centred (`[R I; I S] >= t I`, `t` maximal,
//!    `R, S <= backoff_beta I`), so that the explicit controller formula is well conditioned;
//!    again on all points. Its bound is separate from the search bound: the infimum may need a
//!    large pair, the shipped controller does not (docs/synthesis.md, 'The bound').

use super::lmi::{self, ProjectedLmi};
use super::sdp::{self, Mode, SdpOutcome};
use crate::lpv::augmented::{DesignModel, GenPlant, Subsystem};
use crate::lpv::grid::{Grid, GridPoint};
use clarabel::solver::SolverStatus;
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
    /// Relative width of the final bisection bracket on `gamma_opt`.
    pub gamma_tol: f64,
    pub max_rounds: usize,
    pub add_per_round: usize,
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
    pub stats: sdp::SolveStats,
    pub worst_violation: f64,
}

#[derive(Debug, Clone)]
pub struct SynthResult {
    /// The grid's minimum gamma: the largest of the subsystems' (upper end of the bracket).
    pub gamma_opt: f64,
    /// Lower end of the bracket: no pair within the search bound meets the LMIs below it.
    pub gamma_opt_lower: f64,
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
    /// The bisection found feasible levels far below the minimum-gamma solve's answer: that
    /// solve is not to be trusted (never seen on the presets).
    #[error("{phase}: the minimum-gamma solve ended at {gamma0}, but {feasible} is feasible on every grid point: that solve is wrong")]
    Bracket {
        phase: &'static str,
        gamma0: f64,
        feasible: f64,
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

/// Why a heading grid containing antipodal pairs is infeasible, in a control engineer's words.
pub fn antipodal_explanation(grid: &Grid) -> Option<String> {
    let pairs = grid.antipodal_pairs();
    if pairs.is_empty() {
        return None;
    }
    let shown: Vec<String> = pairs
        .iter()
        .take(3)
        .map(|(a, b)| format!("{:.0} and {:.0} deg", a.to_degrees(), b.to_degrees()))
        .collect();
    Some(format!(
        "the heading grid contains {} antipodal pair(s) of headings ({}{}). With the control in robot space (u = v_cmd), \
         the theta_c and d rows of the Jacobian change sign when theta_c -> theta_c + 180 deg (the rovers swap roles), \
         while one constant Lyapunov matrix cannot: the synthesis LMI that must be negative at one heading is then positive \
         at the other (docs/conventions.md, 'The paper's heading grid cannot be solved'). No quadratically stabilising controller with a \
         single Lyapunov function exists for both headings, whatever the weights. Use a heading window narrower than 180 deg \
         (designs/lpv1.toml: 0..90 deg) or a rotating-frame (any-heading) design.",
        pairs.len(),
        shown.join(", "),
        if pairs.len() > 3 { ", ..." } else { "" }
    ))
}

/// A solver-independent proof of infeasibility (docs/conventions.md): two grid points with the same `d`
/// whose plant rows for `theta_c` (or `d`) in `c' = J v` are exact negatives of each other. The
/// unit vector of that cluster state lies in the kernel used by the state-feedback LMI, where
/// the LMI reads `2 (A R)_kk = 2 sum_j A_kj R_jk`: the two points' values sum to zero for
/// EVERY `R`, so they cannot both be negative.
pub fn antipodal_certificate(
    model: &DesignModel,
    grid: &Grid,
) -> Option<(GridPoint, GridPoint, &'static str)> {
    let pts = grid.points();
    for (i, p) in pts.iter().enumerate() {
        for q in &pts[i + 1..] {
            if p.d != q.d {
                continue;
            }
            let (Ok(gp), Ok(gq)) = (
                model.subsystem_plant(Subsystem::Shape, p.d, p.rho2),
                model.subsystem_plant(Subsystem::Shape, q.d, q.rho2),
            ) else {
                continue;
            };
            // shape states: c = [theta_c, d, phi1, phi2] first
            for (row, name) in [(0usize, "theta_c"), (1, "d")] {
                let n = gp.a.ncols();
                let mut sum = 0.0;
                let mut mag = 0.0;
                for j in 0..n {
                    sum += (gp.a[(row, j)] + gq.a[(row, j)]).abs();
                    mag += gp.a[(row, j)].abs();
                }
                if mag > 0.0 && sum <= 1e-12 * mag {
                    return Some((*p, *q, name));
                }
            }
        }
    }
    None
}

struct PointLmis {
    point: GridPoint,
    x: ProjectedLmi,
    y: ProjectedLmi,
}

fn violation(p: &PointLmis, r: &DMatrix<f64>, s: &DMatrix<f64>, gamma: f64) -> f64 {
    let ex = super::analysis::max_eig_sym(&p.x.at(r, gamma));
    let ey = super::analysis::max_eig_sym(&p.y.at(s, gamma));
    ex.max(ey)
}

fn initial_subset(grid: &Grid, pts: &[PointLmis]) -> Vec<usize> {
    let (d0, d1) = grid.d_range();
    let (t0, t1) = grid.rho2_range();
    let tm = grid.rho2[grid.rho2.len() / 2];
    let dm = grid.d[grid.d.len() / 2];
    let wanted = [
        (d0, t0),
        (d0, t1),
        (d1, t0),
        (d1, t1),
        (d0, tm),
        (d1, tm),
        (dm, tm),
    ];
    let mut idx: Vec<usize> = Vec::new();
    for (d, t) in wanted {
        if let Some(i) = pts.iter().position(|p| p.point.d == d && p.point.rho2 == t) {
            if !idx.contains(&i) {
                idx.push(i);
            }
        }
    }
    idx
}

fn record(
    phase: &'static str,
    active: usize,
    gamma: f64,
    o: &SdpOutcome,
    worst: f64,
) -> SolveRecord {
    SolveRecord {
        phase,
        active_points: active,
        status: o.status,
        gamma,
        value: o.value,
        dual_bound: o.dual_bound,
        stats: o.stats,
        worst_violation: worst,
    }
}

/// One solve of `mode` on the LMIs of the active points, announced to the progress display.
fn solve_active(
    phase: &'static str,
    round: usize,
    n: usize,
    mode: Mode,
    pts: &[PointLmis],
    active: &[usize],
    progress: &mut dyn FnMut(Progress),
) -> SdpOutcome {
    progress(Progress::Solving {
        phase,
        round,
        active: active.len(),
        total: pts.len(),
    });
    let pairs: Vec<(&ProjectedLmi, &ProjectedLmi)> =
        active.iter().map(|&i| (&pts[i].x, &pts[i].y)).collect();
    sdp::solve(&pairs, n, mode)
}

/// Records a solve that did not succeed and names it as a solver failure.
fn solver_failure(
    phase: &'static str,
    active: usize,
    gamma: f64,
    o: &SdpOutcome,
    solves: &mut Vec<SolveRecord>,
) -> SynthError {
    solves.push(record(phase, active, gamma, o, f64::NAN));
    SynthError::Solver {
        phase,
        status: o.status,
        iterations: o.stats.iterations,
    }
}

/// The grid points (other than those `skip` says) whose LMIs the pair of `o` violates at
/// `gamma`, worst first.
fn ranked_violations(
    pts: &[PointLmis],
    o: &SdpOutcome,
    gamma: f64,
    skip: impl Fn(usize) -> bool,
) -> Vec<(usize, f64)> {
    let mut viol: Vec<(usize, f64)> = pts
        .iter()
        .enumerate()
        .filter(|(i, _)| !skip(*i))
        .map(|(i, p)| (i, violation(p, &o.r, &o.s, gamma)))
        .filter(|(_, v)| *v > 0.0)
        .collect();
    viol.sort_by(|a, b| b.1.partial_cmp(&a.1).unwrap());
    viol
}

/// Runs one phase of the active-set loop; returns the outcome valid on all points.
#[allow(clippy::too_many_arguments)]
fn active_set_phase(
    phase: &'static str,
    n: usize,
    mode_of: &dyn Fn() -> Mode,
    gamma_of: &dyn Fn(&SdpOutcome) -> f64,
    pts: &[PointLmis],
    active: &mut Vec<usize>,
    opts: &SynthOptions,
    solves: &mut Vec<SolveRecord>,
    progress: &mut dyn FnMut(Progress),
) -> Result<SdpOutcome, SynthError> {
    for round in 0..opts.max_rounds {
        let o = solve_active(phase, round, n, mode_of(), pts, active, progress);
        let level = gamma_of(&o);
        if status_infeasible(o.status) {
            solves.push(record(phase, active.len(), level, &o, f64::NAN));
            return Err(SynthError::Infeasible {
                reason: format!(
                    "Clarabel proves the LMIs infeasible ({:?}) on {} of the grid points",
                    o.status,
                    active.len()
                ),
            });
        }
        if !status_ok(o.status) {
            return Err(solver_failure(phase, active.len(), level, &o, solves));
        }
        let gamma = level;
        let viol = ranked_violations(pts, &o, gamma, |i| active.contains(&i));
        let worst = viol.first().map(|v| v.1).unwrap_or(0.0);
        let rec = record(phase, active.len(), gamma, &o, worst);
        progress(Progress::Solved(&rec));
        solves.push(rec);
        if viol.is_empty() {
            return Ok(o);
        }
        for (i, _) in viol.iter().take(opts.add_per_round) {
            active.push(*i);
        }
    }
    Err(SynthError::NotConverged {
        rounds: opts.max_rounds,
        worst: f64::NAN,
    })
}

/// The answer of [`feasible_at`].
enum Feasibility {
    /// A pair meeting the LMIs with margin `eps` on every grid point (checked by eigenvalues).
    Feasible(SdpOutcome),
    /// The LMIs of the active subset have no such pair: the solver's maximal margin is negative.
    Infeasible,
}

/// Is `gamma` feasible on the whole grid? Maximises the margin `t` on the active subset (the
/// back-off problem with the search bound); a negative optimum ends it (infeasible on a subset,
/// so on the grid); otherwise every grid point is checked and violated ones join the subset.
#[allow(clippy::too_many_arguments)]
fn feasible_at(
    phase: &'static str,
    n: usize,
    gamma: f64,
    pts: &[PointLmis],
    active: &mut Vec<usize>,
    opts: &SynthOptions,
    solves: &mut Vec<SolveRecord>,
    progress: &mut dyn FnMut(Progress),
) -> Result<Feasibility, SynthError> {
    let mode = Mode::Margin {
        gamma,
        eps: opts.eps,
        beta: opts.beta,
    };
    for round in 0..opts.max_rounds {
        let o = solve_active(phase, round, n, mode, pts, active, progress);
        if !status_ok(o.status) {
            return Err(solver_failure(phase, active.len(), gamma, &o, solves));
        }
        if o.value < 0.0 {
            let rec = record(phase, active.len(), gamma, &o, f64::NAN);
            progress(Progress::Solved(&rec));
            solves.push(rec);
            return Ok(Feasibility::Infeasible);
        }
        // every point, the posed ones too: the pair is certified on the whole grid
        let viol = ranked_violations(pts, &o, gamma, |_| false);
        let worst = viol.first().map(|v| v.1).unwrap_or(0.0);
        let rec = record(phase, active.len(), gamma, &o, worst);
        progress(Progress::Solved(&rec));
        solves.push(rec);
        let new: Vec<usize> = viol
            .iter()
            .map(|v| v.0)
            .filter(|i| !active.contains(i))
            .take(opts.add_per_round)
            .collect();
        if viol.is_empty() {
            return Ok(Feasibility::Feasible(o));
        }
        if new.is_empty() {
            // only posed points fail their own eigenvalue check: the margin is lost in rounding
            return Ok(Feasibility::Infeasible);
        }
        active.extend(new);
    }
    Err(SynthError::NotConverged {
        rounds: opts.max_rounds,
        worst: f64::NAN,
    })
}

/// Brackets the subsystem's minimum gamma below the minimum-gamma solve's answer `gamma0`
/// (feasible on every point, with its pair) and bisects to the relative width `gamma_tol`.
/// Returns `(upper, pair at upper, lower)`.
#[allow(clippy::too_many_arguments)]
fn bisect_gamma(
    phase: &'static str,
    n: usize,
    gamma0: f64,
    pair0: SdpOutcome,
    pts: &[PointLmis],
    active: &mut Vec<usize>,
    opts: &SynthOptions,
    solves: &mut Vec<SolveRecord>,
    progress: &mut dyn FnMut(Progress),
) -> Result<(f64, SdpOutcome, f64), SynthError> {
    let (mut hi, mut best) = (gamma0, pair0);
    let mut step = 1e-3_f64.max(2.0 * opts.gamma_tol);
    let mut lo = loop {
        let g = hi * (1.0 - step);
        match feasible_at(phase, n, g, pts, active, opts, solves, progress)? {
            Feasibility::Infeasible => break g,
            Feasibility::Feasible(o) => {
                hi = g;
                best = o;
                step *= 2.0;
                if step > 0.5 {
                    return Err(SynthError::Bracket {
                        phase,
                        gamma0,
                        feasible: hi,
                    });
                }
            }
        }
    };
    while hi - lo > opts.gamma_tol * hi {
        let mid = 0.5 * (lo + hi);
        match feasible_at(phase, n, mid, pts, active, opts, solves, progress)? {
            Feasibility::Infeasible => lo = mid,
            Feasibility::Feasible(o) => {
                hi = mid;
                best = o;
            }
        }
    }
    Ok((hi, best, lo))
}

/// The minimum gamma of the points `pts` with one constant pair: the minimum-gamma solve
/// (active-set loop), then the bisection. Returns the bracket `(upper, lower)`.
fn minimum(
    (min_phase, bisect_phase): (&'static str, &'static str),
    n: usize,
    pts: &[PointLmis],
    active: &mut Vec<usize>,
    opts: &SynthOptions,
    solves: &mut Vec<SolveRecord>,
    progress: &mut dyn FnMut(Progress),
) -> Result<(f64, f64), SynthError> {
    let (eps, beta) = (opts.eps, opts.beta);
    let min = active_set_phase(
        min_phase,
        n,
        &|| Mode::MinGamma { eps, beta },
        &|o| o.value,
        pts,
        active,
        opts,
        solves,
        progress,
    )?;
    let gamma0 = min.value;
    let (hi, _, lo) = bisect_gamma(
        bisect_phase,
        n,
        gamma0,
        min,
        pts,
        active,
        opts,
        solves,
        progress,
    )?;
    Ok((hi, lo))
}

/// The minimum gamma of a set of frozen plants (same state, input and output sizes) with one
/// constant Lyapunov pair, as [`synthesize`] finds it for a subsystem: the bracket
/// `(upper, lower)`. For checks of the LMIs against other methods on plants no design file
/// describes (e.g. a regularised variant of a subsystem plant).
pub fn min_gamma_of_plants(
    plants: &[GenPlant],
    opts: &SynthOptions,
) -> Result<(f64, f64), SynthError> {
    let Some(first) = plants.first() else {
        return Err(SynthError::Design("no plants".into()));
    };
    let pts: Vec<PointLmis> = plants
        .iter()
        .map(|g| PointLmis {
            point: GridPoint {
                d: f64::NAN,
                rho2: f64::NAN,
            },
            x: lmi::x_lmi(g),
            y: lmi::y_lmi(g),
        })
        .collect();
    let mut active: Vec<usize> = (0..pts.len()).collect();
    let mut solves = Vec::new();
    minimum(
        ("min-gamma", "bisection"),
        first.a.nrows(),
        &pts,
        &mut active,
        opts,
        &mut solves,
        &mut |_| {},
    )
}

/// The Lyapunov pair of one subsystem.
#[derive(Debug, Clone)]
pub struct SubsystemSolution {
    pub subsystem: Subsystem,
    /// The subsystem's own minimum gamma (upper end of its bisection bracket).
    pub gamma_opt: f64,
    /// Lower end of the bracket.
    pub gamma_lower: f64,
    pub r: DMatrix<f64>,
    pub s: DMatrix<f64>,
    /// Grid points whose LMIs were posed in the final solve (all others checked after it).
    pub active: Vec<GridPoint>,
    pub points: usize,
}

/// Synthesises the Lyapunov pairs of both subsystems on the grid: `gamma_opt` is the larger
/// of the two minima, and both pairs are re-solved at `gamma = backoff * gamma_opt`.
pub fn synthesize(
    model: &DesignModel,
    grid: &Grid,
    opts: &SynthOptions,
    progress: &mut dyn FnMut(Progress),
) -> Result<SynthResult, SynthError> {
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
    let mut solves = Vec::new();
    let mut per_sub = Vec::new();
    for sub in Subsystem::ALL {
        let mut pts: Vec<PointLmis> = Vec::with_capacity(grid.len());
        for p in grid.points() {
            // The centre subsystem does not depend on the heading: one point per d suffices.
            if sub == Subsystem::Centre && pts.iter().any(|q: &PointLmis| q.point.d == p.d) {
                continue;
            }
            let g = model
                .subsystem_plant(sub, p.d, p.rho2)
                .map_err(|e| SynthError::Design(format!("grid point d = {}: {e}", p.d)))?;
            pts.push(PointLmis {
                point: p,
                x: lmi::x_lmi(&g),
                y: lmi::y_lmi(&g),
            });
        }
        let mut active = initial_subset(grid, &pts);
        if active.is_empty() {
            active.push(0);
        }
        let phases = match sub {
            Subsystem::Centre => ("min-gamma (centre)", "bisection (centre)"),
            Subsystem::Shape => ("min-gamma (shape)", "bisection (shape)"),
        };
        let (hi, lo) = minimum(
            phases,
            sub.size() * 4,
            &pts,
            &mut active,
            opts,
            &mut solves,
            progress,
        )
        .map_err(|e| match (e, antipodal_explanation(grid)) {
            (SynthError::Infeasible { reason }, Some(why)) => SynthError::Infeasible {
                reason: format!("{why} ({reason})"),
            },
            (e, _) => e,
        })?;
        per_sub.push((sub, pts, active, hi, lo));
    }
    let gamma_opt = per_sub.iter().map(|p| p.3).fold(0.0, f64::max);
    let gamma_opt_lower = per_sub.iter().map(|p| p.4).fold(0.0, f64::max);
    let gamma = opts.backoff * gamma_opt;
    let beta = opts.backoff_beta;
    let eps = opts.eps;
    let mut subs = Vec::new();
    let mut worst = f64::NEG_INFINITY;
    let mut cmin = f64::INFINITY;
    for (sub, pts, mut active, g_sub, g_lower) in per_sub {
        let phase = match sub {
            Subsystem::Centre => "back-off (centre)",
            Subsystem::Shape => "back-off (shape)",
        };
        let n = sub.size() * 4;
        let back = active_set_phase(
            phase,
            n,
            &|| Mode::Backoff { gamma, eps, beta },
            &|_| gamma,
            &pts,
            &mut active,
            opts,
            &mut solves,
            progress,
        )?;
        if back.value < 0.0 {
            return Err(SynthError::Infeasible {
                reason: format!(
                    "the {phase} solve finds no pair with R, S <= {beta} I at gamma = {gamma:.6} \
                     ({} x gamma_opt, margin t = {:.3e}): raise solver.backoff_beta or solver.backoff",
                    opts.backoff, back.value
                ),
            });
        }
        worst = worst.max(
            pts.iter()
                .map(|p| violation(p, &back.r, &back.s, gamma))
                .fold(f64::NEG_INFINITY, f64::max),
        );
        cmin = cmin.min(lmi::coupling_min_eig(&back.r, &back.s));
        subs.push(SubsystemSolution {
            subsystem: sub,
            gamma_opt: g_sub,
            gamma_lower: g_lower,
            r: back.r,
            s: back.s,
            active: active.iter().map(|&i| pts[i].point).collect(),
            points: pts.len(),
        });
    }
    Ok(SynthResult {
        gamma_opt,
        gamma_opt_lower,
        gamma,
        subs,
        solves,
        worst_synthesis_eig: worst,
        coupling_min_eig: cmin,
    })
}
