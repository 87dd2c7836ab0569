//! Gridded LPV H-infinity mixed-sensitivity design (paper section II), in two rooms.
//!
//! The run-time room (this folder): what a controller FMU runs, and all the FMU runtime
//! compiles: the controller artifact ([`artifact`]), the augmented design plant
//! ([`augmented`]), the explicit controller at any `rho` ([`controller`]: one central
//! controller per subsystem, [`central`], assembled from precomputed blocks at run time,
//! [`affine`]), its sampled-data stepping ([`sampled`], over the linear-algebra kernels of
//! [`crate::linalg`]: the exponential formed or applied to the state), the rotating frame
//! ([`rotating`]), the weights ([`weights`]), grids ([`grid`]), the PI ([`pi`]) and the
//! control-law seam ([`law`]); the rovers' limits: the allocation that makes a command fit
//! ([`saturation`]), the anti-windup ([`antiwindup`]) and the law that knows both
//! ([`limited`]).
//!
//! The design room ([`synthesis`], feature `host`; the SDP behind `synth`): the synthesis
//! LMIs and solver, design files, analysis and the independent verification. Their old paths
//! (`lpv::synth`, `lpv::verify`, ...) are kept as re-exports. The numerics know nothing of FMI.

pub mod affine;
pub mod antiwindup;
pub mod artifact;
pub mod artifact3;
pub mod augmented;
pub mod augmented3;
pub mod central;
pub mod controller;
pub mod controller3;
pub mod grid;
pub mod law;
pub mod limited;
pub mod pi;
pub mod pi3;
pub mod rotating;
pub mod sampled;
pub mod saturation;
pub mod weights;

/// The linear-algebra kernels, under their old paths (they live in [`crate::linalg`]).
pub use crate::linalg::{balance, cpu, expm, expmv, kernels};

#[cfg(feature = "host")]
pub mod synthesis;

#[cfg(feature = "host")]
pub use synthesis::{analysis, lmi, pi_tuning, verify};
#[cfg(feature = "synth")]
pub use synthesis::{aw_design, design, lmi_sdp, pipeline, refusal, sdp, sweep, synth};
