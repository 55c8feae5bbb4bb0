//! The geomagnetic main field of IGRF-14 to degree 13 with secular variation (SPEC §7,
//! §11: "geomagnetic field (IGRF, full degree, secular variation; coefficients are public
//! data)"; issue 5).
//!
//! Model: International Geomagnetic Reference Field, 14th generation (IAGA Division V
//! Working Group V-MOD; Alken et al. 2025, *IGRF-14*, <https://doi.org/10.5281/zenodo.14012302>),
//! Schmidt semi-normalised Gauss coefficients 1900.0–2025.0 every 5 years plus the
//! 2025–2030 secular variation, embedded from `crates/sim/data/igrf14.shc`.
//!
//! - [`shc`]: the coefficient file, parsed once; a defect is [`EnvError::Data`].
//! - [`coefficients`]: time interpolation/extrapolation, validity 1900-01-01 – 2030-01-01.
//! - [`legendre`]: Schmidt semi-normalised `P_n^m`, `dP_n^m/dθ`, pole-safe `P_n^m/sin θ`.
//! - [`spherical`]: `B = −∇V` in geocentric spherical and Earth-fixed Cartesian axes.
//! - [`geodetic`]: WGS84 geodetic ↔ geocentric position and field rotation to NED.
//! - [`inertial`]: the field in GCRF axes.
//!
//! Public entry points: [`igrf14_ned_nt`] (geodetic NED, nT), [`igrf14_itrf_t`]
//! (Earth-fixed Cartesian, T), [`igrf14_itrf_to_degree_t`] and [`igrf14_gcrf_t`] (GCRF, T).
//!
//! **Inertial and body axes.** IGRF is an Earth-fixed field; for a position in GCRF,
//! `M = frames::gcrf_to_itrf(epoch, &eop)` (`r_itrf = M r_gcrf`), then
//! `b_gcrf = Mᵀ igrf14_itrf_t(epoch, &(M r_gcrf))`, and in body axes `b_body = C_bi b_gcrf`
//! with the attitude `C_bi` (inertial → body); [`igrf14_gcrf_t`] does the first two steps.
//!
//! Validation (tests in `crates/sim/tests/env_geomag.rs`): against `ppigrf` 2.1
//! (IGRF-14) at the ground, 600 km and GEO, and by the properties `∇·B = 0`,
//! `∇×B = 0`, and the degree-1 dipole closed form.
pub mod coefficients;
pub mod geodetic;
pub mod inertial;
pub mod legendre;
pub mod shc;
pub mod spherical;

pub use coefficients::{
    CoefficientInterval, Coefficients, GaussCoefficients, IGRF14_VALIDITY, igrf14_coefficients,
    igrf14_interval,
};
pub use inertial::igrf14_gcrf_t;
pub use legendre::MAX_DEGREE;
pub use spherical::IGRF_REFERENCE_RADIUS_M;

use crate::env::EnvError;
use crate::env::error::{require_finite, require_in_range};
use geodetic::{GeodeticPoint, radial_height_m};
use hifitime::Epoch;
use nalgebra::Vector3;
use spherical::{SphericalPoint, field_cartesian_nt, field_spherical_nt};

/// Lowest altitude accepted (m above the WGS84 ellipsoid): 1 km below it.
pub const MIN_ALT_M: f64 = -1000.0;

fn require_altitude(argument: &'static str, alt_m: f64) -> Result<(), EnvError> {
    if alt_m.is_nan() || alt_m < MIN_ALT_M {
        return Err(EnvError::BelowSurface {
            argument,
            alt_m,
            min_alt_m: MIN_ALT_M,
        });
    }
    Ok(())
}

/// IGRF-14 field (nT) in the geodetic north–east–down frame at WGS84 geodetic latitude
/// `lat_rad` ∈ [−π/2, π/2], longitude `lon_rad` (east, any finite value) and height
/// `alt_m` ≥ −1000 m, at `epoch` ∈ [1900-01-01, 2030-01-01] UTC.
///
/// At the poles, north is the direction of the meridian `lon_rad` (the limit along it).
/// Errors: [`EnvError::OutOfRange`] (`utc`, `lat_rad`), [`EnvError::NotFinite`],
/// [`EnvError::BelowSurface`] (`alt_m`).
pub fn igrf14_ned_nt(
    epoch: Epoch,
    lat_rad: f64,
    lon_rad: f64,
    alt_m: f64,
) -> Result<Vector3<f64>, EnvError> {
    let half_pi = std::f64::consts::FRAC_PI_2;
    require_in_range("lat_rad", lat_rad, -half_pi, half_pi, "rad")?;
    require_finite("lon_rad", lon_rad)?;
    require_finite("alt_m", alt_m)?;
    require_altitude("alt_m", alt_m)?;
    let coeffs = igrf14_interval(epoch)?;
    let point = GeodeticPoint::new(lat_rad, lon_rad, alt_m);
    let b = field_spherical_nt(&coeffs, &point.spherical, MAX_DEGREE);
    Ok(point.ned_from_spherical(b))
}

/// IGRF-14 field (tesla) in Earth-fixed Cartesian (ITRF) axes at `r_itrf_m` (m), degree 13.
///
/// Finite everywhere above the surface, poles included. Errors: [`EnvError::NotFinite`]
/// (`r_itrf_m`), [`EnvError::BelowSurface`] (`r_itrf_m`, height below −1 km, measured
/// radially above the ellipsoid), [`EnvError::OutOfRange`] (`utc`).
pub fn igrf14_itrf_t(epoch: Epoch, r_itrf_m: &Vector3<f64>) -> Result<Vector3<f64>, EnvError> {
    igrf14_itrf_to_degree_t(epoch, r_itrf_m, MAX_DEGREE)
}

/// As [`igrf14_itrf_t`] with the expansion truncated at `max_degree` ∈ [1, 13].
pub fn igrf14_itrf_to_degree_t(
    epoch: Epoch,
    r_itrf_m: &Vector3<f64>,
    max_degree: usize,
) -> Result<Vector3<f64>, EnvError> {
    if !(1..=MAX_DEGREE).contains(&max_degree) {
        return Err(EnvError::OutOfRange {
            argument: "max_degree",
            value: max_degree as f64,
            allowed: format!("[1, {MAX_DEGREE}]"),
        });
    }
    for x in r_itrf_m.iter() {
        require_finite("r_itrf_m", *x)?;
    }
    require_altitude("r_itrf_m", radial_height_m(r_itrf_m))?;
    let coeffs = igrf14_interval(epoch)?;
    let point = SphericalPoint::from_cartesian(r_itrf_m);
    Ok(field_cartesian_nt(&coeffs, &point, max_degree) * 1e-9)
}
