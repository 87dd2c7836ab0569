//! One measurement per communication step: the controller FMU reads and checks its inputs,
//! schedules and computes the error and the Jacobian once per set of inputs, when the instance
//! refreshes the outputs of a get after a set, and the step that follows reuses it; with `rho`
//! moving every step, `K(rho)` is evaluated once per step and no discrete matrices are formed
//! (the exponential is applied to the state), at fixed `rho` they are formed once. Driven
//! through the FMI runtime's own instance (the state machine the C ABI calls), with the model
//! wrapped only to read its counters. Also: an FMU-state restore swaps the state, not the law
//! (the law is never rebuilt from the artifact), and the run continues bit for bit.

use cluster_lpv::fmi::model::Values;
use cluster_lpv::fmi::types::Status;
use cluster_lpv::fmi::{Instance, Logger, Model, ModelInfo};
use cluster_lpv::models::controller::{ControllerModel, ControllerSpec, Counts};
use std::sync::{Arc, Mutex};

struct Counting {
    inner: ControllerModel,
    seen: Arc<Mutex<Counts>>,
}

impl Counting {
    fn note(&self) {
        *self.seen.lock().unwrap() = self.inner.counts();
    }
}

impl Model for Counting {
    fn info(&self) -> &ModelInfo {
        self.inner.info()
    }
    fn values(&self) -> &Values {
        self.inner.values()
    }
    fn values_mut(&mut self) -> &mut Values {
        self.inner.values_mut()
    }
    fn initialize(&mut self, t: f64, log: &Logger) -> Result<(), String> {
        let r = self.inner.initialize(t, log);
        self.note();
        r
    }
    fn update_outputs(&mut self, log: &Logger) -> Result<(), String> {
        let r = self.inner.update_outputs(log);
        self.note();
        r
    }
    fn do_step(&mut self, t: f64, h: f64, log: &Logger) -> Result<Status, String> {
        let r = self.inner.do_step(t, h, log);
        self.note();
        r
    }
    fn internal_state(&self) -> Vec<f64> {
        self.inner.internal_state()
    }
    fn set_internal_state(&mut self, s: &[f64]) -> Result<(), String> {
        let r = self.inner.set_internal_state(s);
        self.note();
        r
    }
    fn clone_box(&self) -> Box<dyn Model> {
        Box::new(Counting {
            inner: self.inner.clone(),
            seen: self.seen.clone(),
        })
    }
}

fn instance(preset: &str) -> (Instance, Arc<Mutex<Counts>>, Arc<ControllerSpec>) {
    let path = format!(
        "{}/controllers/{preset}.controller.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let spec = Arc::new(
        ControllerSpec::from_artifact_text(&std::fs::read_to_string(path).unwrap()).unwrap(),
    );
    let seen = Arc::new(Mutex::new(Counts::default()));
    let model = Counting {
        inner: ControllerModel::new(spec.clone()).unwrap(),
        seen: seen.clone(),
    };
    let logger = Logger::new(None, std::ptr::null_mut(), "counted", false);
    (Instance::new(Box::new(model), logger), seen, spec)
}

fn vr(spec: &ControllerSpec, name: &str) -> u32 {
    spec.info
        .variables
        .vr_of(name)
        .unwrap_or_else(|| panic!("{name}"))
}

#[test]
fn each_communication_step_measures_once() {
    for preset in ["lpv2-any-heading", "lpv2", "pi"] {
        let (mut inst, seen, spec) = instance(preset);
        assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
        assert_eq!(inst.enter_initialization_mode(), Status::Ok);
        let c = [vr(&spec, "c.d"), vr(&spec, "c.theta_c")];
        let v_cmd: Vec<u32> = ["x1", "y1", "theta1", "x2", "y2", "theta2"]
            .iter()
            .map(|n| vr(&spec, &format!("v_cmd.{n}")))
            .collect();
        assert_eq!(inst.set_real("fmi2SetReal", &c, &[1.0, 0.0]), Status::Ok);
        assert_eq!(inst.exit_initialization_mode(), Status::Ok);
        let after_init = *seen.lock().unwrap();
        let h = 1e-3;
        let n = 200;
        let mut out = vec![0.0; 6];
        for k in 0..n {
            // the formation opens and turns: rho moves every step
            let t = k as f64 * h;
            assert_eq!(
                inst.set_real("fmi2SetReal", &c, &[1.0 + 0.5 * t, 0.3 * t]),
                Status::Ok
            );
            assert_eq!(inst.get_real("fmi2GetReal", &v_cmd, &mut out), Status::Ok);
            assert_eq!(inst.do_step(t, h, true), Status::Ok, "{preset} at step {k}");
        }
        let end = *seen.lock().unwrap();
        let measured = end.measurements - after_init.measurements;
        println!(
            "{preset}: {measured} measurements, {} evaluations, {} discretisations in {n} steps",
            end.law.evaluations - after_init.law.evaluations,
            end.law.discretisations - after_init.law.discretisations
        );
        assert_eq!(
            measured, n as u64,
            "{preset}: one measurement per communication step"
        );
        if preset != "pi" {
            // one evaluation of K(rho) per measurement where rho moved: every step but the
            // first, whose inputs are those of the initialisation
            assert_eq!(
                end.law.evaluations - after_init.law.evaluations,
                n as u64 - 1,
                "{preset}"
            );
            // both parts change with d (LPV2's weights): every step applies the exponential
            // to each part's state, none forms Phi, Gamma
            assert_eq!(
                end.law.actions - after_init.law.actions,
                2 * n as u64,
                "{preset}"
            );
            assert_eq!(
                end.law.discretisations, after_init.law.discretisations,
                "{preset}"
            );
        }
        // a step without a new set reuses the measurement too; it is the second step with the
        // same matrices, so each part forms its discrete pair, and the next ones reuse it
        let t = n as f64 * h;
        assert_eq!(inst.do_step(t, h, true), Status::Ok);
        assert_eq!(inst.do_step(t + h, h, true), Status::Ok);
        if preset != "pi" {
            let now = seen.lock().unwrap().law;
            assert_eq!(now.discretisations - end.law.discretisations, 2, "{preset}");
            assert_eq!(now.actions, end.law.actions, "{preset}");
        }
        assert_eq!(
            seen.lock().unwrap().measurements,
            end.measurements,
            "{preset}"
        );
    }
}

#[test]
fn a_restored_state_continues_bit_for_bit_without_rebuilding_the_law() {
    let (mut inst, seen, spec) = instance("lpv2-any-heading");
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    let c = [vr(&spec, "c.d"), vr(&spec, "c.theta_c")];
    let v_cmd: Vec<u32> = ["x1", "y1", "theta1", "x2", "y2", "theta2"]
        .iter()
        .map(|n| vr(&spec, &format!("v_cmd.{n}")))
        .collect();
    assert_eq!(inst.set_real("fmi2SetReal", &c, &[1.0, 0.0]), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let h = 1e-3;
    let run = |inst: &mut Instance, from: usize, n: usize| -> Vec<f64> {
        let mut trace = Vec::new();
        let mut out = vec![0.0; 6];
        for k in from..from + n {
            let t = k as f64 * h;
            assert_eq!(
                inst.set_real("fmi2SetReal", &c, &[1.0 + 0.5 * t, 0.3 * t]),
                Status::Ok
            );
            assert_eq!(inst.get_real("fmi2GetReal", &v_cmd, &mut out), Status::Ok);
            assert_eq!(inst.do_step(t, h, true), Status::Ok);
            trace.extend_from_slice(&out);
        }
        trace
    };
    run(&mut inst, 0, 10);
    let saved = inst.save_state();
    // the counters travel with the saved model: those at the save
    let m_saved = seen.lock().unwrap().measurements;
    let first = run(&mut inst, 10, 20);
    inst.restore_state(&saved);
    let again = run(&mut inst, 10, 20);
    assert_eq!(first, again, "the restored run differs");
    assert_eq!(seen.lock().unwrap().measurements - m_saved, 20);
}
