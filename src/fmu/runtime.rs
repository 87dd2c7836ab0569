//! Finding the FMU runtime: the crate's cdylib built WITHOUT the `synth` feature, so that it
//! links nothing beyond the C runtime. `scripts/build-runtime.sh` builds it into
//! `target/fmu/release/libcluster_lpv.so`.

use std::path::{Path, PathBuf};

pub const RUNTIME_ENV: &str = "CLUSTER_LPV_RUNTIME";
pub const RUNTIME_FILE: &str = "libcluster_lpv.so";

/// The runtime library: `explicit`, else `$CLUSTER_LPV_RUNTIME`, else
/// `<dir of this executable>/../fmu/release/libcluster_lpv.so`, else `target/fmu/release/...`.
pub fn locate_runtime(explicit: Option<&Path>) -> Result<PathBuf, String> {
    let mut candidates = Vec::new();
    if let Some(p) = explicit {
        candidates.push(p.to_path_buf());
    } else {
        if let Some(p) = std::env::var_os(RUNTIME_ENV) {
            candidates.push(PathBuf::from(p));
        }
        if let Ok(exe) = std::env::current_exe() {
            if let Some(dir) = exe.parent() {
                candidates.push(dir.join("../fmu/release").join(RUNTIME_FILE));
                candidates.push(dir.join("../../fmu/release").join(RUNTIME_FILE));
            }
        }
        candidates.push(PathBuf::from("target/fmu/release").join(RUNTIME_FILE));
    }
    for c in &candidates {
        if c.is_file() {
            return Ok(c.clone());
        }
    }
    Err(format!(
        "the FMU runtime library was not found (looked at: {}). Build it without BLAS with \
         `cargo build --release --lib --no-default-features --target-dir target/fmu` \
         (scripts/build-runtime.sh), or pass --runtime / set {RUNTIME_ENV}",
        candidates
            .iter()
            .map(|c| c.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    ))
}
