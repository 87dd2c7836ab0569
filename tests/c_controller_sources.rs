//! Issue 24: the C sources of the PI controller's FMU carry the Rust side's numbers and rules,
//! read back from the generated text: the artifact's gains (bit for bit), the scheduling box
//! and the second scheduling value of the Rust law, the kinematic limit, which cluster
//! channels are angles, every variable's value reference and start value; the sources are the
//! runtime, `controller_pi.c` and the generated tables; and an LPV artifact whose law has no C
//! numerics (a designed anti-windup compensator) is refused, naming the controller and the
//! reason; and the CLI refuses `--c-sources` / `--c-platform` with FMI 3.0 alone (the C
//! runtime is FMI 2.0) instead of dropping them.

use cluster_lpv::cluster::{CLUSTER_IS_ANGLE, D_MIN};
use cluster_lpv::fmu::csource::controller::controller_sources;
use cluster_lpv::fmu::csource::{c_name, compilation_units};
use cluster_lpv::lpv::artifact::ControllerData;
use cluster_lpv::lpv::law::{limited_law_for, ControlLaw};
use cluster_lpv::models::controller::ControllerSpec;

fn spec(name: &str) -> ControllerSpec {
    let text = std::fs::read_to_string(format!(
        "{}/controllers/{name}.controller.json",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    ControllerSpec::from_artifact_text(&text).unwrap()
}

fn file<'a>(files: &'a [(String, String)], name: &str) -> &'a str {
    &files.iter().find(|(n, _)| n == name).unwrap().1
}

fn array(c: &str, decl: &str) -> Vec<String> {
    let start = c
        .find(decl)
        .unwrap_or_else(|| panic!("{decl} is generated"));
    let body = &c[start..];
    let inner = &body[body.find('{').unwrap() + 1..body.find("};").unwrap()];
    inner.split(',').map(|x| x.trim().to_string()).collect()
}

fn define(h: &str, name: &str) -> String {
    let key = format!("#define {name} ");
    let line = h
        .lines()
        .find(|l| l.starts_with(&key))
        .unwrap_or_else(|| panic!("{name} is defined"));
    line[key.len()..].to_string()
}

#[test]
fn pi_sources_carry_the_rust_numbers() {
    let s = spec("pi");
    let files = controller_sources(&s).unwrap();
    assert_eq!(
        compilation_units(&files),
        ["clpv_fmi2.c", "controller_pi.c", "clpv_model.c"]
    );
    let (h, c) = (file(&files, "clpv_model.h"), file(&files, "clpv_model.c"));
    let ControllerData::Pi(p) = &s.artifact.controller else {
        panic!("pi is a PI artifact")
    };
    let back = |decl| -> Vec<f64> { array(c, decl).iter().map(|x| x.parse().unwrap()).collect() };
    assert_eq!(back("clpv_pi_kp[6]"), p.kp.to_vec(), "Kp bit for bit");
    assert_eq!(back("clpv_pi_ki[6]"), p.ki.to_vec(), "Ki bit for bit");
    let law = limited_law_for(&s.artifact).unwrap();
    let b = law.scheduling_box();
    assert_eq!(define(h, "CLPV_BOX_D_MIN").parse::<f64>().unwrap(), b.d_min);
    assert_eq!(
        define(h, "CLPV_BOX_D_MAX_OPEN"),
        if b.d_max.is_finite() { "0" } else { "1" }
    );
    assert_eq!(
        define(h, "CLPV_BOX_RHO2_MIN").parse::<f64>().unwrap(),
        b.rho2_min
    );
    assert_eq!(
        define(h, "CLPV_BOX_RHO2_MAX").parse::<f64>().unwrap(),
        b.rho2_max
    );
    assert_eq!(define(h, "CLPV_D_MIN").parse::<f64>().unwrap(), D_MIN);
    let (name, unit) = law.second_scheduling_value();
    assert_eq!(define(h, "CLPV_SECOND_NAME"), format!("\"{name}\""));
    assert_eq!(define(h, "CLPV_SECOND_UNIT"), format!("\"{unit}\""));
    assert_eq!(define(h, "CLPV_DESIGNED_AW"), "0");
    let angles: Vec<bool> = array(c, "clpv_cluster_is_angle[6]")
        .iter()
        .map(|x| x == "1")
        .collect();
    assert_eq!(angles, CLUSTER_IS_ANGLE.to_vec());
    let table = &s.info.variables;
    for v in table.variables() {
        assert_eq!(
            define(h, &format!("CLPV_VR_{}", c_name(&v.name))),
            format!("{}u", v.vr)
        );
    }
    let reals: Vec<f64> = array(c, "clpv_real_start[")
        .iter()
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(reals, table.start_values().real);
    assert!(h.contains(&format!("#define CLPV_GUID \"{}\"", s.info.guid())));
}

#[test]
fn lpv_artifacts_are_refused_by_name() {
    for name in ["lpv1-any-heading-limited", "lpv2-any-heading-limited"] {
        let s = spec(name);
        let e = controller_sources(&s).unwrap_err();
        assert!(
            e.contains(&s.info.model_identifier) && e.contains("no C numerics"),
            "{e}"
        );
    }
}

#[test]
fn c_options_with_fmi3_alone_are_refused_not_dropped() {
    let out = tempfile::tempdir().unwrap();
    let controller = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/controllers/pi.controller.json"
    );
    for args in [
        vec!["export", "--controller", controller, "--c-sources"],
        vec![
            "export",
            "--controller",
            controller,
            "--c-platform",
            "x86_64-windows",
        ],
        vec!["build-fmus", "--c-sources"],
    ] {
        let r = std::process::Command::new(env!("CARGO_BIN_EXE_cluster-lpv"))
            .args(&args)
            .args(["--fmi-version", "3", "--out"])
            .arg(out.path())
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(
            !r.status.success()
                && err.contains("FMI 2.0 FMU only")
                && err.contains("--fmi-version 2"),
            "{args:?}: {} {err}",
            r.status
        );
    }
    assert_eq!(
        std::fs::read_dir(out.path()).unwrap().count(),
        0,
        "nothing written"
    );
}
