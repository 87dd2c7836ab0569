//! Shared by the integration tests: package the FMUs from the runtime library once per process.
#![allow(dead_code)]

use cluster_lpv::fmu;
use std::path::PathBuf;
use std::sync::OnceLock;

/// Folder holding freshly packaged FMUs for this test process.
pub fn fmu_dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let runtime = fmu::runtime::locate_runtime(None).unwrap_or_else(|e| {
            panic!("{e}\n(the README's test command, scripts/test.sh, builds it first)")
        });
        let dir = std::env::temp_dir().join(format!("cluster-lpv-test-fmus-{}", std::process::id()));
        fmu::write_fmu(
            &fmu::FmuContents { info: cluster_lpv::models::plant::info(), binary: &runtime, resources: vec![] },
            &dir,
        )
        .expect("package TwoRoverPlant.fmu");
        for name in PRESETS {
            let text = std::fs::read_to_string(artifact_path(name)).expect("preset artifact is committed");
            cluster_lpv::models::controller::export(&text, &runtime, &dir).expect("export the controller FMU");
        }
        dir
    })
}

pub fn plant_fmu() -> PathBuf {
    fmu_dir().join("TwoRoverPlant.fmu")
}

pub const ROBOT: [&str; 6] = ["x1", "y1", "theta1", "x2", "y2", "theta2"];
pub const CLUSTER: [&str; 6] = ["xc", "yc", "theta_c", "d", "phi1", "phi2"];

pub fn names(prefix: &str, parts: &[&str]) -> Vec<String> {
    parts.iter().map(|p| format!("{prefix}.{p}")).collect()
}

/// The preset controllers committed under controllers/.
pub const PRESETS: [&str; 3] = ["lpv1", "lpv2", "pi"];

pub fn artifact_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("controllers").join(format!("{name}.controller.json"))
}

/// `ClusterLpv_<NAME>.fmu` of a preset (`lpv1`, `lpv2`, `pi`).
pub fn controller_fmu(name: &str) -> PathBuf {
    fmu_dir().join(format!("ClusterLpv_{}.fmu", name.to_uppercase()))
}

pub fn scenario(name: &str) -> cluster_lpv::cosim::Scenario {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios").join(format!("{name}.toml"));
    cluster_lpv::cosim::Scenario::load(&p).expect("scenario loads")
}
