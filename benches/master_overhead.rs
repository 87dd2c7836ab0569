//! The native master's own cost per communication step, on two Feedthrough FMUs (y = u) in a
//! chain, so that the FMUs' work does not hide it; and the same count of raw calls through the
//! importer without the master, for comparison. Prints figures; asserts nothing.
//! Run: `cargo bench --bench master_overhead` (needs the FMU runtime: scripts/build-runtime.sh).

use cluster_lpv::cosim::{master, Fmu, Scenario};
use std::time::Instant;

const SCENARIO: &str = r#"
name = "feedthrough-loop"
stop_time = 100.0
step = 0.001
auto_connect = false
connections = [["Feedthrough.y", "Feedthrough_2.u"]]
[signals]
"Feedthrough.u" = { kind = "ramp", t0 = 0.0, t1 = 100.0, from = 0.0, to = 1.0 }
"#;

fn main() {
    let runtime = cluster_lpv::fmu::runtime::locate_runtime(None).expect("FMU runtime");
    let dir = std::env::temp_dir().join(format!("cluster-lpv-bench-ft-{}", std::process::id()));
    let ft = cluster_lpv::fmu::write_fmu(
        &cluster_lpv::fmu::FmuContents {
            info: cluster_lpv::models::feedthrough::info(),
            binary: &runtime,
            resources: vec![],
            fmi_version: cluster_lpv::fmi::FmiVersion::Fmi2,
        },
        &dir,
    )
    .expect("package Feedthrough");
    let sc = Scenario::parse(SCENARIO).unwrap();
    let n = sc.n_steps();
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let mut ps = master::load(&[ft.clone(), ft.clone()]).unwrap(); // unzip and dlopen: not timed
        let start = Instant::now();
        let r = master::run(&mut ps, &sc, Default::default(), None).unwrap();
        best = best.min(start.elapsed().as_secs_f64());
        assert_eq!(r.trace.rows(), n + 1);
    }
    println!("native master, 2 Feedthrough FMUs in a chain, {n} steps: {:.3} us per communication step (best of 3; per step: set the signal, 1 link, 2 records, 2 doSteps)", best / n as f64 * 1e6);

    // The bare calls the master makes per step, without the master.
    let fmu = Fmu::load(&ft).unwrap();
    let mut a = fmu.instantiate("a", false).unwrap();
    let mut b = fmu.instantiate("b", false).unwrap();
    a.initialize(0.0, None).unwrap();
    b.initialize(0.0, None).unwrap();
    let (u, y) = (fmu.vr("u").unwrap(), fmu.vr("y").unwrap());
    let mut buf = [0.0];
    let start = Instant::now();
    for k in 0..n {
        let t = k as f64 * 1e-3;
        a.set_real(&[u], &[t / 100.0]).unwrap();
        a.get_real_into(&[y], &mut buf).unwrap();
        b.set_real(&[u], &buf).unwrap();
        a.get_real_into(&[y], &mut buf).unwrap();
        b.get_real_into(&[y], &mut buf).unwrap();
        a.do_step(t, 1e-3).unwrap();
        b.do_step(t, 1e-3).unwrap();
    }
    let raw = start.elapsed().as_secs_f64() / n as f64 * 1e6;
    println!("the same FMI calls in a bare loop: {raw:.3} us per step");
    std::fs::remove_dir_all(&dir).ok();
}
