//! Environment models (SPEC §7). For now: point-mass gravity, circular-orbit
//! initialisation and the gravity-gradient torque; the environment issue brings the
//! harmonics, third bodies, atmosphere, radiation pressure and IGRF.
pub mod gravity_field;
pub mod gravity_gradient;
pub mod kepler;
pub mod magnetic_dipole;

pub use gravity_field::{Gravity, J2_EGM96, gravity_acceleration};
pub use gravity_gradient::gravity_gradient_torque;
pub use kepler::{MU_EARTH_M3_S2, R_EARTH_EQ_M, circular_orbit_state};
