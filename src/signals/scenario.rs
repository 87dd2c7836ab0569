//! Scenario files (TOML): what a co-simulation run drives and how the FMUs are connected.
//! The same files are read by the Python harness; every field, unit and error is documented in
//! `docs/scenario-file.md`.
//!
//! ```toml
//! name = "paper"
//! stop_time = 25.0
//! step = 0.001                       # communication step (s)
//! [signals]                          # inputs driven by the master: "FMU.input" or a bare
//!                                    # name (every FMU's input of that name)
//! "c_ref.d" = { kind = "step", t = 10.0, from = 1.0, to = 5.0 }
//! "c_ref.theta_c" = { kind = "pulses", start = [1.0, 15.0], width = 3.0, low = 0.0, high = 1.5707963267948966 }
//! "c_ref.xc" = 0.0
//! [parameters]                       # by name, on every FMU that has them: Real, Integer,
//! "c0.d" = 1.0                       # Boolean or String, as the FMU declares them
//! "strict_scheduling" = true
//! ```
//!
//! Connections: by default every output is connected to the input of the same name of every
//! other FMU (`auto_connect = true`); `connections = [["A.out", "B.in"], ...]` adds explicit
//! ones, with each FMU named by its model identifier.

use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// Why a scenario was refused. The message names the field, the value and the reason; the
/// variant says what kind of problem it is.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    /// No such file (and no shipped scenario of that name), or it cannot be read.
    #[error("{path}: {reason}")]
    Read { path: String, reason: String },
    /// Not TOML, or not the shape of a scenario file (an unknown or mistyped field).
    #[error("scenario {0}")]
    Syntax(String),
    /// A field whose value is out of range or inconsistent with the others.
    #[error("{message}")]
    Invalid {
        /// The field, as written in the file (`step`, `signals."c_ref.d"`, ...).
        field: String,
        message: String,
    },
    /// An error of the scenario read from `source_name` (a file, or a shipped scenario).
    #[error("{source_name}: {error}")]
    In {
        source_name: String,
        error: Box<ScenarioError>,
    },
}

impl ScenarioError {
    fn invalid(field: impl Into<String>, message: String) -> Self {
        ScenarioError::Invalid {
            field: field.into(),
            message,
        }
    }
}

impl From<ScenarioError> for String {
    fn from(e: ScenarioError) -> String {
        e.to_string()
    }
}

fn default_step() -> f64 {
    1e-3
}
fn yes() -> bool {
    true
}

/// The scenarios that ship with the tool, by name (`--scenario paper`): the paper's, the
/// any-heading turn (two rovers) and the triangle (three rovers, docs/clusters.md).
pub const SHIPPED: [(&str, &str); 3] = [
    ("paper", include_str!("../../scenarios/paper.toml")),
    ("turning", include_str!("../../scenarios/turning.toml")),
    ("triangle", include_str!("../../scenarios/triangle.toml")),
];

/// A scenario file as TOML gives it, before its signals and parameters are checked.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    name: String,
    #[serde(default)]
    description: String,
    #[serde(default)]
    start_time: f64,
    stop_time: f64,
    #[serde(default = "default_step")]
    step: f64,
    #[serde(default)]
    signals: BTreeMap<String, toml::Value>,
    #[serde(default)]
    parameters: BTreeMap<String, toml::Value>,
    #[serde(default)]
    connections: Vec<[String; 2]>,
    #[serde(default = "yes")]
    auto_connect: bool,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    pub name: String,
    pub description: String,
    pub start_time: f64,
    pub stop_time: f64,
    /// Fixed communication step (s).
    pub step: f64,
    pub signals: BTreeMap<String, Signal>,
    pub parameters: BTreeMap<String, ParamValue>,
    pub connections: Vec<[String; 2]>,
    pub auto_connect: bool,
}

/// A parameter value as the file gives it; the master checks it against the variable's type
/// (an integer literal is accepted for a Real parameter).
#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    Real(f64),
    Integer(i64),
    Boolean(bool),
    String(String),
}

impl ParamValue {
    /// The value for a Real variable, if the literal is a number.
    pub fn as_real(&self) -> Option<f64> {
        match self {
            ParamValue::Real(x) => Some(*x),
            ParamValue::Integer(i) => Some(*i as f64),
            _ => None,
        }
    }

    pub fn kind(&self) -> &'static str {
        match self {
            ParamValue::Real(_) => "a real number",
            ParamValue::Integer(_) => "an integer",
            ParamValue::Boolean(_) => "a Boolean",
            ParamValue::String(_) => "a string",
        }
    }
}

impl std::fmt::Display for ParamValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParamValue::Real(x) => write!(f, "{x}"),
            ParamValue::Integer(i) => write!(f, "{i}"),
            ParamValue::Boolean(b) => write!(f, "{b}"),
            ParamValue::String(s) => write!(f, "{s:?}"),
        }
    }
}

/// A signal driving an input: a constant or a shape.
#[derive(Debug, Clone, PartialEq)]
pub enum Signal {
    Constant(f64),
    Shape(Shape),
}

#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// `from` before `t`, `to` from `t` on.
    Step { t: f64, from: f64, to: f64 },
    /// `high` on `[s, s + width)` for each `s` in `start`, `low` elsewhere.
    Pulses {
        start: Vec<f64>,
        width: f64,
        low: f64,
        high: f64,
    },
    /// `from` before `t0`, linear to `to` at `t1`, `to` after.
    Ramp {
        t0: f64,
        t1: f64,
        from: f64,
        to: f64,
    },
}

/// The fields of each signal kind, in the order the documentation gives them.
pub const SIGNAL_KINDS: [(&str, &[&str]); 3] = [
    ("step", &["t", "from", "to"]),
    ("pulses", &["start", "width", "low", "high"]),
    ("ramp", &["t0", "t1", "from", "to"]),
];

/// How far before an event time (relative to `max(1, |t_event|)`, in s) the event counts as
/// reached.
pub const EVENT_TOLERANCE: f64 = 1e-9;

/// Whether time `t` has reached the event at `te` (see [`EVENT_TOLERANCE`]).
pub fn reached(t: f64, te: f64) -> bool {
    t >= te - EVENT_TOLERANCE * te.abs().max(1.0)
}

fn number(v: &toml::Value) -> Option<f64> {
    match v {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

impl Signal {
    /// Reads `signals."name" = ...`: a number, or a table with `kind` and exactly that kind's
    /// fields. Every error names the signal, the field and what was expected.
    fn from_toml(name: &str, v: &toml::Value) -> Result<Signal, String> {
        let at = format!("signals.\"{name}\"");
        if let Some(c) = number(v) {
            return Ok(Signal::Constant(c));
        }
        let kinds = SIGNAL_KINDS.map(|k| k.0).join(" | ");
        let toml::Value::Table(t) = v else {
            return Err(format!(
                "{at} = {v}: a signal is a number or a table {{ kind = {kinds}, ... }}"
            ));
        };
        let kind = match t.get("kind") {
            Some(toml::Value::String(k)) => k.as_str(),
            Some(other) => return Err(format!("{at}.kind = {other}: must be one of {kinds}")),
            None => return Err(format!("{at}: missing field 'kind' ({kinds})")),
        };
        let Some((_, fields)) = SIGNAL_KINDS.iter().find(|(k, _)| *k == kind) else {
            return Err(format!(
                "{at}.kind = \"{kind}\": unknown signal kind (one of {kinds})"
            ));
        };
        for key in t.keys().filter(|k| *k != "kind") {
            if !fields.contains(&key.as_str()) {
                return Err(format!(
                    "{at}.{key}: not a field of a {kind} signal (its fields: {})",
                    fields.join(", ")
                ));
            }
        }
        let get = |f: &str| -> Result<f64, String> {
            let x = t.get(f).ok_or_else(|| {
                format!(
                    "{at}: missing field '{f}' (a {kind} signal needs {})",
                    fields.join(", ")
                )
            })?;
            number(x).ok_or_else(|| format!("{at}.{f} = {x}: must be a number"))
        };
        Ok(Signal::Shape(match kind {
            "step" => Shape::Step {
                t: get("t")?,
                from: get("from")?,
                to: get("to")?,
            },
            "pulses" => {
                let start = match t.get("start") {
                    Some(toml::Value::Array(a)) => a
                        .iter()
                        .map(|x| {
                            number(x).ok_or_else(|| format!("{at}.start: {x} is not a number"))
                        })
                        .collect::<Result<Vec<f64>, String>>()?,
                    Some(x) => match number(x) {
                        Some(s) => vec![s],
                        None => return Err(format!("{at}.start = {x}: must be a list of times")),
                    },
                    None => {
                        return Err(format!(
                            "{at}: missing field 'start' (a pulses signal needs {})",
                            fields.join(", ")
                        ))
                    }
                };
                Shape::Pulses {
                    start,
                    width: get("width")?,
                    low: get("low")?,
                    high: get("high")?,
                }
            }
            _ => Shape::Ramp {
                t0: get("t0")?,
                t1: get("t1")?,
                from: get("from")?,
                to: get("to")?,
            },
        }))
    }

    /// The value at `t`. An event time counts as reached from [`EVENT_TOLERANCE`] before it,
    /// so that a master's computed communication points (`t0 + k h`) and an FMU's accumulated
    /// time (`t_k + h`), which differ in the last bits, see a step on the same point.
    pub fn at(&self, t: f64) -> f64 {
        match self {
            Signal::Constant(c) => *c,
            Signal::Shape(Shape::Step { t: ts, from, to }) => {
                if reached(t, *ts) {
                    *to
                } else {
                    *from
                }
            }
            Signal::Shape(Shape::Pulses {
                start,
                width,
                low,
                high,
            }) => {
                if start
                    .iter()
                    .any(|&s| reached(t, s) && !reached(t, s + width))
                {
                    *high
                } else {
                    *low
                }
            }
            Signal::Shape(Shape::Ramp { t0, t1, from, to }) => {
                if t <= *t0 {
                    *from
                } else if t >= *t1 {
                    *to
                } else {
                    from + (to - from) * (t - t0) / (t1 - t0)
                }
            }
        }
    }

    /// The times at which the signal changes its value or slope.
    pub fn events(&self) -> Vec<f64> {
        match self {
            Signal::Constant(_) => vec![],
            Signal::Shape(Shape::Step { t, .. }) => vec![*t],
            Signal::Shape(Shape::Pulses { start, width, .. }) => {
                start.iter().flat_map(|s| [*s, s + width]).collect()
            }
            Signal::Shape(Shape::Ramp { t0, t1, .. }) => vec![*t0, *t1],
        }
    }

    /// Checks the signal's fields as the reader does (`name` names it in the message).
    pub fn validate(&self, name: &str) -> Result<(), String> {
        let fin = |what: &str, x: f64| {
            if x.is_finite() {
                Ok(())
            } else {
                Err(format!("signals.\"{name}\".{what} = {x} must be finite"))
            }
        };
        match self {
            Signal::Constant(c) => fin("value", *c),
            Signal::Shape(Shape::Step { t, from, to }) => {
                fin("t", *t)?;
                fin("from", *from)?;
                fin("to", *to)
            }
            Signal::Shape(Shape::Pulses {
                start,
                width,
                low,
                high,
            }) => {
                for s in start {
                    fin("start", *s)?;
                }
                fin("low", *low)?;
                fin("high", *high)?;
                if !(width.is_finite() && *width > 0.0) {
                    return Err(format!(
                        "signals.\"{name}\".width = {width} must be positive"
                    ));
                }
                Ok(())
            }
            Signal::Shape(Shape::Ramp { t0, t1, from, to }) => {
                fin("t0", *t0)?;
                fin("from", *from)?;
                fin("to", *to)?;
                if !(t1.is_finite() && t1 > t0) {
                    return Err(format!(
                        "signals.\"{name}\": t1 = {t1} must be after t0 = {t0}"
                    ));
                }
                Ok(())
            }
        }
    }
}

fn param_from_toml(name: &str, v: &toml::Value) -> Result<ParamValue, String> {
    Ok(match v {
        toml::Value::Float(x) => ParamValue::Real(*x),
        toml::Value::Integer(i) => ParamValue::Integer(*i),
        toml::Value::Boolean(b) => ParamValue::Boolean(*b),
        toml::Value::String(s) => ParamValue::String(s.clone()),
        other => {
            return Err(format!(
                "parameters.\"{name}\" = {other}: a parameter is a number, true/false or a string"
            ))
        }
    })
}

impl Scenario {
    pub fn parse(text: &str) -> Result<Self, ScenarioError> {
        let raw: RawScenario = toml::from_str(text)
            .map_err(|e| ScenarioError::Syntax(crate::text::toml_error(text, &e)))?;
        let mut signals = BTreeMap::new();
        for (k, v) in &raw.signals {
            let sig = Signal::from_toml(k, v)
                .map_err(|m| ScenarioError::invalid(format!("signals.\"{k}\""), m))?;
            signals.insert(k.clone(), sig);
        }
        let mut parameters = BTreeMap::new();
        for (k, v) in &raw.parameters {
            let p = param_from_toml(k, v)
                .map_err(|m| ScenarioError::invalid(format!("parameters.\"{k}\""), m))?;
            parameters.insert(k.clone(), p);
        }
        let s = Scenario {
            name: raw.name,
            description: raw.description,
            start_time: raw.start_time,
            stop_time: raw.stop_time,
            step: raw.step,
            signals,
            parameters,
            connections: raw.connections,
            auto_connect: raw.auto_connect,
        };
        s.validate()?;
        Ok(s)
    }

    /// Reads a scenario file; a bare name that is not a file (`paper`, `turning`) is a
    /// scenario shipped with the tool.
    pub fn load(path: &Path) -> Result<Self, ScenarioError> {
        let within = |source_name: String| {
            move |e| ScenarioError::In {
                source_name,
                error: Box::new(e),
            }
        };
        if !path.exists() {
            let name = path.to_string_lossy();
            if let Some((_, text)) = SHIPPED.iter().find(|(n, _)| *n == name) {
                return Self::parse(text).map_err(within(format!("shipped scenario {name}")));
            }
            return Err(ScenarioError::Read {
                path: path.display().to_string(),
                reason: format!(
                    "no such scenario file (shipped scenarios: {})",
                    SHIPPED.map(|s| s.0).join(", ")
                ),
            });
        }
        let text = std::fs::read_to_string(path).map_err(|e| ScenarioError::Read {
            path: path.display().to_string(),
            reason: e.to_string(),
        })?;
        Self::parse(&text).map_err(within(path.display().to_string()))
    }

    /// Number of communication steps (the span must be a whole number of steps).
    pub fn n_steps(&self) -> usize {
        ((self.stop_time - self.start_time) / self.step).round() as usize
    }

    /// Time of communication point `k` (computed, not accumulated).
    pub fn time(&self, k: usize) -> f64 {
        self.start_time + k as f64 * self.step
    }

    pub fn validate(&self) -> Result<(), ScenarioError> {
        let bad = |field: &str, message: String| Err(ScenarioError::invalid(field, message));
        if !self.start_time.is_finite() {
            return bad(
                "start_time",
                format!("start_time = {} must be finite", self.start_time),
            );
        }
        if !(self.stop_time.is_finite() && self.stop_time > self.start_time) {
            return bad(
                "stop_time",
                format!(
                    "stop_time = {} must be after start_time = {}",
                    self.stop_time, self.start_time
                ),
            );
        }
        if !(self.step.is_finite() && self.step > 0.0) {
            return bad("step", format!("step = {} must be positive", self.step));
        }
        let n = (self.stop_time - self.start_time) / self.step;
        if (n - n.round()).abs() > 1e-6 * n.max(1.0) {
            return bad(
                "step",
                format!(
                    "step = {}: the span {} .. {} is not a whole number of steps ({n})",
                    self.step, self.start_time, self.stop_time
                ),
            );
        }
        for (k, s) in &self.signals {
            s.validate(k)
                .map_err(|m| ScenarioError::invalid(format!("signals.\"{k}\""), m))?;
        }
        for (k, v) in &self.parameters {
            if let ParamValue::Real(x) = v {
                if !x.is_finite() {
                    return bad(
                        &format!("parameters.\"{k}\""),
                        format!("parameters.\"{k}\" = {x} must be finite"),
                    );
                }
            }
        }
        for c in &self.connections {
            for end in c {
                if !end.contains('.') {
                    return bad(
                        "connections",
                        format!("connection end '{end}' must be '<model identifier>.<variable>'"),
                    );
                }
            }
        }
        Ok(())
    }
}
