//! Attitude error with respect to guidance — SPEC §1.
//!
//! `E = (e0, e) = Λ̃^p ∘ Λ`, angle error `δφ = 2 e0 e`, `C_e = I3 − 2[e×] Q_e^t`,
//! `Q_e = I3 e0 + [e×]`, rate error `δω = ω − C_e ω^p`. The control loop uses
//! `ε = −δφ = −2 e0 e` (EO eq. 2, RV eq. 7).
use crate::{Mat3, Quat, Vec3};

/// The error quaternion and what the law derives from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeError {
    /// `E = Λ̃^p ∘ Λ`, taken the short way (`e0 ≥ 0`).
    pub q_err: Quat,
    /// `δφ = 2 e0 e` (rad, body axes).
    pub delta_phi_rad: Vec3,
    /// `C_e = C(E)`: maps guidance-frame components to body components.
    pub c_e: Mat3,
    /// `δω = ω − C_e ω^p` (rad/s, body axes).
    pub delta_omega_rad_s: Vec3,
}

/// Error of attitude `Λ` (B in I) and body rate `ω` against guidance `Λ^p`, `ω^p`
/// (`ω^p` in guidance-frame axes).
pub fn attitude_error(
    q_body_eci: &Quat,
    omega_body_rad_s: &Vec3,
    q_target_eci: &Quat,
    omega_target_rad_s: &Vec3,
) -> AttitudeError {
    let e = q_target_eci.conjugate() * q_body_eci;
    // E and −E are the same rotation; the short way keeps δφ continuous near zero error.
    let e = if e.w < 0.0 { -e } else { e };
    let c_e = super::dcm_from_quat(&e);
    AttitudeError {
        q_err: e,
        delta_phi_rad: e.imag() * (2.0 * e.w),
        c_e,
        delta_omega_rad_s: omega_body_rad_s - c_e * omega_target_rad_s,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn small_rotation_error_is_the_rotation_vector() {
        // Body rotated 1e-3 rad about y from guidance: δφ = 2 e0 e = sin(1e-3) e_y.
        let p = Quat::new(0.9, 0.1, -0.3, 0.2).normalize();
        let d = Quat::new(libm::cos(5e-4), 0.0, libm::sin(5e-4), 0.0);
        let err = attitude_error(&(p * d), &Vec3::zeros(), &p, &Vec3::zeros());
        assert_relative_eq!(
            err.delta_phi_rad,
            Vec3::new(0.0, libm::sin(1e-3), 0.0),
            epsilon = 1e-15
        );
    }

    #[test]
    fn rate_error_vanishes_when_body_follows_guidance() {
        let p = Quat::new(0.5, 0.5, -0.5, 0.5);
        let d = Quat::new(0.8, 0.0, 0.6, 0.0);
        let omega_p = Vec3::new(0.01, -0.02, 0.03);
        // Body = guidance ∘ D (D fixed): body rate is ω^p seen in body axes, C(D) ω^p.
        let omega_b = crate::attitude::dcm_from_quat(&d) * omega_p;
        let err = attitude_error(&(p * d), &omega_b, &p, &omega_p);
        assert_relative_eq!(err.delta_omega_rad_s, Vec3::zeros(), epsilon = 1e-15);
    }
}
