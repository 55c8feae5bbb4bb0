//! Attitude kinematics and representations — SPEC §1.
//!
//! `Λ = (λ0, λ)` is the attitude of the body frame B in the inertial frame I
//! (scalar-first, Hamilton product `∘`), `Λ̇ = Λ ∘ ω / 2` with `ω` in body axes, and
//! `C(Λ)` maps inertial components to body components.

pub mod dcm;
pub mod error_quaternion;
pub mod euler312;
pub mod mrp;
pub mod orbital_frame;
pub mod quaternion;

pub use dcm::{dcm_from_quat, quat_from_dcm, skew};
pub use error_quaternion::{AttitudeError, attitude_error};
pub use euler312::{euler312_from_quat, quat_from_euler312};
pub use mrp::{mrp_from_quat, mrp_rate, mrp_shadow, mrp_switch, quat_from_mrp};
pub use orbital_frame::{OrbitalFrame, orbital_frame};
pub use quaternion::{
    quat_conj, quat_exp_rotation, quat_mul, quat_normalize, quat_propagate, quat_rate,
};
