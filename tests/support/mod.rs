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
/// JSON messages are parsed; CDR messages are decoded by their `ros2msg` schema
/// ([`decode_cdr`]) into the same JSON shape (NaN as `null`, as the JSON log writes it).
pub fn read_mcap(path: &std::path::Path) -> Vec<(String, String, String, serde_json::Value)> {
    let bytes = std::fs::read(path).unwrap();
    mcap::MessageStream::new(&bytes)
        .unwrap()
        .map(|m| {
            let m = m.unwrap();
            let schema = m.channel.schema.as_ref().unwrap();
            let payload = match m.channel.message_encoding.as_str() {
                "json" => serde_json::from_slice(&m.data).unwrap(),
                "cdr" => {
                    assert_eq!(schema.encoding, "ros2msg");
                    decode_cdr(std::str::from_utf8(&schema.data).unwrap(), &m.data)
                }
                other => panic!("unexpected message encoding {other}"),
            };
            (
                m.channel.topic.clone(),
                schema.name.clone(),
                schema.encoding.clone(),
                payload,
            )
        })
        .collect()
}

/// Decodes a little-endian plain-CDR message of a flat ROS 2 `.msg` schema (`type name` or
/// `type[N] name` lines of float64, uint8/16/32/64 and bool; `#` comments) into a JSON
/// object, written from the CDR rules independently of the writer: the 4-byte header
/// `00 01 00 00`, then each primitive aligned to its size from the end of the header.
/// Panics unless the message is consumed exactly.
pub fn decode_cdr(schema: &str, data: &[u8]) -> serde_json::Value {
    use serde_json::Value;
    assert_eq!(&data[..4], &[0, 1, 0, 0], "CDR little-endian header");
    let p = &data[4..];
    let mut off = 0usize;
    let mut obj = serde_json::Map::new();
    for line in schema.lines() {
        let line = line.split('#').next().unwrap().trim();
        if line.is_empty() {
            continue;
        }
        let (ty, name) = line.split_once(' ').unwrap();
        let (base, count) = match ty.split_once('[') {
            Some((b, n)) => (b, Some(n.trim_end_matches(']').parse::<usize>().unwrap())),
            None => (ty, None),
        };
        let size = match base {
            "float64" | "uint64" => 8,
            "uint32" => 4,
            "uint16" => 2,
            "uint8" | "bool" => 1,
            other => panic!("type {other} not in the run logs"),
        };
        let mut read = || -> Value {
            off = off.next_multiple_of(size);
            let b = &p[off..off + size];
            off += size;
            let mut w = [0u8; 8];
            w[..size].copy_from_slice(b);
            let u = u64::from_le_bytes(w);
            match base {
                "float64" => Value::from(f64::from_bits(u)),
                "bool" => {
                    assert!(u <= 1, "bool byte {u}");
                    Value::Bool(u == 1)
                }
                _ => Value::from(u),
            }
        };
        let v = match count {
            Some(n) => Value::Array((0..n).map(|_| read()).collect()),
            None => read(),
        };
        obj.insert(name.trim().to_owned(), v);
    }
    assert_eq!(off, p.len(), "CDR message not consumed exactly");
    Value::Object(obj)
}
