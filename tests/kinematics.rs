//! Property tests of the cluster-space kinematics (eqs. 1-10, NOTES.md).

use cluster_lpv::cluster::{
    self, forward, inverse, jacobian, jacobian_at, jacobian_inverse_at, wrap_angle,
};
use nalgebra::Matrix6;
use proptest::prelude::*;
use std::f64::consts::PI;

/// Robot configurations with the rovers at least 0.05 m apart (d >= 0.025).
fn robot() -> impl Strategy<Value = [f64; 6]> {
    (
        -10.0..10.0f64,
        -10.0..10.0f64,
        -PI..PI,
        0.025..20.0f64,
        -PI..PI,
        -PI..PI,
        -PI..PI,
    )
        .prop_map(|(xc, yc, th1, d, thc, th2, _)| {
            [
                xc + d * thc.cos(),
                yc + d * thc.sin(),
                th1,
                xc - d * thc.cos(),
                yc - d * thc.sin(),
                th2,
            ]
        })
}

fn angle_close(a: f64, b: f64, tol: f64) -> bool {
    wrap_angle(a - b).abs() <= tol
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn jacobian_matches_central_differences(r in robot()) {
        let j = jacobian(&r).unwrap();
        let d = forward(&r).unwrap()[3];
        let h = 1e-6 * d.max(1.0);
        for col in 0..6 {
            let mut rp = r; rp[col] += h;
            let mut rm = r; rm[col] -= h;
            let (fp, fm) = (forward(&rp).unwrap(), forward(&rm).unwrap());
            for row in 0..6 {
                let mut diff = fp[row] - fm[row];
                if cluster::CLUSTER_IS_ANGLE[row] { diff = wrap_angle(diff); }
                let fd = diff / (2.0 * h);
                let scale = 1.0 + j[(row, col)].abs();
                prop_assert!((fd - j[(row, col)]).abs() <= 1e-6 * scale / d.min(1.0),
                    "J[{row},{col}] = {} but finite difference {}", j[(row, col)], fd);
            }
        }
    }

    #[test]
    fn inverse_undoes_forward(r in robot()) {
        let back = inverse(&forward(&r).unwrap()).unwrap();
        for k in [0usize, 1, 3, 4] {
            prop_assert!((back[k] - r[k]).abs() <= 1e-9 * (1.0 + r[k].abs()));
        }
        prop_assert!(angle_close(back[2], r[2], 1e-9));
        prop_assert!(angle_close(back[5], r[5], 1e-9));
    }

    #[test]
    fn jacobian_times_inverse_is_identity(d in 1e-3..50.0f64, thc in -4.0..4.0f64) {
        let p = jacobian_at(d, thc).unwrap() * jacobian_inverse_at(d, thc).unwrap();
        let q = jacobian_inverse_at(d, thc).unwrap() * jacobian_at(d, thc).unwrap();
        prop_assert!((p - Matrix6::identity()).abs().max() < 1e-12);
        prop_assert!((q - Matrix6::identity()).abs().max() < 1e-12);
    }

    #[test]
    fn determinant_is_one_over_four_d(d in 1e-3..50.0f64, thc in -4.0..4.0f64) {
        let det = jacobian_at(d, thc).unwrap().determinant();
        prop_assert!((det.abs() - 1.0 / (4.0 * d)).abs() <= 1e-10 / d, "det = {det}, d = {d}");
    }

    #[test]
    fn wrapped_angles_lie_in_half_open_interval(a in -1e4..1e4f64) {
        let w = wrap_angle(a);
        prop_assert!(w > -PI && w <= PI);
        prop_assert!(((a - w) / (2.0 * PI)).fract().abs() < 1e-6 || ((a - w) / (2.0 * PI)).fract().abs() > 1.0 - 1e-6);
    }
}

#[test]
fn printed_eq10_is_not_the_jacobian_of_eqs_5_to_7() {
    // NOTES.md: eq. (10) as printed (columns [x1, x2, y1, y2, th1, th2], rows 3/4 swapped, full
    // distance) does not equal df/dr; ours does. Check one entry that differs: d(theta_c)/dx1.
    let (d, thc) = (2.0, 0.3);
    let j = jacobian_at(d, thc).unwrap();
    assert!((j[(2, 0)] - (-thc.sin() / (2.0 * d))).abs() < 1e-15);
    // eq. (10) row 3, column 1 reads cos(theta_c): not a derivative of theta_c w.r.t. x1.
    assert!((j[(2, 0)] - thc.cos()).abs() > 0.5);
}

#[test]
fn near_singular_formation_gives_typed_error_not_nan() {
    for d in [0.0, 1e-12, 5e-10] {
        let r = [d, 0.0, 0.0, -d, 0.0, 0.0];
        assert!(
            matches!(forward(&r), Err(cluster::KinematicsError::Singular { .. })),
            "d = {d}"
        );
        assert!(matches!(
            jacobian(&r),
            Err(cluster::KinematicsError::Singular { .. })
        ));
        assert!(matches!(
            jacobian_inverse_at(d, 0.0),
            Err(cluster::KinematicsError::Singular { .. })
        ));
    }
}
