//! Shared by the three-rover design tests: the design model of `designs/lpv3-any-heading.toml`
//! (LPV1's weights, eqs. 28-29, on every channel) and the relative difference of two matrices.

#![allow(dead_code)]

use cluster_lpv::lpv::augmented3::DesignModel3;
use cluster_lpv::lpv::weights::{Affine, FirstOrderWeight};
use nalgebra::DMatrix;

pub fn model() -> DesignModel3 {
    DesignModel3 {
        k: 20.0,
        w1: FirstOrderWeight {
            n1: Affine::constant(0.0),
            n0: Affine::constant(10.0),
            p: Affine::constant(0.01),
        },
        w2: FirstOrderWeight {
            n1: Affine::constant(0.5),
            n0: Affine::constant(0.0),
            p: Affine::constant(200.0),
        },
    }
}

/// `max |a - b|` over `max(max |b|, 1)`.
pub fn rel(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).abs().max() / b.abs().max().max(1.0)
}
