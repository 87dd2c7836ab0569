//! The paper's cluster-space PI baseline at run time: `v_cluster = Kp e + Ki int(e)`, robot
//! command `v_cmd = J^-1 v_cluster` (section III). Its tuning against LPV1 lives on the design
//! side (`synthesis::pi_tuning`). The law is per cluster channel, so it is written for any
//! number `N` of channels: six for two rovers (the default), nine for three
//! ([`crate::cluster::ThreeRoverCluster`], the three-rover PI of `docs/clusters.md`).

/// The PI law with its integrator state `q = int e` (cluster space, per channel):
/// `v_cluster = Kp e + Ki q`. With `e` held over a step, `q(t+h) = q(t) + h e` is exact.
#[derive(Debug, Clone, PartialEq)]
pub struct PiLaw<const N: usize = 6> {
    pub kp: [f64; N],
    pub ki: [f64; N],
    pub q: [f64; N],
}

impl<const N: usize> PiLaw<N> {
    pub fn new(kp: [f64; N], ki: [f64; N]) -> Self {
        PiLaw {
            kp,
            ki,
            q: [0.0; N],
        }
    }

    /// `v_cluster = Kp e + Ki q`.
    pub fn v_cluster(&self, e: &[f64; N]) -> [f64; N] {
        let mut v = [0.0; N];
        for k in 0..N {
            v[k] = self.kp[k] * e[k] + self.ki[k] * self.q[k];
        }
        v
    }

    pub fn step(&mut self, e: &[f64; N], h: f64) {
        for k in 0..N {
            self.q[k] += h * e[k];
        }
    }
}
