//! Golden test: the committed model descriptions equal what the generator writes now.
//! Regenerate with `cargo run --release -- model-descriptions` after an intended change.

use cluster_lpv::{fmu, models};

#[test]
fn committed_plant_description_matches_generator() {
    let info = models::plant::info();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/model-description/TwoRoverPlant.xml");
    let committed = std::fs::read_to_string(path).expect("model-description/TwoRoverPlant.xml is committed");
    let generated = fmu::model_description_xml(info);
    assert!(
        committed == generated,
        "model-description/TwoRoverPlant.xml differs from the generator; run `cargo run --release -- model-descriptions` and review the diff"
    );
}

#[test]
fn guid_follows_content() {
    let info = models::plant::info().clone();
    let mut changed = info.clone();
    changed.guid_salt.push('x');
    assert_ne!(info.guid(), changed.guid());
    assert_eq!(info.guid(), models::plant::info().guid());
    let g = info.guid();
    assert_eq!(g.len(), 38);
    assert!(g.starts_with('{') && g.ends_with('}'));
}

#[test]
fn description_has_what_tools_need() {
    let xml = fmu::model_description_xml(models::plant::info());
    for needle in [
        "fmiVersion=\"2.0\"",
        "<CoSimulation modelIdentifier=\"TwoRoverPlant\"",
        "<DefaultExperiment startTime=\"0\" stopTime=\"25\" stepSize=\"0.001\"/>",
        "<Unit name=\"kg.m2\">",
        "<Unit name=\"rad/s\">",
        "<Category name=\"logStatusError\"",
        "name=\"v_cmd.x1\"",
        "name=\"c.theta_c\"",
        "<Outputs>",
        "<InitialUnknowns>",
    ] {
        assert!(xml.contains(needle), "missing {needle}");
    }
}
