//! cluster-lpv: the cluster-space LPV formation controller of "Cluster Space LPV Control of
//! Robot Formations" and its two-rover plant, as FMI 2.0 and FMI 3.0 co-simulation FMUs.
//!
//! Numerical core: [`cluster`] (kinematics), [`plant`] (rover dynamics). FMI layer: [`fmi`]
//! (the two C ABIs, one state machine, one seam per version: [`fmi::version`]), [`fmu`] (model
//! descriptions, packaging). [`models`] bridges the two.
//! [`cosim`] imports FMUs (ours or anyone's) and co-simulates them.
//!
//! Features: `host` (default) is everything that runs outside an FMU (the importer, masters,
//! FMU and SSP packaging); `synth` (default) adds the LMI synthesis with BLAS/LAPACK. The FMU
//! runtime (the cdylib inside every FMU) is built with neither.

// Index loops over the fixed six channels mirror the equations' indices.
#![allow(clippy::needless_range_loop)]
// `!(x > 0.0)` is meant: it refuses NaN too, which `x <= 0.0` would let through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod cluster;
pub mod cosim;
#[cfg(feature = "host")]
pub mod cross_check;
pub mod fmi;
#[cfg(feature = "host")]
pub mod fmu;
pub mod linalg;
pub mod lpv;
pub mod models;
pub mod plant;
pub mod signals;
/// The closed loop's SSP export, at its former path: it lives in [`cosim::ssp::export`], the
/// one home of SSP writing.
#[cfg(feature = "host")]
pub use cosim::ssp::export as ssp_export;
pub mod text;

/// The export point: every model the FMU runtime offers. The FMI layer ([`fmi`]) reads this
/// list and names nothing else above it; a new model is one factory added here (in
/// [`models::factories`]).
pub fn exported_models() -> &'static [&'static dyn fmi::ModelFactory] {
    models::factories()
}
