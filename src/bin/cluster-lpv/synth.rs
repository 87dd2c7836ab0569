//! `cluster-lpv synth`: design file -> verified controller artifact, with progress and summary.

use clap::Args;
use cluster_lpv::lpv::artifact::{AntiWindupData, Artifact, ControllerData, LpvData};
use cluster_lpv::lpv::augmented::Frame;
use cluster_lpv::lpv::design::{self, Design};
use cluster_lpv::lpv::pipeline::{self, second_value, Event, LpvReport, Outcome};
use cluster_lpv::lpv::synth::{Progress, SynthResult};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct Synth {
    /// Design file (designs/lpv1.toml, designs/lpv2.toml, designs/pi.toml, ...).
    #[arg(long)]
    design: PathBuf,
    /// Output artifact, e.g. lpv1.controller.json.
    #[arg(long)]
    out: PathBuf,
    /// Reuse `--out` if it exists and was made from the same design file (hash match).
    #[arg(long)]
    reuse: bool,
    /// Skip the verification on the 3x denser check grid (the design grid is always checked).
    #[arg(long)]
    quick: bool,
}

impl Synth {
    pub fn run(self) -> Result<(), String> {
        run(&self.design, &self.out, self.reuse, self.quick)
    }
}

/// The artifact `out` was made from the design file (same hash) and is kept.
pub(crate) fn say_reused(out: &Path, design_path: &Path, hash: &str) {
    println!(
        "{}: up to date with {} (design hash {}), reused",
        out.display(),
        design_path.display(),
        &hash[..12.min(hash.len())]
    );
}

pub(crate) fn peak_rss_mib() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

fn run(design_path: &Path, out: &Path, reuse: bool, quick: bool) -> Result<(), String> {
    let text = std::fs::read_to_string(design_path)
        .map_err(|e| format!("cannot read {}: {e}", design_path.display()))?;
    if cluster_lpv::lpv::synthesis::design3::is_lpv3(&text) {
        let mut display = Display::new();
        return super::synth3::run(&text, design_path, out, reuse, &mut display.events());
    }
    let design = design::parse(&text, &design_path.display().to_string())?;
    if reuse {
        if let Ok(old) = std::fs::read_to_string(out) {
            if let Ok(a) = Artifact::from_json(&old) {
                if a.design_hash == design.hash() {
                    say_reused(out, design_path, &a.design_hash);
                    return Ok(());
                }
            }
        }
    }
    if let Design::Lpv {
        name, description, ..
    } = &design
    {
        println!("== {name}: {description}");
    }
    let artifact = match pipeline::run(design, quick, &mut Display::new().events())
        .map_err(|e| e.to_string())?
    {
        Outcome::Pi(a) => a,
        Outcome::Lpv(report) => {
            print_report(&report);
            report.verdict().map_err(|e| e.to_string())?;
            report.artifact
        }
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

/// The progress display: a spinner with the current solve on a terminal; into a log (where
/// indicatif draws nothing) every solve as a plain line.
struct Display {
    bar: Option<ProgressBar>,
}

impl Display {
    fn new() -> Self {
        Display { bar: None }
    }

    fn events(&mut self) -> impl FnMut(Event) + '_ {
        move |e| self.on(e)
    }

    fn spinner(&mut self) -> &ProgressBar {
        self.bar.get_or_insert_with(|| {
            let bar = ProgressBar::new_spinner();
            bar.set_style(
                ProgressStyle::with_template("   {spinner} [{elapsed_precise}] {msg}").unwrap(),
            );
            bar.enable_steady_tick(std::time::Duration::from_millis(120));
            bar
        })
    }

    fn say(&mut self, line: String) {
        let bar = self.spinner();
        if bar.is_hidden() {
            println!("{line}");
        } else {
            bar.println(line);
        }
    }

    fn on(&mut self, e: Event) {
        match e {
            Event::Regularity(reg) => println!(
                "   regularity: D12 full column rank {}, D21 full row rank {}, D11 = 0 {}, integrators stabilisable {} / detectable {} (PBH at s = 0); rho enters {}",
                reg.d12_full_column_rank, reg.d21_full_row_rank, reg.d11_zero, reg.integrators_stabilizable, reg.integrators_detectable, reg.rho_dependent.join(", ")
            ),
            Event::Synth(Progress::Solving {
                phase,
                round,
                active,
                total,
            }) => {
                let msg = format!("{phase}: round {round}, LMIs of {active} of {total} grid points");
                let bar = self.spinner();
                if bar.is_hidden() {
                    println!("   ... {msg}");
                }
                bar.set_message(msg);
            }
            Event::Synth(Progress::Solved(r)) => self.say(format!(
                "   {:<20} {:>3} points  {:<12} gamma {:>10.6}  value {:>10.6} (dual {:>10.6}; certified: no pair below {:>10.6})  {:>3} it  {:>6.2} s  ({} vars, {} cones, {} rows)  worst point {:+.2e}",
                r.phase, r.active_points, format!("{:?}", r.status), r.gamma, r.value, r.dual_bound, r.certified_below, r.stats.iterations, r.stats.solve_time, r.stats.n_vars, r.stats.n_cones, r.stats.n_rows, r.worst_violation
            )),
            Event::Verify { what, done, total } => {
                let bar = self.bar.get_or_insert_with(|| {
                    let pb = ProgressBar::new(total as u64);
                    pb.set_style(
                        ProgressStyle::with_template(&format!(
                            "   verify {what} {{bar:30}} {{pos}}/{{len}} points"
                        ))
                        .unwrap(),
                    );
                    pb
                });
                bar.set_position(done as u64);
            }
            Event::WorldFrame {
                headings,
                d_values,
                omega_values,
            } => {
                let bar = self.spinner();
                bar.set_message(format!(
                    "verify in the world frame: {headings} headings x {d_values} d x {omega_values} omega"
                ));
            }
            Event::AntiWindup => {
                let bar = self.spinner();
                bar.set_message("anti-windup compensator: LMIs on the grid, then the check");
            }
            Event::PhaseDone => {
                if let Some(bar) = self.bar.take() {
                    bar.finish_and_clear();
                }
            }
        }
    }
}

fn print_report(report: &LpvReport) {
    let res = &report.synth;
    let ControllerData::Lpv(lpv) = &report.artifact.controller else {
        unreachable!("an LPV report")
    };
    let model = &lpv.model;
    if res
        .solves
        .iter()
        .any(|r| r.status == clarabel::solver::SolverStatus::AlmostSolved)
    {
        println!("   note: a solve ended AlmostSolved (reduced accuracy): nothing below rests on the solver's status; the upper end is checked by eigenvalues, the lower end by a recomputed dual certificate");
    }
    println!("   -------------------------------------------------------------------------------");
    let [s1, s2] = lpv.scheduling_variables();
    let covers = match model.frame {
        Frame::World => "the heading window of the grid",
        Frame::Rotating => "every heading; the FMU measures omega from the robot velocities",
    };
    println!("   scheduled on           ({s1}, {s2})   ({covers})");
    print_gammas(res, lpv);
    print_checks(report, lpv);
    if let Some(aw) = &lpv.anti_windup {
        print_anti_windup(aw);
    }
    println!(
        "   time                   synthesis {:.2} s, total {:.2} s, peak memory {:.0} MiB",
        report.synth_time,
        report.total_time,
        peak_rss_mib().unwrap_or(f64::NAN)
    );
    println!("   -------------------------------------------------------------------------------");
}

/// The minimum gamma, its bracket, each subsystem's and the controller's level.
fn print_gammas(res: &SynthResult, lpv: &LpvData) {
    let beta = lpv.beta.unwrap_or(f64::NAN);
    let backoff_beta = lpv.backoff_beta.unwrap_or(f64::NAN);
    println!(
        "   gamma_opt              {:.6}   (minimum over constant Lyapunov pairs with R, S <= {:e} I: a pair holds there on every grid point, checked by eigenvalues)",
        res.gamma_opt, beta
    );
    println!(
        "     bracket              [{:.6}, {:.6}]   (lower end: no pair below it, by a dual certificate recomputed from the solver's dual point; the solver's estimate of the infimum {:.6})",
        res.gamma_opt_lower, res.gamma_opt, res.gamma_opt_estimate
    );
    for s in &res.subs {
        println!(
            "     {:<8} subsystem   {:.6}   (certified above {:.6}; {} grid points with distinct plants, {} posed in the final solve)",
            format!("{:?}", s.subsystem),
            s.gamma_opt,
            s.gamma_lower,
            s.points,
            s.active.len()
        );
    }
    println!(
        "   gamma (controller)     {:.6}   (back-off {} x gamma_opt; pair centred with R, S <= {:e} I)",
        res.gamma, lpv.backoff, backoff_beta
    );
}

/// The independent verification: the synthesis LMIs, eq. (27) on both grids, the frozen loops
/// and the world-frame check.
fn print_checks(report: &LpvReport, lpv: &LpvData) {
    let (res, model) = (&report.synth, &lpv.model);
    let (on_grid, off_grid, summary) = (&report.on_grid, &report.off_grid, report.summary());
    let worst = off_grid.as_ref().unwrap_or(on_grid);
    println!("   synthesis LMIs         worst eigenvalue over all {} grid points {:+.3e}; coupling min eig {:.3e}", lpv.grid.len(), res.worst_synthesis_eig, res.coupling_min_eig);
    println!(
        "   eq. (27), design grid  worst eigenvalue {:+.3e} at d = {:.3} m, {} ({} points)",
        on_grid.worst_eq27.eq27_max_eig,
        on_grid.worst_eq27.point.d,
        second_value(model, on_grid.worst_eq27.point.rho2),
        on_grid.points
    );
    if let Some(g) = &off_grid {
        println!(
            "   eq. (27), check grid   worst eigenvalue {:+.3e} at d = {:.3} m, {} ({} points, 3x denser)",
            g.worst_eq27.eq27_max_eig, g.worst_eq27.point.d, second_value(model, g.worst_eq27.point.rho2), g.points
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
}

/// The designed anti-windup compensator and its check.
fn print_anti_windup(aw: &AntiWindupData) {
    let l = &aw.limits;
    let r = &aw.radii;
    println!(
        "   anti-windup            model recovery for |v| <= {} m/s, |omega| <= {} rad/s per rover: the deviation decays at {} 1/s unsaturated, at {} 1/s saturated on its region z' P z <= 1, which reaches a separation (d) deviation of {:.3} m alone, xc/yc {:.3}/{:.3} m, theta_c {:.3} rad, phi {:.3}/{:.3} rad",
        l.v_max_translation, l.v_max_rotation, aw.decay_rate, aw.saturated_decay_rate, r[3], r[0], r[1], r[2], r[4], r[5]
    );
    if let Some(c) = &aw.verification {
        println!(
            "     checked              unsaturated decay LMI worst eigenvalue {:+.3e}; saturated (sector) LMI {:+.3e} ({} design points), {:+.3e} ({} check points); P min eig {:.3e}; sector reach {:.4} (<= 1); A + B K_aw spectral abscissa {:+.3} (<= -{})",
            c.linear_worst, c.design_worst, c.design_points, c.check_worst, c.check_points, c.p_min_eig, c.reach, c.max_spectral_abscissa, aw.decay_rate
        );
    }
}
