//! Atmospheric density (SPEC §7: "atmospheric drag (a standard model with solar activity
//! inputs …)"; issue 5, *Atmosphere*).
//!
//! - [`nrlmsise00`]: NRLMSISE-00 (Picone, Hedin, Drob & Aikin 2002, *J. Geophys. Res.*
//!   107(A12), 1468) — total mass density (anomalous oxygen included, the reference's
//!   `gtd7d`), number densities of the eight species and temperatures, at a geodetic
//!   position and a UTC epoch, driven by [`SpaceWeather`]. The model itself is the
//!   `nrlmsise00` crate (0.2.0, MIT), a complete port of Dominik Brodowski's C translation
//!   of NRL's Fortran that reproduces the C output bit for bit (to 10⁻¹³ with the
//!   `fast` feature we use); this module adds input
//!   validation, SI units, the epoch → day-of-year/UT conversion and the local solar time.
//! - [`exponential`]: the piecewise exponential model of Vallado, *Fundamentals of
//!   Astrodynamics and Applications* (4th ed., 2013), table 8-4, 0–1000 km: a cheap
//!   density with no time, position or solar-activity dependence.
//! - [`space_weather`]: the solar and geomagnetic drivers (F10.7, F10.7a, Ap) with their
//!   defaults (150/150/4) and validated ranges.
//!
//! Validation: `crates/sim/tests/env_atmosphere.rs` compares NRLMSISE-00 with `pymsis`
//! 0.13 (`version=0`, NRL's Fortran) on 1800 points at 200–800 km, and the exponential
//! model with the published table.
pub mod exponential;
pub mod nrlmsise00;
pub mod space_weather;

pub use exponential::ExponentialAtmosphere;
pub use nrlmsise00::{
    NRLMSISE00_MAX_ALT_M, Nrlmsise00Output, nrlmsise00, nrlmsise00_density_kg_m3,
};
pub use space_weather::SpaceWeather;
