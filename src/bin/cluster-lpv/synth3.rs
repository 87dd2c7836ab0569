//! `cluster-lpv synth` for a three-rover design (`kind = "lpv3"`): parse, synthesise, verify,
//! print the figures, write the artifact (only if every check passed).

use cluster_lpv::lpv::artifact3::{Artifact3, PointsCheck3};
use cluster_lpv::lpv::pipeline::Event;
use cluster_lpv::lpv::synthesis::design3;
use cluster_lpv::lpv::synthesis::pipeline3::{self, Report3};
use std::path::Path;

pub fn run(
    text: &str,
    design_path: &Path,
    out: &Path,
    reuse: bool,
    events: &mut dyn FnMut(Event),
) -> Result<(), String> {
    let design = design3::parse(text, &design_path.display().to_string())?;
    if reuse {
        if let Ok(a) = std::fs::read_to_string(out)
            .map_err(|e| e.to_string())
            .and_then(|t| Artifact3::from_json(&t).map_err(|e| e.to_string()))
        {
            if a.design_hash == design.hash {
                super::synth::say_reused(out, design_path, &a.design_hash);
                return Ok(());
            }
        }
    }
    println!("== {}: {}", design.name, design.description);
    let b = &design.scheduling_box;
    println!(
        "   box: s = sqrt(p q) in [{}, {}] m, q/p in [{:.4}, {}], beta in [{:.1}, {:.1}] deg, |omega| <= {} rad/s; robot 1 at least {:.4} m from the centroid, robots 2, 3 at least {:.4} m from robot 1",
        b.s_min, b.s_max, 1.0 / b.kappa_max, b.kappa_max, b.beta_min.to_degrees(), b.beta_max.to_degrees(), b.omega_max, b.centroid_margin(), b.distance_margin()
    );
    let g = &design.grid;
    println!(
        "   design grid: {} s x {} kappa x {} beta x {} omega = {} points",
        g.s.len(),
        g.kappa.len(),
        g.beta.len(),
        g.omega.len(),
        g.len()
    );
    let report = pipeline3::run(&design, events)?;
    print_report(&report);
    report.verdict()?;
    if let Some(dir) = out.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
    }
    std::fs::write(out, report.artifact.to_json())
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    println!("wrote {}", out.display());
    Ok(())
}

fn print_check(what: &str, c: &PointsCheck3) {
    let p = &c.worst_at;
    println!(
        "   {what:<22} worst eq. (27) eigenvalue {:+.3e} (Jacobi-scaled {:+.3e}) at s = {:.3} m, kappa = {:.3}, beta = {:.1} deg, omega = {:+.2} rad/s{}; {} points; max Re lambda {:+.3e}; every ||T_zw|| < gamma: {}; ||T_zw|| at the worst point {}",
        c.worst_eq27,
        c.worst_eq27_scaled,
        p.s,
        p.kappa,
        p.beta.to_degrees(),
        p.omega,
        if c.worst_heading != 0.0 { format!(", heading {:.1} deg", c.worst_heading.to_degrees()) } else { String::new() },
        c.points,
        c.max_spectral_abscissa,
        c.all_hinf_below_gamma,
        c.hinf_at_worst.map_or("-".into(), |h| format!("{h:.4}"))
    );
}

fn print_report(r: &Report3) {
    let a = &r.artifact;
    println!("   -------------------------------------------------------------------------------");
    println!(
        "   gamma_opt              {:.6}   bracket [{:.6}, {:.6}] (R, S <= {:e} I)",
        a.gamma_opt, a.gamma_opt_lower, a.gamma_opt, a.beta
    );
    for s in &r.subsystems {
        println!(
            "     {:<20} {:.6}   (certified above {:.6}, solver's estimate {:.6}; {} distinct plants, {} posed in the final solve{}{})",
            s.subsystem.name(),
            s.gamma_opt,
            s.gamma_lower,
            s.gamma_estimate,
            s.plants,
            s.active,
            if s.wide { "; centred within the search bound" } else { "" },
            if s.uncentred { "; UNCENTRED (the gamma_opt pair)" } else { "" }
        );
    }
    println!(
        "   gamma (controller)     {:.6}   (back-off {} x gamma_opt, pairs centred with R, S <= {:e} I)",
        a.gamma, a.backoff, a.backoff_beta
    );
    let v = &a.verification;
    print_check("design grid", &v.design_grid);
    print_check("check grid (denser)", &v.check_grid);
    print_check(
        &format!("world frame ({} hd)", v.world_headings),
        &v.world_frame,
    );
    println!(
        "   time                   synthesis {:.2} s ({} solves), total {:.2} s, peak memory {:.0} MiB",
        r.synth_time,
        r.solves.len(),
        r.total_time,
        super::synth::peak_rss_mib().unwrap_or(f64::NAN)
    );
    println!("   -------------------------------------------------------------------------------");
}
