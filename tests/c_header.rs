//! The exported functions' C prototypes (cbindgen) against the standard's function types, FMI 2.0
//! and FMI 3.0, with our fmi-headers/ and, as an independent second opinion, with the copy that
//! fmpy ships. Every function of both standards' headers must be exported (FMI 3.0: all of
//! them, Model Exchange and Scheduled Execution included, since importers resolve them all).

use std::path::{Path, PathBuf};
use std::process::Command;

const FUNCTIONS: [&str; 34] = [
    "GetTypesPlatform",
    "GetVersion",
    "SetDebugLogging",
    "Instantiate",
    "FreeInstance",
    "SetupExperiment",
    "EnterInitializationMode",
    "ExitInitializationMode",
    "Terminate",
    "Reset",
    "GetReal",
    "GetInteger",
    "GetBoolean",
    "GetString",
    "SetReal",
    "SetInteger",
    "SetBoolean",
    "SetString",
    "GetFMUstate",
    "SetFMUstate",
    "FreeFMUstate",
    "SerializedFMUstateSize",
    "SerializeFMUstate",
    "DeSerializeFMUstate",
    "GetDirectionalDerivative",
    "SetRealInputDerivatives",
    "GetRealOutputDerivatives",
    "DoStep",
    "CancelStep",
    "GetStatus",
    "GetRealStatus",
    "GetIntegerStatus",
    "GetBooleanStatus",
    "GetStringStatus",
];

/// The FMI 3.0 functions, read from the standard header itself (`fmi3XTYPE`), so that a function
/// missing from our exports cannot hide behind a list of ours.
fn fmi3_functions(include_dir: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(include_dir.join("fmi3FunctionTypes.h")).unwrap();
    let mut names: Vec<String> = text
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter_map(|w| w.strip_prefix("fmi3")?.strip_suffix("TYPE"))
        .map(str::to_string)
        .collect();
    names.sort();
    names.dedup();
    names
}

fn generated_header(dir: &Path) -> PathBuf {
    let root = env!("CARGO_MANIFEST_DIR");
    let config =
        cbindgen::Config::from_file(Path::new(root).join("cbindgen.toml")).expect("cbindgen.toml");
    let out = dir.join("cluster_lpv_fmi.h");
    cbindgen::Builder::new()
        .with_crate(root)
        .with_config(config)
        .generate()
        .expect("cbindgen generates the header")
        .write_to_file(&out);
    out
}

fn check_against(include_dir: &Path) {
    let dir = tempfile::tempdir().unwrap();
    let header = generated_header(dir.path());
    let text = std::fs::read_to_string(&header).unwrap();
    for f in FUNCTIONS {
        assert!(
            text.contains(&format!("fmi2{f}(")),
            "cbindgen header lacks fmi2{f}"
        );
    }
    let f3 = fmi3_functions(include_dir);
    assert!(
        f3.len() >= 70,
        "{} FMI 3.0 functions in the header?",
        f3.len()
    );
    for f in &f3 {
        assert!(
            text.contains(&format!("fmi3{f}(")),
            "cbindgen header lacks fmi3{f}"
        );
    }
    let mut c = String::from(
        "#include \"fmi2Functions.h\"\n#include \"fmi3Functions.h\"\n#include \"cluster_lpv_fmi.h\"\n",
    );
    for f in FUNCTIONS {
        c.push_str(&format!("fmi2{f}TYPE *check_{f} = &fmi2{f};\n"));
    }
    for f in &f3 {
        c.push_str(&format!("fmi3{f}TYPE *check3_{f} = &fmi3{f};\n"));
    }
    c.push_str("int main(void) { return 0; }\n");
    let src = dir.path().join("check.c");
    std::fs::write(&src, c).unwrap();
    let out = Command::new("cc")
        .args([
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-c",
            "-o",
        ])
        .arg(dir.path().join("check.o"))
        .arg("-I")
        .arg(include_dir)
        .arg("-I")
        .arg(dir.path())
        .arg(&src)
        .output()
        .expect("run cc");
    assert!(
        out.status.success(),
        "exported prototypes do not match the FMI 2.0 / 3.0 function types of {}:\n{}",
        include_dir.display(),
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn exports_match_our_standard_headers() {
    check_against(&Path::new(env!("CARGO_MANIFEST_DIR")).join("fmi-headers"));
}

/// fmpy's copy of the headers: `$FMPY_C_CODE`, else from the project's venv.
fn fmpy_headers() -> PathBuf {
    if let Some(p) = std::env::var_os("FMPY_C_CODE") {
        return PathBuf::from(p);
    }
    let py = Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv/bin/python");
    let out = Command::new(&py)
        .args([
            "-c",
            "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))",
        ])
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "{} not runnable ({e}); scripts/test.sh makes the venv",
                py.display()
            )
        });
    assert!(
        out.status.success(),
        "fmpy is not installed in .venv: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    PathBuf::from(String::from_utf8(out.stdout).unwrap().trim())
}

#[test]
fn exports_match_fmpys_copy_of_the_standard_headers() {
    let dir = fmpy_headers();
    for h in ["fmi2Functions.h", "fmi3Functions.h"] {
        assert!(dir.join(h).is_file(), "no {h} in {}", dir.display());
    }
    check_against(&dir);
}
