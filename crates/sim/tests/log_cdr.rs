//! A CDR MCAP log through the public API: the channels carry `ros2msg` schemas and `cdr`
//! messages whose bytes follow the CDR layout (checked field by field from the CDR rules,
//! not with the writer's serializer), deferred and immediate writes give the same bytes,
//! and a message struct that disagrees with its channel's fields is refused with a clear
//! error instead of writing an undecodable log.
use serde::Serialize;
use sim::log::field_schema::FieldKind;
use sim::log::mcap_log::{ChunkCompression, LogError, McapLog, MessageEncoding};
use std::path::PathBuf;

#[derive(Clone, Copy, Serialize)]
struct Sample {
    t_s: f64,
    flag: bool,
    health: u16,
    q: [f64; 4],
    failed: u8,
    x: f64,
}

const FIELDS: &[(&str, FieldKind)] = &[
    ("t_s", FieldKind::Scalar),
    ("flag", FieldKind::Bool),
    ("health", FieldKind::U16),
    ("q", FieldKind::Quat),
    ("failed", FieldKind::U8),
    ("x", FieldKind::Scalar),
];

fn temp(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sim-log-cdr-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir.join("run.mcap")
}

fn sample(i: u32) -> Sample {
    Sample {
        t_s: f64::from(i) * 0.25,
        flag: i % 2 == 1,
        health: 0x0100 + i as u16,
        q: [1.0, -0.0, f64::NAN, f64::from(i)],
        failed: i as u8,
        x: -1e300,
    }
}

/// The message by hand: header, then each field at the next multiple of its size.
fn by_hand(m: &Sample) -> Vec<u8> {
    let mut b = vec![0x00, 0x01, 0x00, 0x00];
    b.extend_from_slice(&m.t_s.to_le_bytes()); // 0..8
    b.push(u8::from(m.flag)); // 8
    b.push(0); // 9: pad to 10
    b.extend_from_slice(&m.health.to_le_bytes()); // 10..12
    b.extend_from_slice(&[0; 4]); // pad to 16
    for v in m.q {
        b.extend_from_slice(&v.to_le_bytes()); // 16..48
    }
    b.push(m.failed); // 48
    b.extend_from_slice(&[0; 7]); // pad to 56
    b.extend_from_slice(&m.x.to_le_bytes()); // 56..64
    b
}

#[test]
fn cdr_log_has_ros2msg_schemas_and_hand_checked_bytes() {
    for compression in [ChunkCompression::Zstd, ChunkCompression::None] {
        let path = temp(&format!("bytes-{compression:?}"));
        let mut log = McapLog::create_with(&path, MessageEncoding::Cdr, compression).unwrap();
        assert_eq!(log.encoding(), MessageEncoding::Cdr);
        let a = log.add_fields_channel("/a", "gnc.Sample", FIELDS).unwrap();
        let b = log.add_fields_channel("/b", "gnc.Sample", FIELDS).unwrap();
        for i in 0..600 {
            log.write_deferred(a, u64::from(i), &sample(i)).unwrap();
            log.write(b, u64::from(i), &sample(i)).unwrap();
        }
        assert_eq!(log.finish().unwrap(), 1200);

        let bytes = std::fs::read(&path).unwrap();
        let mut n = 0;
        for m in mcap::MessageStream::new(&bytes).unwrap() {
            let m = m.unwrap();
            let schema = m.channel.schema.as_ref().unwrap();
            assert_eq!(m.channel.message_encoding, "cdr");
            assert_eq!(schema.encoding, "ros2msg");
            assert_eq!(schema.name, "gnc/msg/Sample");
            assert_eq!(
                std::str::from_utf8(&schema.data).unwrap(),
                "# gnc.Sample (gnc-sim run log)\nfloat64 t_s\nbool flag\nuint16 health\n\
             float64[4] q\nuint8 failed\nfloat64 x\n"
            );
            let i = m.sequence;
            assert_eq!(m.log_time, u64::from(i));
            assert_eq!(
                &m.data[..],
                &by_hand(&sample(i))[..],
                "{} #{i}",
                m.channel.topic
            );
            n += 1;
        }
        assert_eq!(n, 1200);
        let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
        let want = match compression {
            ChunkCompression::Zstd => "zstd",
            ChunkCompression::None => "",
        };
        assert!(summary.chunk_indexes.iter().all(|c| c.compression == want));
        assert!(!summary.chunk_indexes.is_empty());
        let _ = std::fs::remove_dir_all(path.parent().unwrap());
    }
}

#[test]
fn a_struct_that_disagrees_with_its_fields_is_refused() {
    let path = temp("mismatch");
    let mut log =
        McapLog::create_with(&path, MessageEncoding::Cdr, ChunkCompression::Zstd).unwrap();
    // The list says [f64; 3] where the struct has f64: 16 bytes short.
    let mut wrong = FIELDS.to_vec();
    wrong[5] = ("x", FieldKind::Vec3);
    let ch = log.add_fields_channel("/w", "gnc.Sample", &wrong).unwrap();
    // Deferred writes check their channel's first message on the caller's thread.
    let e = log.write_deferred(ch, 0, &sample(0)).unwrap_err();
    match &e {
        LogError::SchemaMismatch {
            topic,
            expected,
            got,
            ..
        } => {
            assert_eq!(topic, "/w");
            assert_eq!((*expected, *got), (4 + 80, 4 + 64));
        }
        other => panic!("{other}"),
    }
    let text = e.to_string();
    assert!(text.contains("run.mcap") && text.contains("`/w`"), "{text}");
    // Strings have no fixed CDR size: refused on a CDR log; JSON Schemas too.
    let e = log
        .add_fields_channel("/s", "gnc.S", &[("kind", FieldKind::Text)])
        .unwrap_err();
    assert!(e.to_string().contains("log_encoding"), "{e}");
    let e = log
        .add_channel("/j", "J", &serde_json::json!({"type": "object"}))
        .unwrap_err();
    assert!(matches!(e, LogError::Unsupported { .. }), "{e}");
    // Nothing was written.
    assert_eq!(log.finish().unwrap(), 0);
    let _ = std::fs::remove_dir_all(path.parent().unwrap());
}
