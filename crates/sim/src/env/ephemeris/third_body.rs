//! Perturbing acceleration of a third body (Sun, Moon) on an Earth satellite.
//!
//! Geocentric satellite `r`, body `s`, `d = r − s`:
//! `a = μ ((s − r)/|d|³ − s/|s|³)`. The two terms nearly cancel for `|r| ≪ |s|`
//! (a LEO satellite and the Sun: 1e-4 relative, 4 digits lost). Battin, *An Introduction to
//! the Mathematics and Methods of Astrodynamics* (AIAA 1999), §8.4 eqs. 8.60–8.61, writes
//! it without the cancellation:
//!
//! `q = r·(r − 2s)/(s·s)`, `f(q) = q (3 + 3q + q²)/(1 + (1 + q)^{3/2})` (= (1+q)^{3/2} − 1),
//! `a = −μ/|d|³ (r + f(q) s)`.
use nalgebra::Vector3;

/// Acceleration of a satellite at `r_sat_m` relative to the Earth's centre caused by a body
/// of gravitational parameter `mu_body_m3_s2` at `r_body_m` (both geocentric, same inertial
/// axes, m), m/s² — the direct pull minus the pull on the Earth (SPEC §7; Battin's f(q)).
///
/// Undefined (non-finite) when the satellite sits at the body's centre.
pub fn third_body_acceleration_m_s2(
    r_sat_m: &Vector3<f64>,
    r_body_m: &Vector3<f64>,
    mu_body_m3_s2: f64,
) -> Vector3<f64> {
    let s2 = r_body_m.norm_squared();
    let q = r_sat_m.dot(&(r_sat_m - 2.0 * r_body_m)) / s2;
    let f = q * (3.0 + q * (3.0 + q)) / (1.0 + (1.0 + q).powf(1.5));
    let d = (r_sat_m - r_body_m).norm();
    -(mu_body_m3_s2 / (d * d * d)) * (r_sat_m + f * r_body_m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::ephemeris::{AU_M, MU_MOON_M3_S2, MU_SUN_M3_S2};

    fn naive(r: &Vector3<f64>, s: &Vector3<f64>, mu: f64) -> Vector3<f64> {
        let d = s - r;
        mu * (d / d.norm().powi(3) - s / s.norm().powi(3))
    }

    /// Where the difference formula is well conditioned (|r| ~ |s|) both agree to rounding.
    #[test]
    fn agrees_with_the_difference_formula_where_it_is_well_conditioned() {
        let s = Vector3::new(3.0e8, -2.0e8, 1.0e8);
        for r in [
            Vector3::new(1.0e8, 2.0e8, -0.5e8),
            Vector3::new(-4.0e8, 0.3e8, 2.0e8),
            s * 2.0,
        ] {
            let (a, b) = (
                third_body_acceleration_m_s2(&r, &s, MU_MOON_M3_S2),
                naive(&r, &s, MU_MOON_M3_S2),
            );
            assert!((a - b).norm() <= 1e-13 * b.norm(), "{a} vs {b}");
        }
    }

    /// On the Earth–body line the acceleration has the closed form
    /// `μ x (2s − x) / (s² (s − x)²)` along ŝ, free of cancellation: Battin's form matches
    /// it to rounding even at 7000 km from the Earth with the Sun at 1 au, where the
    /// difference formula loses ~4 digits.
    #[test]
    fn matches_the_closed_form_on_the_line_of_centres() {
        let (s, mu) = (AU_M, MU_SUN_M3_S2);
        let s_hat = Vector3::new(0.6, 0.8, 0.0);
        for x in [7.0e6, -7.0e6, 4.2e7, 1.0] {
            let exact = mu * x * (2.0 * s - x) / (s * s * (s - x) * (s - x));
            let a = third_body_acceleration_m_s2(&(s_hat * x), &(s_hat * s), mu);
            assert!(
                (a - s_hat * exact).norm() <= 1e-14 * exact.abs(),
                "x={x}: {a} vs {exact}"
            );
        }
    }

    /// For |r| ≪ |s| the acceleration tends to the tidal term
    /// `μ/s³ (3 (ŝ·r) ŝ − r)` with a relative error O(|r|/|s|); and it vanishes at r = 0.
    #[test]
    fn tends_to_the_tidal_limit_and_vanishes_at_the_centre() {
        let s: Vector3<f64> = Vector3::new(-1.2e11, 8.0e10, 3.0e10);
        let s_hat = s.normalize();
        let r = Vector3::new(5.0e6, -3.0e6, 4.0e6);
        let tidal = MU_SUN_M3_S2 / s.norm().powi(3) * (3.0 * s_hat.dot(&r) * s_hat - r);
        let a = third_body_acceleration_m_s2(&r, &s, MU_SUN_M3_S2);
        assert!(
            (a - tidal).norm() <= 3.0 * r.norm() / s.norm() * tidal.norm(),
            "{a} vs {tidal}"
        );
        assert_eq!(
            third_body_acceleration_m_s2(&Vector3::zeros(), &s, MU_SUN_M3_S2),
            Vector3::zeros()
        );
    }

    /// The field is conservative: it is the gradient of the disturbing function
    /// R = μ (1/|s − r| − r·s/|s|³) (central differences), and its Jacobian is symmetric.
    #[test]
    fn is_the_gradient_of_the_third_body_potential() {
        let s = Vector3::new(2.0e8, 3.0e8, -1.0e8);
        let mu = MU_MOON_M3_S2;
        let pot = |r: &Vector3<f64>| mu * (1.0 / (s - r).norm() - r.dot(&s) / s.norm().powi(3));
        let r0 = Vector3::new(3.0e7, -1.0e7, 2.0e7);
        let h = 1.0e3;
        let mut jac = nalgebra::Matrix3::zeros();
        for j in 0..3 {
            let mut e = Vector3::zeros();
            e[j] = h;
            let grad = (pot(&(r0 + e)) - pot(&(r0 - e))) / (2.0 * h);
            let a = third_body_acceleration_m_s2(&r0, &s, mu);
            assert!(
                (a[j] - grad).abs() <= 1e-6 * a.norm(),
                "{j}: {} vs {grad}",
                a[j]
            );
            let da = (third_body_acceleration_m_s2(&(r0 + e), &s, mu)
                - third_body_acceleration_m_s2(&(r0 - e), &s, mu))
                / (2.0 * h);
            jac.set_column(j, &da);
        }
        assert!((jac - jac.transpose()).amax() <= 1e-6 * jac.amax(), "{jac}");
    }
}
