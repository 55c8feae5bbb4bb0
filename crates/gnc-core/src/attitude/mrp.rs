//! Modified Rodrigues parameters `σ = e tan(Φ/4) = λ/(1 + λ0)` — SPEC §1.
use crate::{Quat, Vec3};

/// `σ = λ/(1 + λ0)` of the short-way quaternion (`λ0 ≥ 0`), so `|σ| ≤ 1` always.
pub fn mrp_from_quat(q: &Quat) -> Vec3 {
    let q = if q.w < 0.0 { -q } else { *q };
    // λ0 ≥ 0 ⇒ 1 + λ0 ≥ 1: no division hazard.
    q.imag() / (1.0 + q.w)
}

/// `λ0 = (1 − σ²)/(1 + σ²)`, `λ = 2σ/(1 + σ²)`.
pub fn quat_from_mrp(sigma: &Vec3) -> Quat {
    let s2 = sigma.norm_squared();
    let d = 1.0 + s2;
    Quat::from_parts((1.0 - s2) / d, sigma * (2.0 / d))
}

/// Shadow set `σ^s = −σ/σ²` (same attitude). The zero vector (whose shadow is at
/// infinity) is returned unchanged.
pub fn mrp_shadow(sigma: &Vec3) -> Vec3 {
    let s2 = sigma.norm_squared();
    if s2 > 0.0 { -sigma / s2 } else { *sigma }
}

/// Switches to the shadow set when `|σ| > 1` (keeps `|σ| ≤ 1`).
pub fn mrp_switch(sigma: &Vec3) -> Vec3 {
    if sigma.norm_squared() > 1.0 {
        mrp_shadow(sigma)
    } else {
        *sigma
    }
}

/// `σ̇ = (1 − σ²) ω/4 + (σ × ω)/2 + σ ⟨σ, ω⟩/2` with `ω` in body axes.
pub fn mrp_rate(sigma: &Vec3, omega_body_rad_s: &Vec3) -> Vec3 {
    let s2 = sigma.norm_squared();
    omega_body_rad_s * (0.25 * (1.0 - s2))
        + sigma.cross(omega_body_rad_s) * 0.5
        + sigma * (0.5 * sigma.dot(omega_body_rad_s))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn mrp_of_axis_rotation_is_tan_quarter_angle() {
        let phi = 1.2_f64;
        let q = Quat::new(libm::cos(phi / 2.0), 0.0, 0.0, libm::sin(phi / 2.0));
        let s = mrp_from_quat(&q);
        assert_relative_eq!(
            s,
            Vec3::new(0.0, 0.0, libm::tan(phi / 4.0)),
            epsilon = 1e-15
        );
    }

    #[test]
    fn shadow_of_270_deg_is_minus_90_deg() {
        // 270° about x has σ = tan(67.5°) e_x; its shadow is the −90° rotation: −tan(22.5°) e_x.
        let s = Vec3::new(libm::tan(67.5f64.to_radians()), 0.0, 0.0);
        assert_relative_eq!(
            mrp_switch(&s),
            Vec3::new(-libm::tan(22.5f64.to_radians()), 0.0, 0.0),
            epsilon = 1e-14
        );
    }
}
