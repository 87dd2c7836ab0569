//! `VanDerPol`: the Van der Pol oscillator `x0' = x1`, `x1' = mu (1 - x0^2) x1 - x0`, advanced by
//! one explicit Euler step per communication step, as the Reference-FMUs' VanDerPol does in
//! co-simulation. A diagnostic model, not shipped in `dist/`: the yardstick of the plant's step
//! cost (two states and a few flops, on the same runtime, through the same C ABI loop;
//! docs/benchmarks.md).

use crate::fmi::model::{DefaultExperiment, Variable, VariableTable};
use crate::fmi::unload::UnloadCell;
use crate::fmi::{Logger, Model, ModelFactory, ModelInfo, Status};
use std::path::Path;

pub const MODEL_IDENTIFIER: &str = "VanDerPol";

fn build_info() -> ModelInfo {
    let mut x0 = Variable::real_output("x0", None, "position");
    x0.initial_dependencies = vec![];
    let mut x1 = Variable::real_output("x1", None, "velocity");
    x1.initial_dependencies = vec![];
    let vars = vec![
        Variable::real_parameter("mu", 1.0, None, "damping parameter"),
        x0,
        x1,
    ];
    ModelInfo {
        model_identifier: MODEL_IDENTIFIER.into(),
        model_name: MODEL_IDENTIFIER.into(),
        description: "Van der Pol oscillator, one explicit Euler step per communication step (diagnostic model for step-cost comparisons)".into(),
        variables: VariableTable::new(vars).expect("vanderpol table"),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 20.0,
            tolerance: None,
            step_size: 1e-3,
        },
        documentation_html: "<p>x0' = x1, x1' = mu (1 - x0^2) x1 - x0; x(0) = (2, 0); one explicit Euler step per communication step.</p>".into(),
        guid_salt: String::new(),
        variable_step: true,
    }
}

static INFO: UnloadCell<ModelInfo> = UnloadCell::new(build_info);

pub fn info() -> &'static ModelInfo {
    INFO.get(|| unsafe { INFO.release() })
}

#[derive(Clone)]
pub struct VanDerPol {
    values: crate::fmi::model::Values,
    x: [f64; 2],
}

impl VanDerPol {
    fn write(&mut self) {
        self.values.real[1] = self.x[0];
        self.values.real[2] = self.x[1];
    }
}

impl Model for VanDerPol {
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
        let mu = self.values.real[0];
        if !mu.is_finite() {
            return Err(format!("parameter mu = {mu} is not finite"));
        }
        self.x = [2.0, 0.0];
        self.write();
        Ok(())
    }
    fn do_step(&mut self, _t: f64, h: f64, _log: &Logger) -> Result<Status, String> {
        let mu = self.values.real[0];
        let [x0, x1] = self.x;
        let next = [x0 + h * x1, x1 + h * (mu * (1.0 - x0 * x0) * x1 - x0)];
        if !(next[0].is_finite() && next[1].is_finite()) {
            return Err("the state left the finite range".into());
        }
        self.x = next;
        self.write();
        Ok(Status::Ok)
    }
    fn internal_state(&self) -> Vec<f64> {
        self.x.to_vec()
    }
    fn set_internal_state(&mut self, s: &[f64]) -> Result<(), String> {
        if s.len() != 2 {
            return Err(format!("VanDerPol has 2 state values, got {}", s.len()));
        }
        self.x = [s[0], s[1]];
        Ok(())
    }
    fn clone_box(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}

pub struct VanDerPolFactory;

impl ModelFactory for VanDerPolFactory {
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
            Ok(Box::new(VanDerPol {
                values: info().variables.start_values(),
                x: [2.0, 0.0],
            }) as Box<dyn Model>)
        })
    }
}
