//! What lets the three-rover design grid stay small holds exactly (to 1e-12): the shape
//! subsystem's plant is jointly affine in `1/s` (the triangle's size, at a fixed ratio and
//! angle) and in `omega` (the heading rate), so the synthesis LMIs (affine in `A`) hold on the
//! whole `(1/s, omega)` rectangle once they hold at its four corners; and the two symmetries of
//! `src/lpv/augmented3.rs`, the mirror image (`beta -> -beta`, `omega -> -omega`) and robots 2
//! and 3 relabelled (`kappa -> 1/kappa`, `beta -> -beta`), map the whole 36-state plant to
//! itself in signed-permutation coordinates, which is why the box covers the counter-clockwise
//! triangles `beta > 0` only: the clockwise ones are the same problem.

mod cluster_common;
mod lpv3_common;

use cluster_common::Rng;
use cluster_lpv::lpv::augmented::GenPlant;
use cluster_lpv::lpv::augmented3::{mirror, swap_2_3, Point3, Subsystem3, Symmetry};
use lpv3_common::{model, rel};
use nalgebra::DMatrix;

fn random_point(rng: &mut Rng) -> Point3 {
    loop {
        let pt = Point3 {
            s: rng.uniform(0.5, 8.0),
            kappa: rng.uniform(-1.0, 1.0).exp(),
            beta: rng.uniform(-3.0, 3.0),
            omega: rng.uniform(-6.0, 6.0),
        };
        if pt.centroid_distance() > 0.05 * pt.s {
            return pt;
        }
    }
}

#[test]
fn the_shape_plant_is_affine_in_the_inverse_size_and_the_heading_rate() {
    let m = model();
    let mut rng = Rng::new(2609);
    let mut worst: f64 = 0.0;
    for _ in 0..400 {
        let pt = random_point(&mut rng);
        let (s1, s2) = (pt.s * rng.uniform(0.2, 0.9), pt.s * rng.uniform(1.1, 5.0));
        let (w1, w2) = (
            pt.omega - rng.uniform(0.1, 4.0),
            pt.omega + rng.uniform(0.1, 4.0),
        );
        let a = |s: f64, omega: f64| {
            m.subsystem_plant(Subsystem3::Shape, &Point3 { s, omega, ..pt })
                .unwrap()
                .a
        };
        let lambda = (1.0 / pt.s - 1.0 / s1) / (1.0 / s2 - 1.0 / s1);
        let mu = (pt.omega - w1) / (w2 - w1);
        let a11 = a(s1, w1);
        let interpolated = &a11 + (a(s2, w1) - &a11) * lambda + (a(s1, w2) - &a11) * mu;
        worst = worst.max(rel(&a(pt.s, pt.omega), &interpolated));
    }
    assert!(
        worst < 1e-12,
        "A(s, omega) vs the affine interpolation in (1/s, omega): {worst:e}"
    );
}

/// The plant at `sym.point(pt)` in the symmetry's coordinates: states `Q x`, `w` and `y` by
/// the cluster map, `u` by the robot map, `z = (W1 e, W2 u)` by both.
fn mapped(g: &GenPlant, sym: &Symmetry) -> GenPlant {
    let q = sym.states();
    let (c, r) = (&sym.cluster, &sym.robot);
    let mut zmap = DMatrix::zeros(18, 18);
    zmap.view_mut((0, 0), (9, 9)).copy_from(c);
    zmap.view_mut((9, 9), (9, 9)).copy_from(r);
    GenPlant {
        a: &q * &g.a * q.transpose(),
        b1: &q * &g.b1 * c.transpose(),
        b2: &q * &g.b2 * r.transpose(),
        c1: &zmap * &g.c1 * q.transpose(),
        c2: c * &g.c2 * q.transpose(),
        d11: &zmap * &g.d11 * c.transpose(),
        d12: &zmap * &g.d12 * r.transpose(),
        d21: c * &g.d21 * c.transpose(),
    }
}

#[test]
fn the_mirror_and_the_relabelling_map_the_plant_to_itself() {
    let m = model();
    let mut rng = Rng::new(3);
    for sym in [mirror(), swap_2_3()] {
        // a signed permutation, and an involution
        for t in [&sym.cluster, &sym.robot] {
            assert_eq!(t * t, DMatrix::identity(9, 9), "{}", sym.name);
        }
        let mut worst: f64 = 0.0;
        for _ in 0..300 {
            let pt = random_point(&mut rng);
            let image = m.plant(&(sym.point)(&pt)).unwrap();
            let g = mapped(&m.plant(&pt).unwrap(), &sym);
            for (x, y) in [
                (&image.a, &g.a),
                (&image.b1, &g.b1),
                (&image.b2, &g.b2),
                (&image.c1, &g.c1),
                (&image.c2, &g.c2),
                (&image.d11, &g.d11),
                (&image.d12, &g.d12),
                (&image.d21, &g.d21),
            ] {
                worst = worst.max(rel(x, y));
            }
        }
        assert!(worst < 1e-12, "{}: {worst:e}", sym.name);
        // and it is a real statement: the plant at the image point differs from the plant
        let pt = Point3 {
            s: 2.0,
            kappa: 1.3,
            beta: 1.0,
            omega: 2.0,
        };
        let (g, image) = (m.plant(&pt).unwrap(), m.plant(&(sym.point)(&pt)).unwrap());
        assert!(
            rel(&image.a, &g.a) > 1e-3,
            "{}: the image plant is the plant",
            sym.name
        );
    }
}
