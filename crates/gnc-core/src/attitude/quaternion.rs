//! Quaternion algebra and the kinematics `Λ̇ = Λ ∘ ω / 2` — SPEC §1.
use crate::{Quat, Vec3, finite};

/// Hamilton product `a ∘ b`.
#[inline]
pub fn quat_mul(a: &Quat, b: &Quat) -> Quat {
    a * b
}

/// Conjugate `Λ̃ = (λ0, −λ)`.
#[inline]
pub fn quat_conj(q: &Quat) -> Quat {
    q.conjugate()
}

/// Unit quaternion `q/|q|`, or `None` when `q` is not finite or has (near-)zero norm.
#[inline]
pub fn quat_normalize(q: &Quat) -> Option<Quat> {
    let n = q.norm();
    if finite::quat(q) && n.is_finite() && n > 1e-12 {
        Some(q * (1.0 / n))
    } else {
        None
    }
}

/// Rate `Λ̇ = Λ ∘ (0, ω) / 2` for body rate `ω` (rad/s, body axes), written out:
/// `Λ ∘ (0, ω) = (−λ·ω, λ0 ω + λ × ω)` (the products with the zero scalar part dropped).
#[inline]
pub fn quat_rate(q: &Quat, omega_body_rad_s: &Vec3) -> Quat {
    let lam = q.imag();
    let w = omega_body_rad_s;
    Quat::from_parts(-0.5 * lam.dot(w), (w * q.w + lam.cross(w)) * 0.5)
}

/// Rotation quaternion `exp(θ/2) = (cos(|θ|/2), θ/|θ| sin(|θ|/2))` of rotation vector `θ` (rad).
///
/// Uses the series of `sin(x)/x` and `cos x` below `|θ|/2 = 1e-4` (sensor noise, small
/// increments), where the first dropped terms (`h⁴/240`, `h⁶/720`) are below 1e-18 of the
/// result, so it is exact to round-off there too.
pub fn quat_exp_rotation(theta_rad: &Vec3) -> Quat {
    let angle = theta_rad.norm();
    let half = 0.5 * angle;
    // sin(half)/angle without division by zero: sin(h)/(2h) = 1/2 − h²/12 + h⁴/240 …,
    // cos h = 1 − h²/2 + h⁴/24 − …
    if half < 1e-4 {
        let h2 = half * half;
        let cos_half = 1.0 - h2 * (0.5 - h2 / 24.0);
        Quat::from_parts(cos_half, theta_rad * (0.5 - h2 / 12.0))
    } else {
        let (s, c) = libm::sincos(half);
        Quat::from_parts(c, theta_rad * (s / angle))
    }
}

/// Propagates `Λ̇ = Λ ∘ ω/2` over `dt_s` with constant body rate: `Λ(t+dt) = Λ(t) ∘ exp(ω dt/2)`.
///
/// Exact for constant `ω`; the result is re-normalised (it stays unit to round-off anyway).
pub fn quat_propagate(q: &Quat, omega_body_rad_s: &Vec3, dt_s: f64) -> Quat {
    let dq = quat_exp_rotation(&(omega_body_rad_s * dt_s));
    let out = q * dq;
    quat_normalize(&out).unwrap_or(*q)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn product_of_axis_rotations_matches_closed_form() {
        // 90° about z then 90° about x (body axes): q = qz ∘ qx, known closed form (1/2)(1, 1, 1, 1).
        let h = core::f64::consts::FRAC_1_SQRT_2;
        let qz = Quat::new(h, 0.0, 0.0, h);
        let qx = Quat::new(h, h, 0.0, 0.0);
        let q = quat_mul(&qz, &qx);
        assert_relative_eq!(q, Quat::new(0.5, 0.5, 0.5, 0.5), epsilon = 1e-15);
    }

    #[test]
    fn propagation_is_exact_for_constant_rate() {
        // Spin about y at 0.3 rad/s for 7 s: closed form (cos(1.05), 0, sin(1.05), 0).
        let q = quat_propagate(&Quat::identity(), &Vec3::new(0.0, 0.3, 0.0), 7.0);
        let a = 0.5 * 0.3 * 7.0;
        assert_relative_eq!(
            q,
            Quat::new(libm::cos(a), 0.0, libm::sin(a), 0.0),
            epsilon = 1e-14
        );
    }

    #[test]
    fn exp_rotation_is_the_closed_form_on_both_sides_of_the_series_threshold() {
        let axis = Vec3::new(0.48, -0.6, 0.64); // unit
        for angle in [0.0, 1e-12, 1.45e-5, 1.9999e-4, 2.0e-4, 2.0001e-4, 0.3, 3.0] {
            let q = quat_exp_rotation(&(axis * angle));
            let (s, c) = (libm::sin(0.5 * angle), libm::cos(0.5 * angle));
            assert!((q.w - c).abs() <= 2.0 * f64::EPSILON, "angle {angle}: w");
            let v = q.imag() - axis * s;
            assert!(
                v.amax() <= 2.0 * f64::EPSILON * s.max(f64::MIN_POSITIVE),
                "angle {angle}: {v}"
            );
        }
    }

    #[test]
    fn rate_is_half_the_hamilton_product_with_the_pure_rate() {
        let q = Quat::new(0.9, 0.2, -0.3, 0.1);
        let w = Vec3::new(0.05, -0.2, 0.1);
        let full = (q * Quat::from_imag(w)) * 0.5;
        assert_relative_eq!(quat_rate(&q, &w), full, epsilon = 1e-17);
    }

    #[test]
    fn normalize_rejects_bad_input() {
        assert!(quat_normalize(&Quat::new(0.0, 0.0, 0.0, 0.0)).is_none());
        assert!(quat_normalize(&Quat::new(f64::NAN, 0.0, 0.0, 1.0)).is_none());
        assert!(quat_normalize(&Quat::new(f64::INFINITY, 0.0, 0.0, 1.0)).is_none());
    }
}
