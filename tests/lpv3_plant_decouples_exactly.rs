//! The three-rover augmented plant (eq. 24 on nine channels) in the rotating frame splits
//! EXACTLY into the three subsystems of `src/lpv/augmented3.rs` (centre, shape, heading
//! differences): with the constant orthogonal transforms `T_c` (cluster side) and `T_v` (robot
//! side), the whole 36-state plant in the paper's coordinates equals, to 1e-12, the block
//! diagonal assembly of the subsystem plants, at random shapes and heading rates. Its pieces:
//! `T_c J T_v'` is block diagonal, the centre block is the constant `I / sqrt 3` (the mean
//! velocity drives the centroid), the heading-difference block is `I`; `J(theta_c) = T J(0) R'`
//! (the rotating frame removes the heading).

mod cluster_common;
mod lpv3_common;

use cluster_common::Rng;
use cluster_lpv::lpv::augmented3::{
    cluster_transform, jacobian_at, robot_transform, scaling_inverse, state_transform,
    transformed_jacobian, Point3, Subsystem3, CLUSTER_PAIRS3, NX3, ROBOT_PAIRS3,
};
use cluster_lpv::lpv::rotating::rotation;
use lpv3_common::{model, rel};
use nalgebra::DMatrix;

/// Random shapes well inside the regular set (both handedness, ratios 1/3..3) and heading rates.
fn points(n: usize) -> Vec<Point3> {
    let mut rng = Rng::new(26);
    let mut v = Vec::new();
    while v.len() < n {
        let pt = Point3 {
            s: rng.uniform(0.3, 12.0),
            kappa: rng.uniform(-1.1, 1.1).exp(),
            beta: rng.uniform(-3.0, 3.0),
            omega: rng.uniform(-8.0, 8.0),
        };
        if pt.centroid_distance() > 0.05 * pt.s {
            v.push(pt);
        }
    }
    v
}

#[test]
fn transforms_are_orthogonal() {
    for t in [cluster_transform(), robot_transform(), state_transform()] {
        let n = t.nrows();
        assert!(rel(&(&t * t.transpose()), &DMatrix::identity(n, n)) < 1e-15);
    }
}

#[test]
fn the_jacobian_is_block_diagonal_with_constant_centre_and_heading_blocks() {
    let mut worst: f64 = 0.0;
    for pt in points(2000) {
        let jt = transformed_jacobian(&pt).unwrap();
        let scale = jt.abs().max();
        let mut expected = jt.clone();
        // what the structure says: zero off the blocks, the two constant blocks
        for a in Subsystem3::ALL {
            for b in Subsystem3::ALL {
                if a != b {
                    for i in a.channels() {
                        for j in b.channels() {
                            expected[(i, j)] = 0.0;
                        }
                    }
                }
            }
        }
        for i in 0..2 {
            for j in 0..2 {
                let id = if i == j { 1.0 } else { 0.0 };
                expected[(i, j)] = id / 3f64.sqrt();
                expected[(7 + i, 7 + j)] = id;
            }
        }
        worst = worst.max((&jt - &expected).abs().max() / scale);
    }
    assert!(
        worst < 1e-12,
        "off-structure entries up to {worst:e} of |J|"
    );
}

#[test]
fn the_heading_drops_out_in_the_rotating_frame() {
    let mut rng = Rng::new(7);
    let mut worst: f64 = 0.0;
    for pt in points(300) {
        let th = rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
        let world = jacobian_at(th, &pt).unwrap();
        let turned = rotation(9, &CLUSTER_PAIRS3, th)
            * jacobian_at(0.0, &pt).unwrap()
            * rotation(9, &ROBOT_PAIRS3, th).transpose();
        worst = worst.max(rel(&world, &turned));
    }
    assert!(worst < 1e-12, "J(theta) vs T J(0) R': {worst:e}");
}

#[test]
fn the_augmented_plant_is_the_three_subsystems() {
    let m = model();
    let x = scaling_inverse() * state_transform();
    let x_inv = x.clone().try_inverse().unwrap();
    let (tc, tv) = (cluster_transform(), robot_transform());
    let mut z = DMatrix::zeros(18, 18);
    z.view_mut((0, 0), (9, 9)).copy_from(&tc);
    z.view_mut((9, 9), (9, 9)).copy_from(&tv);
    let mut worst: f64 = 0.0;
    for pt in points(200) {
        let g = m.plant(&pt).unwrap();
        let a = &x * &g.a * &x_inv;
        let b1 = &x * &g.b1 * tc.transpose();
        let b2 = &x * &g.b2 * tv.transpose();
        let c1 = &z * &g.c1 * &x_inv;
        let c2 = &tc * &g.c2 * &x_inv;
        let d11 = &z * &g.d11 * tc.transpose();
        let d12 = &z * &g.d12 * tv.transpose();
        let d21 = &tc * &g.d21 * tc.transpose();
        // the block-diagonal assembly of the subsystem plants, in the same coordinates
        let mut e = [
            DMatrix::zeros(NX3, NX3),
            DMatrix::zeros(NX3, 9),
            DMatrix::zeros(NX3, 9),
            DMatrix::zeros(18, NX3),
            DMatrix::zeros(9, NX3),
            DMatrix::zeros(18, 9),
            DMatrix::zeros(18, 9),
            DMatrix::zeros(9, 9),
        ];
        let mut off = 0;
        for sub in Subsystem3::ALL {
            let gs = m.subsystem_plant(sub, &pt).unwrap();
            let (ch, n, k) = (sub.channels(), 4 * sub.size(), sub.size());
            e[0].view_mut((off, off), (n, n)).copy_from(&gs.a);
            e[1].view_mut((off, ch.start), (n, k)).copy_from(&gs.b1);
            e[2].view_mut((off, ch.start), (n, k)).copy_from(&gs.b2);
            for (zrow, zrows) in [(0, 0), (9, k)] {
                e[3].view_mut((zrow + ch.start, off), (k, n))
                    .copy_from(&gs.c1.rows(zrows, k));
                e[5].view_mut((zrow + ch.start, ch.start), (k, k))
                    .copy_from(&gs.d11.rows(zrows, k));
                e[6].view_mut((zrow + ch.start, ch.start), (k, k))
                    .copy_from(&gs.d12.rows(zrows, k));
            }
            e[4].view_mut((ch.start, off), (k, n)).copy_from(&gs.c2);
            e[7].view_mut((ch.start, ch.start), (k, k))
                .copy_from(&gs.d21);
            off += n;
        }
        for (got, want) in [&a, &b1, &b2, &c1, &c2, &d11, &d12, &d21].iter().zip(&e) {
            worst = worst.max(rel(got, want));
        }
    }
    assert!(worst < 1e-12, "transformed plant vs subsystems: {worst:e}");
}
