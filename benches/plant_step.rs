//! Cost of one `fmi2DoStep` of TwoRoverPlant.fmu through the C ABI (target: < 0.5 us).
//! Run: `cargo bench --bench plant_step` (needs the FMU runtime: scripts/build-runtime.sh).

use cluster_lpv::cosim::Fmu;
use criterion::{black_box, criterion_group, criterion_main, Criterion};

fn plant_fmu() -> std::path::PathBuf {
    let runtime = cluster_lpv::fmu::runtime::locate_runtime(None).expect("FMU runtime");
    let dir = std::env::temp_dir().join(format!("cluster-lpv-bench-{}", std::process::id()));
    cluster_lpv::fmu::write_fmu(
        &cluster_lpv::fmu::FmuContents {
            info: cluster_lpv::models::plant::info(),
            binary: &runtime,
            resources: vec![],
            fmi_version: cluster_lpv::fmi::FmiVersion::Fmi2,
        },
        &dir,
    )
    .expect("package")
}

fn bench(c: &mut Criterion) {
    let fmu = Fmu::load(&plant_fmu()).unwrap();
    let mut s = fmu.instantiate("bench", false).unwrap();
    s.initialize(0.0, None).unwrap();
    let vc: Vec<u32> = ["x1", "y1", "theta1", "x2", "y2", "theta2"]
        .iter()
        .map(|n| fmu.vr(&format!("v_cmd.{n}")).unwrap())
        .collect();
    let outs: Vec<u32> = ["xc", "yc", "theta_c", "d", "phi1", "phi2"]
        .iter()
        .map(|n| fmu.vr(&format!("c.{n}")).unwrap())
        .collect();
    s.set_real(&vc, &[0.01, 0.0, 0.001, -0.01, 0.0, 0.0])
        .unwrap();
    let h = 1e-3;
    let mut t = 0.0;
    c.bench_function("plant fmi2DoStep (h = 1 ms)", |b| {
        b.iter(|| {
            s.do_step(black_box(t), black_box(h)).unwrap();
            t += h;
        })
    });
    let mut y = [0.0; 6];
    let u = [0.01, 0.0, 0.001, -0.01, 0.0, 0.0];
    c.bench_function("plant set v_cmd + fmi2DoStep + get c", |b| {
        b.iter(|| {
            s.set_real(&vc, black_box(&u)).unwrap();
            s.do_step(t, h).unwrap();
            s.get_real_into(&outs, &mut y).unwrap();
            t += h;
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
