//! Geomagnetic field as the IGRF-2015 first-degree (tilted, centred) dipole — the
//! magnetorquers' field until the environment issue brings the full IGRF.
//!
//! With Gauss coefficients `g = (g11, h11, g10)` (Earth-fixed Cartesian order), the
//! degree-1 potential is `V = a³ (g·r)/r³`, hence `B = −∇V = a³ [3 (g·r̂) r̂ − g]/r³`
//! (Earth-fixed axes). IGRF-12 main field for 2015.0 (IAGA, public data):
//! `g10 = −29442.0 nT`, `g11 = −1501.0 nT`, `h11 = 4797.1 nT`, `a = 6371.2 km`.
//! Earth-fixed ↔ inertial by the Greenwich sidereal angle ([`gmst_rad`]); precession,
//! nutation and polar motion are ignored (≪ the dipole model's own error, which reaches
//! ~10 µT against the full field at LEO).
use gnc_core::Vec3;

/// IGRF reference radius (m).
pub const IGRF_RADIUS_M: f64 = 6_371_200.0;
/// IGRF-12 degree-1 coefficients for 2015.0 as `(g11, h11, g10)` in tesla.
pub const DIPOLE_2015_T: [f64; 3] = [-1501.0e-9, 4797.1e-9, -29442.0e-9];

/// Greenwich mean sidereal angle (rad) at `unix_utc_s` (IAU 1982 linear form,
/// `280.46061837° + 360.98564736629° (JD − 2451545.0)`; UT1 = UTC assumed).
pub fn gmst_rad(unix_utc_s: f64) -> f64 {
    let jd = unix_utc_s / 86_400.0 + 2_440_587.5;
    (280.460_618_37 + 360.985_647_366_29 * (jd - 2_451_545.0))
        .rem_euclid(360.0)
        .to_radians()
}

/// `B` (tesla) at `r_ecef_m`, Earth-fixed axes.
pub fn dipole_field_ecef_t(r_ecef_m: &Vec3) -> Vec3 {
    let g = Vec3::from(DIPOLE_2015_T);
    let r = r_ecef_m.norm();
    let u = r_ecef_m / r;
    let k = (IGRF_RADIUS_M / r).powi(3);
    (u * (3.0 * g.dot(&u)) - g) * k
}

/// `B` (tesla) at `r_eci_m`, inertial axes, at `unix_utc_s`.
pub fn dipole_field_eci_t(r_eci_m: &Vec3, unix_utc_s: f64) -> Vec3 {
    let (s, c) = gmst_rad(unix_utc_s).sin_cos();
    // r_ecef = R3(θ) r_eci ; B_eci = R3(−θ) B_ecef.
    let r_ecef = Vec3::new(
        c * r_eci_m.x + s * r_eci_m.y,
        -s * r_eci_m.x + c * r_eci_m.y,
        r_eci_m.z,
    );
    let b = dipole_field_ecef_t(&r_ecef);
    Vec3::new(c * b.x - s * b.y, s * b.x + c * b.y, b.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_at_the_poles_and_equator_matches_the_dipole_closed_form() {
        // Axial part only (g11 = h11 = 0 would give B = 2 g10 at the pole, −g10 … ); with the
        // full vector: |B| at the dipole pole = 2 |g| (a/r)³, at its equator |g| (a/r)³.
        let g = Vec3::from(DIPOLE_2015_T);
        let axis = g.normalize();
        let r = 7.0e6;
        let k = (IGRF_RADIUS_M / r).powi(3);
        let pole = dipole_field_ecef_t(&(axis * r));
        assert!((pole.norm() - 2.0 * g.norm() * k).abs() < 1e-15);
        let eq = dipole_field_ecef_t(&(axis.cross(&Vec3::x()).normalize() * r));
        assert!((eq.norm() - g.norm() * k).abs() < 1e-15);
        // Northern geographic pole: field points down (−z) with |B_z| ≈ 2|g10|(a/r)³.
        let np = dipole_field_ecef_t(&Vec3::new(0.0, 0.0, r));
        assert!(np.z < 0.0 && (np.z - 2.0 * DIPOLE_2015_T[2] * k).abs() < 1e-15);
    }

    #[test]
    fn gmst_at_j2000_is_the_iau_constant() {
        // 2000-01-01T12:00:00 UTC = JD 2451545.0 → 280.46061837°.
        assert!((gmst_rad(946_728_000.0).to_degrees() - 280.460_618_37).abs() < 1e-9);
    }
}
