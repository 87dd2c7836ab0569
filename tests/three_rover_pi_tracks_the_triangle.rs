//! The three-rover PI (`ClusterLpv_PI3`, controllers/pi3.controller.json) with
//! `ThreeRoverPlant`, both as FMUs (FMI 2.0 and 3.0) in the native master, connected by name
//! only, tracks the triangle scenario (scenarios/triangle.toml: translate, turn, flatten from
//! equilateral to beta = 150 degrees): every error stays within its bound during the ramps,
//! settles after the last one, and ends small; the formation never comes near the singular
//! chart (`out_of_design` stays false). docs/clusters.md, "Three-rover formations", gives the
//! numbers measured here.

use cluster_lpv::cosim::{master, Scenario};
use cluster_lpv::fmi::FmiVersion;
use cluster_lpv::fmu;
use std::path::{Path, PathBuf};

fn export(dir: &Path, v: FmiVersion) -> [PathBuf; 2] {
    let runtime = fmu::runtime::locate_runtime(None)
        .unwrap_or_else(|e| panic!("{e} (scripts/test.sh builds the runtime first)"));
    let root = env!("CARGO_MANIFEST_DIR");
    let text = std::fs::read_to_string(format!("{root}/controllers/pi3.controller.json")).unwrap();
    let (ctrl, spec) = cluster_lpv::models::controller::export_as(&text, &runtime, dir, v).unwrap();
    assert_eq!(spec.info.model_identifier, "ClusterLpv_PI3");
    assert_eq!(spec.robots(), 3);
    let info = cluster_lpv::models::plant::formation_info(3).unwrap();
    let plant = fmu::write_fmu(
        &fmu::FmuContents {
            info,
            binary: &runtime,
            resources: vec![],
            fmi_version: v,
        },
        dir,
    )
    .unwrap();
    [ctrl, plant]
}

fn scenario() -> Scenario {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/triangle.toml");
    Scenario::load(&p).expect("scenarios/triangle.toml loads")
}

/// Largest |e.<name>| over the points with `t0 <= t <= t1`.
fn max_err(t: &[f64], e: &[f64], t0: f64, t1: f64) -> f64 {
    t.iter()
        .zip(e)
        .filter(|(t, _)| (t0..=t1).contains(*t))
        .map(|(_, e)| e.abs())
        .fold(0.0, f64::max)
}

#[test]
fn the_three_rover_pi_tracks_the_triangle_in_both_fmi_versions() {
    let dir = tempfile::tempdir().unwrap();
    let sc = scenario();
    let mut traces = Vec::new();
    for v in [FmiVersion::Fmi2, FmiVersion::Fmi3] {
        let sub = dir.path().join(format!("{v:?}"));
        std::fs::create_dir_all(&sub).unwrap();
        let r = master::simulate(&export(&sub, v), &sc, Default::default(), None)
            .unwrap_or_else(|e| panic!("{v:?}: {e}"));
        // connected by name: nine commands one way, nine cluster outputs the other
        assert_eq!(r.connections.len(), 18, "{:?}", r.connections);
        for k in ["x3", "theta3"] {
            let c = format!("ClusterLpv_PI3.v_cmd.{k} -> ThreeRoverPlant.v_cmd.{k}");
            assert!(r.connections.contains(&c), "{c}: {:?}", r.connections);
        }
        assert!(r
            .connections
            .contains(&"ThreeRoverPlant.c.beta -> ClusterLpv_PI3.c.beta".to_string()));
        assert!(r.messages.is_empty(), "{v:?}: {:?}", r.messages);
        assert_eq!(r.trace.rows(), 3201);
        assert!(r.trace.data.iter().all(|x| x.is_finite()));
        traces.push(r.trace);
    }
    // FMI 2.0 and 3.0 run the same numbers
    assert_eq!(traces[0].data, traces[1].data);
    let tr = &traces[0];
    let t = tr.column("time").unwrap();
    assert!(tr
        .column("out_of_design")
        .unwrap()
        .iter()
        .all(|&x| x == 0.0));
    let e = |n: &str| tr.column(&format!("e.{n}")).unwrap();
    // During the motion (up to 22 s): bounded by what a ramp of that rate costs a PI of
    // bandwidth Kp = 0.817 rad/s (rate / Kp, less as the integrators take over). Measured:
    // 0.516 m, 0.258 m, 0.202 rad, 0.0047 m, 0.202 rad, 0.0002 rad.
    let during = [
        ("xc", 0.6),
        ("yc", 0.3),
        ("theta_c", 0.25),
        ("p", 0.01),
        ("q", 0.01),
        ("beta", 0.25),
        ("phi1", 0.001),
        ("phi2", 0.001),
        ("phi3", 0.001),
    ];
    for (n, bound) in during {
        let m = max_err(&t, &e(n), 0.0, 22.0);
        assert!(m < bound, "max |e.{n}| = {m} over 0..22 s, bound {bound}");
    }
    // Settled: 8.5 s after each ramp ends, the error stays within 5 % of the move (measured:
    // 7.65 s for every ramp, the PI's slow integral mode Ki/Kp = 0.082 rad/s).
    let moves = [
        ("xc", 4.0, 9.0),
        ("yc", 2.0, 9.0),
        ("theta_c", std::f64::consts::FRAC_PI_2, 13.0),
        ("beta", std::f64::consts::FRAC_PI_2, 22.0),
    ];
    for (n, size, end) in moves {
        let m = max_err(&t, &e(n), end + 8.5, 32.0);
        assert!(
            m < 0.05 * size,
            "|e.{n}| = {m} from {} s on, more than 5 % of {size}",
            end + 8.5
        );
    }
    // and the shape and headings end within 2 mm and 0.2 mrad
    for n in ["p", "q"] {
        let last = e(n).last().unwrap().abs();
        assert!(last < 2e-3, "final |e.{n}| = {last}");
    }
    for n in ["phi1", "phi2", "phi3"] {
        let last = e(n).last().unwrap().abs();
        assert!(last < 2e-4, "final |e.{n}| = {last}");
    }
}
