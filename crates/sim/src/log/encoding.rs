//! The message encoding of a log: JSON (human-readable, described by JSON Schema) or CDR
//! (binary, described by a ROS 2 `.msg` definition, as ROS 2 bags store their messages).
//! Foxglove and the `mcap` tools read both without extensions.
use serde::{Deserialize, Serialize};

use super::field_schema::CDR_HEADER_LE;

/// How the messages of a log are encoded (`simulation.log_encoding`: `"json"`, `"cdr"`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum MessageEncoding {
    /// `json` messages, `jsonschema` schemas. Non-finite numbers are written as `null`.
    #[default]
    Json,
    /// `cdr` messages (plain CDR, little endian, after the 4-byte encapsulation header),
    /// `ros2msg` schemas. Numbers are written bit for bit, NaN included.
    Cdr,
}

/// A message that could not be encoded.
#[derive(Debug, thiserror::Error)]
pub enum EncodeError {
    #[error("JSON: {0}")]
    Json(#[from] serde_json::Error),
    #[error("CDR: {0}")]
    Cdr(#[from] cdr_encoding::Error),
}

impl MessageEncoding {
    /// The MCAP `message_encoding` of the channels.
    pub fn message_encoding(self) -> &'static str {
        match self {
            MessageEncoding::Json => "json",
            MessageEncoding::Cdr => "cdr",
        }
    }

    /// The MCAP schema `encoding` of the channels.
    pub fn schema_encoding(self) -> &'static str {
        match self {
            MessageEncoding::Json => "jsonschema",
            MessageEncoding::Cdr => "ros2msg",
        }
    }

    /// Appends the encoding of `msg` to `buf`. On error `buf` may hold part of it.
    pub fn encode<T: Serialize>(self, buf: &mut Vec<u8>, msg: &T) -> Result<(), EncodeError> {
        match self {
            MessageEncoding::Json => serde_json::to_writer(&mut *buf, msg)?,
            MessageEncoding::Cdr => {
                buf.extend_from_slice(&CDR_HEADER_LE);
                // The serializer counts alignment from where it starts: after the header.
                cdr_encoding::to_writer::<_, byteorder::LittleEndian, _>(&mut *buf, msg)?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Serialize)]
    struct Mixed {
        t_s: f64,
        flag: bool,
        n: u16,
        v: [f64; 3],
        k: u8,
        x: f64,
    }

    /// The CDR bytes against a layout written out by hand from the CDR rules (OMG CDR 1
    /// §9.3: primitives aligned to their size from the start of the payload, fixed
    /// arrays without a length, bool one byte).
    #[test]
    fn cdr_bytes_by_hand() {
        let m = Mixed {
            t_s: 1.5,
            flag: true,
            n: 0x0102,
            v: [f64::NAN, -0.0, 2.0],
            k: 7,
            x: 1e300,
        };
        let mut buf = vec![0xAA];
        MessageEncoding::Cdr.encode(&mut buf, &m).unwrap();
        let mut want = vec![0xAA, 0x00, 0x01, 0x00, 0x00];
        want.extend_from_slice(&1.5f64.to_le_bytes()); // 0..8
        want.push(1); // 8
        want.push(0); // pad to 10
        want.extend_from_slice(&0x0102u16.to_le_bytes()); // 10..12
        want.extend_from_slice(&[0; 4]); // pad to 16
        for x in [f64::NAN, -0.0, 2.0] {
            want.extend_from_slice(&x.to_le_bytes()); // 16..40
        }
        want.push(7); // 40
        want.extend_from_slice(&[0; 7]); // pad to 48
        want.extend_from_slice(&1e300f64.to_le_bytes()); // 48..56
        assert_eq!(buf, want);
    }

    #[test]
    fn json_and_names() {
        let mut buf = Vec::new();
        MessageEncoding::Json
            .encode(&mut buf, &[1.0, f64::NAN])
            .unwrap();
        assert_eq!(buf, b"[1.0,null]");
        assert_eq!(MessageEncoding::Json.message_encoding(), "json");
        assert_eq!(MessageEncoding::Json.schema_encoding(), "jsonschema");
        assert_eq!(MessageEncoding::Cdr.message_encoding(), "cdr");
        assert_eq!(MessageEncoding::Cdr.schema_encoding(), "ros2msg");
    }
}
