//! Eigenaxis slew relative to the orbital frame, with a smooth (versine-rate) profile.
//!
//! From `Λ^o_0` to `Λ^o_1` (B in O) about the fixed axis `e` of
//! `Λ̃^o_0 ∘ Λ^o_1 = (cos Θ/2, e sin Θ/2)`, over `t ∈ [t_0, t_0 + T]`, `τ = (t − t_0)/T`:
//!
//! ```text
//! θ(τ) = Θ (τ − sin(2πτ)/(2π)),  θ̇ = (Θ/T)(1 − cos 2πτ),  θ̈ = (2πΘ/T²) sin 2πτ
//! Λ^o(t) = Λ^o_0 ∘ (cos θ/2, e sin θ/2),  ω_rel = e θ̇,  ω̇_rel = e θ̈   (target axes)
//! ```
//! Rate and acceleration are zero at both ends; peak rate `2Θ/T`, peak acceleration
//! `2πΘ/T²`. Composed with the rotating orbital frame by [`super::AttitudeGuidance`].
use crate::attitude::quat_normalize;
use crate::error::positive;
use crate::{ParamError, Quat, Vec3, finite};
use core::f64::consts::PI;

/// Slew request.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlewParams {
    /// Start time `t_0` (s).
    pub t_start_s: f64,
    /// Duration `T` (s).
    pub duration_s: f64,
    /// Final attitude relative to O, `Λ^o_1`.
    pub q_body_orb_end: Quat,
}

/// The slew profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EigenaxisSlew {
    q0: Quat,
    q1: Quat,
    axis: Vec3,
    angle_rad: f64,
    t0: f64,
    t_s: f64,
}

/// Relative attitude (B-target in O) with its rate and acceleration in target axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RelativeMotion {
    /// `Λ^o(t)`.
    pub q_rel: Quat,
    /// `ω_rel` (rad/s, target axes).
    pub omega_rel_rad_s: Vec3,
    /// `ω̇_rel` (rad/s², target axes).
    pub omega_dot_rel_rad_s2: Vec3,
}

impl EigenaxisSlew {
    /// Slew from `q_start` (B in O) as given by `p`.
    pub fn new(q_start: &Quat, p: &SlewParams) -> Result<Self, ParamError> {
        let q0 = quat_normalize(q_start).ok_or(ParamError::new(
            "q_body_orb_start",
            f64::NAN,
            "finite non-zero quaternion",
        ))?;
        let q1 = quat_normalize(&p.q_body_orb_end).ok_or(ParamError::new(
            "slew.q_body_orb_end",
            f64::NAN,
            "finite non-zero quaternion",
        ))?;
        if !p.t_start_s.is_finite() {
            return Err(ParamError::new("slew.t_start_s", p.t_start_s, "finite"));
        }
        let t_s = positive("slew.duration_s", p.duration_s)?;
        let mut d = q0.conjugate() * q1;
        if d.w < 0.0 {
            d = -d;
        }
        let s = d.imag().norm();
        let angle = 2.0 * libm::atan2(s, d.w);
        let axis = if s > 1e-15 { d.imag() / s } else { Vec3::x() };
        Ok(Self {
            q0,
            q1,
            axis,
            angle_rad: angle,
            t0: p.t_start_s,
            t_s,
        })
    }

    /// Slew angle `Θ` (rad).
    pub fn angle_rad(&self) -> f64 {
        self.angle_rad
    }

    /// Eigenaxis `e` (start-frame axes).
    pub fn axis(&self) -> Vec3 {
        self.axis
    }

    /// The profile at `t` (before: start attitude at rest; after: end attitude at rest).
    pub fn at(&self, t_s: f64) -> RelativeMotion {
        let rest = |q| RelativeMotion {
            q_rel: q,
            omega_rel_rad_s: Vec3::zeros(),
            omega_dot_rel_rad_s2: Vec3::zeros(),
        };
        if !t_s.is_finite() || t_s <= self.t0 {
            return rest(self.q0);
        }
        let tau = (t_s - self.t0) / self.t_s;
        if tau >= 1.0 {
            return rest(self.q1);
        }
        let (s2, c2) = libm::sincos(2.0 * PI * tau);
        let th = self.angle_rad * (tau - s2 / (2.0 * PI));
        let th_dot = self.angle_rad / self.t_s * (1.0 - c2);
        let th_ddot = 2.0 * PI * self.angle_rad / (self.t_s * self.t_s) * s2;
        let (sh, ch) = libm::sincos(0.5 * th);
        let q = self.q0 * Quat::from_parts(ch, self.axis * sh);
        let q = if finite::quat(&q) { q } else { self.q0 };
        RelativeMotion {
            q_rel: q,
            omega_rel_rad_s: self.axis * th_dot,
            omega_dot_rel_rad_s2: self.axis * th_ddot,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn profile_ends_at_the_target_with_rates_matching_finite_differences() {
        let q1 = Quat::new(0.9, 0.3, 0.2, -0.1).normalize();
        let s = EigenaxisSlew::new(
            &Quat::identity(),
            &SlewParams {
                t_start_s: 10.0,
                duration_s: 100.0,
                q_body_orb_end: q1,
            },
        )
        .unwrap();
        assert_relative_eq!(s.at(200.0).q_rel, q1, epsilon = 1e-15);
        assert_relative_eq!(s.at(110.0 - 1e-9).q_rel, q1, epsilon = 1e-9);
        // ω_rel from the quaternion's finite difference: 2 q̃ q̇.
        let t = 43.0;
        let h = 1e-4;
        let qd = (s.at(t + h).q_rel - s.at(t - h).q_rel) / (2.0 * h);
        let w = (s.at(t).q_rel.conjugate() * qd).imag() * 2.0;
        assert_relative_eq!(w, s.at(t).omega_rel_rad_s, epsilon = 1e-9);
        let wd = (s.at(t + h).omega_rel_rad_s - s.at(t - h).omega_rel_rad_s) / (2.0 * h);
        assert_relative_eq!(wd, s.at(t).omega_dot_rel_rad_s2, epsilon = 1e-9);
        // Peak rate 2Θ/T at mid-slew.
        assert_relative_eq!(
            s.at(60.0).omega_rel_rad_s.norm(),
            2.0 * s.angle_rad() / 100.0,
            epsilon = 1e-12
        );
    }
}
