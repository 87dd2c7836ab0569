//! The diagnostic VanDerPol FMU (the yardstick of the plant's step cost, docs/benchmarks.md)
//! computes what it says: through the C ABI, 2,000 steps of 1 ms equal the explicit Euler
//! recursion of `x0' = x1, x1' = mu (1 - x0^2) x1 - x0` from (2, 0) written here, to the last
//! bit.

mod common;

use cluster_lpv::cosim::Fmu;

fn vanderpol_fmu() -> std::path::PathBuf {
    let runtime = cluster_lpv::fmu::runtime::locate_runtime(None).expect("runtime");
    let dir = std::env::temp_dir().join(format!("cluster-lpv-vdp-{}", std::process::id()));
    cluster_lpv::fmu::write_fmu(
        &cluster_lpv::fmu::FmuContents {
            info: cluster_lpv::models::vanderpol::info(),
            binary: &runtime,
            resources: vec![],
            fmi_version: cluster_lpv::fmi::FmiVersion::Fmi2,
        },
        &dir,
    )
    .expect("package VanDerPol.fmu");
    dir.join("VanDerPol.fmu")
}

#[test]
fn steps_are_the_explicit_euler_recursion() {
    let fmu = Fmu::load(&vanderpol_fmu()).unwrap();
    let mut s = common::started(&fmu);
    let vr = [fmu.vr("x0").unwrap(), fmu.vr("x1").unwrap()];
    let (h, mu) = (1e-3, 1.0);
    let mut x = [2.0f64, 0.0];
    for k in 0..2000 {
        s.do_step(k as f64 * h, h).unwrap();
        x = [
            x[0] + h * x[1],
            x[1] + h * (mu * (1.0 - x[0] * x[0]) * x[1] - x[0]),
        ];
        assert_eq!(s.get_real(&vr).unwrap(), x.to_vec(), "step {k}");
    }
    // the oscillator moved (it is not stuck at its start)
    assert!(x[0] < 1.0 && x[1].abs() > 0.1, "{x:?}");
}
