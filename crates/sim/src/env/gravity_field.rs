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

/// `|r|²`, `1/|r|` and `1/|r|²` of one position, shared by the gravity and the
/// gravity-gradient terms of a right-hand side.
///
/// One square root and one division, evaluated side by side (`1/r = r · (1/r²)`), instead
/// of a division waiting for the root: the powers differ from `1/r.sqrt()` etc. by an ulp.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RadialPowers {
    /// `|r|²` (m²).
    pub r2: f64,
    /// `1/|r|` (1/m).
    pub inv_r: f64,
    /// `1/|r|²` (1/m²).
    pub inv_r2: f64,
}

impl RadialPowers {
    /// The powers of `|r_eci_m|`.
    #[inline]
    pub fn of(r_eci_m: &Vec3) -> Self {
        let r2 = r_eci_m.norm_squared();
        let inv_r2 = 1.0 / r2;
        Self {
            r2,
            inv_r: r2.sqrt() * inv_r2,
            inv_r2,
        }
    }

    /// `1/|r|³`.
    #[inline]
    pub fn inv_r3(&self) -> f64 {
        self.inv_r * self.inv_r2
    }
}

/// Gravitational acceleration at `r` (m/s², inertial).
pub fn gravity_acceleration(model: &Gravity, mu_m3_s2: f64, r_eci_m: &Vec3) -> Vec3 {
    gravity_acceleration_powers(model, mu_m3_s2, r_eci_m, &RadialPowers::of(r_eci_m))
}

/// [`gravity_acceleration`] with the radial powers of `r_eci_m` already evaluated.
#[inline]
pub fn gravity_acceleration_powers(
    model: &Gravity,
    mu_m3_s2: f64,
    r_eci_m: &Vec3,
    p: &RadialPowers,
) -> Vec3 {
    let mu_r3 = mu_m3_s2 * p.inv_r3();
    let central = -r_eci_m * mu_r3;
    match *model {
        Gravity::PointMass => central,
        Gravity::J2 { j2, re_m } => {
            let z2r2 = r_eci_m.z * r_eci_m.z * p.inv_r2;
            let k = -1.5 * j2 * re_m * re_m * mu_r3 * p.inv_r2;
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
    fn radial_powers_are_the_powers_of_the_norm() {
        for r in [
            Vec3::new(6_978_137.0, -1.0, 3.0),
            Vec3::new(4.1e6, -3.3e6, 4.4e6),
            Vec3::new(0.0, 0.0, 4.2164e7),
        ] {
            let p = RadialPowers::of(&r);
            let n = r.norm();
            assert!((p.inv_r * n - 1.0).abs() < 4.0 * f64::EPSILON);
            assert!((p.inv_r2 * n * n - 1.0).abs() < 4.0 * f64::EPSILON);
            assert!((p.inv_r3() * n * n * n - 1.0).abs() < 6.0 * f64::EPSILON);
        }
    }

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
