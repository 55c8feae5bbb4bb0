//! `gnc` — facade over the flight software ([`core`], `no_std`) and the simulator ([`sim`]).
//!
//! The `gnc` binary (`src/main.rs`) runs scenarios: `gnc run [SCENARIO] [--out DIR] [--seed N]`.
pub use gnc_core as core;
pub use sim;
