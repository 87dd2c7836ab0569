//! The commands that write FMUs and what describes them: `build-fmus`, `export`,
//! `reference-fmu`, `model-descriptions`, `cross-check` and `info`.

use crate::common::{io, read_text, report, scenario_text, FmiVersions, Runtime};
use clap::Args;
use cluster_lpv::fmi::{FmiVersion, ModelInfo};
use cluster_lpv::fmu;
use cluster_lpv::models;
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct BuildFmus {
    /// Output folder.
    #[arg(long, default_value = "dist")]
    out: PathBuf,
    /// Controller artifacts to export as well (repeatable).
    #[arg(long)]
    controller: Vec<PathBuf>,
    /// Also package the diagnostic Feedthrough.fmu (y = u), for measuring masters' overhead.
    #[arg(long)]
    feedthrough: bool,
    /// Also package the diagnostic Terminating.fmu (ends the simulation itself at end_time),
    /// for testing a master's handling of self-terminating FMUs.
    #[arg(long)]
    terminating: bool,
    /// Also package the diagnostic VanDerPol.fmu (two states, one explicit step), the
    /// yardstick for the plant's step cost.
    #[arg(long)]
    vanderpol: bool,
    /// Also package the formation plant of this many rovers (repeatable): 3 gives
    /// ThreeRoverPlant.fmu, 2 TwoRoverDrivePlant.fmu (the paper's rovers with the
    /// differential-drive option). TwoRoverPlant.fmu, the paper's, is always packaged.
    #[arg(long, value_parser = clap::value_parser!(u8).range(2..=3))]
    robots: Vec<u8>,
    #[command(flatten)]
    fmi: FmiVersions,
    #[command(flatten)]
    runtime: Runtime,
    /// Also write the C99 sources into TwoRoverPlant.fmu and into each --controller FMU
    /// whose law has C numerics (the PI; the LPV laws have none yet and are packaged
    /// without) (`sources/`, listed in `<SourceFiles>`; FMI 2.0 only). Without it and
    /// --c-platform the FMUs are as before.
    #[arg(long)]
    c_sources: bool,
    /// Add a binary compiled from those C sources by zig (repeatable: x86_64-windows gives
    /// binaries/win64, aarch64-linux binaries/aarch64-linux, x86_64-macos binaries/darwin64,
    /// aarch64-macos binaries/aarch64-darwin; FMI 2.0 only; implies --c-sources).
    /// binaries/linux64 stays the Rust runtime.
    #[arg(long = "c-platform")]
    c_platform: Vec<String>,
}

static NO_EXTRAS: fmu::FmuExtras = fmu::FmuExtras {
    sources: Vec::new(),
    binaries: Vec::new(),
};

impl BuildFmus {
    pub fn run(self) -> Result<(), String> {
        c_needs_fmi2(&self.fmi, self.c_sources, &self.c_platform)?;
        let runtime = self.runtime.locate()?;
        let plant_extras = plant_c_extras(self.c_sources, &self.c_platform)?;
        for fmi_version in self.fmi.versions() {
            let package_with = |info: &ModelInfo, extras: &fmu::FmuExtras| -> Result<(), String> {
                let contents = fmu::FmuContents {
                    info,
                    binary: &runtime,
                    resources: vec![],
                    fmi_version,
                };
                // the C sources and binaries are FMI 2.0 only
                let extras = if fmi_version == FmiVersion::Fmi2 {
                    extras
                } else {
                    &NO_EXTRAS
                };
                let path = fmu::write_fmu_with(&contents, extras, &self.out)?;
                report(&path, &info.guid());
                Ok(())
            };
            let package = |info| package_with(info, &NO_EXTRAS);
            package_with(models::plant::info(), &plant_extras)?;
            if self.feedthrough {
                package(models::feedthrough::info())?;
            }
            if self.terminating {
                package(models::terminating::info())?;
            }
            if self.vanderpol {
                package(models::vanderpol::info())?;
            }
            for &n in &self.robots {
                package(models::plant::formation_info(n as usize)?)?;
            }
            for c in &self.controller {
                let ask = CAsk {
                    sources: self.c_sources,
                    platforms: &self.c_platform,
                    skip_unsupported: true,
                };
                export(c, &runtime, &self.out, fmi_version, ask)?;
            }
        }
        Ok(())
    }
}

/// `--c-sources` and `--c-platform` need an FMI 2.0 FMU to go into: the C runtime implements
/// FMI 2.0, so with FMI 3.0 alone they would be dropped without a word.
fn c_needs_fmi2(fmi: &FmiVersions, c_sources: bool, platforms: &[String]) -> Result<(), String> {
    if (c_sources || !platforms.is_empty()) && !fmi.versions().contains(&FmiVersion::Fmi2) {
        return Err("--c-sources / --c-platform: the C sources and the binaries built from them go into the FMI 2.0 FMU only (the C runtime implements FMI 2.0), and --fmi-version asks for FMI 3.0 alone; add --fmi-version 2".into());
    }
    Ok(())
}

/// The plant FMU's C sources and C-built binaries asked for by `--c-sources` and
/// `--c-platform` (empty when neither is given: the FMU is then as before).
fn plant_c_extras(c_sources: bool, platforms: &[String]) -> Result<fmu::FmuExtras, String> {
    if !c_sources && platforms.is_empty() {
        return Ok(fmu::FmuExtras::default());
    }
    let info = models::plant::info();
    let files = fmu::csource::all_sources(info)?;
    fmu::csource::c_extras(files, &info.model_identifier, platforms)
}

/// What `--c-sources` / `--c-platform` ask of a controller's FMU.
#[derive(Clone, Copy)]
struct CAsk<'a> {
    sources: bool,
    platforms: &'a [String],
    /// An artifact without C numerics is packaged without them (build-fmus) instead of refused.
    skip_unsupported: bool,
}

const NO_C: CAsk<'static> = CAsk {
    sources: false,
    platforms: &[],
    skip_unsupported: false,
};

fn export(
    artifact: &Path,
    runtime: &Path,
    out: &Path,
    v: FmiVersion,
    c: CAsk,
) -> Result<(), String> {
    let text = read_text(artifact)?;
    let mut c = c;
    if (c.sources || !c.platforms.is_empty()) && c.skip_unsupported {
        let spec = models::controller::ControllerSpec::from_artifact_text(&text)
            .map_err(|e| format!("{}: {e}", artifact.display()))?;
        if !fmu::csource::controller::has_c_numerics(&spec) {
            eprintln!(
                "note: {} has no C numerics (a designed anti-windup compensator): packaged without C sources",
                spec.info.model_identifier
            );
            c = NO_C;
        }
    }
    let (path, spec) =
        fmu::csource::controller::export_with_c(&text, runtime, out, v, c.sources, c.platforms)
            .map_err(|e| format!("{}: {e}", artifact.display()))?;
    report(&path, &spec.info.guid());
    Ok(())
}

#[derive(Args)]
pub struct Export {
    /// The controller artifact, e.g. controllers/lpv2.controller.json.
    #[arg(long)]
    controller: PathBuf,
    /// Output folder.
    #[arg(long, default_value = "dist")]
    out: PathBuf,
    #[command(flatten)]
    fmi: FmiVersions,
    #[command(flatten)]
    runtime: Runtime,
    /// Also write the controller's C99 sources into the FMU (`sources/`, listed in
    /// `<SourceFiles>`; FMI 2.0 only; the PI and the LPV laws without a designed
    /// anti-windup compensator: a `*_limited` artifact is refused).
    #[arg(long)]
    c_sources: bool,
    /// Add a binary compiled from the C sources by zig (repeatable: x86_64-windows,
    /// aarch64-linux, x86_64-macos, aarch64-macos; FMI 2.0 only; implies --c-sources).
    #[arg(long = "c-platform")]
    c_platform: Vec<String>,
}

impl Export {
    pub fn run(self) -> Result<(), String> {
        c_needs_fmi2(&self.fmi, self.c_sources, &self.c_platform)?;
        let runtime = self.runtime.locate()?;
        for v in self.fmi.versions() {
            let c = CAsk {
                sources: self.c_sources,
                platforms: &self.c_platform,
                skip_unsupported: false,
            };
            export(&self.controller, &runtime, &self.out, v, c)?;
        }
        Ok(())
    }
}

#[derive(Args)]
pub struct ReferenceFmu {
    #[arg(long, default_value = "paper")]
    scenario: PathBuf,
    #[arg(long, default_value = "dist")]
    out: PathBuf,
    #[command(flatten)]
    fmi: FmiVersions,
    #[command(flatten)]
    runtime: Runtime,
}

impl ReferenceFmu {
    pub fn run(self) -> Result<(), String> {
        let runtime = self.runtime.locate()?;
        let text = scenario_text(&self.scenario)?;
        for v in self.fmi.versions() {
            let (path, spec) = models::reference::export_as(&text, &runtime, &self.out, v)
                .map_err(|e| format!("{}: {e}", self.scenario.display()))?;
            report(&path, &spec.info.guid());
        }
        Ok(())
    }
}

#[derive(Args)]
pub struct ModelDescriptions {
    #[arg(long, default_value = "model-description")]
    out: PathBuf,
    /// The committed preset artifacts whose controller FMUs are described too.
    #[arg(long, default_value = "controllers")]
    controllers: PathBuf,
}

/// The preset artifacts committed under `dir` (sorted by name).
fn preset_artifacts(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| io(dir, e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.to_string_lossy().ends_with(".controller.json"))
        .collect();
    v.sort();
    Ok(v)
}

impl ModelDescriptions {
    pub fn run(self) -> Result<(), String> {
        let out = &self.out;
        std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
        let mut infos = vec![
            models::plant::info().clone(),
            models::plant::three_info().clone(),
            models::plant::two_drive_info().clone(),
        ];
        for a in preset_artifacts(&self.controllers)? {
            let spec = models::controller::ControllerSpec::from_artifact_text(&read_text(&a)?)
                .map_err(|e| format!("{}: {e}", a.display()))?;
            infos.push(spec.info);
        }
        for (_, text) in cluster_lpv::cosim::scenario::SHIPPED {
            infos.push(models::reference::ReferenceSpec::from_scenario_text(text)?.info);
        }
        let out3 = out.join("fmi3");
        std::fs::create_dir_all(&out3).map_err(|e| io(&out3, e))?;
        for info in &infos {
            let name = format!("{}.xml", info.model_identifier);
            for (p, text) in [
                (out.join(&name), fmu::model_description_xml(info)),
                (out3.join(&name), fmu::model_description_xml3(info)),
            ] {
                std::fs::write(&p, text).map_err(|e| io(&p, e))?;
                println!("wrote {}", p.display());
            }
        }
        Ok(())
    }
}

#[derive(Args)]
pub struct CrossCheck {
    #[arg(long, default_value = "out/cross-check")]
    out: PathBuf,
    /// Folder with the built FMUs.
    #[arg(long, default_value = "dist")]
    dist: PathBuf,
    /// Folder with `<Model>_in.csv` and `<Model>_ref.csv`.
    #[arg(long, default_value = "tests/reference/cross-check")]
    refs: PathBuf,
}

impl CrossCheck {
    pub fn run(self) -> Result<(), String> {
        let n = cluster_lpv::cross_check::write(&self.out, &self.dist, &self.refs, |base| {
            println!("wrote the models under {}", base.display())
        })?;
        println!("wrote {n} models");
        Ok(())
    }
}

#[derive(Args)]
pub struct Info {
    /// The .fmu file.
    fmu: PathBuf,
}

impl Info {
    pub fn run(self) -> Result<(), String> {
        let md = cluster_lpv::cosim::ModelDescription::read_from_fmu(&self.fmu)?;
        print!("{}", md.summary());
        Ok(())
    }
}
