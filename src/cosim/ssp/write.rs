//! Writing an SSP 1.0 package: one `ssd:Component` per FMU (its file under `resources/`), its
//! connectors (every connected variable and every bound parameter, with type and unit), one
//! `.ssv` parameter set per component with parameters (`resources/<component>.ssv`, bound with
//! `ssd:ParameterBinding source=...`), every connection explicit, start and stop time in
//! `ssd:DefaultExperiment` with the communication step in the OSP annotation. The bytes depend
//! only on the inputs (fixed order, fixed zip timestamps).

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

/// What goes into an `.ssp`.
pub struct SspPackage {
    pub system_name: String,
    pub description: String,
    pub components: Vec<SspComponent>,
    /// `(component, output) -> (component, input)`.
    pub connections: Vec<((String, String), (String, String))>,
    pub start_time: f64,
    pub stop_time: f64,
    pub step: f64,
}

fn type_element(btype: BaseType, unit: Option<&str>) -> String {
    let t = match btype {
        BaseType::Real => "Real",
        BaseType::Integer => "Integer",
        BaseType::Boolean => "Boolean",
        BaseType::String => "String",
    };
    match (btype, unit) {
        (BaseType::Real, Some(u)) => format!("<ssc:{t} unit=\"{}\"/>", esc(u)),
        _ => format!("<ssc:{t}/>"),
    }
}

fn value_element(v: &Setting) -> String {
    match v {
        Setting::Real(x) => format!("<ssv:Real value=\"{x:?}\"/>"),
        Setting::Integer(i) => format!("<ssv:Integer value=\"{i}\"/>"),
        Setting::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
        Setting::String(s) => format!("<ssv:String value=\"{}\"/>", esc(s)),
    }
}

/// The parameter set file of one component.
fn ssv(set_name: &str, params: &[(String, Setting)]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        s,
        "<ssv:ParameterSet xmlns:ssv=\"{NS_SSV}\" version=\"1.0\" name=\"{}\">",
        esc(set_name)
    );
    let _ = writeln!(s, "  <ssv:Parameters>");
    for (n, v) in params {
        let _ = writeln!(
            s,
            "    <ssv:Parameter name=\"{}\">{}</ssv:Parameter>",
            esc(n),
            value_element(v)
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
        "<ssd:SystemStructureDescription xmlns:ssd=\"{NS_SSD}\" xmlns:ssc=\"{NS_SSC}\" xmlns:ssv=\"{NS_SSV}\" xmlns:osp=\"{NS_OSP}\" version=\"1.0\" name=\"{}\" generationTool=\"cluster-lpv {}\"{}>",
        esc(&p.system_name),
        env!("CARGO_PKG_VERSION"),
        if p.description.is_empty() { String::new() } else { format!(" description=\"{}\"", esc(&p.description)) }
    );
    let _ = writeln!(s, "  <ssd:System name=\"{}\">", esc(&p.system_name));
    let _ = writeln!(s, "    <ssd:Elements>");
    for c in &p.components {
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
        // connectors: every connected variable, then every bound parameter (model order)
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
            let unit = v.type_xml().and_then(|t| t.unit.as_deref());
            let _ = writeln!(
                s,
                "          <ssd:Connector name=\"{}\" kind=\"{kind}\">{}</ssd:Connector>",
                esc(&v.name),
                type_element(v.base_type(), unit)
            );
        }
        let _ = writeln!(s, "        </ssd:Connectors>");
        if !c.parameters.is_empty() {
            let ssv_file = format!("resources/{}.ssv", c.name);
            let _ = writeln!(s, "        <ssd:ParameterBindings>");
            let _ = writeln!(
                s,
                "          <ssd:ParameterBinding source=\"{}\"/>",
                esc(&ssv_file)
            );
            let _ = writeln!(s, "        </ssd:ParameterBindings>");
            files.push((ssv_file, ssv(&p.system_name, &c.parameters).into_bytes()));
        }
        let _ = writeln!(s, "      </ssd:Component>");
        let bytes = std::fs::read(&c.fmu).map_err(|e| format!("{}: {e}", c.fmu.display()))?;
        files.push((file, bytes));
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
