//! The simulator's error type.
use std::path::PathBuf;

/// Everything that stops a run, with enough context to fix it.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// A scenario file or document that does not parse or validate.
    #[error("{0}")]
    Scenario(#[from] crate::scenario::ScenarioError),
    /// A flight-software parameter refused at construction.
    #[error("flight software parameter: {0}")]
    Param(#[from] gnc_core::ParamError),
    /// Logging failure.
    #[error("log: {0}")]
    Log(#[from] crate::log::mcap_log::LogError),
    /// File-system failure.
    #[error("{path}: {source}")]
    Io {
        /// File concerned.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// The run diverged (non-finite state) at a given time.
    #[error("simulation diverged at t = {t_s} s: {what}")]
    Diverged {
        /// Simulation time of the fault.
        t_s: f64,
        /// What was found non-finite.
        what: String,
    },
}
