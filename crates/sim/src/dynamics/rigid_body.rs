//! Rigid spacecraft with an internal momentum store — SPEC §6, RV form:
//!
//! ```text
//! ṙ = v                        (inertial)
//! m v̇ = m g(r) + C^t P         (P: body-axis force)
//! Λ̇ = Λ ∘ ω / 2
//! J ω̇ + ω × G = M^g + M        G = J ω + H   (RV prints J ω̇ + H: misprint)
//! Ḣ = −M^g                     (local derivative in body axes: the actuator reaction)
//! ```
//! `H` is the sum of an ideal momentum store `H_s` (`Ḣ_s = −M_s`) and the CMG rotors
//! `H_c = h_g R h(β)` with `β` integrated from the gimbal rates; the CMG torque
//! `M_c = −h_g R A_h(β) β̇` is evaluated inside every integrator stage, so the momentum
//! exchange is exact. Total angular momentum `C^t(Λ) G` is conserved when `M = 0`.
use super::gimbal_trig::{GimbalTrig, gimbal_trig};
use crate::env::Gravity;
use crate::env::gravity_field::{RadialPowers, gravity_acceleration_powers};
use crate::hardware::cmg_cluster::CmgHardware;
use gnc_core::attitude::{dcm_from_quat, quat_rate};
use gnc_core::cmg::Gimbals;
use gnc_core::{Mat3, Quat, Vec3};

fn add4(a: &Gimbals, b: &Gimbals, h: f64) -> Gimbals {
    [
        a[0] + b[0] * h,
        a[1] + b[1] * h,
        a[2] + b[2] * h,
        a[3] + b[3] * h,
    ]
}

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
    /// Ideal momentum store `H_s` (N·m·s, body axes).
    pub h_body_nms: Vec3,
    /// CMG gimbal angles `β` (rad).
    pub beta_rad: Gimbals,
    /// CMG gimbal-rate servo state (rad/s; used when the servo has a lag).
    pub beta_rate_rad_s: Gimbals,
    /// Spacecraft mass (kg), decreasing with propellant use (inertia kept constant).
    pub mass_kg: f64,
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
            beta_rad: add4(&self.beta_rad, &d.beta_rad, h),
            beta_rate_rad_s: add4(&self.beta_rate_rad_s, &d.beta_rate_rad_s, h),
            mass_kg: self.mass_kg + d.mass_kg * h,
        }
    }
}

impl RigidState {
    /// The RK4 update `self + h/6 · (k1 + 2 k2 + 2 k3 + k4)` in one pass (the quaternion is
    /// re-normalised by the caller).
    pub fn rk4_update(&self, k: [&RigidState; 4], h: f64) -> RigidState {
        let w = h / 6.0;
        let [k1, k2, k3, k4] = k;
        let v3 = |x: &Vec3, a: &Vec3, b: &Vec3, c: &Vec3, d: &Vec3| x + (a + (b + c) * 2.0 + d) * w;
        let g4 = |x: &Gimbals, a: &Gimbals, b: &Gimbals, c: &Gimbals, d: &Gimbals| {
            let mut out = *x;
            for p in 0..4 {
                out[p] += (a[p] + (b[p] + c[p]) * 2.0 + d[p]) * w;
            }
            out
        };
        let (q1, q2, q3, q4) = (
            &k1.q_body_eci.coords,
            &k2.q_body_eci.coords,
            &k3.q_body_eci.coords,
            &k4.q_body_eci.coords,
        );
        RigidState {
            r_eci_m: v3(
                &self.r_eci_m,
                &k1.r_eci_m,
                &k2.r_eci_m,
                &k3.r_eci_m,
                &k4.r_eci_m,
            ),
            v_eci_m_s: v3(
                &self.v_eci_m_s,
                &k1.v_eci_m_s,
                &k2.v_eci_m_s,
                &k3.v_eci_m_s,
                &k4.v_eci_m_s,
            ),
            q_body_eci: Quat::from(self.q_body_eci.coords + (q1 + (q2 + q3) * 2.0 + q4) * w),
            omega_body_rad_s: v3(
                &self.omega_body_rad_s,
                &k1.omega_body_rad_s,
                &k2.omega_body_rad_s,
                &k3.omega_body_rad_s,
                &k4.omega_body_rad_s,
            ),
            h_body_nms: v3(
                &self.h_body_nms,
                &k1.h_body_nms,
                &k2.h_body_nms,
                &k3.h_body_nms,
                &k4.h_body_nms,
            ),
            beta_rad: g4(
                &self.beta_rad,
                &k1.beta_rad,
                &k2.beta_rad,
                &k3.beta_rad,
                &k4.beta_rad,
            ),
            beta_rate_rad_s: g4(
                &self.beta_rate_rad_s,
                &k1.beta_rate_rad_s,
                &k2.beta_rate_rad_s,
                &k3.beta_rate_rad_s,
                &k4.beta_rate_rad_s,
            ),
            mass_kg: self.mass_kg + (k1.mass_kg + (k2.mass_kg + k3.mass_kg) * 2.0 + k4.mass_kg) * w,
        }
    }
}

/// Loads held constant over an integration step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Loads {
    /// Actuator torque on the body `M^g` (N·m, body axes); the store gets `Ḣ = −M^g`.
    pub torque_actuator_body_nm: Vec3,
    /// External force (N, body axes), e.g. thrusters.
    pub force_body_n: Vec3,
    /// External torque about O (N·m, body axes), e.g. thrusters, magnetorquers.
    pub torque_ext_body_nm: Vec3,
    /// Held CMG gimbal-rate command `u` (rad/s).
    pub gimbal_rate_cmd_rad_s: Gimbals,
    /// Propellant flow `ṁ` (kg/s, ≥ 0).
    pub mass_flow_kg_s: f64,
}

/// Mass properties and the gravity/torque environment of the rigid body.
#[derive(Clone, Copy, Debug)]
pub struct RigidBody {
    /// Initial (wet) mass (kg); the state carries the current mass.
    pub mass_kg: f64,
    /// Inertia `J` (kg·m², body axes).
    pub inertia_kg_m2: Mat3,
    /// `J⁻¹`.
    pub inertia_inv: Mat3,
    /// Gravitational parameter μ (m³/s²).
    pub mu_m3_s2: f64,
    /// Gravity model of the orbit.
    pub gravity: Gravity,
    /// Include the gravity-gradient torque.
    pub gravity_gradient: bool,
    /// The CMG cluster, if fitted.
    pub cmg: Option<CmgHardware>,
}

impl RigidBody {
    /// Total actuator momentum `H = H_s + H_c(β)` (N·m·s, body axes).
    pub fn momentum_body_nms(&self, x: &RigidState) -> Vec3 {
        x.h_body_nms
            + self
                .cmg
                .map_or(Vec3::zeros(), |c| c.momentum_body_nms(&x.beta_rad))
    }

    /// Total angular momentum about the centre of mass in inertial axes, `C^t (Jω + H)`.
    pub fn angular_momentum_eci(&self, x: &RigidState) -> Vec3 {
        let c = dcm_from_quat(&x.q_body_eci);
        c.transpose() * (self.inertia_kg_m2 * x.omega_body_rad_s + self.momentum_body_nms(x))
    }

    /// `(sin β_p, cos β_p)` of the state's gimbal angles, if a cluster is fitted.
    pub fn gimbal_trig(&self, x: &RigidState) -> Option<GimbalTrig> {
        self.cmg.map(|_| gimbal_trig(&x.beta_rad))
    }

    /// [`momentum_body_nms`](Self::momentum_body_nms) with the gimbal trig already known
    /// (`trig` from [`gimbal_trig`](Self::gimbal_trig) of the same state).
    pub fn momentum_body_nms_trig(&self, x: &RigidState, trig: Option<&GimbalTrig>) -> Vec3 {
        match (&self.cmg, trig) {
            (Some(c), Some(t)) => x.h_body_nms + c.momentum_body_nms_trig(t),
            _ => self.momentum_body_nms(x),
        }
    }

    /// Time derivative of the state under `loads`.
    pub fn derivative(&self, x: &RigidState, loads: &Loads) -> RigidState {
        self.derivative_trig(x, loads, None)
    }

    /// [`derivative`](Self::derivative), with `(sin β_p, cos β_p)` of `x.beta_rad` given
    /// (or `None`: computed here).
    pub fn derivative_trig(
        &self,
        x: &RigidState,
        loads: &Loads,
        trig: Option<&GimbalTrig>,
    ) -> RigidState {
        let rates = self
            .cmg
            .map(|c| c.rates(&x.beta_rate_rad_s, &loads.gimbal_rate_cmd_rad_s));
        self.derivative_rates(x, loads, trig, rates.as_ref())
    }

    /// [`derivative_trig`](Self::derivative_trig) with the actual gimbal rates given
    /// (`CmgHardware::rates` of this state: the integrator evaluates them once a step
    /// when they are the held command). `rates` is ignored without a cluster.
    pub(crate) fn derivative_rates(
        &self,
        x: &RigidState,
        loads: &Loads,
        trig: Option<&GimbalTrig>,
        rates: Option<&Gimbals>,
    ) -> RigidState {
        let c = dcm_from_quat(&x.q_body_eci);
        let powers = RadialPowers::of(&x.r_eci_m);
        let g = gravity_acceleration_powers(&self.gravity, self.mu_m3_s2, &x.r_eci_m, &powers);
        let accel = if loads.force_body_n == Vec3::zeros() {
            // g + Cᵗ·0/m = g exactly: skip the product.
            g
        } else {
            g + c.transpose() * loads.force_body_n / x.mass_kg
        };
        let omega = x.omega_body_rad_s;
        let (h_cmg, m_cmg, beta_dot, rate_dot) = match &self.cmg {
            Some(cmg) => {
                let u = &loads.gimbal_rate_cmd_rad_s;
                let rates = match rates {
                    Some(r) => *r,
                    None => cmg.rates(&x.beta_rate_rad_s, u),
                };
                let (h, m) = match trig {
                    Some(t) => cmg.momentum_and_torque_trig(t, &rates),
                    None => cmg.momentum_and_torque(&x.beta_rad, &rates),
                };
                (
                    h,
                    m,
                    rates,
                    cmg.rate_state_derivative(&x.beta_rate_rad_s, u),
                )
            }
            None => (Vec3::zeros(), Vec3::zeros(), [0.0; 4], [0.0; 4]),
        };
        let big_g = self.inertia_kg_m2 * omega + x.h_body_nms + h_cmg;
        let mut m_ext = loads.torque_ext_body_nm;
        if self.gravity_gradient {
            // `crate::env::gravity_gradient_torque`, M = 3μ/r⁵ (r_b × J r_b), with |r_b| taken
            // from the inertial r (a rotation keeps the norm): the powers of r are the
            // gravity term's.
            let r_b = c * x.r_eci_m;
            let k = 3.0 * self.mu_m3_s2 * powers.inv_r3() * powers.inv_r2;
            m_ext += r_b.cross(&(self.inertia_kg_m2 * r_b)) * k;
        }
        let omega_dot = self.inertia_inv
            * (loads.torque_actuator_body_nm + m_cmg + m_ext - omega.cross(&big_g));
        RigidState {
            r_eci_m: x.v_eci_m_s,
            v_eci_m_s: accel,
            q_body_eci: quat_rate(&x.q_body_eci, &omega),
            omega_body_rad_s: omega_dot,
            h_body_nms: -loads.torque_actuator_body_nm,
            beta_rad: beta_dot,
            beta_rate_rad_s: rate_dot,
            mass_kg: -loads.mass_flow_kg_s,
        }
    }
}
