//! Rigid spacecraft with an internal momentum store — SPEC §6, RV form:
//!
//! ```text
//! ṙ = v                        (inertial)
//! m v̇ = m g(r) + C^t P         (P: body-axis force)
//! Λ̇ = Λ ∘ ω / 2
//! J ω̇ + ω × G = M^g + M        G = J ω + H   (RV prints J ω̇ + H: misprint)
//! Ḣ = −M^g                     (local derivative in body axes: the actuator reaction)
//! ```
//! Total angular momentum `C^t(Λ) G` is conserved when `M = 0`.
use gnc_core::attitude::{dcm_from_quat, quat_rate};
use gnc_core::{Mat3, Quat, Vec3};

/// The integrated state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidState {
    /// Position (m, inertial).
    pub r_eci_m: Vec3,
    /// Velocity (m/s, inertial).
    pub v_eci_m_s: Vec3,
    /// Attitude `Λ` (B in I).
    pub q_body_eci: Quat,
    /// Body rate `ω` (rad/s, body axes).
    pub omega_body_rad_s: Vec3,
    /// Actuator momentum `H` (N·m·s, body axes).
    pub h_body_nms: Vec3,
}

impl RigidState {
    /// `self + h · d` (component-wise; the quaternion is re-normalised by the caller).
    pub fn add_scaled(&self, d: &RigidState, h: f64) -> RigidState {
        RigidState {
            r_eci_m: self.r_eci_m + d.r_eci_m * h,
            v_eci_m_s: self.v_eci_m_s + d.v_eci_m_s * h,
            q_body_eci: self.q_body_eci + d.q_body_eci * h,
            omega_body_rad_s: self.omega_body_rad_s + d.omega_body_rad_s * h,
            h_body_nms: self.h_body_nms + d.h_body_nms * h,
        }
    }

    /// Total angular momentum about the centre of mass in inertial axes, `C^t (Jω + H)`.
    pub fn angular_momentum_eci(&self, inertia: &Mat3) -> Vec3 {
        let c = dcm_from_quat(&self.q_body_eci);
        c.transpose() * (inertia * self.omega_body_rad_s + self.h_body_nms)
    }
}

/// Loads held constant over an integration step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Loads {
    /// Actuator torque on the body `M^g` (N·m, body axes); the store gets `Ḣ = −M^g`.
    pub torque_actuator_body_nm: Vec3,
    /// External force (N, body axes).
    pub force_body_n: Vec3,
}

/// Mass properties and the gravity/torque environment of the rigid body.
#[derive(Clone, Copy, Debug)]
pub struct RigidBody {
    /// Mass (kg).
    pub mass_kg: f64,
    /// Inertia `J` (kg·m², body axes).
    pub inertia_kg_m2: Mat3,
    /// `J⁻¹`.
    pub inertia_inv: Mat3,
    /// Gravitational parameter μ (m³/s²).
    pub mu_m3_s2: f64,
    /// Include the gravity-gradient torque.
    pub gravity_gradient: bool,
}

impl RigidBody {
    /// Time derivative of the state under `loads`.
    pub fn derivative(&self, x: &RigidState, loads: &Loads) -> RigidState {
        let r = x.r_eci_m.norm();
        let g = -x.r_eci_m * (self.mu_m3_s2 / (r * r * r));
        let c = dcm_from_quat(&x.q_body_eci);
        let accel = g + c.transpose() * loads.force_body_n / self.mass_kg;
        let omega = x.omega_body_rad_s;
        let big_g = self.inertia_kg_m2 * omega + x.h_body_nms;
        let mut m_ext = Vec3::zeros();
        if self.gravity_gradient {
            m_ext += crate::env::gravity_gradient_torque(
                self.mu_m3_s2,
                &(c * x.r_eci_m),
                &self.inertia_kg_m2,
            );
        }
        let omega_dot =
            self.inertia_inv * (loads.torque_actuator_body_nm + m_ext - omega.cross(&big_g));
        RigidState {
            r_eci_m: x.v_eci_m_s,
            v_eci_m_s: accel,
            q_body_eci: quat_rate(&x.q_body_eci, &omega),
            omega_body_rad_s: omega_dot,
            h_body_nms: -loads.torque_actuator_body_nm,
        }
    }
}
