//! The paper's hand-tuned cluster-space PI baseline: `v_cluster = Kp e + Ki int(e)`, robot
//! command `v_cmd = J^-1 v_cluster` (section III), and frozen-`rho` step responses used to tune
//! it against LPV1 (rule: same 10-90 % rise time of `theta_c` at `d = 1 m`, integral zero one
//! decade below the crossover, `Ki = Kp^2 / 10`).

use super::analysis::ClosedLoop;
use nalgebra::DMatrix;

/// Exact zero-order-hold step response `y(t)` of `x' = A x + b u`, `y = c x`, `u = 1`.
pub fn step_response(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
    t_end: f64,
    dt: f64,
) -> Vec<(f64, f64)> {
    let n = a.nrows();
    let mut m = DMatrix::zeros(n + 1, n + 1);
    m.view_mut((0, 0), (n, n)).copy_from(&(a * dt));
    m.view_mut((0, n), (n, 1)).copy_from(&(b * dt));
    let e = m.exp();
    let phi = e.view((0, 0), (n, n)).into_owned();
    let gam = e.view((0, n), (n, 1)).into_owned();
    let mut x = DMatrix::zeros(n, 1);
    let steps = (t_end / dt).round() as usize;
    let mut out = Vec::with_capacity(steps + 1);
    out.push((0.0, (c * &x)[(0, 0)]));
    for k in 1..=steps {
        x = &phi * &x + &gam;
        out.push((k as f64 * dt, (c * &x)[(0, 0)]));
    }
    out
}

/// 10-90 % rise time of a step response that settles at `y_final` (linear interpolation).
pub fn rise_time(resp: &[(f64, f64)], y_final: f64) -> Option<f64> {
    let cross = |level: f64| -> Option<f64> {
        resp.windows(2)
            .find(|w| w[0].1 < level * y_final && w[1].1 >= level * y_final)
            .map(|w| {
                let f = (level * y_final - w[0].1) / (w[1].1 - w[0].1);
                w[0].0 + f * (w[1].0 - w[0].0)
            })
    };
    Some(cross(0.9)? - cross(0.1)?)
}

/// One channel of the PI loop at frozen `rho` (`J J^-1 = I`): states `(c, nu, int e)`,
/// `c' = nu`, `nu' = K (Kp e + Ki q - nu)`, `q' = e`, `e = w - c`. Input `w`, output `c`.
pub fn pi_channel_loop(kp: f64, ki: f64, k: f64) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    #[rustfmt::skip]
    let a = DMatrix::from_row_slice(3, 3, &[
        0.0,      1.0, 0.0,
        -k * kp,  -k,  k * ki,
        -1.0,     0.0, 0.0,
    ]);
    let b = DMatrix::from_row_slice(3, 1, &[0.0, k * kp, 1.0]);
    let c = DMatrix::from_row_slice(1, 3, &[1.0, 0.0, 0.0]);
    (a, b, c)
}

/// The LPV closed loop's response of cluster channel `ch` to a unit step of reference `ch`.
pub fn lpv_channel_step(cl: &ClosedLoop, ch: usize, t_end: f64, dt: f64) -> Vec<(f64, f64)> {
    let n = cl.a.nrows();
    let b = DMatrix::from_column_slice(n, 1, cl.b.column(ch).as_slice());
    let mut c = DMatrix::zeros(1, n);
    c[(0, ch)] = 1.0; // plant state c_ch (paper coordinates, first block)
    step_response(&cl.a, &b, &c, t_end, dt)
}

/// The PI law with its integrator state `q = int e` (cluster space, per channel):
/// `v_cluster = Kp e + Ki q`. With `e` held over a step, `q(t+h) = q(t) + h e` is exact.
#[derive(Debug, Clone, PartialEq)]
pub struct PiLaw {
    pub kp: [f64; 6],
    pub ki: [f64; 6],
    pub q: [f64; 6],
}

impl PiLaw {
    pub fn new(kp: [f64; 6], ki: [f64; 6]) -> Self {
        PiLaw {
            kp,
            ki,
            q: [0.0; 6],
        }
    }

    /// `v_cluster = Kp e + Ki q`.
    pub fn v_cluster(&self, e: &[f64; 6]) -> [f64; 6] {
        let mut v = [0.0; 6];
        for k in 0..6 {
            v[k] = self.kp[k] * e[k] + self.ki[k] * self.q[k];
        }
        v
    }

    pub fn step(&mut self, e: &[f64; 6], h: f64) {
        for k in 0..6 {
            self.q[k] += h * e[k];
        }
    }
}
