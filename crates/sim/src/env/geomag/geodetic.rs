//! WGS84 geodetic ↔ geocentric conversion for the field synthesis: the geocentric
//! radius and colatitude of a geodetic point, and the rotation of `(B_r, B_θ, B_φ)` into
//! the geodetic north–east–down frame (SPEC §7, §11).
//!
//! Geodetic latitude ϕ, height h on the WGS84 ellipsoid (`a = 6378137 m`,
//! `f = 1/298.257223563`, NIMA TR8350.2): `N = a/√(1 − e² sin²ϕ)`,
//! `ρ = (N + h) cos ϕ`, `z = (N(1 − e²) + h) sin ϕ`, `r = √(ρ² + z²)`; the geocentric
//! latitude ψ has `cos ψ = ρ/r = sin θ`, `sin ψ = z/r = cos θ`. The geodetic frame is the
//! geocentric one turned by `δ = ϕ − ψ` about east, so (as in the IGRF reference
//! synthesis `igrf14syn` and `ppigrf.geoc2geod`)
//! `B_N = −B_θ cos δ − B_r sin δ`, `B_E = B_φ`, `B_D = B_θ sin δ − B_r cos δ`,
//! with `cos δ = cos ϕ cos ψ + sin ϕ sin ψ`, `sin δ = sin ϕ cos ψ − cos ϕ sin ψ` (no
//! `atan`, finite at the poles).
use super::spherical::SphericalPoint;
use nalgebra::Vector3;

/// The WGS84 constants of `env::frames` (one definition of the ellipsoid).
pub use crate::env::frames::geodetic::{WGS84_A_M, WGS84_E2, WGS84_F};

/// A geodetic point in geocentric spherical form, with the geodetic–geocentric rotation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GeodeticPoint {
    /// Geocentric spherical coordinates of the point.
    pub spherical: SphericalPoint,
    /// `cos δ`, δ = geodetic − geocentric latitude.
    pub cos_delta: f64,
    /// `sin δ`.
    pub sin_delta: f64,
}

impl GeodeticPoint {
    /// From geodetic latitude/longitude (rad) and height above the ellipsoid (m).
    pub fn new(lat_rad: f64, lon_rad: f64, alt_m: f64) -> Self {
        let (s_lat, c_lat) = lat_rad.sin_cos();
        let c_lat = c_lat.max(0.0); // |ϕ| ≤ π/2: cos ϕ ≥ 0 (guards −0 and rounding)
        let n = WGS84_A_M / (1.0 - WGS84_E2 * s_lat * s_lat).sqrt();
        let rho = (n + alt_m) * c_lat;
        let z = (n * (1.0 - WGS84_E2) + alt_m) * s_lat;
        let r = rho.hypot(z);
        let (cos_psi, sin_psi) = (rho / r, z / r);
        let (s_lon, c_lon) = lon_rad.sin_cos();
        Self {
            spherical: SphericalPoint {
                r_m: r,
                cos_colat: sin_psi,
                sin_colat: cos_psi,
                cos_lon: c_lon,
                sin_lon: s_lon,
            },
            cos_delta: c_lat * cos_psi + s_lat * sin_psi,
            sin_delta: s_lat * cos_psi - c_lat * sin_psi,
        }
    }

    /// `(B_N, B_E, B_D)` from geocentric `(B_r, B_θ, B_φ)` (same unit).
    pub fn ned_from_spherical(&self, b_spherical: [f64; 3]) -> Vector3<f64> {
        let [b_r, b_t, b_p] = b_spherical;
        let (cd, sd) = (self.cos_delta, self.sin_delta);
        Vector3::new(-b_t * cd - b_r * sd, b_p, b_t * sd - b_r * cd)
    }
}

/// Height (m) of an Earth-fixed point above the WGS84 ellipsoid measured along the
/// geocentric radius: `r − r_e(ψ)`, `r_e = a √(1 − e²)/√(1 − e² cos²ψ)`. It equals the
/// geodetic height on the surface and differs from it by < 10⁻⁵ of the height elsewhere
/// (the radial and normal directions differ by ≤ 0.2°): the altitude check's measure.
pub fn radial_height_m(r_itrf_m: &Vector3<f64>) -> f64 {
    let r = r_itrf_m.norm();
    let rho2 = r_itrf_m.x * r_itrf_m.x + r_itrf_m.y * r_itrf_m.y;
    let cos2_psi = if r > 0.0 { rho2 / (r * r) } else { 0.0 }; // centre: −b
    let r_e = WGS84_A_M * (1.0 - WGS84_E2).sqrt() / (1.0 - WGS84_E2 * cos2_psi).sqrt();
    r - r_e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equator_and_pole_radii_are_the_wgs84_axes() {
        let p = GeodeticPoint::new(0.0, 0.0, 0.0);
        assert!((p.spherical.r_m - WGS84_A_M).abs() < 1e-6);
        assert_eq!(p.sin_delta, 0.0);
        let b = WGS84_A_M * (1.0 - WGS84_F); // semi-minor axis 6356752.3142 m
        let p = GeodeticPoint::new(std::f64::consts::FRAC_PI_2, 0.3, 1000.0);
        assert!((p.spherical.r_m - (b + 1000.0)).abs() < 1e-6);
        assert!(p.spherical.sin_colat.abs() < 1e-9 && (p.sin_delta).abs() < 1e-9);
        assert!((radial_height_m(&Vector3::new(0.0, 0.0, b - 500.0)) + 500.0).abs() < 1e-6);
        assert!((radial_height_m(&Vector3::new(0.0, WGS84_A_M + 7.0, 0.0)) - 7.0).abs() < 1e-6);
    }

    /// Geocentric latitude at ϕ = 45°, h = 0: tan ψ = (1 − e²) tan ϕ (closed form),
    /// δ = 0.192423° (the maximum of ϕ − ψ, ≈ 11.5′).
    #[test]
    fn geocentric_latitude_at_45_degrees() {
        let lat = 45f64.to_radians();
        let p = GeodeticPoint::new(lat, 0.0, 0.0);
        let psi = ((1.0 - WGS84_E2) * lat.tan()).atan();
        assert!((p.spherical.cos_colat - psi.sin()).abs() < 1e-15);
        let delta = p.sin_delta.atan2(p.cos_delta).to_degrees();
        assert!((delta - 0.192_423).abs() < 1e-6, "{delta}");
    }
}
