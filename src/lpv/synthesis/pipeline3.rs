//! The three-rover pipeline: a `kind = "lpv3"` design ([`super::design3`]) -> a verified
//! artifact ([`crate::lpv::artifact3`]). Regularity of the 36-state plant, the synthesis of the
//! three decoupled subsystems ([`crate::lpv::augmented3::Subsystem3`]) with the two-rover
//! machinery ([`super::synth::plants`]: minimum gamma between two certificates, the shipped
//! pair centred at `backoff * gamma_opt`), then the verification independent of the solver
//! ([`super::verify3`]) on the design grid, on a denser grid and in the world frame. Nothing
//! is printed here (`cluster-lpv synth` shows the events).

use super::design3::Design3;
use super::pipeline::Event;
use super::synth::plants::{Phases, PlantSet};
use super::synth::{SolveRecord, SynthError};
use super::verify3;
use crate::lpv::artifact::row_major;
use crate::lpv::artifact3::{Artifact3, Pair3, PointsCheck3, Verification3, FORMAT3, VERSION3};
use crate::lpv::augmented::{GenPlant, STATE_SCALING};
use crate::lpv::augmented3::{Grid3, Point3, Subsystem3};
use crate::lpv::controller3::Lpv3Controller;
use std::time::Instant;

/// Headings of the world-frame check (15 degrees apart).
pub const WORLD_HEADINGS3: usize = 24;

/// The result: the artifact and what it took.
pub struct Report3 {
    pub artifact: Artifact3,
    pub solves: Vec<SolveRecord>,
    /// Per subsystem: plants posed (distinct), active at the end, its own gamma_opt and
    /// certified lower end, and whether its pair needed the wide bound or stayed uncentred.
    pub subsystems: Vec<SubsystemReport>,
    pub synth_time: f64,
    pub total_time: f64,
}

pub struct SubsystemReport {
    pub subsystem: Subsystem3,
    pub plants: usize,
    pub active: usize,
    pub gamma_opt: f64,
    pub gamma_lower: f64,
    pub gamma_estimate: f64,
    pub wide: bool,
    pub uncentred: bool,
}

impl Report3 {
    /// `Ok` when every check passed; else which check failed and by how much.
    pub fn verdict(&self) -> Result<(), String> {
        let v = &self.artifact.verification;
        for (what, c) in [
            ("the design grid", &v.design_grid),
            ("the check grid", &v.check_grid),
            ("the world frame", &v.world_frame),
        ] {
            if !c.passed() {
                return Err(format!(
                    "verification FAILED on {what}: worst eq. (27) eigenvalue {:+.3e} (Jacobi-scaled {:+.3e}) at s = {:.3} m, kappa = {:.3}, beta = {:.1} deg, omega = {:+.2} rad/s, heading {:.1} deg; max Re lambda {:+.3e}; every ||T_zw|| < gamma: {}. The controller is not written",
                    c.worst_eq27, c.worst_eq27_scaled, c.worst_at.s, c.worst_at.kappa, c.worst_at.beta.to_degrees(), c.worst_at.omega, c.worst_heading.to_degrees(), c.max_spectral_abscissa, c.all_hinf_below_gamma
                ));
            }
        }
        Ok(())
    }
}

fn phases(sub: Subsystem3) -> Phases {
    match sub {
        Subsystem3::Centre => Phases {
            min: "min-gamma (centre)",
            anchor: "anchor (centre)",
            backoff: "back-off (centre)",
        },
        Subsystem3::Shape => Phases {
            min: "min-gamma (shape)",
            anchor: "anchor (shape)",
            backoff: "back-off (shape)",
        },
        Subsystem3::Headings => Phases {
            min: "min-gamma (headings)",
            anchor: "anchor (headings)",
            backoff: "back-off (headings)",
        },
    }
}

/// The subsystem's plants at the grid's points, one per distinct plant (the centre depends on
/// `omega` only, the heading differences on nothing), and the indices posed first: the
/// corners of the `(kappa, beta)` grid at the smallest size with the negative heading rate and
/// at the largest size with the positive one.
fn distinct_plants(
    d: &Design3,
    sub: Subsystem3,
) -> Result<(Vec<GenPlant>, Vec<usize>), SynthError> {
    let mut plants: Vec<GenPlant> = Vec::new();
    let mut initial = Vec::new();
    let g = &d.grid;
    let corner = |p: &Point3| {
        let ends = |v: &[f64], x: f64| x == v[0] || x == v[v.len() - 1];
        ends(&g.kappa, p.kappa)
            && ends(&g.beta, p.beta)
            && ((p.s == g.s[0] && p.omega == g.omega[0])
                || (p.s == g.s[g.s.len() - 1] && p.omega == g.omega[g.omega.len() - 1]))
    };
    for pt in g.points() {
        let plant = d.model.subsystem_plant(sub, &pt).map_err(|e| {
            SynthError::Design(format!(
                "grid point s = {} m, kappa = {}, beta = {} rad: {e}",
                pt.s, pt.kappa, pt.beta
            ))
        })?;
        if plants.contains(&plant) {
            continue;
        }
        if corner(&pt) {
            initial.push(plants.len());
        }
        plants.push(plant);
    }
    Ok((plants, initial))
}

/// Runs the synthesis and the verification of a three-rover design.
pub fn run(d: &Design3, events: &mut dyn FnMut(Event)) -> Result<Report3, String> {
    super::sdp::single_threaded_blas();
    let t0 = Instant::now();
    check_regularity(d, events)?;
    let opts = &d.options;
    let mut solves = Vec::new();
    let mut sets = Vec::new();
    let mut brackets = Vec::new();
    for sub in Subsystem3::ALL {
        let (plants, initial) = distinct_plants(d, sub).map_err(|e| e.to_string())?;
        let mut set = PlantSet::new(&plants, &initial, phases(sub)).map_err(|e| e.to_string())?;
        let b = set
            .minimum(opts, &mut solves, &mut |p| events(Event::Synth(p)))
            .map_err(|e| format!("{} subsystem: {e}", sub.name()))?;
        events(Event::PhaseDone);
        brackets.push(b);
        sets.push((sub, set));
    }
    let gamma_opt = brackets.iter().map(|b| b.upper).fold(0.0, f64::max);
    let gamma_opt_lower = brackets.iter().map(|b| b.lower).fold(0.0, f64::max);
    let gamma = opts.backoff * gamma_opt;
    let mut pairs = Vec::new();
    let mut subsystems = Vec::new();
    let mut backoff_beta = opts.backoff_beta;
    for ((sub, set), b) in sets.iter_mut().zip(&brackets) {
        let shipped = set
            .shipped(b, gamma, opts, &mut solves, &mut |p| {
                events(Event::Synth(p))
            })
            .map_err(|e| format!("{} subsystem: {e}", sub.name()))?;
        events(Event::PhaseDone);
        if shipped.wide {
            backoff_beta = backoff_beta.max(opts.beta);
        }
        subsystems.push(SubsystemReport {
            subsystem: *sub,
            plants: set.len(),
            active: set.active().len(),
            gamma_opt: b.upper,
            gamma_lower: b.lower,
            gamma_estimate: b.estimate,
            wide: shipped.wide,
            uncentred: shipped.uncentred,
        });
        pairs.push(Pair3 {
            subsystem: *sub,
            n: shipped.r.nrows(),
            gamma_opt: b.upper,
            gamma_lower: b.lower,
            plants: set.len(),
            active: set.active().len(),
            r: row_major(&shipped.r),
            s: row_major(&shipped.s),
        });
    }
    let synth_time = t0.elapsed().as_secs_f64();
    let mut artifact = unverified(d, [gamma_opt, gamma_opt_lower, gamma], backoff_beta, pairs);
    artifact.verification = verify(&artifact, events)?;
    Ok(Report3 {
        artifact,
        solves,
        subsystems,
        synth_time,
        total_time: t0.elapsed().as_secs_f64(),
    })
}

/// The regularity conditions of the 36-state plant at the grid's first point (reported).
fn check_regularity(d: &Design3, events: &mut dyn FnMut(Event)) -> Result<(), String> {
    let first = d.grid.points()[0];
    let reg = d.model.regularity(&first).map_err(|e| e.to_string())?;
    events(Event::Regularity(&reg));
    if !reg.ok() {
        return Err("the augmented plant fails the regularity conditions above".into());
    }
    Ok(())
}

/// The artifact of `d` with its pairs and `[gamma_opt, gamma_opt_lower, gamma]`, before its
/// verification (a placeholder until [`verify`] fills it).
fn unverified(d: &Design3, gammas: [f64; 3], backoff_beta: f64, pairs: Vec<Pair3>) -> Artifact3 {
    let [gamma_opt, gamma_opt_lower, gamma] = gammas;
    Artifact3 {
        format: FORMAT3.into(),
        version: VERSION3,
        name: d.name.clone(),
        description: d.description.clone(),
        design_hash: d.hash.clone(),
        model: d.model.clone(),
        scheduling_box: d.scheduling_box,
        grid: d.grid.clone(),
        gamma_opt,
        gamma_opt_lower,
        gamma,
        backoff: d.options.backoff,
        beta: d.options.beta,
        backoff_beta,
        state_scaling: STATE_SCALING,
        pairs,
        verification: placeholder(),
    }
}

/// The points of the world-frame check: three ratios, five angles (between the design grid's
/// points where it has more than one), both sizes, `omega` at its ends and 0.
pub fn world_points(a: &Artifact3) -> Vec<Point3> {
    let b = &a.scheduling_box;
    let grid = Grid3 {
        s: vec![b.s_min, b.s_max],
        kappa: crate::lpv::augmented3::spaced(1.0 / b.kappa_max, b.kappa_max, 3, true),
        beta: crate::lpv::augmented3::spaced(b.beta_min, b.beta_max, 5, false),
        omega: vec![-b.omega_max, 0.0, b.omega_max],
    };
    grid.points()
}

/// The verification of an artifact's controller, without the solver: the design grid, the
/// grid 3x denser in `kappa` and `beta` (with interior sizes and `omega = 0`), and the world
/// frame at [`WORLD_HEADINGS3`] headings.
pub fn verify(a: &Artifact3, events: &mut dyn FnMut(Event)) -> Result<Verification3, String> {
    let mut k = a.controller()?;
    let mut run = |what: &'static str, pts: &[Point3], k: &mut Lpv3Controller| {
        let total = pts.len();
        let r = verify3::check_points(k, pts, &mut |done, _| {
            events(Event::Verify { what, done, total })
        });
        events(Event::PhaseDone);
        r
    };
    let design_grid = run("design grid", &a.grid.points(), &mut k)?;
    let dense = a.grid.denser(&a.scheduling_box, 3);
    let check_grid = run("check grid", &dense.points(), &mut k)?;
    let pts = world_points(a);
    events(Event::WorldFrame {
        headings: WORLD_HEADINGS3,
        d_values: pts.len(),
        omega_values: 3,
    });
    let world_frame = verify3::check_world_frame(&mut k, WORLD_HEADINGS3, &pts, &mut |_, _| {})?;
    events(Event::PhaseDone);
    Ok(Verification3 {
        design_grid,
        check_grid,
        world_frame,
        world_headings: WORLD_HEADINGS3,
    })
}

fn placeholder() -> Verification3 {
    let none = PointsCheck3 {
        points: 0,
        worst_eq27: f64::NAN,
        worst_eq27_scaled: f64::NAN,
        worst_at: Point3 {
            s: f64::NAN,
            kappa: f64::NAN,
            beta: f64::NAN,
            omega: f64::NAN,
        },
        worst_heading: f64::NAN,
        max_spectral_abscissa: f64::NAN,
        all_hinf_below_gamma: false,
        hinf_at_worst: None,
    };
    Verification3 {
        design_grid: none.clone(),
        check_grid: none.clone(),
        world_frame: none,
        world_headings: 0,
    }
}
