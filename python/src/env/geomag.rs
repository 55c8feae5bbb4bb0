//! The IGRF-14 geomagnetic field of `sim::env::geomag` (SPEC §11, issue 5): IAGA V-MOD,
//! Alken et al. 2025, degree 13 with secular variation, valid 1900-01-01 – 2030-01-01 UTC.
use crate::convert::{Finite, vec3, vec3_out};
use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use sim::env::EnvError;
use sim::env::error::{require_finite, require_in_range};
use sim::env::frames::parse_utc;
use sim::env::geomag::{igrf14_itrf_t, igrf14_ned_nt};

/// `ValueError` from a model error; the model's `utc` is the Python argument `utc_iso`.
fn value_error(e: EnvError) -> PyErr {
    let e = match e {
        EnvError::OutOfRange {
            argument: "utc",
            value,
            allowed,
        } => EnvError::OutOfRange {
            argument: "utc_iso",
            value,
            allowed,
        },
        e => e,
    };
    PyValueError::new_err(e.to_string())
}

/// IGRF-14 field in the local geodetic north–east–down frame, nT.
///
/// Parameters
/// ----------
/// utc_iso : str
///     UTC epoch, ISO 8601 (``"2015-01-15T12:00:00Z"``), in
///     [1900-01-01T00:00:00, 2030-01-01T00:00:00]; 2025–2030 uses the predictive secular
///     variation.
/// lat_deg : float
///     Geodetic (WGS84) latitude, degrees in [-90, 90] (at the poles, north is the
///     direction of the meridian ``lon_deg``).
/// lon_deg : float
///     East longitude, degrees (any finite value).
/// alt_m : float
///     Height above the WGS84 ellipsoid, m, ≥ -1000.
///
/// Returns
/// -------
/// ndarray, shape (3,)
///     ``(B_north, B_east, B_down)``, nT.
///
/// Raises
/// ------
/// ValueError
///     An unparsable date, a date outside 1900-01-01 – 2030-01-01 (``utc``), a non-finite
///     value or one outside its range; the message names the argument and the range.
#[pyfunction]
fn env_igrf_ned<'py>(
    py: Python<'py>,
    utc_iso: &str,
    lat_deg: f64,
    lon_deg: f64,
    alt_m: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let epoch = parse_utc("utc_iso", utc_iso).map_err(value_error)?;
    // Checked in the caller's units (degrees) so the message names the Python argument.
    require_in_range("lat_deg", lat_deg, -90.0, 90.0, "deg").map_err(value_error)?;
    require_finite("lon_deg", lon_deg).map_err(value_error)?;
    // `to_radians` of ±90 can round past ±π/2; clamp to the documented range.
    let half_pi = std::f64::consts::FRAC_PI_2;
    let lat_rad = lat_deg.to_radians().clamp(-half_pi, half_pi);
    let b = igrf14_ned_nt(epoch, lat_rad, lon_deg.to_radians(), alt_m).map_err(value_error)?;
    Ok(vec3_out(py, &b))
}

/// IGRF-14 field in Earth-fixed (ITRF) Cartesian axes, tesla.
///
/// Parameters
/// ----------
/// utc_iso : str
///     UTC epoch, ISO 8601, in [1900-01-01T00:00:00, 2030-01-01T00:00:00].
/// r_itrf_m : array_like, shape (3,)
///     Earth-fixed position, m, finite, at most 1 km below the WGS84 ellipsoid (measured
///     along the radius). The geographic poles are fine.
///
/// Returns
/// -------
/// ndarray, shape (3,)
///     ``B`` in ITRF axes, T.
///
/// Raises
/// ------
/// ValueError
///     An unparsable or out-of-range date, a wrong shape, a non-finite entry, or a
///     position below the surface; the message names the argument and the range.
#[pyfunction]
fn env_igrf_itrf<'py>(
    py: Python<'py>,
    utc_iso: &str,
    r_itrf_m: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let epoch = parse_utc("utc_iso", utc_iso).map_err(value_error)?;
    let r = vec3(r_itrf_m, "r_itrf_m", Finite::Required)?;
    let b = igrf14_itrf_t(epoch, &r).map_err(value_error)?;
    Ok(vec3_out(py, &b))
}

/// Adds this area's functions to the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(env_igrf_ned, m)?)?;
    m.add_function(wrap_pyfunction!(env_igrf_itrf, m)?)?;
    Ok(())
}
