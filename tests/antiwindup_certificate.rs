//! The anti-windup compensator of each limited preset carries a certificate that holds when
//! recomputed without the solver (`aw_design::verify`: the LMIs at every design-grid point and
//! at a 3x denser grid, the sector condition's reach, the decay of the deviation loop), and
//! the same check rejects a compensator that is not the designed one. (The independent numpy
//! check of the same certificate: python_harness/tests/test_limits_reference.py.)

mod common;

use cluster_lpv::lpv::artifact::{Artifact, ControllerData, LpvData};
use cluster_lpv::lpv::aw_design;
use common::*;

fn limited(name: &str) -> LpvData {
    let text = std::fs::read_to_string(artifact_path(name)).unwrap();
    match Artifact::from_json(&text).unwrap().controller {
        ControllerData::Lpv(l) => l,
        ControllerData::Pi(_) | ControllerData::Pi3(_) => panic!("{name} is an LPV design"),
    }
}

#[test]
fn the_committed_certificates_hold() {
    for name in LIMITED {
        let l = limited(name);
        let aw = l
            .anti_windup
            .as_ref()
            .expect("a limited preset carries a compensator");
        let check = aw_design::verify(&l.model, &l.grid, aw).unwrap();
        println!("{name}: {check:?}");
        assert!(check.passed(aw.decay_rate), "{name}: {check:?}");
        // recorded by synth, and what the check finds now
        assert_eq!(aw.verification.as_ref(), Some(&check), "{name}");
        // the region reaches a separation deviation of more than a metre at 3 m/s
        assert!(aw.radii[3] > 1.0, "{name}: {:?}", aw.radii);
    }
}

#[test]
fn a_compensator_that_is_not_the_designed_one_is_rejected() {
    let l = limited("lpv2-any-heading-limited");
    let aw = l.anti_windup.clone().unwrap();
    for (what, k) in [
        (
            "twice the gain",
            aw.gain.iter().map(|x| 2.0 * x).collect::<Vec<_>>(),
        ),
        ("the opposite sign", aw.gain.iter().map(|x| -x).collect()),
        ("a tenth of it", aw.gain.iter().map(|x| 0.1 * x).collect()),
    ] {
        let bad = cluster_lpv::lpv::artifact::AntiWindupData {
            gain: k,
            ..aw.clone()
        };
        let check = aw_design::verify(&l.model, &l.grid, &bad).unwrap();
        assert!(!check.passed(bad.decay_rate), "{what}: {check:?}");
    }
}
