//! Environment models (SPEC §7–§11).
//!
//! - [`frames`]: time scales (hifitime), Earth orientation (GCRF ↔ ITRF, IAU 2006/2000B),
//!   WGS84 geodetic coordinates.
//! - [`gravity`]: spherical-harmonic gravity with embedded normalised coefficients.
//! - [`ephemeris`]: analytic Sun and Moon positions, third-body accelerations.
//! - [`atmosphere`]: NRLMSISE-00 and an exponential model.
//! - [`surface`]: flat-plate drag and solar radiation pressure, conical Earth shadow.
//! - [`geomag`]: IGRF-14 geomagnetic field.
//! - [`orbit`]: adaptive high-order orbit propagation with events and elements.
//! - [`attitude_environment`]: all of the above composed for one attitude-loop instant.
//!
//! The foundation's simple models stay for the attitude scenarios: point-mass/J2 gravity
//! ([`gravity_field`]), the gravity-gradient torque, circular-orbit initialisation and the
//! IGRF-2015 tilted dipole.
pub mod atmosphere;
pub mod attitude_environment;
pub mod ephemeris;
pub mod error;
pub mod frames;
pub mod geomag;
pub mod gravity;
pub mod gravity_field;
pub mod gravity_gradient;
pub mod kepler;
pub mod magnetic_dipole;
pub mod orbit;
pub mod surface;

pub use attitude_environment::{AttitudeEnvironment, EnvironmentSample};
pub use error::EnvError;
pub use gravity_field::{Gravity, J2_EGM96, gravity_acceleration};
pub use gravity_gradient::gravity_gradient_torque;
pub use kepler::{MU_EARTH_M3_S2, R_EARTH_EQ_M, circular_orbit_state};
