//! The three-rover cluster-space PI: the paper's PI law on the nine channels of the
//! three-rover cluster (`xc, yc, theta_c, p, q, beta, phi1, phi2, phi3`), not scheduled; its
//! only range is where the three-rover chart is regular (no robot on robot 1, robot 1 not on
//! the centroid). Its variable table is the three-rover one (`super::super::three`).

use super::super::kind::{
    AntiWindup, ControllerKind, SecondDependency, SecondOutput, Wording, OUT_OF_DESIGN_STATUS,
};
use super::super::three::CLUSTER3;
use super::esc;
use crate::lpv::artifact::{Artifact, Pi3Data, SchedulingBox};
use crate::lpv::law::PI_BOX;

pub(crate) struct Pi3<'a> {
    pub a: &'a Artifact,
    pub p: &'a Pi3Data,
}

impl ControllerKind for Pi3<'_> {
    fn description(&self) -> String {
        format!("{} (cluster-space PI, three rovers)", self.a.description)
    }

    /// Any heading and any shape at which the chart is regular (the box is not read: the
    /// three-rover model has no scheduling outputs).
    fn scheduling_box(&self) -> SchedulingBox {
        PI_BOX
    }

    fn n_states(&self) -> usize {
        9
    }

    fn state_text(&self, i: usize) -> String {
        format!(
            "initial integrator state {i}: int e of cluster channel {} (0 = at rest)",
            CLUSTER3[i - 1].0
        )
    }

    fn states_text(&self) -> String {
        "initial integrator states int e of the 9 three-rover cluster channels (0 = at rest)".into()
    }

    fn command_feeds_error_through(&self) -> bool {
        true
    }

    fn second_output(&self) -> SecondOutput {
        SecondOutput {
            name: "rho_theta_c",
            unit: "rad",
            text: "not an output of the three-rover PI",
            depends_on: SecondDependency::Heading,
        }
    }

    fn anti_windup(&self) -> AntiWindup {
        AntiWindup {
            default: 0,
            max: 0,
            text: "not a parameter of the three-rover PI (it has no limits yet)",
        }
    }

    fn wording(&self) -> Wording {
        Wording {
            strict: "if true, a measured formation at which the three-rover chart is singular (robot 2 or 3 on robot 1, or robot 1 on the centroid: the collinear triangle with robot 1 midway) makes fmi2DoStep return fmi2Error; if false (default) the PI applies J^-1 of the last regular formation it measured, out_of_design is raised and one warning is logged per excursion",
            box_tolerance: "not a parameter of the three-rover PI",
            rho_d: "not an output of the three-rover PI",
            out_of_design: "true while the measured formation is a singular configuration of the three-rover chart (J^-1 undefined); the PI has no design range beyond that",
            policy: "The three-rover PI is not scheduled and holds no guarantee region: it needs only J^-1 of the three-rover cluster, undefined when robot 2 or 3 is on robot 1 (p or q below 1e-9 m) or robot 1 is on the centroid (the collinear triangle with robot 1 midway between robots 2 and 3). There, out_of_design is true, J^-1 of the last regular formation measured is applied and one warning is logged per excursion (what the step returns: out_of_design_status); with strict_scheduling = true fmi2DoStep returns fmi2Error instead; a singular formation at initialisation is an error. Non-finite inputs are an error. No output is ever NaN. The rovers' limits are not known to this controller (no limit parameters, no anti-windup): set none on the plant, or expect the integrators to wind up.",
            out_of_design_status: OUT_OF_DESIGN_STATUS,
        }
    }

    fn page_section(&self) -> String {
        let p = self.p;
        format!(
            "<h3>Law</h3>\n<p>Cluster c = [xc, yc, theta_c, p, q, beta, phi1, phi2, phi3] of three rovers (docs/clusters.md). \
             v_cluster = Kp e + Ki q, q' = e (per cluster channel), v_cmd = J^-1(r) v_cluster with J^-1 of the three-rover cluster at the measured formation r = f^-1(c), \
             Kp = {:?}, Ki = {:?}. Tuning: {}. With e held over a step, q advances exactly.</p>\n",
            p.kp,
            p.ki,
            esc(&p.tuning)
        )
    }
}
