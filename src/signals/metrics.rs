//! Step-response figures of a co-simulation trace: for every step of a reference signal
//! (`c_ref.X`, followed by the output `c.X`), the 10-90 % rise time, the overshoot, the 2 %
//! settling time, the error at the end of the hold segment and the peak robot-space command.
//!
//! Angles (`theta_c`, `phi1`, `phi2`) are measured as the loop sees them: the controllers wrap
//! their errors into (-pi, pi], so a step of the reference by `a` is a step by `wrap(a)` (a
//! 181 deg step is a -179 deg turn; a 720 deg step is none), the output is unwrapped along the
//! segment and the end error is wrapped. A segment whose output or commands are not finite, or
//! leave the step by more than [`DIVERGED_FACTOR`] times its size, is reported as diverged.

use super::scenario::{Scenario, Shape, Signal};
use super::trace::Trace;
use crate::cluster::wrap_angle;

/// Settling band, as a fraction of the step.
pub const SETTLING_BAND: f64 = 0.02;

/// A response further than this many step sizes from the target is called diverged.
pub const DIVERGED_FACTOR: f64 = 100.0;

/// The cluster variables that are angles.
pub fn is_angle(channel: &str) -> bool {
    matches!(channel, "theta_c" | "phi1" | "phi2")
}

#[derive(Debug, Clone, PartialEq)]
pub struct StepMetrics {
    /// The reference signal, e.g. `c_ref.theta_c`, and the output that follows it.
    pub signal: String,
    pub output: String,
    /// Step time, end of the hold segment (the next change of any signal, or the stop time).
    pub t_step: f64,
    pub t_end: f64,
    pub from: f64,
    pub to: f64,
    /// 10-90 % rise time (s), `None` if 90 % is not reached in the segment.
    pub rise_time: Option<f64>,
    /// Largest excursion beyond the target, % of the step (0 if none).
    pub overshoot_pct: f64,
    /// Time after the step from which the output stays within 2 % of the step; `None` if it
    /// is not inside the band at the end of the segment.
    pub settling_time: Option<f64>,
    /// Output minus target at the end of the segment.
    pub final_error: f64,
    /// Largest |v_cmd.*| over the segment (robot space), if the trace has v_cmd.
    pub peak_v_cmd: Option<f64>,
    /// The output or the commands left every bound (or were not finite) in the segment: the
    /// other figures mean nothing then.
    pub diverged: bool,
}

fn crossing(t: &[f64], yn: &[f64], level: f64) -> Option<f64> {
    if yn.first().is_some_and(|&y| y >= level) {
        return t.first().copied();
    }
    yn.windows(2)
        .position(|w| w[0] < level && w[1] >= level)
        .map(|i| {
            let f = (level - yn[i]) / (yn[i + 1] - yn[i]);
            t[i] + f * (t[i + 1] - t[i])
        })
}

/// The 10-90 % rise time of a response `yn` normalised to go from 0 to 1 (linear
/// interpolation between samples); `None` if it never reaches 90 %. The one rise-time measure of
/// the project: the step tables and the PI tuning use it.
pub fn rise_time(t: &[f64], yn: &[f64]) -> Option<f64> {
    Some(crossing(t, yn, 0.9)? - crossing(t, yn, 0.1)?)
}

/// Metrics of one step of `y` from `from` to `to` at `t0`, over `[t0, t1]`.
pub fn step_metrics(
    t: &[f64],
    y: &[f64],
    t0: f64,
    t1: f64,
    from: f64,
    to: f64,
) -> (Option<f64>, f64, Option<f64>, f64) {
    let idx: Vec<usize> = (0..t.len())
        .filter(|&i| t[i] >= t0 - 1e-12 && t[i] <= t1 + 1e-12)
        .collect();
    let ts: Vec<f64> = idx.iter().map(|&i| t[i]).collect();
    let amp = to - from;
    let yn: Vec<f64> = idx.iter().map(|&i| (y[i] - from) / amp).collect();
    let rise = rise_time(&ts, &yn);
    let overshoot = yn.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let overshoot_pct = ((overshoot - 1.0) * 100.0).max(0.0);
    let settling = match yn.iter().rposition(|v| (v - 1.0).abs() > SETTLING_BAND) {
        None => Some(0.0),
        Some(last) if last + 1 < ts.len() => Some(ts[last + 1] - t0),
        Some(_) => None,
    };
    let final_error = idx.last().map(|&i| y[i] - to).unwrap_or(f64::NAN);
    (rise, overshoot_pct, settling, final_error)
}

/// Every step event of the scenario's reference signals, measured on the trace.
pub fn scenario_metrics(trace: &Trace, scenario: &Scenario) -> Result<Vec<StepMetrics>, String> {
    let t = trace.column("time").ok_or("trace has no time column")?;
    let mut all_events: Vec<f64> = scenario.signals.values().flat_map(|s| s.events()).collect();
    all_events.push(scenario.stop_time);
    all_events.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let v_cmd: Vec<Vec<f64>> = trace
        .columns
        .iter()
        .filter(|c| c.starts_with("v_cmd."))
        .filter_map(|c| trace.column(c))
        .collect();
    let mut out = Vec::new();
    for (name, sig) in &scenario.signals {
        let steps = signal_steps(sig);
        let Some(ch) = name.strip_prefix("c_ref.") else {
            continue;
        };
        let output = format!("c.{ch}");
        let y = trace
            .column(&output)
            .ok_or_else(|| format!("trace has no column {output} to measure {name} against"))?;
        let channel = Channel {
            signal: name,
            output,
            angle: is_angle(ch),
            t: &t,
            y: &y,
            v_cmd: &v_cmd,
        };
        for (ts, from, to) in steps {
            // the step the loop sees: wrapped for angles
            let to_eff = if channel.angle {
                from + wrap_angle(to - from)
            } else {
                to
            };
            if (to_eff - from).abs() < 1e-12 || ts >= scenario.stop_time {
                continue;
            }
            let t_end = all_events
                .iter()
                .copied()
                .find(|&e| e > ts + 1e-12)
                .unwrap_or(scenario.stop_time);
            out.push(channel.measure(ts, (from, to, to_eff), t_end));
        }
    }
    out.sort_by(|a, b| a.t_step.partial_cmp(&b.t_step).unwrap());
    Ok(out)
}

/// The steps `(time, from, to)` of a reference signal: one for a step, two per pulse, none
/// for the other shapes.
fn signal_steps(sig: &Signal) -> Vec<(f64, f64, f64)> {
    match sig {
        Signal::Shape(Shape::Step { t, from, to }) => vec![(*t, *from, *to)],
        Signal::Shape(Shape::Pulses {
            start,
            width,
            low,
            high,
        }) => start
            .iter()
            .flat_map(|s| [(*s, *low, *high), (s + width, *high, *low)])
            .collect(),
        _ => vec![],
    }
}

/// One reference channel and the trace's columns its steps are measured on.
struct Channel<'a> {
    signal: &'a str,
    /// The output column (`c.<channel>`).
    output: String,
    angle: bool,
    t: &'a [f64],
    y: &'a [f64],
    v_cmd: &'a [Vec<f64>],
}

impl Channel<'_> {
    /// The step at `ts` from `from` to `to` (`to_eff` as the loop sees it, wrapped for
    /// angles), held until the next change at `t_end`.
    fn measure(&self, ts: f64, (from, to, to_eff): (f64, f64, f64), t_end: f64) -> StepMetrics {
        let (t, v_cmd, angle) = (self.t, self.v_cmd, self.angle);
        // the last sample before the next change: the hold segment is [ts, t_end)
        let t_last = t
            .iter()
            .copied()
            .rfind(|&x| x < t_end - 1e-12)
            .unwrap_or(t_end);
        let y_seg: Vec<f64> = if angle {
            unwrap_from(self.y, from)
        } else {
            self.y.to_vec()
        };
        let (rise, os, settle, fe) = step_metrics(t, &y_seg, ts, t_last, from, to_eff);
        let in_seg = |i: usize| t[i] >= ts && t[i] <= t_last;
        let peak = (!v_cmd.is_empty()).then(|| {
            let mut m: f64 = 0.0;
            for i in (0..t.len()).filter(|&i| in_seg(i)) {
                for c in v_cmd {
                    m = m.max(c[i].abs());
                }
            }
            m
        });
        let amp = (to_eff - from).abs();
        let diverged = (0..t.len()).filter(|&i| in_seg(i)).any(|i| {
            !y_seg[i].is_finite()
                || (y_seg[i] - to_eff).abs() > DIVERGED_FACTOR * amp
                || v_cmd.iter().any(|c| !c[i].is_finite())
        });
        StepMetrics {
            signal: self.signal.to_string(),
            output: self.output.clone(),
            t_step: ts,
            t_end: t_last,
            from,
            to,
            rise_time: rise,
            overshoot_pct: os,
            settling_time: settle,
            final_error: if angle { wrap_angle(fe) } else { fe },
            peak_v_cmd: peak,
            diverged,
        }
    }
}

/// An angle trace made continuous (no 2 pi jumps), its first sample taken nearest `near`.
fn unwrap_from(y: &[f64], near: f64) -> Vec<f64> {
    let mut out = Vec::with_capacity(y.len());
    let mut prev = near;
    for &v in y {
        let u = prev + wrap_angle(v - prev);
        out.push(if u.is_finite() { u } else { v });
        if u.is_finite() {
            prev = u;
        }
    }
    out
}

/// A number for the table: `prec` decimals, or, from a million on, three significant decimals
/// and an exponent (`1e300`, `2.5e7`), so that an absurd value reads as what it is instead of
/// filling the line with hundreds of digits. The Python harness's table writes the same.
pub fn table_number(x: f64, prec: usize) -> String {
    if x.is_finite() && x.abs() >= 1e6 {
        let s = format!("{x:.3e}");
        let (m, e) = s.split_once('e').expect("an exponent");
        let m = m.trim_end_matches('0').trim_end_matches('.');
        format!("{m}e{e}")
    } else {
        format!("{x:.prec$}")
    }
}

fn opt(x: Option<f64>, prec: usize) -> String {
    x.map(|v| table_number(v, prec))
        .unwrap_or_else(|| "-".into())
}

/// One-screen table: one row per controller and step event.
pub fn format_table(runs: &[(String, Vec<StepMetrics>)]) -> String {
    let mut s = String::new();
    let w = runs.iter().map(|(n, _)| n.len()).max().unwrap_or(0).max(8);
    s.push_str(&format!(
        "{:<w$} {:<14} {:>6} {:>15} {:>9} {:>10} {:>10} {:>11} {:>11}\n",
        "ctrl",
        "step",
        "t (s)",
        "from -> to",
        "rise (s)",
        "overshoot",
        "settle (s)",
        "end error",
        "peak |v_cmd|"
    ));
    for (name, ms) in runs {
        for m in ms {
            let deg = is_angle(m.output.trim_start_matches("c."));
            let (f, t, e) = if deg {
                (
                    m.from.to_degrees(),
                    m.to.to_degrees(),
                    m.final_error.to_degrees(),
                )
            } else {
                (m.from, m.to, m.final_error)
            };
            let unit = if deg { "deg" } else { "m" };
            if m.diverged {
                s.push_str(&format!(
                    "{:<w$} {:<14} {:>6} {:>11} {unit:<3} {:>9} {:>10} {:>10} {:>11} {:>11}\n",
                    name,
                    m.signal,
                    table_number(m.t_step, 2),
                    format!("{} -> {}", table_number(f, 0), table_number(t, 0)),
                    "diverged",
                    "-",
                    "-",
                    "-",
                    "-",
                ));
                continue;
            }
            s.push_str(&format!(
                "{:<w$} {:<14} {:>6} {:>11} {unit:<3} {:>9} {:>9}% {:>10} {:>7} {unit:<3} {:>11}\n",
                name,
                m.signal,
                table_number(m.t_step, 2),
                format!("{} -> {}", table_number(f, 0), table_number(t, 0)),
                opt(m.rise_time, 3),
                table_number(m.overshoot_pct, 1),
                opt(m.settling_time, 2),
                table_number(e, 3),
                opt(m.peak_v_cmd, 3),
            ));
        }
    }
    s
}
