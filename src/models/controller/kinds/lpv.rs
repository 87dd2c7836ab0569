//! What the two gridded LPV kinds share: the description, the controller states (subsystem
//! coordinates), the anti-windup choices and the design section of the page (paper section II,
//! eq. 18 and the eq. 27 guarantee).

use super::super::kind::AntiWindup;
use crate::lpv::artifact::{Artifact, LpvData};
use crate::lpv::weights::FirstOrderWeight;

pub(super) fn description(a: &Artifact, l: &LpvData) -> String {
    format!("{} (LPV, gamma = {:.4})", a.description, l.gamma)
}

pub(super) fn n_states(l: &LpvData) -> usize {
    l.pairs.iter().map(|p| p.n).sum::<usize>()
}

pub(super) fn state_text(i: usize) -> String {
    format!("initial controller state {i} (subsystem coordinates [centre 8; shape 16], see the documentation; 0 = at rest)")
}

pub(super) fn states_text(n: usize) -> String {
    format!("initial controller state, {n} values (subsystem coordinates [centre 8; shape 16], see the documentation; 0 = at rest)")
}

pub(super) fn anti_windup(l: &LpvData) -> AntiWindup {
    AntiWindup::lpv(l.anti_windup.is_some())
}

/// The [`ControllerKind`](super::super::kind::ControllerKind) methods the two LPV kinds answer
/// alike, for a kind with the fields `a: &Artifact` and `l: &LpvData`: written once here,
/// expanded inside each kind's `impl ControllerKind` (the trait's other methods are the
/// kind's own).
macro_rules! shared_lpv_methods {
    () => {
        fn description(&self) -> String {
            super::lpv::description(self.a, self.l)
        }

        fn scheduling_box(&self) -> crate::lpv::artifact::SchedulingBox {
            self.l.scheduling_box
        }

        fn n_states(&self) -> usize {
            super::lpv::n_states(self.l)
        }

        fn state_text(&self, i: usize) -> String {
            super::lpv::state_text(i)
        }

        fn states_text(&self) -> String {
            super::lpv::states_text(self.n_states())
        }

        fn command_feeds_error_through(&self) -> bool {
            false
        }

        fn anti_windup(&self) -> super::super::kind::AntiWindup {
            super::lpv::anti_windup(self.l)
        }
    };
}
pub(super) use shared_lpv_methods;

/// The page's design section: the design model, the weights, the grid, gamma and the guarantee
/// (eq. 27, one constant Lyapunov matrix), then the independent verification if the artifact
/// carries one.
pub(super) fn design_section(
    l: &LpvData,
    model_line: &str,
    grid_line: &str,
    guarantee: &str,
) -> String {
    let w = |f: &FirstOrderWeight| {
        format!(
            "({} + {} d) s + ({} + {} d) over s + ({} + {} d)",
            f.n1.c0, f.n1.c1, f.n0.c0, f.n0.c1, f.p.c0, f.p.c1
        )
    };
    let mut s = format!(
        "<h3>Design (paper section II)</h3>\n<ul>\n<li>Design model (eq. 18): {model_line}, K = {} 1/s.</li>\n\
         <li>W1 (on e, every channel): {}</li>\n<li>W2 (on v_cmd, every channel): {}</li>\n\
         <li>Grid: {grid_line}.</li>\n\
         <li>gamma_opt = {:.6}; the controller is computed at gamma = {:.6} (back-off {}).</li>\n\
         <li>Guarantee (eq. 27, one constant Lyapunov matrix): {guarantee}.</li>\n</ul>\n",
        l.model.k,
        w(&l.model.w1),
        w(&l.model.w2),
        l.gamma_opt,
        l.gamma,
        l.backoff,
    );
    if let Some(v) = &l.verification {
        s.push_str(&format!(
            "<p>Verified independently of the solver: largest eigenvalue of eq. (27) {:.3e} on the {} design points and {:.3e} on {} check points; \
             all frozen loops stable: {}; all frozen H-infinity norms below gamma: {}.</p>\n",
            v.design_worst_eq27, v.design_grid_points, v.check_worst_eq27, v.check_grid_points, v.all_stable, v.all_hinf_below_gamma
        ));
    }
    s
}
