//! Spacecraft dynamics (SPEC §6) and the fixed-step integrator.
pub mod integrator;
pub mod rigid_body;

pub use integrator::rk4_step;
pub use rigid_body::{Loads, RigidBody, RigidState};
