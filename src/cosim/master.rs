//! A fixed-step co-simulation master for any FMI 2.0 co-simulation FMUs, on the importer.
//!
//! Each communication point `t_k = t0 + k h`: the scenario's signals are set, the connections
//! are propagated (output -> input), one row is recorded, and every FMU steps from `t_k` to
//! `t_k + h` with its inputs held. Propagation follows the FMUs' direct feedthrough (their
//! `ModelStructure`): links out of an FMU whose outputs depend on its inputs are made after the
//! links into it, in one ordered pass; if FMUs with feedthrough form a loop (an algebraic loop,
//! which a fixed-step master cannot solve) the links are repeated as many times as there are
//! FMUs and the run reports it. Outputs are connected to the inputs of
//! the same name by default; a scenario can add explicit connections.

use super::importer::{BaseType, Fmu, ScalarVariableXml, Slave};
use super::scenario::Scenario;
use crate::fmi::Status;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;

/// One FMU in the run.
pub struct Participant {
    /// Its name in connections and error messages: the model identifier.
    pub name: String,
    pub fmu: Fmu,
    pub slave: Slave,
}

/// A group of connections from one FMU to another, of one base type.
#[derive(Debug, Clone)]
struct Link {
    from: usize,
    to: usize,
    btype: BaseType,
    from_vrs: Vec<u32>,
    to_vrs: Vec<u32>,
    /// For reports: "A.x -> B.x".
    names: Vec<String>,
}

#[derive(Debug, Clone)]
struct Drive {
    participant: usize,
    vr: u32,
    input: String,
    signal: String,
}

/// What was recorded: one row per communication point.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    pub columns: Vec<String>,
    /// Row-major, `columns.len()` values per row.
    pub data: Vec<f64>,
}

impl Trace {
    pub fn rows(&self) -> usize {
        self.data.len() / self.columns.len().max(1)
    }

    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let j = self.column_index(name)?;
        let w = self.columns.len();
        Some((0..self.rows()).map(|i| self.data[i * w + j]).collect())
    }

    /// CSV with a header row; numbers in Rust's shortest round-trip form.
    pub fn write_csv(&self, path: &Path) -> Result<(), String> {
        let f = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut w = std::io::BufWriter::new(f);
        let io = |e: std::io::Error| format!("{}: {e}", path.display());
        writeln!(w, "{}", self.columns.join(",")).map_err(io)?;
        let n = self.columns.len();
        let mut line = String::with_capacity(24 * n);
        for row in self.data.chunks(n) {
            line.clear();
            for (j, x) in row.iter().enumerate() {
                if j > 0 {
                    line.push(',');
                }
                use std::fmt::Write as _;
                let _ = write!(line, "{x}");
            }
            line.push('\n');
            w.write_all(line.as_bytes()).map_err(io)?;
        }
        w.flush().map_err(io)
    }

    /// Reads a CSV written by [`Self::write_csv`] (or any all-numeric CSV with a header).
    pub fn read_csv(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut lines = text.lines();
        let header = lines
            .next()
            .ok_or_else(|| format!("{}: empty", path.display()))?;
        let columns: Vec<String> = header
            .split(',')
            .map(|s| s.trim().trim_matches('"').to_string())
            .collect();
        let mut data = Vec::new();
        for (i, l) in lines.enumerate() {
            if l.trim().is_empty() {
                continue;
            }
            let vals: Vec<&str> = l.split(',').collect();
            if vals.len() != columns.len() {
                return Err(format!(
                    "{} line {}: {} values, header has {}",
                    path.display(),
                    i + 2,
                    vals.len(),
                    columns.len()
                ));
            }
            for v in vals {
                data.push(
                    v.trim()
                        .parse::<f64>()
                        .map_err(|e| format!("{} line {}: '{v}': {e}", path.display(), i + 2))?,
                );
            }
        }
        Ok(Trace { columns, data })
    }
}

/// A log message an FMU emitted during the run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunMessage {
    pub time: f64,
    pub fmu: String,
    pub status: i32,
    pub message: String,
}

pub struct RunResult {
    pub trace: Trace,
    /// FMUs with direct feedthrough are connected in a loop (propagation repeated, not solved).
    pub algebraic_loop: bool,
    /// Warnings and errors the FMUs logged (with the time of the call).
    pub messages: Vec<RunMessage>,
    /// Connections made (for the report).
    pub connections: Vec<String>,
}

/// Progress callback: `(steps done, steps in all)`.
pub type Progress<'a> = &'a mut dyn FnMut(usize, usize);

fn qualified_outputs(ps: &[Participant]) -> Vec<(usize, ScalarVariableXml, String)> {
    let mut count: BTreeMap<String, usize> = BTreeMap::new();
    for p in ps {
        for v in &p.fmu.description.model_variables.vars {
            if v.causality == "output" {
                *count.entry(v.name.clone()).or_default() += 1;
            }
        }
    }
    let mut out = Vec::new();
    for (i, p) in ps.iter().enumerate() {
        for v in &p.fmu.description.model_variables.vars {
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

fn split_end<'a>(end: &'a str, ps: &[Participant]) -> Result<(usize, &'a str), String> {
    for (i, p) in ps.iter().enumerate() {
        if let Some(rest) = end.strip_prefix(&p.name).and_then(|r| r.strip_prefix('.')) {
            return Ok((i, rest));
        }
    }
    Err(format!(
        "connection end '{end}' names no FMU of this run (they are: {})",
        ps.iter()
            .map(|p| p.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    ))
}

/// Loads and instantiates the FMUs (named by model identifier; a repeated one gets `_2`, ...).
pub fn load(paths: &[impl AsRef<Path>]) -> Result<Vec<Participant>, String> {
    let mut ps: Vec<Participant> = Vec::new();
    for path in paths {
        let path = path.as_ref();
        let fmu = Fmu::load(path).map_err(|e| e.to_string())?;
        let id = fmu
            .description
            .model_identifier()
            .ok_or_else(|| {
                format!(
                    "{}: not a co-simulation FMU (no <CoSimulation> element)",
                    path.display()
                )
            })?
            .to_string();
        let mut name = id.clone();
        let mut k = 2;
        while ps.iter().any(|p| p.name == name) {
            name = format!("{id}_{k}");
            k += 1;
        }
        let slave = fmu
            .instantiate(&name, false)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        ps.push(Participant { name, fmu, slave });
    }
    Ok(ps)
}

fn take_messages(ps: &[Participant], t: f64, into: &mut Vec<RunMessage>) {
    for p in ps {
        for r in p.slave.take_log() {
            into.push(RunMessage {
                time: t,
                fmu: p.name.clone(),
                status: r.status,
                message: r.message,
            });
        }
    }
}

fn call_err(p: &Participant, t: f64, e: impl std::fmt::Display) -> String {
    format!("{} at t = {t}: {e}", p.name)
}

/// Runs `scenario` over the loaded FMUs.
pub fn run(
    ps: &mut [Participant],
    scenario: &Scenario,
    mut progress: Option<Progress>,
) -> Result<RunResult, String> {
    // --- signals: "FMU.input" drives that input; a bare name every input of that name
    let mut drives = Vec::new();
    for (sig, _) in &scenario.signals {
        let qualified = ps.iter().enumerate().find_map(|(i, p)| {
            sig.strip_prefix(&p.name)
                .and_then(|r| r.strip_prefix('.'))
                .and_then(|r| p.fmu.description.variable(r).map(|v| (i, v)))
        });
        let targets: Vec<(usize, &ScalarVariableXml)> = match qualified {
            Some(t) => vec![t],
            None => ps
                .iter()
                .enumerate()
                .filter_map(|(i, p)| p.fmu.description.variable(sig).map(|v| (i, v)))
                .collect(),
        };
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
                signal: sig.clone(),
            });
        }
    }
    // --- connections: explicit first, then by name
    let mut pairs: Vec<(usize, ScalarVariableXml, usize, ScalarVariableXml)> = Vec::new();
    let driven =
        |pairs: &Vec<(usize, ScalarVariableXml, usize, ScalarVariableXml)>,
         j: usize,
         name: &str| { pairs.iter().any(|(_, _, b, v)| *b == j && v.name == name) };
    for [from, to] in &scenario.connections {
        let (a, an) = split_end(from, ps)?;
        let (b, bn) = split_end(to, ps)?;
        let va = ps[a].fmu.description.variable(an).ok_or_else(|| {
            format!(
                "connection {from} -> {to}: {} has no variable '{an}'",
                ps[a].name
            )
        })?;
        let vb = ps[b].fmu.description.variable(bn).ok_or_else(|| {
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
        if driven(&pairs, b, bn) || drives.iter().any(|d| d.participant == b && d.input == bn) {
            return Err(format!("connection {from} -> {to}: {to} is already driven"));
        }
        pairs.push((a, va.clone(), b, vb.clone()));
    }
    if scenario.auto_connect {
        for b in 0..ps.len() {
            for vb in &ps[b].fmu.description.model_variables.vars {
                if vb.causality != "input"
                    || driven(&pairs, b, &vb.name)
                    || drives
                        .iter()
                        .any(|d| d.participant == b && d.input == vb.name)
                {
                    continue;
                }
                let sources: Vec<usize> = (0..ps.len())
                    .filter(|&a| a != b)
                    .filter(|&a| {
                        ps[a]
                            .fmu
                            .description
                            .variable(&vb.name)
                            .is_some_and(|v| v.causality == "output")
                    })
                    .collect();
                match sources.as_slice() {
                    [] => {}
                    [a] => {
                        let va = ps[*a].fmu.description.variable(&vb.name).unwrap().clone();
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
                            many.iter().map(|&a| ps[a].name.as_str()).collect::<Vec<_>>().join(", ")
                        ))
                    }
                }
            }
        }
    }
    let mut links: Vec<Link> = Vec::new();
    for (a, va, b, vb) in &pairs {
        let bt = va.base_type();
        let name = format!("{}.{} -> {}.{}", ps[*a].name, va.name, ps[*b].name, vb.name);
        if let Some(l) = links
            .iter_mut()
            .find(|l| l.from == *a && l.to == *b && l.btype == bt)
        {
            l.from_vrs.push(va.value_reference);
            l.to_vrs.push(vb.value_reference);
            l.names.push(name);
        } else {
            links.push(Link {
                from: *a,
                to: *b,
                btype: bt,
                from_vrs: vec![va.value_reference],
                to_vrs: vec![vb.value_reference],
                names: vec![name],
            });
        }
    }
    let (links, algebraic_loop) = order_links(ps, links);
    // --- parameters
    let mut params: Vec<(usize, u32, f64)> = Vec::new();
    for (name, value) in &scenario.parameters {
        let mut found = false;
        for (i, p) in ps.iter().enumerate() {
            if let Some(v) = p.fmu.description.variable(name) {
                if v.causality != "parameter" || v.base_type() != BaseType::Real {
                    return Err(format!(
                        "parameters.\"{name}\": {}.{name} is not a Real parameter",
                        p.name
                    ));
                }
                params.push((i, v.value_reference, *value));
                found = true;
            }
        }
        if !found {
            return Err(format!(
                "parameters.\"{name}\": no FMU of this run has a parameter of that name"
            ));
        }
    }
    // --- recording
    let outputs = qualified_outputs(ps);
    let mut columns = vec!["time".to_string()];
    columns.extend(scenario.signals.keys().cloned());
    // one get per participant and type
    let mut rec: Vec<(usize, BaseType, Vec<u32>)> = Vec::new();
    for (i, v, col) in &outputs {
        columns.push(col.clone());
        let bt = v.base_type();
        match rec.last_mut() {
            Some((j, t, vrs)) if j == i && *t == bt => vrs.push(v.value_reference),
            _ => rec.push((*i, bt, vec![v.value_reference])),
        }
    }
    let signals: Vec<_> = scenario.signals.values().collect();
    let n = scenario.n_steps();
    let width = columns.len();
    let mut data = Vec::with_capacity((n + 1) * width);
    let mut messages = Vec::new();
    let (t0, stop, h) = (scenario.start_time, scenario.stop_time, scenario.step);

    // scratch
    let mut buf_r = vec![0.0; 64];
    let mut buf_b = vec![false; 64];
    let mut buf_i = vec![0i32; 64];

    // Each drive's signal as an index into `signals` (same order as the record's columns),
    // resolved once: the loop below evaluates each signal once per step, allocation-free.
    let sig_index: Vec<usize> = drives
        .iter()
        .map(|d| {
            scenario
                .signals
                .keys()
                .position(|k| *k == d.signal)
                .unwrap()
        })
        .collect();
    let mut sig_now = vec![0.0; signals.len()];
    let set_signals = |ps: &mut [Participant], t: f64, now: &mut [f64]| -> Result<(), String> {
        for (v, s) in now.iter_mut().zip(&signals) {
            *v = s.at(t);
        }
        for (d, &k) in drives.iter().zip(&sig_index) {
            let p = &mut ps[d.participant];
            p.slave
                .set_real(&[d.vr], &[now[k]])
                .map_err(|e| call_err(p, t, e))?;
        }
        Ok(())
    };
    let passes = if algebraic_loop { ps.len().max(1) } else { 1 };
    let propagate = |ps: &mut [Participant],
                     t: f64,
                     br: &mut Vec<f64>,
                     bb: &mut Vec<bool>,
                     bi: &mut Vec<i32>|
     -> Result<(), String> {
        for _pass in 0..passes {
            for l in &links {
                let m = l.from_vrs.len();
                if br.len() < m {
                    br.resize(m, 0.0);
                    bb.resize(m, false);
                    bi.resize(m, 0);
                }
                match l.btype {
                    BaseType::Real => {
                        let p = &mut ps[l.from];
                        p.slave
                            .get_real_into(&l.from_vrs, &mut br[..m])
                            .map_err(|e| call_err(p, t, e))?;
                        let q = &mut ps[l.to];
                        q.slave
                            .set_real(&l.to_vrs, &br[..m])
                            .map_err(|e| call_err(q, t, e))?;
                    }
                    BaseType::Boolean => {
                        let p = &mut ps[l.from];
                        let v = p
                            .slave
                            .get_boolean(&l.from_vrs)
                            .map_err(|e| call_err(p, t, e))?;
                        let q = &mut ps[l.to];
                        q.slave
                            .set_boolean(&l.to_vrs, &v)
                            .map_err(|e| call_err(q, t, e))?;
                    }
                    BaseType::Integer => {
                        let p = &mut ps[l.from];
                        let v = p
                            .slave
                            .get_integer(&l.from_vrs)
                            .map_err(|e| call_err(p, t, e))?;
                        let q = &mut ps[l.to];
                        q.slave
                            .set_integer(&l.to_vrs, &v)
                            .map_err(|e| call_err(q, t, e))?;
                    }
                    BaseType::String => {}
                }
            }
        }
        Ok(())
    };

    // --- initialisation
    for (i, vr, v) in &params {
        let p = &mut ps[*i];
        p.slave
            .set_real(&[*vr], &[*v])
            .map_err(|e| call_err(p, t0, e))?;
    }
    for p in ps.iter_mut() {
        p.slave
            .setup_experiment(None, t0, Some(stop))
            .map_err(|e| call_err(p, t0, e))?;
        p.slave
            .enter_initialization_mode()
            .map_err(|e| call_err(p, t0, e))?;
    }
    set_signals(ps, t0, &mut sig_now)?;
    propagate(ps, t0, &mut buf_r, &mut buf_b, &mut buf_i)?;
    for p in ps.iter_mut() {
        p.slave
            .exit_initialization_mode()
            .map_err(|e| call_err(p, t0, e))?;
    }
    take_messages(ps, t0, &mut messages);

    for k in 0..=n {
        let t = scenario.time(k);
        set_signals(ps, t, &mut sig_now)?;
        propagate(ps, t, &mut buf_r, &mut buf_b, &mut buf_i)?;
        data.push(t);
        data.extend_from_slice(&sig_now);
        for (i, bt, vrs) in &rec {
            let p = &mut ps[*i];
            match bt {
                BaseType::Real => {
                    if buf_r.len() < vrs.len() {
                        buf_r.resize(vrs.len(), 0.0);
                    }
                    p.slave
                        .get_real_into(vrs, &mut buf_r[..vrs.len()])
                        .map_err(|e| call_err(p, t, e))?;
                    data.extend_from_slice(&buf_r[..vrs.len()]);
                }
                BaseType::Boolean => {
                    let v = p.slave.get_boolean(vrs).map_err(|e| call_err(p, t, e))?;
                    data.extend(v.iter().map(|&b| if b { 1.0 } else { 0.0 }));
                }
                BaseType::Integer => {
                    let v = p.slave.get_integer(vrs).map_err(|e| call_err(p, t, e))?;
                    data.extend(v.iter().map(|&x| x as f64));
                }
                BaseType::String => {}
            }
        }
        if k == n {
            break;
        }
        for p in ps.iter_mut() {
            match p.slave.do_step(t, h) {
                Ok(Status::Ok) | Ok(Status::Warning) => {}
                Ok(s) => return Err(call_err(p, t, format!("fmi2DoStep returned {}", s.name()))),
                Err(e) => {
                    take_messages(ps, t, &mut messages);
                    return Err(format!("fmi2DoStep failed at t = {t}: {e}"));
                }
            }
        }
        take_messages(ps, t, &mut messages);
        if let Some(cb) = progress.as_mut() {
            if k % 250 == 0 || k + 1 == n {
                cb(k + 1, n);
            }
        }
    }
    for p in ps.iter_mut() {
        p.slave.terminate().map_err(|e| call_err(p, stop, e))?;
    }
    take_messages(ps, stop, &mut messages);
    let connections = links.iter().flat_map(|l| l.names.iter().cloned()).collect();
    Ok(RunResult {
        trace: Trace { columns, data },
        algebraic_loop,
        messages,
        connections,
    })
}

/// Orders the links so that one pass propagates every value: the FMUs are sorted so that an
/// FMU with direct feedthrough comes after every FMU feeding it (Kahn's algorithm on the
/// feedthrough FMUs), and links go out of FMUs in that order. Returns whether the feedthrough
/// FMUs form a loop (then the order is the given one and propagation is repeated).
fn order_links(ps: &[Participant], links: Vec<Link>) -> (Vec<Link>, bool) {
    let n = ps.len();
    let ft: Vec<bool> = ps
        .iter()
        .map(|p| p.fmu.description.has_direct_feedthrough())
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

/// Loads the FMUs and runs the scenario.
pub fn simulate(
    paths: &[impl AsRef<Path>],
    scenario: &Scenario,
    progress: Option<Progress>,
) -> Result<RunResult, String> {
    let mut ps = load(paths)?;
    run(&mut ps, scenario, progress)
}
