//! The LPV controller `K(rho)` (eq. 25) advanced over communication steps: exact zero-order-hold
//! discretisation with `rho` and the error `e` held over the step.
//!
//! Over a step of length `h`, with `rho` and `e` constant, `x_K' = A_K x_K + B_K e` is solved
//! exactly by
//!
//! ```text
//! x_K(t+h) = Phi x_K(t) + Gamma e,     [Phi Gamma; 0 I] = exp([A_K B_K; 0 0] h)
//! ```
//!
//! (Van Loan's augmented exponential; balanced scaling-and-squaring Pade, [`super::expm`]). It is stable
//! and accurate for any `h`, also far beyond the controller's fastest time constant (about
//! 1.4 ms for the paper's designs): the discrete poles are `exp(lambda h)`.
//!
//! `K(rho)` is re-evaluated (and the exponential recomputed) only when `rho` moves more than
//! `tolerance` from the value the matrices were computed at (`|d - d_K| > tol d_K`,
//! `|theta_c - theta_K| > tol` rad), or when `h` changes. This loses nothing of the guarantee:
//! the constant-Lyapunov certificate (eq. 27 with one `P`) holds for ANY trajectory of `rho`
//! inside the box, however fast it varies, so a controller scheduled on a piecewise-constant
//! `rho` within `tol` of the measured one is itself covered; it only differs from the exactly
//! scheduled one by O(tol).
//!
//! Each decoupled subsystem (see [`super::augmented::robot_transform`]) is discretised on its own:
//! two exponentials of 10 x 10 and 20 x 20 instead of one of 30 x 30.

use super::augmented::Subsystem;
use super::controller::LpvController;
use super::expm::Expm;
use crate::cluster::KinematicsError;
use nalgebra::{DMatrix, DVector};

/// Default scheduling tolerance (relative in `d`, radians in `theta_c`).
pub const DEFAULT_RHO_TOLERANCE: f64 = 1e-4;

/// The exact zero-order-hold pair of `x' = A x + B u` over `h`, into `phi`, `gam`, using the
/// workspace `ex` (from [`Expm::with_zero_rows`]`(n + m, n)`) and `aug`. `false` if the exponential is not finite.
pub fn zoh_with(
    ex: &mut Expm,
    aug: &mut DMatrix<f64>,
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    h: f64,
    phi: &mut DMatrix<f64>,
    gam: &mut DMatrix<f64>,
) -> bool {
    let (n, m) = (a.nrows(), b.ncols());
    let nm = n + m;
    // column-major: [A h; 0] then [B h; 0], bottom rows zero
    let (dst, src_a, src_b) = (aug.as_mut_slice(), a.as_slice(), b.as_slice());
    for (j, col) in dst.chunks_exact_mut(nm).enumerate() {
        let src = if j < n {
            &src_a[j * n..(j + 1) * n]
        } else {
            &src_b[(j - n) * n..(j - n + 1) * n]
        };
        for (d, x) in col[..n].iter_mut().zip(src) {
            *d = x * h;
        }
        col[n..].fill(0.0);
    }
    match ex.compute(aug) {
        Some(e) => {
            phi.copy_from(&e.view((0, 0), (n, n)));
            gam.copy_from(&e.view((0, n), (n, m)));
            phi.iter().chain(gam.iter()).all(|x| x.is_finite())
        }
        None => false,
    }
}

/// [`zoh_with`] with fresh buffers.
pub fn zoh(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    h: f64,
    phi: &mut DMatrix<f64>,
    gam: &mut DMatrix<f64>,
) -> bool {
    let nm = a.nrows() + b.ncols();
    zoh_with(
        &mut Expm::with_zero_rows(nm, a.nrows()),
        &mut DMatrix::zeros(nm, nm),
        a,
        b,
        h,
        phi,
        gam,
    )
}

#[derive(Debug, Clone)]
struct Part {
    inputs: &'static [usize],
    outputs: &'static [usize],
    ak: DMatrix<f64>,
    bk: DMatrix<f64>,
    ck: DMatrix<f64>,
    phi: DMatrix<f64>,
    gam: DMatrix<f64>,
    x: DVector<f64>,
    xn: DVector<f64>,
    e: DVector<f64>,
    expm: Expm,
    aug: DMatrix<f64>,
    /// `h` at which this part's `Phi, Gamma` are valid (None: stale).
    zoh_h: Option<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum SampledError {
    /// `K(rho)` cannot be evaluated (e.g. `d` below the kinematic limit).
    Schedule(KinematicsError),
    /// Non-finite step, error or state.
    NotFinite(String),
}

impl std::fmt::Display for SampledError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SampledError::Schedule(e) => write!(f, "K(rho) cannot be evaluated: {e}"),
            SampledError::NotFinite(s) => f.write_str(s),
        }
    }
}

/// The LPV controller with its state, advanced by exact ZOH steps. Controller state order:
/// `[centre (8); shape (16)]`, in the subsystems' scaled coordinates.
#[derive(Debug, Clone)]
pub struct SampledLpv {
    ctrl: LpvController,
    parts: Vec<Part>,
    tolerance: f64,
    /// `rho` at which the matrices are evaluated.
    rho_k: Option<(f64, f64)>,
    /// `h` at which `Phi, Gamma` are valid for `rho_k` (None: stale).
    zoh_h: Option<f64>,
    evaluations: u64,
    discretisations: u64,
}

impl SampledLpv {
    pub fn new(ctrl: LpvController, tolerance: f64) -> Self {
        let subs: Vec<Subsystem> = ctrl.subsystems().collect();
        let parts = subs
            .into_iter()
            .map(|sub| {
                let m = sub.size();
                let n = 4 * m;
                let (inputs, outputs) = sub.channels();
                Part {
                    inputs,
                    outputs,
                    ak: DMatrix::zeros(n, n),
                    bk: DMatrix::zeros(n, m),
                    ck: DMatrix::zeros(m, n),
                    phi: DMatrix::zeros(n, n),
                    gam: DMatrix::zeros(n, m),
                    x: DVector::zeros(n),
                    xn: DVector::zeros(n),
                    e: DVector::zeros(m),
                    expm: Expm::with_zero_rows(n + m, n),
                    aug: DMatrix::zeros(n + m, n + m),
                    zoh_h: None,
                }
            })
            .collect();
        SampledLpv {
            ctrl,
            parts,
            tolerance,
            rho_k: None,
            zoh_h: None,
            evaluations: 0,
            discretisations: 0,
        }
    }

    pub fn controller(&self) -> &LpvController {
        &self.ctrl
    }

    /// Number of controller states (24).
    pub fn n_states(&self) -> usize {
        self.parts.iter().map(|p| p.x.len()).sum()
    }

    pub fn state(&self) -> Vec<f64> {
        self.parts
            .iter()
            .flat_map(|p| p.x.iter().copied())
            .collect()
    }

    pub fn set_state(&mut self, x: &[f64]) -> Result<(), String> {
        if x.len() != self.n_states() {
            return Err(format!(
                "controller state has {} values, got {}",
                self.n_states(),
                x.len()
            ));
        }
        if let Some(v) = x.iter().find(|v| !v.is_finite()) {
            return Err(format!("controller state value {v} is not finite"));
        }
        let mut off = 0;
        for p in &mut self.parts {
            let n = p.x.len();
            p.x.as_mut_slice().copy_from_slice(&x[off..off + n]);
            off += n;
        }
        Ok(())
    }

    /// Forgets the scheduled `rho`: the next [`Self::schedule`] evaluates `K(rho)` as a fresh
    /// controller would (the evaluation is a function of `rho` alone, so the numbers are the
    /// same), without rebuilding the controller from its artifact.
    pub fn forget_schedule(&mut self) {
        self.rho_k = None;
        self.zoh_h = None;
    }

    /// The relative change of `rho` below which `K` is kept.
    pub fn set_tolerance(&mut self, tolerance: f64) {
        self.tolerance = tolerance;
        self.forget_schedule();
    }

    /// How many times `K(rho)` was evaluated and how many subsystem exponentials were computed.
    pub fn counts(&self) -> (u64, u64) {
        (self.evaluations, self.discretisations)
    }

    /// Schedules on `rho = (d, rho2)`: `(d, theta_c)`, or `(d, omega)` for a rotating-frame design (the
    /// caller keeps it inside the design box): re-evaluates `K(rho)` if `rho` moved beyond the
    /// tolerance. Returns whether it did.
    pub fn schedule(&mut self, d: f64, rho2: f64) -> Result<bool, SampledError> {
        if let Some((dk, tk)) = self.rho_k {
            let drho2 = if self.ctrl.model().frame == super::augmented::Frame::Rotating {
                (rho2 - tk).abs() // a rate, not an angle
            } else {
                crate::cluster::wrap_angle(rho2 - tk).abs()
            };
            if (d - dk).abs() <= self.tolerance * dk && drho2 <= self.tolerance {
                return Ok(false);
            }
        }
        self.ctrl
            .evaluate_parts(d, rho2)
            .map_err(SampledError::Schedule)?;
        let changed = self.ctrl.last_changed().to_vec();
        let mats = self.ctrl.evaluate_parts_cached();
        for ((p, k), ch) in self.parts.iter_mut().zip(mats).zip(changed) {
            if ch {
                p.ak.copy_from(&k.ak);
                p.bk.copy_from(&k.bk);
                p.ck.copy_from(&k.ck);
                p.zoh_h = None;
            }
        }
        self.rho_k = Some((d, rho2));
        self.zoh_h = None;
        self.evaluations += 1;
        Ok(true)
    }

    /// `v_cmd = T_v' C_K x_K` (`D_K = 0`) at the scheduled `rho`.
    pub fn output(&self, v_cmd: &mut [f64; 6]) {
        let mut u = [0.0; 6];
        for p in &self.parts {
            for (ii, &ch) in p.outputs.iter().enumerate() {
                u[ch] = (0..p.x.len()).map(|j| p.ck[(ii, j)] * p.x[j]).sum();
            }
        }
        let t = self.ctrl.robot_transform();
        for (r, v) in v_cmd.iter_mut().enumerate() {
            *v = (0..6).map(|k| t[(k, r)] * u[k]).sum();
        }
    }

    /// Advances the state over `h` with the error `e` (cluster space, wrapped) held.
    /// [`Self::schedule`] must have been called.
    pub fn step(&mut self, e: &[f64; 6], h: f64) -> Result<(), SampledError> {
        if self.rho_k.is_none() {
            return Err(SampledError::NotFinite(
                "step before the controller was scheduled".into(),
            ));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(SampledError::NotFinite(format!(
                "step size {h} must be positive and finite"
            )));
        }
        if let Some(v) = e.iter().find(|v| !v.is_finite()) {
            return Err(SampledError::NotFinite(format!(
                "tracking error {v} is not finite"
            )));
        }
        if self.zoh_h != Some(h) {
            for p in &mut self.parts {
                if p.zoh_h != Some(h) {
                    if !zoh_with(
                        &mut p.expm,
                        &mut p.aug,
                        &p.ak,
                        &p.bk,
                        h,
                        &mut p.phi,
                        &mut p.gam,
                    ) {
                        p.zoh_h = None;
                        self.zoh_h = None;
                        return Err(SampledError::NotFinite(format!(
                            "the discretisation over h = {h} s is not finite"
                        )));
                    }
                    p.zoh_h = Some(h);
                    self.discretisations += 1;
                }
            }
            self.zoh_h = Some(h);
        }
        for p in &mut self.parts {
            for (ii, &ch) in p.inputs.iter().enumerate() {
                p.e[ii] = e[ch];
            }
            p.xn.gemv(1.0, &p.phi, &p.x, 0.0);
            p.xn.gemv(1.0, &p.gam, &p.e, 1.0);
        }
        if self
            .parts
            .iter()
            .any(|p| !p.xn.iter().all(|v| v.is_finite()))
        {
            return Err(SampledError::NotFinite(
                "the controller state left the finite range".into(),
            ));
        }
        for p in &mut self.parts {
            std::mem::swap(&mut p.x, &mut p.xn);
        }
        Ok(())
    }

    /// Takes back the last [`Self::step`] (the previous state is kept until the next step).
    pub fn undo_step(&mut self) {
        for p in &mut self.parts {
            std::mem::swap(&mut p.x, &mut p.xn);
        }
    }
}
