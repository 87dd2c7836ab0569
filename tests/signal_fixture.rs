//! The Rust scenario reader gives the values and events of the shared signal fixture
//! (`tests/fixtures/signals.toml`, written by hand from the documented definitions; the Python
//! reader is held to the same file).

use cluster_lpv::cosim::Scenario;

#[test]
fn every_signal_kind_gives_the_fixture_values() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/signals.toml");
    let doc: toml::Table = std::fs::read_to_string(path).unwrap().parse().unwrap();
    let cases = doc["case"].as_array().unwrap();
    assert!(cases.len() >= 8);
    for case in cases {
        let name = case["name"].as_str().unwrap();
        // the signal as a scenario file would hold it
        let mut sc = toml::Table::new();
        sc.insert("name".into(), "fixture".into());
        sc.insert("stop_time".into(), 1.0.into());
        let mut signals = toml::Table::new();
        signals.insert("x".into(), case["signal"].clone());
        sc.insert("signals".into(), toml::Value::Table(signals));
        let sc = Scenario::parse(&toml::to_string(&sc).unwrap())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let sig = &sc.signals["x"];
        let f = |k: &str| -> Vec<f64> {
            case[k]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_float().or(v.as_integer().map(|i| i as f64)).unwrap())
                .collect()
        };
        for (t, want) in f("times").into_iter().zip(f("values")) {
            assert_eq!(sig.at(t), want, "{name} at t = {t}");
        }
        assert_eq!(sig.events(), f("events"), "{name}: events");
    }
}
