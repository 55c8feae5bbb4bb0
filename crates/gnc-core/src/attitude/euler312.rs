//! Euler angles of B relative to O, sequence 3-1-2 — SPEC §1.
//!
//! Angles are stored by axis: `angles.x = φ1` (roll, about x), `angles.y = φ2` (yaw, about
//! y), `angles.z = φ3` (pitch, about z). The rotations are applied in the order 3, 1, 2:
//! first pitch φ3 about z, then roll φ1 about the new x, then yaw φ2 about the new y, so
//! `Λ = [φ3]_3 ∘ [φ1]_1 ∘ [φ2]_2` and `C = C_y(φ2) C_x(φ1) C_z(φ3)`.
use crate::{Quat, Vec3};

fn axis_quat(axis: usize, angle_rad: f64) -> Quat {
    let (s, c) = (libm::sin(0.5 * angle_rad), libm::cos(0.5 * angle_rad));
    match axis {
        0 => Quat::new(c, s, 0.0, 0.0),
        1 => Quat::new(c, 0.0, s, 0.0),
        _ => Quat::new(c, 0.0, 0.0, s),
    }
}

/// `Λ = [φ3]_3 ∘ [φ1]_1 ∘ [φ2]_2` from `angles_rad = (φ1, φ2, φ3)`.
pub fn quat_from_euler312(angles_rad: &Vec3) -> Quat {
    axis_quat(2, angles_rad.z) * axis_quat(0, angles_rad.x) * axis_quat(1, angles_rad.y)
}

/// `(φ1, φ2, φ3)` of a unit quaternion, with φ1 ∈ [−π/2, π/2] and φ2, φ3 ∈ (−π, π].
///
/// From `C = C_y(φ2) C_x(φ1) C_z(φ3)`: `C23 = sin φ1`, `C21 = −cos φ1 sin φ3`,
/// `C22 = cos φ1 cos φ3`, `C13 = −sin φ2 cos φ1`, `C33 = cos φ2 cos φ1`. At the
/// singularity φ1 = ±π/2 only φ2 ± φ3 is defined; φ3 is then returned as 0.
pub fn euler312_from_quat(q: &Quat) -> Vec3 {
    let c = super::dcm_from_quat(q);
    let s1 = c.m23.clamp(-1.0, 1.0);
    let phi1 = libm::asin(s1);
    let cos1 = libm::sqrt(c.m21 * c.m21 + c.m22 * c.m22);
    if cos1 > 1e-12 {
        Vec3::new(phi1, libm::atan2(-c.m13, c.m33), libm::atan2(-c.m21, c.m22))
    } else {
        // Gimbal lock: C11 = cos(φ2 ± φ3) family; put everything in φ2.
        Vec3::new(phi1, libm::atan2(c.m31, c.m11), 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Mat3;
    use crate::attitude::dcm_from_quat;
    use approx::assert_relative_eq;

    fn cx(a: f64) -> Mat3 {
        let (s, c) = (libm::sin(a), libm::cos(a));
        Mat3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c)
    }
    fn cy(a: f64) -> Mat3 {
        let (s, c) = (libm::sin(a), libm::cos(a));
        Mat3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c)
    }
    fn cz(a: f64) -> Mat3 {
        let (s, c) = (libm::sin(a), libm::cos(a));
        Mat3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0)
    }

    #[test]
    fn quaternion_matches_product_of_elementary_matrices() {
        let ang = Vec3::new(0.3, -1.1, 2.0);
        let c = dcm_from_quat(&quat_from_euler312(&ang));
        assert_relative_eq!(c, cy(ang.y) * cx(ang.x) * cz(ang.z), epsilon = 1e-14);
    }

    #[test]
    fn gimbal_lock_returns_consistent_attitude() {
        let ang = Vec3::new(core::f64::consts::FRAC_PI_2, 0.4, 0.3);
        let q = quat_from_euler312(&ang);
        let back = euler312_from_quat(&q);
        let q2 = quat_from_euler312(&back);
        assert_relative_eq!(dcm_from_quat(&q), dcm_from_quat(&q2), epsilon = 1e-7);
    }
}
