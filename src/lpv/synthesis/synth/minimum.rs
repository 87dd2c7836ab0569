//! The minimum gamma of one subsystem, bracketed by two certificates: a pair checked by
//! eigenvalues above, the minimum-gamma solve's dual certificate below.

use super::active_set::{worst_violation, PointLmis, Search};
use super::{SynthError, SynthOptions};
use crate::lpv::augmented::GenPlant;
use crate::lpv::grid::GridPoint;
use crate::lpv::synthesis::analysis::max_eig_sym;
use crate::lpv::synthesis::lmi;
use crate::lpv::synthesis::sdp::{Mode, SdpOutcome};
use nalgebra::DMatrix;

/// Is `(r, s)` a certificate of `gamma` on the points `pts`: every synthesis LMI negative
/// definite (by eigenvalues, posed points too), the coupling `[R I; I S]` positive
/// semidefinite and `R, S <= beta I`? Nothing of the solve that produced it is trusted.
pub(super) fn certifies(
    pts: &[PointLmis],
    r: &DMatrix<f64>,
    s: &DMatrix<f64>,
    gamma: f64,
    beta: f64,
) -> bool {
    // the solver meets the bound to its own accuracy only: a pair 1e-6 above it is the same pair
    let bound_ok = |m: &DMatrix<f64>| max_eig_sym(m) <= beta * (1.0 + 1e-6);
    r.iter().chain(s.iter()).all(|x| x.is_finite())
        && lmi::coupling_min_eig(r, s) >= 0.0
        && bound_ok(r)
        && bound_ok(s)
        && worst_violation(pts, r, s, gamma) < 0.0
}

/// The lowest level at which the fixed pair still meets every LMI, between `lo` and `hi` (where
/// it does). Each LMI is `L0 + gamma Lg + ...` with `Lg <= 0`, so its largest eigenvalue is
/// convex and nonincreasing in gamma: bisection to a relative 1e-9 finds the crossing.
fn lowest_level(pts: &[PointLmis], r: &DMatrix<f64>, s: &DMatrix<f64>, lo: f64, hi: f64) -> f64 {
    let (mut lo, mut hi) = (lo.min(hi), hi);
    if worst_violation(pts, r, s, lo) < 0.0 {
        return lo;
    }
    while hi - lo > 1e-9 * hi {
        let mid = 0.5 * (lo + hi);
        if worst_violation(pts, r, s, mid) < 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// What the search found for one subsystem: the minimum gamma bracketed by a verified pair
/// above and a dual certificate below.
#[derive(Debug, Clone)]
pub struct Bracket {
    /// The lowest level with a pair that meets every grid point's LMIs, checked by
    /// eigenvalues (`certifies`), and that pair.
    pub upper: f64,
    pub r: DMatrix<f64>,
    pub s: DMatrix<f64>,
    /// No pair with `R, S <= beta I` meets the posed points' LMIs with margin `eps` below this
    /// level: the minimum-gamma solve's dual certificate ([`crate::lpv::synthesis::sdp::DualCertificate`]),
    /// recomputed from its dual point whatever the solver's status. A subset's infeasibility is
    /// the grid's.
    pub lower: f64,
    /// The solver's own estimate of the infimum (the minimum-gamma solve's dual objective):
    /// not a certificate.
    pub estimate: f64,
}

/// The pair `(1 - l) x0 + l x1` at the level `(1 - l) g0 + l g1`, for the smallest `l` in
/// `[0, 1]` at which it certifies ([`certifies`]). The LMIs and the coupling are affine in
/// `(R, S, gamma)`, so along the segment every largest eigenvalue is convex: where `x1` holds
/// strictly, the `l` that hold form an interval ending at 1, found by bisection.
fn toward(
    pts: &[PointLmis],
    x0: (&DMatrix<f64>, &DMatrix<f64>, f64),
    x1: (&DMatrix<f64>, &DMatrix<f64>, f64),
    beta: f64,
) -> Option<(f64, DMatrix<f64>, DMatrix<f64>)> {
    let at = |l: f64| {
        (
            x0.0 * (1.0 - l) + x1.0 * l,
            x0.1 * (1.0 - l) + x1.1 * l,
            x0.2 * (1.0 - l) + x1.2 * l,
        )
    };
    let ok = |l: f64| {
        let (r, s, g) = at(l);
        certifies(pts, &r, &s, g, beta)
    };
    if !ok(1.0) {
        return None;
    }
    let (mut lo, mut hi) = (0.0, 1.0);
    if ok(0.0) {
        hi = 0.0;
    } else {
        for _ in 0..50 {
            let mid = 0.5 * (lo + hi);
            if ok(mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
    }
    let (r, s, g) = at(hi);
    Some((g, r, s))
}

/// The minimum gamma of the search's points with one constant pair.
///
/// 1. The minimum-gamma solve (active-set loop, no equilibration, [`Mode::MinGamma`]). Its
///    dual point gives the certified lower end; its level is the solver's estimate.
/// 2. Its pair meets the LMIs to the solver's accuracy only (the largest eigenvalue of a
///    posed LMI can come out at +1e-6 instead of -eps). A pair certified by eigenvalues is made
///    from it: a centred pair `x1` at 1.05 times the level (the back-off problem) holds with a
///    margin; the certified point of the segment nearest to the minimum-gamma pair is the upper
///    end, at most (violation / margin) of the segment's span above the estimate (about 1e-5
///    relative on the presets). Then the level is lowered as far as that pair allows.
///
/// There is no bisection: the minimum-gamma objective, solved without equilibration, gave
/// 0.05-0.2 % lower verified levels than the bisection on margin problems it replaces, whose
/// infeasibility verdicts were not certificates (pairs existed below its lower ends), in a
/// fifth of the time.
pub(super) fn minimum(
    (min_phase, anchor_phase): (&'static str, &'static str),
    search: &mut Search,
) -> Result<Bracket, SynthError> {
    let (eps, beta) = (search.opts.eps, search.opts.beta);
    let pts = search.pts;
    // Without equilibration first (more accurate, see Mode::MinGamma); if Clarabel stops
    // without a result (seen on a few user designs: InsufficientProgress on the centre with
    // W2 gains near 4), once more with it.
    let min = search.phase_with_retry(
        min_phase,
        false,
        &|equilibrate| Mode::MinGamma {
            eps,
            beta,
            equilibrate,
        },
        &|o| o.value,
    )?;
    let lower = min.certificate.infeasible_below();
    let estimate = min.dual_bound.min(min.value);
    let g0 = min.value;
    let found = certified_pair(anchor_phase, &min, search)?;
    let Some((level, r, s)) = found else {
        return Err(SynthError::Unverified {
            phase: min_phase,
            gamma: g0,
            worst: worst_violation(pts, &min.r, &min.s, g0),
        });
    };
    let hi = lowest_level(pts, &r, &s, lower.max(0.5 * level), level);
    if lower > hi * (1.0 + 1e-9) {
        return Err(SynthError::Bracket {
            phase: min_phase,
            lower,
            upper: hi,
        });
    }
    Ok(Bracket {
        upper: hi,
        r,
        s,
        lower,
        estimate,
    })
}

/// A level and a Lyapunov pair `(R, S)` that holds at it.
type LevelledPair = (f64, DMatrix<f64>, DMatrix<f64>);

/// A pair certified by eigenvalues from the minimum-gamma solve `min` (step 2 of [`minimum`]),
/// with its level: the solve's own pair if it certifies, else the certified point of the
/// segment from it toward a centred anchor pair at `(1 + span)` times its level nearest to it,
/// the spans tried in turn; none if no anchor gives one.
fn certified_pair(
    anchor_phase: &'static str,
    min: &SdpOutcome,
    search: &mut Search,
) -> Result<Option<LevelledPair>, SynthError> {
    let (eps, beta) = (search.opts.eps, search.opts.beta);
    let pts = search.pts;
    let g0 = min.value;
    let mut found = if certifies(pts, &min.r, &min.s, g0, beta) {
        Some((g0, min.r.clone(), min.s.clone()))
    } else {
        None
    };
    // Ruiz equilibration off first: with it, Clarabel reported (as Solved) centred pairs with a
    // margin of -0.4 at 1.05 gamma where the minimum-gamma pair shows about 0 (a user design).
    'anchors: for span in [0.05, 0.2, 0.8] {
        for equilibrate in [false, true] {
            if found.is_some() {
                break 'anchors;
            }
            let g1 = g0 * (1.0 + span);
            let anchor = search.phase(
                anchor_phase,
                &|| Mode::Backoff {
                    gamma: g1,
                    eps,
                    beta,
                    equilibrate,
                },
                &|_| g1,
            );
            match anchor {
                Ok(a) => found = toward(pts, (&min.r, &min.s, g0), (&a.r, &a.s, g1), beta),
                Err(SynthError::Solver { .. }) => {}
                Err(e) => return Err(e),
            }
        }
    }
    Ok(found)
}

/// The minimum gamma of a set of frozen plants (same state, input and output sizes) with one
/// constant Lyapunov pair, as [`super::synthesize`] finds it for a subsystem: the bracket
/// `(upper, lower)`. For checks of the LMIs against other methods on plants no design file
/// describes (e.g. a regularised variant of a subsystem plant).
pub fn min_gamma_of_plants(
    plants: &[GenPlant],
    opts: &SynthOptions,
) -> Result<(f64, f64), SynthError> {
    let Some(first) = plants.first() else {
        return Err(SynthError::Design("no plants".into()));
    };
    let pts: Vec<PointLmis> = plants
        .iter()
        .map(|g| PointLmis {
            point: GridPoint {
                d: f64::NAN,
                rho2: f64::NAN,
            },
            x: lmi::x_lmi(g),
            y: lmi::y_lmi(g),
        })
        .collect();
    let mut active: Vec<usize> = (0..pts.len()).collect();
    let mut solves = Vec::new();
    let mut search = Search {
        n: first.a.nrows(),
        pts: &pts,
        active: &mut active,
        opts,
        solves: &mut solves,
        progress: &mut |_| {},
    };
    let b = minimum(("min-gamma", "anchor"), &mut search)?;
    Ok((b.upper, b.lower))
}
