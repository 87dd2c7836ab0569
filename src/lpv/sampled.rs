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
//! (Van Loan's augmented exponential; balanced scaling-and-squaring Pade, [`crate::linalg::expm`]). It is stable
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
//!
//! When `K(rho)` was just re-evaluated, the first step with it does not form `Phi, Gamma`: it
//! applies the exponential to `[x_K; e]` directly ([`crate::linalg::expmv`], a Taylor series of about
//! twenty matrix-vector products, accurate to the unit roundoff like the Pade pair). With `rho`
//! moving every step, that is every step, and the pair would have served once. A second step
//! with the same matrices and `h` forms the pair and keeps it, so at fixed `rho` a step is two
//! matrix-vector products as before.

use super::augmented::Subsystem;
use super::controller::{ControllerMatrices, LpvController};
use crate::cluster::KinematicsError;
use crate::linalg::expm::Expm;
use crate::linalg::expmv::{ActionError, ZohAction};
use crate::linalg::kernels;
use nalgebra::{DMatrix, DVector};

/// Default scheduling tolerance (relative in `d`, radians in `theta_c`).
pub const DEFAULT_RHO_TOLERANCE: f64 = 1e-4;

/// Fills `aug` with Van Loan's augmented argument `[A h  B h; 0 0]` (column-major, bottom rows
/// zero) of `x' = A x + B u` over `h`.
pub fn augmented_argument(aug: &mut DMatrix<f64>, a: &DMatrix<f64>, b: &DMatrix<f64>, h: f64) {
    let (n, m) = (a.nrows(), b.ncols());
    let nm = n + m;
    assert_eq!(aug.shape(), (nm, nm), "augmented argument size");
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
}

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
    augmented_argument(aug, a, b, h);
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

/// One subsystem's sampled state and buffers; its `K(rho)` stays where the controller
/// evaluated it ([`LpvController::evaluate_parts_cached`]), in one place.
#[derive(Debug, Clone)]
struct Part {
    inputs: &'static [usize],
    /// `T_v' C_K` on this part's output channels with two zero rows below (`8 x n`): the part's
    /// share of `v_cmd` is `cv x`, each column two vector multiply-adds.
    cv: DMatrix<f64>,
    /// `T_v'` on this part's output channels with two zero rows below (`8 x m`).
    tv: DMatrix<f64>,
    phi: DMatrix<f64>,
    gam: DMatrix<f64>,
    x: DVector<f64>,
    xn: DVector<f64>,
    e: DVector<f64>,
    expm: Expm,
    aug: DMatrix<f64>,
    action: ZohAction,
    /// `h` at which this part's `Phi, Gamma` are valid (None: stale).
    zoh_h: Option<f64>,
    /// `h` of a step already taken by the exponential's action with the current matrices:
    /// a second step with them forms `Phi, Gamma` (None: none taken).
    acted_h: Option<f64>,
}

impl Part {
    /// The matrices changed: the discrete pair and the action's record are stale.
    fn invalidate(&mut self) {
        self.zoh_h = None;
        self.acted_h = None;
    }

    /// Forms `Phi, Gamma` of `k` over `h`.
    fn discretise(&mut self, k: &ControllerMatrices, h: f64) -> bool {
        let ok = zoh_with(
            &mut self.expm,
            &mut self.aug,
            &k.ak,
            &k.bk,
            h,
            &mut self.phi,
            &mut self.gam,
        );
        self.zoh_h = ok.then_some(h);
        ok
    }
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
    evaluations: u64,
    discretisations: u64,
    actions: u64,
    /// The last [`Self::output`], while neither the state nor `C_K` changed: with `D_K = 0`
    /// the command does not depend on the error, so the output refreshed for new inputs at an
    /// unchanged `rho` is the one written after the step.
    output_cache: std::cell::Cell<Option<[f64; 6]>>,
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
                    cv: DMatrix::zeros(8, n),
                    tv: DMatrix::from_fn(8, m, |r, ii| {
                        if r < 6 {
                            ctrl.robot_transform()[(outputs[ii], r)]
                        } else {
                            0.0
                        }
                    }),
                    phi: DMatrix::zeros(n, n),
                    gam: DMatrix::zeros(n, m),
                    x: DVector::zeros(n),
                    xn: DVector::zeros(n),
                    e: DVector::zeros(m),
                    expm: Expm::with_zero_rows(n + m, n),
                    aug: DMatrix::zeros(n + m, n + m),
                    action: ZohAction::new(n, m),
                    zoh_h: None,
                    acted_h: None,
                }
            })
            .collect();
        SampledLpv {
            ctrl,
            parts,
            tolerance,
            rho_k: None,
            evaluations: 0,
            discretisations: 0,
            actions: 0,
            output_cache: std::cell::Cell::new(None),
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
        self.output_cache.set(None);
        Ok(())
    }

    /// Forgets the scheduled `rho`: the next [`Self::schedule`] evaluates `K(rho)` as a fresh
    /// controller would (the evaluation is a function of `rho` alone, so the numbers are the
    /// same), without rebuilding the controller from its artifact.
    pub fn forget_schedule(&mut self) {
        self.rho_k = None;
    }

    /// What decides the next steps besides the state, for an FMU state that is restored in
    /// another instance: the scheduled `rho` (NaN, NaN if none) and, per part, the `h` of the
    /// step already taken with its current matrices (NaN if none; a second step at that `h`
    /// forms the discrete pair). `2 + parts` values.
    pub fn memory(&self) -> Vec<f64> {
        let (d, r) = self.rho_k.unwrap_or((f64::NAN, f64::NAN));
        let mut m = vec![d, r];
        m.extend(
            self.parts
                .iter()
                .map(|p| p.zoh_h.or(p.acted_h).unwrap_or(f64::NAN)),
        );
        m
    }

    /// Takes back [`Self::memory`]: `K` evaluated at the saved `rho` and each part's step
    /// record, so that the run continues as the saved one would, bit for bit (a part whose
    /// pair was formed forms it again at its next step).
    pub fn set_memory(&mut self, m: &[f64]) -> Result<(), SampledError> {
        if m.len() != 2 + self.parts.len() {
            return Err(SampledError::NotFinite(format!(
                "controller schedule memory has {} values, got {}",
                2 + self.parts.len(),
                m.len()
            )));
        }
        self.rho_k = None;
        if m[0].is_finite() && m[1].is_finite() {
            self.schedule(m[0], m[1])?;
        } else if !(m[0].is_nan() && m[1].is_nan()) {
            return Err(SampledError::NotFinite(format!(
                "scheduled rho ({}, {}) must be finite or both NaN",
                m[0], m[1]
            )));
        }
        for (p, &h) in self.parts.iter_mut().zip(&m[2..]) {
            p.zoh_h = None;
            p.acted_h = if h.is_finite() && h > 0.0 {
                Some(h)
            } else {
                None
            };
        }
        self.output_cache.set(None);
        Ok(())
    }

    /// The relative change of `rho` below which `K` is kept. The schedule stays: at
    /// initialisation `set_state` forgets it; after an FMU-state restore it is the saved one
    /// ([`Self::set_memory`]), which forgetting here undid (the next step then re-evaluated `K` at
    /// the measured `rho`, and a restored run left the run it continues).
    pub fn set_tolerance(&mut self, tolerance: f64) {
        self.tolerance = tolerance;
    }

    /// How many times `K(rho)` was evaluated, how many subsystem exponentials were formed
    /// (`Phi, Gamma`), and how many subsystem steps were taken by the exponential's action.
    pub fn counts(&self) -> (u64, u64, u64) {
        (self.evaluations, self.discretisations, self.actions)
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
        let (mats, changed) = (self.ctrl.evaluate_parts_cached(), self.ctrl.last_changed());
        for ((p, k), &ch) in self.parts.iter_mut().zip(mats).zip(changed) {
            if ch {
                let m = k.ck.nrows();
                p.cv.fill(0.0);
                kernels::mul_add(
                    p.cv.as_mut_slice(),
                    1.0,
                    p.tv.as_slice(),
                    k.ck.as_slice(),
                    8,
                    m,
                );
                p.invalidate();
                self.output_cache.set(None);
            }
        }
        self.rho_k = Some((d, rho2));
        self.evaluations += 1;
        Ok(true)
    }

    /// `v_cmd = T_v' C_K x_K` (`D_K = 0`) at the scheduled `rho`.
    pub fn output(&self, v_cmd: &mut [f64; 6]) {
        if let Some(v) = self.output_cache.get() {
            *v_cmd = v;
            return;
        }
        let [p1, p2] = &self.parts[..] else {
            unreachable!("LpvController::new makes the centre and shape parts")
        };
        let mut v = [0.0; 8];
        kernels::mat_vec2(
            &mut v,
            p1.cv.as_slice(),
            p1.x.as_slice(),
            p2.cv.as_slice(),
            p2.x.as_slice(),
        );
        v_cmd.copy_from_slice(&v[..6]);
        self.output_cache.set(Some(*v_cmd));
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
        // Per part: the formed pair when it is valid for h; else, on the first step with these
        // matrices, the exponential's action on [x; e] (the pair would serve this one step when
        // rho moves every step); on the second, the pair is formed and kept.
        let mats = self.ctrl.evaluate_parts_cached();
        for (p, k) in self.parts.iter_mut().zip(mats) {
            for (ii, &ch) in p.inputs.iter().enumerate() {
                p.e[ii] = e[ch];
            }
            if p.zoh_h != Some(h) && p.acted_h != Some(h) {
                augmented_argument(&mut p.aug, &k.ak, &k.bk, h);
                match p
                    .action
                    .apply(&p.aug, p.x.as_slice(), p.e.as_slice(), p.xn.as_mut_slice())
                {
                    Ok(()) => {
                        p.acted_h = Some(h);
                        self.actions += 1;
                        continue;
                    }
                    Err(ActionError::TooCostly { .. }) => {}
                    Err(ActionError::NotFinite) => {
                        return Err(SampledError::NotFinite(format!(
                            "the discretisation over h = {h} s is not finite"
                        )));
                    }
                    Err(ActionError::ResultNotFinite) => {
                        return Err(SampledError::NotFinite(
                            "the controller state left the finite range".into(),
                        ));
                    }
                }
            }
            if p.zoh_h != Some(h) {
                if !p.discretise(k, h) {
                    return Err(SampledError::NotFinite(format!(
                        "the discretisation over h = {h} s is not finite"
                    )));
                }
                self.discretisations += 1;
            }
            kernels::mat_vec2(
                p.xn.as_mut_slice(),
                p.phi.as_slice(),
                p.x.as_slice(),
                p.gam.as_slice(),
                p.e.as_slice(),
            );
        }
        if self
            .parts
            .iter()
            .any(|p| !p.xn.as_slice().iter().all(|v| v.is_finite()))
        {
            return Err(SampledError::NotFinite(
                "the controller state left the finite range".into(),
            ));
        }
        for p in &mut self.parts {
            std::mem::swap(&mut p.x, &mut p.xn);
        }
        self.output_cache.set(None);
        Ok(())
    }

    /// Back-calculation ([`super::antiwindup`]): moves the state by `gain C_K^+ du~` per part,
    /// `du~ = T_v du` the difference between the applied and the controller's robot-space command
    /// (in the controller's coordinates) on the part's channels, `C_K^+ = C_K' (C_K C_K')^-1`
    /// the least-norm inverse of its output map at the scheduled `rho`: the command moves by
    /// `gain du`. A part whose `C_K C_K'` is singular is left alone.
    pub fn back_calculate(&mut self, du: &[f64; 6], gain: f64) {
        let tv = self.ctrl.robot_transform();
        let mut dt = [0.0; 6];
        for (r, x) in dt.iter_mut().enumerate() {
            *x = (0..6).map(|k| tv[(r, k)] * du[k]).sum();
        }
        let subs: Vec<_> = self.ctrl.subsystems().collect();
        let mats = self.ctrl.evaluate_parts_cached();
        for ((p, k), sub) in self.parts.iter_mut().zip(mats).zip(subs) {
            let chans = sub.channels().1;
            let dp = DVector::from_iterator(chans.len(), chans.iter().map(|&c| dt[c]));
            let cct = &k.ck * k.ck.transpose();
            if let Some(y) = cct.lu().solve(&dp) {
                let dx = k.ck.transpose() * y * gain;
                if dx.iter().all(|v| v.is_finite()) {
                    p.x += dx;
                }
            }
        }
        self.output_cache.set(None);
    }

    /// Takes back the last [`Self::step`] (the previous state is kept until the next step).
    pub fn undo_step(&mut self) {
        for p in &mut self.parts {
            std::mem::swap(&mut p.x, &mut p.xn);
        }
        self.output_cache.set(None);
    }
}
