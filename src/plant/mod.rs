//! The two-rover plant: planar rigid bodies (eqs. 11, 20-22) closed by the inner velocity loop
//! (eqs. 14-17, docs/conventions.md).
//!
//! Per rover `A_i = diag(m_i, m_i, I_i)`, viscous friction `b` (translation) and `b_theta`
//! (rotation), no gravity. The inner loop commands `Gamma = b_c v + A K (v_cmd - v)`, where the
//! loop compensates the plant's friction (`b_c = b`, the law of docs/conventions.md) unless
//! `friction_compensation` is off (`b_c = 0`). Each of the six robot-space channels then obeys
//!
//! ```text
//! r' = v,   v' = -a v + K v_cmd,   a = K + (b - b_c) / M      (M = m_i or I_i)
//! ```
//!
//! which is linear, so a communication step with `v_cmd` held is advanced exactly.

/// Physical and inner-loop parameters of the formation.
#[derive(Debug, Clone, PartialEq)]
pub struct PlantParams {
    /// Masses of rover 1 and 2 (kg).
    pub m: [f64; 2],
    /// Yaw inertias of rover 1 and 2 (kg m^2).
    pub inertia: [f64; 2],
    /// Viscous friction on translation (N s/m).
    pub b: f64,
    /// Viscous friction on rotation (N m s/rad).
    pub b_theta: f64,
    /// Inner velocity-loop bandwidth (1/s): `v/v_cmd = K/(s+K)` (eq. 17).
    pub k: f64,
    /// Whether the inner loop cancels the friction (docs/conventions.md: `Gamma = b v + A K (v_cmd - v)`).
    pub friction_compensation: bool,
}

impl Default for PlantParams {
    /// The paper's section III: `m = 1 kg`, `I = 0.1 kg m^2`, `b = 0`, `K = 20`.
    fn default() -> Self {
        PlantParams {
            m: [1.0, 1.0],
            inertia: [0.1, 0.1],
            b: 0.0,
            b_theta: 0.0,
            k: 20.0,
            friction_compensation: true,
        }
    }
}

impl PlantParams {
    /// Checks physical sense; the message names the parameter.
    pub fn validate(&self) -> Result<(), String> {
        let positive = [
            ("m1", self.m[0]),
            ("m2", self.m[1]),
            ("I1", self.inertia[0]),
            ("I2", self.inertia[1]),
            ("K", self.k),
        ];
        for (name, x) in positive {
            if !(x.is_finite() && x > 0.0) {
                return Err(format!("parameter {name} = {x} must be finite and > 0"));
            }
        }
        for (name, x) in [("b", self.b), ("b_theta", self.b_theta)] {
            if !(x.is_finite() && x >= 0.0) {
                return Err(format!("parameter {name} = {x} must be finite and >= 0"));
            }
        }
        Ok(())
    }

    /// Closed inner-loop pole `a` of each robot-space channel `[x1, y1, th1, x2, y2, th2]`.
    pub fn channel_poles(&self) -> [f64; 6] {
        let mut a = [0.0; 6];
        for i in 0..2 {
            let (bt, br) = if self.friction_compensation {
                (0.0, 0.0)
            } else {
                (self.b, self.b_theta)
            };
            a[3 * i] = self.k + bt / self.m[i];
            a[3 * i + 1] = self.k + bt / self.m[i];
            a[3 * i + 2] = self.k + br / self.inertia[i];
        }
        a
    }
}

/// Robot-space state of the formation: pose `r` and velocity `v = r'`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantState {
    pub r: [f64; 6],
    pub v: [f64; 6],
}

/// `phi1(x) = (e^x - 1)/x` and `phi2(x) = (e^x - 1 - x)/x^2`, accurate near 0.
fn phi12(x: f64) -> (f64, f64) {
    if x.abs() < 1e-3 {
        // Taylor series; the truncation error is below 1e-16 relative for |x| < 1e-3.
        let p1 = 1.0 + x / 2.0 + x * x / 6.0 + x * x * x / 24.0 + x * x * x * x / 120.0;
        let p2 = 0.5 + x / 6.0 + x * x / 24.0 + x * x * x / 120.0 + x * x * x * x / 720.0;
        (p1, p2)
    } else {
        let em1 = x.exp_m1();
        (em1 / x, (em1 - x) / (x * x))
    }
}

/// Per-channel transition coefficients over a step `h`, so that
/// `v(h) = e v0 + K g1 u` and `r(h) = r0 + g1 v0 + K g2 u`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepCoefficients {
    pub h: f64,
    pub e: [f64; 6],
    pub g1: [f64; 6],
    pub g2: [f64; 6],
}

impl StepCoefficients {
    pub fn new(params: &PlantParams, h: f64) -> Self {
        let a = params.channel_poles();
        let mut s = StepCoefficients {
            h,
            e: [0.0; 6],
            g1: [0.0; 6],
            g2: [0.0; 6],
        };
        for k in 0..6 {
            let x = -a[k] * h;
            let (p1, p2) = phi12(x);
            s.e[k] = x.exp();
            s.g1[k] = h * p1; // = (1 - e^{-a h}) / a
            s.g2[k] = h * h * p2; // = (h - g1) / a
        }
        s
    }
}

/// Advances the state exactly over one step with `v_cmd` held (zero-order hold).
pub fn step_with(
    params: &PlantParams,
    coeffs: &StepCoefficients,
    state: &PlantState,
    v_cmd: &[f64; 6],
) -> PlantState {
    let mut next = *state;
    for k in 0..6 {
        let ku = params.k * v_cmd[k];
        next.v[k] = coeffs.e[k] * state.v[k] + coeffs.g1[k] * ku;
        next.r[k] = state.r[k] + coeffs.g1[k] * state.v[k] + coeffs.g2[k] * ku;
    }
    next
}

/// Convenience form of [`step_with`] that computes the coefficients for `h`.
pub fn step(params: &PlantParams, state: &PlantState, v_cmd: &[f64; 6], h: f64) -> PlantState {
    step_with(params, &StepCoefficients::new(params, h), state, v_cmd)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phi_series_matches_direct_formula_at_the_switch() {
        for &x in &[9.99e-4, -9.99e-4] {
            let (p1, p2) = phi12(x);
            let em1 = f64::exp_m1(x);
            assert!((p1 - em1 / x).abs() < 1e-12);
            assert!((p2 - (em1 - x) / (x * x)).abs() < 1e-9);
        }
    }

    #[test]
    fn validation_names_the_parameter() {
        let p = PlantParams {
            k: -1.0,
            ..PlantParams::default()
        };
        assert!(p.validate().unwrap_err().contains("K"));
        let p = PlantParams {
            b: f64::NAN,
            ..PlantParams::default()
        };
        assert!(p.validate().unwrap_err().contains("b ="));
    }
}
