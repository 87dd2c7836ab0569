//! Golden test: the committed model descriptions (FMI 2.0 in model-description/, FMI 3.0 in
//! model-description/fmi3/) equal what the generator writes now.
//! Regenerate with `cargo run --release -- model-descriptions` after an intended change.

mod common;

use cluster_lpv::{fmu, models};

#[test]
fn committed_plant_descriptions_match_generator() {
    // the paper's plant and the formation plants (three rovers; two differential-drive rovers)
    for info in [
        models::plant::info(),
        models::plant::three_info(),
        models::plant::two_drive_info(),
    ] {
        let id = &info.model_identifier;
        let root = concat!(env!("CARGO_MANIFEST_DIR"), "/model-description");
        let path = format!("{root}/{id}.xml");
        let committed =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path} is committed: {e}"));
        assert!(
            committed == fmu::model_description_xml(info),
            "{path} differs from the generator; run `cargo run --release -- model-descriptions` and review the diff"
        );
        let path3 = format!("{root}/fmi3/{id}.xml");
        let committed3 =
            std::fs::read_to_string(&path3).unwrap_or_else(|e| panic!("{path3} is committed: {e}"));
        assert!(
            committed3 == fmu::model_description_xml3(info),
            "{path3} differs from the generator; run `cargo run --release -- model-descriptions` and review the diff"
        );
    }
}

/// Every preset controller artifact committed under controllers/ has its description committed.
#[test]
fn committed_controller_descriptions_match_generator() {
    let root = env!("CARGO_MANIFEST_DIR");
    let mut n = 0;
    for name in common::PRESETS.iter().chain(&common::THREE_ROVER_PRESETS) {
        let a = format!("{root}/controllers/{name}.controller.json");
        let text = std::fs::read_to_string(&a).unwrap_or_else(|e| panic!("{a}: {e}"));
        let spec = models::controller::ControllerSpec::from_artifact_text(&text)
            .expect("preset artifact loads");
        let id = &spec.info.model_identifier;
        assert_eq!(
            id,
            &format!(
                "ClusterLpv_{}",
                name.to_uppercase()
                    .replace("-ANY-HEADING", "_any_heading")
                    .replace("-LIMITED", "_limited")
            )
        );
        let path = format!("{root}/model-description/{id}.xml");
        let committed =
            std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("{path} is committed"));
        assert!(
            committed == fmu::model_description_xml(&spec.info),
            "{path} differs from the generator; run `cargo run --release -- model-descriptions` and review the diff"
        );
        let path3 = format!("{root}/model-description/fmi3/{id}.xml");
        let committed3 =
            std::fs::read_to_string(&path3).unwrap_or_else(|_| panic!("{path3} is committed"));
        assert!(
            committed3 == fmu::model_description_xml3(&spec.info),
            "{path3} differs from the generator; run `cargo run --release -- model-descriptions` and review the diff"
        );
        n += 1;
    }
    assert_eq!(n, common::PRESETS.len() + common::THREE_ROVER_PRESETS.len());
}

#[test]
fn controller_guid_follows_the_artifact_bytes() {
    let root = env!("CARGO_MANIFEST_DIR");
    let text = std::fs::read_to_string(format!("{root}/controllers/lpv1.controller.json")).unwrap();
    let a = models::controller::ControllerSpec::from_artifact_text(&text).unwrap();
    // Same content, reformatted: a different artifact file, so a different GUID.
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let compact = serde_json::to_string(&v).unwrap();
    let b = models::controller::ControllerSpec::from_artifact_text(&compact).unwrap();
    assert_ne!(a.info.guid(), b.info.guid());
    assert_eq!(
        a.info.guid(),
        models::controller::ControllerSpec::from_artifact_text(&text)
            .unwrap()
            .info
            .guid()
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

/// The reference FMUs of the shipped scenarios have their descriptions committed.
#[test]
fn committed_reference_descriptions_match_generator() {
    let root = env!("CARGO_MANIFEST_DIR");
    for (name, text) in cluster_lpv::cosim::scenario::SHIPPED {
        let spec = models::reference::ReferenceSpec::from_scenario_text(text).unwrap();
        assert_eq!(spec.info.model_identifier, format!("Reference_{name}"));
        let path = format!("{root}/model-description/Reference_{name}.xml");
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        assert!(
            committed == fmu::model_description_xml(&spec.info),
            "{path} differs from the generator; run `cargo run --release -- model-descriptions` and review the diff"
        );
        let path3 = format!("{root}/model-description/fmi3/Reference_{name}.xml");
        let committed3 = std::fs::read_to_string(&path3).unwrap_or_else(|e| panic!("{path3}: {e}"));
        assert!(
            committed3 == fmu::model_description_xml3(&spec.info),
            "{path3} differs from the generator; run `cargo run --release -- model-descriptions` and review the diff"
        );
    }
}

/// The tests' preset list is the committed controllers/ folder: a new artifact there is checked
/// everywhere the list is used, or this fails.
#[test]
fn the_preset_list_is_the_controllers_folder() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/controllers");
    let mut on_disk: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| {
            let n = e.unwrap().file_name().into_string().unwrap();
            n.strip_suffix(".controller.json").map(str::to_string)
        })
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = common::PRESETS
        .iter()
        .chain(&common::THREE_ROVER_PRESETS)
        .map(|s| s.to_string())
        .collect();
    listed.sort();
    assert_eq!(
        listed, on_disk,
        "tests/common/mod.rs PRESETS differs from controllers/"
    );
}
