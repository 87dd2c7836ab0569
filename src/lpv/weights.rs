//! Mixed-sensitivity weights (paper eqs. 28-31): first-order rational functions of `s` whose
//! coefficients may be affine in the half-distance `d`:
//!
//! ```text
//! W(s) = (n1(d) s + n0(d)) / (s + p(d)),   n1, n0, p affine in d
//! ```
//!
//! eq. 28: `W1 = 10/(s+0.01)`; eq. 29: `W2 = 0.5 s/(s+200)`;
//! eq. 30: `W1 = (5 + 0.5 d)/(s+0.01)`; eq. 31: `W2 = 0.5 s/(s + (1 + d/10) 200)`.

use serde::{Deserialize, Serialize};

/// `c0 + c1 d`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Affine {
    pub c0: f64,
    #[serde(default)]
    pub c1: f64,
}

impl Affine {
    pub const fn constant(c0: f64) -> Self {
        Affine { c0, c1: 0.0 }
    }
    pub fn at(&self, d: f64) -> f64 {
        self.c0 + self.c1 * d
    }
    pub fn is_constant(&self) -> bool {
        self.c1 == 0.0
    }
}

/// `W(s) = (n1 s + n0)/(s + p)`, one per channel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FirstOrderWeight {
    pub n1: Affine,
    pub n0: Affine,
    pub p: Affine,
}

/// State-space form at a given `d`: `x' = -p x + u_in`, `y = c x + dd u_in`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightSs {
    pub a: f64,
    pub c: f64,
    pub d: f64,
}

impl FirstOrderWeight {
    /// `W = n1 + (n0 - n1 p)/(s + p)`.
    pub fn ss(&self, d: f64) -> WeightSs {
        let p = self.p.at(d);
        let n1 = self.n1.at(d);
        let n0 = self.n0.at(d);
        WeightSs {
            a: -p,
            c: n0 - n1 * p,
            d: n1,
        }
    }

    /// Checks the weight over a `d` interval: the pole must stay in the open left half plane.
    pub fn validate(&self, name: &str, d_min: f64, d_max: f64) -> Result<(), String> {
        for x in [
            self.n1.c0, self.n1.c1, self.n0.c0, self.n0.c1, self.p.c0, self.p.c1,
        ] {
            if !x.is_finite() {
                return Err(format!("{name}: coefficient {x} is not finite"));
            }
        }
        for d in [d_min, d_max] {
            let p = self.p.at(d);
            if !(p > 0.0) {
                return Err(format!(
                    "{name}: pole at s = {} for d = {d}; the weight must be stable (p(d) > 0 over the d range)",
                    -p
                ));
            }
        }
        Ok(())
    }
}
