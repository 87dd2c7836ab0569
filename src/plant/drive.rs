//! Differential-drive rovers steered by an off-axle control point (docs/differential-drive.md).
//!
//! A differential-drive rover is a unicycle: its axle centre `a = (x_a, y_a)` moves along the
//! heading `e(th) = (cos th, sin th)` at the forward speed `s`, and it turns at `w`:
//!
//! ```text
//! a' = s e(th),   th' = w                                             (D1)
//! ```
//!
//! It cannot move sideways, so `a` is not fully actuated. The point `p = a + l e(th)` a distance
//! `l > 0` ahead of the axle is: with `e_perp(th) = (-sin th, cos th)`,
//!
//! ```text
//! p' = s e(th) + l w e_perp(th) = R(th) diag(1, l) (s, w)            (D2)
//! ```
//!
//! and `R(th) diag(1, l)` is invertible for every heading when `l != 0`, so any velocity `p'`
//! is produced by `s = e . p'` and `w = e_perp . p' / l`: the heading then follows
//!
//! ```text
//! th' = (-sin th p'_x + cos th p'_y) / l                              (D3)
//! ```
//!
//! (the usual off-axle, or "hand position", feedback linearisation of the unicycle, e.g.
//! Lawton, Beard and Young, IEEE Trans. Robotics and Automation 19(6), 2003). The plant's inner loop acts on the control
//! point: its x, y channels are those of the holonomic plant (`v' = -a v + k u`, the same exact
//! step, limits and mismatch), with `r.x_i, r.y_i` the control point's coordinates; the heading
//! is no longer commanded (`v_cmd.theta_i` is unused) and obeys (D3) with the control point's
//! actual velocity. Writing `psi` for the direction of `p'`, (D3) is
//! `th' = |p'| sin(psi - th) / l`: moving forward the heading turns towards the direction of
//! travel (`th = psi` is stable, `th = psi + pi` unstable), with the time constant `l / |p'|`.
//!
//! Over a step with the command held, `p'(t)` is known in closed form (each channel's exact
//! solution), but (D3) is a Riccati equation in `e^{i th}` with time-varying coefficients,
//! which has no closed form in general: it is integrated with the classical fourth-order
//! Runge-Kutta method on substeps short enough (`dt (|p'|_max / l + a) <= 0.005`) that the
//! error of a step is at the level of rounding, the step cut where an acceleration limit
//! releases (the velocity's kink).

use super::{phi12, saturated_until, RoverCoefficients, RoverParams, RoverState};

/// The substep bound: `dt` times the fastest rate of (D3) (`|p'|_max / l` plus the channels'
/// pole `a`, how fast `p'` itself changes). RK4's local error is of order `(dt rate)^5 / 120`,
/// `3e-14` here.
const RATE_STEP: f64 = 0.005;

/// The most substeps of one communication step (a step of 1 s at 1 km/s with `l = 1 cm`).
const MAX_SUBSTEPS: f64 = 1e7;

/// The heading rate (D3) of a rover at heading `theta` whose control point, `offset` ahead of
/// the axle, moves at `(vx, vy)`.
#[inline]
pub fn heading_rate(theta: f64, vx: f64, vy: f64, offset: f64) -> f64 {
    let (s, c) = theta.sin_cos();
    (-s * vx + c * vy) / offset
}

/// The axle centre `p - l e(th)` of a rover whose control point is `(x, y)`.
pub fn axle_centre(x: f64, y: f64, theta: f64, offset: f64) -> (f64, f64) {
    let (s, c) = theta.sin_cos();
    (x - offset * c, y - offset * s)
}

/// Refuses a drive that is not physical: the offset (the parameter `control_point_offset`)
/// must be finite and positive, and no rotation limit may be set (the heading is not
/// commanded; its rate is bounded by the control point's speed, `|th'| <= |p'| / l`).
pub fn validate(offset: f64, v_max_rotation: f64, a_max_rotation: f64) -> Result<(), String> {
    if !(offset.is_finite() && offset > 0.0) {
        return Err(format!(
            "parameter control_point_offset = {offset} m must be finite and > 0: a differential-drive rover is steered by the point a distance l ahead of its axle, and at l = 0 the heading rate (-sin th vx + cos th vy)/l is undefined (the axle centre cannot move sideways)"
        ));
    }
    for (name, x, unit) in [
        ("v_max_rotation", v_max_rotation, "rad/s"),
        ("a_max_rotation", a_max_rotation, "rad/s2"),
    ] {
        if x != 0.0 {
            return Err(format!(
                "parameter {name} = {x} {unit} must be 0 with differential drive: the heading is not commanded but follows the control point (|theta'| <= |v| / control_point_offset), so limit the translation instead"
            ));
        }
    }
    Ok(())
}

/// The velocity at time `t` into the step of a channel `v' = clamp(c - a v, +-amax)` from `v0`
/// (the exact solution of the parent module's `limited_channel`, the switch time from
/// [`saturated_until`]; the linear response when the channel is inside its limit).
fn velocity_at(a: f64, c: f64, amax: f64, v0: f64, t: f64) -> f64 {
    let lin = |v: f64, tau: f64| {
        let x = -a * tau;
        x.exp() * v + tau * phi12(x).0 * c
    };
    match saturated_until(a, c, amax, v0) {
        Some((s, t1)) if t < t1 => v0 + s * amax * t,
        Some((s, t1)) => lin(v0 + s * amax * t1, t - t1),
        None => lin(v0, t),
    }
}

/// `[0, h]` cut where an acceleration limit releases (the channels' `t1` inside the step):
/// the velocity has a kink there, and a Runge-Kutta substep across it would fall to low order.
fn segments(h: f64, channels: [(f64, f64, f64, f64); 2]) -> ([f64; 4], usize) {
    let mut cuts = [0.0, h, h, h];
    let mut n = 1;
    for (a, c, amax, v0) in channels {
        if let Some((_, t1)) = saturated_until(a, c, amax, v0) {
            if t1 > 0.0 && t1 < h {
                cuts[n] = t1;
                n += 1;
            }
        }
    }
    cuts[1..n].sort_by(f64::total_cmp);
    cuts[n] = h;
    (cuts, n)
}

/// Overwrites the headings and heading rates of `next` (whose x, y channels are already the
/// step's) by integrating (D3) over the step from `state`, for every rover.
pub(super) fn advance_headings<const N: usize, const D: usize>(
    params: &RoverParams<N>,
    coeffs: &RoverCoefficients<D>,
    state: &RoverState<D>,
    v_cmd: &[f64; D],
    offset: f64,
    next: &mut RoverState<D>,
) {
    let h = coeffs.h;
    for i in 0..N {
        let (ix, iy, ith) = (3 * i, 3 * i + 1, 3 * i + 2);
        // each translation channel: (a, c = k clamp(u), amax, v0)
        let channel = |ch: usize| {
            let (vmax, amax) = params.limits(ch);
            (
                coeffs.a[ch],
                coeffs.k[ch] * v_cmd[ch].clamp(-vmax, vmax),
                amax,
                state.v[ch],
            )
        };
        let (cx, cy) = (channel(ix), channel(iy));
        // each channel's velocity moves monotonically from v0 towards c / a
        let bound = |(a, c, _, v0): (f64, f64, f64, f64)| v0.abs().max((c / a).abs());
        let rate = bound(cx).hypot(bound(cy)) / offset + cx.0.max(cy.0);
        let f = |t: f64, th: f64| {
            let vx = velocity_at(cx.0, cx.1, cx.2, cx.3, t);
            let vy = velocity_at(cy.0, cy.1, cy.2, cy.3, t);
            heading_rate(th, vx, vy, offset)
        };
        let mut th = state.r[ith];
        // RK4 on each smooth piece, with substeps no longer than the bound allows
        let (cuts, pieces) = segments(h, [cx, cy]);
        for w in cuts[..=pieces].windows(2) {
            let (t0, len) = (w[0], w[1] - w[0]);
            let n = (len * rate / RATE_STEP).ceil().clamp(1.0, MAX_SUBSTEPS) as usize;
            let dt = len / n as f64;
            for j in 0..n {
                let t = t0 + j as f64 * dt;
                let k1 = f(t, th);
                let k2 = f(t + 0.5 * dt, th + 0.5 * dt * k1);
                let k3 = f(t + 0.5 * dt, th + 0.5 * dt * k2);
                let k4 = f(t + dt, th + dt * k3);
                th += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            }
        }
        next.r[ith] = th;
        next.v[ith] = heading_rate(th, next.v[ix], next.v[iy], offset);
    }
}
