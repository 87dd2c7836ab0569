//! One decoupled subsystem given as a list of frozen plants rather than a two-rover grid: the
//! same minimum gamma with its two certificates and the same shipped pair as the two-rover
//! subsystems ([`super::synthesize`]), for designs whose scheduling set is not `(d, rho2)` (the
//! three-rover design, `crate::lpv::synthesis::pipeline3`).

use super::active_set::{worst_violation, PointLmis, Search};
use super::minimum::{minimum, Bracket};
use super::{shipped_pair, Centring, Progress, SolveRecord, SynthError, SynthOptions};
use crate::lpv::augmented::GenPlant;
use crate::lpv::grid::GridPoint;
use crate::lpv::synthesis::lmi;
use nalgebra::DMatrix;

/// The names of a subsystem's solves (records and progress display).
#[derive(Debug, Clone, Copy)]
pub struct Phases {
    pub min: &'static str,
    pub anchor: &'static str,
    pub backoff: &'static str,
}

/// The shipped pair of a subsystem and how it was centred.
#[derive(Debug, Clone)]
pub struct ShippedPair {
    pub r: DMatrix<f64>,
    pub s: DMatrix<f64>,
    /// Centred within the search bound `beta` rather than `backoff_beta` (it needed the room).
    pub wide: bool,
    /// The gamma_opt pair itself: no centred pair was found (the verification decides).
    pub uncentred: bool,
}

/// A subsystem posed on its plants: the synthesis LMIs of each plant and the active subset.
pub struct PlantSet {
    pts: Vec<PointLmis>,
    active: Vec<usize>,
    n: usize,
    phases: Phases,
}

impl PlantSet {
    /// The LMIs of every plant (same sizes), with `initial` the indices posed first.
    pub fn new(plants: &[GenPlant], initial: &[usize], phases: Phases) -> Result<Self, SynthError> {
        let Some(first) = plants.first() else {
            return Err(SynthError::Design(format!("{}: no plants", phases.min)));
        };
        let pts = plants
            .iter()
            .enumerate()
            .map(|(i, g)| PointLmis {
                // the point is the plant's index in the list
                point: GridPoint {
                    d: i as f64,
                    rho2: f64::NAN,
                },
                x: lmi::x_lmi(g),
                y: lmi::y_lmi(g),
            })
            .collect();
        let mut active: Vec<usize> = initial
            .iter()
            .copied()
            .filter(|&i| i < plants.len())
            .collect();
        active.dedup();
        if active.is_empty() {
            active.push(0);
        }
        Ok(PlantSet {
            pts,
            active,
            n: first.a.nrows(),
            phases,
        })
    }

    /// The indices of the plants posed in the last solve.
    pub fn active(&self) -> &[usize] {
        &self.active
    }

    pub fn len(&self) -> usize {
        self.pts.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pts.is_empty()
    }

    /// The search over these plants (the active set kept from one phase to the next).
    fn search<'a>(
        &'a mut self,
        opts: &'a SynthOptions,
        solves: &'a mut Vec<SolveRecord>,
        progress: &'a mut dyn FnMut(Progress),
    ) -> Search<'a> {
        Search {
            n: self.n,
            pts: &self.pts,
            active: &mut self.active,
            opts,
            solves,
            progress,
        }
    }

    /// The minimum gamma over all the plants with one constant pair, bracketed.
    pub fn minimum(
        &mut self,
        opts: &SynthOptions,
        solves: &mut Vec<SolveRecord>,
        progress: &mut dyn FnMut(Progress),
    ) -> Result<Bracket, SynthError> {
        let phases = (self.phases.min, self.phases.anchor);
        minimum(phases, &mut self.search(opts, solves, progress))
    }

    /// The shipped pair at `gamma` (at least the bracket's upper end), centred as for two
    /// rovers.
    pub fn shipped(
        &mut self,
        bracket: &Bracket,
        gamma: f64,
        opts: &SynthOptions,
        solves: &mut Vec<SolveRecord>,
        progress: &mut dyn FnMut(Progress),
    ) -> Result<ShippedPair, SynthError> {
        let phase = self.phases.backoff;
        let ((r, s), centring) = shipped_pair(
            phase,
            &mut self.search(opts, solves, progress),
            bracket,
            gamma,
        )?;
        Ok(ShippedPair {
            r,
            s,
            wide: matches!(centring, Centring::Wide),
            uncentred: matches!(centring, Centring::Uncentred),
        })
    }

    /// The largest eigenvalue of the synthesis LMIs over all the plants at `gamma`.
    pub fn worst_violation(&self, r: &DMatrix<f64>, s: &DMatrix<f64>, gamma: f64) -> f64 {
        worst_violation(&self.pts, r, s, gamma)
    }
}
