//! The run-time side of a rotating-frame design (docs/conventions.md, "The paper's heading grid cannot be solved").
//!
//! The design model is exactly symmetric under rotation, `G(theta_c, d) = T(theta_c) G(0, d)
//! T(theta_c)^-1`, with `T` rotating every planar pair by `theta_c`. A controller designed for
//! the plant in coordinates turning with the cluster (`A(0, d) - omega S`, `omega = theta_c'`)
//! is used in the world as
//!
//! ```text
//! e_r = R(-theta_c) e        on the cluster centre (xc, yc); theta_c, d, phi are invariant
//! u   = R(+theta_c) u_r      on each rover's planar command (x_i, y_i)
//! ```
//!
//! with its state kept in the rotating coordinates and scheduled on `(d, omega)`. Nothing here
//! depends on the heading window: every heading is covered.

use crate::cluster;
use nalgebra::DMatrix;

/// Planar pairs of the cluster-space signals `w`, `e` (the centre `(xc, yc)`).
pub const CLUSTER_PAIRS: &[(usize, usize)] = &[(cluster::idx::XC, cluster::idx::YC)];
/// Planar pairs of the robot-space command (each rover's `(x, y)`).
pub const ROBOT_PAIRS: &[(usize, usize)] = &[(0, 1), (3, 4)];

/// The `n x n` rotation by `th` on each listed pair, identity elsewhere (`T(theta_c)` of docs/conventions.md
/// restricted to a signal or state vector).
pub fn rotation(n: usize, pairs: &[(usize, usize)], th: f64) -> DMatrix<f64> {
    let mut t = DMatrix::identity(n, n);
    let (s, c) = th.sin_cos();
    for &(i, j) in pairs {
        t[(i, i)] = c;
        t[(i, j)] = -s;
        t[(j, i)] = s;
        t[(j, j)] = c;
    }
    t
}

/// Turns the pair `(i, j)` of `v` by the angle whose `(sin, cos)` is `(s, c)`.
fn rotate(v: &mut [f64; 6], i: usize, j: usize, (s, c): (f64, f64)) {
    let (x, y) = (v[i], v[j]);
    v[i] = c * x - s * y;
    v[j] = s * x + c * y;
}

/// The cluster-space error in the rotating frame: `(xc, yc)` turned by `-theta_c`, given
/// `(sin, cos)` of `theta_c` (taken once per measurement).
pub fn error_to_rotating(e: &[f64; 6], (s, c): (f64, f64)) -> [f64; 6] {
    let mut r = *e;
    for &(i, j) in CLUSTER_PAIRS {
        rotate(&mut r, i, j, (-s, c));
    }
    r
}

/// The robot-space command in the world frame: each rover's `(x, y)` turned by `+theta_c`,
/// given `(sin, cos)` of `theta_c`.
pub fn command_to_world(u: &[f64; 6], sc: (f64, f64)) -> [f64; 6] {
    let mut w = *u;
    for &(i, j) in ROBOT_PAIRS {
        rotate(&mut w, i, j, sc);
    }
    w
}

/// The heading rate `omega = theta_c'` of the formation moving with robot velocities `v`
/// (`[x1', y1', theta1', x2', y2', theta2']`): the `theta_c` row of the Jacobian `j` (eq. 8).
pub fn heading_rate_of(j: &cluster::Jacobian, v: &[f64; 6]) -> f64 {
    j.apply(v)[cluster::idx::THETA_C]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_are_inverse_and_touch_only_planar_pairs() {
        let e = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let r = error_to_rotating(&e, 0.7f64.sin_cos());
        assert_eq!(&r[2..], &e[2..]);
        assert!(((r[0] * r[0] + r[1] * r[1]) - 5.0).abs() < 1e-12);
        let u = command_to_world(&e, 0.3f64.sin_cos());
        assert_eq!((u[2], u[5]), (3.0, 6.0));
        let mut back = u;
        rotate(&mut back, 0, 1, (-0.3f64).sin_cos());
        rotate(&mut back, 3, 4, (-0.3f64).sin_cos());
        assert!(back.iter().zip(&e).all(|(a, b)| (a - b).abs() < 1e-12));
    }

    #[test]
    fn heading_rate_is_the_derivative_of_the_heading() {
        // rovers at r, moving with v: theta_c(r + h v) - theta_c(r - h v) over 2h
        let r = [1.0, 2.0, 0.1, -0.5, 0.3, -0.2];
        let v = [0.3, -0.8, 0.2, 0.5, 0.4, -0.1];
        let c = cluster::forward(&r).unwrap();
        let h = 1e-6;
        let step = |s: f64| {
            let rr: Vec<f64> = r.iter().zip(&v).map(|(a, b)| a + s * h * b).collect();
            cluster::forward(&rr.try_into().unwrap()).unwrap()[cluster::idx::THETA_C]
        };
        let fd = (step(1.0) - step(-1.0)) / (2.0 * h);
        let j = cluster::Jacobian::at(c[cluster::idx::D], c[cluster::idx::THETA_C]).unwrap();
        let w = heading_rate_of(&j, &v);
        assert!((w - fd).abs() < 1e-7, "{w} vs {fd}");
    }
}
