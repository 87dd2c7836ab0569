//! Compiling the C sources with zig (`zig cc`), one target per call: the binaries of the
//! platforms the Rust runtime cannot be built for here.
//!
//! zig is `$CLUSTER_LPV_ZIG` (a command line, e.g. `python3 -m ziglang`), else
//! `.venv/bin/python -m ziglang` below the working directory (scripts/setup.sh installs the
//! `ziglang` package there), else `zig` on the PATH. The FMI 2.0 headers are the repository's
//! own (`fmi-headers/`, written from the standard's text), carried in this binary.

use super::compilation_units;
use std::path::Path;
use std::process::Command;

/// A platform the C sources are compiled for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Target {
    /// The name `--c-platform` takes (the FMI 3.0 platform tuple).
    pub name: &'static str,
    /// zig's target triple (Linux: glibc 2.17, as the Rust runtime).
    pub zig: &'static str,
    /// The folder under `binaries/` of an FMI 2.0 FMU. FMI 2.0 names only win32/win64,
    /// linux32/linux64 and darwin32/darwin64; other platforms take the FMI 3.0 tuple, as
    /// FMI 2.0.4 allows.
    pub fmi2_folder: &'static str,
    /// The shared library's extension.
    pub ext: &'static str,
}

pub const TARGETS: [Target; 5] = [
    Target {
        name: "x86_64-linux",
        zig: "x86_64-linux-gnu.2.17",
        fmi2_folder: "linux64",
        ext: "so",
    },
    Target {
        name: "x86_64-windows",
        zig: "x86_64-windows-gnu",
        fmi2_folder: "win64",
        ext: "dll",
    },
    Target {
        name: "aarch64-linux",
        zig: "aarch64-linux-gnu.2.17",
        fmi2_folder: "aarch64-linux",
        ext: "so",
    },
    // macOS: built and checked (Mach-O type, CPU, exports), never run here
    Target {
        name: "x86_64-macos",
        zig: "x86_64-macos",
        fmi2_folder: "darwin64",
        ext: "dylib",
    },
    Target {
        name: "aarch64-macos",
        zig: "aarch64-macos",
        fmi2_folder: "aarch64-darwin",
        ext: "dylib",
    },
];

/// The target of a `--c-platform` name, or why there is none.
pub fn target(name: &str) -> Result<Target, String> {
    TARGETS
        .iter()
        .copied()
        .find(|t| t.name == name)
        .ok_or_else(|| {
            format!(
                "C platform '{name}' is not one this exporter compiles for (known: {})",
                TARGETS.map(|t| t.name).join(", ")
            )
        })
}

/// The warnings the sources must compile without, and no fused multiply-add (so that the C
/// numerics round as the Rust ones do).
pub const C_FLAGS: [&str; 8] = [
    "-std=c99",
    "-Wall",
    "-Wextra",
    "-pedantic",
    "-Werror",
    "-ffp-contract=off",
    "-O2",
    "-fvisibility=hidden",
];

/// The FMI 2.0 headers the sources are compiled against.
pub const FMI2_HEADERS: [(&str, &str); 3] = [
    (
        "fmi2Functions.h",
        include_str!("../../../fmi-headers/fmi2Functions.h"),
    ),
    (
        "fmi2FunctionTypes.h",
        include_str!("../../../fmi-headers/fmi2FunctionTypes.h"),
    ),
    (
        "fmi2TypesPlatform.h",
        include_str!("../../../fmi-headers/fmi2TypesPlatform.h"),
    ),
];

/// The zig command line (program and leading arguments).
pub fn zig_command() -> Vec<String> {
    if let Ok(s) = std::env::var("CLUSTER_LPV_ZIG") {
        let v: Vec<String> = s.split_whitespace().map(str::to_string).collect();
        if !v.is_empty() {
            return v;
        }
    }
    // absolute: zig runs in the build folder, where a relative path would not resolve
    let venv = Path::new(".venv/bin/python");
    // (not canonicalised: the venv's python is a symlink to the system's, which has no ziglang)
    if let (true, Ok(venv)) = (venv.is_file(), std::path::absolute(venv)) {
        return vec![venv.display().to_string(), "-m".into(), "ziglang".into()];
    }
    vec!["zig".into()]
}

/// Compiles `files` (from [`super::all_sources`]) into the shared library `<identifier>.<ext>`
/// for `target` and returns its bytes.
pub fn compile(
    files: &[(String, String)],
    model_identifier: &str,
    target: &Target,
) -> Result<Vec<u8>, String> {
    let dir = tempfile::tempdir().map_err(|e| format!("cannot create a build folder: {e}"))?;
    for (name, text) in files
        .iter()
        .map(|(n, t)| (n.as_str(), t.as_str()))
        .chain(FMI2_HEADERS)
    {
        let p = dir.path().join(name);
        std::fs::write(&p, text).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    }
    let out = dir
        .path()
        .join(format!("{model_identifier}.{}", target.ext));
    let zig = zig_command();
    let mut cmd = Command::new(&zig[0]);
    // zig writes the Windows import library next to the first source: keep it in the folder
    cmd.current_dir(dir.path())
        .args(&zig[1..])
        .arg("cc")
        .arg("-target")
        .arg(target.zig)
        .args(C_FLAGS)
        .arg("-shared");
    if target.ext == "so" {
        cmd.arg("-fPIC");
    }
    cmd.arg("-s")
        .arg("-I")
        .arg(dir.path())
        .args(compilation_units(files).iter().map(|u| dir.path().join(u)))
        .arg("-o")
        .arg(&out);
    if target.ext == "so" {
        cmd.arg("-lm");
    }
    let res = cmd.output().map_err(|e| {
        format!(
            "cannot run zig ({}): {e}; install the ziglang package (scripts/setup.sh) or set CLUSTER_LPV_ZIG",
            zig.join(" ")
        )
    })?;
    if !res.status.success() {
        return Err(format!(
            "zig cc for {} failed ({}):\n{}",
            target.name,
            res.status,
            String::from_utf8_lossy(&res.stderr)
        ));
    }
    std::fs::read(&out).map_err(|e| format!("cannot read {}: {e}", out.display()))
}
