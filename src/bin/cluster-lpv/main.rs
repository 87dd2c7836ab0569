//! `cluster-lpv`: build the FMUs, write their model descriptions, and (later issues) synthesise
//! controllers and co-simulate.

use clap::{Parser, Subcommand};
use cluster_lpv::fmu;
use cluster_lpv::models;
use std::path::PathBuf;
use std::process::ExitCode;

mod synth;

#[derive(Parser)]
#[command(name = "cluster-lpv", version, about = "Cluster-space LPV formation control as FMI 2.0 co-simulation FMUs")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Package the FMUs (TwoRoverPlant.fmu) into a folder.
    BuildFmus {
        /// Output folder.
        #[arg(long, default_value = "dist")]
        out: PathBuf,
        /// The FMU runtime library (cdylib built without the synth feature).
        #[arg(long)]
        runtime: Option<PathBuf>,
    },
    /// Synthesise a controller from a design file and write its artifact (JSON).
    Synth {
        /// Design file (designs/lpv1.toml, designs/lpv2.toml, designs/pi.toml, ...).
        #[arg(long)]
        design: PathBuf,
        /// Output artifact, e.g. lpv1.controller.json.
        #[arg(long)]
        out: PathBuf,
        /// Reuse `--out` if it exists and was made from the same design file (hash match).
        #[arg(long)]
        reuse: bool,
        /// Skip the verification on the 3x denser check grid (the design grid is always checked).
        #[arg(long)]
        quick: bool,
    },
    /// Write the modelDescription.xml of every FMU into a folder (the committed copies live in
    /// model-description/; a test checks them against the generator).
    ModelDescriptions {
        #[arg(long, default_value = "model-description")]
        out: PathBuf,
    },
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::BuildFmus { out, runtime } => {
            let runtime = fmu::runtime::locate_runtime(runtime.as_deref())?;
            let info = models::plant::info();
            let path = fmu::write_fmu(
                &fmu::FmuContents { info, binary: &runtime, resources: vec![] },
                &out,
            )?;
            let size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
            println!("wrote {} ({:.1} KiB, GUID {})", path.display(), size as f64 / 1024.0, info.guid());
            Ok(())
        }
        Command::Synth { design, out, reuse, quick } => synth::run(&design, &out, reuse, quick),
        Command::ModelDescriptions { out } => {
            std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
            let info = models::plant::info();
            let p = out.join(format!("{}.xml", info.model_identifier));
            std::fs::write(&p, fmu::model_description_xml(info)).map_err(|e| format!("{}: {e}", p.display()))?;
            println!("wrote {}", p.display());
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
