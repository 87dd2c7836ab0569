//! `Reference_<scenario>`: a scenario's signals as a co-simulation model, so that a closed loop
//! can be handed to any tool (an SSP package) without our scenario files. Its outputs are the
//! scenario's signals by name (`c_ref.d`, ...), evaluated at the instance's time exactly as the
//! scenario reader evaluates them ([`Signal::at`]); every parameter of every signal is a Real
//! parameter of the FMU (`c_ref.d.t`, `c_ref.d.from`, `c_ref.theta_c.start[2]`, ...), started
//! at the scenario's value and checked at initialisation as the reader checks it. The
//! scenario's exact text is `resources/scenario.toml`; its SHA-256 enters the GUID.

use super::sha256_hex;
use crate::fmi::model::{DefaultExperiment, Values, Variable, VariableTable};
use crate::fmi::{Logger, Model, ModelFactory, ModelInfo, Status};
use crate::signals::scenario::{Scenario, Shape, Signal};
use std::path::Path;
use std::sync::Arc;

/// The scenario's file name under `resources/`.
pub const SCENARIO_RESOURCE: &str = "scenario.toml";

/// The model identifier of the reference FMU of the scenario named `name`: `Reference_<name>`
/// with every character that is not an ASCII letter, digit or `_` made `_`.
pub fn model_identifier(name: &str) -> String {
    let clean: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    format!("Reference_{clean}")
}

/// One signal: its kind, the value references of its parameters (in [`Signal`] field order;
/// pulses: the starts first) and of its output.
#[derive(Debug, Clone)]
struct Slots {
    kind: Kind,
    params: Vec<usize>,
    output: usize,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    Constant,
    Step,
    Pulses,
    Ramp,
}

/// Everything static about one reference FMU.
#[derive(Debug)]
pub struct ReferenceSpec {
    pub scenario: Scenario,
    pub info: ModelInfo,
    slots: Vec<Slots>,
}

impl ReferenceSpec {
    /// From the scenario's exact text.
    pub fn from_scenario_text(text: &str) -> Result<Self, String> {
        let scenario = Scenario::parse(text)?;
        if scenario.signals.is_empty() {
            return Err(format!(
                "scenario '{}' has no signals: a reference FMU would have no outputs",
                scenario.name
            ));
        }
        let mut vars = Vec::new();
        let mut pending = Vec::new();
        for (key, sig) in &scenario.signals {
            let (kind, params) = signal_parameters(key, sig);
            let first = vars.len();
            let n = params.len();
            vars.extend(params);
            pending.push((key.clone(), kind, first, n));
        }
        let first_output = vars.len();
        for (key, kind, _, _) in &pending {
            vars.push(signal_output(key, *kind));
        }
        let table =
            VariableTable::new(vars).map_err(|e| format!("reference variable table: {e}"))?;
        let vr = |n: &str| table.vr_of(n).expect("variable just added") as usize;
        let slots = pending
            .iter()
            .enumerate()
            .map(|(k, (_, kind, first, n))| Slots {
                kind: *kind,
                params: (0..*n)
                    .map(|i| vr(&table.variables()[first + i].name))
                    .collect(),
                output: vr(&table.variables()[first_output + k].name),
            })
            .collect();
        let info = model_info(&scenario, text, table);
        Ok(ReferenceSpec {
            scenario,
            info,
            slots,
        })
    }
}

/// The signal `key`'s kind and its parameters, one Real parameter per field (in [`Signal`]
/// field order; pulses: the starts first), started at the scenario's values.
fn signal_parameters(key: &str, sig: &Signal) -> (Kind, Vec<Variable>) {
    let p = |field: &str, v: f64, what: &str| {
        Variable::real_parameter(
            &format!("{key}.{field}"),
            v,
            None,
            &format!("{what} of the signal {key}"),
        )
    };
    match sig {
        Signal::Constant(c) => (Kind::Constant, vec![p("value", *c, "the value")]),
        Signal::Shape(Shape::Step { t, from, to }) => (
            Kind::Step,
            vec![
                p("t", *t, "the step time (s)"),
                p("from", *from, "the value before the step"),
                p("to", *to, "the value from the step time on"),
            ],
        ),
        Signal::Shape(Shape::Pulses {
            start,
            width,
            low,
            high,
        }) => {
            let mut v: Vec<Variable> = start
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    p(
                        &format!("start[{}]", i + 1),
                        *s,
                        &format!("the start time (s) of pulse {}", i + 1),
                    )
                })
                .collect();
            v.push(p("width", *width, "the pulse width (s, > 0)"));
            v.push(p("low", *low, "the value between pulses"));
            v.push(p("high", *high, "the value during a pulse"));
            (Kind::Pulses, v)
        }
        Signal::Shape(Shape::Ramp { t0, t1, from, to }) => (
            Kind::Ramp,
            vec![
                p("t0", *t0, "the ramp's start time (s)"),
                p("t1", *t1, "the ramp's end time (s, after t0)"),
                p("from", *from, "the value up to t0"),
                p("to", *to, "the value from t1 on"),
            ],
        ),
    }
}

/// The output of the signal `key`.
fn signal_output(key: &str, kind: Kind) -> Variable {
    let mut y = Variable::real_output(
        key,
        None,
        &format!(
            "the scenario's signal {key} ({})",
            match kind {
                Kind::Constant => "constant",
                Kind::Step => "step",
                Kind::Pulses => "pulses",
                Kind::Ramp => "ramp",
            }
        ),
    );
    // a function of time and parameters only: no input reaches it
    y.output_dependencies = vec![];
    y.initial_dependencies = vec![];
    y
}

/// The model information of the scenario's reference FMU, whose text `text` salts the GUID.
fn model_info(scenario: &Scenario, text: &str, table: VariableTable) -> ModelInfo {
    let id = model_identifier(&scenario.name);
    ModelInfo {
        model_identifier: id.clone(),
        model_name: id,
        description: format!(
            "the signals of scenario '{}'{}",
            scenario.name,
            if scenario.description.is_empty() {
                String::new()
            } else {
                format!(": {}", scenario.description)
            }
        ),
        variables: table,
        default_experiment: DefaultExperiment {
            start_time: scenario.start_time,
            stop_time: scenario.stop_time,
            tolerance: None,
            step_size: scenario.step,
        },
        documentation_html: documentation(scenario),
        guid_salt: sha256_hex(text.as_bytes()),
        variable_step: true,
    }
}

fn documentation(sc: &Scenario) -> String {
    let mut s = format!(
        "<h2>Reference signals of scenario {}</h2>\n<p>{}</p>\n<p>Each output is one signal of the scenario, \
         evaluated at the instance's time: constant; step (<code>from</code> before <code>t</code>, <code>to</code> from \
         <code>t</code> on); pulses (<code>high</code> on [s, s + width) for each start s, <code>low</code> elsewhere); ramp \
         (<code>from</code> up to t0, linear to <code>to</code> at t1). An event counts as reached 1e-9 max(1, |t|) s before \
         it. Every field of every signal is a parameter, checked at initialisation (finite; width &gt; 0; t1 &gt; t0).</p>\n<ul>\n",
        sc.name.replace('<', "&lt;"),
        sc.description.replace('<', "&lt;")
    );
    for (k, v) in &sc.signals {
        s.push_str(&format!("<li><code>{k}</code>: {v:?}</li>\n"));
    }
    s.push_str("</ul>\n");
    s
}

#[derive(Clone)]
pub struct ReferenceModel {
    spec: Arc<ReferenceSpec>,
    values: Values,
    signals: Vec<Signal>,
    /// The signals were built from the parameters (at initialisation, which validates them);
    /// before it the parameters may hold anything a set allows.
    initialized: bool,
}

impl ReferenceModel {
    /// The signals as the parameters now give them, checked as the scenario reader checks them.
    fn read_signals(&self) -> Result<Vec<Signal>, String> {
        let x = &self.values.real;
        let mut out = Vec::with_capacity(self.spec.slots.len());
        for (slot, key) in self
            .spec
            .slots
            .iter()
            .zip(self.spec.scenario.signals.keys())
        {
            let p: Vec<f64> = slot.params.iter().map(|&vr| x[vr]).collect();
            let sig = match slot.kind {
                Kind::Constant => Signal::Constant(p[0]),
                Kind::Step => Signal::Shape(Shape::Step {
                    t: p[0],
                    from: p[1],
                    to: p[2],
                }),
                Kind::Pulses => {
                    let n = p.len() - 3;
                    Signal::Shape(Shape::Pulses {
                        start: p[..n].to_vec(),
                        width: p[n],
                        low: p[n + 1],
                        high: p[n + 2],
                    })
                }
                Kind::Ramp => Signal::Shape(Shape::Ramp {
                    t0: p[0],
                    t1: p[1],
                    from: p[2],
                    to: p[3],
                }),
            };
            sig.validate(key).map_err(|e| format!("parameters: {e}"))?;
            out.push(sig);
        }
        Ok(out)
    }

    fn write_outputs(&mut self, t: f64) {
        for (slot, sig) in self.spec.slots.iter().zip(&self.signals) {
            self.values.real[slot.output] = sig.at(t);
        }
    }
}

impl Model for ReferenceModel {
    fn info(&self) -> &ModelInfo {
        &self.spec.info
    }
    fn values(&self) -> &Values {
        &self.values
    }
    fn values_mut(&mut self) -> &mut Values {
        &mut self.values
    }
    fn initialize(&mut self, start_time: f64, _log: &Logger) -> Result<(), String> {
        self.signals = self.read_signals()?;
        self.initialized = true;
        self.write_outputs(start_time);
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, _log: &Logger) -> Result<Status, String> {
        self.write_outputs(t + h);
        Ok(Status::Ok)
    }
    fn internal_state(&self) -> Vec<f64> {
        vec![if self.initialized { 1.0 } else { 0.0 }]
    }
    fn set_internal_state(&mut self, s: &[f64]) -> Result<(), String> {
        let [flag] = s else {
            return Err(format!(
                "a reference FMU's state is one flag (initialised), got {} values",
                s.len()
            ));
        };
        // the signals follow from the parameters, which the FMU state holds; before the
        // initialisation validated them they are not built (a state saved then may hold any
        // value a set allowed, e.g. a negative pulse width)
        self.initialized = *flag != 0.0;
        if self.initialized {
            self.signals = self.read_signals()?;
        }
        Ok(())
    }
    fn clone_box(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}

pub struct ReferenceFactory;

impl ModelFactory for ReferenceFactory {
    fn name(&self) -> &str {
        "Reference_<scenario> (signals, from resources/scenario.toml)"
    }

    fn try_instantiate(
        &self,
        guid: &str,
        resources: Option<&Path>,
        _log: &Logger,
    ) -> Option<Result<Box<dyn Model>, String>> {
        let (path, text) = super::resource_text(resources, SCENARIO_RESOURCE, "scenario")?;
        Some((|| {
            let spec = ReferenceSpec::from_scenario_text(&text?)
                .map_err(|e| format!("{}: {e}", path.display()))?;
            super::check_guid(&spec.info.guid(), guid, "scenario", &path)?;
            let spec = Arc::new(spec);
            let values = spec.info.variables.start_values();
            Ok(Box::new(ReferenceModel {
                spec,
                values,
                signals: Vec::new(),
                initialized: false,
            }) as Box<dyn Model>)
        })())
    }
}

#[cfg(feature = "host")]
/// Packages the reference FMU of a scenario (its exact text goes into `resources/`) into
/// `out_dir/Reference_<name>.fmu`.
pub fn export(
    scenario_text: &str,
    runtime: &Path,
    out_dir: &Path,
) -> Result<(std::path::PathBuf, ReferenceSpec), String> {
    export_as(
        scenario_text,
        runtime,
        out_dir,
        crate::fmi::FmiVersion::Fmi2,
    )
}

#[cfg(feature = "host")]
/// [`export`] in either FMI version (FMI 3.0: `<id>-fmi3.fmu`).
pub fn export_as(
    scenario_text: &str,
    runtime: &Path,
    out_dir: &Path,
    fmi_version: crate::fmi::FmiVersion,
) -> Result<(std::path::PathBuf, ReferenceSpec), String> {
    let spec = ReferenceSpec::from_scenario_text(scenario_text)?;
    let path = super::package_with_resource(
        &spec.info,
        runtime,
        out_dir,
        SCENARIO_RESOURCE,
        scenario_text,
        fmi_version,
    )?;
    Ok((path, spec))
}
