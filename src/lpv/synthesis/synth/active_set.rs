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

/// One subsystem's search (or a set of plants'): the LMIs of its points, the points posed so
/// far, the options, the record of every solve and the progress display, which every phase
/// of it reads and extends ([`super::minimum`], the back-off).
pub(super) struct Search<'a> {
    /// The size of `R` and `S`.
    pub(super) n: usize,
    pub(super) pts: &'a [PointLmis],
    /// The points whose LMIs are posed (indices into `pts`); the phases add to it.
    pub(super) active: &'a mut Vec<usize>,
    pub(super) opts: &'a SynthOptions,
    pub(super) solves: &'a mut Vec<SolveRecord>,
    pub(super) progress: &'a mut dyn FnMut(Progress),
}

impl Search<'_> {
    /// One solve of `mode` on the LMIs of the active points, announced to the progress display.
    fn solve_active(&mut self, phase: &'static str, round: usize, mode: Mode) -> SdpOutcome {
        (self.progress)(Progress::Solving {
            phase,
            round,
            active: self.active.len(),
            total: self.pts.len(),
        });
        let pairs: Vec<(&ProjectedLmi, &ProjectedLmi)> = self
            .active
            .iter()
            .map(|&i| (&self.pts[i].x, &self.pts[i].y))
            .collect();
        sdp::solve(&pairs, self.n, mode)
    }

    /// Records a solve that did not succeed and names it as a solver failure.
    fn solver_failure(&mut self, phase: &'static str, gamma: f64, o: &SdpOutcome) -> SynthError {
        let rec = record(phase, self.active.len(), gamma, o, f64::NAN);
        self.solves.push(rec);
        SynthError::Solver {
            phase,
            status: o.status,
            iterations: o.stats.iterations,
        }
    }

    /// Runs one phase of the active-set loop: solve on the active points, check every point by
    /// eigenvalues, add the worst violated ones, until none is; returns the outcome valid on
    /// all points.
    pub(super) fn phase(
        &mut self,
        phase: &'static str,
        mode_of: &dyn Fn() -> Mode,
        gamma_of: &dyn Fn(&SdpOutcome) -> f64,
    ) -> Result<SdpOutcome, SynthError> {
        for round in 0..self.opts.max_rounds {
            let o = self.solve_active(phase, round, mode_of());
            let level = gamma_of(&o);
            if status_infeasible(o.status) {
                let rec = record(phase, self.active.len(), level, &o, f64::NAN);
                self.solves.push(rec);
                return Err(SynthError::Infeasible {
                    reason: format!(
                        "Clarabel proves the LMIs infeasible ({:?}) on {} of the grid points",
                        o.status,
                        self.active.len()
                    ),
                });
            }
            if !status_ok(o.status) {
                return Err(self.solver_failure(phase, level, &o));
            }
            let gamma = level;
            let viol = ranked_violations(self.pts, &o, gamma, |i| self.active.contains(&i));
            let worst = viol.first().map(|v| v.1).unwrap_or(0.0);
            let rec = record(phase, self.active.len(), gamma, &o, worst);
            (self.progress)(Progress::Solved(&rec));
            self.solves.push(rec);
            if viol.is_empty() {
                return Ok(o);
            }
            for (i, _) in viol.iter().take(self.opts.add_per_round) {
                self.active.push(*i);
            }
        }
        Err(SynthError::NotConverged {
            rounds: self.opts.max_rounds,
            worst: f64::NAN,
        })
    }

    /// [`Self::phase`] with the solve's equilibration `first`, and once more with the other
    /// choice if Clarabel stops without a result ([`SynthError::Solver`]); `mode_of` makes the
    /// mode for an equilibration.
    pub(super) fn phase_with_retry(
        &mut self,
        phase: &'static str,
        first: bool,
        mode_of: &dyn Fn(bool) -> Mode,
        gamma_of: &dyn Fn(&SdpOutcome) -> f64,
    ) -> Result<SdpOutcome, SynthError> {
        match self.phase(phase, &|| mode_of(first), gamma_of) {
            Err(SynthError::Solver { .. }) => self.phase(phase, &|| mode_of(!first), gamma_of),
            other => other,
        }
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
