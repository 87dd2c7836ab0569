//! gamma_opt is found by bisection on feasibility problems (src/lpv/synthesis/synth.rs), so it cannot rise
//! when the feasible set grows: a larger bound `R, S <= beta I` never gives a larger gamma_opt
//! beyond the stated accuracy (`gamma_tol`, the bracket's relative width). The minimum-gamma
//! objective alone did not have this property: on this 2-point grid it gave 2.0765, 2.0686 and
//! 2.0708 for beta = 1e3, 3e3, 1e4 (docs/synthesis.md, 'The bound').

use cluster_lpv::lpv::design::{self, Design};
use cluster_lpv::lpv::synth::{self, SynthOptions};

const DESIGN: &str = r#"
name = "LPV1_small"
description = "LPV1 on d = 1 m, theta_c in {0, 90} deg"
kind = "lpv"
[plant]
K = 20.0
[weights.W1]
n0 = { c0 = 10.0 }
p = { c0 = 0.01 }
[weights.W2]
n1 = { c0 = 0.5 }
p = { c0 = 200.0 }
[grid]
d_logspace = [0.0, 0.0, 1]
theta_c_deg = [0.0, 90.0, 90.0]
"#;

#[test]
fn a_larger_bound_never_gives_a_larger_gamma_opt() {
    let Design::Lpv {
        model,
        grid,
        options,
        ..
    } = design::parse(DESIGN, "small.toml").unwrap()
    else {
        panic!()
    };
    let mut previous: Option<(f64, f64)> = None;
    for beta in [1e2, 1e3, 3e3, 1e4] {
        let opts = SynthOptions { beta, ..options };
        let r = synth::synthesize(&model, &grid, &opts, &mut |_| {}).unwrap();
        println!(
            "beta {beta:e}: gamma_opt {:.6}, bracket [{:.6}, {:.6}]",
            r.gamma_opt, r.gamma_opt_lower, r.gamma_opt
        );
        assert!(r.gamma_opt_lower < r.gamma_opt);
        assert!(r.gamma_opt - r.gamma_opt_lower <= opts.gamma_tol * r.gamma_opt * (1.0 + 1e-9));
        if let Some((b, g)) = previous {
            assert!(
                r.gamma_opt <= g * (1.0 + opts.gamma_tol),
                "beta {beta:e} gives {} above beta {b:e}'s {g}",
                r.gamma_opt
            );
        }
        previous = Some((beta, r.gamma_opt));
    }
}

/// The bracket is honest at both ends: the level just below the lower end has no pair even
/// with the margin the bisection uses (it re-solves as infeasible), and the answer is not above
/// what the minimum-gamma objective reported.
#[test]
fn the_bracket_ends_are_feasible_above_and_infeasible_below() {
    let Design::Lpv {
        model,
        grid,
        options,
        ..
    } = design::parse(DESIGN, "small.toml").unwrap()
    else {
        panic!()
    };
    let r = synth::synthesize(&model, &grid, &options, &mut |_| {}).unwrap();
    let min_gamma = r
        .solves
        .iter()
        .filter(|s| s.phase == "min-gamma (shape)")
        .map(|s| s.value)
        .next_back()
        .unwrap();
    assert!(r.gamma_opt <= min_gamma * (1.0 + 1e-12));
    let below: Vec<_> = r
        .solves
        .iter()
        .filter(|s| s.phase == "bisection (shape)" && s.gamma == r.gamma_opt_lower)
        .collect();
    assert!(!below.is_empty() && below.iter().all(|s| s.value < 0.0 && s.dual_bound < 0.0));
}
