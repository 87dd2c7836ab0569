//! K(rho) at run time allocates nothing (issue 3: "it must allocate nothing after
//! construction"), and neither does the controller's step with rho moving every step nor at
//! fixed rho (issue 13): counted with a counting global allocator, for every LPV preset, the
//! full 24-state evaluation and the per-subsystem one the controller FMU uses, at rho values it
//! has not seen, then the exact-ZOH steps. Forming the discrete pair (the second step with the
//! same matrices) goes through nalgebra's gemm, which hands its products to matrixmultiply,
//! and that allocates packing buffers per product: counted and printed, not asserted.

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn count(f: impl FnOnce()) -> usize {
    let n0 = ALLOCATIONS.load(Ordering::Relaxed);
    f();
    ALLOCATIONS.load(Ordering::Relaxed) - n0
}

#[test]
fn controller_evaluation_allocates_nothing() {
    use cluster_lpv::lpv::artifact::{Artifact, ControllerData};
    use cluster_lpv::lpv::controller::ControllerMatrices;
    for name in ["lpv1", "lpv2", "lpv1-any-heading", "lpv2-any-heading"] {
        let text = std::fs::read_to_string(format!(
            "{}/controllers/{name}.controller.json",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap();
        let ControllerData::Lpv(l) = Artifact::from_json(&text).unwrap().controller else {
            panic!()
        };
        let mut k = l.controller().unwrap();
        let mut km = ControllerMatrices::zeros();
        // the first call may size buffers; after that none
        k.evaluate(2.0, 0.3, &mut km).unwrap();
        k.evaluate_parts(2.0, 0.3).unwrap();
        let n = count(|| {
            for i in 0..20 {
                let (d, r2) = (1.0 + 0.4 * i as f64, -1.0 + 0.1 * i as f64);
                k.evaluate(d, r2, &mut km).unwrap();
                k.evaluate_parts(d + 0.1, r2 + 0.05).unwrap();
            }
        });
        assert_eq!(n, 0, "{name}: K(rho) allocated {n} times in 40 evaluations");
        assert!(km.ak.iter().all(|x| x.is_finite()) && km.ak.abs().max() > 0.0);
        let mut s = cluster_lpv::lpv::sampled::SampledLpv::new(l.controller().unwrap(), 1e-4);
        // two steps at one rho: a part that never changes (LPV1's centre) forms its pair
        s.schedule(2.0, 0.3).unwrap();
        s.step(&[0.1; 6], 1e-3).unwrap();
        s.step(&[0.1; 6], 1e-3).unwrap();
        let moving = count(|| {
            for i in 1..=10 {
                s.schedule(2.0 + 0.01 * i as f64, 0.3 + 0.01 * i as f64)
                    .unwrap();
                s.step(&[0.1; 6], 1e-3).unwrap();
            }
        });
        assert_eq!(
            moving, 0,
            "{name}: 10 steps with rho moving (K recomputed, the exponential applied) allocated"
        );
        let forming = count(|| s.step(&[0.1; 6], 1e-3).unwrap());
        let fixed = count(|| {
            for _ in 0..10 {
                s.schedule(2.1, 0.4).unwrap();
                s.step(&[0.1; 6], 1e-3).unwrap();
            }
        });
        assert_eq!(fixed, 0, "{name}: 10 steps at fixed rho allocated");
        println!(
            "{name}: forming the discrete pair once: {forming} allocations, all in matrixmultiply"
        );
    }
}
