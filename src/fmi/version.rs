//! The seam between the FMI versions in the runtime: what the shared code ([`super::instance`],
//! the C boundary `abi.rs`, the typed get/set family `values.rs`) needs to know of a version is
//! its [`Words`] (the names of its calls, for messages; its state table; whether it has a
//! StepFailed state; how it numbers the variables), one constant per version in [`super::v2`]
//! and [`super::v3`]. The models never see the version.

use super::model::VariableTable;
use super::state_machine::Call;

/// Which standard's C ABI created the instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    Fmi2,
    Fmi3,
}

impl FmiVersion {
    /// The version's words and tables.
    pub fn words(self) -> &'static Words {
        match self {
            FmiVersion::Fmi2 => &super::v2::WORDS,
            FmiVersion::Fmi3 => &super::v3::WORDS,
        }
    }
    /// "FMI 2.0" or "FMI 3.0".
    pub fn standard(self) -> &'static str {
        self.words().standard
    }
}

/// One version's words for the shared state machine: the names of its calls (messages say
/// `fmi3DoStep`, not `fmi2DoStep`, to an FMI 3.0 importer), the allowed states of each
/// [`super::state_machine::Call`], and the one difference of behaviour in the step.
pub struct Words {
    /// "FMI 2.0" or "FMI 3.0".
    pub standard: &'static str,
    /// The prefix of the version's function names ("fmi2", "fmi3").
    pub prefix: &'static str,
    pub set_debug_logging: &'static str,
    pub enter_init: &'static str,
    pub exit_init: &'static str,
    pub do_step: &'static str,
    pub terminate: &'static str,
    pub reset: &'static str,
    /// The getters as a family ("fmi2Get*").
    pub get: &'static str,
    pub free_instance: &'static str,
    /// The call that declares the experiment (start and stop time).
    pub experiment: &'static str,
    /// The name of the state after initialisation ([`super::FmiState::StepComplete`]).
    pub step_complete: &'static str,
    /// The names of the array arguments of a get or set (value references, values).
    pub vr_arg: &'static str,
    pub values_arg: &'static str,
    /// Whether a step not taken leaves the instance in StepFailed (FMI 2.0 section 4.2.4)
    /// rather than in the step state (FMI 3.0, which reports termination through the step).
    pub has_step_failed: bool,
    /// The states (bit `s` for [`super::FmiState`] number `s`) each call is allowed in.
    pub mask: fn(Call) -> u32,
    /// What the model description calls the content hash of the model ("GUID",
    /// "Instantiation token").
    pub identity: &'static str,
    /// The variable table's value references as this version numbers them, one per entry.
    pub value_references: fn(&VariableTable) -> Vec<u32>,
    /// Rewrites that turn the table's texts (written in FMI 2.0's words: "fmi2DoStep returns
    /// fmi2Error") into this version's, applied in order ([`Words::own_words`]).
    pub rewrites: &'static [(&'static str, &'static str)],
    /// The names of the FMU-state functions.
    pub state: StateNames,
    /// The standard's names of the statuses, by [`super::types::Status`] number (FMI 3.0 has
    /// no Pending: it names it fmi3Fatal, what an FMI 3.0 importer makes of it).
    pub status: [&'static str; 6],
}

/// The names of the FMU-state functions in one version.
pub struct StateNames {
    pub get: &'static str,
    pub set: &'static str,
    pub free: &'static str,
    pub size: &'static str,
    pub serialize: &'static str,
    pub deserialize: &'static str,
}

impl Words {
    /// `text` (a description or a documentation page, written with FMI 2.0's names) in this
    /// version's words.
    pub fn own_words(&self, text: &str) -> String {
        self.rewrites
            .iter()
            .fold(text.to_string(), |t, (from, to)| t.replace(from, to))
    }
}
