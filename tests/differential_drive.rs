//! Differential-drive rovers (src/plant/drive.rs, docs/differential-drive.md): the control point
//! follows a commanded velocity exactly as a holonomic rover's position does (the same exact
//! step, bit for bit), the heading obeys th' = (-sin th vx + cos th vy)/l (D3), one step equals
//! many, the heading turns to the direction of travel and the axle centre never moves sideways.

use cluster_lpv::plant::drive::{axle_centre, heading_rate};
use cluster_lpv::plant::{step, Drive, RoverParams, RoverState, ThreeRoverParams};

const L: f64 = 0.15;

fn params(limits: bool) -> ThreeRoverParams {
    RoverParams {
        m: [1.0, 2.0, 0.7],
        nominal_tuning: true,
        m_nom: [1.0, 1.5, 0.7],
        v_max: [if limits { 0.8 } else { 0.0 }, 0.0],
        a_max: [if limits { 3.0 } else { 0.0 }, 0.0],
        drive: Drive::Differential { offset: L },
        ..RoverParams::default()
    }
}

fn start() -> RoverState<9> {
    RoverState {
        r: [1.0, 0.0, 0.3, -0.5, 0.9, -2.0, -0.5, -0.9, 2.9],
        v: [0.2, -0.1, 0.0, 0.0, 0.3, 0.0, -0.4, 0.0, 0.0],
    }
}

const U: [f64; 9] = [0.6, 0.2, 5.0, -0.3, 0.7, -5.0, 1.5, -1.1, 0.0];

#[test]
fn the_control_point_is_the_holonomic_step_bit_for_bit() {
    for limits in [false, true] {
        let diff = params(limits);
        let holo = RoverParams {
            drive: Drive::Holonomic,
            ..diff.clone()
        };
        let (mut a, mut b) = (start(), start());
        for _ in 0..200 {
            a = step(&diff, &a, &U, 0.01);
            b = step(&holo, &b, &U, 0.01);
            // the heading channels differ (b's headings follow their own command); the
            // translation channels start from the same values each step
            b.r[2] = a.r[2];
            b.r[5] = a.r[5];
            b.r[8] = a.r[8];
            b.v[2] = a.v[2];
            b.v[5] = a.v[5];
            b.v[8] = a.v[8];
            for j in (0..9).filter(|j| j % 3 != 2) {
                assert_eq!(
                    a.r[j].to_bits(),
                    b.r[j].to_bits(),
                    "limits {limits}, r[{j}]"
                );
                assert_eq!(
                    a.v[j].to_bits(),
                    b.v[j].to_bits(),
                    "limits {limits}, v[{j}]"
                );
            }
        }
    }
}

#[test]
fn the_heading_rate_is_d3_against_central_differences() {
    let p = params(false);
    let mut s = start();
    for _ in 0..50 {
        s = step(&p, &s, &U, 0.02);
    }
    let h = 1e-5;
    let ahead = step(&p, &s, &U, h);
    // backwards in time: the same equations from the state h earlier cannot be stepped, so
    // use the symmetric difference around the midpoint of [s, s + 2h]
    let further = step(&p, &ahead, &U, h);
    for i in 0..3 {
        let (jx, jy, jt) = (3 * i, 3 * i + 1, 3 * i + 2);
        let fd = (further.r[jt] - s.r[jt]) / (2.0 * h);
        // (D3) written out here, not the plant's function: the rate at which the heading turns
        // the control point's velocity component across the body
        let th = ahead.r[jt];
        let formula = (-th.sin() * ahead.v[jx] + th.cos() * ahead.v[jy]) / L;
        assert!(
            (fd - formula).abs() < 1e-7 * (1.0 + formula.abs()),
            "rover {}: central difference {fd}, (D3) {formula}",
            i + 1
        );
        // and the plant reports (D3) as the heading rate (to rounding: sin_cos against sin, cos)
        assert!(
            (ahead.v[jt] - formula).abs() <= 1e-14 * (1.0 + formula.abs()),
            "rover {}: reported heading rate {}, (D3) {formula}",
            i + 1,
            ahead.v[jt]
        );
        // the library's (D3) is the same formula
        assert!(
            (heading_rate(th, ahead.v[jx], ahead.v[jy], L) - formula).abs()
                <= 1e-14 * (1.0 + formula.abs())
        );
    }
}

#[test]
fn one_step_equals_many_short_ones() {
    for limits in [false, true] {
        let p = params(limits);
        let one = step(&p, &start(), &U, 0.4);
        let mut many = start();
        for _ in 0..400 {
            many = step(&p, &many, &U, 0.001);
        }
        for j in 0..9 {
            let tol = 1e-12;
            assert!(
                (one.r[j] - many.r[j]).abs() < tol && (one.v[j] - many.v[j]).abs() < 1e-9,
                "limits {limits}, channel {j}: {} vs {} (rate {} vs {})",
                one.r[j],
                many.r[j],
                one.v[j],
                many.v[j]
            );
        }
    }
}

#[test]
fn the_heading_turns_to_the_direction_of_travel() {
    let p = params(false);
    // rover 1 driven north-west, starting facing east-ish: after many time constants l/|v| its
    // heading is the direction of travel (the tractrix: th = psi is stable)
    let mut s = start();
    let u = [-0.5, 0.5, 0.0, 0.0, 0.4, 0.0, -0.3, 0.0, 0.0];
    for _ in 0..800 {
        s = step(&p, &s, &u, 0.01);
    }
    let psi = [
        0.5f64.atan2(-0.5),
        std::f64::consts::FRAC_PI_2,
        std::f64::consts::PI,
    ];
    for (i, psi) in psi.iter().enumerate() {
        let th = s.r[3 * i + 2];
        let err = (th - psi + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI)
            - std::f64::consts::PI;
        assert!(
            err.abs() < 1e-6,
            "rover {}: heading {th}, travel {psi}",
            i + 1
        );
    }
}

#[test]
fn the_axle_centre_never_moves_sideways() {
    let p = params(true);
    let mut s = start();
    let h = 1e-4;
    for k in 0..3000 {
        let next = step(&p, &s, &U, h);
        if k % 300 == 0 {
            for i in 0..3 {
                let (jx, jy, jt) = (3 * i, 3 * i + 1, 3 * i + 2);
                let a0 = axle_centre(s.r[jx], s.r[jy], s.r[jt], L);
                let a1 = axle_centre(next.r[jx], next.r[jy], next.r[jt], L);
                // the axle's velocity across the mid-step heading is zero (D1), to O(h^2)
                let th = 0.5 * (s.r[jt] + next.r[jt]);
                let side = (-th.sin() * (a1.0 - a0.0) + th.cos() * (a1.1 - a0.1)) / h;
                let speed = ((a1.0 - a0.0).hypot(a1.1 - a0.1)) / h;
                assert!(
                    side.abs() < 1e-5 * (1.0 + speed),
                    "rover {}: sideways {side} m/s",
                    i + 1
                );
            }
        }
        s = next;
    }
}

#[test]
fn bad_drive_parameters_are_refused_naming_field_value_and_reason() {
    let bad = |drive, v_rot: f64, a_rot: f64| {
        RoverParams::<3> {
            drive,
            v_max: [0.0, v_rot],
            a_max: [0.0, a_rot],
            ..RoverParams::default()
        }
        .validate()
        .unwrap_err()
    };
    for l in [0.0, -0.2, f64::NAN, f64::INFINITY] {
        let e = bad(Drive::Differential { offset: l }, 0.0, 0.0);
        assert!(
            e.contains(&format!("control_point_offset = {l} m")) && e.contains("ahead of its axle"),
            "{e}"
        );
    }
    let e = bad(Drive::Differential { offset: L }, 2.0, 0.0);
    assert!(
        e.contains("v_max_rotation = 2 rad/s") && e.contains("heading is not commanded"),
        "{e}"
    );
    let e = bad(Drive::Differential { offset: L }, 0.0, 5.0);
    assert!(e.contains("a_max_rotation = 5 rad/s2"), "{e}");
    // a holonomic rover takes rotation limits, and ignores the offset
    assert!(RoverParams::<3> {
        v_max: [0.0, 2.0],
        ..RoverParams::default()
    }
    .validate()
    .is_ok());
}
