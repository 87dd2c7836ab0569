//! The SSD's components, their connectors and the connections between them, checked against
//! what this master can honour.

use super::parameters::binding;
use super::{ignorable, need, unsupported};
use crate::cosim::scenario::ParamValue;
use crate::cosim::ssp::xml::Element;
use crate::cosim::ssp::{NS_SSC, NS_SSD};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A component's connector as declared in the SSD: what decides whether a connection to it or
/// a value for it can be honoured.
#[derive(Debug, Clone)]
pub(super) struct Connector {
    pub(super) kind: String,
    /// The type element's local name (`Real`, `Float64`, ...), if one is given.
    pub(super) type_name: Option<String>,
    /// Has `ssc:Dimension` children: an array connector.
    pub(super) array: bool,
}

/// Connector types whose values this master transfers (FMI 2.0 Real, Integer, Boolean,
/// String; FMI 3.0 Float64, Int32, Boolean, String; an FMI 2.0 enumeration is an integer).
const TRANSFERABLE: [&str; 7] = [
    "Real",
    "Float64",
    "Integer",
    "Int32",
    "Boolean",
    "String",
    "Enumeration",
];

pub(super) type Connectors = BTreeMap<String, Connector>;

fn connector(k: &Element, at: &str) -> Result<(String, Connector), String> {
    let name = need(k, "name").map_err(|e| format!("{at}: {e}"))?;
    let kind = need(k, "kind").map_err(|e| format!("{at}: {e}"))?;
    let here = format!("{at}: <ssd:Connector name=\"{name}\">");
    let mut c = Connector {
        kind: kind.to_string(),
        type_name: None,
        array: false,
    };
    for t in &k.children {
        if t.ns == NS_SSC && t.name == "Dimension" {
            c.array = true;
        } else if t.is(NS_SSC, "Clock") || t.is(NS_SSD, "Clock") {
            return Err(format!(
                "{here}: a clock ({}) is not supported by this master: it steps at fixed communication points and drives no clocks",
                t.label()
            ));
        } else if t.ns == NS_SSC {
            c.type_name = Some(t.name.clone());
        } else if !ignorable(t) {
            return Err(unsupported(t, &here));
        }
    }
    Ok((name.to_string(), c))
}

pub(super) fn component(
    el: &Element,
    base: &Path,
    parameters: &mut BTreeMap<String, ParamValue>,
) -> Result<(String, PathBuf, Connectors), String> {
    let name = need(el, "name")?.to_string();
    let at = format!("<ssd:Component name=\"{name}\">");
    if let Some(t) = el.attr("type") {
        if t != "application/x-fmu-sharedlibrary" {
            return Err(format!(
                "{at}: type \"{t}\" is not an FMU (application/x-fmu-sharedlibrary): this master runs FMUs only (a nested SSD or SSP must be flattened)"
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
    let source = need(el, "source")
        .map_err(|e| format!("{at}: {e} (a component without an implementation cannot be run)"))?;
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
    // connectors first: a value bound to a structural parameter or an array is checked
    // against their declaration
    let mut conns = Connectors::new();
    for c in el.children.iter().filter(|c| c.is(NS_SSD, "Connectors")) {
        for k in &c.children {
            if k.is(NS_SSD, "Connector") {
                let (cn, conn) = connector(k, &at)?;
                conns.insert(cn, conn);
            } else if !ignorable(k) {
                return Err(unsupported(k, &at));
            }
        }
    }
    for c in &el.children {
        if c.is(NS_SSD, "ParameterBindings") {
            for b in &c.children {
                if b.is(NS_SSD, "ParameterBinding") {
                    binding(b, &name, &at, base, &conns, parameters)?;
                } else if !ignorable(b) {
                    return Err(unsupported(b, &at));
                }
            }
        } else if !(c.is(NS_SSD, "Connectors") || ignorable(c)) {
            return Err(unsupported(c, &at));
        }
    }
    Ok((name, fmu, conns))
}

pub(super) fn connection(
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
    for idx in ["startIndices", "endIndices"] {
        if let Some(v) = k.attr(idx) {
            return Err(format!(
                "<ssd:Connection {idx}=\"{v}\">: a connection of array elements is not supported by this master"
            ));
        }
    }
    let end = |el: &str, conn: &str| -> Result<String, String> {
        let e = k.attr(el).filter(|e| !e.is_empty()).ok_or_else(|| {
            format!("<ssd:Connection> without {el}: a connection to the system's own connectors is not supported")
        })?;
        let c = need(k, conn)?;
        let known = connectors
            .get(e)
            .ok_or_else(|| format!("<ssd:Connection {el}=\"{e}\">: no component of that name"))?;
        let decl = known.get(c).ok_or_else(|| {
            format!("<ssd:Connection {el}=\"{e}\" {conn}=\"{c}\">: {e} declares no connector '{c}'")
        })?;
        let at = format!("<ssd:Connection {el}=\"{e}\" {conn}=\"{c}\">");
        if decl.array {
            return Err(format!(
                "{at}: '{c}' is an array connector (<ssc:Dimension>), which this master does not support"
            ));
        }
        if decl.kind == "structuralParameter" {
            return Err(format!(
                "{at}: '{c}' is a structural parameter, which this master does not support: it has no configuration mode"
            ));
        }
        if let Some(t) = decl.type_name.as_deref() {
            if !TRANSFERABLE.contains(&t) {
                return Err(format!(
                    "{at}: '{c}' is of type <ssc:{t}>, which this master does not transfer (Real/Float64, Integer/Int32, Boolean, String)"
                ));
            }
        }
        Ok(format!("{e}.{c}"))
    };
    Ok((
        end("startElement", "startConnector")?,
        end("endElement", "endConnector")?,
    ))
}
