//! Many co-simulations in one process, for parameter sweeps: each case is a scenario (its
//! text) over a list of FMUs; each result is a one-screen summary of the run (stable or
//! diverged, the worst step figures, peak command, time out of design, wall time). The process
//! start and the plan are paid once per case batch, not per case; results are written one line
//! per case as soon as the case ends, so a batch cut short loses no finished case.

use super::master::{self, RunOptions};
use super::metrics::{is_angle, scenario_metrics, StepMetrics};
use super::scenario::Scenario;
use super::trace::Trace;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::time::Instant;

/// One case of a sweep.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// The case's identity (the sweep engine's hash of its inputs).
    pub id: String,
    pub fmus: Vec<PathBuf>,
    /// The scenario file's text.
    pub scenario: String,
    #[serde(default = "one")]
    pub output_interval: usize,
    /// Where to write the (decimated) trace, if wanted.
    #[serde(default)]
    pub trace: Option<PathBuf>,
    /// The trace's columns besides `time` (empty: all).
    #[serde(default)]
    pub columns: Vec<String>,
}

/// A command beyond this (m/s or rad/s) is windup, not control: the case is called diverged
/// even if speed limits keep the plant's outputs bounded (three orders above the largest
/// command of any stable run of the shipped controllers, about 21).
pub const DIVERGED_COMMAND: f64 = 1e3;

fn one() -> usize {
    1
}

/// What a case gives. Figures are the worst over the case's reference steps; `None` where no
/// step was measured or the response never reached the level.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct CaseResult {
    pub id: String,
    /// The run finished (it may still have diverged).
    pub ok: bool,
    pub error: Option<String>,
    /// Some step diverged, or a recorded output is not finite.
    pub diverged: bool,
    pub steps: usize,
    pub rise_max: Option<f64>,
    /// None when some step did not settle within its hold segment.
    pub settling_max: Option<f64>,
    pub overshoot_max_pct: Option<f64>,
    /// Largest |end error| over the angle steps (rad) and the distance steps (m).
    pub end_error_angle_max: Option<f64>,
    pub end_error_distance_max: Option<f64>,
    pub peak_v_cmd: Option<f64>,
    /// Time with `out_of_design` raised (s), if the controller reports it.
    pub time_out_of_design: Option<f64>,
    /// An FMU ended the run early (its name).
    pub terminated_by: Option<String>,
    pub wall_s: f64,
}

fn max_opt(it: impl Iterator<Item = Option<f64>>) -> Option<f64> {
    it.fold(None, |m, x| match (m, x) {
        (None, x) => x,
        (m, None) => m,
        (Some(a), Some(b)) => Some(a.max(b)),
    })
}

/// Runs one case.
pub fn run_case(case: &Case) -> CaseResult {
    let start = Instant::now();
    let mut r = CaseResult::empty(&case.id);
    let outcome = (|| -> Result<(), String> {
        let sc = Scenario::parse(&case.scenario)?;
        let run = master::simulate(&case.fmus, &sc, RunOptions::default(), None)?;
        if let Some(p) = &case.trace {
            stored_trace(case, &run.trace)?.write_csv(p)?;
        }
        r.step_figures(&run.trace, &sc)?;
        r.peak_command(&run.trace);
        if let Some(flag) = run.trace.column("out_of_design") {
            r.time_out_of_design =
                Some(flag.iter().filter(|&&x| x != 0.0).count() as f64 * sc.step);
        }
        r.terminated_by = run.terminated.map(|t| t.fmu);
        Ok(())
    })();
    match outcome {
        Ok(()) => r.ok = true,
        Err(e) => r.error = Some(e),
    }
    r.wall_s = start.elapsed().as_secs_f64();
    r
}

/// The trace as stored: the case's columns (all if none are named) after `time`, every
/// `output_interval`-th point and the last; the metrics use every point.
fn stored_trace(case: &Case, trace: &Trace) -> Result<Trace, String> {
    let every = case.output_interval.max(1);
    let w = trace.columns.len();
    let n = trace.rows();
    let mut cols = vec![0];
    for c in &case.columns {
        cols.push(
            trace
                .column_index(c)
                .ok_or_else(|| format!("trace column '{c}' is not recorded in this run"))?,
        );
    }
    if case.columns.is_empty() {
        cols = (0..w).collect();
    }
    let mut data = Vec::new();
    for k in (0..n).filter(|k| k % every == 0 || *k + 1 == n) {
        data.extend(cols.iter().map(|&j| trace.data[k * w + j]));
    }
    Ok(Trace {
        columns: cols.iter().map(|&j| trace.columns[j].clone()).collect(),
        data,
    })
}

impl CaseResult {
    /// A case that has not run yet.
    fn empty(id: &str) -> Self {
        CaseResult {
            id: id.to_string(),
            ok: false,
            error: None,
            diverged: false,
            steps: 0,
            rise_max: None,
            settling_max: None,
            overshoot_max_pct: None,
            end_error_angle_max: None,
            end_error_distance_max: None,
            peak_v_cmd: None,
            time_out_of_design: None,
            terminated_by: None,
            wall_s: 0.0,
        }
    }

    /// The worst step figures over the scenario's reference steps, and whether the run
    /// diverged (some step did, or a recorded value is not finite; then no figures).
    fn step_figures(&mut self, trace: &Trace, sc: &Scenario) -> Result<(), String> {
        let ms = scenario_metrics(trace, sc)?;
        self.steps = ms.len();
        self.diverged = ms.iter().any(|m| m.diverged) || trace.data.iter().any(|x| !x.is_finite());
        // the step figures of a diverged run mean nothing: only the flag and the peaks are kept
        let ms: Vec<_> = if self.diverged { Vec::new() } else { ms };
        self.rise_max = max_opt(ms.iter().map(|m| m.rise_time));
        self.settling_max = if ms.is_empty() || ms.iter().any(|m| m.settling_time.is_none()) {
            None
        } else {
            max_opt(ms.iter().map(|m| m.settling_time))
        };
        self.overshoot_max_pct = max_opt(ms.iter().map(|m| Some(m.overshoot_pct)));
        let angle = |m: &&StepMetrics| is_angle(m.output.trim_start_matches("c."));
        self.end_error_angle_max =
            max_opt(ms.iter().filter(angle).map(|m| Some(m.final_error.abs())));
        self.end_error_distance_max = max_opt(
            ms.iter()
                .filter(|m| !angle(m))
                .map(|m| Some(m.final_error.abs())),
        );
        Ok(())
    }

    /// The peak |v_cmd.*| over the run, if the trace records a command; a peak beyond
    /// [`DIVERGED_COMMAND`] (or not a number) marks the run diverged and clears its figures.
    fn peak_command(&mut self, trace: &Trace) {
        let v_cmd: Vec<usize> = (0..trace.columns.len())
            .filter(|&j| trace.columns[j].starts_with("v_cmd."))
            .collect();
        let w = trace.columns.len();
        if v_cmd.is_empty() {
            return;
        }
        let mut peak: f64 = 0.0;
        for row in trace.data.chunks(w) {
            for &j in &v_cmd {
                peak = peak.max(row[j].abs());
            }
        }
        self.peak_v_cmd = Some(peak);
        if !(peak <= DIVERGED_COMMAND) {
            self.diverged = true;
            self.rise_max = None;
            self.settling_max = None;
            self.overshoot_max_pct = None;
            self.end_error_angle_max = None;
            self.end_error_distance_max = None;
        }
    }
}
