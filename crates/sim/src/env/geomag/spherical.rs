//! Synthesis of the internal geomagnetic field from Gauss coefficients, in geocentric
//! spherical components and in Earth-fixed Cartesian axes (SPEC §11).
//!
//! Potential (IGRF convention, e.g. Alken et al. 2021, eq. 1; Langel 1987):
//! `V = a Σ_{n=1}^{N} (a/r)^{n+1} Σ_{m=0}^{n} (g_n^m cos mφ + h_n^m sin mφ) P_n^m(cos θ)`,
//! `a = 6371.2 km`, and `B = −∇V`:
//! - `B_r = Σ (n+1) (a/r)^{n+2} Σ (g cos mφ + h sin mφ) P_n^m`,
//! - `B_θ = −Σ (a/r)^{n+2} Σ (g cos mφ + h sin mφ) dP_n^m/dθ`,
//! - `B_φ = −Σ (a/r)^{n+2} Σ m (−g sin mφ + h cos mφ) P_n^m / sin θ`,
//!
//! (θ colatitude, φ east longitude, geocentric; `B_θ` points south). `P_n^m / sin θ` comes
//! from its own recursion ([`SchmidtLegendre::q`]), so the sum is finite at the poles,
//! where the Cartesian vector is the limit along the meridian φ.
use super::coefficients::Coefficients;
use super::legendre::{MAX_DEGREE, for_each_schmidt, tri};
use nalgebra::Vector3;

/// IGRF reference radius `a` (m), the "mean Earth radius" of the Gauss coefficients.
pub const IGRF_REFERENCE_RADIUS_M: f64 = 6_371_200.0;

/// A point in geocentric spherical coordinates by its radius and the cosines/sines of
/// the colatitude θ (`sin θ ≥ 0`) and the east longitude φ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphericalPoint {
    /// Geocentric radius (m).
    pub r_m: f64,
    /// `cos θ` (= `z/r`).
    pub cos_colat: f64,
    /// `sin θ` (= `√(x² + y²)/r`, ≥ 0).
    pub sin_colat: f64,
    /// `cos φ`.
    pub cos_lon: f64,
    /// `sin φ`.
    pub sin_lon: f64,
}

impl SphericalPoint {
    /// From Earth-fixed Cartesian coordinates (m), `r > 0`; on the polar axis φ = 0.
    pub fn from_cartesian(r_m: &Vector3<f64>) -> Self {
        let rho = r_m.x.hypot(r_m.y);
        let r = rho.hypot(r_m.z);
        let (cos_lon, sin_lon) = if rho > 0.0 {
            (r_m.x / rho, r_m.y / rho)
        } else {
            (1.0, 0.0)
        };
        Self {
            r_m: r,
            cos_colat: r_m.z / r,
            sin_colat: rho / r,
            cos_lon,
            sin_lon,
        }
    }

    /// `(r̂, θ̂, φ̂)` in Earth-fixed axes.
    pub fn unit_vectors(&self) -> [Vector3<f64>; 3] {
        let (ct, st, cp, sp) = (self.cos_colat, self.sin_colat, self.cos_lon, self.sin_lon);
        [
            Vector3::new(st * cp, st * sp, ct),
            Vector3::new(ct * cp, ct * sp, -st),
            Vector3::new(-sp, cp, 0.0),
        ]
    }
}

/// `(B_r, B_θ, B_φ)` (nT) of degrees `1..=max_degree` (clamped to 13) at `point`.
pub fn field_spherical_nt(
    coeffs: &impl Coefficients,
    point: &SphericalPoint,
    max_degree: usize,
) -> [f64; 3] {
    let n_max = max_degree.min(MAX_DEGREE);
    // cos mφ, sin mφ by the angle-addition recurrence; (a/r)^{n+2}.
    let mut cos_m = [0.0; MAX_DEGREE + 1];
    let mut sin_m = [0.0; MAX_DEGREE + 1];
    let mut pow = [0.0; MAX_DEGREE + 1];
    cos_m[0] = 1.0;
    let ratio = IGRF_REFERENCE_RADIUS_M / point.r_m;
    pow[0] = ratio * ratio;
    for m in 1..=n_max {
        cos_m[m] = cos_m[m - 1] * point.cos_lon - sin_m[m - 1] * point.sin_lon;
        sin_m[m] = sin_m[m - 1] * point.cos_lon + cos_m[m - 1] * point.sin_lon;
        pow[m] = pow[m - 1] * ratio;
    }
    let (mut b_r, mut b_t, mut b_p) = (0.0, 0.0, 0.0);
    for_each_schmidt(point.cos_colat, point.sin_colat, n_max, |n, m, p, dp, q| {
        let (g, h) = coeffs.gh(tri(n, m));
        let gc = (g * cos_m[m] + h * sin_m[m]) * pow[n];
        let gs = (h * cos_m[m] - g * sin_m[m]) * pow[n];
        b_r += (n as f64 + 1.0) * gc * p;
        b_t -= gc * dp;
        b_p -= m as f64 * gs * q;
    });
    [b_r, b_t, b_p]
}

/// `B` (nT) of degrees `1..=max_degree` in Earth-fixed Cartesian axes at `point`.
pub fn field_cartesian_nt(
    coeffs: &impl Coefficients,
    point: &SphericalPoint,
    max_degree: usize,
) -> Vector3<f64> {
    let [b_r, b_t, b_p] = field_spherical_nt(coeffs, point, max_degree);
    let [e_r, e_t, e_p] = point.unit_vectors();
    e_r * b_r + e_t * b_t + e_p * b_p
}
