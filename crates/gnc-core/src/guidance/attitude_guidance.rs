//! The guidance programme of the executive: hold `Λ^o_0` relative to O, optionally slew
//! to `Λ^o_1` ([`super::slew`]). With `Λ^o(t)`, `ω_rel`, `ω̇_rel` of the relative motion
//! and O's `Λ_o`, `ω_o`, `ω̇_o`:
//!
//! ```text
//! Λ^p = Λ_o ∘ Λ^o,   ω^p = C(Λ^o) ω_o + ω_rel,
//! ω̇^p = C(Λ^o) ω̇_o − ω_rel × (C(Λ^o) ω_o) + ω̇_rel          (P axes)
//! ```
use super::AttitudeTarget;
use super::slew::{EigenaxisSlew, RelativeMotion, SlewParams};
use crate::attitude::{dcm_from_quat, orbital_frame, quat_normalize};
use crate::{Mat3, ParamError, Quat, Vec3};

/// Orbital-frame hold with an optional slew.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeGuidance {
    q_start: Quat,
    /// `C(Λ^o_0)`, the hold's constant rotation (evaluated once).
    c_start: Mat3,
    slew: Option<EigenaxisSlew>,
}

impl AttitudeGuidance {
    /// Hold `q_body_orb` (B in O), then perform `slew` if given.
    pub fn new(q_body_orb: &Quat, slew: Option<&SlewParams>) -> Result<Self, ParamError> {
        let q_start = quat_normalize(q_body_orb).ok_or(ParamError::new(
            "q_body_orb_target",
            f64::NAN,
            "finite non-zero quaternion",
        ))?;
        let slew = match slew {
            Some(p) => Some(EigenaxisSlew::new(&q_start, p)?),
            None => None,
        };
        Ok(Self {
            q_start,
            c_start: dcm_from_quat(&q_start),
            slew,
        })
    }

    /// The relative programme at `t`.
    pub fn relative(&self, t_s: f64) -> RelativeMotion {
        match &self.slew {
            Some(s) => s.at(t_s),
            None => RelativeMotion {
                q_rel: self.q_start,
                omega_rel_rad_s: Vec3::zeros(),
                omega_dot_rel_rad_s2: Vec3::zeros(),
            },
        }
    }

    /// `Λ^p, ω^p, ω̇^p` at `t` for the navigation state; `None` if O is undefined.
    pub fn target(&self, t_s: f64, r_eci_m: &Vec3, v_eci_m_s: &Vec3) -> Option<AttitudeTarget> {
        let o = orbital_frame(r_eci_m, v_eci_m_s, &Vec3::zeros())?;
        let rel = self.relative(t_s);
        let c = match &self.slew {
            Some(_) => dcm_from_quat(&rel.q_rel),
            None => self.c_start,
        };
        let w_o = c * o.omega_orb_rad_s;
        Some(AttitudeTarget {
            q_target_eci: o.q_orb_eci * rel.q_rel,
            omega_target_rad_s: w_o + rel.omega_rel_rad_s,
            omega_dot_target_rad_s2: c * o.omega_dot_orb_rad_s2 - rel.omega_rel_rad_s.cross(&w_o)
                + rel.omega_dot_rel_rad_s2,
        })
    }
}
