//! What one kind of controller shows at the FMU interface, the companion of its run-time law
//! ([`crate::lpv::law::ControlLaw`]): its states, which inputs it reads, what its command and
//! its scheduling outputs depend on, the words of its variables and of its documentation page.
//! One implementation per kind ([`super::kinds`]); [`kind_of`] is the one place that tells the
//! kinds of an artifact apart. The variable table ([`super::variables`]) and the page
//! ([`super::page`]) are built from a [`ControllerKind`] and name no kind.

use super::kinds::{AnyHeadingLpv, Pi, Pi3, WindowLpv};
use crate::lpv::artifact::{Artifact, ControllerData, SchedulingBox};
use crate::lpv::augmented::Frame;

/// One kind of controller, as its FMU describes it.
pub(crate) trait ControllerKind {
    /// The model description's `description` attribute.
    fn description(&self) -> String;
    /// The box the guarantee covers (the PI: `d >= PI_D_MIN`, any heading).
    fn scheduling_box(&self) -> SchedulingBox;
    /// The number of controller states (the parameters `x0[1..n]`).
    fn n_states(&self) -> usize;
    /// The description of `x0[i]` (`i` from 1).
    fn state_text(&self, i: usize) -> String;
    /// The description of the whole `x0` (the FMI 3.0 array).
    fn states_text(&self) -> String;
    /// The law also reads the plant's robot velocities `v.*` (inputs after `c`).
    fn reads_robot_velocities(&self) -> bool {
        false
    }
    /// The command depends on the error directly (the PI) rather than on the inputs only
    /// through the scheduling (an LPV controller: `C_K(rho)`, `D_K = 0`).
    fn command_feeds_error_through(&self) -> bool;
    /// The parameter `rho_tolerance`'s description, for a law that keeps its scheduled
    /// matrices while `rho` moves less (none: no such parameter).
    fn rho_tolerance_text(&self) -> Option<&'static str> {
        None
    }
    /// The output of the second scheduling value in use (after `rho_d`).
    fn second_output(&self) -> SecondOutput;
    /// The parameter `anti_windup`: its choices and their words.
    fn anti_windup(&self) -> AntiWindup;
    /// The words of the policy variables and of the page's policy paragraph.
    fn wording(&self) -> Wording;
    /// The documentation page's section on the design or the law (HTML, after the header).
    fn page_section(&self) -> String;
}

/// The kind of controller an artifact holds.
pub(crate) fn kind_of(a: &Artifact) -> Box<dyn ControllerKind + '_> {
    match &a.controller {
        ControllerData::Lpv(l) if l.model.frame == Frame::Rotating => {
            Box::new(AnyHeadingLpv { a, l })
        }
        ControllerData::Lpv(l) => Box::new(WindowLpv { a, l }),
        ControllerData::Pi(p) => Box::new(Pi { a, p }),
        ControllerData::Pi3(p) => Box::new(Pi3 { a, p }),
    }
}

/// What the second scheduling output (`rho_theta_c` or `rho_omega`) depends on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SecondDependency {
    /// The measured heading `c.theta_c` alone.
    Heading,
    /// Everything the scheduling reads (`c.theta_c`, `c.d` and the robot velocities), as
    /// `out_of_design` does.
    Scheduling,
}

/// The output of the second scheduling value in use.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SecondOutput {
    pub name: &'static str,
    pub unit: &'static str,
    pub text: &'static str,
    pub depends_on: SecondDependency,
}

/// The parameter `anti_windup`: its default, its largest code and its description.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AntiWindup {
    pub default: i32,
    pub max: i32,
    pub text: &'static str,
}

impl AntiWindup {
    /// The choices of an LPV artifact: the designed compensator (2) if it carries one, else
    /// back-calculation at most.
    pub fn lpv(designed: bool) -> Self {
        if designed {
            AntiWindup {
                default: 2,
                max: 2,
                text: AW_DESIGNED,
            }
        } else {
            AntiWindup {
                default: 1,
                max: 1,
                text: AW_BASELINE,
            }
        }
    }
}

/// What the policy variables mean for one kind: the PI has no design box (only the floor on d
/// below which J^-1 is singular), a paper-window design a box in (d, theta_c), an any-heading
/// design a box in (d, omega) at every heading.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Wording {
    pub strict: &'static str,
    pub box_tolerance: &'static str,
    pub rho_d: &'static str,
    pub out_of_design: &'static str,
    pub policy: &'static str,
    pub out_of_design_status: &'static str,
}

/// `out_of_design_status`, the same for every kind.
pub(crate) const OUT_OF_DESIGN_STATUS: &str = "what a step returns when out_of_design becomes true (the event is always logged as a warning): 0 (default) OK, for masters that stop on any other status (OMSimulator); 1 Warning; 2 Discard (the step is not taken; for masters that want to stop there)";
const AW_DESIGNED: &str = "what the controller does when its command does not fit the limits: 0 nothing (its state winds up); 1 back-calculation (the state is moved so that its command follows the applied one, tracking time 1/K); 2 (default) the designed model-recovery anti-windup compensator of the artifact (a copy of the plant driven by the difference between the applied command and the controller's feeds the controller the unconstrained output and is steered back by the designed gain)";
const AW_BASELINE: &str = "what the controller does when its command does not fit the limits: 0 nothing (its state winds up); 1 (default) back-calculation (the state is moved so that its command follows the applied one). The designed compensator (2) needs an artifact synthesised from a design file with [limits]";
