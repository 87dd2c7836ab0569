//! `Terminating`: a diagnostic model that ends the simulation itself, as the Reference-FMUs'
//! `Stair` does: `y = t` while `t < end_time`; the step that would go past `end_time` is not
//! taken, `fmi2DoStep` returns fmi2Discard and `fmi2GetBooleanStatus(fmi2Terminated)` answers
//! true (`fmi2LastSuccessfulTime` = the step's start). With `complete_last_step = true` every
//! step is taken, and from the one that reaches `end_time` on each asks to end the run after it
//! (FMI 3.0: fmi3OK with `terminateSimulation = true`); FMI 2.0 has no such signal, so there the
//! run goes on to its stop time. Not shipped in `dist/`: the masters' handling of self-terminating FMUs is tested on it.

use crate::fmi::model::{DefaultExperiment, Values, Variable, VariableTable};
use crate::fmi::unload::UnloadCell;
use crate::fmi::{Logger, Model, ModelFactory, ModelInfo, Status};
use std::path::Path;

pub const MODEL_IDENTIFIER: &str = "Terminating";

/// Slots in the Real values: the parameter, then the output; in the Boolean values, the mode.
const END_TIME: usize = 0;
const Y: usize = 1;
const COMPLETE: usize = 0;

fn build_info() -> ModelInfo {
    let mut y = Variable::real_output("y", None, "the simulation time, until the FMU ends the run");
    y.output_dependencies = vec![];
    y.initial_dependencies = vec![];
    let vars = vec![
        Variable::real_parameter(
            "end_time",
            9.0,
            None,
            "the FMU ends the simulation at the first step that would pass this time",
        ),
        y,
        Variable::boolean_parameter(
            "complete_last_step",
            false,
            "if true, every step is taken and, from the one reaching end_time on, asks to end the run after it (FMI 3.0 terminateSimulation; FMI 2.0 has no such signal)",
        ),
    ];
    ModelInfo {
        model_identifier: MODEL_IDENTIFIER.into(),
        model_name: MODEL_IDENTIFIER.into(),
        description: "ends the simulation itself at end_time (diagnostic model for masters)".into(),
        variables: VariableTable::new(vars).expect("terminating table"),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: None,
            step_size: 1e-3,
        },
        documentation_html: "<p>y = t; at the first step that would pass <code>end_time</code>, \
            fmi2DoStep returns fmi2Discard and fmi2GetBooleanStatus(fmi2Terminated) is true.</p>"
            .into(),
        guid_salt: String::new(),
        variable_step: true,
    }
}

static INFO: UnloadCell<ModelInfo> = UnloadCell::new(build_info);

pub fn info() -> &'static ModelInfo {
    INFO.get(|| unsafe { INFO.release() })
}

#[derive(Clone)]
pub struct Terminating {
    values: Values,
    ended: bool,
}

impl Model for Terminating {
    fn info(&self) -> &ModelInfo {
        info()
    }
    fn values(&self) -> &Values {
        &self.values
    }
    fn values_mut(&mut self) -> &mut Values {
        &mut self.values
    }
    fn initialize(&mut self, t: f64, _log: &Logger) -> Result<(), String> {
        if !self.values.real[END_TIME].is_finite() {
            return Err(format!(
                "end_time = {} must be finite",
                self.values.real[END_TIME]
            ));
        }
        self.values.real[Y] = t;
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, log: &Logger) -> Result<Status, String> {
        let end = self.values.real[END_TIME];
        let tol = 1e-12 * end.abs().max(1.0);
        if self.values.boolean[COMPLETE] {
            // every step is taken; from the one reaching end_time on, each asks to end the run
            // (a master that ignores the request runs on, and its trace shows it)
            self.values.real[Y] = t + h;
            if !self.ended && t + h >= end - tol {
                self.ended = true;
                log.call(|| {
                    format!(
                        "the step to t = {} reaches end_time = {end}: the simulation ends after it",
                        t + h
                    )
                });
            }
            return Ok(Status::Ok);
        }
        if t + h > end + tol {
            self.ended = true;
            log.call(|| {
                format!(
                    "a step from t = {t} to {} would pass end_time = {end}: the simulation ends here",
                    t + h
                )
            });
            return Ok(Status::Discard);
        }
        self.values.real[Y] = t + h;
        Ok(Status::Ok)
    }
    fn terminated(&self) -> bool {
        self.ended
    }
    fn internal_state(&self) -> Vec<f64> {
        vec![if self.ended { 1.0 } else { 0.0 }]
    }
    fn set_internal_state(&mut self, s: &[f64]) -> Result<(), String> {
        match s {
            [e] if *e == 0.0 || *e == 1.0 => {
                self.ended = *e == 1.0;
                Ok(())
            }
            _ => Err(format!("Terminating keeps one flag (0 or 1), got {s:?}")),
        }
    }
    fn clone_box(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}

pub struct TerminatingFactory;

impl ModelFactory for TerminatingFactory {
    fn name(&self) -> &str {
        MODEL_IDENTIFIER
    }
    fn try_instantiate(
        &self,
        guid: &str,
        _r: Option<&Path>,
        _log: &Logger,
    ) -> Option<Result<Box<dyn Model>, String>> {
        (guid == info().guid()).then(|| {
            Ok(Box::new(Terminating {
                values: info().variables.start_values(),
                ended: false,
            }) as Box<dyn Model>)
        })
    }
}
