//! Cost of one controller `fmi2DoStep` through the C ABI, and wall time of the paper's 25 s
//! scenario at 1 ms with the native master (two FMUs, CSV included).
//! Absolute figures, to be read against a baseline measured in the same run: for the ratio to
//! an older commit's FMU, `scripts/bench-baseline.sh COMMIT` (benches/controller_vs_baseline.rs).
//! Run: `cargo bench --bench controller_step` (needs the FMU runtime: scripts/build-runtime.sh).

use cluster_lpv::cosim::{master, Fmu, Scenario};
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::path::PathBuf;
use std::time::Instant;

const CLUSTER: [&str; 6] = ["xc", "yc", "theta_c", "d", "phi1", "phi2"];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn fmus() -> (PathBuf, PathBuf) {
    let runtime = cluster_lpv::fmu::runtime::locate_runtime(None).expect("FMU runtime");
    let dir = std::env::temp_dir().join(format!("cluster-lpv-bench-ctrl-{}", std::process::id()));
    let plant = cluster_lpv::fmu::write_fmu(
        &cluster_lpv::fmu::FmuContents {
            info: cluster_lpv::models::plant::info(),
            binary: &runtime,
            resources: vec![],
            fmi_version: cluster_lpv::fmi::FmiVersion::Fmi2,
        },
        &dir,
    )
    .expect("package plant");
    let text = std::fs::read_to_string(root().join("controllers/lpv2.controller.json")).unwrap();
    let (ctrl, _) =
        cluster_lpv::models::controller::export(&text, &runtime, &dir).expect("export LPV2");
    (ctrl, plant)
}

fn bench(c: &mut Criterion) {
    let (ctrl, plant) = fmus();
    let fmu = Fmu::load(&ctrl).unwrap();
    let c_vr: Vec<u32> = CLUSTER
        .iter()
        .map(|n| fmu.vr(&format!("c.{n}")).unwrap())
        .collect();
    let r_vr: Vec<u32> = CLUSTER
        .iter()
        .map(|n| fmu.vr(&format!("c_ref.{n}")).unwrap())
        .collect();
    let h = 1e-3;

    let mut s = fmu.instantiate("fixed", false).unwrap();
    s.initialize(0.0, None).unwrap();
    s.set_real(&r_vr, &[0.1, 0.0, 0.8, 3.0, 0.0, 0.0]).unwrap();
    s.set_real(&c_vr, &[0.0, 0.0, 0.5, 2.0, 0.0, 0.0]).unwrap();
    let mut t = 0.0;
    c.bench_function("LPV2 controller fmi2DoStep, fixed rho (h = 1 ms)", |b| {
        b.iter(|| {
            s.do_step(black_box(t), h).unwrap();
            t += h;
        })
    });

    let mut s = fmu.instantiate("moving", false).unwrap();
    s.initialize(0.0, None).unwrap();
    s.set_real(&r_vr, &[0.1, 0.0, 0.8, 3.0, 0.0, 0.0]).unwrap();
    let mut t = 0.0;
    let mut k = 0u64;
    c.bench_function(
        "LPV2 controller set c + fmi2DoStep, rho changing every step",
        |b| {
            b.iter(|| {
                // heading and d move by 2e-3 per step: beyond rho_tolerance (1e-4) every time
                let x = (k % 500) as f64 * 2e-3;
                s.set_real(&c_vr, &[0.0, 0.0, 0.2 + x, 2.0 + x, 0.0, 0.0])
                    .unwrap();
                s.do_step(black_box(t), h).unwrap();
                t += h;
                k += 1;
            })
        },
    );
    drop(s);

    let sc = Scenario::load(&root().join("scenarios/paper.toml")).unwrap();
    let out = std::env::temp_dir().join(format!(
        "cluster-lpv-bench-trace-{}.csv",
        std::process::id()
    ));
    for name in ["LPV2", "PI"] {
        let ctrl_fmu = if name == "LPV2" {
            ctrl.clone()
        } else {
            let runtime = cluster_lpv::fmu::runtime::locate_runtime(None).unwrap();
            let text =
                std::fs::read_to_string(root().join("controllers/pi.controller.json")).unwrap();
            cluster_lpv::models::controller::export(&text, &runtime, ctrl.parent().unwrap())
                .unwrap()
                .0
        };
        let mut best = f64::INFINITY;
        let mut best_sim = 0.0;
        for _ in 0..3 {
            let start = Instant::now();
            let r = master::simulate(
                &[ctrl_fmu.clone(), plant.clone()],
                &sc,
                Default::default(),
                None,
            )
            .unwrap();
            let sim = start.elapsed().as_secs_f64();
            r.trace.write_csv(&out).unwrap();
            let all = start.elapsed().as_secs_f64();
            if all < best {
                best = all;
                best_sim = sim;
            }
        }
        println!(
            "paper scenario, {name} + plant, 25,000 steps at 1 ms: {best:.3} s wall (co-simulation {best_sim:.3} s, CSV {:.3} s); best of 3",
            best - best_sim
        );
    }
    std::fs::remove_file(&out).ok();
}

criterion_group!(benches, bench);
criterion_main!(benches);
