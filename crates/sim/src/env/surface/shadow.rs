//! Conical Earth shadow: umbra and penumbra from the overlap of the apparent discs of the
//! Sun and the Earth seen from the satellite (Montenbruck & Gill, *Satellite Orbits*, 2000,
//! §3.4.2; SPEC §7 "solar radiation pressure with Earth shadow").
//!
//! Seen from the satellite at `r` (geocentric) with the Sun at `r_sun`:
//!
//! ```text
//! a = asin(R_sun / |r_sun − r|)         apparent radius of the Sun
//! b = asin(R_E / |r|)                   apparent radius of the Earth
//! c = ∠(−r, r_sun − r)                  apparent separation of the centres
//! ```
//!
//! `c ≥ a + b`: no occultation, ν = 1; `c ≤ b − a`: total eclipse (umbra), ν = 0;
//! `c ≤ a − b`: the Earth's disc inside the Sun's (annular, beyond ≈ 1.4·10⁹ m on the
//! anti-Sun side), ν = 1 − b²/a²; otherwise partial (penumbra), with the overlap area of two
//! (planar) discs
//!
//! ```text
//! x = (c² + a² − b²)/(2c),  y = √(a² − x²),
//! A = a² acos(x/a) + b² acos((c − x)/b) − c y,   ν = 1 − A/(π a²).
//! ```
//!
//! The Earth is a sphere of radius [`EARTH_SHADOW_RADIUS_M`] (WGS84 equatorial; the
//! oblateness, which moves eclipse edges by up to ~ 20 km of track ≈ 3 s at 600 km, and
//! the atmosphere's refraction/absorption are neglected). `c` is computed with `atan2`
//! (accurate at 0 and π where `acos` is not).
use nalgebra::Vector3;

/// Solar radius (m): IAU 2015 Resolution B3 nominal value `R_☉ = 695 700 km` (also
/// satkit's `consts.sun_radius`).
pub const SUN_RADIUS_M: f64 = 6.957e8;

/// Radius of the occulting Earth (m): WGS84 semi-major axis.
pub const EARTH_SHADOW_RADIUS_M: f64 = 6_378_137.0;

/// Apparent radii and separation (rad) of the Sun and the Earth seen from the satellite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShadowGeometry {
    /// Apparent radius of the Sun `a` (rad).
    pub sun_rad: f64,
    /// Apparent radius of the Earth `b` (rad); π/2 at or inside the surface.
    pub earth_rad: f64,
    /// Angle between the Earth's and the Sun's centres `c` (rad, [0, π]).
    pub separation_rad: f64,
}

impl ShadowGeometry {
    /// The geometry for the satellite at `r_sat_m` and the Sun at `r_sun_m` (both
    /// geocentric, same axes, m).
    ///
    /// At or inside the Earth's surface the Earth's apparent radius is clamped to π/2 (the
    /// Earth fills the half-space below the local horizontal plane): such positions are
    /// lit when the Sun's disc is above that plane. The Earth's centre gives `c = 0`.
    pub fn new(r_sat_m: &Vector3<f64>, r_sun_m: &Vector3<f64>) -> Self {
        let to_sun = r_sun_m - r_sat_m;
        let d_sun = to_sun.norm();
        let r = r_sat_m.norm();
        let sun_rad = (SUN_RADIUS_M / d_sun).min(1.0).asin();
        let earth_rad = if r > EARTH_SHADOW_RADIUS_M {
            (EARTH_SHADOW_RADIUS_M / r).asin()
        } else {
            core::f64::consts::FRAC_PI_2
        };
        let to_earth = -r_sat_m;
        let separation_rad = to_earth.cross(&to_sun).norm().atan2(to_earth.dot(&to_sun));
        Self {
            sun_rad,
            earth_rad,
            separation_rad,
        }
    }

    /// Fraction ν ∈ [0, 1] of the solar disc visible (M&G §3.4.2).
    pub fn fraction(&self) -> f64 {
        let (a, b, c) = (self.sun_rad, self.earth_rad, self.separation_rad);
        if c >= a + b {
            1.0
        } else if c <= b - a {
            0.0
        } else if c <= a - b {
            1.0 - (b * b) / (a * a)
        } else {
            // Overlap of the discs as two circular segments, in a form without the
            // cancellations of `a² acos(x/a) + b² acos((c − x)/b) − c y` (which loses
            // ~1e-6 near the edges when b ≫ a): with x = a cos α = c − b cos β and
            // y = a sin α = b sin β, A = a² g(α) + b² g(β), g(θ) = θ − sin θ cos θ, and
            // a ∓ x factored through the shadow and umbra margins.
            let x = ((c - b) * (c + b) + a * a) / (2.0 * c);
            let c_minus_x = ((c - a) * (c + a) + b * b) / (2.0 * c);
            let a_minus_x = (a + b - c) * (b - a + c) / (2.0 * c);
            let a_plus_x = (a + c - b) * (a + c + b) / (2.0 * c);
            let y = (a_minus_x * a_plus_x).max(0.0).sqrt();
            let alpha = y.atan2(x);
            let beta = y.atan2(c_minus_x);
            let area = a * a * segment(alpha) + b * b * segment(beta);
            (1.0 - area / (core::f64::consts::PI * a * a)).clamp(0.0, 1.0)
        }
    }
}

/// `g(θ) = θ − sin θ cos θ = (u − sin u)/2` with `u = 2θ`: the area of the circular segment
/// of unit radius and half-angle θ, by its series for small θ.
fn segment(theta: f64) -> f64 {
    let u = 2.0 * theta;
    if u.abs() < 0.1 {
        // u − sin u = u³/3! − u⁵/5! + u⁷/7! − u⁹/9! (next term < 1e-15 relative here).
        let u2 = u * u;
        0.5 * u * u2 * (1.0 / 6.0 - u2 * (1.0 / 120.0 - u2 * (1.0 / 5040.0 - u2 / 362_880.0)))
    } else {
        0.5 * (u - u.sin())
    }
}

/// Fraction of the solar disc seen from `r_sat_m` (1 sunlit, 0 umbra, between in the
/// penumbra or an annular eclipse): conical shadow of M&G §3.4.2. Both positions
/// geocentric in the same axes (GCRF), metres.
pub fn shadow_fraction(r_sat_m: &Vector3<f64>, r_sun_m: &Vector3<f64>) -> f64 {
    ShadowGeometry::new(r_sat_m, r_sun_m).fraction()
}

/// Penumbra event function `c − (a + b)` (rad): continuous, > 0 in full sunlight, < 0 in
/// the penumbra or umbra; its zeros are the eclipse entry (decreasing through 0) and exit
/// (increasing) for the propagator's event finder.
pub fn shadow_function(r_sat_m: &Vector3<f64>, r_sun_m: &Vector3<f64>) -> f64 {
    let g = ShadowGeometry::new(r_sat_m, r_sun_m);
    g.separation_rad - (g.sun_rad + g.earth_rad)
}

/// Umbra event function `c − (b − a)` (rad): continuous, negative inside the umbra
/// (ν = 0), positive outside; its zeros are the total-eclipse entry and exit. Never
/// negative where the Earth's disc is smaller than the Sun's (no total eclipse there).
pub fn umbra_function(r_sat_m: &Vector3<f64>, r_sun_m: &Vector3<f64>) -> f64 {
    let g = ShadowGeometry::new(r_sat_m, r_sun_m);
    g.separation_rad - (g.earth_rad - g.sun_rad)
}

#[cfg(test)]
mod tests {
    use super::*;

    const AU: f64 = 1.495_978_707e11;

    #[test]
    fn sunlit_side_and_shadow_axis() {
        let sun = Vector3::new(AU, 0.0, 0.0);
        let r = 7.0e6;
        assert_eq!(shadow_fraction(&Vector3::new(r, 0.0, 0.0), &sun), 1.0);
        assert_eq!(shadow_fraction(&Vector3::new(0.0, r, 0.0), &sun), 1.0);
        assert_eq!(shadow_fraction(&Vector3::new(-r, 0.0, 0.0), &sun), 0.0);
        assert!(shadow_function(&Vector3::new(-r, 0.0, 0.0), &sun) < 0.0);
        assert!(shadow_function(&Vector3::new(0.0, r, 0.0), &sun) > 0.0);
        assert!(umbra_function(&Vector3::new(-r, 0.0, 0.0), &sun) < 0.0);
    }

    #[test]
    fn annular_beyond_umbra_vertex() {
        // On the anti-Sun axis beyond the umbra's vertex (≈ 1.38e9 m) the Earth's disc sits
        // inside the Sun's: ν = 1 − b²/a² with a, b from their definitions.
        let sun = Vector3::new(AU, 0.0, 0.0);
        let d = 3.0e9;
        let nu = shadow_fraction(&Vector3::new(-d, 0.0, 0.0), &sun);
        let a = (SUN_RADIUS_M / (AU + d)).asin();
        let b = (EARTH_SHADOW_RADIUS_M / d).asin();
        assert!((nu - (1.0 - b * b / (a * a))).abs() < 1e-14, "{nu}");
        assert!(umbra_function(&Vector3::new(-d, 0.0, 0.0), &sun) > 0.0);
    }
}
