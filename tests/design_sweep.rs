//! Every design a user writes is either synthesised and verified, or refused with a reason that
//! names a property of the problem and what to change; never "the synthesis LMIs hold, eq. (27)
//! fails" (a defect), never a bare solver failure.
//!
//! Designs drawn with a fixed seed over the W1 gain (2-20) and pole (0.003-0.1), the W2 gain
//! (0.1-5) and pole (50-500), the d range and grid size (2-4 points), both frames: the heading
//! window (30-150 deg, 1-3 steps) or the heading-rate bound omega_max (1-12 rad/s). Each runs
//! the whole pipeline as `synth` does (eq. (27) on the design grid and the 3x denser check grid,
//! frozen loops and H-infinity norms, the world frame at 72 headings for the rotating ones).
//! Small grids keep it within the test budget (about 4 s a design, 10 s on a busy machine). The
//! test command runs the first 12 draws (the draw is prefix-stable: the first k of any count are
//! the same designs; 16 took 86 s of the test command);
//! `CLUSTER_LPV_SWEEP_DESIGNS=32 cargo test --release --test design_sweep` runs more (32 was the
//! count measured when the claim was made: 29 verified, 3 refused with their reason). The
//! full-size version is `cargo run --release --example design_sweep` (docs/synthesis.md).

use cluster_lpv::lpv::design;
use cluster_lpv::lpv::pipeline::{self, Outcome};
use cluster_lpv::lpv::refusal::RefusalKind;
use cluster_lpv::lpv::sweep::{draw, SweepSize};

/// How many designs the test runs: 12, or `CLUSTER_LPV_SWEEP_DESIGNS`.
fn count() -> usize {
    match std::env::var("CLUSTER_LPV_SWEEP_DESIGNS") {
        Ok(v) => v
            .parse()
            .unwrap_or_else(|_| panic!("CLUSTER_LPV_SWEEP_DESIGNS = {v:?}: not a count")),
        Err(_) => 12,
    }
}

/// Runs shard `k` of four of the sweep and checks each outcome.
fn shard(k: usize) {
    let n = count();
    let (from, to) = (k * n / 4, (k + 1) * n / 4);
    let designs = draw(n, SweepSize::Small);
    let mut bad = Vec::new();
    for (k, drawn) in designs.iter().enumerate().take(to).skip(from) {
        let desc = &drawn.description;
        let parsed = design::parse(&drawn.text, "sweep").unwrap();
        match pipeline::run(parsed, false, &mut |_| {}) {
            Ok(Outcome::Lpv(r)) => match r.verdict() {
                Ok(()) => println!(
                    "{k:2} {desc}  gamma_opt {:8.4} (certified above {:8.4})  verified",
                    r.synth.gamma_opt, r.synth.gamma_opt_lower
                ),
                Err(e) => {
                    println!(
                        "{k:2} {desc}  gamma_opt {:8.4}  refused ({:?}): {e}",
                        r.synth.gamma_opt, e.kind
                    );
                    if !matches!(e.kind, RefusalKind::GridTooCoarse) || e.remedy.is_empty() {
                        bad.push(format!("{k}: {e}"));
                    }
                }
            },
            Ok(Outcome::Pi(_)) => unreachable!("LPV designs"),
            Err(e) => {
                println!("{k:2} {desc}  refused ({:?}): {e}", e.kind);
                let explained = matches!(
                    e.kind,
                    RefusalKind::Infeasible | RefusalKind::WindowTooWide | RefusalKind::IllPosed
                );
                if !explained || (e.remedy.is_empty() && e.kind != RefusalKind::Infeasible) {
                    bad.push(format!("{k}: {e}"));
                }
            }
        }
    }
    assert!(bad.is_empty(), "unexplained refusals:\n{}", bad.join("\n"));
}

#[test]
fn sweep_designs_first_quarter() {
    shard(0);
}

#[test]
fn sweep_designs_second_quarter() {
    shard(1);
}

#[test]
fn sweep_designs_third_quarter() {
    shard(2);
}

#[test]
fn sweep_designs_fourth_quarter() {
    shard(3);
}

/// The sweep is not all easy: it holds designs of every kind the claim is about (both frames,
/// W2 gains across the range).
#[test]
fn the_sweep_spans_the_ranges() {
    let n = count();
    let designs = draw(n, SweepSize::Small);
    let rot = designs.iter().filter(|d| d.rotating).count();
    assert!(rot * 4 >= n && rot * 4 <= 3 * n, "{rot} rotating designs of {n}");
    let (lo, hi) = designs.iter().fold((f64::MAX, 0.0f64), |(lo, hi), d| {
        (lo.min(d.w2_gain), hi.max(d.w2_gain))
    });
    println!("{rot} rotating of {n}; W2 gains {lo:.3} to {hi:.3}");
    assert!(hi / lo > 10.0, "W2 gains only {lo} to {hi}");
}
