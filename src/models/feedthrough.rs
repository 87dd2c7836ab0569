//! `Feedthrough`: `y = u`, no state. A diagnostic model, not shipped in `dist/`: the
//! co-simulation masters' own cost per step is measured on a pair of these (the FMUs do no
//! work that could hide it).

use crate::fmi::model::{DefaultExperiment, Variable, VariableTable};
use crate::fmi::unload::UnloadCell;
use crate::fmi::{Logger, Model, ModelFactory, ModelInfo, Status};
use std::path::Path;

pub const MODEL_IDENTIFIER: &str = "Feedthrough";

fn build_info() -> ModelInfo {
    let mut y = Variable::real_output("y", None, "y = u");
    y.output_dependencies = vec![0];
    y.initial_dependencies = vec![0];
    let vars = vec![Variable::real_input("u", 0.0, None, "input"), y];
    ModelInfo {
        model_identifier: MODEL_IDENTIFIER.into(),
        model_name: MODEL_IDENTIFIER.into(),
        description: "y = u (diagnostic model for measuring a master's overhead)".into(),
        variables: VariableTable::new(vars).expect("feedthrough table"),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            tolerance: None,
            step_size: 1e-3,
        },
        documentation_html: "<p>y = u, no state.</p>".into(),
        guid_salt: String::new(),
        variable_step: true,
    }
}

static INFO: UnloadCell<ModelInfo> = UnloadCell::new(build_info);

pub fn info() -> &'static ModelInfo {
    INFO.get(|| unsafe { INFO.release() })
}

#[derive(Clone)]
pub struct Feedthrough {
    values: crate::fmi::model::Values,
}

impl Model for Feedthrough {
    fn info(&self) -> &ModelInfo {
        info()
    }
    fn values(&self) -> &crate::fmi::model::Values {
        &self.values
    }
    fn values_mut(&mut self) -> &mut crate::fmi::model::Values {
        &mut self.values
    }
    fn initialize(&mut self, _t: f64, _log: &Logger) -> Result<(), String> {
        self.values.real[1] = self.values.real[0];
        Ok(())
    }
    fn update_outputs(&mut self, _log: &Logger) -> Result<(), String> {
        self.values.real[1] = self.values.real[0];
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64, _log: &Logger) -> Result<Status, String> {
        self.values.real[1] = self.values.real[0];
        Ok(Status::Ok)
    }
    fn internal_state(&self) -> Vec<f64> {
        Vec::new()
    }
    fn set_internal_state(&mut self, s: &[f64]) -> Result<(), String> {
        if s.is_empty() {
            Ok(())
        } else {
            Err(format!(
                "Feedthrough has no internal state, got {} values",
                s.len()
            ))
        }
    }
    fn clone_box(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}

pub struct FeedthroughFactory;

impl ModelFactory for FeedthroughFactory {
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
            Ok(Box::new(Feedthrough {
                values: info().variables.start_values(),
            }) as Box<dyn Model>)
        })
    }
}
