//! The heading grids no single Lyapunov pair can solve: antipodal headings, explained in a
//! control engineer's words and proved infeasible without the solver.

use crate::lpv::augmented::{DesignModel, Subsystem};
use crate::lpv::grid::{Grid, GridPoint};

/// Why a heading grid containing antipodal pairs is infeasible, in a control engineer's words.
pub fn antipodal_explanation(grid: &Grid) -> Option<String> {
    let pairs = grid.antipodal_pairs();
    if pairs.is_empty() {
        return None;
    }
    let shown: Vec<String> = pairs
        .iter()
        .take(3)
        .map(|(a, b)| format!("{:.0} and {:.0} deg", a.to_degrees(), b.to_degrees()))
        .collect();
    Some(format!(
        "the heading grid contains {} antipodal pair(s) of headings ({}{}). With the control in robot space (u = v_cmd), \
         the theta_c and d rows of the Jacobian change sign when theta_c -> theta_c + 180 deg (the rovers swap roles), \
         while one constant Lyapunov matrix cannot: the synthesis LMI that must be negative at one heading is then positive \
         at the other (docs/conventions.md, 'The paper's heading grid cannot be solved'). No quadratically stabilising controller with a \
         single Lyapunov function exists for both headings, whatever the weights. Use a heading window narrower than 180 deg \
         (designs/lpv1.toml: 0..90 deg) or a rotating-frame (any-heading) design.",
        pairs.len(),
        shown.join(", "),
        if pairs.len() > 3 { ", ..." } else { "" }
    ))
}

/// A solver-independent proof of infeasibility (docs/conventions.md): two grid points with the same `d`
/// whose plant rows for `theta_c` (or `d`) in `c' = J v` are exact negatives of each other. The
/// unit vector of that cluster state lies in the kernel used by the state-feedback LMI, where
/// the LMI reads `2 (A R)_kk = 2 sum_j A_kj R_jk`: the two points' values sum to zero for
/// EVERY `R`, so they cannot both be negative.
pub fn antipodal_certificate(
    model: &DesignModel,
    grid: &Grid,
) -> Option<(GridPoint, GridPoint, &'static str)> {
    let pts = grid.points();
    for (i, p) in pts.iter().enumerate() {
        for q in &pts[i + 1..] {
            if p.d != q.d {
                continue;
            }
            let (Ok(gp), Ok(gq)) = (
                model.subsystem_plant(Subsystem::Shape, p.d, p.rho2),
                model.subsystem_plant(Subsystem::Shape, q.d, q.rho2),
            ) else {
                continue;
            };
            // shape states: c = [theta_c, d, phi1, phi2] first
            for (row, name) in [(0usize, "theta_c"), (1, "d")] {
                let n = gp.a.ncols();
                let mut sum = 0.0;
                let mut mag = 0.0;
                for j in 0..n {
                    sum += (gp.a[(row, j)] + gq.a[(row, j)]).abs();
                    mag += gp.a[(row, j)].abs();
                }
                if mag > 0.0 && sum <= 1e-12 * mag {
                    return Some((*p, *q, name));
                }
            }
        }
    }
    None
}
