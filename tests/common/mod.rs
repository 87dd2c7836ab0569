//! Shared by the integration tests: package the FMUs from the runtime library once per process.
#![allow(dead_code)]

use cluster_lpv::fmi::FmiVersion;
use cluster_lpv::fmu;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// Folder holding freshly packaged FMUs for this test process.
pub fn fmu_dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let runtime = fmu::runtime::locate_runtime(None).unwrap_or_else(|e| {
            panic!("{e}\n(the README's test command, scripts/test.sh, builds it first)")
        });
        let dir =
            std::env::temp_dir().join(format!("cluster-lpv-test-fmus-{}", std::process::id()));
        let paper = std::fs::read_to_string(
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper.toml"),
        )
        .expect("scenarios/paper.toml");
        // every FMU in both versions: X.fmu (FMI 2.0) and X-fmi3.fmu (FMI 3.0)
        for v in [FmiVersion::Fmi2, FmiVersion::Fmi3] {
            for info in [
                cluster_lpv::models::plant::info(),
                cluster_lpv::models::terminating::info(),
            ] {
                fmu::write_fmu(
                    &fmu::FmuContents {
                        info,
                        binary: &runtime,
                        resources: vec![],
                        fmi_version: v,
                    },
                    &dir,
                )
                .expect("package a model's FMU");
            }
            cluster_lpv::models::reference::export_as(&paper, &runtime, &dir, v)
                .expect("package Reference_paper.fmu");
            for name in PRESETS {
                let text = std::fs::read_to_string(artifact_path(name))
                    .expect("preset artifact is committed");
                cluster_lpv::models::controller::export_as(&text, &runtime, &dir, v)
                    .expect("export the controller FMU");
            }
        }
        dir
    })
}

/// The FMI 3.0 FMU next to an FMI 2.0 one (`X.fmu` -> `X-fmi3.fmu`).
pub fn fmi3(fmi2_fmu: &Path) -> PathBuf {
    let stem = fmi2_fmu.file_stem().unwrap().to_string_lossy();
    fmi2_fmu.with_file_name(format!("{stem}-fmi3.fmu"))
}

pub fn plant_fmu() -> PathBuf {
    fmu_dir().join("TwoRoverPlant.fmu")
}

/// The reference FMU of the paper's scenario (its signals as outputs).
pub fn reference_fmu() -> PathBuf {
    fmu_dir().join("Reference_paper.fmu")
}

pub const ROBOT: [&str; 6] = ["x1", "y1", "theta1", "x2", "y2", "theta2"];
pub const CLUSTER: [&str; 6] = ["xc", "yc", "theta_c", "d", "phi1", "phi2"];

pub fn names(prefix: &str, parts: &[&str]) -> Vec<String> {
    parts.iter().map(|p| format!("{prefix}.{p}")).collect()
}

/// The preset controllers committed under controllers/: the paper-window designs, the PI, the
/// any-heading (rotating-frame) designs and the any-heading designs with their anti-windup
/// compensator (the same controllers; without limits they run exactly as those).
pub const PRESETS: [&str; 7] = [
    "lpv1",
    "lpv2",
    "pi",
    "lpv1-any-heading",
    "lpv2-any-heading",
    "lpv1-any-heading-limited",
    "lpv2-any-heading-limited",
];

/// The three-rover presets (their FMUs command `ThreeRoverPlant`, not the paper's plant: not in
/// [`PRESETS`], whose loops run with `TwoRoverPlant`).
pub const THREE_ROVER_PRESETS: [&str; 1] = ["pi3"];

/// The any-heading presets with a designed anti-windup compensator.
pub const LIMITED: [&str; 2] = ["lpv1-any-heading-limited", "lpv2-any-heading-limited"];

/// The paper-window and PI presets (scheduled on the heading, no velocity inputs).
pub const WORLD_PRESETS: [&str; 3] = ["lpv1", "lpv2", "pi"];

/// The any-heading presets.
pub const ANY_HEADING: [&str; 2] = ["lpv1-any-heading", "lpv2-any-heading"];

pub fn artifact_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("controllers")
        .join(format!("{name}.controller.json"))
}

/// The model identifier of a preset's FMU, `ClusterLpv_<artifact name>`.
pub fn model_id(name: &str) -> String {
    let text = std::fs::read_to_string(artifact_path(name)).expect("preset artifact is committed");
    let a = cluster_lpv::lpv::artifact::Artifact::from_json(&text).expect("preset artifact parses");
    cluster_lpv::models::controller::model_identifier(&a.name)
}

/// `ClusterLpv_<NAME>.fmu` of a preset (`lpv1`, `lpv2`, `pi`, `lpv1-any-heading`, ...).
pub fn controller_fmu(name: &str) -> PathBuf {
    fmu_dir().join(format!("{}.fmu", model_id(name)))
}

pub fn scenario(name: &str) -> cluster_lpv::cosim::Scenario {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("scenarios")
        .join(format!("{name}.toml"));
    cluster_lpv::cosim::Scenario::load(&p).expect("scenario loads")
}

/// A controller and a plant instance connected by hand (no master): the plant's c.* to the
/// controller's c.*, the controller's v_cmd.* to the plant's v_cmd.*.
pub struct HandLoop {
    pub ctrl: cluster_lpv::cosim::Slave,
    pub plant: cluster_lpv::cosim::Slave,
    pc: Vec<u32>,
    cc: Vec<u32>,
    cref: Vec<u32>,
    cv: Vec<u32>,
    pv: Vec<u32>,
}

impl HandLoop {
    /// Initialises both instances (from `ctrl_fmu` and `plant_fmu`).
    pub fn new(
        ctrl_fmu: &cluster_lpv::cosim::Fmu,
        plant_fmu: &cluster_lpv::cosim::Fmu,
        mut ctrl: cluster_lpv::cosim::Slave,
        mut plant: cluster_lpv::cosim::Slave,
    ) -> Self {
        ctrl.initialize(0.0, None).unwrap();
        plant.initialize(0.0, None).unwrap();
        Self::as_they_are(ctrl_fmu, plant_fmu, ctrl, plant)
    }

    /// The loop over both instances without initialising them (a test that restores a saved
    /// state into them).
    pub fn as_they_are(
        ctrl_fmu: &cluster_lpv::cosim::Fmu,
        plant_fmu: &cluster_lpv::cosim::Fmu,
        ctrl: cluster_lpv::cosim::Slave,
        plant: cluster_lpv::cosim::Slave,
    ) -> Self {
        let vr = |f: &cluster_lpv::cosim::Fmu, pre: &str, parts: &[&str]| -> Vec<u32> {
            names(pre, parts).iter().map(|x| f.vr(x).unwrap()).collect()
        };
        HandLoop {
            pc: vr(plant_fmu, "c", &CLUSTER),
            cc: vr(ctrl_fmu, "c", &CLUSTER),
            cref: vr(ctrl_fmu, "c_ref", &CLUSTER),
            cv: vr(ctrl_fmu, "v_cmd", &ROBOT),
            pv: vr(plant_fmu, "v_cmd", &ROBOT),
            ctrl,
            plant,
        }
    }

    /// One communication step from `t` with the reference `r`; returns the plant's c.* at `t`.
    pub fn step(&mut self, t: f64, r: &[f64; 6]) -> [f64; 6] {
        let (mut y, mut u) = ([0.0; 6], [0.0; 6]);
        self.ctrl.set_real(&self.cref, r).unwrap();
        self.plant.get_real_into(&self.pc, &mut y).unwrap();
        self.ctrl.set_real(&self.cc, &y).unwrap();
        self.ctrl.get_real_into(&self.cv, &mut u).unwrap();
        self.plant.set_real(&self.pv, &u).unwrap();
        self.ctrl.do_step(t, 1e-3).unwrap();
        self.plant.do_step(t, 1e-3).unwrap();
        y
    }

    /// Both instances' FMU states, serialised (controller, plant).
    pub fn save(&mut self) -> (Vec<u8>, Vec<u8>) {
        let (cs, ps) = (
            self.ctrl.get_fmu_state().unwrap(),
            self.plant.get_fmu_state().unwrap(),
        );
        (
            self.ctrl.serialize_fmu_state(&cs).unwrap(),
            self.plant.serialize_fmu_state(&ps).unwrap(),
        )
    }

    /// Restores both instances from the bytes [`Self::save`] gave (of this loop or another).
    pub fn restore(&mut self, (cb, pb): &(Vec<u8>, Vec<u8>)) {
        let (cs, ps) = (
            self.ctrl.deserialize_fmu_state(cb).unwrap(),
            self.plant.deserialize_fmu_state(pb).unwrap(),
        );
        self.ctrl.set_fmu_state(&cs).unwrap();
        self.plant.set_fmu_state(&ps).unwrap();
    }

    /// `n` steps of 1 ms from `t0` of the separation step (`d` from 1 to 5 m at 0.1 s, all else
    /// at rest); the controller's commands `v_cmd` after each step.
    pub fn separation(&mut self, t0: f64, n: usize) -> Vec<[f64; 6]> {
        let mut out = Vec::new();
        for k in 0..n {
            let t = t0 + k as f64 * 1e-3;
            let r = [0.0, 0.0, 0.0, if t >= 0.1 { 5.0 } else { 1.0 }, 0.0, 0.0];
            self.step(t, &r);
            let mut u = [0.0; 6];
            self.ctrl.get_real_into(&self.cv, &mut u).unwrap();
            out.push(u);
        }
        out
    }
}

/// Value references of `prefix.part` for each part.
pub fn vrs(fmu: &cluster_lpv::cosim::Fmu, prefix: &str, parts: &[&str]) -> Vec<u32> {
    names(prefix, parts)
        .iter()
        .map(|n| fmu.vr(n).unwrap())
        .collect()
}

/// An instance of `fmu`, initialised at t = 0.
pub fn started(fmu: &cluster_lpv::cosim::Fmu) -> cluster_lpv::cosim::Slave {
    let mut s = fmu.instantiate("instance", false).unwrap();
    s.initialize(0.0, None).unwrap();
    s
}

/// A controller instance initialised with `out_of_design_status = 1`: a step that leaves the
/// design box returns Warning (the default returns OK and only logs it).
pub fn started_warning_on_exit(fmu: &cluster_lpv::cosim::Fmu) -> cluster_lpv::cosim::Slave {
    let mut s = fmu.instantiate("instance", false).unwrap();
    s.set_integer(&[fmu.vr("out_of_design_status").unwrap()], &[1])
        .unwrap();
    s.initialize(0.0, None).unwrap();
    s
}

/// The LPV data of a committed preset artifact (`lpv1`, `lpv1-any-heading`, ...).
pub fn lpv_artifact(name: &str) -> cluster_lpv::lpv::artifact::LpvData {
    let text = std::fs::read_to_string(artifact_path(name)).expect("preset artifact is committed");
    match cluster_lpv::lpv::artifact::Artifact::from_json(&text)
        .expect("preset artifact parses")
        .controller
    {
        cluster_lpv::lpv::artifact::ControllerData::Lpv(l) => l,
        _ => panic!("{name} is not an LPV artifact"),
    }
}
