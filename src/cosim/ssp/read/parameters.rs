//! Parameter bindings of a component: its `.ssv` parameter sets (or inline values), keyed
//! `Component.name`.

use super::elements::Connectors;
use super::{ignorable, need, number, unsupported, VERSIONS};
use crate::cosim::scenario::ParamValue;
use crate::cosim::ssp::xml::{self, Element};
use crate::cosim::ssp::{NS_SSC, NS_SSD, NS_SSV};
use std::collections::BTreeMap;
use std::path::Path;

pub(super) fn binding(
    b: &Element,
    component: &str,
    at: &str,
    base: &Path,
    conns: &Connectors,
    parameters: &mut BTreeMap<String, ParamValue>,
) -> Result<(), String> {
    if let Some(t) = b.attr("type") {
        if t != "application/x-ssp-parameter-set" {
            return Err(format!(
                "{at}: <ssd:ParameterBinding type=\"{t}\"> is not an SSP parameter set"
            ));
        }
    }
    if let Some(sb) = b.attr("sourceBase").filter(|s| *s != "SSD") {
        return Err(format!(
            "{at}: <ssd:ParameterBinding sourceBase=\"{sb}\"> (a parameter set inside the component) is not supported: put the .ssv in the package"
        ));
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
        parameter_set(set, component, at, prefix, conns, parameters)?;
    }
    Ok(())
}

/// One `ssv:ParameterSet` of the binding at `at`: its values keyed `component.<prefix><name>`.
fn parameter_set(
    set: &Element,
    component: &str,
    at: &str,
    prefix: &str,
    conns: &Connectors,
    parameters: &mut BTreeMap<String, ParamValue>,
) -> Result<(), String> {
    if !set.is(NS_SSV, "ParameterSet") {
        return Err(format!(
            "{at}: a parameter binding holds {}, not <ssv:ParameterSet>",
            set.label()
        ));
    }
    if let Some(v) = set.attr("version") {
        if !VERSIONS.contains(&v) {
            return Err(format!(
                "{at}: <ssv:ParameterSet version=\"{v}\">: only SSP 1.0 and 2.0 parameter sets are supported"
            ));
        }
    }
    for ps in &set.children {
        if ps.is(NS_SSV, "Parameters") {
            for p in &ps.children {
                if !p.is(NS_SSV, "Parameter") {
                    return Err(unsupported(p, "<ssv:Parameters>"));
                }
                let pname = need(p, "name")?;
                let full = format!("{prefix}{pname}");
                if let Some(c) = conns.get(&full) {
                    if c.kind == "structuralParameter" {
                        return Err(format!(
                            "{at}: <ssv:Parameter name=\"{pname}\"> sets a structural parameter (<ssd:Connector kind=\"structuralParameter\">), which this master does not support: it has no configuration mode"
                        ));
                    }
                }
                let value = parameter_value(p, pname)?;
                parameters.insert(format!("{component}.{full}"), value);
            }
        } else if !(ps.is(NS_SSV, "Annotations")
            || ps.is(NS_SSV, "Units")
            || ps.is(NS_SSV, "Enumerations")
            || ignorable(ps))
        {
            return Err(unsupported(ps, "<ssv:ParameterSet>"));
        }
    }
    Ok(())
}

fn parameter_value(p: &Element, name: &str) -> Result<ParamValue, String> {
    let at = format!("<ssv:Parameter name=\"{name}\">");
    if let Some(d) = p.children.iter().find(|c| c.is(NS_SSC, "Dimension")) {
        return Err(format!(
            "{at}: an array value ({}) is not supported by this master: give each element as a scalar",
            d.label()
        ));
    }
    let v = p
        .children
        .iter()
        .find(|c| c.ns == NS_SSV && c.name != "Annotations")
        .ok_or_else(|| format!("{at} has no value element"))?;
    let kind = v.name.as_str();
    if kind == "String" && !v.children.is_empty() {
        return Err(format!(
            "{at}: <ssv:String> with <ssv:Value> elements (an array value) is not supported by this master"
        ));
    }
    let raw = need(v, "value").map_err(|e| format!("{at}: {e}"))?;
    // SSV 2.0 values are lists (an array's elements); one item is a scalar
    if kind != "String" && raw.split_whitespace().count() > 1 {
        return Err(format!(
            "{at}: <ssv:{kind} value=\"{raw}\"> holds {} values (an array), which this master does not support",
            raw.split_whitespace().count()
        ));
    }
    Ok(match kind {
        "Real" | "Float64" => {
            ParamValue::Real(number(v, "value").map_err(|e| format!("{at}: {e}"))?)
        }
        "Integer" | "Int32" => ParamValue::Integer(
            raw.trim()
                .parse::<i32>()
                .map_err(|_| format!("{at}: <ssv:{kind} value=\"{raw}\"> is not a 32-bit integer"))?
                .into(),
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
                "{at}: {} values are not supported by this master (it sets Real/Float64, Integer/Int32, Boolean and String parameters)",
                v.label()
            ))
        }
    })
}
