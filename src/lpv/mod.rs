//! Gridded LPV H-infinity mixed-sensitivity design (paper section II): the augmented plant,
//! the synthesis LMIs, the explicit controller at any `rho`, and its independent verification.
//! The numerics here know nothing of FMI. The SDP (Clarabel, BLAS) is behind the `synth`
//! feature; everything the controller FMU needs at run time is not.

pub mod analysis;
pub mod artifact;
pub mod controller;
pub mod cpu;
pub mod expm;
pub mod grid;
pub mod law;
pub mod lmi;
pub mod pi;
pub mod plant;
pub mod rotating;
pub mod sampled;
pub mod verify;
pub mod weights;

#[cfg(feature = "synth")]
pub mod design;
#[cfg(feature = "synth")]
pub mod sdp;
#[cfg(feature = "synth")]
pub mod synth;
