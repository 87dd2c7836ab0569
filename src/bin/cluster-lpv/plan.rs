//! `cluster-lpv plan` and `cluster-lpv metrics`: the plan of a run and the step figures of a
//! trace, as a summary for people or as JSON for another executor (the Python harness).

use clap::Args;
use cluster_lpv::cosim::plan_json::{self, Request};
use cluster_lpv::cosim::{metrics, Scenario, Trace};
use serde_json::Value;
use std::io::{BufRead, Read, Write};
use std::path::{Path, PathBuf};

#[derive(Args)]
pub struct Plan {
    /// An FMU of the run (repeatable).
    #[arg(long = "fmu", conflicts_with = "ssp")]
    fmus: Vec<PathBuf>,
    /// An SSP package (.ssp, an unpacked folder or an .ssd) instead of --fmu/--scenario.
    #[arg(long, conflicts_with = "scenario")]
    ssp: Option<PathBuf>,
    /// The folder to unpack an .ssp file into (it must outlive the run).
    #[arg(long, requires = "ssp")]
    unpack: Option<PathBuf>,
    /// A scenario file, a shipped name (paper, turning, triangle) or `-` (its text on standard input).
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// The plan as one JSON object.
    #[arg(long)]
    json: bool,
    /// Answer many requests: one JSON object per line (`scenario` text or `scenario_path`,
    /// `fmus`; or `ssp` and `unpack`), one JSON answer per line; `-` is standard input.
    #[arg(long, conflicts_with_all = ["fmus", "ssp", "scenario"])]
    requests: Option<PathBuf>,
}

impl Plan {
    pub fn run(self) -> Result<(), String> {
        match &self.requests {
            Some(r) => requests(r),
            None => {
                let scenario = self.scenario.unwrap_or_else(|| PathBuf::from("paper"));
                plan(
                    &self.fmus,
                    self.ssp.as_deref(),
                    self.unpack.as_deref(),
                    &scenario,
                    self.json,
                )
            }
        }
    }
}

#[derive(Args)]
pub struct Metrics {
    /// A scenario file, a shipped name or `-` (its text on standard input).
    #[arg(long)]
    scenario: PathBuf,
    /// A trace: `LABEL=FILE` or `FILE` (labelled by its stem); repeatable, one table row
    /// group each.
    #[arg(long = "trace", required = true)]
    traces: Vec<String>,
    #[arg(long)]
    json: bool,
}

impl Metrics {
    pub fn run(self) -> Result<(), String> {
        metrics(&self.scenario, &self.traces, self.json)
    }
}

/// A scenario: `-` its text on standard input, else a file or a shipped name.
fn scenario(p: &Path) -> Result<Scenario, String> {
    if p == Path::new("-") {
        let mut text = String::new();
        std::io::stdin()
            .read_to_string(&mut text)
            .map_err(|e| format!("standard input: {e}"))?;
        return Scenario::parse(&text).map_err(String::from);
    }
    Scenario::load(p).map_err(String::from)
}

/// The plan of one run (FMUs and a scenario, or an SSP package), printed as a summary or JSON.
fn plan(
    fmus: &[PathBuf],
    ssp: Option<&Path>,
    unpack: Option<&Path>,
    scenario_path: &Path,
    json: bool,
) -> Result<(), String> {
    let v = match ssp {
        Some(p) => plan_json::ssp_plan_json(p, unpack)?,
        None => {
            let sc = scenario(scenario_path)?;
            let named: Vec<(Option<String>, PathBuf)> =
                fmus.iter().map(|p| (None, p.clone())).collect();
            plan_json::plan_json(&plan_json::instances(&named)?, &sc)?
        }
    };
    if json {
        println!("{v}");
    } else {
        print!("{}", summary(&v));
    }
    Ok(())
}

fn text(v: &Value) -> String {
    v.as_str().map_or_else(|| v.to_string(), str::to_string)
}

/// The plan for a reader: instances, experiment, what drives what, the transfers in order,
/// the parameter settings and the recorded columns.
fn summary(v: &Value) -> String {
    let inst = v["instances"].as_array().cloned().unwrap_or_default();
    let name = |i: &Value| text(&inst[i.as_u64().unwrap_or(0) as usize]["name"]);
    let sc = &v["scenario"];
    let mut s = format!(
        "{}: {} s to {} s at {} s ({} steps)\ninstances:\n",
        text(&sc["name"]),
        sc["start_time"],
        sc["stop_time"],
        sc["step"],
        sc["n_steps"]
    );
    for i in &inst {
        s += &format!(
            "  {} (FMI {}, {})\n",
            text(&i["name"]),
            text(&i["fmi_version"]),
            text(&i["fmu"])
        );
    }
    let signals = v["signals"].as_array().cloned().unwrap_or_default();
    s += "signals:\n";
    for d in v["drives"].as_array().into_iter().flatten() {
        let sig = &signals[d["signal"].as_u64().unwrap_or(0) as usize]["name"];
        s += &format!(
            "  {} -> {}.{}\n",
            text(sig),
            name(&d["participant"]),
            text(&d["input"])
        );
    }
    s += &format!(
        "connections, in transfer order ({} pass{}{}):\n",
        v["passes"],
        if v["passes"] == 1 { "" } else { "es" },
        if v["algebraic_loop"] == true {
            ", an algebraic loop"
        } else {
            ""
        }
    );
    for c in v["connections"].as_array().into_iter().flatten() {
        s += &format!("  {}\n", text(c));
    }
    s += "parameters:\n";
    for p in v["parameters"].as_array().into_iter().flatten() {
        s += &format!(
            "  {}.{} = {} ({})\n",
            name(&p["participant"]),
            text(&p["variable"]),
            p["value"],
            text(&p["type"])
        );
    }
    let cols = v["columns"].as_array().map_or(0, Vec::len);
    s += &format!("recorded: {cols} columns (time, the signals, every output)\n");
    s
}

/// `--requests`: one JSON request per line in, one JSON answer per line out, each written as
/// soon as it is computed.
fn requests(input: &Path) -> Result<(), String> {
    let reader: Box<dyn BufRead> = if input == Path::new("-") {
        Box::new(std::io::BufReader::new(std::io::stdin()))
    } else {
        Box::new(std::io::BufReader::new(
            std::fs::File::open(input).map_err(|e| format!("{}: {e}", input.display()))?,
        ))
    };
    let mut out = std::io::stdout().lock();
    for (i, line) in reader.lines().enumerate() {
        let line = line.map_err(|e| format!("{} line {}: {e}", input.display(), i + 1))?;
        if line.trim().is_empty() {
            continue;
        }
        let a = match serde_json::from_str::<Request>(&line) {
            Ok(r) => plan_json::answer(&r),
            Err(e) => {
                serde_json::json!({"error": format!("{} line {}: {e}", input.display(), i + 1)})
            }
        };
        writeln!(out, "{a}").map_err(|e| format!("standard output: {e}"))?;
        out.flush().map_err(|e| format!("standard output: {e}"))?;
    }
    Ok(())
}

/// A trace argument: `LABEL=FILE`, or `FILE` (labelled by its stem).
fn labelled(arg: &str) -> (String, PathBuf) {
    match arg.split_once('=') {
        Some((l, f)) if !l.is_empty() && !l.contains('/') => (l.to_string(), PathBuf::from(f)),
        _ => {
            let p = PathBuf::from(arg);
            let stem = p
                .file_stem()
                .map_or(arg.into(), |s| s.to_string_lossy().into());
            (stem, p)
        }
    }
}

/// The step table of traces (CSV) over a scenario, or their figures as JSON.
fn metrics(scenario_path: &Path, traces: &[String], json: bool) -> Result<(), String> {
    let sc = scenario(scenario_path)?;
    let mut runs = Vec::new();
    for arg in traces {
        let (label, path) = labelled(arg);
        let tr = Trace::read_csv(&path)?;
        let ms =
            metrics::scenario_metrics(&tr, &sc).map_err(|e| format!("{}: {e}", path.display()))?;
        runs.push((label, ms));
    }
    if json {
        let v: Vec<Value> = runs
            .iter()
            .map(|(l, ms)| serde_json::json!({"label": l, "steps": plan_json::metrics_json(ms)}))
            .collect();
        println!("{}", Value::Array(v));
    } else {
        print!("{}", metrics::format_table(&runs));
    }
    Ok(())
}
