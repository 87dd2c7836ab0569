//! The paper's cluster-space PI baseline at run time: `v_cluster = Kp e + Ki int(e)`, robot
//! command `v_cmd = J^-1 v_cluster` (section III). Its tuning against LPV1 lives on the design
//! side (`synthesis::pi_tuning`).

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
