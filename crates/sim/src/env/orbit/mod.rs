//! Orbit propagation for long runs (SPEC §7, §8; issue 5).
//!
//! - [`dop853`]: adaptive Dormand–Prince 8(5,3) with Hairer's step control and the
//!   7th-order dense output (fixed-size state, no heap per step);
//! - [`events`]: sign changes of scalar functions located on the dense output (nodes,
//!   eclipse entry/exit, altitude thresholds);
//! - [`elements`]: osculating Keplerian elements ↔ Cartesian, Kozai J2 mean elements;
//! - [`options`]: the typed force options and their parsing from the Python `forces` /
//!   `constants` mappings;
//! - [`force_model`]: gravity in ITRF (cached precession–nutation, exact Earth rotation
//!   angle), Sun, Moon, drag, SRP;
//! - [`propagate`](mod@propagate): fixed output steps from 0 to the duration inclusive, plus events;
//! - [`scenario`]: the orbit scenario of `gnc propagate FILE` (TOML → MCAP).
pub mod dop853;
pub mod elements;
pub mod ephemeris_cache;
pub mod events;
pub mod force_model;
pub mod options;
pub mod propagate;
pub mod scenario;

pub use dop853::{DenseStep, Dop853, Dop853Options, Dop853Stats, IntegrationError};
pub use elements::{KeplerianElements, MeanElements, j2_raan_rate_rad_s};
pub use events::{Crossing, EVENT_TIME_TOL_S, EventFunction, EventKind, find_root};
pub use force_model::{Accelerations, ERA_RATE_RAD_S, FRAME_REFRESH_S, ForceModel};
pub use options::{
    AtmosphereModel, ConstantsOverride, DragOptions, ForceOptions, GravityField, SrpOptions,
};
pub use propagate::{
    Propagation, PropagationError, eclipse_events, equator_of_date, mean_altitude_drop_event,
    mean_altitude_m, output_times, propagate, propagate_options, propagate_with,
};
pub use scenario::{OrbitRunSummary, run_orbit_scenario};
