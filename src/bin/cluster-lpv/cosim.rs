//! `cluster-lpv cosim`, `batch` and `paper`: native co-simulation runs with a progress bar,
//! traces (CSV) and the step-response table.

use crate::common::{find_artifact, read_text, scenario_text, OutputInterval, Transfer};
use clap::Args;
use cluster_lpv::cosim::{master, metrics, RunOptions, Scenario};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Args)]
pub struct Cosim {
    /// An FMU of the run (repeatable). Outputs connect to inputs of the same name.
    #[arg(long = "fmu", required_unless_present = "ssp", conflicts_with = "ssp")]
    fmus: Vec<PathBuf>,
    /// Run an SSP package (.ssp, an unpacked folder or an .ssd) instead: its components,
    /// connections, parameters and default experiment (no --fmu, no --scenario).
    #[arg(long, conflicts_with = "scenario")]
    ssp: Option<PathBuf>,
    /// A scenario file, or the name of a shipped one (paper, turning, triangle; default paper).
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// The trace (CSV).
    #[arg(long, default_value = "out/trace.csv")]
    out: PathBuf,
    #[command(flatten)]
    output_interval: OutputInterval,
    #[command(flatten)]
    transfer: Transfer,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

impl Cosim {
    pub fn run(self) -> Result<(), String> {
        let out = &self.out;
        if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        let options = self.transfer.apply(self.output_interval.run_options());
        match &self.ssp {
            Some(p) => cosim_ssp(p, out, options, self.quiet),
            None => {
                let scenario = self.scenario.unwrap_or_else(|| PathBuf::from("paper"));
                cosim(&self.fmus, &scenario, out, options, self.quiet)
            }
        }
    }
}

#[derive(Args)]
pub struct Batch {
    #[arg(long, default_value = "-")]
    cases: PathBuf,
    #[arg(long, default_value = "-")]
    out: PathBuf,
}

impl Batch {
    pub fn run(self) -> Result<(), String> {
        use std::io::{BufRead, Write};
        let (cases, out) = (&self.cases, &self.out);
        let input: Box<dyn BufRead> = if cases == Path::new("-") {
            Box::new(std::io::BufReader::new(std::io::stdin()))
        } else {
            Box::new(std::io::BufReader::new(
                std::fs::File::open(cases).map_err(|e| format!("{}: {e}", cases.display()))?,
            ))
        };
        let mut output: Box<dyn Write> = if out == Path::new("-") {
            Box::new(std::io::stdout())
        } else {
            Box::new(std::fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?)
        };
        for (i, line) in input.lines().enumerate() {
            let line = line.map_err(|e| format!("{} line {}: {e}", cases.display(), i + 1))?;
            if line.trim().is_empty() {
                continue;
            }
            let case: cluster_lpv::cosim::batch::Case = serde_json::from_str(&line)
                .map_err(|e| format!("{} line {}: {e}", cases.display(), i + 1))?;
            let r = cluster_lpv::cosim::batch::run_case(&case);
            let text = serde_json::to_string(&r).map_err(|e| e.to_string())?;
            writeln!(output, "{text}").map_err(|e| format!("{}: {e}", out.display()))?;
            output
                .flush()
                .map_err(|e| format!("{}: {e}", out.display()))?;
        }
        Ok(())
    }
}

#[derive(Args)]
pub struct Paper {
    #[arg(long, default_value = "dist")]
    dist: PathBuf,
    /// Controllers (ClusterLpv_<name>.fmu in --dist).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "LPV1_any_heading,LPV2_any_heading,LPV1,LPV2,PI"
    )]
    controllers: Vec<String>,
    /// A scenario file, or the name of a shipped one (paper, turning, triangle).
    #[arg(long, default_value = "paper")]
    scenario: PathBuf,
    #[arg(long, default_value = "out")]
    out: PathBuf,
    #[command(flatten)]
    output_interval: OutputInterval,
    /// Also write each controller's closed loop as an SSP package into this folder.
    #[arg(long)]
    ssp_out: Option<PathBuf>,
    #[arg(long)]
    quiet: bool,
}

impl Paper {
    pub fn run(self) -> Result<(), String> {
        paper(
            &self.dist,
            &self.controllers,
            &self.scenario,
            &self.out,
            self.output_interval.run_options(),
            self.quiet,
        )?;
        if let Some(dir) = &self.ssp_out {
            let runtime = cluster_lpv::fmu::runtime::locate_runtime(None)?;
            let text = scenario_text(&self.scenario)?;
            let name = Scenario::parse(&text)?.name;
            for c in &self.controllers {
                let artifact = find_artifact(c)?;
                let out = dir.join(format!("{name}_{}.ssp", c.to_lowercase()));
                cluster_lpv::cosim::ssp::export_loop(
                    &read_text(&artifact)?,
                    &text,
                    &runtime,
                    &out,
                )?;
                println!("wrote {}", out.display());
            }
        }
        Ok(())
    }
}

fn bar(label: &str, quiet: bool) -> ProgressBar {
    if quiet {
        return ProgressBar::hidden();
    }
    let pb = ProgressBar::new(1);
    pb.set_style(
        ProgressStyle::with_template("{prefix:>10} [{bar:40}] {pos}/{len} steps ({elapsed})")
            .unwrap()
            .progress_chars("=> "),
    );
    pb.set_prefix(label.to_string());
    pb
}

/// Runs one co-simulation; returns the result and the wall time (s).
fn run_one(
    fmus: &[PathBuf],
    scenario: &Scenario,
    options: RunOptions,
    label: &str,
    quiet: bool,
) -> Result<(master::RunResult, f64), String> {
    with_progress(label, quiet, |cb| {
        master::simulate(fmus, scenario, options, Some(cb)).map_err(String::from)
    })
}

/// Runs `f` with a progress bar (hidden when `quiet`); returns its result and the wall time (s).
fn with_progress(
    label: &str,
    quiet: bool,
    f: impl FnOnce(master::Progress) -> Result<master::RunResult, String>,
) -> Result<(master::RunResult, f64), String> {
    let pb = bar(label, quiet);
    let start = Instant::now();
    let mut cb = |k: usize, n: usize| {
        pb.set_length(n as u64);
        pb.set_position(k as u64);
    };
    let r = f(&mut cb);
    let wall = start.elapsed().as_secs_f64();
    pb.finish_and_clear();
    Ok((r?, wall))
}

fn print_messages(label: &str, r: &master::RunResult) {
    if let Some(end) = &r.terminated {
        eprintln!(
            "  [{label}] {} ended the simulation at t = {} (last successful time {}): the trace stops there",
            end.fmu,
            end.time,
            end.last_successful_time
                .map_or("not reported".to_string(), |t| format!("{t}"))
        );
    }
    let n = r.messages.len();
    for m in r.messages.iter().take(5) {
        eprintln!(
            "  [{label}] t = {:.3} {} (status {}): {}",
            m.time, m.fmu, m.status, m.message
        );
    }
    if n > 5 {
        eprintln!("  [{label}] ... {} more messages", n - 5);
    }
}

/// The name of a run in tables: the first FMU's model identifier, without our controllers'
/// `ClusterLpv_` prefix.
fn run_label(fmus: &[PathBuf]) -> String {
    fmus.first()
        .and_then(|f| cluster_lpv::cosim::ModelDescription::read_from_fmu(f).ok())
        .and_then(|md| md.model_identifier().map(str::to_string))
        .map(|id| {
            id.strip_prefix("ClusterLpv_")
                .map(str::to_string)
                .unwrap_or(id)
        })
        .unwrap_or_else(|| "run".into())
}

fn cosim(
    fmus: &[PathBuf],
    scenario: &Path,
    out: &Path,
    options: RunOptions,
    quiet: bool,
) -> Result<(), String> {
    let sc = Scenario::load(scenario)?;
    let label = run_label(fmus);
    let (r, wall) = run_one(fmus, &sc, options, &label, quiet)?;
    r.trace.write_csv(out)?;
    println!("connections:");
    for c in &r.connections {
        println!("  {c}");
    }
    println!(
        "wrote {} ({} rows x {} columns); {} steps of {} s in {:.3} s wall",
        out.display(),
        r.trace.rows(),
        r.trace.columns.len(),
        sc.n_steps(),
        sc.step,
        wall
    );
    print_messages(&sc.name, &r);
    if let Ok(m) = metrics::scenario_metrics(&r.trace, &sc) {
        if !m.is_empty() {
            print!("{}", metrics::format_table(&[(label, m)]));
        }
    }
    Ok(())
}

/// Runs an SSP package: its components (named as in the SSD), connections, parameters and
/// default experiment.
fn cosim_ssp(ssp: &Path, out: &Path, options: RunOptions, quiet: bool) -> Result<(), String> {
    let sys = cluster_lpv::cosim::ssp::read(ssp)?;
    let mut ps = sys.participants()?;
    let (r, wall) = with_progress(&sys.scenario.name, quiet, |cb| {
        master::run(&mut ps, &sys.scenario, options, Some(cb)).map_err(String::from)
    })?;
    r.trace.write_csv(out)?;
    println!("connections:");
    for c in &r.connections {
        println!("  {c}");
    }
    println!(
        "wrote {} ({} rows x {} columns); {} steps of {} s (step from {}) in {wall:.3} s wall",
        out.display(),
        r.trace.rows(),
        r.trace.columns.len(),
        sys.scenario.n_steps(),
        sys.scenario.step,
        sys.step_source
    );
    print_messages(&sys.scenario.name, &r);
    Ok(())
}

/// The paper's comparison: each controller FMU of `dist` with the plant, one trace each, and
/// the summary table (printed and written to `out/summary.txt`).
fn paper(
    dist: &Path,
    controllers: &[String],
    scenario: &Path,
    out: &Path,
    options: RunOptions,
    quiet: bool,
) -> Result<(), String> {
    let sc = Scenario::load(scenario)?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let plant = dist.join("TwoRoverPlant.fmu");
    let mut runs = Vec::new();
    let mut walls = Vec::new();
    for c in controllers {
        let fmu = dist.join(format!("ClusterLpv_{c}.fmu"));
        if !fmu.is_file() {
            return Err(format!(
                "{} not found (build it with `cluster-lpv build-fmus --controller ...`)",
                fmu.display()
            ));
        }
        let (r, wall) = run_one(&[fmu, plant.clone()], &sc, options, c, quiet)?;
        let csv = out.join(format!("{}_{}.csv", sc.name, c.to_lowercase()));
        r.trace.write_csv(&csv)?;
        println!(
            "{c:>5}: {} steps in {wall:.3} s wall -> {}",
            sc.n_steps(),
            csv.display()
        );
        print_messages(c, &r);
        runs.push((c.clone(), metrics::scenario_metrics(&r.trace, &sc)?));
        walls.push(wall);
    }
    let table = metrics::format_table(&runs);
    println!("\n{}: {}\n{table}", sc.name, sc.description);
    println!(
        "rise: 10-90 %; settle: last exit from the {:.0} % band, from the step; end error: at the end of the hold segment; peak |v_cmd|: robot space, over the segment",
        metrics::SETTLING_BAND * 100.0
    );
    let summary = out.join(format!("{}_summary.txt", sc.name));
    std::fs::write(
        &summary,
        format!("{}: {}\n{table}", sc.name, sc.description),
    )
    .map_err(|e| format!("{}: {e}", summary.display()))?;
    println!("wrote {}", summary.display());
    Ok(())
}
