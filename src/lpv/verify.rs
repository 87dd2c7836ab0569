//! Independent verification of a synthesised controller (printed by `synth`, used by tests):
//! at every point of a grid, the frozen-`rho` closed loop `F_l(G(rho), K(rho))` in the paper's
//! coordinates must satisfy eq. (27) with the constant Lyapunov matrix, be stable, and have an
//! H-infinity norm below gamma (Hamiltonian test). Nothing here calls the SDP solver.

use super::analysis::{closed_loop, eq27_matrix, hinf_below, hinf_norm, max_eig_sym, spectral_abscissa};
use super::controller::{ControllerMatrices, LpvController};
use super::grid::{Grid, GridPoint};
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
        self.worst_eq27.eq27_max_eig < 0.0 && self.all_stable && self.all_hinf_below_gamma && self.failures.is_empty()
    }
}

/// Checks one frozen point.
pub fn check_point(k: &mut LpvController, p: GridPoint, lyap: &nalgebra::DMatrix<f64>, km: &mut ControllerMatrices) -> Result<PointCheck, String> {
    let g = k.model().plant(p.d, p.theta_c).map_err(|e| e.to_string())?;
    k.evaluate(p.d, p.theta_c, km).map_err(|e| e.to_string())?;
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
pub fn check_grid(k: &mut LpvController, grid: &Grid, progress: &mut dyn FnMut(usize, usize)) -> Result<GridCheck, String> {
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
        if worst.as_ref().map(|w| c.eq27_max_eig > w.eq27_max_eig).unwrap_or(true) {
            worst = Some(c);
        }
        progress(i + 1, pts.len());
    }
    let worst = worst.ok_or("empty grid")?;
    let g = k.model().plant(worst.point.d, worst.point.theta_c).map_err(|e| e.to_string())?;
    k.evaluate(worst.point.d, worst.point.theta_c, &mut km).map_err(|e| e.to_string())?;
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
