//! Design files (TOML): the design model, the weights, the grid and solver options. A bad file
//! gets an error naming the field and the reason.

use super::synth::SynthOptions;
use crate::lpv::artifact::LimitsData;
use crate::lpv::augmented::{DesignModel, Frame};
use crate::lpv::grid::{colon, logspace, Grid};
use crate::lpv::weights::{Affine, FirstOrderWeight};
use serde::Deserialize;
use sha2::{Digest, Sha256};

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PlantToml {
    #[serde(rename = "K")]
    pub(crate) k: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct WeightToml {
    /// `W(s) = (n1 s + n0)/(s + p)`; each coefficient `{ c0 = .., c1 = .. }` means `c0 + c1 d`.
    #[serde(default)]
    n1: Option<Affine>,
    #[serde(default)]
    n0: Option<Affine>,
    p: Affine,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct WeightsToml {
    #[serde(rename = "W1")]
    pub(crate) w1: WeightToml,
    #[serde(rename = "W2")]
    pub(crate) w2: WeightToml,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct GridToml {
    /// `[a, b, n]`: `d = logspace(a, b, n)` (m).
    d_logspace: (f64, f64, usize),
    /// `[from, step, to]` in degrees, inclusive (world frame, the paper's design).
    theta_c_deg: Option<(f64, f64, f64)>,
    /// Heading-rate bound (rad/s): a rotating-frame design on `omega = +-omega_max`.
    omega_max: Option<f64>,
}

#[derive(Debug, Clone, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(crate) struct SolverToml {
    pub(crate) backoff: Option<f64>,
    pub(crate) eps: Option<f64>,
    pub(crate) beta: Option<f64>,
    pub(crate) backoff_beta: Option<f64>,
    pub(crate) gamma_tol: Option<f64>,
}

/// The rovers' limits the controller is designed for (the plant's names and units).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct LimitsToml {
    v_max_translation: f64,
    v_max_rotation: f64,
    #[serde(default)]
    a_max_translation: f64,
    #[serde(default)]
    a_max_rotation: f64,
}

#[derive(Debug, Clone, Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct AntiWindupToml {
    decay_rate: Option<f64>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct PiToml {
    kp: [f64; 6],
    ki: [f64; 6],
    tuning: String,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct DesignToml {
    name: String,
    #[serde(default)]
    description: String,
    kind: String,
    plant: Option<PlantToml>,
    weights: Option<WeightsToml>,
    grid: Option<GridToml>,
    #[serde(default)]
    solver: SolverToml,
    limits: Option<LimitsToml>,
    #[serde(default)]
    anti_windup: AntiWindupToml,
    pi: Option<PiToml>,
}

/// A parsed, validated design.
#[derive(Debug, Clone)]
pub enum Design {
    Lpv {
        name: String,
        description: String,
        model: DesignModel,
        grid: Grid,
        options: SynthOptions,
        hash: String,
    },
    Pi {
        name: String,
        description: String,
        kp: [f64; 6],
        ki: [f64; 6],
        tuning: String,
        hash: String,
    },
}

impl Design {
    pub fn name(&self) -> &str {
        match self {
            Design::Lpv { name, .. } | Design::Pi { name, .. } => name,
        }
    }
    pub fn hash(&self) -> &str {
        match self {
            Design::Lpv { hash, .. } | Design::Pi { hash, .. } => hash,
        }
    }
}

pub(crate) fn weight(w: &WeightToml) -> FirstOrderWeight {
    FirstOrderWeight {
        n1: w.n1.unwrap_or(Affine::constant(0.0)),
        n0: w.n0.unwrap_or(Affine::constant(0.0)),
        p: w.p,
    }
}

/// Why a design file was refused: its TOML, or a field (named, with the file, the value and
/// the reason in the message).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
    #[error("{0}")]
    Syntax(String),
    #[error("{message}")]
    Invalid {
        /// The field or table, as written in the file (`solver.beta`, `grid`, ...).
        field: String,
        message: String,
    },
}

impl From<DesignError> for String {
    fn from(e: DesignError) -> String {
        e.to_string()
    }
}

pub(crate) fn invalid(field: &str, message: String) -> DesignError {
    DesignError::Invalid {
        field: field.to_string(),
        message,
    }
}

/// Refuses a design name that is not ASCII letters, digits, '_' or '-' (it names the FMU).
pub(crate) fn check_name(name: &str, source: &str) -> Result<(), DesignError> {
    if !crate::lpv::artifact::is_valid_name(name) {
        return Err(invalid(
            "name",
            format!("{source}: field 'name' = '{name}' must be ASCII letters, digits, '_' or '-'"),
        ));
    }
    Ok(())
}

/// Parses a design file's text (`source` names it in errors): the common fields, then the
/// kind's own tables.
pub fn parse(text: &str, source: &str) -> Result<Design, DesignError> {
    let t: DesignToml = toml::from_str(text).map_err(|e| {
        DesignError::Syntax(format!("{source} {}", crate::text::toml_error(text, &e)))
    })?;
    let hash = format!("{:x}", Sha256::digest(text.as_bytes()));
    check_name(&t.name, source)?;
    match t.kind.as_str() {
        "lpv" => lpv_design(t, source, hash),
        "pi" => pi_design(t, source, hash),
        other => Err(invalid(
            "kind",
            format!("{source}: field 'kind' = '{other}' must be \"lpv\" or \"pi\""),
        )),
    }
}

/// `kind = "lpv"`: the design model (eq. 18: the plant's `K` and the weights `W1`, `W2`,
/// eqs. 28-31), its grid, the solver's options, and the rovers' limits with the anti-windup
/// compensator's decay rate if the file states them.
fn lpv_design(t: DesignToml, source: &str, hash: String) -> Result<Design, DesignError> {
    let p = t.plant.ok_or_else(|| {
        invalid(
            "plant",
            format!("{source}: kind = \"lpv\" needs a [plant] table with K"),
        )
    })?;
    let w = t.weights.ok_or_else(|| {
        invalid(
            "weights",
            format!("{source}: kind = \"lpv\" needs [weights.W1] and [weights.W2]"),
        )
    })?;
    let g = t.grid.ok_or_else(|| {
        invalid(
            "grid",
            format!("{source}: kind = \"lpv\" needs a [grid] table"),
        )
    })?;
    let (grid, frame) = design_grid(&g, source)?;
    let model = DesignModel {
        k: p.k,
        w1: weight(&w.w1),
        w2: weight(&w.w2),
        frame,
    };
    let (d0, d1) = grid.d_range();
    model
        .validate(d0, d1)
        .map_err(|e| invalid("plant", format!("{source}: {e}")))?;
    let mut options = solver_options(&t.solver, source)?;
    if let Some(l) = &t.limits {
        options.limits = Some(limits(l, source)?);
    }
    if let Some(x) = t.anti_windup.decay_rate {
        options.aw_decay_rate = decay_rate(x, t.limits.is_some(), source)?;
    }
    Ok(Design::Lpv {
        name: t.name,
        description: t.description,
        model,
        grid,
        options,
        hash,
    })
}

/// `[grid]`: `d` on a logspace (> 0), and either the heading window (world frame, the paper's
/// design) or the heading-rate bound, whose two vertices `+-omega_max` cover the interval
/// (rotating frame: `A` is affine in `omega`, docs/conventions.md).
fn design_grid(g: &GridToml, source: &str) -> Result<(Grid, Frame), DesignError> {
    let (a, b, n) = g.d_logspace;
    if n == 0 || !(a.is_finite() && b.is_finite()) || b < a {
        return Err(invalid(
            "grid.d_logspace",
            format!("{source}: grid.d_logspace = [{a}, {b}, {n}] must have n >= 1 and a <= b"),
        ));
    }
    let (second, frame) = match (g.theta_c_deg, g.omega_max) {
        (Some((from, step, to)), None) => {
            if !(step > 0.0) || to < from || !from.is_finite() || !to.is_finite() {
                return Err(invalid("grid.theta_c_deg", format!("{source}: grid.theta_c_deg = [{from}, {step}, {to}] must have step > 0 and from <= to")));
            }
            (
                colon(from, step, to + 1e-9)
                    .iter()
                    .map(|x| x.to_radians())
                    .collect(),
                Frame::World,
            )
        }
        (None, Some(w)) => {
            if !(w.is_finite() && w > 0.0) {
                return Err(invalid(
                    "grid.omega_max",
                    format!("{source}: grid.omega_max = {w} must be finite and > 0 (rad/s)"),
                ));
            }
            // A is affine in omega: the two vertices cover the whole interval
            (vec![-w, w], Frame::Rotating)
        }
        _ => return Err(invalid("grid", format!("{source}: [grid] needs exactly one of theta_c_deg (world frame) and omega_max (rotating frame)"))),
    };
    let grid = Grid {
        d: logspace(a, b, n),
        rho2: second,
    };
    let (d0, _) = grid.d_range();
    if d0 <= 0.0 {
        return Err(invalid(
            "grid.d_logspace",
            format!("{source}: grid.d_logspace gives d = {d0}; d must be > 0"),
        ));
    }
    Ok((grid, frame))
}

/// `[solver]`: the defaults of [`SynthOptions`], each value the file gives checked against
/// its range.
fn solver_options(s: &SolverToml, source: &str) -> Result<SynthOptions, DesignError> {
    let mut options = SynthOptions::default();
    let checked = |field: &str, x: f64, ok: bool, want: &str| {
        if ok {
            Ok(x)
        } else {
            Err(invalid(
                field,
                format!("{source}: {field} = {x} must be {want}"),
            ))
        }
    };
    if let Some(x) = s.backoff {
        options.backoff = checked("solver.backoff", x, x >= 1.0 && x.is_finite(), ">= 1")?;
    }
    if let Some(x) = s.eps {
        options.eps = checked("solver.eps", x, x > 0.0 && x.is_finite(), "> 0")?;
    }
    if let Some(x) = s.beta {
        options.beta = checked("solver.beta", x, x > 1.0 && x.is_finite(), "> 1")?;
    }
    if let Some(x) = s.backoff_beta {
        let ok = x > 1.0 && x.is_finite();
        options.backoff_beta = checked("solver.backoff_beta", x, ok, "> 1")?;
    }
    if let Some(x) = s.gamma_tol {
        let ok = (1e-6..=1e-2).contains(&x);
        let want = "in [1e-6, 1e-2] (relative bracket width)";
        options.gamma_tol = checked("solver.gamma_tol", x, ok, want)?;
    }
    Ok(options)
}

/// `[limits]`: the rovers' speed limits (> 0) and acceleration limits (>= 0, 0: none).
fn limits(l: &LimitsToml, source: &str) -> Result<LimitsData, DesignError> {
    for (field, x, positive) in [
        ("limits.v_max_translation", l.v_max_translation, true),
        ("limits.v_max_rotation", l.v_max_rotation, true),
        ("limits.a_max_translation", l.a_max_translation, false),
        ("limits.a_max_rotation", l.a_max_rotation, false),
    ] {
        let ok = x.is_finite() && if positive { x > 0.0 } else { x >= 0.0 };
        if !ok {
            let want = if positive { "> 0" } else { ">= 0 (0: none)" };
            return Err(invalid(
                field,
                format!("{source}: {field} = {x} must be finite and {want}"),
            ));
        }
    }
    Ok(LimitsData {
        v_max_translation: l.v_max_translation,
        v_max_rotation: l.v_max_rotation,
        a_max_translation: l.a_max_translation,
        a_max_rotation: l.a_max_rotation,
    })
}

/// `anti_windup.decay_rate` (1/s, >= 0): only with `[limits]`, which the compensator is
/// designed for.
fn decay_rate(x: f64, has_limits: bool, source: &str) -> Result<f64, DesignError> {
    if !has_limits {
        return Err(invalid("anti_windup", format!("{source}: [anti_windup] designs a compensator for the rovers' limits: it needs a [limits] table")));
    }
    if !(x.is_finite() && x >= 0.0) {
        return Err(invalid(
            "anti_windup.decay_rate",
            format!("{source}: anti_windup.decay_rate = {x} must be finite and >= 0 (1/s)"),
        ));
    }
    Ok(x)
}

/// `kind = "pi"`: the cluster-space PI's gains (finite, >= 0) and how they were tuned.
fn pi_design(t: DesignToml, source: &str, hash: String) -> Result<Design, DesignError> {
    let p = t.pi.ok_or_else(|| {
        invalid(
            "pi",
            format!("{source}: kind = \"pi\" needs a [pi] table with kp, ki, tuning"),
        )
    })?;
    for (field, v) in [("pi.kp", &p.kp), ("pi.ki", &p.ki)] {
        if let Some(x) = v.iter().find(|x| !(x.is_finite() && **x >= 0.0)) {
            return Err(invalid(
                field,
                format!("{source}: {field} has {x}; gains must be finite and >= 0"),
            ));
        }
    }
    Ok(Design::Pi {
        name: t.name,
        description: t.description,
        kp: p.kp,
        ki: p.ki,
        tuning: p.tuning,
        hash,
    })
}
