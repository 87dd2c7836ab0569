//! Reading an SSP 1.0 or 2.0 package (or an unpacked folder, or an `.ssd` file) into a system
//! our masters run: the components and their FMUs (FMI 2.0 or 3.0), and a [`Scenario`] with no
//! signals, the SSD's explicit connections (no connection by name), the parameter values keyed
//! `Component.name`, the default experiment's start and stop time and the communication step.
//!
//! SSP 2.0 keeps SSP 1.0's namespaces and adds FMI 3.0's types, clocks, arrays and structural
//! parameters. A connector's type is read (`ssc:Real`/`ssc:Float64`, `ssc:Integer`/`ssc:Int32`,
//! `ssc:Boolean`, `ssc:String`, ...) and checked where it matters: a connection between
//! connectors of a type the master cannot transfer, an array connector (`ssc:Dimension`), a
//! structural parameter connected or given a value, and any clock are refused by name. A
//! connector that is only declared (tools such as OMSimulator declare one per variable) is
//! harmless and accepted whatever its type, except a clock: an FMU with clocks needs a master
//! that drives them, which this fixed-step one is not.

mod elements;
mod parameters;
mod step;

use crate::cosim::scenario::{ParamValue, Scenario};
use crate::cosim::ssp::xml::{self, Element};
use crate::cosim::ssp::{NS_SSC, NS_SSD, OMS_ANNOTATION, OSP_ANNOTATION, SSD_FILE};
use elements::{component, connection, Connectors};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use step::{fmu_step, oms_step_annotation, step_annotation};

/// The SSP versions this reader takes (`version` of the SSD and of an `.ssv`).
pub const VERSIONS: [&str; 2] = ["1.0", "2.0"];

/// A system read from an SSD.
pub struct SspSystem {
    /// The SSD's `version`: "1.0" or "2.0".
    pub version: String,
    /// `(component name, its FMU file)`, in the SSD's order.
    pub components: Vec<(String, PathBuf)>,
    pub scenario: Scenario,
    /// Where the communication step came from, for the user (an annotation, or the FMUs'
    /// default experiment).
    pub step_source: String,
    /// The unpacked package, removed on drop (none for a folder or an `.ssd`).
    _unpacked: Option<tempfile::TempDir>,
}

impl SspSystem {
    /// Loads and instantiates the components' FMUs, each under its SSD name.
    pub fn participants(&self) -> Result<Vec<crate::cosim::master::Participant>, String> {
        let named: Vec<(Option<String>, &Path)> = self
            .components
            .iter()
            .map(|(n, p)| (Some(n.clone()), p.as_path()))
            .collect();
        crate::cosim::master::load_named(&named).map_err(String::from)
    }
}

fn unzip(ssp: &Path, dest: &Path) -> Result<(), String> {
    let f = std::fs::File::open(ssp).map_err(|e| format!("cannot open {}: {e}", ssp.display()))?;
    let mut zip = zip::ZipArchive::new(f).map_err(|e| {
        format!(
            "{} is not an SSP package (not a zip archive: {e})",
            ssp.display()
        )
    })?;
    zip.extract(dest)
        .map_err(|e| format!("{}: cannot unpack: {e}", ssp.display()))
}

/// Reads `path`: an `.ssp` package, a folder holding `SystemStructure.ssd`, or an `.ssd` file.
pub fn read(path: &Path) -> Result<SspSystem, String> {
    let (ssd, unpacked) = if path.is_dir() {
        (path.join(SSD_FILE), None)
    } else if path.extension().is_some_and(|e| e == "ssd") {
        (path.to_path_buf(), None)
    } else {
        let dir = tempfile::Builder::new()
            .prefix("cluster-lpv-ssp-")
            .tempdir()
            .map_err(|e| format!("temporary folder: {e}"))?;
        unzip(path, dir.path())?;
        (dir.path().join(SSD_FILE), Some(dir))
    };
    let text = std::fs::read_to_string(&ssd)
        .map_err(|e| format!("{}: no {SSD_FILE} ({e})", path.display()))?;
    let base = ssd.parent().unwrap_or(Path::new(".")).to_path_buf();
    let read = interpret(&text, &base).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(SspSystem {
        version: read.version,
        components: read.components,
        scenario: read.scenario,
        step_source: read.step_source,
        _unpacked: unpacked,
    })
}

fn need<'a>(e: &'a Element, key: &str) -> Result<&'a str, String> {
    e.attr(key)
        .ok_or_else(|| format!("{} needs the attribute '{key}'", e.label()))
}

fn number(e: &Element, key: &str) -> Result<f64, String> {
    let v = need(e, key)?;
    v.trim()
        .parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| format!("{} {key}=\"{v}\" is not a finite number", e.label()))
}

/// Elements that carry only graphics, definitions nothing refers to here, tool data, meta data
/// or signatures: ignored, as SSP allows (they change nothing a master does).
fn ignorable(e: &Element) -> bool {
    (e.ns == NS_SSD
        && matches!(
            e.name.as_str(),
            "Annotations"
                | "ElementGeometry"
                | "SystemGeometry"
                | "ConnectorGeometry"
                | "ConnectionGeometry"
                | "GraphicalElements"
                | "Units"
                | "Enumerations"
                | "MetaData"
        ))
        || (e.ns == NS_SSC && matches!(e.name.as_str(), "MetaData" | "Signature"))
}

fn unsupported(e: &Element, within: &str) -> String {
    format!("{} in {within} is not supported by this master", e.label())
}

/// What [`interpret`] reads from an SSD.
struct Read {
    version: String,
    components: Vec<(String, PathBuf)>,
    scenario: Scenario,
    step_source: String,
}

fn interpret(text: &str, base: &Path) -> Result<Read, String> {
    let root = xml::parse(text)?;
    let version = ssd_version(&root)?;
    let top = top_level(&root)?;
    let system = top.system.ok_or("no <ssd:System>")?;
    let name = need(system, "name")?.to_string();
    let contents = system_contents(system, base)?;
    let components = contents.components;
    if components.is_empty() {
        return Err("the system has no <ssd:Component>".into());
    }
    let stop = top.stop.ok_or(
        "<ssd:DefaultExperiment stopTime=...> is needed: SSP gives this master no other stop time",
    )?;
    let (step, step_source) = communication_step(top.osp_step, contents.oms_step, &components)?;
    // the connections refer to components by their SSD names, which are our participant names
    let connections = contents
        .connections
        .into_iter()
        .map(|(a, b): (String, String)| [a, b])
        .collect();
    let scenario = Scenario {
        name,
        description: String::new(),
        start_time: top.start,
        stop_time: stop,
        step,
        signals: BTreeMap::new(),
        parameters: contents.parameters,
        connections,
        auto_connect: false,
    };
    scenario.validate()?;
    Ok(Read {
        version,
        components,
        scenario,
        step_source,
    })
}

/// The root's SSP version, checked to be one this reader takes.
fn ssd_version(root: &Element) -> Result<String, String> {
    if !root.is(NS_SSD, "SystemStructureDescription") {
        return Err(format!(
            "the root element is {} in namespace '{}', not <ssd:SystemStructureDescription> of SSP 1.0 or 2.0",
            root.label(),
            root.ns
        ));
    }
    let version = need(root, "version")?.to_string();
    if !VERSIONS.contains(&version.as_str()) {
        return Err(format!(
            "<ssd:SystemStructureDescription version=\"{version}\">: only SSP 1.0 and 2.0 are supported"
        ));
    }
    Ok(version)
}

/// What the root holds: the system and the default experiment.
struct TopLevel<'a> {
    system: Option<&'a Element>,
    start: f64,
    stop: Option<f64>,
    /// The step of the OSP annotation on `ssd:DefaultExperiment`.
    osp_step: Option<f64>,
}

fn top_level(root: &Element) -> Result<TopLevel<'_>, String> {
    let mut top = TopLevel {
        system: None,
        start: 0.0,
        stop: None,
        osp_step: None,
    };
    for c in &root.children {
        if c.is(NS_SSD, "System") {
            top.system = Some(c);
        } else if c.is(NS_SSD, "DefaultExperiment") {
            if c.attr("startTime").is_some() {
                top.start = number(c, "startTime")?;
            }
            if c.attr("stopTime").is_some() {
                top.stop = Some(number(c, "stopTime")?);
            }
            top.osp_step = step_annotation(c)?;
        } else if !ignorable(c) {
            return Err(unsupported(c, "<ssd:SystemStructureDescription>"));
        }
    }
    Ok(top)
}

/// What the system holds: its components, their parameter values and the connections.
struct SystemContents {
    components: Vec<(String, PathBuf)>,
    parameters: BTreeMap<String, ParamValue>,
    connections: Vec<(String, String)>,
    /// The step of OMSimulator's annotation on `ssd:System`.
    oms_step: Option<f64>,
}

fn system_contents(system: &Element, base: &Path) -> Result<SystemContents, String> {
    let mut components = Vec::new();
    let mut connectors: BTreeMap<String, Connectors> = BTreeMap::new();
    let mut parameters = BTreeMap::new();
    let mut connections = Vec::new();
    let mut oms_step = None;
    for c in &system.children {
        if c.is(NS_SSD, "Elements") {
            for el in &c.children {
                if el.is(NS_SSD, "Component") {
                    let (cname, fmu, conns) = component(el, base, &mut parameters)?;
                    if connectors.insert(cname.clone(), conns).is_some() {
                        return Err(format!("two components are named '{cname}'"));
                    }
                    components.push((cname, fmu));
                } else if el.is(NS_SSD, "System") {
                    return Err("a nested <ssd:System> (a subsystem) is not supported by this master: flatten the system".into());
                } else if !ignorable(el) {
                    return Err(unsupported(el, "<ssd:Elements>"));
                }
            }
        } else if c.is(NS_SSD, "Connections") {
            for k in &c.children {
                if k.is(NS_SSD, "Connection") {
                    connections.push(connection(k, &connectors)?);
                } else if !ignorable(k) {
                    return Err(unsupported(k, "<ssd:Connections>"));
                }
            }
        } else if c.is(NS_SSD, "Connectors") && !c.children.is_empty() {
            return Err("<ssd:Connectors> on the system (an open system with external inputs or outputs) is not supported: every input must be connected inside".into());
        } else if c.is(NS_SSD, "ParameterBindings") && !c.children.is_empty() {
            return Err("<ssd:ParameterBindings> on the system is not supported: bind parameter values to each <ssd:Component>".into());
        } else if c.is(NS_SSD, "Annotations") {
            oms_step = oms_step_annotation(c)?;
        } else if !(ignorable(c) || c.is(NS_SSD, "Connectors") || c.is(NS_SSD, "ParameterBindings"))
        {
            return Err(unsupported(c, "<ssd:System>"));
        }
    }
    Ok(SystemContents {
        components,
        parameters,
        connections,
        oms_step,
    })
}

/// The communication step and where it came from: the OSP annotation, OMSimulator's (they
/// must agree where both are given), or the FMUs' own.
fn communication_step(
    osp_step: Option<f64>,
    oms_step: Option<f64>,
    components: &[(String, PathBuf)],
) -> Result<(f64, String), String> {
    Ok(match (osp_step, oms_step) {
        (Some(a), Some(b)) if a != b => {
            return Err(format!(
                "two communication steps: {a} s in the {OSP_ANNOTATION} annotation of <ssd:DefaultExperiment> and {b} s in the {OMS_ANNOTATION} annotation of <ssd:System>"
            ))
        }
        (Some(a), _) => (
            a,
            format!("the {OSP_ANNOTATION} annotation (osp:FixedStepAlgorithm baseStepSize)"),
        ),
        (None, Some(b)) => (
            b,
            format!("the {OMS_ANNOTATION} annotation (oms:FixedStepMaster stepSize)"),
        ),
        (None, None) => fmu_step(components)?,
    })
}
