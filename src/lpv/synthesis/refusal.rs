//! Why a design is refused, in the terms of the design file: which check failed, where, by how
//! much, and what to change. Every refusal names a property of the problem (no pair exists,
//! the heading window is near its limit, the grid is too coarse, a weight is ill-posed) or says
//! plainly that it is a limit of the numerics or a defect of this program; `synth` prints it.

use super::pipeline::{second_value, LpvReport, PipelineError};
use super::synth::SynthError;
use crate::lpv::augmented::{DesignModel, Frame};
use crate::lpv::grid::{Grid, GridPoint};

/// What kind of reason a refusal gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RefusalKind {
    /// The LMIs have no solution on the grid (certified: the antipodal-heading certificate or
    /// the solver's infeasibility certificate).
    Infeasible,
    /// A world-frame heading window near 180 degrees, the infeasible limit: the solver reaches
    /// no pair it can certify.
    WindowTooWide,
    /// The controller holds at the design grid's points but not between them.
    GridTooCoarse,
    /// The weights or the plant make the problem ill-posed (regularity, a bad value).
    IllPosed,
    /// The solver reached no result that can be certified: a limit of the numerics, not a
    /// property of the problem.
    Numerics,
    /// A check failed where the theory says it holds (eq. (27) at a design-grid point where the
    /// synthesis LMIs hold, the world frame of a verified rotating design, two contradicting
    /// certificates): a defect of this program.
    Defect,
}

/// A refused design.
#[derive(Debug, Clone, PartialEq)]
pub struct Refusal {
    pub kind: RefusalKind,
    /// The check or solve that failed.
    pub check: String,
    /// Where: grid points, a subsystem, a phase.
    pub at: String,
    /// By how much: an eigenvalue, a level, a solver status.
    pub by: String,
    /// What to change, in the design file's terms.
    pub remedy: String,
}

impl std::fmt::Display for Refusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} fails at {}: {}.", self.check, self.at, self.by)?;
        if !self.remedy.is_empty() {
            write!(f, " What to change: {}.", self.remedy)?;
        }
        f.write_str(" The controller is not written")
    }
}

/// The heading window of a world-frame grid in degrees (`None` in the rotating frame).
fn window_deg(model: &DesignModel, grid: &Grid) -> Option<f64> {
    (model.frame == Frame::World).then(|| {
        let (a, b) = grid.rho2_range();
        (b - a).to_degrees()
    })
}

fn grid_has_antipodes(model: &DesignModel, grid: &Grid) -> bool {
    model.frame == Frame::World && !grid.antipodal_pairs().is_empty()
}

/// Windows wider than this (degrees) are near the antipodal limit (180 degrees, infeasible).
const WIDE_WINDOW_DEG: f64 = 120.0;

fn near(x: f64, values: &[f64]) -> bool {
    values
        .iter()
        .any(|v| (x - v).abs() <= 1e-9 * v.abs().max(1.0))
}

/// What to change for a heading window of `w` degrees near the antipodal limit.
fn narrow(w: f64) -> String {
    format!(
        "The heading window spans {w:.0} deg; one constant Lyapunov pair cannot serve headings 180 deg apart \
         (docs/conventions.md), and windows this wide approach that limit: narrow grid.theta_c_deg (90 deg \
         solves with the paper's weights), or design for every heading with grid.omega_max"
    )
}

impl Refusal {
    /// The refusal for a pipeline that stopped without a report.
    pub fn from_error(e: &PipelineError, model: &DesignModel, grid: &Grid) -> Refusal {
        match e {
            PipelineError::Regularity => Refusal {
                kind: RefusalKind::IllPosed,
                check: "regularity of the augmented plant".into(),
                at: format!("d = {:.3} m", grid.d_range().0),
                by: "see the regularity line above".into(),
                remedy: "W2 must be biproper (n1 != 0, so that D12 has full column rank) and W1 strictly proper (no n1)".into(),
            },
            PipelineError::AntiWindup(e) => Refusal {
                kind: match e {
                    super::aw_design::AwError::Limits(_) => RefusalKind::IllPosed,
                    super::aw_design::AwError::Infeasible { .. } => RefusalKind::Infeasible,
                    _ => RefusalKind::Numerics,
                },
                check: "the anti-windup compensator's LMIs".into(),
                at: "the design grid".into(),
                by: e.to_string(),
                remedy: "lower anti_windup.decay_rate, or leave out [anti_windup] (2 1/s by default)".into(),
            },
            PipelineError::Model(m) => Refusal {
                kind: RefusalKind::IllPosed,
                check: "the plant or controller model".into(),
                at: "the design".into(),
                by: m.clone(),
                remedy: "correct the value named".into(),
            },
            PipelineError::Synth(s) => Refusal::from_synth_error(s, model, grid),
        }
    }

    /// The refusal for a synthesis that gave no controller: a property of the problem
    /// (infeasible, a window too wide) or a limit of the numerics, told apart.
    fn from_synth_error(s: &SynthError, model: &DesignModel, grid: &Grid) -> Refusal {
        let wide = window_deg(model, grid).filter(|w| *w > WIDE_WINDOW_DEG);
        match s {
            SynthError::Design(m) => Refusal {
                kind: RefusalKind::IllPosed,
                check: "the design's values".into(),
                at: "the design file".into(),
                by: m.clone(),
                remedy: "correct the value named".into(),
            },
            SynthError::Infeasible { reason } => Refusal {
                kind: RefusalKind::Infeasible,
                check: "the synthesis LMIs".into(),
                at: "the design grid".into(),
                by: format!("infeasible: {reason}"),
                remedy: match (wide, model.frame) {
                    // the antipodal certificate's reason says what to change
                    _ if grid_has_antipodes(model, grid) => String::new(),
                    (Some(w), _) => narrow(w),
                    (None, Frame::World) => "narrow grid.theta_c_deg or design for every heading with grid.omega_max".into(),
                    (None, Frame::Rotating) => "lower grid.omega_max (the heading-rate bound) or raise solver.backoff".into(),
                },
            },
            SynthError::Solver { phase, status, iterations } => Refusal {
                kind: if wide.is_some() { RefusalKind::WindowTooWide } else { RefusalKind::Numerics },
                check: format!("the {phase} solve"),
                at: "the design grid".into(),
                by: format!("Clarabel stopped with {status:?} after {iterations} iterations, with and without equilibration"),
                remedy: match wide {
                    Some(w) => narrow(w),
                    None => "a limit of the numerics, not of the design: a search bound solver.beta of 1e3 is better conditioned (gamma_opt then rises by 0.1-6 %); W2 gains below 0.2 against W1 gains above 10 need the largest pairs".into(),
                },
            },
            SynthError::Unverified { phase, gamma, worst } => Refusal {
                kind: if wide.is_some() { RefusalKind::WindowTooWide } else { RefusalKind::Numerics },
                check: format!("the {phase} solve's pair"),
                at: "the design grid".into(),
                by: format!("at gamma = {gamma:.4} its largest LMI eigenvalue is {worst:+.2e}, and no centred pair made it certifiable"),
                remedy: match wide {
                    Some(w) => narrow(w),
                    None => "a limit of the numerics: try solver.beta = 1e3 (better conditioned)".into(),
                },
            },
            SynthError::NotConverged { rounds, worst } => Refusal {
                kind: RefusalKind::Numerics,
                check: "the active-set loop".into(),
                at: "the design grid".into(),
                by: format!("{rounds} rounds, worst violation {worst:e}"),
                remedy: "fewer grid points, or report the design".into(),
            },
            SynthError::Bracket { .. } => Refusal {
                kind: RefusalKind::Defect,
                check: "the consistency of the certificates".into(),
                at: "the design grid".into(),
                by: s.to_string(),
                remedy: "a defect of cluster-lpv: please report the design file".into(),
            },
        }
    }

    /// The refusal for a report whose verification failed (`None`: it passed): the first
    /// failed check of the design grid, the check grid, the compensator, the world frame.
    pub fn from_report(report: &LpvReport, model: &DesignModel, grid: &Grid) -> Option<Refusal> {
        Refusal::on_design_grid(report, model)
            .or_else(|| Refusal::between_points(report, model, grid))
            .or_else(|| Refusal::anti_windup(report))
            .or_else(|| Refusal::world_frame(report))
    }

    /// Eq. (27) failing at a point of the design grid, where the synthesis LMIs hold: a defect.
    fn on_design_grid(report: &LpvReport, model: &DesignModel) -> Option<Refusal> {
        if report.on_grid.passed() {
            return None;
        }
        let w = &report.on_grid.worst_eq27;
        let pts: Vec<String> = report
            .on_grid
            .failures
            .iter()
            .take(5)
            .map(|p| point(model, p))
            .collect();
        Some(Refusal {
            kind: RefusalKind::Defect,
            check: "eq. (27) / frozen loops on the design grid".into(),
            at: pts.join(", "),
            by: format!(
                "worst eq. (27) eigenvalue {:+.2e} where the synthesis LMIs hold (worst {:+.2e})",
                w.eq27_max_eig, report.synth.worst_synthesis_eig
            ),
            remedy: "the theory says it holds there: a defect of cluster-lpv, please report the design file".into(),
        })
    }

    /// Eq. (27) failing between the design grid's points (on the 3x denser check grid): the
    /// grid is too coarse in `d` or in the heading (never in `omega`, whose vertices cover the
    /// interval: a defect there).
    fn between_points(report: &LpvReport, model: &DesignModel, grid: &Grid) -> Option<Refusal> {
        let g = report.off_grid.as_ref().filter(|g| !g.passed())?;
        let fails: Vec<&GridPoint> = g.failures.iter().collect();
        let between_d = fails.iter().any(|p| !near(p.d, &grid.d));
        let between_rho2 = fails.iter().any(|p| !near(p.rho2, &grid.rho2));
        let pts: Vec<String> = fails.iter().take(5).map(|p| point(model, p)).collect();
        let mut what = Vec::new();
        if between_d {
            what.push(format!(
                "more points in d (grid.d_logspace's count: {} now; try {})",
                grid.d.len(),
                2 * grid.d.len() - 1
            ));
        }
        if between_rho2 {
            let step = if grid.rho2.len() > 1 {
                (grid.rho2[1] - grid.rho2[0]).abs()
            } else {
                0.0
            };
            what.push(match model.frame {
                Frame::World => format!(
                    "a smaller heading step (grid.theta_c_deg's step: {:.0} deg now; try {:.0})",
                    step.to_degrees(),
                    (step / 2.0).to_degrees()
                ),
                Frame::Rotating => "nothing in omega: its vertices cover the interval in theory, so a failure between them is a defect of cluster-lpv (please report the design file)".into(),
            });
        }
        // omega enters affinely: its vertices cover the interval, so only d can be coarse
        let coarse = between_d || (between_rho2 && model.frame == Frame::World);
        Some(Refusal {
            kind: if coarse { RefusalKind::GridTooCoarse } else { RefusalKind::Defect },
            check: "eq. (27) / frozen loops between the design grid's points (the 3x denser check grid)".into(),
            at: pts.join(", "),
            by: format!(
                "worst eq. (27) eigenvalue {:+.2e}; it holds at every design-grid point (worst {:+.2e})",
                g.worst_eq27.eq27_max_eig, report.on_grid.worst_eq27.eq27_max_eig
            ),
            remedy: format!("the guarantee is proved at the grid's points only and the plant changes too much between them: {}", what.join(" and ")),
        })
    }

    /// The anti-windup compensator's certificate failing the check without the solver.
    fn anti_windup(report: &LpvReport) -> Option<Refusal> {
        let crate::lpv::artifact::ControllerData::Lpv(l) = &report.artifact.controller else {
            return None;
        };
        let aw = l.anti_windup.as_ref()?;
        let c = aw
            .verification
            .as_ref()
            .filter(|c| !c.passed(aw.decay_rate))?;
        Some(Refusal {
            kind: RefusalKind::Numerics,
            check: "the anti-windup compensator's certificate (checked without the solver)".into(),
            at: format!("{} design and {} check points", c.design_points, c.check_points),
            by: format!(
                "largest eigenvalue {:+.2e} / {:+.2e} (must be < 0), P's smallest {:.2e}, reach {:.4} (<= 1), decay {:+.3} (<= -{})",
                c.design_worst, c.check_worst, c.p_min_eig, c.reach, c.max_spectral_abscissa, aw.decay_rate
            ),
            remedy: "the solver's pair is not a certificate: lower anti_windup.decay_rate".into(),
        })
    }

    /// Eq. (27) failing in the world frame of a rotating design whose rotating-frame checks
    /// passed: a defect of the run-time rotation.
    fn world_frame(report: &LpvReport) -> Option<Refusal> {
        let w = report
            .summary()
            .world_frame
            .as_ref()
            .filter(|w| !w.passed())?;
        Some(Refusal {
            kind: RefusalKind::Defect,
            check: "eq. (27) in the world frame, at every heading".into(),
            at: format!(
                "theta_c = {:.1} deg, d = {:.3} m, omega = {:+.2} rad/s",
                w.worst_at.0.to_degrees(),
                w.worst_at.1,
                w.worst_at.2
            ),
            by: format!(
                "eigenvalue {:+.2e} (relative {:.1e}), Jacobi-scaled {:+.2e}; frozen loops max Re lambda {:+.2e}",
                w.worst_eq27, w.worst_eq27_relative, w.worst_eq27_scaled, w.max_spectral_abscissa
            ),
            remedy: "the rotating-frame checks passed, so the world frame must too: a defect of cluster-lpv (the run-time rotation), please report the design file".into(),
        })
    }
}

/// A grid point in words: `d` and the second scheduling value.
fn point(model: &DesignModel, p: &GridPoint) -> String {
    format!("(d = {:.3} m, {})", p.d, second_value(model, p.rho2))
}
