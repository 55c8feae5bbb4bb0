//! Orbit gravity: point mass or point mass + J2 (zonal, closed form).
//!
//! `a_J2 = −(3/2) J2 μ R²/r⁵ · (x (1 − 5z²/r²), y (1 − 5z²/r²), z (3 − 5z²/r²))`
//! (Vallado, *Fundamentals of Astrodynamics and Applications*, 4th ed., eq. 8-30),
//! inertial axes with `z` along the Earth's rotation axis (precession ignored).
use gnc_core::Vec3;

/// EGM96 `J2` (unnormalised, = −√5 C̄20).
pub const J2_EGM96: f64 = 1.082_626_683_553_15e-3;

/// Gravity model used for the orbit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Gravity {
    /// Central term only.
    PointMass,
    /// Central term and the `J2` zonal term with equatorial radius `re_m`.
    J2 {
        /// `J2` (dimensionless).
        j2: f64,
        /// Reference radius (m).
        re_m: f64,
    },
}

/// Gravitational acceleration at `r` (m/s², inertial).
pub fn gravity_acceleration(model: &Gravity, mu_m3_s2: f64, r_eci_m: &Vec3) -> Vec3 {
    let r2 = r_eci_m.norm_squared();
    let r = r2.sqrt();
    let central = -r_eci_m * (mu_m3_s2 / (r2 * r));
    match *model {
        Gravity::PointMass => central,
        Gravity::J2 { j2, re_m } => {
            let z2r2 = r_eci_m.z * r_eci_m.z / r2;
            let k = -1.5 * j2 * mu_m3_s2 * re_m * re_m / (r2 * r2 * r);
            central
                + Vec3::new(
                    r_eci_m.x * (1.0 - 5.0 * z2r2),
                    r_eci_m.y * (1.0 - 5.0 * z2r2),
                    r_eci_m.z * (3.0 - 5.0 * z2r2),
                ) * k
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn j2_acceleration_is_the_gradient_of_the_j2_potential() {
        // U = −μ/r [1 − J2 (R/r)² P2(z/r)]: a = −∇U... i.e. a = ∇(μ/r (1 − J2 (R/r)² (3z²/r² − 1)/2)).
        let (mu, re, j2) = (3.986004418e14, 6_378_137.0, J2_EGM96);
        let pot = |p: &Vec3| {
            let r = p.norm();
            mu / r * (1.0 - j2 * (re / r).powi(2) * (3.0 * p.z * p.z / (r * r) - 1.0) / 2.0)
        };
        let p = Vec3::new(4.1e6, -3.3e6, 4.4e6);
        let h = 1.0;
        let grad = Vec3::new(
            (pot(&(p + Vec3::x() * h)) - pot(&(p - Vec3::x() * h))) / (2.0 * h),
            (pot(&(p + Vec3::y() * h)) - pot(&(p - Vec3::y() * h))) / (2.0 * h),
            (pot(&(p + Vec3::z() * h)) - pot(&(p - Vec3::z() * h))) / (2.0 * h),
        );
        let a = gravity_acceleration(&Gravity::J2 { j2, re_m: re }, mu, &p);
        assert!((a - grad).norm() < 1e-9 * a.norm(), "{a} vs {grad}");
    }
}
