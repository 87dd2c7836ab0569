//! The artifact of a three-rover LPV design (`kind = "lpv3"`, `docs/clusters.md`): the design
//! model, the scheduling box and grid, gamma, the three subsystems' Lyapunov pairs and what the
//! verification found. Its own format name: the two-rover artifact's readers refuse it by that
//! name instead of misreading nine channels as six.

use super::augmented::STATE_SCALING;
use super::augmented3::{Box3, DesignModel3, Grid3, Point3, Subsystem3};
use super::controller3::Lpv3Controller;
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

pub const FORMAT3: &str = "cluster-lpv-controller-three-rovers";
pub const VERSION3: u32 = 1;

/// One subsystem's Lyapunov pair `(R, S)` (scaled subsystem coordinates, row-major).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Pair3 {
    pub subsystem: Subsystem3,
    pub n: usize,
    /// The subsystem's own minimum gamma (a verified pair's level) and certified lower end.
    pub gamma_opt: f64,
    pub gamma_lower: f64,
    /// How many plants (scheduling points with distinct subsystem plants) it was solved on,
    /// and how many of them were posed in the last solve.
    pub plants: usize,
    pub active: usize,
    pub r: Vec<f64>,
    pub s: Vec<f64>,
}

/// The worst figures of eq. (27) and of the frozen loops on a set of points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointsCheck3 {
    pub points: usize,
    /// The largest eigenvalue of eq. (27) (raw: its sign is what counts, its digits carry the
    /// rounding of a matrix of norm about 1e10) and after Jacobi scaling (the same sign by
    /// Sylvester's law, computed on a matrix of norm about 1).
    pub worst_eq27: f64,
    pub worst_eq27_scaled: f64,
    pub worst_at: Point3,
    /// The heading (rad) of the worst point of a world-frame check (0 in the rotating frame).
    pub worst_heading: f64,
    pub max_spectral_abscissa: f64,
    pub all_hinf_below_gamma: bool,
    /// The H-infinity norm at the worst eq. (27) point.
    pub hinf_at_worst: Option<f64>,
}

impl PointsCheck3 {
    pub fn passed(&self) -> bool {
        self.worst_eq27 < 0.0
            && self.worst_eq27_scaled < 0.0
            && self.max_spectral_abscissa < 0.0
            && self.all_hinf_below_gamma
    }
}

/// What the verification found, independently of the solver.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Verification3 {
    /// The whole 36-state loop in the rotating frame on the design grid.
    pub design_grid: PointsCheck3,
    /// The same on the denser check grid (points between the design points, interior sizes
    /// and heading rates).
    pub check_grid: PointsCheck3,
    /// The world-frame plant at many headings with the controller as it runs (error turned in,
    /// command turned out), certificate `Theta P Theta'` with its rate term.
    pub world_frame: PointsCheck3,
    pub world_headings: usize,
}

impl Verification3 {
    pub fn passed(&self) -> bool {
        self.design_grid.passed() && self.check_grid.passed() && self.world_frame.passed()
    }
}

/// A three-rover controller artifact.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Artifact3 {
    pub format: String,
    pub version: u32,
    /// Short name: the FMU would be `ClusterLpv_<name>`.
    pub name: String,
    pub description: String,
    /// SHA-256 of the design file's text.
    pub design_hash: String,
    pub model: DesignModel3,
    pub scheduling_box: Box3,
    pub grid: Grid3,
    /// The certified minimum gamma (largest of the subsystems'), its certified lower end, and
    /// the shipped level `backoff * gamma_opt`.
    pub gamma_opt: f64,
    pub gamma_opt_lower: f64,
    pub gamma: f64,
    pub backoff: f64,
    /// The search bound on `R, S` and the bound the shipped pairs were centred within.
    pub beta: f64,
    pub backoff_beta: f64,
    pub state_scaling: [f64; 4],
    pub pairs: Vec<Pair3>,
    pub verification: Verification3,
}

/// Why an artifact was refused: the field, the value and the reason.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Artifact3Error {
    #[error("not JSON: {0}")]
    NotJson(String),
    #[error("format = '{found}': a three-rover artifact has format '{}'", FORMAT3)]
    Format { found: String },
    #[error("version = {found}: this build reads version {}", VERSION3)]
    Version { found: u64 },
    #[error("three-rover artifact: {0}")]
    Shape(String),
    #[error("three-rover artifact: {0}")]
    Invalid(String),
}

fn from_row_major(v: &[f64], n: usize) -> DMatrix<f64> {
    DMatrix::from_row_slice(n, n, v)
}

impl Artifact3 {
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("artifact serialises")
    }

    /// Parses and validates: format, version, the state scaling this build uses, the pairs'
    /// sizes and finiteness, and that the controller can be built.
    pub fn from_json(text: &str) -> Result<Self, Artifact3Error> {
        use Artifact3Error::*;
        let v: serde_json::Value =
            serde_json::from_str(text).map_err(|e| NotJson(e.to_string()))?;
        let format = v.get("format").and_then(|f| f.as_str()).unwrap_or("");
        if format != FORMAT3 {
            return Err(Format {
                found: format.to_string(),
            });
        }
        let version = v.get("version").and_then(|f| f.as_u64()).unwrap_or(0);
        if version != VERSION3 as u64 {
            return Err(Version { found: version });
        }
        let a: Artifact3 = serde_json::from_value(v).map_err(|e| Shape(e.to_string()))?;
        if a.state_scaling != STATE_SCALING {
            return Err(Invalid(format!(
                "state_scaling = {:?}, but this build's subsystem plants are scaled by {STATE_SCALING:?}",
                a.state_scaling
            )));
        }
        for p in &a.pairs {
            let want = 4 * p.subsystem.size();
            if p.n != want || p.r.len() != want * want || p.s.len() != want * want {
                return Err(Invalid(format!(
                    "pairs ({}): n = {} with {} and {} entries, but the subsystem has {want} states",
                    p.subsystem.name(),
                    p.n,
                    p.r.len(),
                    p.s.len()
                )));
            }
            if let Some(x) = p.r.iter().chain(&p.s).find(|x| !x.is_finite()) {
                return Err(Invalid(format!(
                    "pairs ({}): an entry of R or S is {x}; every entry must be finite",
                    p.subsystem.name()
                )));
            }
        }
        a.controller().map_err(Invalid)?;
        Ok(a)
    }

    /// The controller of the shipped pairs at `gamma`.
    pub fn controller(&self) -> Result<Lpv3Controller, String> {
        let pairs: Vec<_> = self
            .pairs
            .iter()
            .map(|p| {
                (
                    p.subsystem,
                    from_row_major(&p.r, p.n),
                    from_row_major(&p.s, p.n),
                )
            })
            .collect();
        Lpv3Controller::new(&self.model, self.gamma, &pairs).map_err(|e| e.to_string())
    }
}
