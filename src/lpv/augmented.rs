//! The augmented LPV plant `G(rho)` of eq. (24) for mixed-sensitivity design (Fig. 2).
//!
//! Design model (eq. 18, docs/conventions.md): `c' = J(rho) v`, `v' = K (v_cmd - v)`, `rho = (d, theta_c)`.
//! Exogenous input `w` = cluster reference, control `u = v_cmd` (robot space), measurement
//! `y = e = w - c`, performance outputs `z = (W1 e, W2 u)`, each weight applied per channel.
//!
//! State `x = [c (6), v (6), x_W1 (6), x_W2 (6)]` (24 states).
//!
//! The plant's integrators (`c' = J v`, six poles at 0) are neither shifted nor hidden: they are
//! stabilisable through `v` and detectable through `e`, which [`DesignModel::regularity`] checks by
//! the PBH test at `s = 0`. The H-infinity LMI conditions need exactly that (not a stable `A`),
//! and `W1`'s pole at `-0.01` (not 0) keeps every weight state stable, so no mode of the
//! augmented plant on the imaginary axis is uncontrollable or unobservable.

use super::weights::{FirstOrderWeight, WeightSs};
use crate::cluster;
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

pub const NX: usize = 24;
pub const NW: usize = 6;
pub const NU: usize = 6;
pub const NZ: usize = 12;
pub const NY: usize = 6;

/// Offsets of the state blocks.
pub const IC: usize = 0;
pub const IV: usize = 6;
pub const IW1: usize = 12;
pub const IW2: usize = 18;

/// The constant orthogonal change of robot-space coordinates `u~ = T_v u`:
/// `[ (v1+v2)/sqrt2 (x, y), (v1-v2)/sqrt2 (x, y), omega1, omega2 ]`.
///
/// In these coordinates the Jacobian is block diagonal: the cluster centre `(xc, yc)` moves
/// with the mean velocity only (`J = I/sqrt2`, constant), and the formation shape
/// `(theta_c, d, phi1, phi2)` with the relative velocity and the turn rates only. Because every
/// weight is the same scalar filter on each channel, and `T_v` is orthogonal (it preserves the
/// norm of `z2 = W2 u`), the augmented plant splits exactly into two decoupled subsystems, and
/// the LMIs with them: the synthesis solves two small problems instead of one large one, with
/// the same optimal gamma (block-diagonal Lyapunov matrices are no restriction for decoupled
/// subsystems). The verification always uses the full 24-state loop in the paper's coordinates.
pub fn robot_transform() -> nalgebra::Matrix6<f64> {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    #[rustfmt::skip]
    let t = nalgebra::Matrix6::new(
        h,   0.0, 0.0, h,   0.0, 0.0,
        0.0, h,   0.0, 0.0, h,   0.0,
        h,   0.0, 0.0, -h,  0.0, 0.0,
        0.0, h,   0.0, 0.0, -h,  0.0,
        0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    );
    t
}

/// `J(rho) T_v'`: the Jacobian in the transformed robot coordinates.
pub fn transformed_jacobian(
    d: f64,
    thc: f64,
) -> Result<nalgebra::Matrix6<f64>, cluster::KinematicsError> {
    Ok(cluster::jacobian_at(d, thc)? * robot_transform().transpose())
}

/// The two decoupled subsystems of the augmented plant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Subsystem {
    /// `(xc, yc)` driven by the mean velocity: linear time-invariant.
    Centre,
    /// `(theta_c, d, phi1, phi2)` driven by the relative velocity and turn rates: LPV.
    Shape,
}

impl Subsystem {
    pub const ALL: [Subsystem; 2] = [Subsystem::Centre, Subsystem::Shape];

    /// Number of channels.
    pub fn size(self) -> usize {
        self.channels().0.len()
    }

    /// Cluster channels (rows of `J`) and transformed robot channels (columns of `J T_v'`).
    pub fn channels(self) -> (&'static [usize], &'static [usize]) {
        match self {
            Subsystem::Centre => (&[0, 1], &[0, 1]),
            Subsystem::Shape => (&[2, 3, 4, 5], &[2, 3, 4, 5]),
        }
    }
}

/// The frame the design model is written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Frame {
    /// World coordinates, `rho = (d, theta_c)`: the paper's design.
    #[default]
    World,
    /// Coordinates turning with the cluster (docs/conventions.md): the heading drops out
    /// and its rate enters affinely, `A = A(0, d) - omega S`, `rho = (d, omega)`. The grid's
    /// second coordinate is then `omega` (rad/s). Synthesis and verification only so far: the
    /// controller FMU refuses such artifacts until it rotates error and command at run time.
    Rotating,
}

fn is_world(f: &Frame) -> bool {
    *f == Frame::World
}

/// `S = T^-1 dT/dtheta_c` on the state: `+-1` on each planar pair `(i, j)` (a rotation
/// generator `[0 -1; 1 0]`). Pairs of the full 24-state plant (paper coordinates): the centre
/// `(xc, yc)`, each rover's planar velocity, their `W1` and `W2` states. In the subsystem
/// coordinates: centre `(xc, yc)`, the mean planar velocity and their weight states; shape only
/// the relative planar velocity and its `W2` states (`theta_c, d, phi` are invariant).
pub fn rotation_pairs(sub: Option<Subsystem>) -> &'static [(usize, usize)] {
    match sub {
        None => &[(0, 1), (6, 7), (9, 10), (12, 13), (18, 19), (21, 22)],
        Some(Subsystem::Centre) => &[(0, 1), (2, 3), (4, 5), (6, 7)],
        Some(Subsystem::Shape) => &[(4, 5), (12, 13)],
    }
}

pub(crate) fn subtract_rotation(a: &mut DMatrix<f64>, pairs: &[(usize, usize)], omega: f64) {
    for &(i, j) in pairs {
        a[(i, j)] += omega; // -omega * S, S(i, j) = -1
        a[(j, i)] -= omega; // S(j, i) = +1
    }
}

/// Design model and weights (section II.B).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignModel {
    /// Inner velocity-loop bandwidth `K` (1/s), eq. (17).
    pub k: f64,
    /// Sensitivity weight `W1` on `e`, per channel (eqs. 28, 30).
    pub w1: FirstOrderWeight,
    /// Control-sensitivity weight `W2` on `u`, per channel (eqs. 29, 31).
    pub w2: FirstOrderWeight,
    /// World frame (the paper) or the rotating frame (any heading, `docs/any-heading.md`).
    #[serde(default, skip_serializing_if = "is_world")]
    pub frame: Frame,
}

/// State-space data of `G(rho)` (eq. 24), `D22 = 0`.
#[derive(Debug, Clone, PartialEq)]
pub struct GenPlant {
    pub a: DMatrix<f64>,
    pub b1: DMatrix<f64>,
    pub b2: DMatrix<f64>,
    pub c1: DMatrix<f64>,
    pub c2: DMatrix<f64>,
    pub d11: DMatrix<f64>,
    pub d12: DMatrix<f64>,
    pub d21: DMatrix<f64>,
}

impl GenPlant {
    /// An all-zero plant of `m` channels (`4m` states, `w, u, y` of size `m`, `z` of `2m`).
    pub fn zeros(m: usize) -> Self {
        GenPlant {
            a: DMatrix::zeros(4 * m, 4 * m),
            b1: DMatrix::zeros(4 * m, m),
            b2: DMatrix::zeros(4 * m, m),
            c1: DMatrix::zeros(2 * m, 4 * m),
            c2: DMatrix::zeros(m, 4 * m),
            d11: DMatrix::zeros(2 * m, m),
            d12: DMatrix::zeros(2 * m, m),
            d21: DMatrix::zeros(m, m),
        }
    }
}

/// The scheduled values of one subsystem's plant, in this order: the Jacobian block
/// `J~(rho)` of the subsystem (`m x m`, column-major, `m <= 4`, the rest zero), the weights'
/// state-space numbers `W1 (a, c, d)` and `W2 (a, c, d)` at `d`, and the frame's rotation rate
/// `omega` (zero in the world frame). [`DesignModel::fill_values`] makes the plant of them.
pub type PlantValues = [f64; N_VALUES];

/// Length of [`PlantValues`].
pub const N_VALUES: usize = 23;

/// Positions in [`PlantValues`] after the Jacobian block.
pub mod value {
    /// `W1`'s `(a, c, d)`.
    pub const W1: usize = 16;
    /// `W2`'s `(a, c, d)`.
    pub const W2: usize = 19;
    /// The rotation rate `omega` of a rotating-frame design.
    pub const OMEGA: usize = 22;
}

/// Diagonal state scaling of the subsystem plants, per block `[c, v, x_W1, x_W2]`: `x = T x~`.
/// It balances the Lyapunov pair: without it the constant pair needs entries spanning five
/// decades (the integrator-like `W1` states and the cluster states in `S`, the velocities in
/// `R`), and any bound on `R, S` that keeps the solver well conditioned would decide gamma.
pub const STATE_SCALING: [f64; 4] = [0.3, 2.0, 0.05, 1.0];

/// `T^-1` for the 24 subsystem states `[centre (8); shape (16)]`.
pub fn scaling_inverse() -> DMatrix<f64> {
    let mut t = DMatrix::zeros(NX, NX);
    let mut row = 0;
    for sub in [Subsystem::Centre, Subsystem::Shape] {
        let m = sub.size();
        for scale in STATE_SCALING {
            for _ in 0..m {
                t[(row, row)] = 1.0 / scale;
                row += 1;
            }
        }
    }
    t
}

/// The orthogonal map `x~ = Q x` from the paper's 24 plant states `[c, v, x_W1, x_W2]` to the
/// subsystem states `[centre (8); shape (16)]`, each ordered `[c, v~, x_W1, x~_W2]`.
pub fn state_transform() -> DMatrix<f64> {
    let t = robot_transform();
    let mut q = DMatrix::zeros(NX, NX);
    let mut row = 0;
    for sub in [Subsystem::Centre, Subsystem::Shape] {
        let (rows, cols) = sub.channels();
        // blocks: c (cluster rows), v (transformed robot cols), x_W1 (cluster), x_W2 (robot)
        for (block, robot) in [(IC, false), (IV, true), (IW1, false), (IW2, true)] {
            let chans = if robot { cols } else { rows };
            for &ch in chans {
                if robot {
                    for k in 0..6 {
                        q[(row, block + k)] = t[(ch, k)];
                    }
                } else {
                    q[(row, block + ch)] = 1.0;
                }
                row += 1;
            }
        }
    }
    q
}

/// What the regularity checks found.
#[derive(Debug, Clone, PartialEq)]
pub struct Regularity {
    pub d12_full_column_rank: bool,
    pub d21_full_row_rank: bool,
    pub d11_zero: bool,
    pub integrators_stabilizable: bool,
    pub integrators_detectable: bool,
    pub rho_dependent: Vec<&'static str>,
}

impl Regularity {
    pub fn ok(&self) -> bool {
        self.d12_full_column_rank
            && self.d21_full_row_rank
            && self.d11_zero
            && self.integrators_stabilizable
            && self.integrators_detectable
    }
}

impl DesignModel {
    pub fn validate(&self, d_min: f64, d_max: f64) -> Result<(), String> {
        if !(self.k.is_finite() && self.k > 0.0) {
            return Err(format!("plant.K = {} must be finite and > 0", self.k));
        }
        self.w1.validate("weights.W1", d_min, d_max)?;
        self.w2.validate("weights.W2", d_min, d_max)?;
        if !self.w2.n1.is_constant() {
            return Err("weights.W2: n1 (the high-frequency gain, D12) must not depend on d: the explicit controller formula takes D12 as constant".into());
        }
        for d in [d_min, d_max] {
            if self.w1.ss(d).d != 0.0 {
                return Err("weights.W1 must be strictly proper (numerator constant): the explicit controller formula assumes D11 = 0".into());
            }
            if self.w2.ss(d).d == 0.0 {
                return Err(format!(
                    "weights.W2 must be biproper (n1 != 0 at d = {d}): otherwise D12 loses column rank and the problem is singular"
                ));
            }
        }
        Ok(())
    }

    /// `G(rho)` at `rho = (d, rho2)` (`rho2` = `theta_c` in the world frame, `omega` in the
    /// rotating one), all six channels in the paper's coordinates.
    pub fn plant(&self, d: f64, rho2: f64) -> Result<GenPlant, cluster::KinematicsError> {
        let rotating = self.frame == Frame::Rotating;
        let j = cluster::jacobian_at(d, if rotating { 0.0 } else { rho2 })?;
        let mut g = GenPlant::zeros(6);
        self.fill(|r, c| j[(r, c)], self.w1.ss(d), self.w2.ss(d), &mut g);
        if rotating {
            subtract_rotation(&mut g.a, rotation_pairs(None), rho2);
        }
        Ok(g)
    }

    /// `G(rho)` of one subsystem (see [`Subsystem`]), in the transformed robot coordinates.
    pub fn subsystem_plant(
        &self,
        sub: Subsystem,
        d: f64,
        rho2: f64,
    ) -> Result<GenPlant, cluster::KinematicsError> {
        let mut g = GenPlant::zeros(sub.size());
        self.fill_subsystem(sub, d, rho2, &mut g)?;
        Ok(g)
    }

    /// Writes `G(rho)` of a subsystem into `g` (sized by [`GenPlant::zeros`]); no allocation.
    /// The subsystem's states are scaled by [`STATE_SCALING`].
    pub fn fill_subsystem(
        &self,
        sub: Subsystem,
        d: f64,
        rho2: f64,
        g: &mut GenPlant,
    ) -> Result<(), cluster::KinematicsError> {
        let v = self.subsystem_values(sub, &self.scheduled_jacobian(d, rho2)?, d, rho2);
        self.fill_values(sub, &v, g);
        Ok(())
    }

    /// `J(rho) T_v'` at `rho = (d, rho2)` as the subsystem plants use it (the heading drops
    /// out in the rotating frame): one evaluation serves both subsystems.
    pub fn scheduled_jacobian(
        &self,
        d: f64,
        rho2: f64,
    ) -> Result<nalgebra::Matrix6<f64>, cluster::KinematicsError> {
        let rotating = self.frame == Frame::Rotating;
        transformed_jacobian(d, if rotating { 0.0 } else { rho2 })
    }

    /// The scheduled values a subsystem's plant is made of at `rho = (d, rho2)` (see
    /// [`PlantValues`]), `jt` from [`Self::scheduled_jacobian`]: the plant is affine in them
    /// ([`Self::fill_values`]).
    pub fn subsystem_values(
        &self,
        sub: Subsystem,
        jt: &nalgebra::Matrix6<f64>,
        d: f64,
        rho2: f64,
    ) -> PlantValues {
        let rotating = self.frame == Frame::Rotating;
        let (rows, cols) = sub.channels();
        let m = rows.len();
        let mut v = [0.0; N_VALUES];
        for c in 0..m {
            for r in 0..m {
                v[r + c * m] = jt[(rows[r], cols[c])];
            }
        }
        let (w1, w2) = (self.w1.ss(d), self.w2.ss(d));
        v[value::W1..value::W1 + 3].copy_from_slice(&[w1.a, w1.c, w1.d]);
        v[value::W2..value::W2 + 3].copy_from_slice(&[w2.a, w2.c, w2.d]);
        v[value::OMEGA] = if rotating { rho2 } else { 0.0 };
        v
    }

    /// Writes a subsystem's plant made of the values `v` into `g` (sized by
    /// [`GenPlant::zeros`]); no allocation. Every entry is a constant or one value times a
    /// constant, so `g` is affine in `v`. The states are scaled by [`STATE_SCALING`].
    pub fn fill_values(&self, sub: Subsystem, v: &PlantValues, g: &mut GenPlant) {
        let m = sub.size();
        let w = |at: usize| WeightSs {
            a: v[at],
            c: v[at + 1],
            d: v[at + 2],
        };
        self.fill(|r, c| v[r + c * m], w(value::W1), w(value::W2), g);
        // x = T x~ with T diagonal: A~ = T^-1 A T, B~ = T^-1 B, C~ = C T (column-major slices:
        // this runs at every controller evaluation).
        let n = 4 * m;
        let t = |i: usize| STATE_SCALING[i / m];
        let mut ti = [0.0; 24];
        for (i, x) in ti.iter_mut().enumerate().take(n) {
            *x = 1.0 / t(i);
        }
        for (j, col) in g.a.as_mut_slice().chunks_exact_mut(n).enumerate() {
            let tj = t(j);
            for (x, r) in col.iter_mut().zip(&ti) {
                *x *= tj * r;
            }
        }
        for b in [&mut g.b1, &mut g.b2] {
            for col in b.as_mut_slice().chunks_exact_mut(n) {
                for (x, r) in col.iter_mut().zip(&ti) {
                    *x *= r;
                }
            }
        }
        for c in [&mut g.c1, &mut g.c2] {
            let rows = c.nrows();
            for (i, col) in c.as_mut_slice().chunks_exact_mut(rows).enumerate() {
                let ti = t(i);
                for x in col {
                    *x *= ti;
                }
            }
        }
        if self.frame == Frame::Rotating {
            // both states of a rotating pair are in the same block, so share a scale factor:
            // S is the same in the scaled coordinates
            subtract_rotation(&mut g.a, rotation_pairs(Some(sub)), v[value::OMEGA]);
        }
    }

    /// Fills the augmented plant of `m = g.b2.ncols()` channels with Jacobian block `j(r, c)`.
    pub(crate) fn fill(
        &self,
        j: impl Fn(usize, usize) -> f64,
        w1: WeightSs,
        w2: WeightSs,
        g: &mut GenPlant,
    ) {
        let m = g.b2.ncols();
        let (ic, iv, iw1, iw2) = (0, m, 2 * m, 3 * m);
        let GenPlant {
            a,
            b1,
            b2,
            c1,
            c2,
            d11,
            d12,
            d21,
        } = g;
        for x in [
            &mut *a, &mut *b1, &mut *b2, &mut *c1, &mut *c2, &mut *d11, &mut *d12, &mut *d21,
        ] {
            x.fill(0.0);
        }
        for r in 0..m {
            for c in 0..m {
                a[(ic + r, iv + c)] = j(r, c);
            }
            a[(iv + r, iv + r)] = -self.k;
            b2[(iv + r, r)] = self.k;
            // x_W1' = a1 x_W1 + e, e = w - c
            a[(iw1 + r, iw1 + r)] = w1.a;
            a[(iw1 + r, ic + r)] = -1.0;
            b1[(iw1 + r, r)] = 1.0;
            // z1 = c1 x_W1 + d1 e
            c1[(r, iw1 + r)] = w1.c;
            c1[(r, ic + r)] = -w1.d;
            d11[(r, r)] = w1.d;
            // x_W2' = a2 x_W2 + u, z2 = c2 x_W2 + d2 u
            a[(iw2 + r, iw2 + r)] = w2.a;
            b2[(iw2 + r, r)] = 1.0;
            c1[(m + r, iw2 + r)] = w2.c;
            d12[(m + r, r)] = w2.d;
            // y = w - c
            c2[(r, ic + r)] = -1.0;
            d21[(r, r)] = 1.0;
        }
    }

    /// Regularity conditions at `rho` (section II, and the H-infinity standard assumptions).
    pub fn regularity(&self, d: f64, rho2: f64) -> Result<Regularity, cluster::KinematicsError> {
        let g = self.plant(d, rho2)?;
        let rank = |m: &DMatrix<f64>| m.clone().svd(false, false).rank(1e-9 * m.norm().max(1.0));
        let mut ab = DMatrix::zeros(NX, NX + NU);
        ab.view_mut((0, 0), (NX, NX)).copy_from(&g.a);
        ab.view_mut((0, NX), (NX, NU)).copy_from(&g.b2);
        let mut ac = DMatrix::zeros(NX + NY, NX);
        ac.view_mut((0, 0), (NX, NX)).copy_from(&g.a);
        ac.view_mut((NX, 0), (NY, NX)).copy_from(&g.c2);
        let mut dep = vec!["A (J(rho) in c' = J v)"];
        if !(self.w1.p.is_constant() && self.w2.p.is_constant()) {
            dep.push("A (weight poles depend on d)");
        }
        if !(self.w1.n0.is_constant()
            && self.w1.n1.is_constant()
            && self.w2.n0.is_constant()
            && self.w2.n1.is_constant()
            && self.w1.p.is_constant()
            && self.w2.p.is_constant())
        {
            dep.push("C1 (weight gains depend on d)");
        }
        Ok(Regularity {
            d12_full_column_rank: rank(&g.d12) == NU,
            d21_full_row_rank: rank(&g.d21) == NY,
            d11_zero: g.d11.iter().all(|&x| x == 0.0),
            integrators_stabilizable: rank(&ab) == NX,
            integrators_detectable: rank(&ac) == NX,
            rho_dependent: dep,
        })
    }
}
