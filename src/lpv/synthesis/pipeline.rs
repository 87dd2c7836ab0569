//! The synthesis pipeline: an LPV design -> a controller artifact with what was proved about
//! it. Regularity of the augmented plant, the synthesis ([`super::synth`]), the artifact, and
//! the independent verification ([`super::verify`]): eq. (27), stability and H-infinity norms on
//! the design grid and on one 3x denser, and for a rotating-frame design the world-frame check
//! at every 5 degrees of heading. Nothing is printed here: `cluster-lpv synth` shows the events
//! and the report. A design that fails any check gives a report whose [`LpvReport::verdict`] is
//! an error, and the binary does not write it.

use super::refusal::Refusal;
use super::synth::{self, Progress, SynthError, SynthOptions, SynthResult};
use super::verify::{self, GridCheck};
use crate::lpv::artifact::{
    self, AntiWindupData, Artifact, ControllerData, LimitsData, LpvData, PairData, PiData,
    SchedulingBox, VerificationSummary, WorldFrameCheck,
};
use crate::lpv::augmented::{DesignModel, Frame, Regularity, STATE_SCALING};
use crate::lpv::controller::LpvController;
use crate::lpv::grid::Grid;
use crate::lpv::synthesis::design::Design;
use std::time::Instant;

/// Headings of the world-frame check of a rotating-frame design (5 degrees apart).
pub const WORLD_HEADINGS: usize = 72;

/// What the pipeline is doing, for progress displays.
pub enum Event<'a> {
    /// The augmented plant's regularity, checked first (at the grid's first point).
    Regularity(&'a Regularity),
    /// A synthesis solve starts or ends.
    Synth(Progress<'a>),
    /// Verification on a grid (`what`): `done` of `total` points.
    Verify {
        what: &'static str,
        done: usize,
        total: usize,
    },
    /// The world-frame check starts (it reports no finer progress).
    WorldFrame {
        headings: usize,
        d_values: usize,
        omega_values: usize,
    },
    /// The anti-windup compensator is designed and checked.
    AntiWindup,
    /// A check or the synthesis ended (a progress display may close).
    PhaseDone,
}

/// Why the pipeline stopped without a report.
#[derive(Debug, Clone, PartialEq)]
pub enum PipelineError {
    /// The augmented plant fails the regularity conditions (the event showed which).
    Regularity,
    /// The plant or the controller cannot be built (a message naming the value).
    Model(String),
    Synth(SynthError),
    /// The anti-windup compensator could not be designed.
    AntiWindup(super::aw_design::AwError),
}

impl std::fmt::Display for PipelineError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PipelineError::Regularity => {
                f.write_str("the augmented plant fails the regularity conditions above")
            }
            PipelineError::Model(m) => f.write_str(m),
            PipelineError::AntiWindup(e) => write!(f, "{e}"),
            PipelineError::Synth(e) => write!(f, "{e}"),
        }
    }
}

/// An LPV design's result: the artifact (with its verification summary) and the details.
pub struct LpvReport {
    pub artifact: Artifact,
    pub synth: SynthResult,
    pub on_grid: GridCheck,
    /// The 3x denser grid (not with `quick`).
    pub off_grid: Option<GridCheck>,
    /// Seconds in the synthesis, and in all.
    pub synth_time: f64,
    pub total_time: f64,
}

impl LpvReport {
    pub fn summary(&self) -> &VerificationSummary {
        match &self.artifact.controller {
            ControllerData::Lpv(l) => l.verification.as_ref().expect("the pipeline verifies"),
            ControllerData::Pi(_) | ControllerData::Pi3(_) => unreachable!("an LPV report"),
        }
    }

    /// `Ok` when every check passed; otherwise the refusal: which check, where, by how much,
    /// and what to change ([`Refusal`]). The artifact must not be written then.
    pub fn verdict(&self) -> Result<(), Refusal> {
        let ControllerData::Lpv(l) = &self.artifact.controller else {
            unreachable!("an LPV report")
        };
        match Refusal::from_report(self, &l.model, &l.grid) {
            None => Ok(()),
            Some(r) => Err(r),
        }
    }
}

/// The grid's second scheduling value in words: the heading (world frame) or the heading rate
/// (rotating frame).
pub fn second_value(model: &DesignModel, x: f64) -> String {
    match model.frame {
        Frame::World => format!("theta_c = {:.1} deg", x.to_degrees()),
        Frame::Rotating => format!("omega = {x:+.3} rad/s"),
    }
}

/// What a design gives (one per run: the variants' sizes do not matter).
#[allow(clippy::large_enum_variant)]
pub enum Outcome {
    /// The PI: its artifact, nothing to solve or verify.
    Pi(Artifact),
    Lpv(LpvReport),
}

/// Runs the pipeline for a parsed design (`quick`: no dense grid, no world-frame check).
pub fn run(design: Design, quick: bool, events: &mut dyn FnMut(Event)) -> Result<Outcome, Refusal> {
    match design {
        Design::Pi {
            name,
            description,
            kp,
            ki,
            tuning,
            hash,
        } => Ok(Outcome::Pi(artifact_of(
            &name,
            &description,
            &hash,
            ControllerData::Pi(PiData { kp, ki, tuning }),
        ))),
        Design::Lpv {
            name,
            description,
            model,
            grid,
            options,
            hash,
        } => {
            let design = LpvDesign {
                name: &name,
                description: &description,
                model: &model,
                grid: &grid,
                options: &options,
                hash: &hash,
            };
            synthesize_lpv(&design, quick, events)
                .map(Outcome::Lpv)
                .map_err(|e| Refusal::from_error(&e, &model, &grid))
        }
    }
}

/// An LPV design as the pipeline reads it (the fields of [`Design::Lpv`], borrowed).
pub struct LpvDesign<'a> {
    pub name: &'a str,
    pub description: &'a str,
    pub model: &'a DesignModel,
    pub grid: &'a Grid,
    pub options: &'a SynthOptions,
    /// The design file's hash, which the artifact records.
    pub hash: &'a str,
}

/// The artifact of a controller made from the design `name` (its file's hash `hash`).
fn artifact_of(name: &str, description: &str, hash: &str, controller: ControllerData) -> Artifact {
    Artifact {
        format: artifact::FORMAT.into(),
        version: artifact::VERSION,
        name: name.to_string(),
        description: description.to_string(),
        design_hash: hash.to_string(),
        controller,
    }
}

/// The LPV pipeline: regularity, synthesis (section II), artifact, verification (eq. (27) on
/// the design grid and on one 3x denser, the world frame of a rotating design), and the
/// anti-windup compensator of a design with limits.
pub fn synthesize_lpv(
    design: &LpvDesign,
    quick: bool,
    events: &mut dyn FnMut(Event),
) -> Result<LpvReport, PipelineError> {
    let &LpvDesign {
        model,
        grid,
        options,
        ..
    } = design;
    super::sdp::single_threaded_blas();
    check_regularity(model, grid, events)?;
    let t0 = Instant::now();
    let res = synth::synthesize(model, grid, options, &mut |p| events(Event::Synth(p)));
    events(Event::PhaseDone);
    let res = res.map_err(PipelineError::Synth)?;
    let synth_time = t0.elapsed().as_secs_f64();
    let lpv = lpv_data(model, grid, options, &res);
    let mut k = lpv.controller().map_err(PipelineError::Model)?;
    // Verification: the design grid and a grid 3x denser in each parameter.
    let on_grid = check_on(&mut k, grid, "design grid", events)?;
    let dense = grid.denser(3);
    let off_grid = if quick {
        None
    } else {
        Some(check_on(&mut k, &dense, "check grid", events)?)
    };
    let mut summary = verification_summary(&on_grid, off_grid.as_ref());
    if model.frame == Frame::Rotating && !quick {
        summary.world_frame = Some(check_world_frame(&mut k, grid, &dense, events)?);
    }
    let anti_windup = match &options.limits {
        None => None,
        Some(limits) => Some(design_anti_windup(
            model,
            grid,
            limits,
            options.aw_decay_rate,
            events,
        )?),
    };
    let controller = ControllerData::Lpv(LpvData {
        verification: Some(summary),
        anti_windup,
        ..lpv
    });
    Ok(LpvReport {
        artifact: artifact_of(design.name, design.description, design.hash, controller),
        synth: res,
        on_grid,
        off_grid,
        synth_time,
        total_time: t0.elapsed().as_secs_f64(),
    })
}

/// The augmented plant's regularity (`D12` full column rank, `D21` full row rank, ...), at
/// the grid's first point, before anything is solved.
fn check_regularity(
    model: &DesignModel,
    grid: &Grid,
    events: &mut dyn FnMut(Event),
) -> Result<(), PipelineError> {
    let reg = model
        .regularity(grid.d[0], grid.rho2[0])
        .map_err(|e| PipelineError::Model(e.to_string()))?;
    events(Event::Regularity(&reg));
    if !reg.ok() {
        return Err(PipelineError::Regularity);
    }
    Ok(())
}

/// The artifact's LPV data from the synthesis: the Lyapunov pairs, gamma and the bracket of
/// `gamma_opt`, the grid and the scheduling box it covers; not yet verified.
fn lpv_data(
    model: &DesignModel,
    grid: &Grid,
    options: &SynthOptions,
    res: &SynthResult,
) -> LpvData {
    let (d0, d1) = grid.d_range();
    let (t0, t1) = grid.rho2_range();
    LpvData {
        model: model.clone(),
        gamma_opt: res.gamma_opt,
        gamma_opt_lower: Some(res.gamma_opt_lower),
        beta: Some(options.beta),
        backoff_beta: Some(res.backoff_beta),
        gamma: res.gamma,
        backoff: options.backoff,
        pairs: res
            .subs
            .iter()
            .map(|s| PairData {
                subsystem: s.subsystem,
                n: s.r.nrows(),
                r: artifact::row_major(&s.r),
                s: artifact::row_major(&s.s),
                gamma_opt: s.gamma_opt,
            })
            .collect(),
        grid: grid.clone(),
        state_scaling: STATE_SCALING,
        scheduling_box: SchedulingBox {
            d_min: d0,
            d_max: d1,
            rho2_min: t0,
            rho2_max: t1,
        },
        verification: None,
        anti_windup: None,
    }
}

/// Eq. (27), stability and the H-infinity norm at every point of `g` ([`verify::check_grid`]),
/// reported as the grid `what`.
fn check_on(
    k: &mut LpvController,
    g: &Grid,
    what: &'static str,
    events: &mut dyn FnMut(Event),
) -> Result<GridCheck, PipelineError> {
    let total = g.len();
    let r = verify::check_grid(k, g, &mut |done, _| {
        events(Event::Verify { what, done, total })
    });
    events(Event::PhaseDone);
    r.map_err(PipelineError::Model)
}

/// The artifact's summary of the grid checks: the worst eq. (27) eigenvalue of the design grid
/// and of the check grid (the design grid's where there is none, `quick`).
fn verification_summary(on_grid: &GridCheck, off_grid: Option<&GridCheck>) -> VerificationSummary {
    let worst = off_grid.unwrap_or(on_grid);
    VerificationSummary {
        design_grid_points: on_grid.points,
        design_worst_eq27: on_grid.worst_eq27.eq27_max_eig,
        check_grid_points: off_grid.map(|g| g.points).unwrap_or(0),
        check_worst_eq27: worst.worst_eq27.eq27_max_eig,
        check_worst_at: (worst.worst_eq27.point.d, worst.worst_eq27.point.rho2),
        all_stable: on_grid.all_stable && off_grid.map_or(true, |g| g.all_stable),
        all_hinf_below_gamma: on_grid.all_hinf_below_gamma
            && off_grid.map_or(true, |g| g.all_hinf_below_gamma),
        hinf_at_worst: worst.hinf_at_worst,
        world_frame: None,
    }
}

/// A rotating-frame design checked in the world frame ([`verify::check_world_frame`]): every
/// [`WORLD_HEADINGS`] heading, the check grid's `d`, five heading rates across the interval.
fn check_world_frame(
    k: &mut LpvController,
    grid: &Grid,
    dense: &Grid,
    events: &mut dyn FnMut(Event),
) -> Result<WorldFrameCheck, PipelineError> {
    let (w0, w1) = grid.rho2_range();
    let omegas: Vec<f64> = (0..5).map(|i| w0 + (w1 - w0) * i as f64 / 4.0).collect();
    events(Event::WorldFrame {
        headings: WORLD_HEADINGS,
        d_values: dense.d.len(),
        omega_values: omegas.len(),
    });
    let w = verify::check_world_frame(k, WORLD_HEADINGS, &dense.d, &omegas)
        .map_err(PipelineError::Model)?;
    events(Event::PhaseDone);
    Ok(w)
}

/// The anti-windup compensator, for a design that states the rovers' limits: designed on the
/// same grid with the same solver ([`super::aw_design::synthesize`]), then checked without it.
fn design_anti_windup(
    model: &DesignModel,
    grid: &Grid,
    limits: &LimitsData,
    decay_rate: f64,
    events: &mut dyn FnMut(Event),
) -> Result<AntiWindupData, PipelineError> {
    events(Event::AntiWindup);
    let mut aw = super::aw_design::synthesize(model, grid, limits, decay_rate)
        .map_err(PipelineError::AntiWindup)?;
    aw.verification =
        Some(super::aw_design::verify(model, grid, &aw).map_err(PipelineError::Model)?);
    events(Event::PhaseDone);
    Ok(aw)
}
