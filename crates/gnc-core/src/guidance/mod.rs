//! Attitude guidance: the programme `Λ^p(t), ω^p(t), ω̇^p(t)` of SPEC §1.
pub mod attitude_guidance;
pub mod orbital_hold;
pub mod slew;

pub use attitude_guidance::AttitudeGuidance;
pub use orbital_hold::OrbitalHold;
pub use slew::{EigenaxisSlew, SlewParams};

use crate::{Quat, Vec3};

/// The guidance programme at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeTarget {
    /// `Λ^p`: the guidance frame P in I.
    pub q_target_eci: Quat,
    /// `ω^p` in P axes (rad/s).
    pub omega_target_rad_s: Vec3,
    /// `ω̇^p` in P axes (rad/s²).
    pub omega_dot_target_rad_s2: Vec3,
}
