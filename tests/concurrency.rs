//! Instances stepped concurrently from several threads give bit-identical results to the same
//! runs done one after another (one shared library, many instances: the instance registry and
//! the models' statics are shared), and FMUs of different models in one process do not
//! interfere.

mod common;

use cluster_lpv::cosim::{Fmu, Slave};
use common::*;

/// A closed loop driven by hand, `n` steps, a reference that depends on `k` so every thread's
/// run differs; returns the plant's c.* trace.
fn closed_loop(
    ctrl_fmu: &Fmu,
    plant_fmu: &Fmu,
    c: Slave,
    p: Slave,
    k: usize,
    n: usize,
) -> Vec<f64> {
    let mut l = HandLoop::new(ctrl_fmu, plant_fmu, c, p);
    let reference = [
        0.0,
        0.0,
        0.2 + 0.1 * k as f64,
        1.0 + 0.5 * k as f64,
        0.0,
        0.0,
    ];
    (0..n)
        .flat_map(|i| l.step(i as f64 * 1e-3, &reference))
        .collect()
}

#[test]
fn concurrent_instances_are_bit_identical_to_sequential_runs() {
    let ctrl = Fmu::load(&controller_fmu("lpv2")).unwrap();
    let plant = Fmu::load(&plant_fmu()).unwrap();
    let threads = 6;
    let n = 3000;
    let sequential: Vec<Vec<f64>> = (0..threads)
        .map(|k| {
            closed_loop(
                &ctrl,
                &plant,
                ctrl.instantiate(&format!("c{k}"), false).unwrap(),
                plant.instantiate(&format!("p{k}"), false).unwrap(),
                k,
                n,
            )
        })
        .collect();
    let pairs: Vec<(Slave, Slave)> = (0..threads)
        .map(|k| {
            (
                ctrl.instantiate(&format!("tc{k}"), false).unwrap(),
                plant.instantiate(&format!("tp{k}"), false).unwrap(),
            )
        })
        .collect();
    let concurrent: Vec<Vec<f64>> = std::thread::scope(|s| {
        let handles: Vec<_> = pairs
            .into_iter()
            .enumerate()
            .map(|(k, (c, p))| {
                let (ctrl, plant) = (&ctrl, &plant);
                s.spawn(move || closed_loop(ctrl, plant, c, p, k, n))
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for k in 0..threads {
        assert!(
            sequential[k] == concurrent[k],
            "thread {k} differs from its sequential run"
        );
    }
    assert!(
        sequential[0] != sequential[1],
        "the runs differ from each other"
    );
}

#[test]
fn different_models_in_one_process_do_not_interfere() {
    // LPV1 and LPV2 share the runtime binary but are separate FMUs (separate copies loaded);
    // interleaving their instances changes nothing.
    let f1 = Fmu::load(&controller_fmu("lpv1")).unwrap();
    let f2 = Fmu::load(&controller_fmu("lpv2")).unwrap();
    let plant = Fmu::load(&plant_fmu()).unwrap();
    let alone1 = closed_loop(
        &f1,
        &plant,
        f1.instantiate("a", false).unwrap(),
        plant.instantiate("pa", false).unwrap(),
        1,
        1500,
    );
    let alone2 = closed_loop(
        &f2,
        &plant,
        f2.instantiate("b", false).unwrap(),
        plant.instantiate("pb", false).unwrap(),
        1,
        1500,
    );
    let (together1, together2) = std::thread::scope(|s| {
        let h1 = s.spawn(|| {
            closed_loop(
                &f1,
                &plant,
                f1.instantiate("c", false).unwrap(),
                plant.instantiate("pc", false).unwrap(),
                1,
                1500,
            )
        });
        let h2 = s.spawn(|| {
            closed_loop(
                &f2,
                &plant,
                f2.instantiate("d", false).unwrap(),
                plant.instantiate("pd", false).unwrap(),
                1,
                1500,
            )
        });
        (h1.join().unwrap(), h2.join().unwrap())
    });
    assert!(alone1 == together1 && alone2 == together2);
    assert!(alone1 != alone2, "LPV1 and LPV2 are different controllers");
}
