//! Momentum envelope of the 2-SPE cluster and inverse kinematics on `f_ρ = 0` — SPEC §2.
//!
//! Each pair's momentum is at most 2 (units of `h_g`): `x12² + y² ≤ 4`, `x34² + z² ≤ 4`.
//! On `f_ρ = 0`, `h_x = q_y t + q_z (t − ρ)/(1 − ρ t)` with `t = x̃12 ∈ [−1, 1]`, which
//! increases monotonically from `−(q_y + q_z)` to `q_y + q_z`; so the reachable set is
//!
//! ```text
//! |h_y| ≤ 2,  |h_z| ≤ 2,  |h_x| ≤ (4 − h_y²)^½ + (4 − h_z²)^½
//! ```
//! — the same as without the distribution law: `f_ρ` costs no momentum capacity. Inside,
//! the surface point is unique: `t` is the root in `[−1, 1]` of
//! `ρ q_y t² − (q_y + q_z + ρ h_x) t + (ρ q_z + h_x) = 0`.
//! Internal singular lines (one pair anti-collinear, zero pair momentum) lie where
//! `x̃12 = 0, y = 0` (`h_x = −ρ q_z`) or `x̃34 = 0, z = 0` (`h_x = ρ q_y`).
use super::Gimbals;
use crate::{Vec3, finite};

/// `max |h_x|` reachable for given `h_y`, `h_z` (normalised), or `None` if `|h_y| > 2` or
/// `|h_z| > 2`.
pub fn max_hx_on_envelope(h_y: f64, h_z: f64) -> Option<f64> {
    if !(h_y.is_finite() && h_z.is_finite()) || h_y.abs() > 2.0 || h_z.abs() > 2.0 {
        return None;
    }
    Some(libm::sqrt(4.0 - h_y * h_y) + libm::sqrt(4.0 - h_z * h_z))
}

/// Envelope usage of the normalised momentum `h`: `|h_x| / max|h_x|(h_y, h_z)` — below 1
/// inside, 1 on the boundary; `+∞` when `|h_y|` or `|h_z|` exceed 2 or `h` is not finite.
pub fn envelope_ratio(h: &Vec3) -> f64 {
    match max_hx_on_envelope(h.y, h.z) {
        Some(m) if m > 0.0 && finite::vec3(h) => h.x.abs() / m,
        Some(_) if h.x == 0.0 => 1.0,
        _ => f64::INFINITY,
    }
}

/// True when `h` (normalised, cluster axes) is inside the envelope with relative margin
/// `margin` (`envelope_ratio ≤ 1 − margin` and `|h_y|, |h_z| ≤ 2 (1 − margin)`).
pub fn in_envelope(h: &Vec3, margin: f64) -> bool {
    // A margin outside [0, 1) (or NaN) is taken as 0.
    let margin = if (0.0..1.0).contains(&margin) {
        margin
    } else {
        0.0
    };
    let lim = 2.0 * (1.0 - margin);
    h.y.abs() <= lim && h.z.abs() <= lim && envelope_ratio(h) <= 1.0 - margin
}

/// Angles of one pair whose momentum sum is `(c, s)` = `(Σ cos β, Σ sin β)` with
/// `|(c, s)|² = 4 − q²(1 − t²)` (`q` the pair's `q_s`, `t` its `x̃`): mean `β̄ = atan2(s, c)`,
/// half-spread `Δ/2` from `cos(Δ/2) = |(c, s)|/2`, `sin(Δ/2) = q √((1 − t)(1 + t))/2`
/// (no `acos` of a number near 1); returns `(β̄ − Δ/2, β̄ + Δ/2)`.
fn pair_angles(c: f64, s: f64, q: f64, t: f64) -> (f64, f64) {
    let mean = libm::atan2(s, c);
    let half = libm::atan2(
        q * libm::sqrt(((1.0 - t) * (1.0 + t)).max(0.0)),
        libm::hypot(c, s),
    );
    (mean - half, mean + half)
}

/// Gimbal angles on `f_ρ = 0` whose normalised momentum is `h` (cluster axes), or `None`
/// outside the envelope or for invalid `ρ`. Pair 1-2 gets `sin(β2 − β1) ≥ 0` and pair 3-4
/// `sin(β3 − β4) ≥ 0`.
pub fn gimbal_angles_on_surface(h: &Vec3, rho: f64) -> Option<Gimbals> {
    if !(rho > 0.0 && rho < 1.0) || envelope_ratio(h) > 1.0 {
        return None;
    }
    let q_y = libm::sqrt(4.0 - h.y * h.y);
    let q_z = libm::sqrt(4.0 - h.z * h.z);
    let a = rho * q_y;
    let b = q_y + q_z + rho * h.x;
    let c = rho * q_z + h.x;
    let disc = (b * b - 4.0 * a * c).max(0.0);
    // Smaller root in the cancellation-free form 2c/(b + √disc); b > 0 inside the envelope.
    let t = (2.0 * c / (b + libm::sqrt(disc))).clamp(-1.0, 1.0);
    let xt34 = (t - rho) / (1.0 - rho * t);
    let x12 = q_y * t;
    let x34 = q_z * xt34;
    let (b1, b2) = pair_angles(x12, h.y, q_y, t);
    // Pair 3-4: (Σ cos, Σ sin) = (x34, −z); β3 gets the larger angle.
    let (b4, b3) = pair_angles(x34, -h.z, q_z, xt34);
    let out = [b1, b2, b3, b4];
    out.iter().all(|x| x.is_finite()).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cmg::distribution::{Distribution, PairState};
    use crate::cmg::geometry::momentum;
    use approx::assert_relative_eq;

    #[test]
    fn inverse_kinematics_round_trip() {
        let d = Distribution::new(0.5, 1.0).unwrap();
        for h in [
            Vec3::new(0.17, 0.03, 0.05),
            Vec3::new(-1.5, 0.8, -1.1),
            Vec3::new(2.9, 0.2, 0.1),
            Vec3::zeros(),
        ] {
            let beta = gimbal_angles_on_surface(&h, 0.5).unwrap();
            assert_relative_eq!(momentum(&beta), h, epsilon = 1e-12);
            assert!(d.f(&PairState::at(&beta)).abs() < 1e-12);
        }
    }

    #[test]
    fn zero_momentum_point_is_the_closed_form() {
        // h = 0: x̃12 = (1 − √(1 − ρ²))/ρ, so x12 = 2 x̃12 and each pair spreads by 2 acos(x̃12).
        let rho = 0.5_f64;
        let t = (1.0 - (1.0 - rho * rho).sqrt()) / rho;
        let beta = gimbal_angles_on_surface(&Vec3::zeros(), rho).unwrap();
        assert_relative_eq!((beta[1] - beta[0]) / 2.0, t.acos(), epsilon = 1e-12);
    }

    #[test]
    fn envelope_boundary() {
        assert_eq!(max_hx_on_envelope(0.0, 0.0), Some(4.0));
        assert!(max_hx_on_envelope(2.1, 0.0).is_none());
        assert!(in_envelope(&Vec3::new(3.9, 0.0, 0.0), 0.0));
        assert!(!in_envelope(&Vec3::new(4.1, 0.0, 0.0), 0.0));
        assert!(gimbal_angles_on_surface(&Vec3::new(4.1, 0.0, 0.0), 0.5).is_none());
    }
}
