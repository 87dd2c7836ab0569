//! The rotation symmetry of the design model (NOTES; issue 7): `G(thc, d) = T(thc) G(0, d)
//! T(thc)^-1` with `T` rotating every planar pair, the rotating-frame plant
//! `A(0, d) - omega S` with `S = T^-1 dT/dthc`, and its exact decoupling into the centre and
//! shape subsystems, as for the world-frame plant.

mod common;

use cluster_lpv::lpv::augmented::{
    robot_transform, rotation_pairs, scaling_inverse, state_transform, DesignModel, Frame,
    Subsystem,
};
use cluster_lpv::lpv::design::{parse, Design};
use nalgebra::DMatrix;

fn model(frame: Frame) -> DesignModel {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/designs/lpv2.toml")).unwrap();
    let Design::Lpv { mut model, .. } = parse(&text, "lpv2.toml").unwrap() else {
        panic!()
    };
    model.frame = frame;
    model
}

/// Rotation by `th` on each listed pair of an `n`-vector, identity elsewhere (`T(theta_c)`).
use cluster_lpv::lpv::rotating::rotation as rot;

const W_PAIRS: &[(usize, usize)] = &[(0, 1)]; // reference (xc, yc)
const U_PAIRS: &[(usize, usize)] = &[(0, 1), (3, 4)]; // each rover's planar command
const Z_PAIRS: &[(usize, usize)] = &[(0, 1), (6, 7), (9, 10)]; // W1 e (xc, yc), W2 u pairs
const Y_PAIRS: &[(usize, usize)] = &[(0, 1)];

#[test]
fn world_plant_is_a_rotation_of_the_plant_at_heading_zero() {
    let m = model(Frame::World);
    let mut checked = 0;
    for k in 0..72 {
        let th = -std::f64::consts::PI + (k as f64 + 0.5) * std::f64::consts::TAU / 72.0;
        for &d in &[1.0, 2.3, 7.9] {
            let g = m.plant(d, th).unwrap();
            let g0 = m.plant(d, 0.0).unwrap();
            let t = rot(24, rotation_pairs(None), th);
            let ti = t.transpose();
            let (tw, tu, tz, ty) = (
                rot(6, W_PAIRS, th),
                rot(6, U_PAIRS, th),
                rot(12, Z_PAIRS, th),
                rot(6, Y_PAIRS, th),
            );
            let close = |a: &DMatrix<f64>, b: &DMatrix<f64>, what: &str| {
                let e = (a - b).abs().max();
                assert!(e < 1e-12, "{what} at thc = {th}, d = {d}: {e:e}");
            };
            close(&g.a, &(&t * &g0.a * &ti), "A");
            close(&g.b1, &(&t * &g0.b1 * tw.transpose()), "B1");
            close(&g.b2, &(&t * &g0.b2 * tu.transpose()), "B2");
            close(&g.c1, &(&tz * &g0.c1 * &ti), "C1");
            close(&g.c2, &(&ty * &g0.c2 * &ti), "C2");
            close(&g.d11, &(&tz * &g0.d11 * tw.transpose()), "D11");
            close(&g.d12, &(&tz * &g0.d12 * tu.transpose()), "D12");
            close(&g.d21, &(&ty * &g0.d21 * tw.transpose()), "D21");
            checked += 1;
        }
    }
    assert_eq!(checked, 216);
}

#[test]
fn rotating_plant_is_a_zero_heading_minus_omega_s() {
    let world = model(Frame::World);
    let rotating = model(Frame::Rotating);
    // S = T^-1 dT/dthc, by central differences at a few headings
    for &th in &[0.0, 0.7, -2.2] {
        let h = 1e-6;
        let dt = (rot(24, rotation_pairs(None), th + h) - rot(24, rotation_pairs(None), th - h))
            / (2.0 * h);
        let s_num = rot(24, rotation_pairs(None), th).transpose() * dt;
        let omega = 1.7;
        let g0 = world.plant(3.0, 0.0).unwrap();
        let gr = rotating.plant(3.0, omega).unwrap();
        assert!(
            (&gr.a - (&g0.a - &s_num * omega)).abs().max() < 1e-8,
            "A_rot = A(0) - omega S"
        );
        assert!(
            (&gr.b1 - &g0.b1).abs().max() == 0.0
                && (&gr.b2 - &g0.b2).abs().max() == 0.0
                && (&gr.c1 - &g0.c1).abs().max() == 0.0
        );
    }
}

#[test]
fn rotating_plant_decouples_exactly_into_the_subsystems() {
    let m = model(Frame::Rotating);
    let q = state_transform();
    let ti = scaling_inverse();
    let tm = ti.clone().try_inverse().unwrap();
    let t = DMatrix::from_iterator(6, 6, robot_transform().iter().cloned());
    for &(d, w) in &[(1.0, 0.0), (3.7, 1.1), (9.0, -2.5)] {
        let g = m.plant(d, w).unwrap();
        let c = m.subsystem_plant(Subsystem::Centre, d, w).unwrap();
        let s = m.subsystem_plant(Subsystem::Shape, d, w).unwrap();
        let mut a = DMatrix::zeros(24, 24);
        a.view_mut((0, 0), (8, 8)).copy_from(&c.a);
        a.view_mut((8, 8), (16, 16)).copy_from(&s.a);
        assert!(
            (&ti * &q * &g.a * q.transpose() * &tm - a).abs().max() < 1e-12,
            "A at d = {d}, omega = {w}"
        );
        let b2 = &ti * &q * &g.b2 * t.transpose();
        assert!((b2.view((0, 0), (8, 2)) - &c.b2).abs().max() < 1e-12);
        assert!((b2.view((8, 2), (16, 4)) - &s.b2).abs().max() < 1e-12);
    }
}

#[test]
fn rotating_design_files_parse_and_old_artifacts_stay_world_frame() {
    let text = "name = \"x\"\nkind = \"lpv\"\n[plant]\nK = 20.0\n[weights.W1]\nn0 = { c0 = 10.0 }\np = { c0 = 0.01 }\n[weights.W2]\nn1 = { c0 = 0.5 }\np = { c0 = 200.0 }\n[grid]\nd_logspace = [0.0, 1.0, 4]\nomega_max = 3.0\n";
    let Design::Lpv { model, grid, .. } = parse(text, "x").unwrap() else {
        panic!()
    };
    assert_eq!(model.frame, Frame::Rotating);
    assert_eq!(grid.rho2, vec![-3.0, 3.0]);
    let both = text.replace(
        "omega_max = 3.0\n",
        "omega_max = 3.0\ntheta_c_deg = [0.0, 15.0, 90.0]\n",
    );
    let e = parse(&both, "x").unwrap_err();
    assert!(
        matches!(&e, cluster_lpv::lpv::synthesis::design::DesignError::Invalid { field, .. } if field == "grid"),
        "{e:?}"
    );
    assert!(e.to_string().contains("exactly one of"), "{e}");
    // the committed world-frame artifacts have no frame field and read as World
    let a = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/controllers/lpv1.controller.json"
    ))
    .unwrap();
    assert!(!a.contains("\"frame\""));
    let art = cluster_lpv::lpv::artifact::Artifact::from_json(&a).unwrap();
    let cluster_lpv::lpv::artifact::ControllerData::Lpv(l) = art.controller else {
        panic!()
    };
    assert_eq!(l.model.frame, Frame::World);
}

/// The paper-window design (heading grid 0..90 deg) has no guarantee elsewhere: at headings
/// outside its window, with the controller scheduled as the FMU does (the heading clamped to
/// the nearer end of the window), the frozen closed loop is unstable or misses gamma.
#[test]
fn paper_window_design_fails_outside_its_window() {
    use cluster_lpv::lpv::analysis::{closed_loop, hinf_below, spectral_abscissa};
    use cluster_lpv::lpv::artifact::{Artifact, ControllerData};
    use cluster_lpv::lpv::controller::ControllerMatrices;
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/controllers/lpv1.controller.json"
    ))
    .unwrap();
    let ControllerData::Lpv(l) = Artifact::from_json(&text).unwrap().controller else {
        panic!()
    };
    let mut k = l.controller().unwrap();
    let mut km = ControllerMatrices::zeros();
    let mut report = Vec::new();
    for deg in [-135.0f64, -90.0, 180.0, 45.0] {
        let th = deg.to_radians();
        let clamped =
            cluster_lpv::models::controller::schedule(&l.scheduling_box, 2.0, th, 1e-3).rho2;
        let g = l.model.plant(2.0, th).unwrap();
        k.evaluate(2.0, clamped, &mut km).unwrap();
        let cl = closed_loop(&g, &km);
        let sa = spectral_abscissa(&cl.a);
        let ok = sa < 0.0 && hinf_below(&cl, l.gamma);
        report.push((deg, sa, ok));
    }
    println!("{report:?}");
    assert!(
        report.iter().find(|r| r.0 == 45.0).unwrap().2,
        "inside the window the guarantee holds"
    );
    let at = |d: f64| report.iter().find(|r| r.0 == d).unwrap();
    // measured: spectral abscissa +1.05 at -135 deg, +0.13 at -90 and 180 deg
    assert!(
        at(-135.0).1 > 0.0,
        "at -135 deg the frozen loop is unstable: {:?}",
        at(-135.0)
    );
    assert!(!at(-90.0).2 && !at(180.0).2, "{report:?}");
}

/// The any-heading design: feasible, and verified independently of the solver (eq. 27 with the
/// constant Lyapunov matrix, stability, Hinf) on its grid and on a grid 3x denser in d and in
/// omega between the vertices. Its guarantee covers every heading; the paper-window LPV1's
/// covers 0..90 deg only (and its gamma is 9.34).
#[test]
fn any_heading_design_is_feasible_and_verified() {
    use cluster_lpv::lpv::{controller::LpvController, synth, verify};
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/designs/lpv1-any-heading.toml"
    ))
    .unwrap();
    let Design::Lpv {
        model,
        grid,
        options,
        ..
    } = parse(&text, "lpv1-any-heading.toml").unwrap()
    else {
        panic!()
    };
    assert_eq!(model.frame, Frame::Rotating);
    let r = synth::synthesize(&model, &grid, &options, &mut |_| {})
        .expect("the any-heading design is feasible");
    let pairs: Vec<_> = r
        .subs
        .iter()
        .map(|s| (s.subsystem, s.r.clone(), s.s.clone()))
        .collect();
    let mut k = LpvController::new(&model, r.gamma, &pairs).unwrap();
    let on = verify::check_grid(&mut k, &grid, &mut |_, _| {}).unwrap();
    let off = verify::check_grid(&mut k, &grid.denser(3), &mut |_, _| {}).unwrap();
    assert!(
        on.passed() && off.passed(),
        "eq. 27: {:e} on, {:e} off the grid",
        on.worst_eq27.eq27_max_eig,
        off.worst_eq27.eq27_max_eig
    );
    assert!(
        r.gamma_opt > 1.0 && r.gamma_opt < 9.0,
        "gamma_opt = {} (measured 3.789)",
        r.gamma_opt
    );
}

/// The committed any-heading controllers checked where they are used, in the WORLD frame
/// (`verify::check_world_frame`): the world-frame plant, the controller with the run time's
/// rotations, the heading-dependent Lyapunov matrix `Theta P Theta'` with its rate term, at 72
/// headings, d on and off the design grid and omega across its range; frozen loops (omega = 0)
/// stable with ||T_zw|| < gamma at every heading.
#[test]
fn any_heading_presets_verify_in_the_world_frame_at_72_headings() {
    use cluster_lpv::lpv::verify;
    for name in ["lpv1-any-heading", "lpv2-any-heading"] {
        let l = common::lpv_artifact(name);
        let mut k = l.controller().unwrap();
        let (w0, w1) = (l.scheduling_box.rho2_min, l.scheduling_box.rho2_max);
        assert_eq!((w0, w1), (-5.0, 5.0), "{name}: omega_max");
        // d: the box ends and three values between design points
        let ds = [1.0, 1.37, 2.9, 6.1, 10.0];
        let omegas = [w0, 0.5 * w0, 0.0, 0.3 * w1, w1];
        let c = verify::check_world_frame(&mut k, 72, &ds, &omegas).unwrap();
        println!("{name}: {c:?}");
        assert!(c.passed(), "{name}: {c:?}");
        assert_eq!(c.frozen_points, 72 * ds.len());
    }
}

/// The world-frame check is not vacuous: the paper-window LPV1's certificate, seen as if it
/// were a rotating-frame design, fails it.
#[test]
fn world_frame_check_rejects_a_controller_that_is_not_rotation_aware() {
    use cluster_lpv::lpv::artifact::{Artifact, ControllerData};
    use cluster_lpv::lpv::verify;
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/controllers/lpv1.controller.json"
    ))
    .unwrap();
    let ControllerData::Lpv(mut l) = Artifact::from_json(&text).unwrap().controller else {
        panic!()
    };
    l.model.frame = Frame::Rotating;
    let mut k = l.controller().unwrap();
    let c = verify::check_world_frame(&mut k, 72, &[1.0, 3.0], &[-1.0, 0.0, 1.0]).unwrap();
    assert!(!c.passed(), "{c:?}");
}
