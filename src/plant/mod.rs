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
//!
//! Realism, off by default (the paper's plant): with `nominal_tuning` the inner loop is tuned
//! for **nominal** parameters `M_nom`, `b_nom` that may differ from the true body's (without it,
//! the paper's law, it knows the true ones), `Gamma = b_c v + A_nom K
//! (v_cmd - v)` with `b_c = b_nom` when compensating, so that each channel becomes
//!
//! ```text
//! v' = -a v + k u,   k = K M_nom / M,   a = K M_nom / M + (b - b_c) / M
//! ```
//!
//! (an inner loop tuned for 1 kg driving 2 kg behaves as `K/2`); the command may be limited to a
//! speed (`u = clamp(v_cmd, +-v_max)`) and the acceleration to `|v'| <= a_max`. All of it is
//! still advanced exactly: with the acceleration limit, a channel moves at `+-a_max` until
//! `|k u - a v|` falls to `a_max` (a time found in closed form) and exponentially after, where
//! `|v'|` only decreases.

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
    /// Whether the inner loop is tuned for the nominal body below instead of knowing the true
    /// one (the paper's law: false).
    pub nominal_tuning: bool,
    /// What the inner loop is tuned for when `nominal_tuning`: masses, inertias, friction.
    pub m_nom: [f64; 2],
    pub inertia_nom: [f64; 2],
    pub b_nom: f64,
    pub b_theta_nom: f64,
    /// Command limit per channel (m/s for x, y; rad/s for theta); 0 = none.
    pub v_max: [f64; 2],
    /// Acceleration limit per channel (m/s^2 for x, y; rad/s^2 for theta); 0 = none.
    pub a_max: [f64; 2],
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
            nominal_tuning: false,
            m_nom: [1.0, 1.0],
            inertia_nom: [0.1, 0.1],
            b_nom: 0.0,
            b_theta_nom: 0.0,
            v_max: [0.0, 0.0],
            a_max: [0.0, 0.0],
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
        let nominal = [
            ("m1_nom", self.m_nom[0]),
            ("m2_nom", self.m_nom[1]),
            ("I1_nom", self.inertia_nom[0]),
            ("I2_nom", self.inertia_nom[1]),
        ];
        for (name, x) in nominal {
            if !(x.is_finite() && x > 0.0) {
                return Err(format!("parameter {name} = {x} must be finite and > 0"));
            }
        }
        for (name, x) in [
            ("b", self.b),
            ("b_theta", self.b_theta),
            ("b_nom", self.b_nom),
            ("b_theta_nom", self.b_theta_nom),
            ("v_max_translation", self.v_max[0]),
            ("v_max_rotation", self.v_max[1]),
            ("a_max_translation", self.a_max[0]),
            ("a_max_rotation", self.a_max[1]),
        ] {
            if !(x.is_finite() && x >= 0.0) {
                return Err(format!(
                    "parameter {name} = {x} must be finite and >= 0 (0: none)"
                ));
            }
        }
        let (a, _) = self.channel_dynamics();
        if let Some(i) = (0..6).find(|&i| !(a[i] > 0.0)) {
            return Err(format!(
                "the inner loop of channel {} is not stable (pole {}): the nominal friction b_nom / b_theta_nom over-compensates the true one by more than K M_nom",
                ["x1", "y1", "theta1", "x2", "y2", "theta2"][i],
                -a[i]
            ));
        }
        Ok(())
    }

    /// Each channel's `(a, k)` in `v' = -a v + k u`: the inner loop tuned for the nominal body,
    /// acting on the true one.
    pub fn channel_dynamics(&self) -> ([f64; 6], [f64; 6]) {
        let (mut a, mut k) = ([0.0; 6], [0.0; 6]);
        for i in 0..2 {
            let nominal = |truth: f64, nom: f64| if self.nominal_tuning { nom } else { truth };
            let (m, mn) = (self.m[i], nominal(self.m[i], self.m_nom[i]));
            let (inertia, inertia_n) = (
                self.inertia[i],
                nominal(self.inertia[i], self.inertia_nom[i]),
            );
            let bn = nominal(self.b, self.b_nom);
            let btn = nominal(self.b_theta, self.b_theta_nom);
            for (j, (m, mn, b, bn)) in [
                (m, mn, self.b, bn),
                (m, mn, self.b, bn),
                (inertia, inertia_n, self.b_theta, btn),
            ]
            .into_iter()
            .enumerate()
            {
                let bc = if self.friction_compensation { bn } else { 0.0 };
                // the ratio exactly 1 when the loop is tuned for the true body, so that the
                // paper's plant is computed exactly as before
                let ratio = if mn == m { 1.0 } else { mn / m };
                let gain = self.k * ratio;
                k[3 * i + j] = gain;
                a[3 * i + j] = if b == bc { gain } else { gain + (b - bc) / m };
            }
        }
        (a, k)
    }

    /// The limits `(v_max, a_max)` of channel `i` (`f64::INFINITY`: none).
    fn limits(&self, i: usize) -> (f64, f64) {
        let rot = i % 3 == 2;
        let lim = |x: f64| if x > 0.0 { x } else { f64::INFINITY };
        (lim(self.v_max[rot as usize]), lim(self.a_max[rot as usize]))
    }

    /// Whether an acceleration limit is set (then steps are computed piecewise).
    pub fn limits_acceleration(&self) -> bool {
        self.a_max.iter().any(|&x| x > 0.0)
    }

    /// Closed inner-loop pole `a` of each robot-space channel `[x1, y1, th1, x2, y2, th2]`.
    pub fn channel_poles(&self) -> [f64; 6] {
        self.channel_dynamics().0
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
    /// Each channel's pole `a` and gain `k` ([`PlantParams::channel_dynamics`]).
    pub a: [f64; 6],
    pub k: [f64; 6],
    pub e: [f64; 6],
    pub g1: [f64; 6],
    pub g2: [f64; 6],
    /// No speed and no acceleration limit is set: every channel is the plain linear step.
    pub unlimited: bool,
}

impl StepCoefficients {
    pub fn new(params: &PlantParams, h: f64) -> Self {
        let (a, kk) = params.channel_dynamics();
        let mut s = StepCoefficients {
            h,
            a,
            k: kk,
            e: [0.0; 6],
            g1: [0.0; 6],
            g2: [0.0; 6],
            unlimited: !(params.v_max.iter().any(|&x| x > 0.0) || params.limits_acceleration()),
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

/// Advances the state exactly over one step with `v_cmd` held (zero-order hold), the command
/// clamped to the speed limit.
#[inline]
pub fn step_with(
    params: &PlantParams,
    coeffs: &StepCoefficients,
    state: &PlantState,
    v_cmd: &[f64; 6],
) -> PlantState {
    let mut next = *state;
    if coeffs.unlimited {
        // the same arithmetic as the general loop below with its clamps and branches gone
        // (clamping to +-infinity is the identity), so that it vectorises
        for k in 0..6 {
            let ku = coeffs.k[k] * v_cmd[k];
            next.v[k] = coeffs.e[k] * state.v[k] + coeffs.g1[k] * ku;
            next.r[k] = state.r[k] + coeffs.g1[k] * state.v[k] + coeffs.g2[k] * ku;
        }
        return next;
    }
    for k in 0..6 {
        let (vmax, amax) = params.limits(k);
        let ku = coeffs.k[k] * v_cmd[k].clamp(-vmax, vmax);
        if amax.is_finite() {
            let (r, v) = limited_channel(coeffs.a[k], ku, amax, state.r[k], state.v[k], coeffs.h);
            next.r[k] = r;
            next.v[k] = v;
        } else {
            next.v[k] = coeffs.e[k] * state.v[k] + coeffs.g1[k] * ku;
            next.r[k] = state.r[k] + coeffs.g1[k] * state.v[k] + coeffs.g2[k] * ku;
        }
    }
    next
}

/// One channel `v' = clamp(c - a v, -amax, amax)`, `r' = v` over `h`, exactly: at `+-amax`
/// while `|c - a v| > amax` (until the time `t1` where it falls to `amax`), then the linear
/// response, along which `|c - a v|` decays.
fn limited_channel(a: f64, c: f64, amax: f64, r0: f64, v0: f64, h: f64) -> (f64, f64) {
    let lin = |r: f64, v: f64, tau: f64| -> (f64, f64) {
        let x = -a * tau;
        let (p1, p2) = phi12(x);
        let g1 = tau * p1;
        let g2 = tau * tau * p2;
        (r + g1 * v + g2 * c, x.exp() * v + g1 * c)
    };
    let f0 = c - a * v0;
    if f0.abs() <= amax {
        return lin(r0, v0, h);
    }
    let s = f0.signum();
    // v(t) = v0 + s amax t reaches (c - s amax)/a at t1 (> 0 since a > 0)
    let t1 = ((c - s * amax) / a - v0) / (s * amax);
    if t1 >= h {
        return (r0 + v0 * h + 0.5 * s * amax * h * h, v0 + s * amax * h);
    }
    let v1 = v0 + s * amax * t1;
    let r1 = r0 + v0 * t1 + 0.5 * s * amax * t1 * t1;
    lin(r1, v1, h - t1)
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
