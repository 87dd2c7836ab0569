//! The committed three-rover artifact (`controllers/three/lpv3-any-heading.controller.json`)
//! is the one its design file made (design hash), its recorded verification passed, and the
//! verification, rerun here without the solver on points of the box that lie OFF the design
//! grid (seeded random shapes, sizes and heading rates) and in the world frame at 12 headings,
//! passes again: eq. (27) with the constant Lyapunov matrix of the whole 36-state loop, frozen
//! loops stable with `||T_zw|| < gamma`. The same check refuses the controller rebuilt at half
//! its level (below the certified lower end: so it can fail).

mod cluster_common;

use cluster_common::Rng;
use cluster_lpv::lpv::artifact3::Artifact3;
use cluster_lpv::lpv::augmented3::Point3;
use cluster_lpv::lpv::controller3::Lpv3Controller;
use cluster_lpv::lpv::synthesis::verify3::{check_points, check_world_frame};
use nalgebra::DMatrix;
use sha2::{Digest, Sha256};

fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn artifact() -> Artifact3 {
    let text =
        std::fs::read_to_string(root().join("controllers/three/lpv3-any-heading.controller.json"))
            .unwrap();
    Artifact3::from_json(&text).unwrap()
}

/// Points of the box between the design grid's values of `kappa` and `beta`, at sizes and
/// heading rates drawn over their whole intervals.
fn off_grid(a: &Artifact3, n: usize, frozen: bool) -> Vec<Point3> {
    let b = &a.scheduling_box;
    let mut rng = Rng::new(326);
    let mut v = Vec::new();
    while v.len() < n {
        let pt = Point3 {
            s: rng.uniform(b.s_min.ln(), b.s_max.ln()).exp(),
            kappa: rng.uniform(-b.kappa_max.ln(), b.kappa_max.ln()).exp(),
            beta: rng.uniform(b.beta_min, b.beta_max),
            omega: if frozen && v.len() % 2 == 0 {
                0.0
            } else {
                rng.uniform(-b.omega_max, b.omega_max)
            },
        };
        let near =
            |x: f64, grid: &[f64]| grid.iter().any(|g| (x - g).abs() < 1e-3 * g.abs().max(1.0));
        if !near(pt.kappa, &a.grid.kappa) && !near(pt.beta, &a.grid.beta) {
            assert!(b.contains(&pt));
            v.push(pt);
        }
    }
    v
}

#[test]
fn the_artifact_is_the_design_files() {
    let a = artifact();
    let design = std::fs::read(root().join("designs/lpv3-any-heading.toml")).unwrap();
    assert_eq!(
        a.design_hash,
        format!("{:x}", Sha256::digest(&design)),
        "controllers/three/lpv3-any-heading.controller.json is stale: re-run synth for designs/lpv3-any-heading.toml"
    );
    assert!(a.verification.passed(), "{:?}", a.verification);
    assert!(a.gamma_opt_lower <= a.gamma_opt && a.gamma > a.gamma_opt);
}

#[test]
fn the_verification_holds_off_the_grid_and_in_the_world_frame() {
    let a = artifact();
    let mut k = a.controller().unwrap();
    let rotating = check_points(&mut k, &off_grid(&a, 40, true), &mut |_, _| {}).unwrap();
    assert!(rotating.passed(), "{rotating:?}");
    let world = check_world_frame(&mut k, 12, &off_grid(&a, 6, true), &mut |_, _| {}).unwrap();
    assert!(world.passed(), "{world:?}");
    // the same check fails for the controller rebuilt at half the level (0.6 gamma_opt, below
    // the certified lower end: no constant pair meets the design grid's LMIs there)
    let pairs: Vec<_> = a
        .pairs
        .iter()
        .map(|p| {
            (
                p.subsystem,
                DMatrix::from_row_slice(p.n, p.n, &p.r),
                DMatrix::from_row_slice(p.n, p.n, &p.s),
            )
        })
        .collect();
    let mut low = Lpv3Controller::new(&a.model, 0.5 * a.gamma, &pairs).unwrap();
    assert!(0.5 * a.gamma < a.gamma_opt_lower);
    let failed = check_points(&mut low, &a.grid.points(), &mut |_, _| {}).unwrap();
    assert!(!failed.passed(), "{failed:?}");
}
