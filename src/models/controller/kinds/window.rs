//! The gridded LPV controller of the paper's heading window (paper section II): scheduled on
//! the measured `rho = (d, theta_c)`, its guarantee a box in `(d, theta_c)` of any rate.

use super::super::kind::{
    ControllerKind, SecondDependency, SecondOutput, Wording, OUT_OF_DESIGN_STATUS,
};
use super::lpv;
use crate::lpv::artifact::{Artifact, LpvData};

pub(crate) struct WindowLpv<'a> {
    pub a: &'a Artifact,
    pub l: &'a LpvData,
}

impl ControllerKind for WindowLpv<'_> {
    lpv::shared_lpv_methods!();

    fn rho_tolerance_text(&self) -> Option<&'static str> {
        Some("K(rho) and its discretisation are recomputed when rho moves more than this from where they were computed (relative in d, radians in theta_c)")
    }

    fn second_output(&self) -> SecondOutput {
        SecondOutput {
            name: "rho_theta_c",
            unit: "rad",
            text: "scheduling value theta_c in use (the measured c.theta_c clamped to the heading window of the design)",
            depends_on: SecondDependency::Heading,
        }
    }

    fn wording(&self) -> Wording {
        Wording {
            strict: "if true, a measured scheduling value (d, theta_c) outside the design box makes fmi2DoStep return fmi2Error; if false (default) it is clamped to the box (theta_c to the nearer end of its heading window), out_of_design is raised and one warning is logged per excursion",
            box_tolerance: "a measurement outside the design box by at most this fraction of the box's side (per parameter) is clamped without raising out_of_design",
            rho_d: "scheduling value d in use (the measured c.d clamped to the design box)",
            out_of_design: "true while the measured (d, theta_c) is outside the box the design's guarantee covers",
            policy: "Outside the box the guarantee covers, by default the scheduling values are clamped \
                (theta_c to the nearer end of its window, measured around the circle); when the measurement is further out than \
                box_tolerance times the box's side, out_of_design is true and one warning is logged each time it leaves the box \
                (what the step returns: out_of_design_status, OK by default). With strict_scheduling = true, fmi2DoStep returns fmi2Error instead. \
                Non-finite inputs are an error. No output is ever NaN.",
            out_of_design_status: OUT_OF_DESIGN_STATUS,
        }
    }

    fn page_section(&self) -> String {
        let (l, b) = (self.l, &self.l.scheduling_box);
        let mut s = lpv::design_section(
            l,
            "c' = J(rho) v, v' = K (v_cmd - v), rho = (d, theta_c)",
            &format!("d = {:?} m; theta_c = {:?} rad", l.grid.d, l.grid.rho2),
            &format!(
                "for every trajectory of rho inside the box d in [{}, {}] m, theta_c in [{:.4}, {:.4}] rad, of any rate",
                b.d_min, b.d_max, b.rho2_min, b.rho2_max
            ),
        );
        s.push_str(
            "<h3>Run time</h3>\n<p>e = c_ref - c (angles wrapped to (-pi, pi]); rho = (c.d, c.theta_c) clamped to the box. \
             x_K' = A_K(rho) x_K + B_K(rho) e, v_cmd = C_K(rho) x_K (D_K = 0), v_cmd_cluster = J(rho) v_cmd. \
             Over a communication step rho and e are held and the state is advanced by the exact zero-order-hold \
             discretisation [Phi Gamma; 0 I] = exp([A_K B_K; 0 0] h), recomputed when h changes or rho moves more than \
             rho_tolerance; exact for any step size. The 24 controller states are [centre (8); shape (16)] in the \
             scaled coordinates of the decoupled subsystems.</p>\n",
        );
        s
    }
}
