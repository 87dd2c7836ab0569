//! The augmented LPV plant `G(rho)` of eq. (24) for THREE rovers (nine channels), in the frame
//! that turns with the cluster, and the structure that makes its synthesis small.
//!
//! Design model (eq. 18 on nine channels): `c' = J(r) v`, `v' = K (v_cmd - v)`, with `c` the
//! three-rover cluster of Kitts and Mas (2009) in the convention of `docs/clusters.md`
//! (`[xc, yc, theta_c, p, q, beta, phi1, phi2, phi3]`, [`crate::cluster::ThreeRoverCluster`])
//! and `r = [x1, y1, th1, x2, y2, th2, x3, y3, th3]`. `w` = cluster reference, `u = v_cmd`,
//! `y = e = w - c`, `z = (W1 e, W2 u)`, each weight the same scalar filter on every channel.
//! State `x = [c (9), v (9), x_W1 (9), x_W2 (9)]` (36 states).
//!
//! What this module establishes (each claim checked to 1e-12 by a test in `tests/`):
//!
//! - **Rotation.** `f(R r) = T f(r)` for a rotation of the whole formation (centroid turned,
//!   `theta_c` shifted, the shape and the `phi_i` unchanged), so `J(theta_c) = T J(0) R'` with
//!   `T` turning `(xc, yc)` and `R` each rover's planar velocity. In coordinates turning with
//!   the cluster the heading drops out and its rate enters affinely, `A = A(0, shape) - omega S`
//!   ([`ROTATION_PAIRS`]: the centre, each rover's planar velocity, their weight states), as
//!   `Frame::Rotating` does for two rovers.
//! - **Decoupling.** With the constant orthogonal changes of coordinates [`cluster_transform`]
//!   (the three `phi_i` into their mean and two differences) and [`robot_transform`] (the
//!   rovers' velocities into their mean, two relative velocities, the mean turn rate and two
//!   turn-rate differences), `T_c J T_v'` is block diagonal with three blocks
//!   ([`Subsystem3`]): the centre `(xc, yc)` driven by the mean velocity with the CONSTANT
//!   Jacobian `I / sqrt 3` (the centroid is the mean); the heading differences
//!   `(phi1 - phi2, ...)`, which are the rovers' heading differences, driven by the turn-rate
//!   differences with `J = I`; and the shape `(theta_c, p, q, beta, phi_mean)` driven by the two
//!   relative velocities and the mean turn rate (5 x 5, the only block that depends on the
//!   shape). The shape variables are translation invariant (zero on the mean velocity), the
//!   centroid is blind to relative motion, and only `phi_mean` sees the mean turn rate. Both
//!   transforms are orthogonal and every weight is the same filter on each channel, so the
//!   augmented plant, the LMIs and gamma split exactly into three problems of 8, 20 and 8
//!   states instead of one of 36.
//! - **Size.** At a fixed shape ratio `kappa = q/p` and angle `beta`, the shape block is
//!   affine in `1 / s` with `s = sqrt(p q)` the triangle's size: the angle rows (`theta_c`,
//!   `beta`, `phi_mean`) scale as `1/s` on the planar velocities, the length rows (`p`, `q`) are
//!   unit vectors, and the turn-rate entry is 1. So every LMI (affine in `A`) holds on the whole
//!   size interval if it holds at its two ends.
//! - **Mirror and relabelling.** Mirroring the formation (`y -> -y`) maps
//!   `(s, kappa, beta, omega)` to `(s, kappa, -beta, -omega)`; relabelling robots 2 and 3 maps it
//!   to `(s, 1/kappa, -beta, omega)`. Both act on every signal by a signed permutation
//!   ([`mirror`], [`swap_2_3`]): the plants at the image points are the same plant in other
//!   orthogonal coordinates.
//!
//! The box ([`Box3`]) keeps off the singular set of `docs/clusters.md` (robot 1 on the centroid:
//! `kappa = 1`, `beta = pi`; coincident robots: a zero `p` or `q`) by its bounds on `beta`, `s`
//! and `kappa`.

use super::augmented::{
    subtract_rotation, DesignModel, Frame, GenPlant, Regularity, STATE_SCALING,
};
use super::weights::FirstOrderWeight;
use crate::cluster::{ClusterDefinition, ClusterError, ThreeRoverCluster};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// Channels of `w`, `u`, `y` (nine each), states of the whole plant.
pub const M3: usize = 9;
pub const NX3: usize = 36;

/// The planar pairs that turn with the cluster, in the whole 36-state plant (paper
/// coordinates `[c, v, x_W1, x_W2]`): the centre `(xc, yc)` and its `W1` states, each rover's
/// planar velocity and its `W2` states.
pub const ROTATION_PAIRS: [(usize, usize); 8] = [
    (0, 1),
    (9, 10),
    (12, 13),
    (15, 16),
    (18, 19),
    (27, 28),
    (30, 31),
    (33, 34),
];

/// Planar pairs of a cluster-space signal (`w`, `e`) and of a robot-space one (`u`).
pub const CLUSTER_PAIRS3: [(usize, usize); 1] = [(0, 1)];
pub const ROBOT_PAIRS3: [(usize, usize); 3] = [(0, 1), (3, 4), (6, 7)];

/// One scheduling point: the triangle's size `s = sqrt(p q)` (m), its ratio `kappa = q / p`, the
/// signed angle `beta` at robot 1 (rad) and the heading rate `omega` (rad/s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Point3 {
    pub s: f64,
    pub kappa: f64,
    pub beta: f64,
    pub omega: f64,
}

impl Point3 {
    /// The point of a measured shape `(p, q, beta)`.
    pub fn of_shape(p: f64, q: f64, beta: f64, omega: f64) -> Self {
        Point3 {
            s: (p * q).sqrt(),
            kappa: q / p,
            beta,
            omega,
        }
    }

    /// `p = s / sqrt(kappa)`, the distance from robot 1 to robot 2.
    pub fn p(&self) -> f64 {
        self.s / self.kappa.sqrt()
    }

    /// `q = s sqrt(kappa)`, the distance from robot 1 to robot 3.
    pub fn q(&self) -> f64 {
        self.s * self.kappa.sqrt()
    }

    /// `|P1 - G| = |u + w| / 3` (m): the distance to the singular set "robot 1 on the centroid".
    pub fn centroid_distance(&self) -> f64 {
        let (p, q) = (self.p(), self.q());
        (p * p + q * q + 2.0 * p * q * self.beta.cos())
            .max(0.0)
            .sqrt()
            / 3.0
    }
}

/// The cluster vector of the formation at heading `theta_c` with the point's shape (centroid at
/// the origin, headings along the cluster axis).
fn cluster_at(theta_c: f64, pt: &Point3) -> [f64; 9] {
    [0.0, 0.0, theta_c, pt.p(), pt.q(), pt.beta, 0.0, 0.0, 0.0]
}

/// `J = df/dr` of the three-rover cluster at heading `theta_c` with the point's shape.
pub fn jacobian_at(theta_c: f64, pt: &Point3) -> Result<DMatrix<f64>, ClusterError> {
    let r = ThreeRoverCluster.inverse(&cluster_at(theta_c, pt))?;
    ThreeRoverCluster.jacobian(&r)
}

/// The constant orthogonal change of cluster coordinates `e~ = T_c e`:
/// `[xc, yc, theta_c, p, q, beta, phi_mean, phi_a, phi_b]` with `phi_mean = (phi1 + phi2 +
/// phi3) / sqrt 3`, `phi_a = (phi1 - phi2) / sqrt 2`, `phi_b = (phi1 + phi2 - 2 phi3) / sqrt 6`.
pub fn cluster_transform() -> DMatrix<f64> {
    let mut t = DMatrix::identity(M3, M3);
    put_mean_and_differences(&mut t, [6, 7, 8], 6, 7, 8);
    t
}

/// The constant orthogonal change of robot coordinates `u~ = T_v u`: the mean planar velocity
/// `(v1 + v2 + v3) / sqrt 3` (x, y), the relative velocities `(v1 - v2) / sqrt 2` and
/// `(v1 + v2 - 2 v3) / sqrt 6` (x, y each), then the same three combinations of the turn rates.
pub fn robot_transform() -> DMatrix<f64> {
    let mut t = DMatrix::zeros(M3, M3);
    // rows: mean x, mean y, rel_a x, rel_a y, rel_b x, rel_b y, turn mean, turn a, turn b
    put_mean_and_differences(&mut t, [0, 3, 6], 0, 2, 4);
    put_mean_and_differences(&mut t, [1, 4, 7], 1, 3, 5);
    put_mean_and_differences(&mut t, [2, 5, 8], 6, 7, 8);
    t
}

/// Rows `mean`, `a`, `b` of `t` := the mean and the two differences of the columns `cols`.
fn put_mean_and_differences(
    t: &mut DMatrix<f64>,
    cols: [usize; 3],
    mean: usize,
    a: usize,
    b: usize,
) {
    let (s3, s2, s6) = (3f64.sqrt(), 2f64.sqrt(), 6f64.sqrt());
    for row in [mean, a, b] {
        t.row_mut(row).fill(0.0);
    }
    for (k, &c) in cols.iter().enumerate() {
        t[(mean, c)] = 1.0 / s3;
        t[(a, c)] = [1.0, -1.0, 0.0][k] / s2;
        t[(b, c)] = [1.0, 1.0, -2.0][k] / s6;
    }
}

/// `T_c J(0, shape) T_v'`: the rotating-frame Jacobian in the transformed coordinates, block
/// diagonal ([`Subsystem3`]).
pub fn transformed_jacobian(pt: &Point3) -> Result<DMatrix<f64>, ClusterError> {
    Ok(cluster_transform() * jacobian_at(0.0, pt)? * robot_transform().transpose())
}

/// The Jacobian block of a subsystem at `pt`: the constants `I / sqrt 3` (centre) and `I`
/// (heading differences) exactly, the shape block of [`transformed_jacobian`]. (That the whole
/// transformed Jacobian is block diagonal with these blocks is a claim checked by a test, not
/// assumed: the verification uses the whole plant in the paper's coordinates.)
pub fn subsystem_jacobian(sub: Subsystem3, pt: &Point3) -> Result<DMatrix<f64>, ClusterError> {
    Ok(match sub {
        Subsystem3::Centre => DMatrix::identity(2, 2) / 3f64.sqrt(),
        Subsystem3::Headings => DMatrix::identity(2, 2),
        Subsystem3::Shape => transformed_jacobian(pt)?.view((2, 2), (5, 5)).into_owned(),
    })
}

/// The three decoupled subsystems of the three-rover plant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Subsystem3 {
    /// `(xc, yc)` driven by the mean velocity, `J = I / sqrt 3`: turns with `omega` only.
    Centre,
    /// `(theta_c, p, q, beta, phi_mean)` driven by the relative velocities and the mean turn
    /// rate: LPV in the shape and `omega`.
    Shape,
    /// `(phi_a, phi_b)` driven by the turn-rate differences, `J = I`: time invariant.
    Headings,
}

impl Subsystem3 {
    pub const ALL: [Subsystem3; 3] = [Subsystem3::Centre, Subsystem3::Shape, Subsystem3::Headings];

    /// Its channels in the transformed coordinates (the same range of `e~` and of `u~`).
    pub fn channels(self) -> std::ops::Range<usize> {
        match self {
            Subsystem3::Centre => 0..2,
            Subsystem3::Shape => 2..7,
            Subsystem3::Headings => 7..9,
        }
    }

    pub fn size(self) -> usize {
        self.channels().len()
    }

    /// The pairs that turn with `omega` among its states `[c~, v~, x_W1~, x_W2~]`.
    pub fn rotation_pairs(self) -> &'static [(usize, usize)] {
        match self {
            Subsystem3::Centre => &[(0, 1), (2, 3), (4, 5), (6, 7)],
            Subsystem3::Shape => &[(5, 6), (7, 8), (15, 16), (17, 18)],
            Subsystem3::Headings => &[],
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Subsystem3::Centre => "centre",
            Subsystem3::Shape => "shape",
            Subsystem3::Headings => "heading differences",
        }
    }
}

/// The three-rover design model: the inner-loop bandwidth and the two weights (constant: the
/// three-rover box has no `d`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignModel3 {
    /// Inner velocity-loop bandwidth `K` (1/s), eq. (17).
    pub k: f64,
    /// `W1` on `e`, per channel.
    pub w1: FirstOrderWeight,
    /// `W2` on `u`, per channel.
    pub w2: FirstOrderWeight,
}

impl DesignModel3 {
    /// The two-rover model's plant filler with these numbers (the channel count comes from the
    /// plant it fills).
    fn filler(&self) -> DesignModel {
        DesignModel {
            k: self.k,
            w1: self.w1,
            w2: self.w2,
            frame: Frame::Rotating,
        }
    }

    /// Refuses weights that depend on a parameter (there is no `d` here) or that break the
    /// assumptions of the explicit controller formula (the two-rover checks).
    pub fn validate(&self) -> Result<(), String> {
        for (name, w) in [("weights.W1", &self.w1), ("weights.W2", &self.w2)] {
            if !(w.n0.is_constant() && w.n1.is_constant() && w.p.is_constant()) {
                return Err(format!(
                    "{name}: a coefficient has c1 != 0, but a three-rover design has no d for it to depend on"
                ));
            }
        }
        self.filler().validate(1.0, 1.0)
    }

    /// `G(rho)` in the rotating frame, all nine channels in the paper's coordinates: `J` at
    /// `theta_c = 0` and `- omega S` on [`ROTATION_PAIRS`].
    pub fn plant(&self, pt: &Point3) -> Result<GenPlant, ClusterError> {
        let mut g = self.world_plant(0.0, pt)?;
        subtract_rotation(&mut g.a, &ROTATION_PAIRS, pt.omega);
        Ok(g)
    }

    /// The world-frame plant at heading `theta_c` (no rotation terms; `omega` unused).
    pub fn world_plant(&self, theta_c: f64, pt: &Point3) -> Result<GenPlant, ClusterError> {
        let j = jacobian_at(theta_c, pt)?;
        let mut g = GenPlant::zeros(M3);
        self.filler()
            .fill(|r, c| j[(r, c)], self.w1.ss(0.0), self.w2.ss(0.0), &mut g);
        Ok(g)
    }

    /// `G(rho)` of one subsystem in the transformed coordinates, its states scaled by
    /// [`STATE_SCALING`] (`x = T x~` per block, as for two rovers).
    pub fn subsystem_plant(&self, sub: Subsystem3, pt: &Point3) -> Result<GenPlant, ClusterError> {
        let jt = subsystem_jacobian(sub, pt)?;
        let m = sub.size();
        let mut g = GenPlant::zeros(m);
        self.filler()
            .fill(|r, c| jt[(r, c)], self.w1.ss(0.0), self.w2.ss(0.0), &mut g);
        let t = |i: usize| STATE_SCALING[i / m];
        let n = 4 * m;
        g.a = DMatrix::from_fn(n, n, |i, j| g.a[(i, j)] * t(j) / t(i));
        g.b1 = DMatrix::from_fn(n, m, |i, j| g.b1[(i, j)] / t(i));
        g.b2 = DMatrix::from_fn(n, m, |i, j| g.b2[(i, j)] / t(i));
        g.c1 = DMatrix::from_fn(2 * m, n, |i, j| g.c1[(i, j)] * t(j));
        g.c2 = DMatrix::from_fn(m, n, |i, j| g.c2[(i, j)] * t(j));
        // both states of a turning pair are in one block: S is the same after the scaling
        subtract_rotation(&mut g.a, sub.rotation_pairs(), pt.omega);
        Ok(g)
    }

    /// The regularity conditions of the whole plant at `pt` (the two-rover checks on nine
    /// channels): `D12` full column rank, `D21` full row rank, `D11 = 0`, the integrators
    /// stabilisable and detectable (PBH at `s = 0`).
    pub fn regularity(&self, pt: &Point3) -> Result<Regularity, ClusterError> {
        let g = self.plant(pt)?;
        let rank = |m: &DMatrix<f64>| m.clone().svd(false, false).rank(1e-9 * m.norm().max(1.0));
        let ab = stack(&g.a, &g.b2, true);
        let ac = stack(&g.a, &g.c2, false);
        Ok(Regularity {
            d12_full_column_rank: rank(&g.d12) == M3,
            d21_full_row_rank: rank(&g.d21) == M3,
            d11_zero: g.d11.iter().all(|&x| x == 0.0),
            integrators_stabilizable: rank(&ab) == NX3,
            integrators_detectable: rank(&ac) == NX3,
            rho_dependent: vec!["A (J(shape) in c' = J v, and omega S)"],
        })
    }
}

/// `[a b]` (`beside`) or `[a; b]`.
fn stack(a: &DMatrix<f64>, b: &DMatrix<f64>, beside: bool) -> DMatrix<f64> {
    if beside {
        let mut m = DMatrix::zeros(a.nrows(), a.ncols() + b.ncols());
        m.view_mut((0, 0), a.shape()).copy_from(a);
        m.view_mut((0, a.ncols()), b.shape()).copy_from(b);
        m
    } else {
        let mut m = DMatrix::zeros(a.nrows() + b.nrows(), a.ncols());
        m.view_mut((0, 0), a.shape()).copy_from(a);
        m.view_mut((a.nrows(), 0), b.shape()).copy_from(b);
        m
    }
}

/// The orthogonal map `x~ = Q x` from the 36 plant states `[c, v, x_W1, x_W2]` to the
/// subsystem states `[centre (8); shape (20); headings (8)]`, each `[c~, v~, x_W1~, x_W2~]`
/// (`T_c` on the cluster-side blocks, `T_v` on the robot-side ones).
pub fn state_transform() -> DMatrix<f64> {
    let (tc, tv) = (cluster_transform(), robot_transform());
    let mut q = DMatrix::zeros(NX3, NX3);
    let mut row = 0;
    for sub in Subsystem3::ALL {
        for (block, t) in [(0, &tc), (9, &tv), (18, &tc), (27, &tv)] {
            for ch in sub.channels() {
                for k in 0..M3 {
                    q[(row, block + k)] = t[(ch, k)];
                }
                row += 1;
            }
        }
    }
    q
}

/// `T^-1` of the state scaling for the 36 subsystem states.
pub fn scaling_inverse() -> DMatrix<f64> {
    let mut d = Vec::with_capacity(NX3);
    for sub in Subsystem3::ALL {
        for scale in STATE_SCALING {
            d.extend(std::iter::repeat(1.0 / scale).take(sub.size()));
        }
    }
    DMatrix::from_diagonal(&nalgebra::DVector::from_vec(d))
}

/// A symmetry of the plant family: how it moves a scheduling point, and the signed
/// permutations it applies to cluster-space signals (`w`, `e`, `c`) and robot-space ones
/// (`u`, `v`).
#[derive(Debug, Clone)]
pub struct Symmetry {
    pub name: &'static str,
    pub cluster: DMatrix<f64>,
    pub robot: DMatrix<f64>,
    pub point: fn(&Point3) -> Point3,
}

impl Symmetry {
    /// The map of the 36 plant states: `diag(cluster, robot, cluster, robot)`.
    pub fn states(&self) -> DMatrix<f64> {
        let mut q = DMatrix::zeros(NX3, NX3);
        for (k, t) in [&self.cluster, &self.robot, &self.cluster, &self.robot]
            .into_iter()
            .enumerate()
        {
            q.view_mut((9 * k, 9 * k), (9, 9)).copy_from(t);
        }
        q
    }
}

fn diagonal(d: [f64; 9]) -> DMatrix<f64> {
    DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&d))
}

/// The mirror image `y -> -y` of the formation: `yc`, `theta_c`, `beta` and the `phi_i` change
/// sign, and so do each rover's `y` and heading; the rotation generator changes sign with it,
/// so `(s, kappa, beta, omega) -> (s, kappa, -beta, -omega)`.
pub fn mirror() -> Symmetry {
    Symmetry {
        name: "mirror y -> -y",
        cluster: diagonal([1.0, -1.0, -1.0, 1.0, 1.0, -1.0, -1.0, -1.0, -1.0]),
        robot: diagonal([1.0, -1.0, -1.0, 1.0, -1.0, -1.0, 1.0, -1.0, -1.0]),
        point: |p| Point3 {
            beta: -p.beta,
            omega: -p.omega,
            ..*p
        },
    }
}

/// Robots 2 and 3 relabelled: `p <-> q`, `beta -> -beta`, `phi2 <-> phi3`, the rovers' second
/// and third blocks exchanged; `(s, kappa, beta, omega) -> (s, 1/kappa, -beta, omega)`.
pub fn swap_2_3() -> Symmetry {
    let mut cluster = DMatrix::zeros(9, 9);
    for (i, j, v) in [
        (0, 0, 1.0),
        (1, 1, 1.0),
        (2, 2, 1.0),
        (3, 4, 1.0),
        (4, 3, 1.0),
        (5, 5, -1.0),
        (6, 6, 1.0),
        (7, 8, 1.0),
        (8, 7, 1.0),
    ] {
        cluster[(i, j)] = v;
    }
    let mut robot = DMatrix::zeros(9, 9);
    for (i, j) in [
        (0, 0),
        (1, 1),
        (2, 2),
        (3, 6),
        (4, 7),
        (5, 8),
        (6, 3),
        (7, 4),
        (8, 5),
    ] {
        robot[(i, j)] = 1.0;
    }
    Symmetry {
        name: "robots 2 and 3 relabelled",
        cluster,
        robot,
        point: |p| Point3 {
            kappa: 1.0 / p.kappa,
            beta: -p.beta,
            ..*p
        },
    }
}

/// The scheduling box of a three-rover design: `s in [s_min, s_max]` (m),
/// `kappa in [1/kappa_max, kappa_max]`, `beta in [beta_min, beta_max]` (rad, counter-clockwise
/// triangles: `0 < beta_min < beta_max < pi`), `|omega| <= omega_max` (rad/s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Box3 {
    pub s_min: f64,
    pub s_max: f64,
    pub kappa_max: f64,
    pub beta_min: f64,
    pub beta_max: f64,
    pub omega_max: f64,
}

impl Box3 {
    /// The smallest `|P1 - G|` over the box (m): at `s_min`, `kappa = 1`, `beta_max`, where
    /// `|u + w| = s sqrt(kappa + 1/kappa + 2 cos beta)` is smallest.
    pub fn centroid_margin(&self) -> f64 {
        2.0 * self.s_min * (0.5 * self.beta_max).cos() / 3.0
    }

    /// The smallest distance from robot 1 to robot 2 or 3 over the box (m).
    pub fn distance_margin(&self) -> f64 {
        self.s_min / self.kappa_max.sqrt()
    }

    /// Whether `pt` lies in the box (with a relative tolerance of 1e-12).
    pub fn contains(&self, pt: &Point3) -> bool {
        let tol = 1e-12;
        let within = |x: f64, lo: f64, hi: f64| {
            x >= lo - tol * lo.abs().max(1.0) && x <= hi + tol * hi.abs().max(1.0)
        };
        within(pt.s, self.s_min, self.s_max)
            && within(pt.kappa, 1.0 / self.kappa_max, self.kappa_max)
            && within(pt.beta, self.beta_min, self.beta_max)
            && within(pt.omega, -self.omega_max, self.omega_max)
    }
}

/// A grid over the box: every combination of the listed values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Grid3 {
    pub s: Vec<f64>,
    pub kappa: Vec<f64>,
    pub beta: Vec<f64>,
    pub omega: Vec<f64>,
}

/// `n` values from `a` to `b`, evenly spaced (`log`: evenly in the logarithm).
pub fn spaced(a: f64, b: f64, n: usize, log: bool) -> Vec<f64> {
    if n <= 1 {
        return vec![a];
    }
    (0..n)
        .map(|k| {
            let t = k as f64 / (n - 1) as f64;
            if log {
                (a.ln() + (b.ln() - a.ln()) * t).exp()
            } else {
                a + (b - a) * t
            }
        })
        .collect()
}

impl Grid3 {
    /// The design grid: `s` and `omega` at their two ends only (the LMIs are affine in `1/s`
    /// and in `omega`, module documentation), `kappa` at `n_kappa` values spaced in the
    /// logarithm (symmetric about 1), `beta` at `n_beta` values.
    pub fn design(b: &Box3, n_kappa: usize, n_beta: usize) -> Self {
        Grid3 {
            s: vec![b.s_min, b.s_max],
            kappa: spaced(1.0 / b.kappa_max, b.kappa_max, n_kappa, true),
            beta: spaced(b.beta_min, b.beta_max, n_beta, false),
            omega: vec![-b.omega_max, b.omega_max],
        }
    }

    /// A grid `k` times denser in `kappa` and `beta` (their points and `k - 1` between each
    /// pair), with `s` and `omega` at their ends and their midpoints.
    pub fn denser(&self, b: &Box3, k: usize) -> Self {
        let dense = |v: &[f64], log: bool| {
            let (a, z) = (v[0], v[v.len() - 1]);
            spaced(a, z, k * (v.len().max(2) - 1) + 1, log)
        };
        Grid3 {
            s: spaced(b.s_min, b.s_max, 3, true),
            kappa: dense(&self.kappa, true),
            beta: dense(&self.beta, false),
            omega: vec![-b.omega_max, 0.0, b.omega_max],
        }
    }

    pub fn points(&self) -> Vec<Point3> {
        let mut v = Vec::with_capacity(self.len());
        for &s in &self.s {
            for &kappa in &self.kappa {
                for &beta in &self.beta {
                    for &omega in &self.omega {
                        v.push(Point3 {
                            s,
                            kappa,
                            beta,
                            omega,
                        });
                    }
                }
            }
        }
        v
    }

    pub fn len(&self) -> usize {
        self.s.len() * self.kappa.len() * self.beta.len() * self.omega.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}
