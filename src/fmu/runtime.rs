//! Finding the FMU runtime: the crate's cdylib built WITHOUT the `synth` feature, so that it
//! links nothing beyond the C runtime. `scripts/build-runtime.sh` builds it (glibc 2.17
//! baseline, stripped) into `target/fmu/release/libcluster_lpv.so`.
//!
//! A `cluster-lpv` binary built after the runtime carries a copy of it (`build.rs` embeds
//! `target/fmu/release/libcluster_lpv.so`, or the file named by `CLUSTER_LPV_EMBED_RUNTIME` at
//! build time), so an installed or copied CLI exports working FMUs on its own.

use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

pub const RUNTIME_ENV: &str = "CLUSTER_LPV_RUNTIME";
pub const RUNTIME_FILE: &str = "libcluster_lpv.so";

#[cfg(cluster_lpv_embedded_runtime)]
const EMBEDDED: Option<&[u8]> = Some(include_bytes!(env!("CLUSTER_LPV_EMBEDDED_RUNTIME")));
#[cfg(not(cluster_lpv_embedded_runtime))]
const EMBEDDED: Option<&[u8]> = None;

/// The runtime this binary carries, if it was built after the runtime.
pub fn embedded() -> Option<&'static [u8]> {
    EMBEDDED
}

/// The embedded runtime as a file (the packager reads a path): written once per content into
/// the temporary folder, named by its hash and re-checked against it before reuse.
fn embedded_file(bytes: &[u8]) -> Result<PathBuf, String> {
    let hash = Sha256::digest(bytes);
    let tag: String = hash[..8].iter().map(|b| format!("{b:02x}")).collect();
    let path = std::env::temp_dir().join(format!("cluster-lpv-runtime-{tag}.so"));
    if std::fs::read(&path).is_ok_and(|old| Sha256::digest(&old) == hash) {
        return Ok(path);
    }
    let mut tmp = tempfile::NamedTempFile::new_in(std::env::temp_dir())
        .map_err(|e| format!("cannot write the embedded FMU runtime to a temporary file: {e}"))?;
    std::io::Write::write_all(&mut tmp, bytes)
        .map_err(|e| format!("cannot write the embedded FMU runtime: {e}"))?;
    tmp.persist(&path).map_err(|e| {
        format!(
            "cannot write the embedded FMU runtime to {}: {e}",
            path.display()
        )
    })?;
    Ok(path)
}

/// The runtime library: `explicit`, else `$CLUSTER_LPV_RUNTIME`, else the copy embedded in this
/// binary, else `<dir of this executable>/../fmu/release/libcluster_lpv.so` (and one level up),
/// else `target/fmu/release/libcluster_lpv.so` below the working directory.
pub fn locate_runtime(explicit: Option<&Path>) -> Result<PathBuf, String> {
    let mut candidates = Vec::new();
    if let Some(p) = explicit {
        candidates.push(p.to_path_buf());
    } else {
        if let Some(p) = std::env::var_os(RUNTIME_ENV) {
            candidates.push(PathBuf::from(p));
        } else if let Some(bytes) = embedded() {
            return embedded_file(bytes);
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
        "the FMU runtime library was not found (looked at: {}) and this binary carries none. \
         Build it with scripts/build-runtime.sh (the cdylib without BLAS, glibc 2.17 baseline), \
         then rebuild or reinstall the CLI (`cargo install --path .` embeds it), or pass \
         --runtime FILE / set {RUNTIME_ENV}=FILE",
        candidates
            .iter()
            .map(|c| c.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    ))
}
