//! The options several commands share, declared once and flattened into each command that
//! takes them, and the helpers the commands share (reading files, shipped scenarios, reports).

use clap::Args;
use cluster_lpv::cosim::master::TransferOrder;
use cluster_lpv::cosim::RunOptions;
use cluster_lpv::fmi::FmiVersion;
use std::path::{Path, PathBuf};

// `--fmi-version`, of the commands that package FMUs.
#[derive(Args)]
pub struct FmiVersions {
    /// FMI version(s) to package: 2 (the default), 3, or both (`--fmi-version 2
    /// --fmi-version 3`). FMI 3.0 FMUs are written as `<id>-fmi3.fmu`.
    #[arg(long = "fmi-version", default_values_t = [2u8], value_parser = clap::value_parser!(u8).range(2..=3))]
    fmi_version: Vec<u8>,
}

impl FmiVersions {
    /// The versions asked for, each once, in the order given.
    pub fn versions(&self) -> Vec<FmiVersion> {
        let mut v: Vec<FmiVersion> = Vec::new();
        for &n in &self.fmi_version {
            let f = if n == 3 {
                FmiVersion::Fmi3
            } else {
                FmiVersion::Fmi2
            };
            if !v.contains(&f) {
                v.push(f);
            }
        }
        v
    }
}

// `--runtime`, of the commands that package FMUs.
#[derive(Args)]
pub struct Runtime {
    /// The FMU runtime library (cdylib built without the synth feature).
    #[arg(long)]
    runtime: Option<PathBuf>,
}

impl Runtime {
    /// The runtime given, or the one found next to the tool or in the build tree.
    pub fn locate(&self) -> Result<PathBuf, String> {
        cluster_lpv::fmu::runtime::locate_runtime(self.runtime.as_deref())
    }
}

// `--transfer`, of the commands that run a co-simulation.
#[derive(Args)]
pub struct Transfer {
    /// When outputs travel to inputs: `feedthrough` (before the step, in direct-feedthrough
    /// order) or `jacobi` (after every FMU stepped, all at once, as libcosim does).
    #[arg(long, default_value = "feedthrough", value_parser = ["feedthrough", "jacobi"])]
    transfer: String,
}

impl Transfer {
    /// `options` with this transfer order (`feedthrough` keeps the options' own).
    pub fn apply(&self, mut options: RunOptions) -> RunOptions {
        if self.transfer == "jacobi" {
            options.transfer = TransferOrder::Jacobi;
        }
        options
    }
}

// `--output-interval`, of the commands that record a trace.
#[derive(Args)]
pub struct OutputInterval {
    /// Record every k-th communication point (and the last).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    output_interval: u64,
}

impl OutputInterval {
    /// The run options with this interval (the rest at their defaults).
    pub fn run_options(&self) -> RunOptions {
        RunOptions {
            output_interval: self.output_interval as usize,
            ..Default::default()
        }
    }
}

pub fn io(p: &Path, e: std::io::Error) -> String {
    format!("{}: {e}", p.display())
}

pub fn read_text(p: &Path) -> Result<String, String> {
    std::fs::read_to_string(p).map_err(|e| io(p, e))
}

/// A scenario's exact text: a file, or a shipped scenario by name.
pub fn scenario_text(p: &Path) -> Result<String, String> {
    if p.exists() {
        return read_text(p);
    }
    let name = p.to_string_lossy();
    cluster_lpv::cosim::scenario::SHIPPED
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| t.to_string())
        .ok_or_else(|| {
            format!(
                "{}: no such scenario file (shipped scenarios: {})",
                p.display(),
                cluster_lpv::cosim::scenario::SHIPPED
                    .map(|s| s.0)
                    .join(", ")
            )
        })
}

/// The committed artifact of a preset controller name (`LPV2_any_heading` ->
/// `controllers/lpv2-any-heading.controller.json`).
pub fn find_artifact(controller: &str) -> Result<PathBuf, String> {
    let p = PathBuf::from("controllers").join(format!(
        "{}.controller.json",
        controller.to_lowercase().replace('_', "-")
    ));
    if p.is_file() {
        Ok(p)
    } else {
        Err(format!(
            "{}: no artifact for controller {controller} (run from the repository root)",
            p.display()
        ))
    }
}

/// The line every packaging command prints per FMU.
pub fn report(path: &Path, guid: &str) {
    let size = std::fs::metadata(path).map(|m| m.len()).unwrap_or(0);
    println!(
        "wrote {} ({:.1} KiB, GUID {guid})",
        path.display(),
        size as f64 / 1024.0
    );
}
