//! What the FMI 3.0 layer costs against FMI 2.0, same FMU, same run: one communication step
//! through our importer (set the inputs, `fmi2DoStep` / `fmi3DoStep`, get the outputs) of the
//! plant and of the LPV2 controller at fixed rho (the cheapest steps, where a layer's overhead
//! shows most), five alternating rounds, the median of each printed with the ratio.
//! Run: `cargo bench --bench fmi3_step` (needs the FMU runtime: scripts/build-runtime.sh).

use cluster_lpv::cosim::{Fmu, Slave};
use cluster_lpv::fmi::FmiVersion;
use std::path::PathBuf;
use std::time::Instant;

const ROBOT: [&str; 6] = ["x1", "y1", "theta1", "x2", "y2", "theta2"];
const CLUSTER: [&str; 6] = ["xc", "yc", "theta_c", "d", "phi1", "phi2"];

fn package(v: FmiVersion) -> (PathBuf, PathBuf) {
    let runtime = cluster_lpv::fmu::runtime::locate_runtime(None).expect("FMU runtime");
    let dir = std::env::temp_dir().join(format!("cluster-lpv-bench-fmi3-{}", std::process::id()));
    let plant = cluster_lpv::fmu::write_fmu(
        &cluster_lpv::fmu::FmuContents {
            info: cluster_lpv::models::plant::info(),
            binary: &runtime,
            resources: vec![],
            fmi_version: v,
        },
        &dir,
    )
    .expect("package the plant");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/controllers/lpv2.controller.json"
    ))
    .unwrap();
    let (ctrl, _) =
        cluster_lpv::models::controller::export_as(&text, &runtime, &dir, v).expect("export LPV2");
    (plant, ctrl)
}

fn vrs(f: &Fmu, pre: &str, parts: &[&str]) -> Vec<u32> {
    parts
        .iter()
        .map(|p| f.vr(&format!("{pre}.{p}")).unwrap())
        .collect()
}

/// ns per step over `n` steps of `set(u) + step + get(y)`.
fn time(s: &mut Slave, u_vr: &[u32], u: &[f64], y_vr: &[u32], t: &mut f64, n: usize) -> f64 {
    let mut y = vec![0.0; y_vr.len()];
    let t0 = Instant::now();
    for _ in 0..n {
        s.set_real(u_vr, u).unwrap();
        s.do_step(*t, 1e-3).unwrap();
        s.get_real_into(y_vr, &mut y).unwrap();
        *t += 1e-3;
    }
    std::hint::black_box(&y);
    t0.elapsed().as_secs_f64() * 1e9 / n as f64
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn main() {
    let (p2, c2) = package(FmiVersion::Fmi2);
    let (p3, c3) = package(FmiVersion::Fmi3);
    println!(
        "{:<44} {:>10} {:>10} {:>7}",
        "step (median of 5 rounds)", "FMI 2.0", "FMI 3.0", "3 / 2"
    );
    for (what, f2, f3, inputs, outputs, n) in [
        (
            "plant: set v_cmd, step, get c",
            &p2,
            &p3,
            ("v_cmd", &ROBOT),
            ("c", &CLUSTER),
            200_000,
        ),
        (
            "LPV2 fixed rho: set c, step, get v_cmd",
            &c2,
            &c3,
            ("c", &CLUSTER),
            ("v_cmd", &ROBOT),
            100_000,
        ),
    ] {
        let fmus = [Fmu::load(f2).unwrap(), Fmu::load(f3).unwrap()];
        let mut slaves: Vec<Slave> = fmus
            .iter()
            .map(|f| {
                let mut s = f.instantiate("bench", false).unwrap();
                s.initialize(0.0, None).unwrap();
                s
            })
            .collect();
        let u: Vec<f64> = if inputs.0 == "c" {
            vec![0.0, 0.0, 0.5, 2.0, 0.0, 0.0]
        } else {
            vec![0.01, 0.0, 0.001, -0.01, 0.0, 0.0]
        };
        let mut times = [vec![], vec![]];
        let mut t = [0.0, 0.0];
        for _round in 0..5 {
            for k in 0..2 {
                let f = &fmus[k];
                let (u_vr, y_vr) = (vrs(f, inputs.0, inputs.1), vrs(f, outputs.0, outputs.1));
                times[k].push(time(&mut slaves[k], &u_vr, &u, &y_vr, &mut t[k], n));
            }
        }
        let (a, b) = (median(times[0].clone()), median(times[1].clone()));
        println!("{what:<44} {a:>7.0} ns {b:>7.0} ns {:>7.2}", b / a);
    }
}
