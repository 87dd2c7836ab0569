//! cluster-lpv: the cluster-space LPV formation controller of "Cluster Space LPV Control of
//! Robot Formations" and its two-rover plant, as FMI 2.0 co-simulation FMUs.
//!
//! Numerical core: [`cluster`] (kinematics), [`plant`] (rover dynamics). FMI layer: [`fmi`]
//! (C ABI, state machine), [`fmu`] (model description, packaging). [`models`] bridges the two.
//! [`cosim`] imports FMUs (ours or anyone's) and co-simulates them.

pub mod cluster;
pub mod cosim;
pub mod fmi;
pub mod fmu;
pub mod lpv;
pub mod models;
pub mod plant;
pub mod ssp_export;
pub mod text;
