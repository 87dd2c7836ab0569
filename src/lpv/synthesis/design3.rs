//! Design files of kind `"lpv3"`: the scheduled H-infinity design for three rovers in the
//! rotating frame (`docs/clusters.md`, "The scheduled H-infinity design for three rovers").
//! A bad file gets an error naming the field, the value and the reason.
//!
//! ```toml
//! name = "LPV3_any_heading"
//! kind = "lpv3"
//! [plant]
//! K = 20.0
//! [weights.W1]            # constant coefficients only: there is no d
//! n0 = { c0 = 10.0 }
//! p = { c0 = 0.01 }
//! [weights.W2]
//! n1 = { c0 = 0.5 }
//! p = { c0 = 200.0 }
//! [box]
//! size = [1.0, 4.0]       # s = sqrt(p q) (m)
//! kappa_max = 2.0         # q / p in [1/kappa_max, kappa_max]
//! beta_deg = [30.0, 160.0]
//! omega_max = 5.0         # rad/s
//! [grid]
//! kappa_points = 5        # s and omega need only their ends (the LMIs are affine in 1/s, omega)
//! beta_points = 14
//! [solver]                # as for two rovers: backoff, eps, beta, backoff_beta (gamma_tol unused)
//! ```

use super::design::{check_name, invalid, weight, DesignError, PlantToml, SolverToml, WeightsToml};
use super::synth::SynthOptions;
use crate::lpv::augmented3::{Box3, DesignModel3, Grid3};
use serde::Deserialize;
use sha2::{Digest, Sha256};

/// The smallest distance to the singular set the box must keep (m): robot 1 from the centroid,
/// and robot 1 from robots 2 and 3.
pub const SINGULAR_MARGIN: f64 = 0.01;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct BoxToml {
    size: (f64, f64),
    kappa_max: f64,
    beta_deg: (f64, f64),
    omega_max: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct GridToml {
    kappa_points: usize,
    beta_points: usize,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct Design3Toml {
    name: String,
    #[serde(default)]
    description: String,
    kind: String,
    plant: PlantToml,
    weights: WeightsToml,
    #[serde(rename = "box")]
    bx: BoxToml,
    grid: GridToml,
    #[serde(default)]
    solver: SolverToml,
}

/// A parsed, validated three-rover design.
#[derive(Debug, Clone)]
pub struct Design3 {
    pub name: String,
    pub description: String,
    pub model: DesignModel3,
    pub scheduling_box: Box3,
    pub grid: Grid3,
    pub options: SynthOptions,
    /// SHA-256 of the file's text.
    pub hash: String,
}

/// Whether a design file's text declares `kind = "lpv3"` (a file that is not TOML is not).
pub fn is_lpv3(text: &str) -> bool {
    toml::from_str::<toml::Value>(text)
        .ok()
        .and_then(|v| v.get("kind").and_then(|k| k.as_str()).map(|k| k == "lpv3"))
        .unwrap_or(false)
}

/// Parses a three-rover design file's text (`source` names it in errors).
pub fn parse(text: &str, source: &str) -> Result<Design3, DesignError> {
    let t: Design3Toml = toml::from_str(text).map_err(|e| {
        DesignError::Syntax(format!("{source} {}", crate::text::toml_error(text, &e)))
    })?;
    if t.kind != "lpv3" {
        return Err(invalid(
            "kind",
            format!(
                "{source}: field 'kind' = '{}' must be \"lpv3\" here",
                t.kind
            ),
        ));
    }
    check_name(&t.name, source)?;
    let scheduling_box = scheduling_box(&t.bx, source)?;
    let g = &t.grid;
    if g.kappa_points < 1 || g.beta_points < 1 {
        return Err(invalid(
            "grid",
            format!(
                "{source}: grid.kappa_points = {} and grid.beta_points = {} must be >= 1",
                g.kappa_points, g.beta_points
            ),
        ));
    }
    let grid = Grid3::design(&scheduling_box, g.kappa_points, g.beta_points);
    let model = DesignModel3 {
        k: t.plant.k,
        w1: weight(&t.weights.w1),
        w2: weight(&t.weights.w2),
    };
    model
        .validate()
        .map_err(|e| invalid("weights", format!("{source}: {e}")))?;
    let options = solver_options(&t.solver, source)?;
    Ok(Design3 {
        name: t.name,
        description: t.description,
        model,
        scheduling_box,
        grid,
        options,
        hash: format!("{:x}", Sha256::digest(text.as_bytes())),
    })
}

/// The `[box]` table: each bound checked (the field, its value and the rule in the error), then
/// the box kept off the singular set by [`SINGULAR_MARGIN`].
fn scheduling_box(b: &BoxToml, source: &str) -> Result<Box3, DesignError> {
    let (s0, s1) = b.size;
    let (b0, b1) = b.beta_deg;
    let checks: [(&str, bool, String); 4] = [
        (
            "box.size",
            s0.is_finite() && s1.is_finite() && s0 > 0.0 && s1 >= s0,
            format!("box.size = [{s0}, {s1}] must have 0 < min <= max (m)"),
        ),
        (
            "box.kappa_max",
            b.kappa_max.is_finite() && b.kappa_max >= 1.0,
            format!("box.kappa_max = {} must be finite and >= 1 (q/p spans [1/kappa_max, kappa_max])", b.kappa_max),
        ),
        (
            "box.beta_deg",
            b0.is_finite() && b1.is_finite() && b0 > 0.0 && b1 >= b0 && b1 < 180.0,
            format!("box.beta_deg = [{b0}, {b1}] must have 0 < min <= max < 180 (counter-clockwise triangles; 180 with p = q is the singular collinear triangle, robot 1 on the centroid)"),
        ),
        (
            "box.omega_max",
            b.omega_max.is_finite() && b.omega_max > 0.0,
            format!("box.omega_max = {} must be finite and > 0 (rad/s)", b.omega_max),
        ),
    ];
    for (field, ok, message) in checks {
        if !ok {
            return Err(invalid(field, format!("{source}: {message}")));
        }
    }
    let scheduling_box = Box3 {
        s_min: s0,
        s_max: s1,
        kappa_max: b.kappa_max,
        beta_min: b0.to_radians(),
        beta_max: b1.to_radians(),
        omega_max: b.omega_max,
    };
    for (field, margin, what) in [
        ("box.beta_deg", scheduling_box.centroid_margin(), "robot 1 comes within {m} m of the centroid (at the smallest size, p = q and the largest beta)"),
        ("box.kappa_max", scheduling_box.distance_margin(), "robot 2 or 3 comes within {m} m of robot 1 (at the smallest size and the largest ratio)"),
    ] {
        if margin < SINGULAR_MARGIN {
            return Err(invalid(
                field,
                format!(
                    "{source}: {field}: {}: closer to the singular set than the margin {SINGULAR_MARGIN} m",
                    what.replace("{m}", &format!("{margin:.4}"))
                ),
            ));
        }
    }
    Ok(scheduling_box)
}

/// The `[solver]` table over the defaults, each value checked.
fn solver_options(s: &SolverToml, source: &str) -> Result<SynthOptions, DesignError> {
    let mut options = SynthOptions::default();
    for (field, value, min, target) in [
        ("solver.backoff", s.backoff, 1.0, &mut options.backoff),
        ("solver.eps", s.eps, 0.0, &mut options.eps),
        ("solver.beta", s.beta, 1.0, &mut options.beta),
        (
            "solver.backoff_beta",
            s.backoff_beta,
            1.0,
            &mut options.backoff_beta,
        ),
    ] {
        if let Some(x) = value {
            let ok = x.is_finite()
                && if field == "solver.backoff" {
                    x >= min
                } else {
                    x > min
                };
            if !ok {
                return Err(invalid(
                    field,
                    format!("{source}: {field} = {x} must be finite and above {min}"),
                ));
            }
            *target = x;
        }
    }
    Ok(options)
}
