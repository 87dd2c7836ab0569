//! Memory workloads for valgrind (scripts/test.sh runs this binary under
//! `valgrind --leak-check=full --errors-for-leak-kinds=definite --error-exitcode=99`, which then
//! fails on any definite leak or invalid read/write), and by itself (`cargo test`) a check
//! that memory does not grow over 10^6 co-simulation steps.
//!
//!   memcheck [all|cosim|cycles|states|growth]

#[path = "../common/mod.rs"]
mod common;

use cluster_lpv::cosim::{master, Fmu};
use common::*;

fn rss_kib() -> u64 {
    let s = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: u64 = s
        .split_whitespace()
        .nth(1)
        .and_then(|x| x.parse().ok())
        .unwrap_or(0);
    pages * 4
}

/// The paper co-simulation of each controller FMU with the plant (native master) over its
/// first 6 s (the first heading pulse and its return, with K(rho) rescheduled as rho moves:
/// every code path of a step has run thousands of times, and valgrind reports a fault or a leak
/// of the first; 12 s, with the separation step, ran the same paths for twice valgrind's time);
/// the limited presets (without limits the unlimited ones' code, bit for bit) with the rovers'
/// limits on both FMUs, so that the allocation and the compensator run.
fn cosim() {
    let mut sc = scenario("paper");
    sc.stop_time = 6.0;
    let mut limited = sc.clone();
    for (k, v) in [
        ("v_max_translation", 1.0),
        ("v_max_rotation", 2.0),
        ("a_max_translation", 2.0),
        ("a_max_rotation", 4.0),
    ] {
        limited
            .parameters
            .insert(k.into(), cluster_lpv::cosim::scenario::ParamValue::Real(v));
    }
    for name in PRESETS {
        let sc = if LIMITED.contains(&name) {
            &limited
        } else {
            &sc
        };
        let r = master::simulate(
            &[controller_fmu(name), plant_fmu()],
            sc,
            Default::default(),
            None,
        )
        .expect("co-simulation");
        assert_eq!(r.trace.rows(), sc.n_steps() + 1);
    }
    // the closed loop with the scenario's signals from the reference FMU (as in an SSP package)
    let mut alone = sc.clone();
    alone.signals.clear();
    let r = master::simulate(
        &[reference_fmu(), controller_fmu("lpv2"), plant_fmu()],
        &alone,
        Default::default(),
        None,
    )
    .expect("co-simulation with the reference FMU");
    assert_eq!(r.trace.rows(), sc.n_steps() + 1);
    // FMI 3.0: the same runtime behind the other C ABI, alone and mixed with FMI 2.0
    for fmus in [
        vec![
            fmi3(&reference_fmu()),
            fmi3(&controller_fmu("lpv2-any-heading")),
            fmi3(&plant_fmu()),
        ],
        vec![fmi3(&controller_fmu("pi")), plant_fmu()],
    ] {
        let sc = if fmus.len() == 3 { &alone } else { &sc };
        let r =
            master::simulate(&fmus, sc, Default::default(), None).expect("FMI 3.0 co-simulation");
        assert_eq!(r.trace.rows(), sc.n_steps() + 1);
    }
    println!(
        "cosim: {} paper co-simulations over 6 s done ({} with limits, 2 of them FMI 3.0)",
        PRESETS.len() + 3,
        LIMITED.len()
    );
}

/// How many cycles: enough that a leak of one cycle is hundreds of blocks, few enough that
/// valgrind's time stays lean (1000 took most of the memcheck phase).
const CYCLES: usize = 300;

/// Instantiate/initialise/free cycles of each FMU, [`CYCLES`] of them: any leak of a cycle
/// shows as `CYCLES` times its bytes.
fn cycles() {
    for path in [
        plant_fmu(),
        controller_fmu("lpv2"),
        controller_fmu("pi"),
        reference_fmu(),
        fmi3(&plant_fmu()),
        fmi3(&controller_fmu("lpv2")),
        fmi3(&reference_fmu()),
    ] {
        let fmu = Fmu::load(&path).unwrap();
        for k in 0..CYCLES {
            let mut s = fmu.instantiate(&format!("i{k}"), false).unwrap();
            s.initialize(0.0, None).unwrap();
            s.do_step(0.0, 1e-3).unwrap();
        }
        // refused instantiations (wrong GUID) must not leak either
        for _ in 0..100 {
            assert!(fmu
                .instantiate_with("bad", "{00000000-0000-0000-0000-000000000000}", None, false)
                .is_err());
        }
    }
    println!("cycles: 7 x {CYCLES} instantiate/free (3 of them FMI 3.0)");
}

/// [`CYCLES`] get/set/serialise/deserialise/free cycles of FMU states.
fn states() {
    for path in [
        plant_fmu(),
        controller_fmu("lpv1"),
        fmi3(&controller_fmu("lpv1")),
    ] {
        let fmu = Fmu::load(&path).unwrap();
        let mut s = fmu.instantiate("st", false).unwrap();
        s.initialize(0.0, None).unwrap();
        let mut t = 0.0;
        for _ in 0..CYCLES {
            let st = s.get_fmu_state().unwrap();
            let bytes = s.serialize_fmu_state(&st).unwrap();
            let st2 = s.deserialize_fmu_state(&bytes).unwrap();
            s.do_step(t, 1e-3).unwrap();
            t += 1e-3;
            s.set_fmu_state(&st2).unwrap();
            t -= 1e-3;
            s.free_fmu_state(st).unwrap();
            s.free_fmu_state(st2).unwrap();
            s.do_step(t, 1e-3).unwrap();
            t += 1e-3;
        }
    }
    println!("states: 3 x {CYCLES} save/serialise/restore/free cycles (1 of them FMI 3.0)");
}

/// 10^6 steps of LPV2 + plant on the same two instances (references pulsing every 5 s so
/// the scheduling keeps moving), resident memory sampled along the way.
fn growth() {
    let ctrl = Fmu::load(&controller_fmu("lpv2")).unwrap();
    let plant = Fmu::load(&plant_fmu()).unwrap();
    let mut l = HandLoop::new(
        &ctrl,
        &plant,
        ctrl.instantiate("c", false).unwrap(),
        plant.instantiate("p", false).unwrap(),
    );
    let mut samples = Vec::new();
    for k in 0..1_000_000u64 {
        let on = (k / 5000) % 2 == 1;
        l.step(
            k as f64 * 1e-3,
            &[
                0.0,
                0.0,
                if on { 1.2 } else { 0.1 },
                if on { 4.0 } else { 2.0 },
                0.0,
                0.0,
            ],
        );
        let _ = l.ctrl.take_log();
        if (k + 1) % 100_000 == 0 {
            samples.push(rss_kib());
        }
    }
    println!("growth: RSS every 100,000 steps (KiB): {samples:?}");
    let growth = samples.last().unwrap().saturating_sub(samples[0]);
    // a leak of even 8 bytes per step would show as 7 MB here
    assert!(
        growth < 512,
        "resident memory grew by {growth} KiB from 10^5 to 10^6 steps"
    );
}

fn main() {
    // `cargo test` passes harness flags; take the first argument that is a workload name.
    let what = std::env::args()
        .skip(1)
        .find(|a| ["all", "cosim", "cycles", "states", "growth"].contains(&a.as_str()))
        .unwrap_or_else(|| "growth".into());
    match what.as_str() {
        "cosim" => cosim(),
        "cycles" => cycles(),
        "states" => states(),
        "growth" => growth(),
        _ => {
            cosim();
            cycles();
            states();
        }
    }
}
