//! The step table reads right: angle steps are measured as the loop sees them (wrapped), a
//! diverged response says so instead of printing huge percentages, and rows keep their
//! alignment. Checked on synthetic first-order responses whose figures are known in closed form
//! (10-90 % rise time = tau ln 9, 2 % settling = tau ln 50).

use cluster_lpv::cluster::wrap_angle;
use cluster_lpv::cosim::metrics::{format_table, scenario_metrics};
use cluster_lpv::cosim::{Scenario, Trace};

const TAU: f64 = 0.2;
const H: f64 = 1e-4;

/// A trace of `c.theta_c` (wrapped, as the plant outputs it) following `c_ref.theta_c`, a step
/// from 0 to `to` at t = 1 s, as a first-order lag to the wrapped target; v_cmd.x1 = e^{-t}.
fn trace(to: f64, response: impl Fn(f64) -> f64) -> (Trace, Scenario) {
    let sc = Scenario::parse(&format!(
        "name = 's'\nstop_time = 5.0\nstep = {H}\n[signals]\n\"c_ref.theta_c\" = {{ kind = 'step', t = 1.0, from = 0.0, to = {to} }}\n"
    ))
    .unwrap();
    let columns = vec![
        "time".into(),
        "c_ref.theta_c".into(),
        "c.theta_c".into(),
        "v_cmd.x1".into(),
    ];
    let mut data = Vec::new();
    for k in 0..=sc.n_steps() {
        let t = sc.time(k);
        data.extend([
            t,
            sc.signals["c_ref.theta_c"].at(t),
            response(t),
            (-t).exp(),
        ]);
    }
    (Trace { columns, data }, sc)
}

fn lag(target: f64) -> impl Fn(f64) -> f64 {
    move |t: f64| {
        let y = if t < 1.0 {
            0.0
        } else {
            target * (1.0 - (-(t - 1.0) / TAU).exp())
        };
        wrap_angle(y)
    }
}

#[test]
fn a_181_degree_step_is_a_179_degree_turn() {
    let to = 181f64.to_radians();
    let turn = wrap_angle(to); // -179 deg: the loop wraps its error
    let (tr, sc) = trace(to, lag(turn));
    let m = scenario_metrics(&tr, &sc).unwrap();
    assert_eq!(m.len(), 1);
    let m = &m[0];
    let rise = m.rise_time.expect("rise time measured");
    assert!((rise - TAU * 9f64.ln()).abs() < 2.0 * H, "rise {rise}");
    let settle = m.settling_time.expect("settles");
    assert!(
        (settle - TAU * 50f64.ln()).abs() < 2.0 * H,
        "settle {settle}"
    );
    assert!(
        m.final_error.abs() < 1e-6,
        "end error {} rad (not -360 deg)",
        m.final_error
    );
    assert!(!m.diverged);
    let table = format_table(&[("LPV2".into(), vec![m.clone()])]);
    assert!(table.contains("0 -> 181"), "{table}");
    assert!(!table.contains("-360"), "{table}");
}

#[test]
fn a_full_turn_of_the_reference_is_no_step() {
    let (tr, sc) = trace(720f64.to_radians(), |_| 0.0);
    assert!(
        scenario_metrics(&tr, &sc).unwrap().is_empty(),
        "720 deg = no step for a wrapped loop"
    );
}

#[test]
fn a_diverged_response_is_reported_as_such() {
    let (tr, sc) = trace(0.5, |t| {
        if t < 1.0 {
            0.0
        } else {
            ((t - 1.0) * 20.0).exp() - 1.0
        }
    });
    let m = scenario_metrics(&tr, &sc).unwrap();
    assert!(m[0].diverged);
    let table = format_table(&[("LPV1_any_heading".into(), m.clone())]);
    let lines: Vec<&str> = table.lines().collect();
    assert!(lines[1].contains("diverged"), "{table}");
    assert!(
        !lines[1].contains('%'),
        "no overshoot percentage for a diverged run: {table}"
    );
    assert!(
        lines[1].len() <= lines[0].len() + 2,
        "alignment kept:\n{table}"
    );
    // NaN commands too
    let (mut tr, sc) = trace(0.5, lag(0.5));
    let w = tr.columns.len();
    let k = tr.rows() - 10;
    tr.data[k * w + 3] = f64::NAN;
    assert!(scenario_metrics(&tr, &sc).unwrap()[0].diverged);
}
