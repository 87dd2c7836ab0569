//! The controller's FMU state holds what the limits add (the anti-windup deviation and the last
//! command the acceleration limits start from): saved in the middle of a saturated separation
//! step, serialised, restored in a fresh instance of another process's kind (a new instance,
//! the bytes only), the run continues bit for bit as the original one; and so it does when the
//! instance that reads the bytes had other limits, or was never initialised: the limits are part
//! of the state.

mod common;

use cluster_lpv::cosim::{Fmu, Slave};
use common::*;

fn limit(fmu: &Fmu, s: &mut Slave, aw: i32) {
    let vr = |n: &str| fmu.vr(n).unwrap();
    s.set_real(
        &[
            vr("v_max_translation"),
            vr("v_max_rotation"),
            vr("a_max_translation"),
            vr("a_max_rotation"),
        ],
        &[1.0, 2.0, 2.0, 4.0],
    )
    .unwrap();
    s.set_integer(&[vr("anti_windup")], &[aw]).unwrap();
}

#[test]
fn a_saved_state_continues_bit_for_bit_with_limits_and_anti_windup() {
    let plant = Fmu::load(&plant_fmu()).unwrap();
    for (name, aw) in [("lpv2-any-heading-limited", 2), ("lpv1", 1), ("pi", 1)] {
        let fmu = Fmu::load(&controller_fmu(name)).unwrap();
        let mk = |tag: &str| {
            let mut c = fmu.instantiate(tag, false).unwrap();
            limit(&fmu, &mut c, aw);
            let mut p = plant.instantiate(&format!("{tag}-p"), false).unwrap();
            let pv = |n: &str| plant.vr(n).unwrap();
            p.set_real(
                &[pv("v_max_translation"), pv("v_max_rotation")],
                &[1.0, 2.0],
            )
            .unwrap();
            HandLoop::new(&fmu, &plant, c, p)
        };
        let mut a = mk("a");
        a.separation(0.0, 700); // into the saturated separation step
        let saved = a.save();
        let ahead = a.separation(0.7, 800);
        let mut b = mk("b");
        b.restore(&saved);
        let again = b.separation(0.7, 800);
        assert_eq!(ahead, again, "{name}: the restored run differs");
        // and the state held something: the commands were at the limits
        assert!(
            ahead
                .iter()
                .any(|u| u.iter().any(|x| (x.abs() - 1.0).abs() < 1e-12)),
            "{name}"
        );
    }
}

#[test]
fn the_limits_come_with_the_state_into_an_instance_with_other_or_no_settings() {
    let plant = Fmu::load(&plant_fmu()).unwrap();
    for (name, aw) in [("lpv2-any-heading-limited", 2), ("pi", 1)] {
        let fmu = Fmu::load(&controller_fmu(name)).unwrap();
        let plant_limited = |tag: &str| {
            let mut p = plant.instantiate(tag, false).unwrap();
            let pv = |n: &str| plant.vr(n).unwrap();
            p.set_real(
                &[pv("v_max_translation"), pv("v_max_rotation")],
                &[1.0, 2.0],
            )
            .unwrap();
            p
        };
        let mut c = fmu.instantiate("a", false).unwrap();
        limit(&fmu, &mut c, aw);
        let mut a = HandLoop::new(&fmu, &plant, c, plant_limited("a-p"));
        a.separation(0.0, 700);
        let saved = a.save();
        let ahead = a.separation(0.7, 300);
        // (1) initialised with the defaults (no limits, no anti-windup); (2) never initialised
        for initialise in [true, false] {
            let c = fmu.instantiate("b", false).unwrap();
            let p = plant.instantiate("b-p", false).unwrap();
            let mut b = if initialise {
                HandLoop::new(&fmu, &plant, c, p)
            } else {
                HandLoop::as_they_are(&fmu, &plant, c, p)
            };
            b.restore(&saved);
            let again = b.separation(0.7, 300);
            assert_eq!(
                ahead,
                again,
                "{name}, restored into an instance {}: the run differs",
                if initialise {
                    "initialised without limits"
                } else {
                    "never initialised"
                }
            );
        }
        // the commands were at the limits there, so a run without them would differ
        assert!(
            ahead
                .iter()
                .any(|u| u.iter().any(|x| (x.abs() - 1.0).abs() < 1e-12)),
            "{name}"
        );
    }
}
