//! Point-mass Earth and circular-orbit initial conditions.
use gnc_core::Vec3;

/// Earth's gravitational parameter (EGM96/WGS84 value), m³/s².
pub const MU_EARTH_M3_S2: f64 = 3.986_004_418e14;
/// WGS84 equatorial radius, m.
pub const R_EARTH_EQ_M: f64 = 6_378_137.0;

/// Position and velocity (inertial) on a circular orbit of radius `radius_m`, inclination
/// `i`, right ascension of the ascending node `Ω`, argument of latitude `u` (rad).
pub fn circular_orbit_state(
    mu_m3_s2: f64,
    radius_m: f64,
    incl_rad: f64,
    raan_rad: f64,
    arg_lat_rad: f64,
) -> (Vec3, Vec3) {
    let v = (mu_m3_s2 / radius_m).sqrt();
    let (so, co) = raan_rad.sin_cos();
    let (si, ci) = incl_rad.sin_cos();
    let (su, cu) = arg_lat_rad.sin_cos();
    // Node line and in-plane normal direction (perifocal-like basis with x at the node).
    let p = Vec3::new(co, so, 0.0);
    let q = Vec3::new(-so * ci, co * ci, si);
    ((p * cu + q * su) * radius_m, (-p * su + q * cu) * v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circular_state_has_the_right_geometry() {
        let (r, v) = circular_orbit_state(
            MU_EARTH_M3_S2,
            6_978_137.0,
            97.8f64.to_radians(),
            331.36f64.to_radians(),
            0.4,
        );
        assert!((r.norm() - 6_978_137.0).abs() < 1e-6);
        assert!(r.dot(&v).abs() < 1e-3);
        let h = r.cross(&v);
        // Inclination from the angular momentum: cos i = h_z/|h|.
        assert!(((h.z / h.norm()).acos() - 97.8f64.to_radians()).abs() < 1e-12);
        // Node: n = ẑ × h has RA = Ω.
        let node = Vec3::z().cross(&h);
        let ra = node.y.atan2(node.x).rem_euclid(std::f64::consts::TAU);
        assert!((ra - 331.36f64.to_radians()).abs() < 1e-12);
    }
}
