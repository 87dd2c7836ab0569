//! `cluster-lpv`: synthesise controllers, build the FMUs and their model descriptions, and
//! co-simulate FMUs and SSP packages.
//!
//! One file per command group: `package` (FMUs, model descriptions, the cross-check layout),
//! `csrc` (the C sources), `cosim` (runs, batches, the paper's comparison), `ssp`,
//! `plan` (plans and metrics), `synth`; `common` holds the options several commands share
//! (`--fmi-version`, `--runtime`, `--transfer`, `--output-interval`) and the helpers.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

mod common;
mod cosim;
mod csrc;
mod package;
mod plan;
mod ssp;
#[cfg(feature = "synth")]
mod synth;
#[cfg(feature = "synth")]
mod synth3;

#[derive(Parser)]
#[command(
    name = "cluster-lpv",
    version,
    about = "Cluster-space LPV formation control as FMI 2.0 and FMI 3.0 co-simulation FMUs"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

// Each command's help is the doc comment of its variant; its options are those of its struct.
#[derive(Subcommand)]
enum Command {
    /// Package the plant FMU (TwoRoverPlant.fmu) and the controller FMU of each artifact given
    /// with --controller into a folder.
    BuildFmus(package::BuildFmus),
    /// Write a model's C99 sources (the hand-written runtime and numerics plus the tables
    /// generated from the Rust side) into a folder (the plant, or a PI controller artifact).
    CSources(csrc::CSources),
    /// Compile the C99 sources of the plant (or of a PI controller artifact) with zig into one
    /// shared library (for tests and for platforms an FMU does not carry).
    CBuild(csrc::CBuild),
    /// Export a controller artifact (from `synth`) as an FMI co-simulation FMU
    /// `ClusterLpv_<name>.fmu` (FMI 2.0) or `ClusterLpv_<name>-fmi3.fmu` (FMI 3.0).
    Export(package::Export),
    /// Synthesise a controller from a design file and write its artifact (JSON).
    #[cfg(feature = "synth")]
    Synth(synth::Synth),
    /// Co-simulate FMI 2.0 co-simulation FMUs (ours or anyone's) over a scenario file, at a
    /// fixed communication step, and write the trace (CSV).
    Cosim(cosim::Cosim),
    /// Write the closed loop of a controller artifact, the plant and a scenario as an SSP
    /// package: the three FMUs (the scenario's signals as a reference FMU), every connection,
    /// the scenario's parameters and its default experiment.
    Ssp(ssp::Ssp),
    /// Run many co-simulations in one process (for sweeps): read cases, one JSON object per
    /// line (`id`, `fmus`, `scenario` text, optional `output_interval` and `trace`), write one
    /// JSON result per line as each case ends. `-` reads standard input / writes standard output.
    Batch(cosim::Batch),
    /// The plan of a run, as the native master would execute it: instances, connections in
    /// transfer order, signal values, typed parameter settings, recorded columns. A summary,
    /// or JSON (`--json`) for another executor (the Python harness steps fmpy by it).
    Plan(plan::Plan),
    /// The step-response table of traces (CSV) over their scenario, as `cosim` and `paper`
    /// print it, or the figures as JSON.
    Metrics(plan::Metrics),
    /// Write the FMU whose outputs are a scenario's signals (Reference_<scenario>.fmu), every
    /// field of every signal a parameter.
    ReferenceFmu(package::ReferenceFmu),
    /// The paper's comparison: each controller FMU of --dist with the plant over the scenario;
    /// traces and the step-response table into --out.
    Paper(cosim::Paper),
    /// Write the FMUs in the layout of the Modelica Association's FMI Cross-Check repository:
    /// `fmus/2.0/cs/linux64/cluster-lpv/<version>/<Model>/` with the FMU, `_in.csv`,
    /// `_ref.csv` (from the independent reference model, tests/reference/cross-check), `_ref.opt`
    /// and a ReadMe.
    CrossCheck(package::CrossCheck),
    /// Describe an FMU (anyone's): model, interface, default experiment and every variable with
    /// causality, type, variability, start value and unit.
    Info(package::Info),
    /// Write the modelDescription.xml of every FMU into a folder (the committed copies live in
    /// model-description/; a test checks them against the generator).
    ModelDescriptions(package::ModelDescriptions),
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::BuildFmus(c) => c.run(),
        Command::CSources(c) => c.run(),
        Command::CBuild(c) => c.run(),
        Command::Export(c) => c.run(),
        #[cfg(feature = "synth")]
        Command::Synth(c) => c.run(),
        Command::Cosim(c) => c.run(),
        Command::Ssp(c) => c.run(),
        Command::Batch(c) => c.run(),
        Command::Plan(c) => c.run(),
        Command::Metrics(c) => c.run(),
        Command::ReferenceFmu(c) => c.run(),
        Command::Paper(c) => c.run(),
        Command::CrossCheck(c) => c.run(),
        Command::Info(c) => c.run(),
        Command::ModelDescriptions(c) => c.run(),
    }
}

/// Output into a closed pipe (`cluster-lpv ... | head`) ends the process quietly, as for any
/// Unix filter, instead of a panic in `println!`: Rust ignores SIGPIPE by default, so restore
/// the default action.
fn default_sigpipe() {
    #[cfg(unix)]
    {
        extern "C" {
            fn signal(signum: i32, handler: usize) -> usize;
        }
        const SIGPIPE: i32 = 13;
        const SIG_DFL: usize = 0;
        // SAFETY: setting a signal's disposition to the default before any thread is started.
        unsafe {
            signal(SIGPIPE, SIG_DFL);
        }
    }
}

fn main() -> ExitCode {
    default_sigpipe();
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
