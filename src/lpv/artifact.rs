//! The controller artifact (JSON, versioned): everything the controller FMU needs at run time,
//! plus the design it came from and what was proved about it.

use super::augmented::{DesignModel, Subsystem};
use super::controller::LpvController;
use super::grid::Grid;
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

pub const FORMAT: &str = "cluster-lpv-controller";
pub const VERSION: u32 = 3;
/// The oldest version this build reads: version 1 named the second scheduling value
/// `theta_c` in `grid` and `scheduling_box` whatever the frame; version 2 had no anti-windup
/// compensator (`LpvData::anti_windup`).
pub const OLDEST_VERSION: u32 = 1;

/// The box of scheduling values the guarantee covers: `d` and the second scheduling value
/// `rho2` ([`super::grid`]: the heading `theta_c` of a world-frame design, the heading RATE
/// `omega` of a rotating-frame one, which covers every heading). Version 1 artifacts named its
/// bounds `theta_c_min/max` whatever the frame; they are still read.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SchedulingBox {
    pub d_min: f64,
    pub d_max: f64,
    #[serde(alias = "theta_c_min")]
    pub rho2_min: f64,
    #[serde(alias = "theta_c_max")]
    pub rho2_max: f64,
}

/// One subsystem's Lyapunov pair, row-major.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PairData {
    pub subsystem: Subsystem,
    pub n: usize,
    pub r: Vec<f64>,
    pub s: Vec<f64>,
    pub gamma_opt: f64,
}

/// What `synth` proved, for the record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VerificationSummary {
    pub design_grid_points: usize,
    pub design_worst_eq27: f64,
    pub check_grid_points: usize,
    pub check_worst_eq27: f64,
    pub check_worst_at: (f64, f64),
    pub all_stable: bool,
    pub all_hinf_below_gamma: bool,
    pub hinf_at_worst: Option<f64>,
    /// Rotating-frame designs: the check in the world frame, at every heading
    /// (`synthesis::verify::check_world_frame`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub world_frame: Option<WorldFrameCheck>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LpvData {
    pub model: DesignModel,
    /// Minimum gamma over constant pairs with `R, S <= beta I`: the upper end of the bisection
    /// bracket (a level with a pair checked on every grid point).
    pub gamma_opt: f64,
    /// The bracket's lower end (infeasible on a subset of the grid); absent in older artifacts.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gamma_opt_lower: Option<f64>,
    /// The bound on the pair in the search for `gamma_opt`; absent in older artifacts (1000).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta: Option<f64>,
    /// The bound on the shipped (back-off) pair; absent in older artifacts (1000).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub backoff_beta: Option<f64>,
    pub gamma: f64,
    pub backoff: f64,
    pub pairs: Vec<PairData>,
    pub grid: Grid,
    pub scheduling_box: SchedulingBox,
    /// The diagonal state scaling `[c, v, x_W1, x_W2]` of the subsystem coordinates in which
    /// `R` and `S` are given ([`super::augmented::STATE_SCALING`]); a reader must build the plant in
    /// the same coordinates.
    #[serde(default = "default_state_scaling")]
    pub state_scaling: [f64; 4],
    pub verification: Option<VerificationSummary>,
    /// The designed anti-windup compensator, for a design that states the rovers' limits
    /// (version 3; absent otherwise).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub anti_windup: Option<AntiWindupData>,
}

/// The rovers' limits a compensator was designed for (0 = none), the plant's names and units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LimitsData {
    pub v_max_translation: f64,
    pub v_max_rotation: f64,
    #[serde(default)]
    pub a_max_translation: f64,
    #[serde(default)]
    pub a_max_rotation: f64,
}

impl LimitsData {
    pub fn limits(&self) -> super::saturation::Limits {
        super::saturation::Limits {
            v_translation: self.v_max_translation,
            v_rotation: self.v_max_rotation,
            a_translation: self.a_max_translation,
            a_rotation: self.a_max_rotation,
        }
    }
}

/// The model-recovery anti-windup compensator ([`super::antiwindup`]) and its certificate.
///
/// The deviation `xi` of the plant from the unconstrained loop obeys, in the controller's
/// coordinates (`z`, see [`super::antiwindup::AwGain`]), `z' = A(rho) z + B (u - u_c)`, the
/// compensator feeds back `K_aw z`. The certificate (the generalised sector condition of Gomes da
/// Silva & Tarbouriech, IEEE TAC 50(1), 2005, with the scalar multiplier of a
/// direction-preserving saturation): `V = z' P z` decreases at the rate `2 decay_rate V` while
/// nothing saturates, and at `2 saturated_decay_rate V` on the whole ellipsoid `z' P z <= 1`
/// whenever the saturation keeps the direction of the compensator's command and the
/// unconstrained command is inside the limits; at every grid point, with one `P`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AntiWindupData {
    pub limits: LimitsData,
    /// The decay rate of the deviation while the saturation is not active (1/s).
    pub decay_rate: f64,
    /// The decay rate guaranteed on the whole region with the saturation active (1/s).
    pub saturated_decay_rate: f64,
    /// `K_aw`, 6 x 12, row-major.
    pub gain: Vec<f64>,
    /// `P`, 12 x 12, row-major: the region is `z' P z <= 1`.
    pub p: Vec<f64>,
    /// `W = P^-1`, 12 x 12, row-major, as solved: the certificate is checked in the
    /// coordinates it was posed in (`P` spans many decades; its inverse is better conditioned
    /// for the check than a product with `P`).
    pub w: Vec<f64>,
    /// `G`, 6 x 12, row-major, and the multiplier `s` of the sector condition.
    pub g: Vec<f64>,
    pub s: f64,
    /// How far the region reaches along each cluster deviation alone (`xc, yc, theta_c, d,
    /// phi1, phi2`, with zero velocity deviation; m or rad): `1 / sqrt(P_ii)`.
    pub radii: [f64; 6],
    /// What the independent check found (`synthesis::antiwindup::verify`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub verification: Option<AntiWindupCheck>,
}

/// The independent check of the compensator's certificate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AntiWindupCheck {
    /// Largest eigenvalue of `(A + B K)'P + P (A + B K) + 2 decay_rate P` over both grids.
    pub linear_worst: f64,
    /// Largest eigenvalue of the certificate's LMI over the design grid and over the 3x denser
    /// grid (must be < 0), and the number of points.
    pub design_worst: f64,
    pub design_points: usize,
    pub check_worst: f64,
    pub check_points: usize,
    /// The smallest eigenvalue of `P` (> 0) and the largest value of the sector condition's
    /// reach `|M^1/2 (K_aw - G) z|` on the region against the inscribed radius 1.
    pub p_min_eig: f64,
    pub reach: f64,
    /// Spectral abscissa of `A + B K_aw` over both grids (< -decay_rate).
    pub max_spectral_abscissa: f64,
}

impl AntiWindupCheck {
    pub fn passed(&self, decay_rate: f64) -> bool {
        self.linear_worst < 0.0
            && self.design_worst < 0.0
            && self.check_worst < 0.0
            && self.p_min_eig > 0.0
            // the LMIs above are the proof; these two derived figures sit on their bounds when
            // the bounds are active, so they are read to 1e-6
            && self.reach <= 1.0 + 1e-6
            && self.max_spectral_abscissa <= -decay_rate * (1.0 - 1e-4)
    }
}

impl AntiWindupData {
    /// What [`Artifact::from_json`] checks of a compensator: its matrices' sizes, finite gain
    /// and `P`, and limits the saturation accepts.
    fn validate(&self) -> Result<(), ArtifactError> {
        use ArtifactError::*;
        if self.gain.len() != 72 || self.p.len() != 144 || self.w.len() != 144 || self.g.len() != 72
        {
            return Err(Shape(
                "anti_windup: gain and g must be 6 x 12, p and w 12 x 12".into(),
            ));
        }
        check_finite("anti_windup.gain", &self.gain).map_err(Invalid)?;
        check_finite("anti_windup.p", &self.p).map_err(Invalid)?;
        self.limits
            .limits()
            .validated()
            .map_err(|e| Invalid(format!("anti_windup.limits: {e}")))?;
        Ok(())
    }
}

fn default_state_scaling() -> [f64; 4] {
    super::augmented::STATE_SCALING
}

/// The paper's hand-tuned cluster-space PI: `v_cluster = Kp e + Ki int(e)`, `v_cmd = J^-1 v_cluster`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PiData {
    pub kp: [f64; 6],
    pub ki: [f64; 6],
    pub tuning: String,
}

/// The cluster-space PI of the three-rover cluster ([`crate::cluster::ThreeRoverCluster`],
/// nine channels `xc, yc, theta_c, p, q, beta, phi1, phi2, phi3`): the same law as [`PiData`],
/// `v_cmd = J^-1(r) v_cluster` with the three-rover Jacobian at the measured formation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Pi3Data {
    pub kp: [f64; 9],
    pub ki: [f64; 9],
    pub tuning: String,
}

// One per artifact, read once: the LPV variant's size does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum ControllerData {
    Lpv(LpvData),
    Pi(PiData),
    /// The three-rover PI (`"kind": "pi3"`).
    Pi3(Pi3Data),
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Artifact {
    pub format: String,
    pub version: u32,
    /// Short name (`LPV1`, `LPV2`, `PI`): the FMU is `ClusterLpv_<name>`.
    pub name: String,
    pub description: String,
    /// SHA-256 of the design file's text: a cached artifact is reused only if it matches.
    pub design_hash: String,
    pub controller: ControllerData,
}

fn check_finite(what: &str, v: &[f64]) -> Result<(), String> {
    if let Some(x) = v.iter().find(|x| !x.is_finite()) {
        return Err(format!("{what} contains the non-finite value {x}"));
    }
    Ok(())
}

/// Why an artifact was refused (typed at the seam between the synthesis, which writes
/// artifacts, and everything that reads them: the FMUs, the CLI, the tests).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ArtifactError {
    #[error("controller artifact is not valid JSON: {0}")]
    NotJson(String),
    #[error("not a cluster-lpv controller artifact (format '{found}', expected '{FORMAT}')")]
    Format { found: String },
    #[error("controller artifact version {found}; this build reads versions {OLDEST_VERSION} to {VERSION}")]
    Version { found: u64 },
    /// A missing or mistyped field, or matrices of the wrong size.
    #[error("{0}")]
    Shape(String),
    /// A value out of range: non-finite data, a bad name, gamma, the scheduling box, the
    /// state scaling of another build.
    #[error("{0}")]
    Invalid(String),
    /// The data are well formed but give no controller.
    #[error("the controller cannot be built from the artifact: {0}")]
    Unbuildable(String),
}

impl From<ArtifactError> for String {
    fn from(e: ArtifactError) -> String {
        e.to_string()
    }
}

impl Artifact {
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("artifact serialises")
    }

    /// Parses and validates: format, version, dimensions, finiteness, and that the LPV
    /// controller can be built from it.
    pub fn from_json(text: &str) -> Result<Self, ArtifactError> {
        use ArtifactError::*;
        let v: serde_json::Value =
            serde_json::from_str(text).map_err(|e| NotJson(e.to_string()))?;
        let format = v.get("format").and_then(|f| f.as_str()).unwrap_or("");
        if format != FORMAT {
            return Err(Format {
                found: format.to_string(),
            });
        }
        let version = v.get("version").and_then(|f| f.as_u64()).unwrap_or(0);
        if !(OLDEST_VERSION as u64..=VERSION as u64).contains(&version) {
            return Err(Version { found: version });
        }
        let a: Artifact =
            serde_json::from_value(v).map_err(|e| Shape(format!("controller artifact: {e}")))?;
        if !is_valid_name(&a.name) {
            return Err(Invalid(format!(
                "controller name '{}' must be non-empty ASCII letters, digits, '_' or '-'",
                a.name
            )));
        }
        match &a.controller {
            ControllerData::Lpv(l) => l.validate()?,
            ControllerData::Pi(p) => {
                check_finite("kp", &p.kp).map_err(Invalid)?;
                check_finite("ki", &p.ki).map_err(Invalid)?;
            }
            ControllerData::Pi3(p) => {
                check_finite("kp", &p.kp).map_err(Invalid)?;
                check_finite("ki", &p.ki).map_err(Invalid)?;
                if let Some(k) = (0..9).find(|&k| p.kp[k] <= 0.0 || p.ki[k] < 0.0) {
                    return Err(Invalid(format!(
                        "kp[{k}] = {}, ki[{k}] = {}: a three-rover PI needs kp > 0 and ki >= 0 on every channel",
                        p.kp[k], p.ki[k]
                    )));
                }
            }
        }
        Ok(a)
    }
}

/// A design's or a controller's name: non-empty, ASCII letters, digits, `_` or `-` (it names
/// files and FMUs).
pub fn is_valid_name(name: &str) -> bool {
    !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}

impl LpvData {
    /// What [`Artifact::from_json`] checks of an LPV controller: two Lyapunov pairs of the
    /// subsystems' sizes, finite, in this build's state scaling; gamma; the scheduling box; that
    /// the controller can be built; and the anti-windup compensator's data where there is one.
    fn validate(&self) -> Result<(), ArtifactError> {
        use ArtifactError::*;
        if self.pairs.len() != 2 {
            return Err(Shape(format!(
                "LPV artifact has {} Lyapunov pairs, expected 2 (centre, shape)",
                self.pairs.len()
            )));
        }
        for p in &self.pairs {
            let n = p.subsystem.size() * 4;
            if p.n != n || p.r.len() != n * n || p.s.len() != n * n {
                return Err(Shape(format!(
                    "{:?} pair: expected {n} x {n} matrices",
                    p.subsystem
                )));
            }
            check_finite("R", &p.r).map_err(Invalid)?;
            check_finite("S", &p.s).map_err(Invalid)?;
        }
        if self.state_scaling != super::augmented::STATE_SCALING {
            return Err(Invalid(format!(
                "the artifact's Lyapunov data are in state coordinates scaled by {:?}; this build uses {:?}: re-synthesise it",
                self.state_scaling,
                super::augmented::STATE_SCALING
            )));
        }
        if !(self.gamma.is_finite() && self.gamma > 0.0) {
            return Err(Invalid(format!(
                "gamma = {} must be finite and > 0",
                self.gamma
            )));
        }
        let b = &self.scheduling_box;
        if !(b.d_min > 0.0 && b.d_max >= b.d_min && b.rho2_max >= b.rho2_min) {
            return Err(Invalid("scheduling box is empty or has d_min <= 0".into()));
        }
        self.controller().map_err(Unbuildable)?;
        if let Some(aw) = &self.anti_windup {
            aw.validate()?;
        }
        Ok(())
    }
    /// The scheduling variables the controller needs at run time.
    pub fn scheduling_variables(&self) -> [&'static str; 2] {
        match self.model.frame {
            super::augmented::Frame::World => ["d", "theta_c"],
            super::augmented::Frame::Rotating => ["d", "omega"],
        }
    }

    pub fn matrices(&self) -> Vec<(Subsystem, DMatrix<f64>, DMatrix<f64>)> {
        self.pairs
            .iter()
            .map(|p| {
                (
                    p.subsystem,
                    DMatrix::from_row_slice(p.n, p.n, &p.r),
                    DMatrix::from_row_slice(p.n, p.n, &p.s),
                )
            })
            .collect()
    }

    pub fn controller(&self) -> Result<LpvController, String> {
        LpvController::new(&self.model, self.gamma, &self.matrices()).map_err(|e| e.0)
    }
}

pub fn row_major(m: &DMatrix<f64>) -> Vec<f64> {
    let mut v = Vec::with_capacity(m.len());
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            v.push(m[(i, j)]);
        }
    }
    v
}

/// What the world-frame check of a rotating-frame design found (`synthesis::verify::check_world_frame`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WorldFrameCheck {
    pub headings: usize,
    pub d_values: usize,
    pub omega_values: usize,
    /// Largest eigenvalue of the world-frame eq. (27) (with the heading-dependent Lyapunov
    /// matrix and its rate term) over all points, and where: `(theta_c, d, omega)`.
    pub worst_eq27: f64,
    pub worst_at: (f64, f64, f64),
    /// The largest eigenvalue after Jacobi scaling (Jacobi scaling; same sign, far
    /// better conditioned), worst over all points.
    pub worst_eq27_scaled: f64,
    /// The largest raw eigenvalue relative to its matrix's Frobenius norm, worst over all
    /// points: what rounding can reach is about `n eps` (1e-14 here); absent in older artifacts.
    #[serde(default)]
    pub worst_eq27_relative: f64,
    /// Frozen loops (a frozen heading has `omega = 0`): all stable, all `||T_zw|| < gamma`.
    pub frozen_points: usize,
    pub max_spectral_abscissa: f64,
    pub all_hinf_below_gamma: bool,
}

impl WorldFrameCheck {
    /// The sign of eq. (27) is read from the Jacobi-scaled matrix (the same sign by Sylvester's
    /// law of inertia, computed on a matrix of norm about 1). The raw eigenvalue may come out
    /// positive only within rounding of a matrix whose entries reach 1e10 (the Lyapunov matrix's
    /// controller block): above [`Self::ROUNDING`] of the matrix's norm it is a failure.
    pub fn passed(&self) -> bool {
        (self.worst_eq27 < 0.0 || self.worst_eq27_relative < Self::ROUNDING)
            && self.worst_eq27_scaled < 0.0
            && self.max_spectral_abscissa < 0.0
            && self.all_hinf_below_gamma
    }

    /// What rounding reaches in the raw largest eigenvalue, relative to the matrix's norm
    /// (`n eps` for the 66-by-66 matrices, with a margin).
    pub const ROUNDING: f64 = 1e-13;
}
