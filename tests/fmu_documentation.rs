//! Each controller FMU documents what it does: its documentation page and variable
//! descriptions are written for its kind (PI: no design box, only the d floor of J^-1;
//! paper-window LPV: a box in (d, theta_c) with a heading window; any-heading LPV: a box in
//! (d, omega) at every heading), read back from the generated model info of each preset.

mod common;

use cluster_lpv::models::controller::ControllerSpec;

fn spec(name: &str) -> ControllerSpec {
    let text = std::fs::read_to_string(common::artifact_path(name)).unwrap();
    ControllerSpec::from_artifact_text(&text).unwrap()
}

/// Every description and the documentation page, lower-cased.
fn words(s: &ControllerSpec) -> (String, Vec<(String, String)>) {
    let vars = s
        .info
        .variables
        .variables()
        .iter()
        .map(|v| (v.name.clone(), v.description.to_lowercase()))
        .collect();
    (s.info.documentation_html.to_lowercase(), vars)
}

#[test]
fn the_pi_speaks_of_no_design_box() {
    let (doc, vars) = words(&spec("pi"));
    for (name, d) in vars
        .iter()
        .chain([("documentation".to_string(), doc.clone())].iter())
    {
        for banned in [
            "design box",
            "heading window",
            "the box",
            "guarantee covers",
        ] {
            assert!(!d.contains(banned), "PI {name}: '{banned}' in \"{d}\"");
        }
    }
    let desc = |n: &str| vars.iter().find(|(v, _)| v == n).unwrap().1.clone();
    assert!(
        desc("strict_scheduling").contains("below 0.001 m"),
        "{}",
        desc("strict_scheduling")
    );
    assert!(
        desc("rho_theta_c").contains("not scheduled"),
        "{}",
        desc("rho_theta_c")
    );
    assert!(
        desc("out_of_design").contains("singular"),
        "{}",
        desc("out_of_design")
    );
    assert!(!vars.iter().any(|(v, _)| v == "rho_tolerance"));
}

#[test]
fn the_any_heading_designs_speak_of_no_heading_window() {
    for name in common::ANY_HEADING {
        let (doc, vars) = words(&spec(name));
        for (v, d) in vars
            .iter()
            .chain([("documentation".to_string(), doc.clone())].iter())
        {
            for banned in ["window", "radians in theta_c", "nearer end"] {
                assert!(!d.contains(banned), "{name} {v}: '{banned}' in \"{d}\"");
            }
        }
        let desc = |n: &str| vars.iter().find(|(v, _)| v == n).unwrap().1.clone();
        assert!(desc("rho_tolerance").contains("rad/s in omega"));
        assert!(desc("strict_scheduling").contains("(d, omega)"));
        assert!(doc.contains("every heading"));
    }
}

#[test]
fn the_paper_window_designs_name_their_window() {
    for name in ["lpv1", "lpv2"] {
        let (doc, vars) = words(&spec(name));
        let desc = |n: &str| vars.iter().find(|(v, _)| v == n).unwrap().1.clone();
        assert!(desc("strict_scheduling").contains("heading window"));
        assert!(desc("rho_theta_c").contains("heading window"));
        assert!(doc.contains("nearer end of its window"));
        assert!(
            !doc.contains("issue"),
            "no issue numbers in user documentation"
        );
    }
}
