//! Cost of evaluating the LPV controller K(rho) at a new rho (target < 20 us at the paper's
//! order, 24 states), and of the synthesis itself is printed by `cluster-lpv synth`.
//! Run: `cargo bench --bench controller_eval` (synthesises LPV1 first, about 10 s).

use cluster_lpv::lpv::controller::{ControllerMatrices, LpvController};
use cluster_lpv::lpv::design::{self, Design};
use cluster_lpv::lpv::synth::{self};
use criterion::{black_box, criterion_group, criterion_main, Criterion};

fn bench(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/designs/lpv1.toml");
    let Design::Lpv {
        model,
        grid,
        options,
        ..
    } = design::parse(&std::fs::read_to_string(path).unwrap(), path).unwrap()
    else {
        panic!()
    };
    let t = std::time::Instant::now();
    let r = synth::synthesize(&model, &grid, &options, &mut |_| {}).unwrap();
    println!(
        "LPV1 synthesis (min gamma + back-off, all 70 points enforced): {:.2} s, gamma_opt {:.6}",
        t.elapsed().as_secs_f64(),
        r.gamma_opt
    );
    let pairs: Vec<_> = r
        .subs
        .iter()
        .map(|s| (s.subsystem, s.r.clone(), s.s.clone()))
        .collect();
    let mut k = LpvController::new(&model, r.gamma, &pairs).unwrap();
    let mut km = ControllerMatrices::zeros();
    let mut th = 0.0;
    c.bench_function("LPV1 controller K(rho) at a new rho (24 states)", |b| {
        b.iter(|| {
            th += 1e-4;
            k.evaluate(black_box(2.5), black_box(th), &mut km).unwrap();
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
