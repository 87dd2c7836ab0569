//! The model-recovery anti-windup compensator ([`crate::lpv::antiwindup`]) designed by LMIs on
//! the controller's grid, with the same solver, and checked independently of it.
//!
//! **The deviation plant.** In the controller's coordinates (for a rotating-frame design turning
//! with the cluster; the robot channels through `T_v`), the deviation `z = [z_c; z_v]` of the
//! plant from the unconstrained loop obeys `z' = A(rho) z + B du~` with
//!
//! ```text
//! A(rho) = [0  J(d, theta) T_v'; 0  -K I] (- omega S on the planar pairs),   B = [0; K I]
//! ```
//!
//! the design model's plant part (eq. 18) without its weights: the cluster kinematics and the
//! inner loop `K/(s + K)`. The compensator feeds back `du~ = K_aw z` before the allocation.
//!
//! **The saturation.** The rovers' speed limits make a box `F` of robot commands; inside it lies
//! the ball `|u|_M <= 1` of the metric `M = diag(1/v_max^2)` (per rover `v_x, v_y` against the
//! translation limit, `omega` against the rotation limit; in the `T_v` coordinates the same
//! diagonal, since `T_v` mixes only like channels of the two rovers). A saturation that keeps the
//! direction of the command (`u -> a u`, `a` in `(0, 1]` the largest with `a u` in `F`) then
//! satisfies, with `phi = u - a u`, the **generalised sector condition**
//! `phi' M (w - a u) <= 0` for every `w` in that ball (if `a < 1`, `a u` is on the boundary of
//! `F`, so `|a u|_M >= 1 >= |w|_M` and `u' M w <= a |u|_M^2`). With `w = (K_aw - G) z` this is
//! `phi' M (phi - G z) <= 0` wherever `|(K_aw - G) z|_M <= 1` (Gomes da Silva & Tarbouriech,
//! "Antiwindup design with guaranteed regions of stability: an LMI-based approach", IEEE TAC
//! 50(1), 2005, with the scalar multiplier `s M` of a direction-preserving saturation instead of
//! their diagonal one of a componentwise one).
//!
//! **The LMIs** (in `W = P^-1`, `Y = K_aw W`, `Z = G W`, `tau = 1/s`, `T = tau M^-1`), at every
//! grid point, with one `W`:
//!
//! ```text
//! [ A W + W A' + B Y + Y'B' + 2 alpha W    -B T + Z' ]
//! [ *                                      -2 T      ]  < 0,
//! [ M^-1   Y - Z ]
//! [ *      W     ]  >= 0,          W >= t [I; 0] [I; 0]'
//! ```
//!
//! maximising `t`: `V = z' P z` falls at least at the rate `2 alpha V` along every trajectory
//! inside `E = {z' P z <= 1}` whatever `rho` does in the box (one `P`), so every deviation in `E`
//! returns to zero, and `E` holds every cluster deviation of norm `sqrt(t)` with zero velocity
//! deviation. Proved for the recovery with the controller's own command inside the limits (after
//! a reference step, once the unconstrained loop has settled) and a direction-preserving
//! saturation; with the unconstrained command at a fraction `l` of the limits, the same holds on
//! `E` scaled by `1 - l`.

use super::lmi_sdp::{FullVar, Lmi, LmiProblem, LmiSolution, SymVar};
use crate::lpv::analysis::{max_eig_sym, spectral_abscissa};
use crate::lpv::artifact::{AntiWindupCheck, AntiWindupData, LimitsData};
use crate::lpv::augmented::{transformed_jacobian, DesignModel, Frame};
use crate::lpv::grid::Grid;
use clarabel::solver::SolverStatus;
use nalgebra::DMatrix;

/// Rotating planar pairs of `z`: the cluster centre, the mean and the relative planar velocity.
const Z_PAIRS: [(usize, usize); 3] = [(0, 1), (6, 7), (8, 9)];

/// `(A, B)` of the deviation plant at `rho = (d, rho2)`.
pub fn deviation_plant(
    model: &DesignModel,
    d: f64,
    rho2: f64,
) -> Result<(DMatrix<f64>, DMatrix<f64>), String> {
    let rotating = model.frame == Frame::Rotating;
    let jt =
        transformed_jacobian(d, if rotating { 0.0 } else { rho2 }).map_err(|e| e.to_string())?;
    let k = model.k;
    let mut a = DMatrix::zeros(12, 12);
    let mut b = DMatrix::zeros(12, 6);
    for r in 0..6 {
        for c in 0..6 {
            a[(r, 6 + c)] = jt[(r, c)];
        }
        a[(6 + r, 6 + r)] = -k;
        b[(6 + r, r)] = k;
    }
    if rotating {
        for (i, j) in Z_PAIRS {
            a[(i, j)] += rho2;
            a[(j, i)] -= rho2;
        }
    }
    Ok((a, b))
}

/// The saturation's metric `M` in the `T_v` coordinates: `1/v_max^2` per channel.
pub fn metric(l: &LimitsData) -> DMatrix<f64> {
    let (t, r) = (
        1.0 / (l.v_max_translation * l.v_max_translation),
        1.0 / (l.v_max_rotation * l.v_max_rotation),
    );
    DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![t, t, t, t, r, r]))
}

/// Why no compensator was designed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AwError {
    #[error("[limits]: {0}")]
    Limits(String),
    #[error("the anti-windup LMIs: Clarabel stopped with {status:?} ({detail})")]
    Solver {
        status: SolverStatus,
        detail: String,
    },
    #[error("the anti-windup LMIs have no solution at decay rate {decay_rate} 1/s: lower anti_windup.decay_rate")]
    Infeasible { decay_rate: f64 },
    #[error("{0}")]
    Model(String),
}

/// The margin every strict LMI is posed with.
const EPS: f64 = 1e-5;

/// The region is kept within deviations of this size in every direction (m or rad): a bound
/// on `W` that keeps it, and the certificate's check, well conditioned (the directions that do
/// not limit the region would otherwise grow to wherever the solver stops).
const REGION_CAP: f64 = 20.0;

/// The deviation loop's poles stay within this many times the inner loop's bandwidth `K`.
pub const FASTEST_RATE: f64 = 2.0;

/// The decay rate guaranteed on the whole region, with the saturation active (1/s): recovery,
/// not speed (at the limits the deviation shrinks no faster than the rovers can drive).
pub const SATURATED_RATE: f64 = 0.05;

/// Which cluster deviation the region is made large for: `d` (the formation's separation, what a
/// reference step of it leaves behind).
const REGION_DIRECTION: usize = 3;

/// Designs the compensator for the controller's grid and the rovers' speed limits: the LMIs
/// of the module's head at every distinct deviation plant of the grid, the region `E` made as
/// large as they allow along `d`.
pub fn synthesize(
    model: &DesignModel,
    grid: &Grid,
    limits: &LimitsData,
    decay_rate: f64,
) -> Result<AntiWindupData, AwError> {
    check_limits(limits, decay_rate)?;
    let m = metric(limits);
    let m_inv = m.clone().try_inverse().expect("a positive diagonal");
    let mut p = LmiProblem::default();
    let v = AwVars {
        w: p.symmetric(12),
        y: p.full(6, 12),
        z: p.full(6, 12),
        tau: p.scalar(),
        t: p.scalar(),
    };
    for (a, b) in &deviation_plants(model, grid)? {
        p.add(decay_lmi(a, b, &v, decay_rate));
        p.add(speed_lmi(a, b, &v, FASTEST_RATE * model.k));
        p.add(sector_lmi(a, b, &v, &m_inv));
    }
    p.add(reach_lmi(&v, &m_inv));
    for l in region_lmis(&v) {
        p.add(l);
    }
    let sol = maximise_region(&p, &v, decay_rate)?;
    compensator(&sol, &v, limits, decay_rate)
}

/// The compensator needs both speed limits and a decay rate `>= 0`.
fn check_limits(limits: &LimitsData, decay_rate: f64) -> Result<(), AwError> {
    if !(limits.v_max_translation > 0.0 && limits.v_max_rotation > 0.0) {
        return Err(AwError::Limits(format!(
            "the compensator needs both speed limits: v_max_translation = {} m/s and v_max_rotation = {} rad/s must be > 0",
            limits.v_max_translation, limits.v_max_rotation
        )));
    }
    if !(decay_rate.is_finite() && decay_rate >= 0.0) {
        return Err(AwError::Limits(format!(
            "anti_windup.decay_rate = {decay_rate} must be finite and >= 0 (1/s)"
        )));
    }
    Ok(())
}

/// The decision variables: `W = P^-1`, `Y = K_aw W`, `Z = G W`, `tau = 1/s` and the region's
/// size `t`.
struct AwVars {
    w: SymVar,
    y: FullVar,
    z: FullVar,
    tau: usize,
    t: usize,
}

/// The deviation plants of the grid's points, each distinct one once.
fn deviation_plants(model: &DesignModel, grid: &Grid) -> Result<Vec<Plant>, AwError> {
    let mut plants = Vec::new();
    for pt in grid.points() {
        let ab = deviation_plant(model, pt.d, pt.rho2).map_err(AwError::Model)?;
        if !plants.contains(&ab) {
            plants.push(ab);
        }
    }
    Ok(plants)
}

/// `(A, B)` of a deviation plant.
type Plant = (DMatrix<f64>, DMatrix<f64>);

/// `A E + E A' + 2 rate E` for a basis element `E` of `W`.
fn lyapunov_term(a: &DMatrix<f64>, e: &DMatrix<f64>, rate: f64) -> DMatrix<f64> {
    a * e + e * a.transpose() + e * (2.0 * rate)
}

/// `B Y + Y'B'` for the basis element `Y = e_r e_c'`.
fn input_term(b: &DMatrix<f64>, r: usize, c: usize) -> DMatrix<f64> {
    let mut by = DMatrix::zeros(12, 12);
    for i in 0..12 {
        by[(i, c)] += b[(i, r)];
    }
    &by + by.transpose()
}

/// The linear deviation loop decays at `rate`:
/// `-(A W + W A' + B Y + Y'B' + 2 rate W) >= eps I`.
fn decay_lmi(a: &DMatrix<f64>, b: &DMatrix<f64>, v: &AwVars, rate: f64) -> Lmi {
    let mut lin = Lmi::new(12);
    lin.constant = -DMatrix::identity(12, 12) * EPS;
    for (k, i, j) in v.w.basis() {
        lin.term(k, -lyapunov_term(a, &v.w.element(i, j), rate));
    }
    for (k, r, c) in v.y.basis() {
        lin.term(k, -input_term(b, r, c));
    }
    lin
}

/// And no faster than `sigma` (FASTEST_RATE times the inner loop):
/// `A W + W A' + B Y + Y'B' + 2 sigma W >= 0` (Chilali & Gahinet's half-plane region, IEEE TAC
/// 41(3), 1996, with the same W). The compensator runs sampled, its command held over each
/// step: an unbounded velocity gain makes that discrete loop chatter between the limits
/// (measured: a gain from the region objective alone did, at h = 1 ms).
fn speed_lmi(a: &DMatrix<f64>, b: &DMatrix<f64>, v: &AwVars, sigma: f64) -> Lmi {
    let mut slow = Lmi::new(12);
    for (k, i, j) in v.w.basis() {
        slow.term(k, lyapunov_term(a, &v.w.element(i, j), sigma));
    }
    for (k, r, c) in v.y.basis() {
        slow.term(k, input_term(b, r, c));
    }
    slow
}

/// The generalised sector condition at the saturated rate:
/// `-[M11 M12; M21 M22] - eps I >= 0` with `M11 = A W + W A' + B Y + Y'B' + 2 alpha W`,
/// `M12 = -B T + Z'`, `M22 = -2 T`, `T = tau M^-1`.
fn sector_lmi(a: &DMatrix<f64>, b: &DMatrix<f64>, v: &AwVars, m_inv: &DMatrix<f64>) -> Lmi {
    let mut l = Lmi::new(18);
    l.constant = -DMatrix::identity(18, 18) * EPS;
    for (k, i, j) in v.w.basis() {
        let m11 = lyapunov_term(a, &v.w.element(i, j), SATURATED_RATE);
        let mut f = DMatrix::zeros(18, 18);
        f.view_mut((0, 0), (12, 12)).copy_from(&(-m11));
        l.term(k, f);
    }
    for (k, r, c) in v.y.basis() {
        // B Y + Y'B' with Y = e_r e_c'
        let mut f = DMatrix::zeros(18, 18);
        f.view_mut((0, 0), (12, 12))
            .copy_from(&(-input_term(b, r, c)));
        l.term(k, f);
    }
    for (k, r, c) in v.z.basis() {
        // M12 = Z' + ...: Z' has a 1 at (c, r)
        let mut f = DMatrix::zeros(18, 18);
        f[(c, 12 + r)] = -1.0;
        f[(12 + r, c)] = -1.0;
        l.term(k, f);
    }
    // tau: M12 = -B tau M^-1, M22 = -2 tau M^-1
    let bm = b * m_inv;
    let mut f = DMatrix::zeros(18, 18);
    f.view_mut((0, 12), (12, 6)).copy_from(&bm);
    f.view_mut((12, 0), (6, 12)).copy_from(&bm.transpose());
    f.view_mut((12, 12), (6, 6)).copy_from(&(m_inv * 2.0));
    l.term(v.tau, f);
    l
}

/// The region inside the sector's reach: `[M^-1, Y - Z; (Y - Z)', W] >= 0`.
fn reach_lmi(v: &AwVars, m_inv: &DMatrix<f64>) -> Lmi {
    let mut reach = Lmi::new(18);
    reach.constant.view_mut((0, 0), (6, 6)).copy_from(m_inv);
    for (k, i, j) in v.w.basis() {
        let mut f = DMatrix::zeros(18, 18);
        f.view_mut((6, 6), (12, 12)).copy_from(&v.w.element(i, j));
        reach.term(k, f);
    }
    for (var, sign) in [(v.y, 1.0), (v.z, -1.0)] {
        for (k, r, c) in var.basis() {
            let mut f = DMatrix::zeros(18, 18);
            f[(r, 6 + c)] = sign;
            f[(6 + c, r)] = sign;
            reach.term(k, f);
        }
    }
    reach
}

/// The region's size and bounds: `W >= t e_d e_d'` (the region holds every `d` deviation up
/// to `sqrt(t)`), `W <= REGION_CAP^2 I`, `tau >= eps`.
fn region_lmis(v: &AwVars) -> [Lmi; 3] {
    let mut size = Lmi::new(12);
    let mut cap = Lmi::new(12);
    cap.constant = DMatrix::identity(12, 12) * (REGION_CAP * REGION_CAP);
    for (k, i, j) in v.w.basis() {
        size.term(k, v.w.element(i, j));
        cap.term(k, -v.w.element(i, j));
    }
    let mut nn = DMatrix::zeros(12, 12);
    nn[(REGION_DIRECTION, REGION_DIRECTION)] = -1.0;
    size.term(v.t, nn);
    let mut tpos = Lmi::new(1);
    tpos.constant[(0, 0)] = -EPS;
    tpos.term(v.tau, DMatrix::identity(1, 1));
    [size, cap, tpos]
}

/// Maximises `t` without Ruiz equilibration, and with it if that solve does not succeed.
fn maximise_region(p: &LmiProblem, v: &AwVars, decay_rate: f64) -> Result<LmiSolution, AwError> {
    let mut c = vec![0.0; p.n_vars];
    c[v.t] = -1.0;
    let mut sol = p.minimise(&c, false);
    if !matches!(
        sol.status,
        SolverStatus::Solved | SolverStatus::AlmostSolved
    ) {
        sol = p.minimise(&c, true);
    }
    match sol.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => Ok(sol),
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            Err(AwError::Infeasible { decay_rate })
        }
        s => Err(AwError::Solver {
            status: s,
            detail: format!("{} iterations", sol.iterations),
        }),
    }
}

/// The compensator from the solution: `P = W^-1`, `K_aw = Y P`, `G = Z P`, `s = 1/tau`, and
/// the region's reach along each cluster deviation.
fn compensator(
    sol: &LmiSolution,
    v: &AwVars,
    limits: &LimitsData,
    decay_rate: f64,
) -> Result<AntiWindupData, AwError> {
    let wv = v.w.value(&sol.x);
    let pm = wv.clone().try_inverse().ok_or_else(|| AwError::Solver {
        status: sol.status,
        detail: "W is singular".into(),
    })?;
    let pm = (&pm + pm.transpose()) * 0.5;
    let k = v.y.value(&sol.x) * &pm;
    let g = v.z.value(&sol.x) * &pm;
    let s = 1.0 / sol.x[v.tau];
    let mut radii = [0.0; 6];
    for (i, r) in radii.iter_mut().enumerate() {
        *r = 1.0 / pm[(i, i)].max(f64::MIN_POSITIVE).sqrt();
    }
    Ok(AntiWindupData {
        limits: *limits,
        decay_rate,
        saturated_decay_rate: SATURATED_RATE,
        gain: crate::lpv::artifact::row_major(&k),
        p: crate::lpv::artifact::row_major(&pm),
        w: crate::lpv::artifact::row_major(&wv),
        g: crate::lpv::artifact::row_major(&g),
        s,
        radii,
        verification: None,
    })
}

/// The certificate's matrix at one plant in the coordinates it was posed in (a congruence of
/// `[A_cl'P + P A_cl + 2 a P, -P B + s G'M; *, -2 s M]` by `diag(W, T)`, `W = P^-1`,
/// `T = M^-1 / s`; the same sign): `[A W + W A' + B Y + Y'B' + 2 a W, -B T + Z'; *, -2 T]`
/// with `Y = K W`, `Z = G W`.
#[allow(clippy::too_many_arguments)]
pub fn certificate_matrix(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    w: &DMatrix<f64>,
    k: &DMatrix<f64>,
    g: &DMatrix<f64>,
    s: f64,
    m: &DMatrix<f64>,
    rate: f64,
) -> DMatrix<f64> {
    let (y, z) = (k * w, g * w);
    let t = m.clone().try_inverse().expect("a positive diagonal metric") / s;
    let mut l = DMatrix::zeros(18, 18);
    let by = b * &y;
    l.view_mut((0, 0), (12, 12))
        .copy_from(&(a * w + w * a.transpose() + &by + by.transpose() + w * (2.0 * rate)));
    let off = -(b * &t) + z.transpose();
    l.view_mut((0, 12), (12, 6)).copy_from(&off);
    l.view_mut((12, 0), (6, 12)).copy_from(&off.transpose());
    l.view_mut((12, 12), (6, 6)).copy_from(&(&t * -2.0));
    (&l + l.transpose()) * 0.5
}

/// Checks the compensator's certificate without the solver: the certificate's matrix at every
/// point of the design grid and of the 3x denser one, `P > 0`, the sector condition's reach
/// `|M^1/2 (K_aw - G) z| <= 1` on the region (`max eig M^1/2 (K - G) P^-1 (K - G)' M^1/2`), and
/// the decay of the linear deviation loop (`A + B K_aw`'s spectral abscissa).
pub fn verify(
    model: &DesignModel,
    grid: &Grid,
    aw: &AntiWindupData,
) -> Result<AntiWindupCheck, String> {
    let p = DMatrix::from_row_slice(12, 12, &aw.p);
    let w = DMatrix::from_row_slice(12, 12, &aw.w);
    let k = DMatrix::from_row_slice(6, 12, &aw.gain);
    let g = DMatrix::from_row_slice(6, 12, &aw.g);
    let m = metric(&aw.limits);
    // P and W must be inverses of each other (to the rounding of their conditioning)
    let id = &p * &w;
    let inv_err = (&id - DMatrix::<f64>::identity(12, 12)).abs().max();
    if !(inv_err < 1e-6) {
        return Err(format!(
            "anti_windup: P and W are not inverses (|P W - I| = {inv_err:e})"
        ));
    }
    let worst = |gr: &Grid| -> Result<(f64, f64, f64, usize), String> {
        let (mut sat, mut lin, mut sa) = (f64::NEG_INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
        for pt in gr.points() {
            let (a, b) = deviation_plant(model, pt.d, pt.rho2)?;
            sat = sat.max(max_eig_sym(&certificate_matrix(
                &a,
                &b,
                &w,
                &k,
                &g,
                aw.s,
                &m,
                aw.saturated_decay_rate,
            )));
            let acl = &a + &b * &k;
            let l = &acl * &w + &w * acl.transpose() + &w * (2.0 * aw.decay_rate);
            lin = lin.max(max_eig_sym(&((&l + l.transpose()) * 0.5)));
            sa = sa.max(spectral_abscissa(&acl));
        }
        Ok((sat, lin, sa, gr.len()))
    };
    let (dw, dl, dsa, dn) = worst(grid)?;
    let (cw, cl, csa, cn) = worst(&grid.denser(3))?;
    let msq = m.map(|x| x.sqrt());
    let kg = &k - &g;
    let reach = max_eig_sym(&(&msq * &kg * &w * kg.transpose() * &msq))
        .max(0.0)
        .sqrt();
    Ok(AntiWindupCheck {
        linear_worst: dl.max(cl),
        design_worst: dw,
        design_points: dn,
        check_worst: cw,
        check_points: cn,
        p_min_eig: p.symmetric_eigenvalues().min(),
        reach,
        max_spectral_abscissa: dsa.max(csa),
    })
}
