//! Scenarios: the TOML schema, loading with located errors, the runner, its MCAP topics
//! and the summary.
pub mod load;
pub mod locate;
pub mod metrics;
pub mod propagate;
mod propulsion_setup;
pub mod runner;
pub mod schema;
pub mod summary;
pub mod topics;
pub mod validate;

pub use load::{ScenarioError, load_file, parse_json, parse_toml};
pub use runner::{RunOptions, RunOutput, Series, Summary, run};
pub use schema::Scenario;

/// The default scenario (EO attitude hold from 10° off the orbital frame), embedded so
/// that `gnc run` works without a file.
pub const DEFAULT_SCENARIO_TOML: &str = include_str!("../../../../scenarios/eo_attitude_hold.toml");
/// File name of the default scenario under `scenarios/`.
pub const DEFAULT_SCENARIO_NAME: &str = "scenarios/eo_attitude_hold.toml";
