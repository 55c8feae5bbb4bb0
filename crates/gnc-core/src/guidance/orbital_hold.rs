//! Hold a fixed attitude `Λ^o` relative to the orbital frame O (SPEC §1):
//! `Λ^p = Λ_o ∘ Λ^o`, `ω^p = C(Λ^o) ω_o`, `ω̇^p = C(Λ^o) ω̇_o`.
use super::AttitudeTarget;
use crate::attitude::{dcm_from_quat, orbital_frame, quat_normalize};
use crate::{Mat3, ParamError, Quat, Vec3};

/// Orbital-frame hold with a constant offset `Λ^o` (B in O).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitalHold {
    q_body_orb: Quat,
    c_body_orb: Mat3,
}

impl OrbitalHold {
    /// Hold `q_body_orb` (normalised here; must be finite and non-zero).
    pub fn new(q_body_orb: &Quat) -> Result<Self, ParamError> {
        let q = quat_normalize(q_body_orb).ok_or(ParamError::new(
            "q_body_orb",
            q_body_orb.norm(),
            "finite, non-zero quaternion",
        ))?;
        Ok(Self {
            q_body_orb: q,
            c_body_orb: dcm_from_quat(&q),
        })
    }

    /// The offset `Λ^o`.
    pub fn offset(&self) -> Quat {
        self.q_body_orb
    }

    /// The programme for the navigation state `r`, `v` (inertial); `None` when the
    /// orbital frame is undefined.
    pub fn target(&self, r_eci_m: &Vec3, v_eci_m_s: &Vec3) -> Option<AttitudeTarget> {
        let o = orbital_frame(r_eci_m, v_eci_m_s, &Vec3::zeros())?;
        Some(AttitudeTarget {
            q_target_eci: o.q_orb_eci * self.q_body_orb,
            omega_target_rad_s: self.c_body_orb * o.omega_orb_rad_s,
            omega_dot_target_rad_s2: self.c_body_orb * o.omega_dot_orb_rad_s2,
        })
    }
}
