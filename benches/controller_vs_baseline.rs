//! The controller FMU's communication step against an older build, same run: the LPV2
//! controllers (world frame and any heading) of this tree and of a baseline commit, loaded side
//! by side through our importer (set the inputs, `fmi2DoStep`, get `v_cmd`), in alternating
//! rounds, each round the fastest of five batches. Two cases: `rho` moving every step (`c.d`,
//! `c.theta_c` and `v.x1` sinusoids, beyond `rho_tolerance`, so `K(rho)` changes every step)
//! and fixed `rho` (only `c.xc` moves).
//!
//! Run: `scripts/bench-baseline.sh COMMIT` (builds the baseline's runtime in a worktree,
//! packages its FMUs with its own artifacts and model descriptions, then runs this bench with
//! `CLUSTER_LPV_BASELINE_DIR` pointing at them). Needs the FMU runtime (scripts/build-runtime.sh).

use cluster_lpv::cosim::{Fmu, Slave};
use std::path::{Path, PathBuf};
use std::time::Instant;

const ROBOT: [&str; 6] = ["x1", "y1", "theta1", "x2", "y2", "theta2"];
const ROUNDS: usize = 7;

/// What a round sets before each step: `(variable, offset, amplitude, frequency in Hz)`.
type Inputs = &'static [(&'static str, f64, f64, f64)];

const MOVING: Inputs = &[
    ("c.d", 2.0, 0.3, 1.0),
    ("c.theta_c", 0.5, 0.3, 0.7),
    ("v.x1", 0.1, 0.05, 2.0),
];
const FIXED: Inputs = &[("c.xc", 0.0, 0.1, 1.0)];

struct Case {
    slave: Slave,
    set: Vec<(u32, f64, f64, f64)>,
    get: Vec<u32>,
    t: f64,
}

impl Case {
    fn new(fmu: &Fmu, inputs: Inputs) -> Self {
        let mut slave = fmu.instantiate("bench", false).expect("instantiate");
        let vr = |n: &str| fmu.vr(n);
        let r: Vec<u32> = ["xc", "yc", "theta_c", "d", "phi1", "phi2"]
            .iter()
            .map(|n| vr(&format!("c_ref.{n}")).unwrap())
            .collect();
        let c: Vec<u32> = ["xc", "yc", "theta_c", "d", "phi1", "phi2"]
            .iter()
            .map(|n| vr(&format!("c.{n}")).unwrap())
            .collect();
        slave.initialize(0.0, None).expect("initialise");
        slave.set_real(&r, &[0.1, 0.0, 0.8, 3.0, 0.0, 0.0]).unwrap();
        slave.set_real(&c, &[0.0, 0.0, 0.5, 2.0, 0.0, 0.0]).unwrap();
        let set = inputs
            .iter()
            .filter_map(|&(n, o, a, f)| vr(n).ok().map(|v| (v, o, a, f))) // v.x1: any heading only
            .collect();
        let get = ROBOT
            .iter()
            .map(|n| vr(&format!("v_cmd.{n}")).unwrap())
            .collect();
        Case {
            slave,
            set,
            get,
            t: 0.0,
        }
    }

    /// ns per communication step, the fastest of five batches of `n`.
    fn time(&mut self, n: usize) -> f64 {
        let h = 1e-3;
        let mut y = vec![0.0; self.get.len()];
        let (vrs, mut u): (Vec<u32>, Vec<f64>) = self.set.iter().map(|s| (s.0, 0.0)).unzip();
        (0..5)
            .map(|_| {
                let t0 = Instant::now();
                for _ in 0..n {
                    for (x, &(_, o, a, f)) in u.iter_mut().zip(&self.set) {
                        *x = o + a * (2.0 * std::f64::consts::PI * f * self.t).sin();
                    }
                    self.slave.set_real(&vrs, &u).unwrap();
                    self.slave.do_step(self.t, h).unwrap();
                    self.slave.get_real_into(&self.get, &mut y).unwrap();
                    self.t += h;
                }
                std::hint::black_box(&y);
                t0.elapsed().as_secs_f64() * 1e9 / n as f64
            })
            .fold(f64::INFINITY, f64::min)
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn current(name: &str, dir: &Path) -> PathBuf {
    let runtime = cluster_lpv::fmu::runtime::locate_runtime(None).expect("FMU runtime");
    let text = std::fs::read_to_string(format!(
        "{}/controllers/{name}.controller.json",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    cluster_lpv::models::controller::export(&text, &runtime, dir)
        .expect("export")
        .0
}

fn main() {
    let Some(base_dir) = std::env::var_os("CLUSTER_LPV_BASELINE_DIR").map(PathBuf::from) else {
        println!("controller_vs_baseline: set CLUSTER_LPV_BASELINE_DIR (scripts/bench-baseline.sh COMMIT makes it)");
        return;
    };
    let dir = std::env::temp_dir().join(format!("cluster-lpv-bench-vs-{}", std::process::id()));
    println!(
        "{:<36} {:>12} {:>12} {:>8} {:>16}",
        "LPV2 communication step, ns", "baseline", "this tree", "ratio", "per-round ratios"
    );
    for (name, file) in [
        ("lpv2", "ClusterLpv_LPV2.fmu"),
        ("lpv2-any-heading", "ClusterLpv_LPV2_any_heading.fmu"),
    ] {
        let base = Fmu::load(&base_dir.join(file)).expect("load the baseline FMU");
        let this = Fmu::load(&current(name, &dir)).expect("load this tree's FMU");
        for (case, inputs, n) in [("rho moving", MOVING, 2_000), ("fixed rho", FIXED, 50_000)] {
            let mut a = Case::new(&base, inputs);
            let mut b = Case::new(&this, inputs);
            let (mut ta, mut tb, mut r) = (Vec::new(), Vec::new(), Vec::new());
            for _ in 0..ROUNDS {
                let (x, y) = (a.time(n), b.time(n));
                ta.push(x);
                tb.push(y);
                r.push(x / y);
            }
            let (ma, mb) = (median(ta), median(tb));
            let (lo, hi) = r
                .iter()
                .fold((f64::INFINITY, 0.0f64), |(l, h), x| (l.min(*x), h.max(*x)));
            println!(
                "{:<36} {ma:>12.0} {mb:>12.0} {:>7.2}x {lo:>7.2}..{hi:.2}x",
                format!("{name}, {case}"),
                ma / mb
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
