//! `cluster-lpv ssp`: the closed loop of a controller artifact, the plant and a scenario as an
//! SSP package.

use crate::common::{read_text, scenario_text, Runtime};
use clap::Args;
use cluster_lpv::cosim::ssp::SspVersion;
use std::path::PathBuf;

#[derive(Args)]
pub struct Ssp {
    #[arg(long)]
    controller: PathBuf,
    /// A scenario file, or the name of a shipped one.
    #[arg(long, default_value = "paper")]
    scenario: PathBuf,
    #[arg(long)]
    out: PathBuf,
    #[command(flatten)]
    runtime: Runtime,
    /// 1 (the default): SSP 1.0 with the FMI 2.0 FMUs, for libcosim, fmpy and any SSP 1.0
    /// tool; 2: SSP 2.0 with the FMI 3.0 FMUs.
    #[arg(long = "ssp-version", default_value_t = 1u8, value_parser = clap::value_parser!(u8).range(1..=2))]
    ssp_version: u8,
}

impl Ssp {
    pub fn run(self) -> Result<(), String> {
        let runtime = self.runtime.locate()?;
        let text = scenario_text(&self.scenario)?;
        let version = if self.ssp_version == 2 {
            SspVersion::V2
        } else {
            SspVersion::V1
        };
        let p = cluster_lpv::cosim::ssp::export_loop_as(
            &read_text(&self.controller)?,
            &text,
            &runtime,
            &self.out,
            version,
        )
        .map_err(|e| format!("{}: {e}", self.controller.display()))?;
        let names: Vec<&str> = p.components.iter().map(|c| c.name.as_str()).collect();
        println!(
            "wrote {} (SSP {}; {} components: {}; {} connections; {} s to {} s at {} s)",
            self.out.display(),
            version.attr(),
            p.components.len(),
            names.join(", "),
            p.connections.len(),
            p.start_time,
            p.stop_time,
            p.step
        );
        Ok(())
    }
}
