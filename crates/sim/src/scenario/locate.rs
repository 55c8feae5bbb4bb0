//! Source positions of scenario fields, for error messages that point into the TOML file.
//!
//! [`locate_key`] parses the document with the `toml` crate's span-preserving parser
//! ([`toml::de::DeTable::parse_recoverable`]) and walks a dotted field path such as
//! `control.tau1_s`, `spacecraft.inertia_kg_m2[1][2]` or `thrusters[0].name` down the tree.
//! `[table]` headers, `[[array.of.tables]]`, dotted keys (`a.b.c = 1`) and inline tables
//! (`a = { b = 1 }`) all end up in the same tree, so the path does not depend on how the file
//! spells a table.

use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// A position in a text: 1-based line, 1-based column counted in characters (a tab is one
/// column).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SourcePos {
    pub line: usize,
    pub column: usize,
}

impl std::fmt::Display for SourcePos {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}", self.line, self.column)
    }
}

/// The line and column of byte `byte_offset` in `text`. An offset past the end is taken as
/// the end of the text; one inside a multi-byte character as the start of that character.
pub fn line_col_of_offset(text: &str, byte_offset: usize) -> SourcePos {
    let mut offset = byte_offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    SourcePos {
        line: before.bytes().filter(|&b| b == b'\n').count() + 1,
        column: before[line_start..].chars().count() + 1,
    }
}

/// Where the field at `dotted_path` is written in `toml_text`.
///
/// A path is keys separated by `.`, each optionally followed by array indices `[i]`; a key
/// may be double-quoted (`servers."eu.west".port`, no escapes). Keys resolve to the position
/// of the key (for a table, of its name in its `[header]`, or, for a table that only exists
/// implicitly, in the first header or dotted key that implies it; for an array of tables, in
/// its first `[[header]]`); indices resolve to the position of that element (for an array of
/// tables, the start of that element's `[[header]]`).
///
/// Returns `None` when a key of the path is not in the document, or the path is malformed.
/// An index that cannot be resolved (out of range, or the value is not an array) gives the
/// position of what was resolved before it, normally the array's key, ignoring the rest of
/// the path. The document may have syntax errors elsewhere: the parse is best-effort.
pub fn locate_key(toml_text: &str, dotted_path: &str) -> Option<SourcePos> {
    let segments = parse_path(dotted_path)?;
    let (root, _errors) = DeTable::parse_recoverable(toml_text);
    let mut table: Option<&DeTable<'_>> = Some(root.get_ref());
    let mut value: Option<&Spanned<DeValue<'_>>> = None;
    let mut pos: Option<usize> = None;
    for seg in segments {
        match seg {
            Segment::Key(name) => {
                let (k, v) = table?.get_key_value(name)?;
                pos = Some(k.span().start);
                value = Some(v);
            }
            Segment::Index(i) => {
                let Some(elem) = value
                    .and_then(|v| v.get_ref().as_array())
                    .and_then(|a| a.get(i))
                else {
                    break;
                };
                pos = Some(elem.span().start);
                value = Some(elem);
            }
        }
        table = value.and_then(|v| v.get_ref().as_table());
    }
    pos.map(|p| line_col_of_offset(toml_text, p))
}

#[derive(Debug, PartialEq)]
enum Segment<'p> {
    Key(&'p str),
    Index(usize),
}

/// `a.b[1][2]."c.d"` → `[Key(a), Key(b), Index(1), Index(2), Key(c.d)]`; `None` if malformed.
fn parse_path(path: &str) -> Option<Vec<Segment<'_>>> {
    let mut out = Vec::new();
    let mut rest = path.trim();
    loop {
        // A key: quoted, or bare up to `.`, `[` or the end.
        let key;
        if let Some(quoted) = rest.strip_prefix('"') {
            let end = quoted.find('"')?;
            key = &quoted[..end];
            rest = &quoted[end + 1..];
        } else {
            let end = rest.find(['.', '[', ']', '"']).unwrap_or(rest.len());
            key = rest[..end].trim();
            if key.is_empty() || key.contains(char::is_whitespace) {
                return None;
            }
            rest = &rest[end..];
        }
        out.push(Segment::Key(key));
        // Any number of indices.
        while let Some(inner) = rest.strip_prefix('[') {
            let end = inner.find(']')?;
            out.push(Segment::Index(inner[..end].trim().parse().ok()?));
            rest = &inner[end + 1..];
        }
        if rest.is_empty() {
            return Some(out);
        }
        rest = rest.strip_prefix('.')?;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pos(line: usize, column: usize) -> Option<SourcePos> {
        Some(SourcePos { line, column })
    }

    const DOC: &str = r#"# a scenario
name = "eo-hold"
duration_s = 600.0

[control]
tau1_s = 0.5
k_per_s2 = [0.25, 0.5,
            0.75]
gains = { kp = 1.0, kd = { x = 2.0 } }

[spacecraft.body]
inertia_kg_m2 = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]]

[spacecraft]
mass_kg = 4.0

[orbit]
elements.a_m = 7.0e6
elements.e = 0.001
"servers.eu".port = 80

[[thrusters]]
name = "a"

[[thrusters]]
name = "b"
pos_m.x = 3.0
"#;

    #[test]
    fn line_col_basics() {
        let t = "ab\ncd\n\nef";
        assert_eq!(line_col_of_offset(t, 0), SourcePos { line: 1, column: 1 });
        assert_eq!(line_col_of_offset(t, 1), SourcePos { line: 1, column: 2 });
        // The newline itself is the end of its line.
        assert_eq!(line_col_of_offset(t, 2), SourcePos { line: 1, column: 3 });
        assert_eq!(line_col_of_offset(t, 3), SourcePos { line: 2, column: 1 });
        assert_eq!(line_col_of_offset(t, 6), SourcePos { line: 3, column: 1 });
        assert_eq!(line_col_of_offset(t, 8), SourcePos { line: 4, column: 2 });
        // Past the end clamps to the end.
        assert_eq!(line_col_of_offset(t, 100), SourcePos { line: 4, column: 3 });
        assert_eq!(line_col_of_offset("", 5), SourcePos { line: 1, column: 1 });
    }

    #[test]
    fn line_col_counts_characters_and_handles_crlf() {
        // "λ" and "ω" are two bytes each.
        let t = "λ = 1\r\nω = 2";
        let w = t.find('ω').unwrap();
        assert_eq!(line_col_of_offset(t, w), SourcePos { line: 2, column: 1 });
        assert_eq!(
            line_col_of_offset(t, w + 2),
            SourcePos { line: 2, column: 2 }
        );
        // Inside a character: the start of that character.
        assert_eq!(line_col_of_offset(t, 1), SourcePos { line: 1, column: 1 });
        assert_eq!(line_col_of_offset(t, 2), SourcePos { line: 1, column: 2 });
        assert_eq!(SourcePos { line: 3, column: 7 }.to_string(), "3:7");
    }

    #[test]
    fn top_level_and_section_keys() {
        assert_eq!(locate_key(DOC, "name"), pos(2, 1));
        assert_eq!(locate_key(DOC, "duration_s"), pos(3, 1));
        assert_eq!(locate_key(DOC, "control"), pos(5, 2));
        assert_eq!(locate_key(DOC, "control.tau1_s"), pos(6, 1));
        assert_eq!(locate_key(DOC, " control . tau1_s "), pos(6, 1));
    }

    #[test]
    fn arrays() {
        assert_eq!(locate_key(DOC, "control.k_per_s2"), pos(7, 1));
        assert_eq!(locate_key(DOC, "control.k_per_s2[0]"), pos(7, 13));
        assert_eq!(locate_key(DOC, "control.k_per_s2[1]"), pos(7, 19));
        // An element on a continuation line.
        assert_eq!(locate_key(DOC, "control.k_per_s2[2]"), pos(8, 13));
        // Out of range, or not an array: the key.
        assert_eq!(locate_key(DOC, "control.k_per_s2[3]"), pos(7, 1));
        assert_eq!(locate_key(DOC, "control.tau1_s[0]"), pos(6, 1));
        // Nested arrays.
        let m = "spacecraft.body.inertia_kg_m2";
        assert_eq!(locate_key(DOC, m), pos(12, 1));
        assert_eq!(locate_key(DOC, &format!("{m}[1]")), pos(12, 35));
        assert_eq!(locate_key(DOC, &format!("{m}[1][1]")), pos(12, 41));
        assert_eq!(locate_key(DOC, &format!("{m}[1][7]")), pos(12, 35));
    }

    #[test]
    fn nested_tables_dotted_keys_and_inline_tables() {
        // `spacecraft` is implicitly created by `[spacecraft.body]`, then defined by
        // `[spacecraft]`; toml reports the explicit header.
        assert_eq!(locate_key(DOC, "spacecraft"), pos(14, 2));
        assert_eq!(locate_key(DOC, "spacecraft.body"), pos(11, 13));
        assert_eq!(locate_key(DOC, "spacecraft.mass_kg"), pos(15, 1));
        // Dotted keys.
        assert_eq!(locate_key(DOC, "orbit.elements"), pos(18, 1));
        assert_eq!(locate_key(DOC, "orbit.elements.a_m"), pos(18, 10));
        assert_eq!(locate_key(DOC, "orbit.elements.e"), pos(19, 10));
        // Quoted key containing a dot.
        assert_eq!(locate_key(DOC, r#"orbit."servers.eu".port"#), pos(20, 14));
        // Inline tables.
        assert_eq!(locate_key(DOC, "control.gains"), pos(9, 1));
        assert_eq!(locate_key(DOC, "control.gains.kp"), pos(9, 11));
        assert_eq!(locate_key(DOC, "control.gains.kd.x"), pos(9, 28));
    }

    #[test]
    fn arrays_of_tables() {
        assert_eq!(locate_key(DOC, "thrusters"), pos(22, 3));
        assert_eq!(locate_key(DOC, "thrusters[0]"), pos(22, 1));
        assert_eq!(locate_key(DOC, "thrusters[1]"), pos(25, 1));
        assert_eq!(locate_key(DOC, "thrusters[0].name"), pos(23, 1));
        assert_eq!(locate_key(DOC, "thrusters[1].name"), pos(26, 1));
        assert_eq!(locate_key(DOC, "thrusters[1].pos_m.x"), pos(27, 7));
        // Element out of range: the array's key, whatever follows.
        assert_eq!(locate_key(DOC, "thrusters[2].name"), pos(22, 3));
    }

    #[test]
    fn missing_keys_and_bad_paths() {
        assert_eq!(locate_key(DOC, "nope"), None);
        assert_eq!(locate_key(DOC, "control.nope"), None);
        assert_eq!(locate_key(DOC, "nope.tau1_s"), None);
        // A path through a value that is not a table.
        assert_eq!(locate_key(DOC, "control.tau1_s.x"), None);
        assert_eq!(locate_key(DOC, "thrusters[0].nope"), None);
        // Keys are case-sensitive.
        assert_eq!(locate_key(DOC, "Control.tau1_s"), None);
        for bad in [
            "", ".", "control.", ".control", "a..b", "a[", "a[x]", "a[-1]", "a]", "a\"b", "a b",
        ] {
            assert_eq!(parse_path(bad), None, "{bad:?}");
            assert_eq!(locate_key(DOC, bad), None, "{bad:?}");
        }
        assert_eq!(locate_key("", "name"), None);
    }

    #[test]
    fn path_syntax() {
        use Segment::{Index, Key};
        assert_eq!(parse_path("a").unwrap(), [Key("a")]);
        assert_eq!(
            parse_path("a.b[1][2].c").unwrap(),
            [Key("a"), Key("b"), Index(1), Index(2), Key("c")]
        );
        assert_eq!(
            parse_path(r#"a."b.c"[0]"#).unwrap(),
            [Key("a"), Key("b.c"), Index(0)]
        );
    }

    #[test]
    fn tolerates_errors_elsewhere_in_the_file() {
        let t = "[control]\ntau1_s = 0.5\n[broken\nx = 1\n";
        assert!(toml::de::DeTable::parse(t).is_err());
        assert_eq!(locate_key(t, "control.tau1_s"), pos(2, 1));
    }
}
