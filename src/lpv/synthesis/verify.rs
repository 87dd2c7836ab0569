//! Independent verification of a synthesised controller (printed by `synth`, used by tests):
//! at every point of a grid, the frozen-`rho` closed loop `F_l(G(rho), K(rho))` in the paper's
//! coordinates must satisfy eq. (27) with the constant Lyapunov matrix, be stable, and have an
//! H-infinity norm below gamma (Hamiltonian test). Nothing here calls the SDP solver.

use super::analysis::{
    closed_loop, eq27_matrix, hinf_below, hinf_norm, max_eig_sym, max_eig_sym_scaled,
    spectral_abscissa,
};
use crate::lpv::augmented::{rotation_pairs, Frame, NX};
use crate::lpv::controller::{ControllerMatrices, LpvController};
use crate::lpv::grid::{Grid, GridPoint};
use crate::lpv::rotating::{rotation, CLUSTER_PAIRS, ROBOT_PAIRS};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointCheck {
    pub point: GridPoint,
    /// Largest eigenvalue of eq. (27) (must be < 0).
    pub eq27_max_eig: f64,
    /// The same divided by the matrix's Frobenius norm (how far from rounding it is).
    pub eq27_relative: f64,
    pub spectral_abscissa: f64,
    pub hinf_below_gamma: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GridCheck {
    pub points: usize,
    pub worst_eq27: PointCheck,
    pub max_spectral_abscissa: f64,
    pub all_stable: bool,
    pub all_hinf_below_gamma: bool,
    /// H-infinity norm at the worst eq. (27) point (bisection on the Hamiltonian).
    pub hinf_at_worst: Option<f64>,
    pub failures: Vec<GridPoint>,
}

impl GridCheck {
    pub fn passed(&self) -> bool {
        self.worst_eq27.eq27_max_eig < 0.0
            && self.all_stable
            && self.all_hinf_below_gamma
            && self.failures.is_empty()
    }
}

/// Checks one frozen point.
pub fn check_point(
    k: &mut LpvController,
    p: GridPoint,
    lyap: &nalgebra::DMatrix<f64>,
    km: &mut ControllerMatrices,
) -> Result<PointCheck, String> {
    let g = k.model().plant(p.d, p.rho2).map_err(|e| e.to_string())?;
    k.evaluate(p.d, p.rho2, km).map_err(|e| e.to_string())?;
    let cl = closed_loop(&g, km);
    let m = eq27_matrix(&cl, lyap, k.gamma());
    let e = max_eig_sym(&m);
    let sa = spectral_abscissa(&cl.a);
    Ok(PointCheck {
        point: p,
        eq27_max_eig: e,
        eq27_relative: e / m.norm(),
        spectral_abscissa: sa,
        hinf_below_gamma: sa < 0.0 && hinf_below(&cl, k.gamma()),
    })
}

/// Checks every point of `grid`; `progress` is called after each point.
pub fn check_grid(
    k: &mut LpvController,
    grid: &Grid,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<GridCheck, String> {
    let lyap = k.closed_loop_lyapunov();
    let mut km = ControllerMatrices::zeros();
    let pts = grid.points();
    let mut worst: Option<PointCheck> = None;
    let mut max_sa = f64::NEG_INFINITY;
    let mut all_stable = true;
    let mut all_below = true;
    let mut failures = Vec::new();
    for (i, p) in pts.iter().enumerate() {
        let c = check_point(k, *p, &lyap, &mut km)?;
        max_sa = max_sa.max(c.spectral_abscissa);
        all_stable &= c.spectral_abscissa < 0.0;
        all_below &= c.hinf_below_gamma;
        if !(c.eq27_max_eig < 0.0 && c.spectral_abscissa < 0.0 && c.hinf_below_gamma) {
            failures.push(*p);
        }
        if worst
            .as_ref()
            .map(|w| c.eq27_max_eig > w.eq27_max_eig)
            .unwrap_or(true)
        {
            worst = Some(c);
        }
        progress(i + 1, pts.len());
    }
    let worst = worst.ok_or("empty grid")?;
    let g = k
        .model()
        .plant(worst.point.d, worst.point.rho2)
        .map_err(|e| e.to_string())?;
    k.evaluate(worst.point.d, worst.point.rho2, &mut km)
        .map_err(|e| e.to_string())?;
    let hinf = hinf_norm(&closed_loop(&g, &km), 1e-6);
    Ok(GridCheck {
        points: pts.len(),
        worst_eq27: worst,
        max_spectral_abscissa: max_sa,
        all_stable,
        all_hinf_below_gamma: all_below,
        hinf_at_worst: hinf,
        failures,
    })
}

pub use crate::lpv::artifact::WorldFrameCheck;

/// The rotating frame's constant Lyapunov matrix `p` seen from the world at heading `th`:
/// `P_w = Theta P Theta'` and its rate `dP_w / dtheta_c = Theta (S~ P - P S~) Theta'`, with
/// `Theta` turning the plant's planar `pairs` (among its first `nx` states) by `th` and `S~`
/// their rotation generator (`dTheta / dtheta_c = Theta S~`); controller states do not turn.
pub fn world_certificate(
    p: &DMatrix<f64>,
    nx: usize,
    pairs: &[(usize, usize)],
    th: f64,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = p.nrows();
    let mut s_gen = DMatrix::zeros(n, n);
    for &(i, j) in pairs {
        s_gen[(i, j)] = -1.0;
        s_gen[(j, i)] = 1.0;
    }
    let mut theta = DMatrix::identity(n, n);
    theta
        .view_mut((0, 0), (nx, nx))
        .copy_from(&rotation(nx, pairs, th));
    let p_w = &theta * p * theta.transpose();
    let dp = &theta * (&s_gen * p - p * &s_gen) * theta.transpose();
    (p_w, dp)
}

/// The world-frame closed loop of the plant `g` with the rotating-frame controller `km` as it
/// runs (error turned by `r_in`, command by `r_out`), and its eq. (27) matrix with the
/// certificate `P_w` and its rate term `omega dP_w` ([`world_certificate`]) in the first block.
pub fn world_eq27(
    g: &crate::lpv::augmented::GenPlant,
    km: &ControllerMatrices,
    (r_in, r_out): (&DMatrix<f64>, &DMatrix<f64>),
    (p_w, dp): (&DMatrix<f64>, &DMatrix<f64>),
    omega: f64,
    gamma: f64,
) -> (super::analysis::ClosedLoop, DMatrix<f64>) {
    let kw = ControllerMatrices {
        ak: km.ak.clone(),
        bk: &km.bk * r_in,
        ck: r_out * &km.ck,
        dk: r_out * &km.dk * r_in,
    };
    let cl = closed_loop(g, &kw);
    let mut m = eq27_matrix(&cl, p_w, gamma);
    let n = p_w.nrows();
    let mut blk = m.view_mut((0, 0), (n, n));
    blk += dp * omega;
    (cl, m)
}

/// Verifies a rotating-frame design where it is used: in the WORLD frame, with the paper's
/// world-frame plant `G(theta_c, d)` (no rotation terms) and the controller as the FMU runs it,
/// `K_w = (A_K, B_K R(-theta_c), R(theta_c) C_K)(d, omega)` (see [`crate::lpv::rotating`]).
///
/// The certificate is `V = z' P_w(theta_c) z`, `P_w = Theta P Theta'`, `Theta = diag(T(theta_c),
/// I)`: the rotating frame's constant Lyapunov matrix seen from the world. Its rate is
/// `omega dP_w/dtheta_c`, so the world-frame analysis LMI at `(theta_c, d, omega)` is eq. (27)
/// with `A' P_w + P_w A + omega dP_w/dtheta_c` in its first block, checked at `headings`
/// headings spread over the circle, every `d` in `d_values` and every `omega` in `omegas`.
/// (In exact arithmetic this is a congruence of the rotating-frame eq. (27) at `(d, omega)`;
/// what it checks is everything the run time adds: which pairs turn, in which direction, and
/// that the world plant is the one the design assumed. The raw eigenvalues agree with the
/// rotating-frame ones only to the rounding of a matrix of norm 1e10, see
/// [`max_eig_sym_scaled`].) Frozen-loop stability and the H-infinity norm are checked at `omega = 0` (a frozen heading
/// does not turn) at every heading and `d`.
pub fn check_world_frame(
    k: &mut LpvController,
    headings: usize,
    d_values: &[f64],
    omegas: &[f64],
) -> Result<WorldFrameCheck, String> {
    if k.model().frame != Frame::Rotating {
        return Err("check_world_frame needs a rotating-frame design".into());
    }
    let mut world = k.model().clone();
    world.frame = Frame::World;
    let p = k.closed_loop_lyapunov();
    let mut km = ControllerMatrices::zeros();
    let mut out = WorldFrameCheck {
        headings,
        d_values: d_values.len(),
        omega_values: omegas.len(),
        worst_eq27: f64::NEG_INFINITY,
        worst_at: (0.0, 0.0, 0.0),
        worst_eq27_scaled: f64::NEG_INFINITY,
        worst_eq27_relative: f64::NEG_INFINITY,
        frozen_points: 0,
        max_spectral_abscissa: f64::NEG_INFINITY,
        all_hinf_below_gamma: true,
    };
    for h in 0..headings {
        let th = -std::f64::consts::PI + (h as f64 + 0.5) * std::f64::consts::TAU / headings as f64;
        let (p_w, dp) = world_certificate(&p, NX, rotation_pairs(None), th);
        let r_in = rotation(6, CLUSTER_PAIRS, -th);
        let r_out = rotation(6, ROBOT_PAIRS, th);
        for &d in d_values {
            let g = world.plant(d, th).map_err(|e| e.to_string())?;
            for &w in omegas {
                k.evaluate(d, w, &mut km).map_err(|e| e.to_string())?;
                let (cl, m) = world_eq27(&g, &km, (&r_in, &r_out), (&p_w, &dp), w, k.gamma());
                let e = max_eig_sym(&m);
                out.worst_eq27_scaled = out.worst_eq27_scaled.max(max_eig_sym_scaled(&m));
                out.worst_eq27_relative = out.worst_eq27_relative.max(e / m.norm());
                if e > out.worst_eq27 {
                    out.worst_eq27 = e;
                    out.worst_at = (th, d, w);
                }
                if w == 0.0 {
                    let sa = spectral_abscissa(&cl.a);
                    out.max_spectral_abscissa = out.max_spectral_abscissa.max(sa);
                    out.all_hinf_below_gamma &= sa < 0.0 && hinf_below(&cl, k.gamma());
                    out.frozen_points += 1;
                }
            }
        }
    }
    if out.frozen_points == 0 {
        return Err("check_world_frame: omegas must include 0 for the frozen-loop checks".into());
    }
    Ok(out)
}
