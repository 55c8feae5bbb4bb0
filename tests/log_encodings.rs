//! The two log encodings of a run carry the same messages: the same scenario, logged once
//! as JSON and once as CDR (`simulation.log_encoding`), gives the same topics, schemas'
//! fields, sequence and log times, and values (the CDR decoded by `support::decode_cdr`,
//! written from the CDR rules, not by the writer's serializer).
mod support;
use serde_json::Value;
use sim::log::mcap_log::{ChunkCompression, MessageEncoding};
use sim::scenario::topics::ALL_TOPICS;
use sim::scenario::{RunOptions, Scenario, load_file, run};
use std::path::Path;

fn scenario(name: &str, duration_s: f64, encoding: MessageEncoding) -> Scenario {
    let mut s = load_file(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(name),
    )
    .unwrap();
    s.simulation.duration_s = duration_s;
    s.simulation.log_topics = None;
    s.simulation.log_encoding = encoding;
    s
}

fn logged(
    name: &str,
    duration_s: f64,
    encoding: MessageEncoding,
) -> (Vec<(String, String, String, Value)>, u64) {
    let tag = format!("enc-{name}-{encoding:?}");
    let dir = support::temp_dir(&tag);
    run(
        &scenario(name, duration_s, encoding),
        RunOptions {
            out_dir: Some(dir.clone()),
            ..Default::default()
        },
    )
    .unwrap();
    let path = dir.join("run.mcap");
    let size = std::fs::metadata(&path).unwrap().len();
    let msgs = support::read_mcap(&path);
    let _ = std::fs::remove_dir_all(&dir);
    (msgs, size)
}

/// Equal JSON values; numbers within 2 ulp (serde_json's default float parsing is not
/// always correctly rounded).
fn same(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => match (x.as_f64(), y.as_f64()) {
            (Some(x), Some(y)) => x == y || (x - y).abs() <= 4.5e-16 * x.abs().max(y.abs()),
            _ => false,
        },
        (Value::Array(x), Value::Array(y)) => {
            x.len() == y.len() && x.iter().zip(y).all(|(a, b)| same(a, b))
        }
        (Value::Object(x), Value::Object(y)) => {
            x.len() == y.len() && x.iter().all(|(k, v)| y.get(k).is_some_and(|w| same(v, w)))
        }
        _ => a == b,
    }
}

fn compare(name: &str, duration_s: f64, topics_expected: &[&str]) {
    let (json, json_size) = logged(name, duration_s, MessageEncoding::Json);
    let (cdr, cdr_size) = logged(name, duration_s, MessageEncoding::Cdr);
    assert_eq!(json.len(), cdr.len(), "{name}: message counts");
    assert!(!json.is_empty());
    for t in topics_expected {
        assert!(cdr.iter().any(|m| m.0 == *t), "{name}: topic {t} missing");
    }
    for (j, c) in json.iter().zip(&cdr) {
        assert_eq!(j.0, c.0, "{name}: topic order");
        assert_eq!(j.2, "jsonschema");
        assert_eq!(c.2, "ros2msg");
        // gnc.TruthState ↔ gnc/msg/TruthState
        assert_eq!(c.1, j.1.replacen('.', "/msg/", 1), "{name}: schema names");
        assert!(same(&j.3, &c.3), "{name} {}: {} vs {}", j.0, j.3, c.3);
    }
    println!(
        "{name}: {} messages, JSON {json_size} B, CDR {cdr_size} B",
        json.len()
    );
}

#[test]
fn cmg_thrusters_and_magnetorquers_topics_agree() {
    // Thrusters fire from 700 s; the magnetic drive starts at 820 s.
    let all_but_magnetic: Vec<&str> = ALL_TOPICS
        .iter()
        .copied()
        .filter(|t| *t != "/magnetic/state")
        .collect();
    compare("eo_orbit_raise.toml", 780.0, &all_but_magnetic);
    compare(
        "eo_unloading.toml",
        900.0,
        &["/magnetic/state", "/cmg/state"],
    );
}

#[test]
fn uncompressed_chunks_carry_the_same_messages() {
    let read = |compression| {
        let dir = support::temp_dir(&format!("enc-compression-{compression:?}"));
        let mut s = scenario("eo_unloading.toml", 60.0, MessageEncoding::Cdr);
        s.simulation.log_compression = compression;
        run(
            &s,
            RunOptions {
                out_dir: Some(dir.clone()),
                ..Default::default()
            },
        )
        .unwrap();
        let bytes = std::fs::read(dir.join("run.mcap")).unwrap();
        let chunks: Vec<String> = mcap::Summary::read(&bytes)
            .unwrap()
            .unwrap()
            .chunk_indexes
            .iter()
            .map(|c| c.compression.clone())
            .collect();
        let msgs = support::read_mcap(&dir.join("run.mcap"));
        let _ = std::fs::remove_dir_all(&dir);
        (chunks, msgs)
    };
    let (zc, z) = read(ChunkCompression::Zstd);
    let (nc, n) = read(ChunkCompression::None);
    assert!(!zc.is_empty() && zc.iter().all(|c| c == "zstd"), "{zc:?}");
    assert!(!nc.is_empty() && nc.iter().all(|c| c.is_empty()), "{nc:?}");
    assert_eq!(z, n);
}

#[test]
fn unknown_encoding_is_a_located_error() {
    let toml = sim::scenario::DEFAULT_SCENARIO_TOML
        .replace("[simulation]", "[simulation]\nlog_encoding = \"cbor\"");
    let e = sim::scenario::parse_toml(&toml, "bad.toml")
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("bad.toml") && e.contains("cbor"), "{e}");
    assert!(e.contains("json") && e.contains("cdr"), "{e}");
}
