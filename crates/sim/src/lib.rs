//! # sim — the world around `gnc-core`
//!
//! Dynamics (SPEC §6), environment (SPEC §7), hardware models (sensors, actuators),
//! analysis tools, scenarios (TOML) with a runner, and MCAP logging of every run.
pub mod analysis;
pub mod dynamics;
pub mod env;
pub mod error;
pub mod hardware;
pub mod log;
pub mod scenario;

pub use error::SimError;
