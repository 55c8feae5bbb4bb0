//! Earth orientation and WGS84 geodetic coordinates of `sim::env::frames` (SPEC §1, §7):
//! GCRF → ITRF (IAU 2006 precession + IAU 2000B nutation, equinox based), sidereal time,
//! geodetic ↔ ITRF. Dates are UTC ISO-8601 strings (`sim::env::frames::parse_utc`).
use crate::convert::{Finite, mat3_out, vec3, vec3_out};
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use sim::env::EnvError;
use sim::env::error::{require_finite, require_in_range};
use sim::env::frames::{
    EarthOrientation, Geodetic, gast_rad, gcrf_to_itrf, geodetic_from_itrf, gmst_rad,
    itrf_from_geodetic, parse_utc,
};

fn value_err(e: EnvError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// GCRF → ITRF rotation matrix ``M`` (``r_itrf = M @ r_gcrf``): IAU 2006 precession with
/// frame bias, IAU 2000B nutation, GAST (IAU 2006 GMST + 2000B equation of the equinoxes),
/// polar motion — equinox based, ``W R3(GAST) NPB``. Agrees with ERFA ``eraC2t06a``
/// (IAU 2006/2000A) to < 1 mas over 1980–2050.
///
/// Parameters
/// ----------
/// utc_iso : str
///     UTC date/time, ``YYYY-MM-DD[Thh:mm[:ss[.fff]]][Z]``.
/// dut1_s : float, optional
///     UT1 − UTC (s, IERS Bulletin A), in [-1, 1]. Default 0: the Earth's angle is then
///     off by ``ω·dut1`` (≈ ``|dut1|`` × 465 m/s along the equator at the surface).
/// xp_rad, yp_rad : float, optional
///     Pole coordinates (rad), each in [-9.7e-6, 9.7e-6] (±2″). Default 0: ≈ 10 m at the
///     surface (0.3″).
///
/// Returns
/// -------
/// ndarray, shape (3, 3)
///
/// Raises
/// ------
/// ValueError
///     Unparseable date or an EOP value out of range (the message names the argument).
#[pyfunction]
#[pyo3(signature = (utc_iso, dut1_s = 0.0, xp_rad = 0.0, yp_rad = 0.0))]
fn env_gcrf_to_itrf<'py>(
    py: Python<'py>,
    utc_iso: &str,
    dut1_s: f64,
    xp_rad: f64,
    yp_rad: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let epoch = parse_utc("utc_iso", utc_iso).map_err(value_err)?;
    let eop = EarthOrientation::new(dut1_s, xp_rad, yp_rad).map_err(value_err)?;
    Ok(mat3_out(py, &gcrf_to_itrf(epoch, &eop)))
}

/// Greenwich mean sidereal time (rad, in [0, 2π)), IAU 2006 (ERFA ``eraGmst06``).
///
/// Parameters
/// ----------
/// utc_iso : str
///     UTC date/time.
/// dut1_s : float, optional
///     UT1 − UTC (s), in [-1, 1]; default 0.
///
/// Returns
/// -------
/// float
#[pyfunction]
#[pyo3(signature = (utc_iso, dut1_s = 0.0))]
fn env_gmst(utc_iso: &str, dut1_s: f64) -> PyResult<f64> {
    let epoch = parse_utc("utc_iso", utc_iso).map_err(value_err)?;
    let eop = EarthOrientation::new(dut1_s, 0.0, 0.0).map_err(value_err)?;
    Ok(gmst_rad(epoch, &eop))
}

/// Greenwich apparent sidereal time (rad, in [0, 2π)): IAU 2006 GMST + IAU 2000B equation
/// of the equinoxes (with the complementary terms).
///
/// Parameters
/// ----------
/// utc_iso : str
///     UTC date/time.
/// dut1_s : float, optional
///     UT1 − UTC (s), in [-1, 1]; default 0.
///
/// Returns
/// -------
/// float
#[pyfunction]
#[pyo3(signature = (utc_iso, dut1_s = 0.0))]
fn env_gast(utc_iso: &str, dut1_s: f64) -> PyResult<f64> {
    let epoch = parse_utc("utc_iso", utc_iso).map_err(value_err)?;
    let eop = EarthOrientation::new(dut1_s, 0.0, 0.0).map_err(value_err)?;
    Ok(gast_rad(epoch, &eop))
}

/// ITRF position (m) of a WGS84 geodetic point.
///
/// Parameters
/// ----------
/// lat_deg : float
///     Geodetic latitude (deg), in [-90, 90].
/// lon_deg : float
///     Longitude (deg, east positive), finite.
/// alt_m : float
///     Height above the ellipsoid (m), finite.
///
/// Returns
/// -------
/// ndarray, shape (3,)
#[pyfunction]
fn env_geodetic_to_itrf<'py>(
    py: Python<'py>,
    lat_deg: f64,
    lon_deg: f64,
    alt_m: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    require_in_range("lat_deg", lat_deg, -90.0, 90.0, "deg").map_err(value_err)?;
    require_finite("lon_deg", lon_deg).map_err(value_err)?;
    require_finite("alt_m", alt_m).map_err(value_err)?;
    let g = Geodetic {
        lat_rad: lat_deg.to_radians(),
        lon_rad: lon_deg.to_radians(),
        alt_m,
    };
    Ok(vec3_out(py, &itrf_from_geodetic(&g)))
}

/// WGS84 geodetic coordinates of an ITRF position: closed form (Vermeille 2011 /
/// Karney), valid from the Earth's centre to beyond GEO.
///
/// Parameters
/// ----------
/// r_itrf_m : array_like, shape (3,)
///     ITRF position (m), finite.
///
/// Returns
/// -------
/// tuple of float
///     ``(lat_deg, lon_deg, alt_m)``, longitude in [-180, 180].
#[pyfunction]
fn env_itrf_to_geodetic(r_itrf_m: &Bound<'_, PyAny>) -> PyResult<(f64, f64, f64)> {
    let r = vec3(r_itrf_m, "r_itrf_m", Finite::Required)?;
    let g = geodetic_from_itrf(&r);
    Ok((g.lat_rad.to_degrees(), g.lon_rad.to_degrees(), g.alt_m))
}

/// Adds this area's functions to the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(env_gcrf_to_itrf, m)?)?;
    m.add_function(wrap_pyfunction!(env_gmst, m)?)?;
    m.add_function(wrap_pyfunction!(env_gast, m)?)?;
    m.add_function(wrap_pyfunction!(env_geodetic_to_itrf, m)?)?;
    m.add_function(wrap_pyfunction!(env_itrf_to_geodetic, m)?)?;
    Ok(())
}
