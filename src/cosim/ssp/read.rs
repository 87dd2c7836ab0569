//! Reading an SSP package (or an unpacked folder, or an `.ssd` file) into a system our masters
//! run: the components and their FMUs, and a [`Scenario`] with no signals, the SSD's explicit
//! connections (no connection by name), the parameter values keyed `Component.name`, the
//! default experiment's start and stop time and the communication step of the OSP annotation.

use super::xml::{self, Element};
use super::{NS_OSP, NS_SSC, NS_SSD, NS_SSV, OSP_ANNOTATION, SSD_FILE};
use crate::cosim::scenario::{ParamValue, Scenario};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A system read from an SSD.
pub struct SspSystem {
    /// `(component name, its FMU file)`, in the SSD's order.
    pub components: Vec<(String, PathBuf)>,
    pub scenario: Scenario,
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
    let (components, scenario) =
        interpret(&text, &base).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(SspSystem {
        components,
        scenario,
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

/// Elements that carry only graphics or tool data: ignored, as SSP allows.
fn ignorable(e: &Element) -> bool {
    e.ns == NS_SSD
        && matches!(
            e.name.as_str(),
            "Annotations"
                | "ElementGeometry"
                | "SystemGeometry"
                | "ConnectorGeometry"
                | "ConnectionGeometry"
                | "GraphicalElements"
                | "Units"
                | "MetaData"
        )
}

fn unsupported(e: &Element, within: &str) -> String {
    format!("{} in {within} is not supported by this master", e.label())
}

fn interpret(text: &str, base: &Path) -> Result<(Vec<(String, PathBuf)>, Scenario), String> {
    let root = xml::parse(text)?;
    if !root.is(NS_SSD, "SystemStructureDescription") {
        return Err(format!(
            "the root element is {} in namespace '{}', not <ssd:SystemStructureDescription> of SSP 1.0",
            root.label(),
            root.ns
        ));
    }
    let version = need(&root, "version")?;
    if version != "1.0" {
        return Err(format!(
            "<ssd:SystemStructureDescription version=\"{version}\">: only SSP 1.0 is supported"
        ));
    }
    let mut system = None;
    let (mut start, mut stop, mut step) = (0.0, None, None);
    for c in &root.children {
        if c.is(NS_SSD, "System") {
            system = Some(c);
        } else if c.is(NS_SSD, "DefaultExperiment") {
            if c.attr("startTime").is_some() {
                start = number(c, "startTime")?;
            }
            if c.attr("stopTime").is_some() {
                stop = Some(number(c, "stopTime")?);
            }
            step = step_annotation(c)?;
        } else if !ignorable(c) {
            return Err(unsupported(c, "<ssd:SystemStructureDescription>"));
        }
    }
    let system = system.ok_or("no <ssd:System>")?;
    let name = need(system, "name")?.to_string();
    let mut components = Vec::new();
    let mut connectors: BTreeMap<String, BTreeMap<String, String>> = BTreeMap::new();
    let mut parameters = BTreeMap::new();
    let mut connections = Vec::new();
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
        } else if !(ignorable(c) || c.is(NS_SSD, "Connectors") || c.is(NS_SSD, "ParameterBindings"))
        {
            return Err(unsupported(c, "<ssd:System>"));
        }
    }
    if components.is_empty() {
        return Err("the system has no <ssd:Component>".into());
    }
    let stop = stop.ok_or(
        "<ssd:DefaultExperiment stopTime=...> is needed: SSP gives this master no other stop time",
    )?;
    let step = step.ok_or(format!(
        "no communication step: add <ssc:Annotation type=\"{OSP_ANNOTATION}\"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"...\"/></osp:Algorithm></ssc:Annotation> to <ssd:DefaultExperiment>'s <ssd:Annotations>"
    ))?;
    // the connections refer to components by their SSD names, which are our participant names
    let connections = connections
        .into_iter()
        .map(|(a, b): (String, String)| [a, b])
        .collect();
    let scenario = Scenario {
        name,
        description: String::new(),
        start_time: start,
        stop_time: stop,
        step,
        signals: BTreeMap::new(),
        parameters,
        connections,
        auto_connect: false,
    };
    scenario.validate()?;
    Ok((components, scenario))
}

/// The OSP fixed-step annotation's `baseStepSize`, if present.
fn step_annotation(default_experiment: &Element) -> Result<Option<f64>, String> {
    let mut step = None;
    for a in &default_experiment.children {
        if !a.is(NS_SSD, "Annotations") {
            return Err(unsupported(a, "<ssd:DefaultExperiment>"));
        }
        for ann in &a.children {
            if !(ann.is(NS_SSC, "Annotation") && ann.attr("type") == Some(OSP_ANNOTATION)) {
                continue; // another tool's annotation
            }
            for alg in &ann.children {
                if alg.is(NS_OSP, "Algorithm") {
                    for f in &alg.children {
                        if f.is(NS_OSP, "FixedStepAlgorithm") {
                            let h = number(f, "baseStepSize")?;
                            if !(h > 0.0) {
                                return Err(format!("{} baseStepSize must be > 0", f.label()));
                            }
                            step = Some(h);
                        } else {
                            return Err(format!(
                                "{}: only a fixed-step algorithm is supported",
                                f.label()
                            ));
                        }
                    }
                }
            }
        }
    }
    Ok(step)
}

type Connectors = BTreeMap<String, String>;

fn component(
    el: &Element,
    base: &Path,
    parameters: &mut BTreeMap<String, ParamValue>,
) -> Result<(String, PathBuf, Connectors), String> {
    let name = need(el, "name")?.to_string();
    let at = format!("<ssd:Component name=\"{name}\">");
    if let Some(t) = el.attr("type") {
        if t != "application/x-fmu-sharedlibrary" {
            return Err(format!(
                "{at}: type \"{t}\" is not an FMU (application/x-fmu-sharedlibrary)"
            ));
        }
    }
    if let Some(i) = el.attr("implementation") {
        if !matches!(i, "CoSimulation" | "any") {
            return Err(format!(
                "{at}: implementation \"{i}\": this master runs co-simulation FMUs only"
            ));
        }
    }
    let source = need(el, "source").map_err(|e| format!("{at}: {e}"))?;
    if source.contains("://") && !source.starts_with("file://") {
        return Err(format!(
            "{at}: source \"{source}\": only files inside the package are supported"
        ));
    }
    let fmu = base.join(source.trim_start_matches("file://"));
    if !fmu.is_file() {
        return Err(format!(
            "{at}: source \"{source}\" is not in the package ({})",
            fmu.display()
        ));
    }
    let mut conns = Connectors::new();
    for c in &el.children {
        if c.is(NS_SSD, "Connectors") {
            for k in &c.children {
                if k.is(NS_SSD, "Connector") {
                    let cn = need(k, "name").map_err(|e| format!("{at}: {e}"))?;
                    let kind = need(k, "kind").map_err(|e| format!("{at}: {e}"))?;
                    conns.insert(cn.to_string(), kind.to_string());
                } else if !ignorable(k) {
                    return Err(unsupported(k, &at));
                }
            }
        } else if c.is(NS_SSD, "ParameterBindings") {
            for b in &c.children {
                if b.is(NS_SSD, "ParameterBinding") {
                    binding(b, &name, &at, base, parameters)?;
                } else if !ignorable(b) {
                    return Err(unsupported(b, &at));
                }
            }
        } else if !ignorable(c) {
            return Err(unsupported(c, &at));
        }
    }
    Ok((name, fmu, conns))
}

fn binding(
    b: &Element,
    component: &str,
    at: &str,
    base: &Path,
    parameters: &mut BTreeMap<String, ParamValue>,
) -> Result<(), String> {
    if let Some(t) = b.attr("type") {
        if t != "application/x-ssp-parameter-set" {
            return Err(format!(
                "{at}: <ssd:ParameterBinding type=\"{t}\"> is not an SSP parameter set"
            ));
        }
    }
    let prefix = b.attr("prefix").unwrap_or("");
    let mut sets = Vec::new();
    let file_root;
    if let Some(src) = b.attr("source") {
        let p = base.join(src);
        let text = std::fs::read_to_string(&p)
            .map_err(|e| format!("{at}: parameter binding source \"{src}\": {e}"))?;
        file_root = xml::parse(&text).map_err(|e| format!("{src}: {e}"))?;
        sets.push(&file_root);
    }
    for c in &b.children {
        if c.is(NS_SSD, "ParameterValues") {
            sets.extend(c.children.iter());
        } else if c.is(NS_SSD, "ParameterMapping") {
            return Err(format!("{at}: <ssd:ParameterMapping> is not supported by this master (name the parameters as the FMU does)"));
        } else if !ignorable(c) {
            return Err(unsupported(c, at));
        }
    }
    for set in sets {
        if !set.is(NS_SSV, "ParameterSet") {
            return Err(format!(
                "{at}: a parameter binding holds {}, not <ssv:ParameterSet>",
                set.label()
            ));
        }
        for ps in &set.children {
            if ps.is(NS_SSV, "Parameters") {
                for p in &ps.children {
                    if !p.is(NS_SSV, "Parameter") {
                        return Err(unsupported(p, "<ssv:Parameters>"));
                    }
                    let pname = need(p, "name")?;
                    let value = parameter_value(p, pname)?;
                    parameters.insert(format!("{component}.{prefix}{pname}"), value);
                }
            } else if !(ps.is(NS_SSV, "Annotations")
                || ps.is(NS_SSV, "Units")
                || ps.is(NS_SSV, "Enumerations"))
            {
                return Err(unsupported(ps, "<ssv:ParameterSet>"));
            }
        }
    }
    Ok(())
}

fn parameter_value(p: &Element, name: &str) -> Result<ParamValue, String> {
    let at = format!("<ssv:Parameter name=\"{name}\">");
    let v = p
        .children
        .iter()
        .find(|c| c.ns == NS_SSV && c.name != "Annotations")
        .ok_or_else(|| format!("{at} has no value element"))?;
    let raw = need(v, "value").map_err(|e| format!("{at}: {e}"))?;
    Ok(match v.name.as_str() {
        "Real" => ParamValue::Real(number(v, "value").map_err(|e| format!("{at}: {e}"))?),
        "Integer" => ParamValue::Integer(
            raw.trim()
                .parse()
                .map_err(|_| format!("{at}: <ssv:Integer value=\"{raw}\"> is not an integer"))?,
        ),
        "Boolean" => ParamValue::Boolean(match raw.trim() {
            "true" | "1" => true,
            "false" | "0" => false,
            _ => {
                return Err(format!(
                    "{at}: <ssv:Boolean value=\"{raw}\"> is not true or false"
                ))
            }
        }),
        "String" => ParamValue::String(raw.to_string()),
        _ => {
            return Err(format!(
                "{at}: {} values are not supported by this master",
                v.label()
            ))
        }
    })
}

fn connection(
    k: &Element,
    connectors: &BTreeMap<String, Connectors>,
) -> Result<(String, String), String> {
    for c in &k.children {
        if !ignorable(c) {
            return Err(format!(
                "{} on a connection (a transformation) is not supported by this master",
                c.label()
            ));
        }
    }
    let end = |el: &str, conn: &str| -> Result<String, String> {
        let e = k.attr(el).ok_or_else(|| {
            format!("<ssd:Connection> without {el}: a connection to the system's own connectors is not supported")
        })?;
        let c = need(k, conn)?;
        let known = connectors
            .get(e)
            .ok_or_else(|| format!("<ssd:Connection {el}=\"{e}\">: no component of that name"))?;
        if !known.contains_key(c) {
            return Err(format!(
                "<ssd:Connection {el}=\"{e}\" {conn}=\"{c}\">: {e} declares no connector '{c}'"
            ));
        }
        Ok(format!("{e}.{c}"))
    };
    Ok((
        end("startElement", "startConnector")?,
        end("endElement", "endConnector")?,
    ))
}
