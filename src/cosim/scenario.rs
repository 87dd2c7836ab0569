//! Scenario files (TOML): what a co-simulation run drives and how the FMUs are connected.
//! The same files are read by the Python harness.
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
//! [parameters]                       # Real parameters, by name, on every FMU that has them
//! "c0.d" = 1.0
//! ```
//!
//! Connections: by default every output is connected to the input of the same name of every
//! other FMU (`auto_connect = true`); `connections = [["A.out", "B.in"], ...]` adds explicit
//! ones, with each FMU named by its model identifier.

use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

fn default_step() -> f64 {
    1e-3
}
fn yes() -> bool {
    true
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub name: String,
    #[serde(default)]
    pub description: String,
    #[serde(default)]
    pub start_time: f64,
    pub stop_time: f64,
    /// Fixed communication step (s).
    #[serde(default = "default_step")]
    pub step: f64,
    #[serde(default)]
    pub signals: BTreeMap<String, Signal>,
    #[serde(default)]
    pub parameters: BTreeMap<String, f64>,
    #[serde(default)]
    pub connections: Vec<[String; 2]>,
    #[serde(default = "yes")]
    pub auto_connect: bool,
}

/// A signal driving an input: a constant or a shape.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Signal {
    Constant(f64),
    Shape(Shape),
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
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

impl Signal {
    pub fn at(&self, t: f64) -> f64 {
        match self {
            Signal::Constant(c) => *c,
            Signal::Shape(Shape::Step { t: ts, from, to }) => {
                if t >= *ts {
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
                if start.iter().any(|&s| t >= s && t < s + width) {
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

    fn validate(&self, name: &str) -> Result<(), String> {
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

impl Scenario {
    pub fn parse(text: &str) -> Result<Self, String> {
        let s: Scenario = toml::from_str(text).map_err(|e| format!("scenario: {e}"))?;
        s.validate()?;
        Ok(s)
    }

    pub fn load(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Self::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Number of communication steps (the span must be a whole number of steps).
    pub fn n_steps(&self) -> usize {
        ((self.stop_time - self.start_time) / self.step).round() as usize
    }

    /// Time of communication point `k` (computed, not accumulated).
    pub fn time(&self, k: usize) -> f64 {
        self.start_time + k as f64 * self.step
    }

    pub fn validate(&self) -> Result<(), String> {
        if !self.start_time.is_finite() {
            return Err(format!("start_time = {} must be finite", self.start_time));
        }
        if !(self.stop_time.is_finite() && self.stop_time > self.start_time) {
            return Err(format!(
                "stop_time = {} must be after start_time = {}",
                self.stop_time, self.start_time
            ));
        }
        if !(self.step.is_finite() && self.step > 0.0) {
            return Err(format!("step = {} must be positive", self.step));
        }
        let n = (self.stop_time - self.start_time) / self.step;
        if (n - n.round()).abs() > 1e-6 * n.max(1.0) {
            return Err(format!(
                "step = {}: the span {} .. {} is not a whole number of steps ({n})",
                self.step, self.start_time, self.stop_time
            ));
        }
        for (k, s) in &self.signals {
            s.validate(k)?;
        }
        for (k, v) in &self.parameters {
            if !v.is_finite() {
                return Err(format!("parameters.\"{k}\" = {v} must be finite"));
            }
        }
        for c in &self.connections {
            for end in c {
                if !end.contains('.') {
                    return Err(format!(
                        "connection end '{end}' must be '<model identifier>.<variable>'"
                    ));
                }
            }
        }
        Ok(())
    }
}
