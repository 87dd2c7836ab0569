//! Planning a co-simulation run: which scenario signal drives which input, which output feeds
//! which input (explicit connections first, then by name), in which order the links are
//! propagated (direct feedthrough, from each FMU's `ModelStructure`), which parameter values go
//! where (checked against each variable's type), and what is recorded. The master
//! ([`super::master`]) only executes a plan.

use super::description::ModelDescription;
use super::importer::{BaseType, ScalarVariableXml};
use super::scenario::{ParamValue, Scenario};
use std::collections::BTreeMap;

/// A group of connections from one FMU to another, of one base type.
#[derive(Debug, Clone)]
pub struct Link {
    pub from: usize,
    pub to: usize,
    pub btype: BaseType,
    pub from_vrs: Vec<u32>,
    pub to_vrs: Vec<u32>,
    /// The variables, `(output, input)`.
    pub variables: Vec<(String, String)>,
    /// For reports: "A.x -> B.x".
    pub names: Vec<String>,
}

/// A scenario signal driving one input.
#[derive(Debug, Clone)]
pub struct Drive {
    pub participant: usize,
    pub vr: u32,
    pub input: String,
    /// Index of the signal in the scenario's (sorted) signal list.
    pub signal: usize,
}

/// A parameter value in the type of the variable it is set on.
#[derive(Debug, Clone, PartialEq)]
pub enum Setting {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

#[derive(Debug, Clone)]
pub struct Param {
    pub participant: usize,
    pub vr: u32,
    pub variable: String,
    pub value: Setting,
}

/// Outputs recorded with one get call: one participant, one base type.
#[derive(Debug, Clone)]
pub struct RecordGroup {
    pub participant: usize,
    pub btype: BaseType,
    pub vrs: Vec<u32>,
}

#[derive(Debug, Clone)]
pub struct Plan {
    pub drives: Vec<Drive>,
    /// In propagation order.
    pub links: Vec<Link>,
    /// FMUs with direct feedthrough form a loop: propagation is repeated, not solved.
    pub algebraic_loop: bool,
    pub params: Vec<Param>,
    pub record: Vec<RecordGroup>,
    /// `time`, the signals, then the recorded outputs.
    pub columns: Vec<String>,
}

/// One FMU of a run as the plan sees it: its name in the run and its model description (no
/// instance is needed: the SSP writer plans from descriptions alone).
#[derive(Clone, Copy)]
pub struct Member<'a> {
    pub name: &'a str,
    pub description: &'a ModelDescription,
}

impl Plan {
    /// The connections made, one line each ("A.x -> B.x").
    pub fn connection_names(&self) -> Vec<String> {
        self.links
            .iter()
            .flat_map(|l| l.names.iter().cloned())
            .collect()
    }
}

fn qualified_outputs(ps: &[Member]) -> Vec<(usize, ScalarVariableXml, String)> {
    let mut count: BTreeMap<String, usize> = BTreeMap::new();
    for p in ps {
        for v in &p.description.model_variables.vars {
            if v.causality == "output" {
                *count.entry(v.name.clone()).or_default() += 1;
            }
        }
    }
    let mut out = Vec::new();
    for (i, p) in ps.iter().enumerate() {
        for v in &p.description.model_variables.vars {
            if v.causality == "output" && v.base_type() != BaseType::String {
                let col = if count[&v.name] > 1 {
                    format!("{}.{}", p.name, v.name)
                } else {
                    v.name.clone()
                };
                out.push((i, v.clone(), col));
            }
        }
    }
    out
}

fn split_end<'a>(end: &'a str, ps: &[Member]) -> Result<(usize, &'a str), String> {
    for (i, p) in ps.iter().enumerate() {
        if let Some(rest) = end.strip_prefix(p.name).and_then(|r| r.strip_prefix('.')) {
            return Ok((i, rest));
        }
    }
    Err(format!(
        "connection end '{end}' names no FMU of this run (they are: {})",
        ps.iter().map(|p| p.name).collect::<Vec<_>>().join(", ")
    ))
}

/// The value of `parameters."name" = value` for the variable `v` of FMU `fmu`.
pub fn setting(
    name: &str,
    value: &ParamValue,
    fmu: &str,
    v: &ScalarVariableXml,
) -> Result<Setting, String> {
    let t = v.type_name();
    let article = if t.starts_with(['A', 'E', 'I', 'O', 'U']) {
        "an"
    } else {
        "a"
    };
    let wrong = |want: &str| {
        format!(
            "parameters.\"{name}\" = {value}: {fmu}.{} is {article} {t} parameter, give {want}",
            v.name
        )
    };
    Ok(match v.type_name() {
        "Real" => Setting::Real(value.as_real().ok_or_else(|| wrong("a number"))?),
        "Integer" | "Enumeration" => match value {
            ParamValue::Integer(i) => Setting::Integer(i32::try_from(*i).map_err(|_| {
                format!(
                    "parameters.\"{name}\" = {i}: out of the range of {fmu}.{} (a 32-bit Integer)",
                    v.name
                )
            })?),
            _ => return Err(wrong("an integer")),
        },
        "Boolean" => match value {
            ParamValue::Boolean(b) => Setting::Boolean(*b),
            _ => return Err(wrong("true or false")),
        },
        _ => match value {
            ParamValue::String(s) => Setting::String(s.clone()),
            _ => return Err(wrong("a quoted string")),
        },
    })
}

/// The variables a scenario key names: `"FMU.var"` that FMU's `var`, else every FMU's
/// variable of that (bare) name; `(member, variable)` pairs, none if nothing matches.
fn named_variables<'a>(ps: &[Member<'a>], key: &str) -> Vec<(usize, &'a ScalarVariableXml)> {
    let qualified = ps.iter().enumerate().find_map(|(i, p)| {
        key.strip_prefix(p.name)
            .and_then(|r| r.strip_prefix('.'))
            .and_then(|r| p.description.variable(r).map(|v| (i, v)))
    });
    match qualified {
        Some(t) => vec![t],
        None => ps
            .iter()
            .enumerate()
            .filter_map(|(i, p)| p.description.variable(key).map(|v| (i, v)))
            .collect(),
    }
}

/// Plans `scenario` over the loaded FMUs.
pub fn plan(ps: &[Member], scenario: &Scenario) -> Result<Plan, String> {
    let drives = plan_drives(ps, scenario)?;
    let mut pairs = explicit_pairs(ps, scenario, &drives)?;
    if scenario.auto_connect {
        connect_by_name(ps, &drives, &mut pairs)?;
    }
    let (links, algebraic_loop) = order_links(ps, group_links(ps, &pairs));
    let params = plan_params(ps, scenario)?;
    let (record, columns) = plan_record(ps, scenario);
    Ok(Plan {
        drives,
        links,
        algebraic_loop,
        params,
        record,
        columns,
    })
}

/// One connection: `(source member, output, destination member, input)`.
type Pair = (usize, ScalarVariableXml, usize, ScalarVariableXml);

/// Whether input `name` of member `j` is already fed, by a connection or by a signal.
fn is_driven(pairs: &[Pair], drives: &[Drive], j: usize, name: &str) -> bool {
    pairs.iter().any(|(_, _, b, v)| *b == j && v.name == name)
        || drives.iter().any(|d| d.participant == j && d.input == name)
}

/// The signals: `"FMU.input"` drives that input; a bare name every input of that name.
fn plan_drives(ps: &[Member], scenario: &Scenario) -> Result<Vec<Drive>, String> {
    let mut drives = Vec::new();
    for (k, sig) in scenario.signals.keys().enumerate() {
        let targets = named_variables(ps, sig);
        if targets.is_empty() {
            return Err(format!(
                "signal '{sig}' drives no input of any FMU of this run"
            ));
        }
        for (i, v) in targets {
            let p = &ps[i];
            if v.causality != "input" {
                return Err(format!(
                    "signal '{sig}': {}.{} is not an input (causality {})",
                    p.name, v.name, v.causality
                ));
            }
            if v.base_type() != BaseType::Real {
                return Err(format!(
                    "signal '{sig}': {}.{} is not a Real input",
                    p.name, v.name
                ));
            }
            drives.push(Drive {
                participant: i,
                vr: v.value_reference,
                input: v.name.clone(),
                signal: k,
            });
        }
    }
    Ok(drives)
}

/// The scenario's explicit connections, each checked: both ends exist, output to input, one
/// base type (not String), the input not yet driven.
fn explicit_pairs(
    ps: &[Member],
    scenario: &Scenario,
    drives: &[Drive],
) -> Result<Vec<Pair>, String> {
    let mut pairs: Vec<Pair> = Vec::new();
    for [from, to] in &scenario.connections {
        let (a, an) = split_end(from, ps)?;
        let (b, bn) = split_end(to, ps)?;
        let va = ps[a].description.variable(an).ok_or_else(|| {
            format!(
                "connection {from} -> {to}: {} has no variable '{an}'",
                ps[a].name
            )
        })?;
        let vb = ps[b].description.variable(bn).ok_or_else(|| {
            format!(
                "connection {from} -> {to}: {} has no variable '{bn}'",
                ps[b].name
            )
        })?;
        if va.causality != "output" {
            return Err(format!(
                "connection {from} -> {to}: '{an}' is not an output (causality {})",
                va.causality
            ));
        }
        if vb.causality != "input" {
            return Err(format!(
                "connection {from} -> {to}: '{bn}' is not an input (causality {})",
                vb.causality
            ));
        }
        if va.base_type() != vb.base_type() || va.base_type() == BaseType::String {
            return Err(format!(
                "connection {from} -> {to}: incompatible types ({:?} output to {:?} input)",
                va.base_type(),
                vb.base_type()
            ));
        }
        if is_driven(&pairs, drives, b, bn) {
            return Err(format!("connection {from} -> {to}: {to} is already driven"));
        }
        pairs.push((a, va.clone(), b, vb.clone()));
    }
    Ok(pairs)
}

/// Connects by name every input not yet driven to the one output of that name on another
/// FMU; an input two FMUs could feed is an error (the scenario must say which).
fn connect_by_name(ps: &[Member], drives: &[Drive], pairs: &mut Vec<Pair>) -> Result<(), String> {
    for b in 0..ps.len() {
        for vb in &ps[b].description.model_variables.vars {
            if vb.causality != "input" || is_driven(pairs, drives, b, &vb.name) {
                continue;
            }
            let sources: Vec<usize> = (0..ps.len())
                .filter(|&a| a != b)
                .filter(|&a| {
                    ps[a]
                        .description
                        .variable(&vb.name)
                        .is_some_and(|v| v.causality == "output")
                })
                .collect();
            match sources.as_slice() {
                [] => {}
                [a] => {
                    let va = ps[*a].description.variable(&vb.name).unwrap().clone();
                    if va.base_type() != vb.base_type() {
                        return Err(format!(
                            "{}.{n} -> {}.{n}: incompatible types ({:?} output to {:?} input)",
                            ps[*a].name,
                            ps[b].name,
                            va.base_type(),
                            vb.base_type(),
                            n = vb.name
                        ));
                    }
                    pairs.push((*a, va, b, vb.clone()));
                }
                many => {
                    return Err(format!(
                        "input {}.{} could be connected to the outputs of several FMUs ({}): give it in the scenario's connections",
                        ps[b].name,
                        vb.name,
                        many.iter().map(|&a| ps[a].name).collect::<Vec<_>>().join(", ")
                    ))
                }
            }
        }
    }
    Ok(())
}

/// Groups the connections into links, one per (source, destination, base type), in the order
/// each group first appears.
fn group_links(ps: &[Member], pairs: &[Pair]) -> Vec<Link> {
    let mut links: Vec<Link> = Vec::new();
    for (a, va, b, vb) in pairs {
        let bt = va.base_type();
        let name = format!("{}.{} -> {}.{}", ps[*a].name, va.name, ps[*b].name, vb.name);
        if let Some(l) = links
            .iter_mut()
            .find(|l| l.from == *a && l.to == *b && l.btype == bt)
        {
            l.from_vrs.push(va.value_reference);
            l.to_vrs.push(vb.value_reference);
            l.variables.push((va.name.clone(), vb.name.clone()));
            l.names.push(name);
        } else {
            links.push(Link {
                from: *a,
                to: *b,
                btype: bt,
                from_vrs: vec![va.value_reference],
                to_vrs: vec![vb.value_reference],
                variables: vec![(va.name.clone(), vb.name.clone())],
                names: vec![name],
            });
        }
    }
    links
}

/// The parameters, in the type of the variable each is set on: `"FMU.name"` on that FMU, a
/// bare name on every FMU that has it.
fn plan_params(ps: &[Member], scenario: &Scenario) -> Result<Vec<Param>, String> {
    let mut params = Vec::new();
    for (name, value) in &scenario.parameters {
        let targets = named_variables(ps, name);
        if targets.is_empty() {
            return Err(format!(
                "parameters.\"{name}\": no FMU of this run has a parameter of that name"
            ));
        }
        for (i, v) in targets {
            let p = &ps[i];
            if v.causality != "parameter" {
                return Err(format!(
                    "parameters.\"{name}\": {}.{} is not a parameter (causality {})",
                    p.name, v.name, v.causality
                ));
            }
            params.push(Param {
                participant: i,
                vr: v.value_reference,
                variable: v.name.clone(),
                value: setting(name, value, p.name, v)?,
            });
        }
    }
    Ok(params)
}

/// What is recorded: one get per participant and base type, and the columns (`time`, the
/// signals, then the outputs).
fn plan_record(ps: &[Member], scenario: &Scenario) -> (Vec<RecordGroup>, Vec<String>) {
    let mut columns = vec!["time".to_string()];
    columns.extend(scenario.signals.keys().cloned());
    let mut record: Vec<RecordGroup> = Vec::new();
    for (i, v, col) in qualified_outputs(ps) {
        columns.push(col);
        let bt = v.base_type();
        match record.last_mut() {
            Some(g) if g.participant == i && g.btype == bt => g.vrs.push(v.value_reference),
            _ => record.push(RecordGroup {
                participant: i,
                btype: bt,
                vrs: vec![v.value_reference],
            }),
        }
    }
    (record, columns)
}

/// Orders the links so that one pass propagates every value: the FMUs are sorted so that an
/// FMU with direct feedthrough comes after every FMU feeding it (Kahn's algorithm on the
/// feedthrough FMUs), and links go out of FMUs in that order. Returns whether the feedthrough
/// FMUs form a loop (then the order is the given one and propagation is repeated).
fn order_links(ps: &[Member], links: Vec<Link>) -> (Vec<Link>, bool) {
    let n = ps.len();
    let ft: Vec<bool> = ps
        .iter()
        .map(|p| p.description.has_direct_feedthrough())
        .collect();
    // edges a -> b where b's outputs depend on what a sends it
    let mut indeg = vec![0usize; n];
    let mut edges: Vec<(usize, usize)> = links
        .iter()
        .filter(|l| ft[l.to] && l.from != l.to)
        .map(|l| (l.from, l.to))
        .collect();
    edges.sort();
    edges.dedup();
    for &(_, b) in &edges {
        indeg[b] += 1;
    }
    let mut order = Vec::with_capacity(n);
    let mut ready: Vec<usize> = (0..n).filter(|&i| indeg[i] == 0).collect();
    while let Some(a) = ready.pop() {
        order.push(a);
        for &(x, b) in &edges {
            if x == a {
                indeg[b] -= 1;
                if indeg[b] == 0 {
                    ready.push(b);
                }
            }
        }
    }
    if order.len() < n {
        return (links, true);
    }
    let rank: Vec<usize> = {
        let mut r = vec![0; n];
        for (k, &i) in order.iter().enumerate() {
            r[i] = k;
        }
        r
    };
    let mut links = links;
    links.sort_by_key(|l| rank[l.from]); // stable: the given order within one source
    (links, false)
}
