//! Sun and Moon ephemerides and third-body accelerations (SPEC §7 "gravity of the Moon and
//! the Sun (analytic ephemerides are enough; accuracy stated)"; issue 5 "Sun and Moon").
//!
//! - [`sun_position_gcrf_m`]: geometric geocentric Sun from a truncated VSOP87A series of
//!   the Earth (Bretagnon & Francou 1988), 94 terms; vs JPL DE421 over 1950–2050:
//!   direction 2.1″ max, 0.67″ RMS; distance 870 km max, 280 km RMS (goal 0.01° = 36″).
//! - [`moon_position_gcrf_m`]: geometric geocentric Moon from Meeus, *Astronomical
//!   Algorithms* (2nd ed., 1998) chapter 47 (truncated ELP-2000/82), rotated from the mean
//!   ecliptic and equinox of date to GCRF; vs DE421 over 1950–2050: direction 12.3″ max,
//!   3.0″ RMS; distance 12.2 km max, 3.0 km RMS (goal 0.05° = 180″).
//! - [`third_body_acceleration_m_s2`]: the perturbing acceleration of a third body on an
//!   Earth satellite, in Battin's cancellation-free form.
//! - [`MU_SUN_M3_S2`], [`MU_MOON_M3_S2`] (DE440), [`AU_M`] (IAU 2012).
//!
//! Figures from `crates/sim/tests/env_ephemeris.rs` (720 DE421 dates 1900–2053, 60 DE440
//! dates 2053–2100: the same levels, Sun ≤ 2.6″, Moon ≤ 12.3″). The series are valid (and
//! tested) over [`VALID_FROM_YEAR`]–[`VALID_TO_YEAR`]; [`check_epoch`] refuses other dates
//! for callers that must not extrapolate (the Python face does).
//!
//! Time argument: both theories are functions of TDB (VSOP87: TDB; ELP/Meeus: TDB ≈ TT).
//! We evaluate them at TT (`frames::julian_centuries_tt`): |TDB − TT| < 1.7 ms, which
//! moves the Sun by < 1e-4″ (≈ 50 m along the Earth's orbit) and the Moon by < 1e-3″
//! (≈ 2 m), far below the truncation errors, and saves hifitime's iterative TDB conversion
//! (≈ 0.35 µs, i.e. 15–30 % of a call).
//!
//! The embedded tables are parsed once, at first use; the contract's functions return a
//! plain vector, so a corrupt table (a build defect) would panic there — the unit tests
//! `table_parses`/`tables_parse` guard against it.
mod constants;
mod moon;
mod phasor;
mod sun;
mod third_body;
mod validity;

pub use constants::{AU_M, MU_MOON_M3_S2, MU_SUN_M3_S2};
pub use moon::moon_position_gcrf_m;
pub use sun::sun_position_gcrf_m;
pub use third_body::third_body_acceleration_m_s2;
pub use validity::{VALID_FROM_YEAR, VALID_TO_YEAR, check_epoch};
