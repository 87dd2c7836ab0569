//! Issue 24: the C sources of the LPV controllers' FMUs (any-heading and paper-window): the runtime,
//! `controller_lpv.c` and the generated tables, which carry the Rust side's numbers (the
//! scheduling box, the frame, the reference values of each subsystem's blocks bit for bit, the
//! robot transform, the weights), and which compile with `-std=c99 -Wall -Wextra -pedantic
//! -Werror` (the host's `cc`); a `*_limited` artifact (a designed anti-windup compensator) is
//! refused, naming the controller and what is missing.

use cluster_lpv::fmu::csource::compilation_units;
use cluster_lpv::fmu::csource::controller::{controller_sources, has_c_numerics};
use cluster_lpv::lpv::artifact::ControllerData;
use cluster_lpv::lpv::augmented::{robot_transform, Frame, Subsystem};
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

fn array(c: &str, decl: &str) -> Vec<f64> {
    let start = c
        .find(decl)
        .unwrap_or_else(|| panic!("{decl} is generated"));
    let body = &c[start..];
    let inner = &body[body.find('{').unwrap() + 1..body.find("};").unwrap()];
    inner
        .split(',')
        .map(|x| x.trim().parse().unwrap())
        .collect()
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
fn any_heading_sources_carry_the_rust_numbers_and_compile() {
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    for name in ["lpv1-any-heading", "lpv2-any-heading", "lpv1", "lpv2"] {
        let s = spec(name);
        assert!(has_c_numerics(&s), "{name}");
        let files = controller_sources(&s).unwrap();
        assert_eq!(
            compilation_units(&files),
            ["clpv_fmi2.c", "controller_lpv.c", "clpv_model.c"]
        );
        let (h, c) = (file(&files, "clpv_model.h"), file(&files, "clpv_model.c"));
        let ControllerData::Lpv(l) = &s.artifact.controller else {
            panic!("{name} is an LPV artifact")
        };
        let rotating = l.model.frame == Frame::Rotating;
        assert_eq!(rotating, name.contains("any-heading"));
        assert_eq!(
            define(h, "CLPV_LPV_ROTATING"),
            if rotating { "1" } else { "0" }
        );
        let law = limited_law_for(&s.artifact).unwrap();
        let b = law.scheduling_box();
        for (key, x) in [
            ("CLPV_BOX_D_MIN", b.d_min),
            ("CLPV_BOX_D_MAX", b.d_max),
            ("CLPV_BOX_RHO2_MIN", b.rho2_min),
            ("CLPV_BOX_RHO2_MAX", b.rho2_max),
        ] {
            assert_eq!(define(h, key).parse::<f64>().unwrap(), x, "{name} {key}");
        }
        let second = if rotating { "\"omega\"" } else { "\"theta_c\"" };
        assert_eq!(define(h, "CLPV_SECOND_NAME"), second);
        // the reference values the blocks are built around: the plant at rho = (1, 0)
        let jt = l.model.scheduled_jacobian(1.0, 0.0).unwrap();
        for (k, sub) in Subsystem::ALL.iter().enumerate() {
            let v0 = l.model.subsystem_values(*sub, &jt, 1.0, 0.0);
            assert_eq!(
                array(c, &format!("clpv_lpv_p{k}_v0[")),
                v0.to_vec(),
                "{name} {sub:?}: v0 bit for bit"
            );
        }
        let tv = robot_transform();
        let tvt: Vec<f64> = (0..36).map(|i| tv[(i % 6, i / 6)]).collect();
        assert_eq!(array(c, "clpv_tv_t[36]"), tvt, "{name}: T_v' row-major");
        let w = [&l.model.w1, &l.model.w2]
            .iter()
            .flat_map(|w| [w.n1.c0, w.n1.c1, w.n0.c0, w.n0.c1, w.p.c0, w.p.c1])
            .collect::<Vec<_>>();
        assert_eq!(array(c, "clpv_lpv_weights[12]"), w, "{name}: weights");

        // -std=c99 -Wall -Wextra -pedantic -Werror, with the FMI 2.0 headers
        let dir = tempfile::tempdir().unwrap();
        for (n, t) in files
            .iter()
            .map(|(n, t)| (n.as_str(), t.as_str()))
            .chain(cluster_lpv::fmu::csource::build::FMI2_HEADERS)
        {
            std::fs::write(dir.path().join(n), t).unwrap();
        }
        let out = std::process::Command::new(&cc)
            .current_dir(dir.path())
            .args(cluster_lpv::fmu::csource::build::C_FLAGS)
            .args(["-shared", "-fPIC", "-I", "."])
            .args(compilation_units(&files))
            .args(["-o", "lib.so", "-lm"])
            .output()
            .unwrap_or_else(|e| panic!("cannot run {cc}: {e}"));
        assert!(
            out.status.success(),
            "{name}: {cc} failed:\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn limited_artifacts_are_refused_by_name() {
    for name in ["lpv1-any-heading-limited", "lpv2-any-heading-limited"] {
        let s = spec(name);
        assert!(!has_c_numerics(&s));
        let e = controller_sources(&s).unwrap_err();
        assert!(
            e.contains(&s.info.model_identifier)
                && e.contains("anti-windup compensator")
                && e.contains("no C numerics"),
            "{e}"
        );
    }
}
