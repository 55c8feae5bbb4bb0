//! The IGRF-14 field in inertial (GCRF) axes: the field is Earth-fixed, so the position is
//! rotated into ITRF and the field back (SPEC §7, §11; issue 5 "in NED and in
//! inertial/body axes").
//!
//! `M = gcrf_to_itrf(epoch, eop)` (IAU 2006/2000B, [`crate::env::frames`]),
//! `b_gcrf = Mᵀ B_itrf(M r_gcrf)`. Body axes follow with the attitude:
//! `b_body = C_bi b_gcrf` (`C_bi` inertial → body). The frame error (2000B nutation
//! < 1 mas, ΔUT1 and polar motion zero by default: ≲ 0.9″ ≈ 4 µrad) rotates `B` by
//! ≲ 4 µrad, i.e. ≲ 0.2 nT of a 50 µT field, far below IGRF's own ~100 nT accuracy.
use super::igrf14_itrf_t;
use crate::env::EnvError;
use crate::env::error::require_finite;
use crate::env::frames::{EarthOrientation, gcrf_to_itrf};
use hifitime::Epoch;
use nalgebra::Vector3;

/// IGRF-14 field (tesla) in GCRF axes at the inertial position `r_gcrf_m` (m).
///
/// Errors: [`EnvError::NotFinite`] (`r_gcrf_m`), the checks of `eop`
/// (`EarthOrientation::validate`), and those of [`igrf14_itrf_t`] (`utc`, and
/// `r_itrf_m` for a position below the surface).
pub fn igrf14_gcrf_t(
    epoch: Epoch,
    r_gcrf_m: &Vector3<f64>,
    eop: &EarthOrientation,
) -> Result<Vector3<f64>, EnvError> {
    for x in r_gcrf_m.iter() {
        require_finite("r_gcrf_m", *x)?;
    }
    eop.validate()?;
    let m = gcrf_to_itrf(epoch, eop);
    let b_itrf = igrf14_itrf_t(epoch, &(m * r_gcrf_m))?;
    Ok(m.transpose() * b_itrf)
}
