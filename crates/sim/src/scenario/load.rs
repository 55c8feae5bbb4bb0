//! Loading a scenario: parse (TOML file or JSON document), then validate, with errors
//! that name the source, line, column, field and allowed range.
use super::locate::{SourcePos, line_col_of_offset, locate_key};
use super::schema::Scenario;
use super::validate::validate;
use std::fmt;
use std::path::Path;

/// A scenario that does not parse or is out of range.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioError {
    /// File path, or a label such as `<dict>` for documents from Python.
    pub source_name: String,
    /// Position of the offending text, when known.
    pub pos: Option<SourcePos>,
    /// Dotted field path (empty for syntax errors).
    pub field: String,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.source_name)?;
        if let Some(p) = &self.pos {
            write!(f, ":{}:{}", p.line, p.column)?;
        }
        if self.field.is_empty() {
            write!(f, ": {}", self.message)
        } else {
            write!(f, ": field `{}`: {}", self.field, self.message)
        }
    }
}

impl std::error::Error for ScenarioError {}

/// Parses and validates TOML text; `source_name` labels errors (usually the path).
pub fn parse_toml(text: &str, source_name: &str) -> Result<Scenario, ScenarioError> {
    let scenario: Scenario = toml::from_str(text).map_err(|e| ScenarioError {
        source_name: source_name.to_string(),
        pos: e.span().map(|s| line_col_of_offset(text, s.start)),
        field: String::new(),
        message: e.message().trim().to_string(),
    })?;
    validate(&scenario).map_err(|inv| ScenarioError {
        source_name: source_name.to_string(),
        pos: locate_key(text, &inv.field),
        message: format!(
            "value {} is out of range (allowed: {})",
            inv.value, inv.allowed
        ),
        field: inv.field,
    })?;
    Ok(scenario)
}

/// Parses and validates a JSON document (the Python `dict` route).
pub fn parse_json(text: &str, source_name: &str) -> Result<Scenario, ScenarioError> {
    let scenario: Scenario = serde_json::from_str(text).map_err(|e| ScenarioError {
        source_name: source_name.to_string(),
        pos: Some(SourcePos {
            line: e.line(),
            column: e.column(),
        }),
        field: String::new(),
        message: e.to_string(),
    })?;
    validate(&scenario).map_err(|inv| ScenarioError {
        source_name: source_name.to_string(),
        pos: None,
        message: format!(
            "value {} is out of range (allowed: {})",
            inv.value, inv.allowed
        ),
        field: inv.field,
    })?;
    Ok(scenario)
}

/// Reads and validates a TOML scenario file.
pub fn load_file(path: &Path) -> Result<Scenario, ScenarioError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| ScenarioError {
        source_name: name.clone(),
        pos: None,
        field: String::new(),
        message: format!("cannot read the file: {e}"),
    })?;
    parse_toml(&text, &name)
}
