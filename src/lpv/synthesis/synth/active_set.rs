//! The active-set loop: the LMIs posed on a subset of the grid points, every point checked by
//! eigenvalues after each solve, the violated ones added until none is.

use super::{status_infeasible, status_ok, Progress, SolveRecord, SynthError, SynthOptions};
use crate::lpv::grid::{Grid, GridPoint};
use crate::lpv::synthesis::analysis::max_eig_sym;
use crate::lpv::synthesis::lmi::ProjectedLmi;
use crate::lpv::synthesis::sdp::{self, Mode, SdpOutcome};
use nalgebra::DMatrix;

pub(super) struct PointLmis {
    pub(super) point: GridPoint,
    pub(super) x: ProjectedLmi,
    pub(super) y: ProjectedLmi,
}

pub(super) fn violation(p: &PointLmis, r: &DMatrix<f64>, s: &DMatrix<f64>, gamma: f64) -> f64 {
    let ex = max_eig_sym(&p.x.at(r, gamma));
    let ey = max_eig_sym(&p.y.at(s, gamma));
    ex.max(ey)
}

pub(super) fn initial_subset(grid: &Grid, pts: &[PointLmis]) -> Vec<usize> {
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
        certified_below: o.certificate.infeasible_below(),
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
pub(super) fn active_set_phase(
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

/// [`active_set_phase`] with the solve's equilibration `first`, and once more with the other
/// choice if Clarabel stops without a result ([`SynthError::Solver`]); `mode_of` makes the
/// mode for an equilibration.
#[allow(clippy::too_many_arguments)]
pub(super) fn phase_with_retry(
    phase: &'static str,
    n: usize,
    first: bool,
    mode_of: &dyn Fn(bool) -> Mode,
    gamma_of: &dyn Fn(&SdpOutcome) -> f64,
    pts: &[PointLmis],
    active: &mut Vec<usize>,
    opts: &SynthOptions,
    solves: &mut Vec<SolveRecord>,
    progress: &mut dyn FnMut(Progress),
) -> Result<SdpOutcome, SynthError> {
    let mut solve = |equilibrate: bool, active: &mut Vec<usize>, solves: &mut Vec<SolveRecord>| {
        active_set_phase(
            phase,
            n,
            &|| mode_of(equilibrate),
            gamma_of,
            pts,
            active,
            opts,
            solves,
            progress,
        )
    };
    match solve(first, active, solves) {
        Err(SynthError::Solver { .. }) => solve(!first, active, solves),
        other => other,
    }
}

/// The largest eigenvalue of the synthesis LMIs over the points `pts` at `gamma`.
pub(super) fn worst_violation(
    pts: &[PointLmis],
    r: &DMatrix<f64>,
    s: &DMatrix<f64>,
    gamma: f64,
) -> f64 {
    pts.iter()
        .map(|p| violation(p, r, s, gamma))
        .fold(f64::NEG_INFINITY, f64::max)
}
