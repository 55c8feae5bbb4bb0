//! WGS84 geodetic coordinates ↔ ITRF Cartesian (NIMA TR8350.2, 3rd ed., §3 and §4: a =
//! 6 378 137 m, 1/f = 298.257 223 563), and the local north–east–down axes.
//!
//! The inverse ([`geodetic_from_itrf`]) is closed form: the quartic of the nearest point
//! solved as in Vermeille (2011), "An analytical method to transform geocentric into
//! geodetic coordinates", J. Geod. 85, 105–117, with the cancellation-free arrangement of
//! Karney's GeographicLib `Geocentric::Reverse` (MIT; C. F. F. Karney, 2008–2011). It is
//! valid for every point, from the centre of the Earth (where the nearest surface point
//! is a pole: latitude ±90°, altitude −b) through the interior and to GEO and beyond,
//! exact at the poles (altitude |z| − b) and on the equator (altitude ρ − a); no iteration.
use crate::env::error::{EnvError, require_finite, require_in_range};
use nalgebra::{Matrix3, Vector3};
use std::f64::consts::FRAC_PI_2;

/// WGS84 semi-major axis (m).
pub const WGS84_A_M: f64 = 6_378_137.0;
/// WGS84 flattening.
pub const WGS84_F: f64 = 1.0 / 298.257_223_563;
/// WGS84 first eccentricity squared `e² = f (2 − f)`.
pub const WGS84_E2: f64 = WGS84_F * (2.0 - WGS84_F);
/// WGS84 semi-minor axis `b = a (1 − f)` (m).
pub const WGS84_B_M: f64 = WGS84_A_M * (1.0 - WGS84_F);

/// Geodetic latitude, longitude (rad) and height above the WGS84 ellipsoid (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Geodetic {
    /// Geodetic latitude (rad, `[−π/2, π/2]`).
    pub lat_rad: f64,
    /// Longitude (rad, east positive; `[−π, π]` from [`geodetic_from_itrf`]).
    pub lon_rad: f64,
    /// Height above the ellipsoid (m).
    pub alt_m: f64,
}

impl Geodetic {
    /// Checked construction: latitude in `[−π/2, π/2]`, all finite (any longitude).
    pub fn new(lat_rad: f64, lon_rad: f64, alt_m: f64) -> Result<Self, EnvError> {
        require_in_range("lat_rad", lat_rad, -FRAC_PI_2, FRAC_PI_2, "rad")?;
        require_finite("lon_rad", lon_rad)?;
        require_finite("alt_m", alt_m)?;
        Ok(Self {
            lat_rad,
            lon_rad,
            alt_m,
        })
    }
}

/// ITRF position (m) of a geodetic point: `N = a/√(1 − e² sin²φ)`,
/// `x = (N + h) cos φ cos λ`, `y = (N + h) cos φ sin λ`, `z = (N(1 − e²) + h) sin φ`
/// (TR8350.2 eq. 4-14).
pub fn itrf_from_geodetic(g: &Geodetic) -> Vector3<f64> {
    let (sp, cp) = g.lat_rad.sin_cos();
    // exactly on the axis at ±90° (cos(π/2) is 6e-17, not 0)
    let cp = if g.lat_rad.abs() == FRAC_PI_2 {
        0.0
    } else {
        cp
    };
    let (sl, cl) = g.lon_rad.sin_cos();
    let n = WGS84_A_M / (1.0 - WGS84_E2 * sp * sp).sqrt();
    let rho = (n + g.alt_m) * cp;
    Vector3::new(rho * cl, rho * sl, (n * (1.0 - WGS84_E2) + g.alt_m) * sp)
}

/// Geodetic coordinates (WGS84) of an ITRF position (m), closed form (module docs).
/// Non-finite input gives NaN fields.
pub fn geodetic_from_itrf(r_itrf_m: &Vector3<f64>) -> Geodetic {
    let (x, y, z) = (r_itrf_m.x, r_itrf_m.y, r_itrf_m.z);
    let a = WGS84_A_M;
    let e2 = WGS84_E2;
    let e2m = 1.0 - e2;
    let e4 = e2 * e2;
    let rho = x.hypot(y);
    let lon_rad = if rho == 0.0 { 0.0 } else { y.atan2(x) };
    let dist = rho.hypot(z);
    if dist > 2.0 * a / f64::EPSILON {
        // beyond 5.7e22 m the Earth is a point; avoids overflow in the squares below
        return Geodetic {
            lat_rad: (z / 2.0).atan2(rho / 2.0),
            lon_rad,
            alt_m: dist,
        };
    }
    let p = (rho / a).powi(2);
    let q = e2m * (z / a).powi(2);
    let r = (p + q - e4) / 6.0;
    let (lat_rad, alt_m) = if !(e4 * q == 0.0 && r <= 0.0) {
        // S = r³ s and T = r t keep the formulas finite at r = 0
        let s = e4 * p * q / 4.0;
        let r2 = r * r;
        let r3 = r * r2;
        let disc = s * (2.0 * r3 + s);
        let mut u = r;
        if disc >= 0.0 {
            // the sign of the root that maximises |T³| avoids cancellation
            let t3 = r3 + s;
            let t3 = t3 + disc.sqrt().copysign(t3);
            let t = t3.cbrt();
            u += t + if t != 0.0 { r2 / t } else { 0.0 };
        } else {
            // three real roots (r < 0): the one that avoids cancellation
            let ang = (-disc).sqrt().atan2(-(s + r3));
            u += 2.0 * r * (ang / 3.0).cos();
        }
        let v = (u * u + e4 * q).sqrt();
        let uv = if u < 0.0 { e4 * q / (v - u) } else { u + v };
        let w = (e2 * (uv - q) / (2.0 * v)).max(0.0);
        let k = uv / ((uv + w * w).sqrt() + w);
        let d = k * rho / (k + e2);
        ((z / k).atan2(rho / (k + e2)), (1.0 - e2m / k) * d.hypot(z))
    } else {
        // on the equatorial plane inside the evolute (ρ < a e²): the nearest surface
        // points are off the plane; the limit of the general formulas
        let zz = ((e4 - p) / e2m).sqrt();
        let xx = p.sqrt();
        let lat = zz.atan2(xx);
        let lat = if z < 0.0 || (z == 0.0 && z.is_sign_negative()) {
            -lat
        } else {
            lat
        };
        (lat, -a * e2m * xx.hypot(zz) / e2)
    };
    Geodetic {
        lat_rad: lat_rad.clamp(-FRAC_PI_2, FRAC_PI_2),
        lon_rad,
        alt_m,
    }
}

/// Local north–east–down axes at a geodetic point: the columns are `n̂, ê, d̂` in ITRF,
/// so `v_itrf = M · v_ned` and `v_ned = Mᵀ · v_itrf`. `d̂` is along the ellipsoid normal
/// (downward).
pub fn ned_to_itrf(lat_rad: f64, lon_rad: f64) -> Matrix3<f64> {
    let (sp, cp) = lat_rad.sin_cos();
    let (sl, cl) = lon_rad.sin_cos();
    Matrix3::new(
        -sp * cl,
        -sl,
        -cp * cl, //
        -sp * sl,
        cl,
        -cp * sl, //
        cp,
        0.0,
        -sp,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poles_equator_and_centre_are_exact() {
        let g = geodetic_from_itrf(&Vector3::new(0.0, 0.0, WGS84_B_M + 1000.0));
        assert_eq!((g.lat_rad, g.lon_rad), (FRAC_PI_2, 0.0));
        assert!((g.alt_m - 1000.0).abs() < 1e-9, "{}", g.alt_m);
        let g = geodetic_from_itrf(&Vector3::new(0.0, 0.0, -42_164e3));
        assert_eq!(g.lat_rad, -FRAC_PI_2);
        assert!((g.alt_m - (42_164e3 - WGS84_B_M)).abs() < 1e-8);
        let g = geodetic_from_itrf(&Vector3::new(0.0, WGS84_A_M + 600e3, 0.0));
        assert_eq!(g.lat_rad, 0.0);
        assert!((g.lon_rad - FRAC_PI_2).abs() < 1e-16 && (g.alt_m - 600e3).abs() < 1e-9);
        let g = geodetic_from_itrf(&Vector3::zeros());
        assert_eq!(g.lat_rad, FRAC_PI_2);
        assert!((g.alt_m + WGS84_B_M).abs() < 1e-8, "{}", g.alt_m);
    }

    #[test]
    fn constructor_checks_latitude() {
        assert!(Geodetic::new(0.1, 7.0, 1.0).is_ok());
        let e = Geodetic::new(2.0, 0.0, 0.0).unwrap_err();
        assert!(e.to_string().contains("lat_rad"), "{e}");
        assert!(Geodetic::new(0.0, 0.0, f64::INFINITY).is_err());
    }

    #[test]
    fn ned_axes_are_local_north_east_down() {
        // at (0°, 0°): north = +z, east = +y, down = −x
        let m = ned_to_itrf(0.0, 0.0);
        assert!(
            (m - Matrix3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0))
                .abs()
                .max()
                < 1e-16
        );
    }
}
