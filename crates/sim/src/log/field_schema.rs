//! The schema of a flat log message, from one list of `(field name, kind)`: as a JSON Schema
//! (for JSON messages) and as a ROS 2 `.msg` definition with its CDR layout (for CDR
//! messages). Both are generated from the same list, so the two encodings of a topic
//! always describe the same fields in the same order.
use serde_json::{Map, Value, json};

/// The type of one message field, as the message struct declares it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FieldKind {
    /// `f64`
    Scalar,
    /// `[f64; 3]`
    Vec3,
    /// `[f64; 4]`, a quaternion, scalar first.
    Quat,
    /// `[f64; N]`
    Array(usize),
    /// `u8`
    U8,
    /// `u16`
    U16,
    /// `u32`
    U32,
    /// `u64`
    U64,
    /// `bool`
    Bool,
    /// `String` / `&str` (JSON logs only: see [`cdr_fixed_len`]).
    Text,
}

impl FieldKind {
    /// The ROS 2 `.msg` type of the field.
    pub fn ros2_type(self) -> String {
        match self {
            FieldKind::Scalar => "float64".into(),
            FieldKind::Vec3 => "float64[3]".into(),
            FieldKind::Quat => "float64[4]".into(),
            FieldKind::Array(n) => format!("float64[{n}]"),
            FieldKind::U8 => "uint8".into(),
            FieldKind::U16 => "uint16".into(),
            FieldKind::U32 => "uint32".into(),
            FieldKind::U64 => "uint64".into(),
            FieldKind::Bool => "bool".into(),
            FieldKind::Text => "string".into(),
        }
    }

    /// `(alignment, size)` in bytes of the field in plain CDR (OMG CDR 1, as ROS 2 writes
    /// it: each primitive aligned to its own size, fixed arrays without a length); `None`
    /// for a string, whose size depends on the value.
    pub fn cdr_align_size(self) -> Option<(usize, usize)> {
        match self {
            FieldKind::Scalar => Some((8, 8)),
            FieldKind::Vec3 => Some((8, 24)),
            FieldKind::Quat => Some((8, 32)),
            FieldKind::Array(n) => Some((8, 8 * n)),
            FieldKind::U8 | FieldKind::Bool => Some((1, 1)),
            FieldKind::U16 => Some((2, 2)),
            FieldKind::U32 => Some((4, 4)),
            FieldKind::U64 => Some((8, 8)),
            FieldKind::Text => None,
        }
    }
}

/// Bytes of the CDR encapsulation header that starts every CDR message (`00 01 00 00`:
/// plain CDR, little endian). Alignment counts from the byte after it.
pub const CDR_HEADER_LE: [u8; 4] = [0x00, 0x01, 0x00, 0x00];

/// The length in bytes of every CDR message with these fields (header included), or `None`
/// if a field has no fixed size (a string).
pub fn cdr_fixed_len(fields: &[(&str, FieldKind)]) -> Option<usize> {
    let mut offset = 0usize;
    for &(_, kind) in fields {
        let (align, size) = kind.cdr_align_size()?;
        offset = offset.next_multiple_of(align) + size;
    }
    Some(CDR_HEADER_LE.len() + offset)
}

/// The ROS 2 `.msg` definition of a message with these fields (MCAP schema encoding
/// `ros2msg`), one `type name` line per field after a comment naming `title`.
pub fn ros2msg_for_fields(title: &str, fields: &[(&str, FieldKind)]) -> String {
    let mut s = format!("# {title} (gnc-sim run log)\n");
    for &(name, kind) in fields {
        s.push_str(&kind.ros2_type());
        s.push(' ');
        s.push_str(name);
        s.push('\n');
    }
    s
}

/// The ROS-style schema name of `title` for a `ros2msg` channel: `gnc.TruthState` →
/// `gnc/msg/TruthState` (a name without a package gets `gnc`).
pub fn ros2msg_schema_name(title: &str) -> String {
    match title.split_once('.') {
        Some((pkg, name)) => format!("{pkg}/msg/{name}"),
        None => format!("gnc/msg/{title}"),
    }
}

fn number_array(n: usize) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("type".into(), json!("array"));
    m.insert("items".into(), json!({ "type": "number" }));
    m.insert("minItems".into(), json!(n));
    m.insert("maxItems".into(), json!(n));
    m
}

/// A draft-07 JSON Schema for a flat JSON object with the given fields (all required), for
/// message structs made of `f64`, `[f64; N]`, integers, `bool` and strings.
pub fn json_schema_for_f64_fields(title: &str, fields: &[(&str, FieldKind)]) -> Value {
    let mut properties = Map::new();
    for &(name, kind) in fields {
        let prop = match kind {
            FieldKind::Scalar => json!({ "type": "number" }),
            FieldKind::Vec3 => Value::Object(number_array(3)),
            FieldKind::Quat => {
                let mut m = number_array(4);
                m.insert(
                    "description".into(),
                    json!("quaternion, scalar first (q0, q1, q2, q3)"),
                );
                Value::Object(m)
            }
            FieldKind::Array(n) => Value::Object(number_array(n)),
            FieldKind::U8 | FieldKind::U16 | FieldKind::U32 | FieldKind::U64 => {
                json!({ "type": "integer" })
            }
            FieldKind::Bool => json!({ "type": "boolean" }),
            FieldKind::Text => json!({ "type": "string" }),
        };
        properties.insert(name.to_owned(), prop);
    }
    let required: Vec<Value> = fields.iter().map(|&(name, _)| json!(name)).collect();
    json!({
        "$schema": "http://json-schema.org/draft-07/schema#",
        "title": title,
        "type": "object",
        "properties": properties,
        "required": required,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schema_shape() {
        let s = json_schema_for_f64_fields(
            "T",
            &[
                ("x", FieldKind::Scalar),
                ("v", FieldKind::Vec3),
                ("q", FieldKind::Quat),
                ("m", FieldKind::Array(9)),
                ("n", FieldKind::U32),
                ("b", FieldKind::Bool),
                ("s", FieldKind::Text),
            ],
        );
        assert_eq!(s["$schema"], "http://json-schema.org/draft-07/schema#");
        assert_eq!(s["title"], "T");
        assert_eq!(s["type"], "object");
        let p = &s["properties"];
        assert_eq!(p["x"], json!({ "type": "number" }));
        assert_eq!(
            p["v"],
            json!({ "type": "array", "items": { "type": "number" }, "minItems": 3, "maxItems": 3 })
        );
        assert_eq!(p["q"]["minItems"], 4);
        assert_eq!(p["q"]["maxItems"], 4);
        assert_eq!(p["m"]["maxItems"], 9);
        assert_eq!(p["n"], json!({ "type": "integer" }));
        assert_eq!(p["b"], json!({ "type": "boolean" }));
        assert_eq!(p["s"], json!({ "type": "string" }));
        assert_eq!(s["required"], json!(["x", "v", "q", "m", "n", "b", "s"]));
    }

    #[test]
    fn ros2msg_lines_and_names() {
        let m = ros2msg_for_fields(
            "gnc.T",
            &[
                ("t_s", FieldKind::Scalar),
                ("q", FieldKind::Quat),
                ("m", FieldKind::Array(9)),
                ("k", FieldKind::U16),
                ("ok", FieldKind::Bool),
            ],
        );
        assert_eq!(
            m,
            "# gnc.T (gnc-sim run log)\nfloat64 t_s\nfloat64[4] q\nfloat64[9] m\nuint16 k\nbool ok\n"
        );
        assert_eq!(ros2msg_schema_name("gnc.TruthState"), "gnc/msg/TruthState");
        assert_eq!(ros2msg_schema_name("State"), "gnc/msg/State");
    }

    /// The layout rule against hand-counted CDR: a `u8` then an `f64` pads 7 bytes; a
    /// `u16` after a `bool` pads 1; the 4-byte header is not part of the alignment.
    #[test]
    fn cdr_lengths_by_hand() {
        use FieldKind::*;
        assert_eq!(cdr_fixed_len(&[("a", Scalar)]), Some(4 + 8));
        assert_eq!(
            cdr_fixed_len(&[("a", U8), ("b", Scalar)]),
            Some(4 + 1 + 7 + 8)
        );
        assert_eq!(
            cdr_fixed_len(&[("a", Bool), ("b", U16)]),
            Some(4 + 1 + 1 + 2)
        );
        assert_eq!(
            cdr_fixed_len(&[("a", Scalar), ("b", U8), ("c", U8), ("d", U32), ("e", Vec3)]),
            Some(4 + 8 + 1 + 1 + 2 + 4 + 24)
        );
        assert_eq!(cdr_fixed_len(&[("a", Scalar), ("s", Text)]), None);
    }
}
