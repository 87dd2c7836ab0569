//! The command-line tool works once installed: a copy of the binary in a folder of its own, run
//! from a temporary working directory with no runtime variable set, exports a controller FMU
//! that loads and steps (the FMU runtime travels inside the CLI), and describes it with `info`.

mod common;

use std::path::Path;
use std::process::Command;

fn copied_cli(dir: &Path) -> std::path::PathBuf {
    let exe = dir.join("cluster-lpv");
    std::fs::copy(env!("CARGO_BIN_EXE_cluster-lpv"), &exe).expect("copy the CLI");
    exe
}

#[test]
fn a_copied_binary_exports_working_fmus_from_anywhere() {
    let home = tempfile::tempdir().unwrap();
    let work = tempfile::tempdir().unwrap();
    let exe = copied_cli(home.path());
    let artifact = common::artifact_path("pi");
    let out = Command::new(&exe)
        .current_dir(work.path())
        .env_remove(cluster_lpv::fmu::runtime::RUNTIME_ENV)
        .args(["export", "--out", "fmus", "--controller"])
        .arg(&artifact)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "export from a copied binary failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let fmu_path = work.path().join("fmus/ClusterLpv_PI.fmu");
    let fmu = cluster_lpv::cosim::Fmu::load(&fmu_path).expect("the exported FMU loads");
    let mut s = fmu.instantiate("pi", false).expect("instantiate");
    s.initialize(0.0, Some(1.0)).expect("initialise");
    s.do_step(0.0, 1e-3).expect("step");

    let info = Command::new(&exe)
        .current_dir(work.path())
        .args(["info", "fmus/ClusterLpv_PI.fmu"])
        .output()
        .unwrap();
    assert!(info.status.success());
    let text = String::from_utf8_lossy(&info.stdout);
    assert!(
        text.contains("ClusterLpv_PI (FMI 2.0, co-simulation"),
        "{text}"
    );
    for needle in [
        "c_ref.theta_c",
        "input",
        "v_cmd.x1",
        "output",
        "m/s",
        "strict_scheduling",
    ] {
        assert!(text.contains(needle), "info lacks '{needle}':\n{text}");
    }
}

#[test]
fn info_on_a_file_that_is_not_an_fmu_is_one_line() {
    let work = tempfile::tempdir().unwrap();
    let bogus = work.path().join("notes.fmu");
    std::fs::write(&bogus, "not a zip").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_cluster-lpv"))
        .arg("info")
        .arg(&bogus)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("is not an FMU"), "{err}");
}

#[test]
fn output_into_a_closed_pipe_ends_quietly() {
    use std::os::unix::process::ExitStatusExt;
    use std::process::Stdio;
    let fmu = common::plant_fmu();
    let mut child = Command::new(env!("CARGO_BIN_EXE_cluster-lpv"))
        .arg("info")
        .arg(&fmu)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // close the reading end before the tool writes, like `cluster-lpv info X | true`
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert_ne!(
        out.status.code(),
        Some(101),
        "exit 101 is a Rust panic: {err}"
    );
    // ended by SIGPIPE (13) as a Unix filter is, or finished before noticing
    assert!(
        out.status.signal() == Some(13) || out.status.success(),
        "{:?}: {err}",
        out.status
    );
}

#[test]
fn synth_prints_every_solve_into_a_log() {
    // stdout is a pipe here, not a terminal: the progress bar is hidden, the lines must not be
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_cluster-lpv"))
        .args(["synth", "--quick", "--design"])
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/designs/lpv1.toml"))
        .arg("--out")
        .arg(dir.path().join("l1.json"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    for needle in [
        "min-gamma (centre)",
        "min-gamma (shape)",
        "back-off (shape)",
        "... min-gamma (shape): round 0",
        "gamma_opt",
    ] {
        assert!(
            text.contains(needle),
            "'{needle}' missing from the logged output:\n{text}"
        );
    }
}

#[test]
fn cosim_names_the_controller_in_its_table() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_cluster-lpv"))
        .arg("cosim")
        .arg("--fmu")
        .arg(common::controller_fmu("pi"))
        .arg("--fmu")
        .arg(common::plant_fmu())
        .args(["--scenario", "paper", "--quiet", "--out"])
        .arg(dir.path().join("t.csv"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| l.contains("c_ref.theta_c"))
        .collect();
    assert_eq!(rows.len(), 4, "{text}");
    assert!(rows.iter().all(|l| l.starts_with("PI ")), "{text}");
}
