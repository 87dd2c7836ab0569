//! Parameter grids over `rho = (d, rho2)` (section II.B). `rho2`, the second scheduling value, is
//! the heading `theta_c` (rad) of a world-frame design and the heading rate `omega` (rad/s) of a
//! rotating-frame one: one name in the code and in the artifact (older artifacts say `theta_c`).

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// One frozen scheduling point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GridPoint {
    pub d: f64,
    #[serde(alias = "theta_c")]
    pub rho2: f64,
}

/// The Cartesian product of a `d` set and a `rho2` set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Grid {
    pub d: Vec<f64>,
    #[serde(alias = "theta_c")]
    pub rho2: Vec<f64>,
}

/// `logspace(a, b, n)` as in MATLAB: `10^linspace(a, b, n)`.
pub fn logspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    if n == 1 {
        return vec![10f64.powf(a)];
    }
    (0..n)
        .map(|k| 10f64.powf(a + (b - a) * k as f64 / (n - 1) as f64))
        .collect()
}

/// `from:step:to` inclusive (within rounding), like MATLAB's colon operator.
pub fn colon(from: f64, step: f64, to: f64) -> Vec<f64> {
    let n = ((to - from) / step + 1e-9).floor() as i64;
    (0..=n.max(0)).map(|k| from + step * k as f64).collect()
}

impl Grid {
    pub fn points(&self) -> Vec<GridPoint> {
        let mut p = Vec::with_capacity(self.d.len() * self.rho2.len());
        for &d in &self.d {
            for &t in &self.rho2 {
                p.push(GridPoint { d, rho2: t });
            }
        }
        p
    }

    pub fn len(&self) -> usize {
        self.d.len() * self.rho2.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    pub fn d_range(&self) -> (f64, f64) {
        (
            self.d.iter().cloned().fold(f64::INFINITY, f64::min),
            self.d.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        )
    }

    pub fn rho2_range(&self) -> (f64, f64) {
        (
            self.rho2.iter().cloned().fold(f64::INFINITY, f64::min),
            self.rho2.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
        )
    }

    /// A grid `k` times denser in each parameter, spanning the same box, with `d` spaced
    /// logarithmically and `theta_c` linearly; it contains points between the design points.
    pub fn denser(&self, k: usize) -> Grid {
        let (d0, d1) = self.d_range();
        let (t0, t1) = self.rho2_range();
        let nd = k * (self.d.len().max(2) - 1) + 1;
        let nt = k * (self.rho2.len().max(2) - 1) + 1;
        let d = logspace(d0.log10(), d1.log10(), nd);
        let theta_c = if nt == 1 || t0 == t1 {
            vec![t0]
        } else {
            (0..nt)
                .map(|i| t0 + (t1 - t0) * i as f64 / (nt - 1) as f64)
                .collect()
        };
        Grid { d, rho2: theta_c }
    }

    /// Pairs of grid headings that are antipodal (`theta_b = theta_a + pi` modulo `2 pi`).
    pub fn antipodal_pairs(&self) -> Vec<(f64, f64)> {
        let mut pairs = Vec::new();
        for (i, &a) in self.rho2.iter().enumerate() {
            for &b in &self.rho2[i + 1..] {
                let diff = crate::cluster::wrap_angle(b - a).abs();
                if (diff - PI).abs() < 1e-9 {
                    pairs.push((a, b));
                }
            }
        }
        pairs
    }
}
