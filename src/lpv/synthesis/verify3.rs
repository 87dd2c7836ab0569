//! Independent verification of a three-rover controller (nothing here calls the SDP solver):
//! the whole 36-state plant in the paper's coordinates with the assembled 36-state controller
//! ([`crate::lpv::controller3`]), eq. (27) with the constant closed-loop Lyapunov matrix,
//! frozen-loop stability and `||T_zw|| < gamma` (Hamiltonian test), in the rotating frame on a
//! set of scheduling points, and in the WORLD frame at many headings with the controller as it
//! runs (error turned by `-theta_c` in, command by `+theta_c` out), as
//! [`super::verify::check_world_frame`] does for two rovers.

use super::analysis::{
    closed_loop, eq27_matrix, hinf_below, hinf_norm, max_eig_sym, max_eig_sym_scaled,
    spectral_abscissa, ClosedLoop,
};
use super::verify::{world_certificate, world_eq27};
use crate::lpv::artifact3::PointsCheck3;
use crate::lpv::augmented3::{Point3, CLUSTER_PAIRS3, NX3, ROBOT_PAIRS3, ROTATION_PAIRS};
use crate::lpv::controller3::{zero_matrices, Lpv3Controller};
use crate::lpv::rotating::rotation;
use nalgebra::DMatrix;

/// The running worst of a set of checks.
struct Worst {
    out: PointsCheck3,
    /// The closed loop at the worst point, for its H-infinity norm.
    loop_at_worst: Option<ClosedLoop>,
}

impl Worst {
    fn new() -> Self {
        Worst {
            out: PointsCheck3 {
                points: 0,
                worst_eq27: f64::NEG_INFINITY,
                worst_eq27_scaled: f64::NEG_INFINITY,
                worst_at: Point3 {
                    s: f64::NAN,
                    kappa: f64::NAN,
                    beta: f64::NAN,
                    omega: f64::NAN,
                },
                worst_heading: 0.0,
                max_spectral_abscissa: f64::NEG_INFINITY,
                all_hinf_below_gamma: true,
                hinf_at_worst: None,
            },
            loop_at_worst: None,
        }
    }

    /// Adds one point: eq. (27)'s matrix `m` of the loop `cl`; the frozen-loop checks if
    /// `frozen`.
    fn add(
        &mut self,
        pt: &Point3,
        heading: f64,
        cl: ClosedLoop,
        m: &DMatrix<f64>,
        gamma: f64,
        frozen: bool,
    ) {
        let o = &mut self.out;
        o.points += 1;
        o.worst_eq27 = o.worst_eq27.max(max_eig_sym(m));
        let scaled = max_eig_sym_scaled(m);
        if frozen {
            let sa = spectral_abscissa(&cl.a);
            o.max_spectral_abscissa = o.max_spectral_abscissa.max(sa);
            o.all_hinf_below_gamma &= sa < 0.0 && hinf_below(&cl, gamma);
        }
        if scaled > o.worst_eq27_scaled {
            o.worst_eq27_scaled = scaled;
            o.worst_at = *pt;
            o.worst_heading = heading;
            self.loop_at_worst = Some(cl);
        }
    }

    fn finish(mut self) -> PointsCheck3 {
        self.out.hinf_at_worst = self
            .loop_at_worst
            .as_ref()
            .and_then(|cl| hinf_norm(cl, 1e-6));
        self.out
    }
}

/// Checks every point of `pts` in the rotating frame (the plant `A(0, shape) - omega S`, the
/// controller at the point); the frozen loop at every point (a constant `omega` is a frozen
/// rotation rate). `progress(done, total)` after each point.
pub fn check_points(
    k: &mut Lpv3Controller,
    pts: &[Point3],
    progress: &mut dyn FnMut(usize, usize),
) -> Result<PointsCheck3, String> {
    let p = k.closed_loop_lyapunov();
    let mut km = zero_matrices();
    let mut worst = Worst::new();
    for (i, pt) in pts.iter().enumerate() {
        let g = k.model().plant(pt).map_err(|e| e.to_string())?;
        k.evaluate(pt, &mut km).map_err(|e| e.to_string())?;
        let cl = closed_loop(&g, &km);
        let m = eq27_matrix(&cl, &p, k.gamma());
        worst.add(pt, 0.0, cl, &m, k.gamma(), true);
        progress(i + 1, pts.len());
    }
    if pts.is_empty() {
        return Err("check_points: no points".into());
    }
    Ok(worst.finish())
}

/// Verifies the controller where it is used: the world-frame plant `G(theta_c, shape)` (no
/// rotation terms) at `headings` headings spread over the circle (offset by half a step from
/// 0), every point of `pts`, the controller `K_w = (A_K, B_K R(-theta_c), R(theta_c) C_K)` at
/// the point. The certificate is `P_w = Theta P Theta'` (`Theta` turns the plant's pairs by
/// `theta_c`, [`ROTATION_PAIRS`]), whose rate `omega dP_w / dtheta_c` enters eq. (27)'s first
/// block. Frozen-loop stability and the H-infinity norm at the points with `omega = 0`.
pub fn check_world_frame(
    k: &mut Lpv3Controller,
    headings: usize,
    pts: &[Point3],
    progress: &mut dyn FnMut(usize, usize),
) -> Result<PointsCheck3, String> {
    let p = k.closed_loop_lyapunov();
    let mut km = zero_matrices();
    let mut worst = Worst::new();
    let total = headings * pts.len();
    for h in 0..headings {
        let th = -std::f64::consts::PI + (h as f64 + 0.5) * std::f64::consts::TAU / headings as f64;
        let (p_w, dp) = world_certificate(&p, NX3, &ROTATION_PAIRS, th);
        let r_in = rotation(9, &CLUSTER_PAIRS3, -th);
        let r_out = rotation(9, &ROBOT_PAIRS3, th);
        for (i, pt) in pts.iter().enumerate() {
            let g = k.model().world_plant(th, pt).map_err(|e| e.to_string())?;
            k.evaluate(pt, &mut km).map_err(|e| e.to_string())?;
            let (cl, m) = world_eq27(&g, &km, (&r_in, &r_out), (&p_w, &dp), pt.omega, k.gamma());
            worst.add(pt, th, cl, &m, k.gamma(), pt.omega == 0.0);
            progress(h * pts.len() + i + 1, total);
        }
    }
    if !pts.iter().any(|p| p.omega == 0.0) {
        return Err(
            "check_world_frame: the points must include omega = 0 for the frozen-loop checks"
                .into(),
        );
    }
    Ok(worst.finish())
}
