//! The any-heading LPV controller, designed in coordinates turning with the cluster
//! ([`crate::lpv::rotating`]): it also reads the plant's robot velocities (the heading rate
//! `omega` is measured through the Jacobian), schedules on `(d, omega)`, and its guarantee holds
//! at every heading.

use super::super::kind::{
    ControllerKind, SecondDependency, SecondOutput, Wording, OUT_OF_DESIGN_STATUS,
};
use super::lpv;
use crate::lpv::artifact::{Artifact, LpvData};

pub(crate) struct AnyHeadingLpv<'a> {
    pub a: &'a Artifact,
    pub l: &'a LpvData,
}

impl ControllerKind for AnyHeadingLpv<'_> {
    lpv::shared_lpv_methods!();

    fn reads_robot_velocities(&self) -> bool {
        true
    }

    fn rho_tolerance_text(&self) -> Option<&'static str> {
        Some("K(rho) and its discretisation are recomputed when rho moves more than this from where they were computed (relative in d, rad/s in omega)")
    }

    fn second_output(&self) -> SecondOutput {
        SecondOutput {
            name: "rho_omega",
            unit: "rad/s",
            text: "scheduling value omega in use: the measured heading rate (theta_c row of J times v) clamped to the design box",
            depends_on: SecondDependency::Scheduling,
        }
    }

    fn wording(&self) -> Wording {
        Wording {
            strict: "if true, a measured (d, omega) outside the design box (the d range and |omega| <= omega_max; every heading is inside) makes fmi2DoStep return fmi2Error; if false (default) d and omega are clamped to the box, out_of_design is raised and one warning is logged per excursion",
            box_tolerance: "a measurement outside the design box by at most this fraction of the box's side (per parameter, d and omega) is clamped without raising out_of_design",
            rho_d: "scheduling value d in use (the measured c.d clamped to the design box)",
            out_of_design: "true while the measured (d, omega) is outside the box the design's guarantee covers (the heading itself is never outside)",
            policy: "The guarantee covers every heading; outside its box in (d, omega) (the d range and |omega| <= omega_max) \
                by default d and omega are clamped; when the measurement is further out than box_tolerance times the box's side, \
                out_of_design is true and one warning is logged each time it leaves the box (what the step returns: \
                out_of_design_status, OK by default). With strict_scheduling = true, fmi2DoStep returns fmi2Error instead. \
                Non-finite inputs are an error. No output is ever NaN.",
            out_of_design_status: OUT_OF_DESIGN_STATUS,
        }
    }

    fn page_section(&self) -> String {
        let (l, b) = (self.l, &self.l.scheduling_box);
        let mut s = lpv::design_section(
            l,
            "in coordinates turning with the cluster (rotating frame): c' = J(d, 0) v - omega S c, v' = K (v_cmd - v) - omega S v (S rotates each planar pair), rho = (d, omega), omega = theta_c'",
            &format!("d = {:?} m; omega at the vertices {:?} rad/s", l.grid.d, l.grid.rho2),
            &format!(
                "for every trajectory of (d, omega) inside the box d in [{}, {}] m, omega in [{:.4}, {:.4}] rad/s, at EVERY heading theta_c",
                b.d_min, b.d_max, b.rho2_min, b.rho2_max
            ),
        );
        s.push_str(
            "<h3>Run time</h3>\n<p>e = c_ref - c (angles wrapped to (-pi, pi]); omega = J_theta_c(c.d, c.theta_c) v (the theta_c row \
             of the Jacobian times the measured robot velocities); rho = (c.d, omega) clamped to the box. e_r = e with (xc, yc) \
             turned by -theta_c; x_K' = A_K(rho) x_K + B_K(rho) e_r, u_r = C_K(rho) x_K, v_cmd = u_r with each rover's (x, y) \
             turned by +theta_c (theta_c = the measured c.theta_c, not clamped: every heading is covered). \
             Over a communication step rho, theta_c and e are held and the state is advanced by the exact zero-order-hold \
             discretisation of the rotating-frame controller, recomputed when h changes or rho moves more than rho_tolerance.</p>\n",
        );
        s
    }
}
