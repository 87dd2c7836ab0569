//! An LPV controller's FMU state holds the `rho` its `K(rho)` was last evaluated at (with the
//! default `rho_tolerance`, `K` is kept while `rho` moves less): restored, in a fresh instance,
//! the state keeps that schedule: it serialises back to the same bytes, and the run goes on bit
//! for bit as the original one, also while `rho` creeps within the tolerance. (The runtime once
//! forgot the schedule on a restore: the saved `rho` came back as NaN and the next step
//! re-evaluated `K` at the measured `rho`; found by the C build's state test.)

mod common;

use cluster_lpv::cosim::Fmu;
use common::*;

#[test]
fn a_restored_lpv_state_keeps_its_schedule() {
    let plant = Fmu::load(&plant_fmu()).unwrap();
    for name in ["lpv2-any-heading", "lpv1"] {
        let fmu = Fmu::load(&controller_fmu(name)).unwrap();
        let mk = |tag: &str| {
            let c = fmu.instantiate(tag, false).unwrap();
            let p = plant.instantiate(&format!("{tag}-p"), false).unwrap();
            HandLoop::new(&fmu, &plant, c, p)
        };
        let mut a = mk("a");
        // the end of the separation's transient: d still creeps towards 5 m
        a.separation(0.0, 2500);
        let saved = a.save();
        let ahead = a.separation(2.5, 500);
        let mut b = mk("b");
        b.restore(&saved);
        let again_state = b.ctrl.get_fmu_state().unwrap();
        let again_bytes = b.ctrl.serialize_fmu_state(&again_state).unwrap();
        assert!(
            again_bytes == saved.0,
            "{name}: the restored state serialises other bytes (at {:?})",
            again_bytes.iter().zip(&saved.0).position(|(x, y)| x != y)
        );
        let again = b.separation(2.5, 500);
        assert_eq!(ahead, again, "{name}: the restored run differs");
    }
}
