//! The design room: what only `synth` and the checks need, never the FMU runtime (the
//! feature gates say so: `host` for the analysis and verification, `synth` for the SDP with
//! BLAS/LAPACK). The synthesis LMIs ([`lmi`]), their conic form ([`sdp`]), the synthesis
//! ([`synth`]), design files ([`design`]), the closed-loop analysis ([`analysis`]), the
//! independent verification ([`verify`]) and the PI's tuning ([`pi_tuning`]).

pub mod analysis;
pub mod lmi;
pub mod pi_tuning;
pub mod verify;
pub mod verify3;

#[cfg(feature = "synth")]
pub mod aw_design;
#[cfg(feature = "synth")]
pub mod design;
#[cfg(feature = "synth")]
pub mod design3;
#[cfg(feature = "synth")]
pub mod lmi_sdp;
#[cfg(feature = "synth")]
pub mod pipeline;
#[cfg(feature = "synth")]
pub mod pipeline3;
#[cfg(feature = "synth")]
pub mod refusal;
#[cfg(feature = "synth")]
pub mod sdp;
#[cfg(feature = "synth")]
pub mod sweep;
#[cfg(feature = "synth")]
pub mod synth;
