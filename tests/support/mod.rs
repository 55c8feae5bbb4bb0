//! Helpers shared by the integration tests.
#![allow(dead_code)]
use std::path::PathBuf;

/// A fresh, empty directory under the system temp dir, unique per test.
pub fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("gnc-test-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The default scenario, parsed.
pub fn default_scenario() -> sim::scenario::Scenario {
    sim::scenario::parse_toml(sim::scenario::DEFAULT_SCENARIO_TOML, "default").unwrap()
}

/// Reads every message of an MCAP file: (topic, schema name, schema encoding, payload).
pub fn read_mcap(path: &std::path::Path) -> Vec<(String, String, String, serde_json::Value)> {
    let bytes = std::fs::read(path).unwrap();
    mcap::MessageStream::new(&bytes)
        .unwrap()
        .map(|m| {
            let m = m.unwrap();
            let schema = m.channel.schema.as_ref().unwrap();
            (
                m.channel.topic.clone(),
                schema.name.clone(),
                schema.encoding.clone(),
                serde_json::from_slice(&m.data).unwrap(),
            )
        })
        .collect()
}
