//! The FMU binary is a portable artifact: linked against the glibc 2.17 baseline (manylinux2014,
//! so it loads on Linux distributions from 2014 on), stripped of its static symbol table, and
//! still exporting every FMI function (checked in `fmu_plant.rs` with the C-runtime-only rule).

mod common;

use std::process::Command;

fn runtime() -> std::path::PathBuf {
    cluster_lpv::fmu::runtime::locate_runtime(None)
        .expect("the FMU runtime (scripts/build-runtime.sh)")
}

/// `(major, minor[, patch])` of a `GLIBC_x.y[.z]` version name.
fn version(v: &str) -> Vec<u32> {
    v.trim_start_matches("GLIBC_")
        .split('.')
        .map(|p| p.parse().unwrap_or(0))
        .collect()
}

#[test]
fn needs_no_glibc_symbol_version_above_2_17() {
    let out = Command::new("objdump")
        .arg("-T")
        .arg(runtime())
        .output()
        .expect("objdump (binutils)");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let mut versions: Vec<&str> = text
        .split_whitespace()
        .filter(|w| w.starts_with("GLIBC_") || w.starts_with("(GLIBC_"))
        .map(|w| w.trim_start_matches('(').trim_end_matches(')'))
        .filter(|w| w.as_bytes().get(6).is_some_and(|b| b.is_ascii_digit()))
        .collect();
    versions.sort_by_key(|v| version(v));
    versions.dedup();
    assert!(
        !versions.is_empty(),
        "no versioned glibc symbols read:\n{text}"
    );
    let newest = versions.last().unwrap();
    assert!(
        version(newest) <= vec![2, 17],
        "the FMU binary needs {newest} (all: {versions:?}); it must load with glibc 2.17"
    );
}

#[test]
fn is_stripped_but_exports_the_fmi_functions() {
    let out = Command::new("readelf")
        .arg("-S")
        .arg(runtime())
        .output()
        .expect("readelf");
    let sections = String::from_utf8_lossy(&out.stdout);
    assert!(sections.contains(".dynsym"), "no dynamic symbol table");
    assert!(
        !sections.contains(".symtab"),
        "the FMU binary is not stripped (has .symtab)"
    );
    assert!(
        !sections.contains(".debug_info"),
        "the FMU binary carries debug information"
    );
    let syms = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(runtime())
        .output()
        .expect("nm");
    let syms = String::from_utf8_lossy(&syms.stdout);
    // every FMI 3.0 function of the standard's header (the importer's load-time lookup)
    let header = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/fmi-headers/fmi3FunctionTypes.h"
    ))
    .unwrap();
    let fmi3: Vec<String> = header
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter_map(|w| {
            Some(format!(
                "fmi3{}",
                w.strip_prefix("fmi3")?.strip_suffix("TYPE")?
            ))
        })
        .collect();
    assert!(fmi3.len() > 70);
    for f in [
        "fmi2Instantiate",
        "fmi2DoStep",
        "fmi2GetReal",
        "fmi2SerializeFMUstate",
    ]
    .into_iter()
    .map(String::from)
    .chain(fmi3)
    {
        assert!(
            syms.lines().any(|l| l.ends_with(&format!(" T {f}"))),
            "{f} not exported"
        );
    }
}
