//! Writing an SSP package: one `ssd:Component` per FMU (its file under `resources/`), its
//! connectors (every connected variable and every bound parameter, with type and unit), one
//! `.ssv` parameter set per component with parameters (`resources/<component>.ssv`, bound with
//! `ssd:ParameterBinding source=...`), every connection explicit, start and stop time in
//! `ssd:DefaultExperiment` with the communication step in the OSP annotation. The bytes depend
//! only on the inputs (fixed order, fixed zip timestamps).
//!
//! [`SspVersion::V1`] writes SSP 1.0, which knows FMI 1.0 and 2.0 only: an FMI 3.0 FMU is
//! refused. [`SspVersion::V2`] writes SSP 2.0 (`version="2.0"` on the SSD and the `.ssv`), whose
//! connector and parameter types follow each FMU's FMI version: `ssc:Float64`, `ssc:Int32`
//! (and `ssv:Float64`, `ssv:Int32`) for an FMI 3.0 FMU, `ssc:Real`, `ssc:Integer` for an FMI 2.0
//! one, `Boolean` and `String` for both.

use super::xml::esc;
use super::{NS_OSP, NS_SSC, NS_SSD, NS_SSV, OSP_ANNOTATION, SSD_FILE};
use crate::cosim::description::{BaseType, ModelDescription};
use crate::cosim::plan::Setting;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// One FMU of the package.
pub struct SspComponent {
    /// Its name in the SSD (connections and parameters refer to it).
    pub name: String,
    pub fmu: PathBuf,
    pub description: ModelDescription,
    /// `(variable, value)` bound in the component's parameter set.
    pub parameters: Vec<(String, Setting)>,
}

/// The SSP version of a package.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SspVersion {
    /// SSP 1.0 (FMI 1.0 and 2.0 components): libcosim and fmpy read it.
    V1,
    /// SSP 2.0 (FMI 3.0 components too).
    V2,
}

impl SspVersion {
    /// The `version` attribute.
    pub fn attr(self) -> &'static str {
        match self {
            SspVersion::V1 => "1.0",
            SspVersion::V2 => "2.0",
        }
    }
}

/// What goes into an `.ssp`.
pub struct SspPackage {
    pub version: SspVersion,
    pub system_name: String,
    pub description: String,
    pub components: Vec<SspComponent>,
    /// `(component, output) -> (component, input)`.
    pub connections: Vec<((String, String), (String, String))>,
    pub start_time: f64,
    pub stop_time: f64,
    pub step: f64,
}

/// The type names SSP uses for a variable of an FMU of this FMI version: FMI 3.0 names its
/// types Float64 and Int32 (SSP 2.0 has both those and FMI 2.0's Real and Integer).
fn type_name(btype: BaseType, fmi3: bool) -> &'static str {
    match (btype, fmi3) {
        (BaseType::Real, false) => "Real",
        (BaseType::Real, true) => "Float64",
        (BaseType::Integer, false) => "Integer",
        (BaseType::Integer, true) => "Int32",
        (BaseType::Boolean, _) => "Boolean",
        (BaseType::String, _) => "String",
    }
}

fn type_element(btype: BaseType, fmi3: bool, unit: Option<&str>) -> String {
    let t = type_name(btype, fmi3);
    match (btype, unit) {
        (BaseType::Real, Some(u)) => format!("<ssc:{t} unit=\"{}\"/>", esc(u)),
        _ => format!("<ssc:{t}/>"),
    }
}

fn value_element(v: &Setting, fmi3: bool) -> String {
    match v {
        Setting::Real(x) => format!("<ssv:{} value=\"{x:?}\"/>", type_name(BaseType::Real, fmi3)),
        Setting::Integer(i) => format!(
            "<ssv:{} value=\"{i}\"/>",
            type_name(BaseType::Integer, fmi3)
        ),
        Setting::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
        Setting::String(s) => format!("<ssv:String value=\"{}\"/>", esc(s)),
    }
}

/// The parameter set file of one component.
fn ssv(set_name: &str, params: &[(String, Setting)], version: SspVersion, fmi3: bool) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        s,
        "<ssv:ParameterSet xmlns:ssv=\"{NS_SSV}\" version=\"{}\" name=\"{}\">",
        version.attr(),
        esc(set_name)
    );
    let _ = writeln!(s, "  <ssv:Parameters>");
    for (n, v) in params {
        let _ = writeln!(
            s,
            "    <ssv:Parameter name=\"{}\">{}</ssv:Parameter>",
            esc(n),
            value_element(v, fmi3)
        );
    }
    let _ = writeln!(s, "  </ssv:Parameters>");
    let _ = writeln!(s, "</ssv:ParameterSet>");
    s
}

/// The SSD and the files it references, in package order.
pub fn entries(p: &SspPackage) -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    let mut s = String::new();
    let _ = writeln!(s, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        s,
        "<ssd:SystemStructureDescription xmlns:ssd=\"{NS_SSD}\" xmlns:ssc=\"{NS_SSC}\" xmlns:ssv=\"{NS_SSV}\" xmlns:osp=\"{NS_OSP}\" version=\"{}\" name=\"{}\" generationTool=\"cluster-lpv {}\"{}>",
        p.version.attr(),
        esc(&p.system_name),
        env!("CARGO_PKG_VERSION"),
        if p.description.is_empty() { String::new() } else { format!(" description=\"{}\"", esc(&p.description)) }
    );
    let _ = writeln!(s, "  <ssd:System name=\"{}\">", esc(&p.system_name));
    let _ = writeln!(s, "    <ssd:Elements>");
    for c in &p.components {
        component(&mut s, &mut files, p, c)?;
    }
    let _ = writeln!(s, "    </ssd:Elements>");
    let _ = writeln!(s, "    <ssd:Connections>");
    for ((a, x), (b, y)) in &p.connections {
        let _ = writeln!(
            s,
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>",
            esc(a),
            esc(x),
            esc(b),
            esc(y)
        );
    }
    let _ = writeln!(s, "    </ssd:Connections>");
    let _ = writeln!(s, "  </ssd:System>");
    let _ = writeln!(
        s,
        "  <ssd:DefaultExperiment startTime=\"{:?}\" stopTime=\"{:?}\">",
        p.start_time, p.stop_time
    );
    let _ = writeln!(s, "    <ssd:Annotations>");
    let _ = writeln!(s, "      <ssc:Annotation type=\"{OSP_ANNOTATION}\">");
    let _ = writeln!(
        s,
        "        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{:?}\"/></osp:Algorithm>",
        p.step
    );
    let _ = writeln!(s, "      </ssc:Annotation>");
    let _ = writeln!(s, "    </ssd:Annotations>");
    let _ = writeln!(s, "  </ssd:DefaultExperiment>");
    let _ = writeln!(s, "</ssd:SystemStructureDescription>");
    files.insert(0, (SSD_FILE.to_string(), s.into_bytes()));
    Ok(files)
}

/// One `ssd:Component` of the SSD in `s`; its `.ssv` (if it has parameters) and its FMU go to
/// `files`.
fn component(
    s: &mut String,
    files: &mut Vec<(String, Vec<u8>)>,
    p: &SspPackage,
    c: &SspComponent,
) -> Result<(), String> {
    let fmi3 = c.description.is_fmi3();
    if fmi3 && p.version == SspVersion::V1 {
        return Err(format!(
            "{}: an FMI 3.0 FMU ({}) cannot be a component of an SSP 1.0 package (SSP 1.0 knows FMI 1.0 and 2.0): write SSP 2.0",
            c.name,
            c.fmu.display()
        ));
    }
    let file = format!(
        "resources/{}",
        c.fmu
            .file_name()
            .and_then(|f| f.to_str())
            .ok_or("an FMU path without a file name")?
    );
    let _ = writeln!(
        s,
        "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" implementation=\"CoSimulation\" source=\"{}\">",
        esc(&c.name),
        esc(&file)
    );
    connectors(s, p, c, fmi3)?;
    if !c.parameters.is_empty() {
        let ssv_file = format!("resources/{}.ssv", c.name);
        let _ = writeln!(s, "        <ssd:ParameterBindings>");
        let _ = writeln!(
            s,
            "          <ssd:ParameterBinding source=\"{}\"/>",
            esc(&ssv_file)
        );
        let _ = writeln!(s, "        </ssd:ParameterBindings>");
        files.push((
            ssv_file,
            ssv(&p.system_name, &c.parameters, p.version, fmi3).into_bytes(),
        ));
    }
    let _ = writeln!(s, "      </ssd:Component>");
    let bytes = std::fs::read(&c.fmu).map_err(|e| format!("{}: {e}", c.fmu.display()))?;
    files.push((file, bytes));
    Ok(())
}

/// The component's `ssd:Connectors`: every connected variable, then every bound parameter
/// (model order).
fn connectors(s: &mut String, p: &SspPackage, c: &SspComponent, fmi3: bool) -> Result<(), String> {
    let used: Vec<&str> = p
        .connections
        .iter()
        .flat_map(|((a, x), (b, y))| [(a, x), (b, y)])
        .filter(|(comp, _)| *comp == &c.name)
        .map(|(_, v)| v.as_str())
        .chain(c.parameters.iter().map(|(n, _)| n.as_str()))
        .collect();
    let _ = writeln!(s, "        <ssd:Connectors>");
    for v in &c.description.model_variables.vars {
        if !used.contains(&v.name.as_str()) {
            continue;
        }
        let kind = match v.causality.as_str() {
            "input" => "input",
            "output" => "output",
            "parameter" => "parameter",
            "calculatedParameter" => "calculatedParameter",
            other => {
                return Err(format!(
                    "{}.{}: causality {other} cannot be a connector",
                    c.name, v.name
                ))
            }
        };
        if let Some(n) = v.array_len {
            return Err(format!(
                "{}.{}: an array of {n} values cannot be a connector here (connect or bind scalars)",
                c.name, v.name
            ));
        }
        let unit = v.type_xml().and_then(|t| t.unit.as_deref());
        let _ = writeln!(
            s,
            "          <ssd:Connector name=\"{}\" kind=\"{kind}\">{}</ssd:Connector>",
            esc(&v.name),
            type_element(v.base_type(), fmi3, unit)
        );
    }
    let _ = writeln!(s, "        </ssd:Connectors>");
    Ok(())
}

/// Writes the package to `out` (deterministic bytes).
pub fn write(p: &SspPackage, out: &Path) -> Result<(), String> {
    let files = entries(p)?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let f = std::fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(f);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let io = |e: zip::result::ZipError| format!("{}: {e}", out.display());
    for (name, bytes) in files {
        zip.start_file(name, opts).map_err(io)?;
        zip.write_all(&bytes)
            .map_err(|e| format!("{}: {e}", out.display()))?;
    }
    zip.finish().map_err(io)?;
    Ok(())
}
