//! The rover plant: `N` planar rigid bodies (eqs. 11, 20-22; the paper's formation is `N = 2`)
//! closed by the inner velocity loop (eqs. 14-17, docs/conventions.md).
//!
//! Per rover `A_i = diag(m_i, m_i, I_i)`, viscous friction `b` (translation) and `b_theta`
//! (rotation), no gravity. The inner loop commands `Gamma = b_c v + A K (v_cmd - v)`, where the
//! loop compensates the plant's friction (`b_c = b`, the law of docs/conventions.md) unless
//! `friction_compensation` is off (`b_c = 0`). Each of the `3 N` robot-space channels then obeys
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

//!
//! The numbers are generic over the number of robots `N` (and `D = 3 N` channels, checked at
//! compile time): [`RoverParams`], [`RoverState`], [`RoverCoefficients`]; the two-rover names
//! [`PlantParams`], [`PlantState`], [`StepCoefficients`] are those at `N = 2`, computed by the
//! same per-channel arithmetic in the same order as before the generalisation, so that the
//! paper's plant is unchanged bit for bit.
//!
//! A rover is holonomic (the paper's body, [`Drive::Holonomic`]) or differential-drive
//! ([`Drive::Differential`], module [`drive`], docs/differential-drive.md): then the x, y
//! channels are those of the control point a distance `l` ahead of the axle, advanced by the
//! same exact step, and the heading follows `th' = (-sin th vx + cos th vy) / l`.

pub mod drive;

/// How a rover moves.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Drive {
    /// A holonomic body (the paper's plant): x, y and the heading are each commanded.
    #[default]
    Holonomic,
    /// A differential-drive rover (a unicycle) steered by the point `offset` (m) ahead of its
    /// axle: that point's velocity is commanded and the heading follows (module [`drive`]).
    Differential {
        /// The control point's distance `l` ahead of the axle centre (m), `> 0`.
        offset: f64,
    },
}

/// Physical and inner-loop parameters of a formation of `N` rovers.
#[derive(Debug, Clone, PartialEq)]
pub struct RoverParams<const N: usize> {
    /// Masses of the rovers (kg).
    pub m: [f64; N],
    /// Yaw inertias of the rovers (kg m^2).
    pub inertia: [f64; N],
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
    pub m_nom: [f64; N],
    pub inertia_nom: [f64; N],
    pub b_nom: f64,
    pub b_theta_nom: f64,
    /// Command limit per channel (m/s for x, y; rad/s for theta); 0 = none.
    pub v_max: [f64; 2],
    /// Acceleration limit per channel (m/s^2 for x, y; rad/s^2 for theta); 0 = none.
    pub a_max: [f64; 2],
    /// Holonomic (the paper's) or differential-drive rovers.
    pub drive: Drive,
}

/// The paper's formation of two rovers.
pub type PlantParams = RoverParams<2>;

/// A formation of three rovers (the cluster of Kitts and Mas 2009).
pub type ThreeRoverParams = RoverParams<3>;

impl<const N: usize> Default for RoverParams<N> {
    /// The paper's section III: `m = 1 kg`, `I = 0.1 kg m^2`, `b = 0`, `K = 20`, holonomic.
    fn default() -> Self {
        RoverParams {
            m: [1.0; N],
            inertia: [0.1; N],
            b: 0.0,
            b_theta: 0.0,
            k: 20.0,
            friction_compensation: true,
            nominal_tuning: false,
            m_nom: [1.0; N],
            inertia_nom: [0.1; N],
            b_nom: 0.0,
            b_theta_nom: 0.0,
            v_max: [0.0, 0.0],
            a_max: [0.0, 0.0],
            drive: Drive::Holonomic,
        }
    }
}

/// The name of channel `i` of `r`: `x1, y1, theta1, x2, ...`.
pub fn channel_name(i: usize) -> String {
    format!("{}{}", ["x", "y", "theta"][i % 3], i / 3 + 1)
}

impl<const N: usize> RoverParams<N> {
    /// Checks physical sense; the message names the parameter, its value and the reason.
    pub fn validate(&self) -> Result<(), String> {
        let indexed = |prefix: &str, x: &[f64; N]| -> Vec<(String, f64)> {
            (0..N)
                .map(|i| (format!("{prefix}{}", i + 1), x[i]))
                .collect()
        };
        let mut positive = indexed("m", &self.m);
        positive.extend(indexed("I", &self.inertia));
        positive.push(("K".into(), self.k));
        for (name, x) in positive {
            if !(x.is_finite() && x > 0.0) {
                return Err(format!("parameter {name} = {x} must be finite and > 0"));
            }
        }
        let mut nominal: Vec<(String, f64)> = (0..N)
            .map(|i| (format!("m{}_nom", i + 1), self.m_nom[i]))
            .collect();
        nominal.extend((0..N).map(|i| (format!("I{}_nom", i + 1), self.inertia_nom[i])));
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
        let differential = matches!(self.drive, Drive::Differential { .. });
        if let Drive::Differential { offset } = self.drive {
            drive::validate(offset, self.v_max[1], self.a_max[1])?;
        }
        let mut a = vec![0.0; 3 * N];
        let mut k = vec![0.0; 3 * N];
        self.channel_dynamics_into(&mut a, &mut k);
        // a differential-drive heading is not an inner-loop channel (it follows the point)
        let checked = |i: usize| !(differential && i % 3 == 2);
        if let Some(i) = (0..3 * N).find(|&i| checked(i) && !(a[i] > 0.0)) {
            return Err(format!(
                "the inner loop of channel {} is not stable (pole {}): the nominal friction b_nom / b_theta_nom over-compensates the true one by more than K M_nom",
                channel_name(i),
                -a[i]
            ));
        }
        Ok(())
    }

    /// Each channel's `(a, k)` in `v' = -a v + k u`: the inner loop tuned for the nominal body,
    /// acting on the true one. `D` must be `3 N` (checked at compile time).
    pub fn channel_dynamics<const D: usize>(&self) -> ([f64; D], [f64; D]) {
        const { assert!(D == 3 * N, "a formation of N rovers has D = 3 N channels") };
        let (mut a, mut k) = ([0.0; D], [0.0; D]);
        self.channel_dynamics_into(&mut a, &mut k);
        (a, k)
    }

    /// [`Self::channel_dynamics`] into slices of length `3 N`.
    fn channel_dynamics_into(&self, a: &mut [f64], k: &mut [f64]) {
        for i in 0..N {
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

    /// Closed inner-loop pole `a` of each robot-space channel `[x1, y1, th1, x2, ...]`.
    pub fn channel_poles<const D: usize>(&self) -> [f64; D] {
        self.channel_dynamics().0
    }
}

/// Robot-space state of a formation of `D / 3` rovers: pose `r` and velocity `v = r'`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoverState<const D: usize> {
    pub r: [f64; D],
    pub v: [f64; D],
}

/// The two-rover state `[x1, y1, th1, x2, y2, th2]`.
pub type PlantState = RoverState<6>;

/// The three-rover state.
pub type ThreeRoverState = RoverState<9>;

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
pub struct RoverCoefficients<const D: usize> {
    pub h: f64,
    /// Each channel's pole `a` and gain `k` ([`RoverParams::channel_dynamics`]).
    pub a: [f64; D],
    pub k: [f64; D],
    pub e: [f64; D],
    pub g1: [f64; D],
    pub g2: [f64; D],
    /// No speed and no acceleration limit is set: every channel is the plain linear step.
    pub unlimited: bool,
}

/// The two-rover coefficients.
pub type StepCoefficients = RoverCoefficients<6>;

impl<const D: usize> RoverCoefficients<D> {
    pub fn new<const N: usize>(params: &RoverParams<N>, h: f64) -> Self {
        let (a, kk) = params.channel_dynamics::<D>();
        let mut s = RoverCoefficients {
            h,
            a,
            k: kk,
            e: [0.0; D],
            g1: [0.0; D],
            g2: [0.0; D],
            unlimited: !(params.v_max.iter().any(|&x| x > 0.0) || params.limits_acceleration()),
        };
        for k in 0..D {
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
/// clamped to the speed limit. For differential-drive rovers the x, y channels (the control
/// points) are advanced so, bit for bit as a holonomic rover's, and the headings follow
/// (module [`drive`], eq. D3); their commands `v_cmd.theta_i` are not used.
#[inline]
pub fn step_with<const N: usize, const D: usize>(
    params: &RoverParams<N>,
    coeffs: &RoverCoefficients<D>,
    state: &RoverState<D>,
    v_cmd: &[f64; D],
) -> RoverState<D> {
    const { assert!(D == 3 * N, "a formation of N rovers has D = 3 N channels") };
    let mut next = holonomic_step(params, coeffs, state, v_cmd);
    if let Drive::Differential { offset } = params.drive {
        drive::advance_headings(params, coeffs, state, v_cmd, offset, &mut next);
    }
    next
}

/// The holonomic step of every channel.
#[inline]
fn holonomic_step<const N: usize, const D: usize>(
    params: &RoverParams<N>,
    coeffs: &RoverCoefficients<D>,
    state: &RoverState<D>,
    v_cmd: &[f64; D],
) -> RoverState<D> {
    let mut next = *state;
    if coeffs.unlimited {
        // the same arithmetic as the general loop below with its clamps and branches gone
        // (clamping to +-infinity is the identity), so that it vectorises
        for k in 0..D {
            let ku = coeffs.k[k] * v_cmd[k];
            next.v[k] = coeffs.e[k] * state.v[k] + coeffs.g1[k] * ku;
            next.r[k] = state.r[k] + coeffs.g1[k] * state.v[k] + coeffs.g2[k] * ku;
        }
        return next;
    }
    for k in 0..D {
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

/// A channel `v' = clamp(c - a v, -amax, amax)` from `v0` that starts at the acceleration
/// limit: `(s, t1)`, the sign of its acceleration `s amax` and the time `t1 > 0` at which
/// `|c - a v|` falls to `amax` and the linear response takes over; `None` if it starts inside
/// the limit (or there is none). The one rule for both the exact step and the heading's
/// integration of the differential drive (`drive.rs`).
pub(crate) fn saturated_until(a: f64, c: f64, amax: f64, v0: f64) -> Option<(f64, f64)> {
    let f0 = c - a * v0;
    if !amax.is_finite() || f0.abs() <= amax {
        return None;
    }
    let s = f0.signum();
    // v(t) = v0 + s amax t reaches (c - s amax)/a at t1 (> 0 since a > 0)
    Some((s, ((c - s * amax) / a - v0) / (s * amax)))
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
    let Some((s, t1)) = saturated_until(a, c, amax, v0) else {
        return lin(r0, v0, h);
    };
    if t1 >= h {
        return (r0 + v0 * h + 0.5 * s * amax * h * h, v0 + s * amax * h);
    }
    let v1 = v0 + s * amax * t1;
    let r1 = r0 + v0 * t1 + 0.5 * s * amax * t1 * t1;
    lin(r1, v1, h - t1)
}

/// Convenience form of [`step_with`] that computes the coefficients for `h`.
pub fn step<const N: usize, const D: usize>(
    params: &RoverParams<N>,
    state: &RoverState<D>,
    v_cmd: &[f64; D],
    h: f64,
) -> RoverState<D> {
    step_with(params, &RoverCoefficients::new(params, h), state, v_cmd)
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
