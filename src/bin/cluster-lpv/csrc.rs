//! `cluster-lpv c-sources` and `cluster-lpv c-build`: the C99 sources of the plant or of a
//! controller artifact (the PI and the LPV laws without a designed anti-windup compensator),
//! written out or compiled with zig.

use crate::common::{io, read_text};
use clap::Args;
use cluster_lpv::fmu;
use cluster_lpv::models;
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct CSources {
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// A controller artifact whose FMU's sources to write instead of the plant's (not one with
    /// a designed anti-windup compensator: it has no C numerics yet).
    #[arg(long)]
    controller: Option<PathBuf>,
}

/// The model identifier and C sources of the plant, or of the controller of an artifact.
fn model_c_sources(controller: Option<&Path>) -> Result<(String, Vec<(String, String)>), String> {
    match controller {
        None => {
            let info = models::plant::info();
            Ok((
                info.model_identifier.clone(),
                fmu::csource::all_sources(info)?,
            ))
        }
        Some(p) => {
            let spec = models::controller::ControllerSpec::from_artifact_text(&read_text(p)?)
                .map_err(|e| format!("{}: {e}", p.display()))?;
            let files = fmu::csource::controller::controller_sources(&spec)
                .map_err(|e| format!("{}: {e}", p.display()))?;
            Ok((spec.info.model_identifier.clone(), files))
        }
    }
}

impl CSources {
    pub fn run(self) -> Result<(), String> {
        let out = &self.out;
        let files = model_c_sources(self.controller.as_deref())?.1;
        std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
        for (name, text) in &files {
            let p = out.join(name);
            std::fs::write(&p, text).map_err(|e| io(&p, e))?;
        }
        for (name, text) in fmu::csource::build::FMI2_HEADERS {
            let p = out.join(name);
            std::fs::write(&p, text).map_err(|e| io(&p, e))?;
        }
        println!(
            "wrote {} C files and the FMI 2.0 headers into {}",
            files.len(),
            out.display()
        );
        Ok(())
    }
}

#[derive(Args)]
pub struct CBuild {
    /// x86_64-linux, x86_64-windows, aarch64-linux, x86_64-macos or aarch64-macos.
    #[arg(long)]
    target: String,
    /// The library to write.
    #[arg(long)]
    out: PathBuf,
    /// A controller artifact whose sources to compile instead of the plant's.
    #[arg(long)]
    controller: Option<PathBuf>,
}

impl CBuild {
    pub fn run(self) -> Result<(), String> {
        let t = fmu::csource::build::target(&self.target)?;
        let (id, files) = model_c_sources(self.controller.as_deref())?;
        let bytes = fmu::csource::build::compile(&files, &id, &t)?;
        std::fs::write(&self.out, &bytes).map_err(|e| io(&self.out, e))?;
        println!(
            "wrote {} ({} bytes, {})",
            self.out.display(),
            bytes.len(),
            t.zig
        );
        Ok(())
    }
}
