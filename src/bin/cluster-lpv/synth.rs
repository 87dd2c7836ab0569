//! `cluster-lpv synth`: design file -> verified controller artifact, with progress and summary.

use cluster_lpv::lpv::artifact::{
    self, Artifact, ControllerData, LpvData, PairData, PiData, SchedulingBox, VerificationSummary,
};
use cluster_lpv::lpv::design::{self, Design};
use cluster_lpv::lpv::synth::{self, Progress, SynthOptions};
use cluster_lpv::lpv::verify;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::Path;
use std::time::Instant;

fn peak_rss_mib() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

pub fn run(design_path: &Path, out: &Path, reuse: bool, quick: bool) -> Result<(), String> {
    let text = std::fs::read_to_string(design_path)
        .map_err(|e| format!("cannot read {}: {e}", design_path.display()))?;
    let design = design::parse(&text, &design_path.display().to_string())?;
    if reuse {
        if let Ok(old) = std::fs::read_to_string(out) {
            if let Ok(a) = Artifact::from_json(&old) {
                if a.design_hash == design.hash() {
                    println!(
                        "{}: up to date with {} (design hash {}), reused",
                        out.display(),
                        design_path.display(),
                        &a.design_hash[..12]
                    );
                    return Ok(());
                }
            }
        }
    }
    let artifact = match design {
        Design::Pi {
            name,
            description,
            kp,
            ki,
            tuning,
            hash,
        } => Artifact {
            format: artifact::FORMAT.into(),
            version: artifact::VERSION,
            name,
            description,
            design_hash: hash,
            controller: ControllerData::Pi(PiData { kp, ki, tuning }),
        },
        Design::Lpv {
            name,
            description,
            model,
            grid,
            options,
            hash,
        } => synth_lpv(&name, &description, &model, &grid, &options, &hash, quick)?,
    };
    if let Some(dir) = out.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
    }
    std::fs::write(out, artifact.to_json())
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    println!("wrote {}", out.display());
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn synth_lpv(
    name: &str,
    description: &str,
    model: &cluster_lpv::lpv::augmented::DesignModel,
    grid: &cluster_lpv::lpv::grid::Grid,
    options: &SynthOptions,
    hash: &str,
    quick: bool,
) -> Result<Artifact, String> {
    let reg = model
        .regularity(grid.d[0], grid.rho2[0])
        .map_err(|e| e.to_string())?;
    println!("== {name}: {description}");
    println!(
        "   regularity: D12 full column rank {}, D21 full row rank {}, D11 = 0 {}, integrators stabilisable {} / detectable {} (PBH at s = 0); rho enters {}",
        reg.d12_full_column_rank, reg.d21_full_row_rank, reg.d11_zero, reg.integrators_stabilizable, reg.integrators_detectable, reg.rho_dependent.join(", ")
    );
    if !reg.ok() {
        return Err("the augmented plant fails the regularity conditions above".into());
    }
    let t0 = Instant::now();
    let bar = ProgressBar::new_spinner();
    bar.set_style(ProgressStyle::with_template("   {spinner} [{elapsed_precise}] {msg}").unwrap());
    bar.enable_steady_tick(std::time::Duration::from_millis(120));
    // On a terminal the bar shows progress and prints above itself; into a log (not a
    // terminal, where indicatif draws nothing) every line is printed plainly.
    let logged = bar.is_hidden();
    let say = |line: String| {
        if logged {
            println!("{line}");
        } else {
            bar.println(line);
        }
    };
    let res = synth::synthesize(model, grid, options, &mut |p| match p {
        Progress::Solving {
            phase,
            round,
            active,
            total,
        } => {
            let msg = format!("{phase}: round {round}, LMIs of {active} of {total} grid points");
            if logged {
                println!("   ... {msg}");
            }
            bar.set_message(msg);
        }
        Progress::Solved(r) => {
            say(format!(
                "   {:<20} {:>3} points  {:<8} gamma {:>10.6}  value {:>10.6} (dual {:>10.6})  {:>3} it  {:>6.2} s  res {:.1e}/{:.1e}  ({} vars, {} cones, {} rows)  worst off-set point {:+.2e}",
                r.phase, r.active_points, format!("{:?}", r.status), r.gamma, r.value, r.dual_bound, r.stats.iterations, r.stats.solve_time, r.stats.r_prim, r.stats.r_dual, r.stats.n_vars, r.stats.n_cones, r.stats.n_rows, r.worst_violation
            ));
        }
    });
    bar.finish_and_clear();
    let res = res.map_err(|e| e.to_string())?;
    let synth_time = t0.elapsed().as_secs_f64();
    if res
        .solves
        .iter()
        .any(|r| r.status == clarabel::solver::SolverStatus::AlmostSolved)
    {
        println!("   note: a solve ended AlmostSolved (reduced accuracy); the result below rests on the independent checks, not on the solver");
    }
    let lpv = LpvData {
        model: model.clone(),
        gamma_opt: res.gamma_opt,
        gamma_opt_lower: Some(res.gamma_opt_lower),
        beta: Some(options.beta),
        backoff_beta: Some(options.backoff_beta),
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
        state_scaling: cluster_lpv::lpv::augmented::STATE_SCALING,
        scheduling_box: {
            let (d0, d1) = grid.d_range();
            let (t0, t1) = grid.rho2_range();
            SchedulingBox {
                d_min: d0,
                d_max: d1,
                rho2_min: t0,
                rho2_max: t1,
            }
        },
        verification: None,
    };
    let mut k = lpv.controller()?;
    // Verification: the design grid and a grid 3x denser in each parameter.
    let check = |k: &mut cluster_lpv::lpv::controller::LpvController,
                 g: &cluster_lpv::lpv::grid::Grid,
                 what: &str| {
        let pb = ProgressBar::new(g.len() as u64);
        pb.set_style(
            ProgressStyle::with_template(&format!(
                "   verify {what} {{bar:30}} {{pos}}/{{len}} points"
            ))
            .unwrap(),
        );
        let r = verify::check_grid(k, g, &mut |i, _| pb.set_position(i as u64));
        pb.finish_and_clear();
        r
    };
    let on_grid = check(&mut k, grid, "design grid")?;
    let dense = grid.denser(3);
    let off_grid = if quick {
        None
    } else {
        Some(check(&mut k, &dense, "check grid")?)
    };
    let worst = off_grid.as_ref().unwrap_or(&on_grid);
    let summary = VerificationSummary {
        design_grid_points: on_grid.points,
        design_worst_eq27: on_grid.worst_eq27.eq27_max_eig,
        check_grid_points: off_grid.as_ref().map(|g| g.points).unwrap_or(0),
        check_worst_eq27: worst.worst_eq27.eq27_max_eig,
        check_worst_at: (worst.worst_eq27.point.d, worst.worst_eq27.point.rho2),
        all_stable: on_grid.all_stable && off_grid.as_ref().map(|g| g.all_stable).unwrap_or(true),
        all_hinf_below_gamma: on_grid.all_hinf_below_gamma
            && off_grid
                .as_ref()
                .map(|g| g.all_hinf_below_gamma)
                .unwrap_or(true),
        hinf_at_worst: worst.hinf_at_worst,
        world_frame: None,
    };
    let mut summary = summary;
    if model.frame == cluster_lpv::lpv::augmented::Frame::Rotating && !quick {
        let (w0, w1) = grid.rho2_range();
        let omegas: Vec<f64> = (0..5).map(|i| w0 + (w1 - w0) * i as f64 / 4.0).collect();
        let bar = ProgressBar::new_spinner();
        bar.set_message(format!(
            "verify in the world frame: {WORLD_HEADINGS} headings x {} d x {} omega",
            dense.d.len(),
            omegas.len()
        ));
        bar.enable_steady_tick(std::time::Duration::from_millis(120));
        let w = verify::check_world_frame(&mut k, WORLD_HEADINGS, &dense.d, &omegas)?;
        bar.finish_and_clear();
        summary.world_frame = Some(w);
    }
    let total = t0.elapsed().as_secs_f64();
    println!("   -------------------------------------------------------------------------------");
    let [s1, s2] = lpv.scheduling_variables();
    let covers = match model.frame {
        cluster_lpv::lpv::augmented::Frame::World => "the heading window of the grid",
        cluster_lpv::lpv::augmented::Frame::Rotating => {
            "every heading; the FMU measures omega from the robot velocities"
        }
    };
    println!("   scheduled on           ({s1}, {s2})   ({covers})");
    println!(
        "   gamma_opt              {:.6}   (minimum over constant Lyapunov pairs with R, S <= {:e} I; bisection bracket [{:.6}, {:.6}])",
        res.gamma_opt, options.beta, res.gamma_opt_lower, res.gamma_opt
    );
    for s in &res.subs {
        println!(
            "     {:<8} subsystem   {:.6}   ({} grid points, {} posed in the final solve)",
            format!("{:?}", s.subsystem),
            s.gamma_opt,
            s.points,
            s.active.len()
        );
    }
    println!(
        "   gamma (controller)     {:.6}   (back-off {} x gamma_opt; pair centred with R, S <= {:e} I)",
        res.gamma, options.backoff, options.backoff_beta
    );
    println!("   synthesis LMIs         worst eigenvalue over all {} grid points {:+.3e}; coupling min eig {:.3e}", grid.len(), res.worst_synthesis_eig, res.coupling_min_eig);
    println!(
        "   eq. (27), design grid  worst eigenvalue {:+.3e} at d = {:.3} m, {} ({} points)",
        on_grid.worst_eq27.eq27_max_eig,
        on_grid.worst_eq27.point.d,
        second(model, on_grid.worst_eq27.point.rho2),
        on_grid.points
    );
    if let Some(g) = &off_grid {
        println!(
            "   eq. (27), check grid   worst eigenvalue {:+.3e} at d = {:.3} m, {} ({} points, 3x denser)",
            g.worst_eq27.eq27_max_eig, g.worst_eq27.point.d, second(model, g.worst_eq27.point.rho2), g.points
        );
    }
    println!(
        "   frozen loops           all stable: {} (max Re lambda {:+.3e}); ||T_zw|| < gamma everywhere (Hamiltonian): {}; ||T_zw|| at worst point {}",
        summary.all_stable,
        worst.max_spectral_abscissa,
        summary.all_hinf_below_gamma,
        summary.hinf_at_worst.map(|h| format!("{h:.6}")).unwrap_or("n/a".into())
    );
    if let Some(w) = &summary.world_frame {
        println!(
            "   world frame            {} headings x {} d x {} omega: eq. (27) with P(theta_c) worst {:+.3e} at theta_c = {:.1} deg, d = {:.3} m, omega = {:+.2} rad/s (Jacobi-scaled {:+.3e}); frozen loops (omega = 0) max Re lambda {:+.3e}, ||T_zw|| < gamma: {}",
            w.headings, w.d_values, w.omega_values, w.worst_eq27, w.worst_at.0.to_degrees(), w.worst_at.1, w.worst_at.2, w.worst_eq27_scaled, w.max_spectral_abscissa, w.all_hinf_below_gamma
        );
    }
    println!("   time                   synthesis {synth_time:.2} s, total {total:.2} s, peak memory {:.0} MiB", peak_rss_mib().unwrap_or(f64::NAN));
    println!("   -------------------------------------------------------------------------------");
    if !(on_grid.passed()
        && off_grid.as_ref().map(|g| g.passed()).unwrap_or(true)
        && summary
            .world_frame
            .as_ref()
            .map(|w| w.passed())
            .unwrap_or(true))
    {
        if on_grid.passed() && off_grid.as_ref().map(|g| g.passed()).unwrap_or(true) {
            return Err("verification FAILED in the world frame (see the line above): the controller is not written".into());
        }
        let fails: Vec<String> = on_grid
            .failures
            .iter()
            .chain(off_grid.iter().flat_map(|g| g.failures.iter()))
            .take(5)
            .map(|p| format!("(d = {:.3}, {})", p.d, second(model, p.rho2)))
            .collect();
        return Err(format!(
            "verification FAILED at {}: the controller is not written",
            fails.join(", ")
        ));
    }
    Ok(Artifact {
        format: artifact::FORMAT.into(),
        version: artifact::VERSION,
        name: name.to_string(),
        description: description.to_string(),
        design_hash: hash.to_string(),
        controller: ControllerData::Lpv(LpvData {
            verification: Some(summary),
            ..lpv
        }),
    })
}

/// Headings of the world-frame check of a rotating-frame design (5 degrees apart).
const WORLD_HEADINGS: usize = 72;

/// The grid's second scheduling coordinate, in words: the heading (world frame) or the heading
/// rate (rotating frame).
fn second(model: &cluster_lpv::lpv::augmented::DesignModel, x: f64) -> String {
    match model.frame {
        cluster_lpv::lpv::augmented::Frame::World => format!("theta_c = {:.1} deg", x.to_degrees()),
        cluster_lpv::lpv::augmented::Frame::Rotating => format!("omega = {x:+.3} rad/s"),
    }
}
