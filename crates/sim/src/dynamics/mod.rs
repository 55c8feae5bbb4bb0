//! Spacecraft dynamics (SPEC §6) and the fixed-step integrator.
pub mod gimbal_trig;
pub mod integrator;
pub mod rigid_body;

pub use integrator::{
    TRIG_RESYNC_STEPS, TrigChain, rk4_step, rk4_step_trig, rk4_step_trig_in_place,
};
pub use rigid_body::{Loads, RigidBody, RigidState};
