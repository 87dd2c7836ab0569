//! Zips an FMU: `modelDescription.xml`, the runtime as `binaries/linux64/<id>.so` (FMI 2.0) or
//! `binaries/x86_64-linux/<id>.so` (FMI 3.0), `documentation/index.html` and any resources.
//! Entries are written in a fixed order with a fixed timestamp and permissions, so the same
//! inputs give a byte-identical `.fmu`. The FMI 2.0 FMU is `<id>.fmu`, the FMI 3.0 one
//! `<id>-fmi3.fmu`, so both versions sit side by side in one folder.

use crate::fmi::model::ModelInfo;
use crate::fmi::FmiVersion;
use std::io::Write;
use std::path::{Path, PathBuf};

/// What goes into one FMU besides what follows from the model's info.
pub struct FmuContents<'a> {
    pub info: &'a ModelInfo,
    /// The runtime shared library (the crate's cdylib built without the `synth` feature).
    pub binary: &'a Path,
    /// Files under `resources/`: relative path and bytes.
    pub resources: Vec<(String, Vec<u8>)>,
    /// Which standard the FMU follows (the binary is the same: it exports both C ABIs).
    pub fmi_version: FmiVersion,
}

/// The file name of a model's FMU in a version.
pub fn fmu_file_name(model_identifier: &str, v: FmiVersion) -> String {
    match v {
        FmiVersion::Fmi2 => format!("{model_identifier}.fmu"),
        FmiVersion::Fmi3 => format!("{model_identifier}-fmi3.fmu"),
    }
}

/// What a multi-platform or source FMU adds (issue 24); empty for the default export, whose
/// bytes it then leaves as they were.
#[derive(Debug, Clone, Default)]
pub struct FmuExtras {
    /// Files under `sources/` (name, text); the `.c` ones are listed in `<SourceFiles>`
    /// (FMI 2.0 only).
    pub sources: Vec<(String, String)>,
    /// More binaries: the platform folder under `binaries/` (e.g. `win64`), the file name and
    /// its bytes.
    pub binaries: Vec<(String, String, Vec<u8>)>,
}

/// Writes `<out_dir>/<modelIdentifier>.fmu` and returns its path.
pub fn write_fmu(contents: &FmuContents, out_dir: &Path) -> Result<PathBuf, String> {
    write_fmu_with(contents, &FmuExtras::default(), out_dir)
}

/// [`write_fmu`] with C sources and binaries of other platforms (issue 24).
pub fn write_fmu_with(
    contents: &FmuContents,
    extras: &FmuExtras,
    out_dir: &Path,
) -> Result<PathBuf, String> {
    let info = contents.info;
    let so = read_runtime(contents.binary)?;
    std::fs::create_dir_all(out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let path = out_dir.join(fmu_file_name(&info.model_identifier, contents.fmi_version));
    if !extras.sources.is_empty() && contents.fmi_version == FmiVersion::Fmi3 {
        return Err(format!(
            "model {}: C sources are packaged into FMI 2.0 FMUs only so far (FMI 3.0 needs sources/buildDescription.xml)",
            info.model_identifier
        ));
    }
    let units = super::csource::compilation_units(&extras.sources);
    let (description, platform) = match contents.fmi_version {
        FmiVersion::Fmi2 => (
            super::description::model_description_xml_with_sources(info, &units),
            "linux64",
        ),
        FmiVersion::Fmi3 => (super::model_description_xml3(info), "x86_64-linux"),
    };
    let mut entries: Vec<Entry> = vec![
        (
            "modelDescription.xml".into(),
            description.into_bytes(),
            0o644,
        ),
        (
            format!("binaries/{platform}/{}.so", info.model_identifier),
            so,
            0o755,
        ),
        (
            "documentation/index.html".into(),
            super::documentation::index_html(info, contents.fmi_version).into_bytes(),
            0o644,
        ),
    ];
    entries.extend(extra_entries(extras, platform)?);
    entries.extend(resource_entries(&contents.resources)?);
    write_zip(&path, entries)?;
    Ok(path)
}

/// One zip entry: its path in the FMU, its bytes, its Unix permissions.
type Entry = (String, Vec<u8>, u32);

/// The runtime shared library's bytes, checked to be ELF.
fn read_runtime(binary: &Path) -> Result<Vec<u8>, String> {
    let so = std::fs::read(binary).map_err(|e| {
        format!(
            "cannot read the FMU runtime binary {}: {e}",
            binary.display()
        )
    })?;
    if so.len() < 4 || &so[..4] != b"\x7fELF" {
        return Err(format!("{} is not an ELF shared library", binary.display()));
    }
    Ok(so)
}

/// The other platforms' binaries (each in one folder under `binaries/` other than the Rust
/// runtime's `platform`), then the C sources under `sources/`.
fn extra_entries(extras: &FmuExtras, platform: &str) -> Result<Vec<Entry>, String> {
    let mut entries = Vec::new();
    for (dir, file, bytes) in &extras.binaries {
        if dir == platform || dir.contains('/') || dir.contains("..") || file.contains('/') {
            return Err(format!(
                "extra binary binaries/{dir}/{file}: the platform must be a single folder other than {platform} (the Rust runtime's)"
            ));
        }
        entries.push((format!("binaries/{dir}/{file}"), bytes.clone(), 0o755));
    }
    for (name, text) in &extras.sources {
        if name.contains('/') || name.contains("..") {
            return Err(format!(
                "source file name '{name}' must be a plain file name inside sources/"
            ));
        }
        entries.push((format!("sources/{name}"), text.clone().into_bytes(), 0o644));
    }
    Ok(entries)
}

/// The resources under `resources/`, sorted by name (a fixed order: the same inputs give the
/// same bytes).
fn resource_entries(resources: &[(String, Vec<u8>)]) -> Result<Vec<Entry>, String> {
    let mut res = resources.to_vec();
    res.sort_by(|a, b| a.0.cmp(&b.0));
    let mut entries = Vec::new();
    for (name, bytes) in res {
        if name.contains("..") || name.starts_with('/') {
            return Err(format!(
                "resource name '{name}' must be a relative path inside resources/"
            ));
        }
        entries.push((format!("resources/{name}"), bytes, 0o644));
    }
    Ok(entries)
}

/// Zips `entries` in their order with a fixed timestamp into `path.tmp`, then moves it to
/// `path` (a reader never sees half an FMU).
fn write_zip(path: &Path, entries: Vec<Entry>) -> Result<(), String> {
    let tmp = path.with_extension("fmu.tmp");
    let file =
        std::fs::File::create(&tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    for (name, bytes, mode) in entries {
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .compression_level(Some(6))
            .last_modified_time(zip::DateTime::default())
            .unix_permissions(mode);
        zip.start_file(name.as_str(), opts)
            .map_err(|e| format!("zip: {e}"))?;
        zip.write_all(&bytes).map_err(|e| format!("zip: {e}"))?;
    }
    zip.finish().map_err(|e| format!("zip: {e}"))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("cannot move the FMU into place: {e}"))?;
    Ok(())
}
