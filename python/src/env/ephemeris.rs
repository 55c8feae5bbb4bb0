//! Sun and Moon positions of `sim::env::ephemeris` (SPEC §7): geometric geocentric, GCRF
//! axes, metres. Dates are UTC ISO-8601 strings (`sim::env::frames::parse_utc`), refused
//! outside the validated span 1900–2100 (Julian years TT).
use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use sim::env::EnvError;
use sim::env::ephemeris::{check_epoch, moon_position_gcrf_m, sun_position_gcrf_m};
use sim::env::frames::parse_utc;

fn value_err(e: EnvError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn out<'py>(py: Python<'py>, r: &nalgebra::Vector3<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, &[r.x, r.y, r.z])
}

/// Geometric geocentric position of the Sun in GCRF (m): truncated VSOP87A (94 terms);
/// vs JPL DE421 over 1950–2050: 2.1″ max, 0.67″ RMS in direction, ≤ 900 km in distance.
///
/// Parameters
/// ----------
/// utc_iso : str
///     UTC date/time, ``YYYY-MM-DD[Thh:mm[:ss[.fff]]][Z]``, between 1900 and 2100.
///
/// Returns
/// -------
/// ndarray, shape (3,)
///
/// Raises
/// ------
/// ValueError
///     Unparseable date, or a date outside 1900–2100.
#[pyfunction]
fn env_sun_position_gcrf<'py>(
    py: Python<'py>,
    utc_iso: &str,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let epoch = parse_utc("utc_iso", utc_iso).map_err(value_err)?;
    let epoch = check_epoch("utc_iso", epoch).map_err(value_err)?;
    Ok(out(py, &sun_position_gcrf_m(epoch)))
}

/// Geometric geocentric position of the Moon in GCRF (m): Meeus ch. 47 (ELP-2000/82
/// truncated); vs JPL DE421 over 1950–2050: 12.3″ max, 3.0″ RMS in direction, ≤ 13 km in
/// distance.
///
/// Parameters
/// ----------
/// utc_iso : str
///     UTC date/time, ``YYYY-MM-DD[Thh:mm[:ss[.fff]]][Z]``, between 1900 and 2100.
///
/// Returns
/// -------
/// ndarray, shape (3,)
///
/// Raises
/// ------
/// ValueError
///     Unparseable date, or a date outside 1900–2100.
#[pyfunction]
fn env_moon_position_gcrf<'py>(
    py: Python<'py>,
    utc_iso: &str,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let epoch = parse_utc("utc_iso", utc_iso).map_err(value_err)?;
    let epoch = check_epoch("utc_iso", epoch).map_err(value_err)?;
    Ok(out(py, &moon_position_gcrf_m(epoch)))
}

/// Adds this area's functions to the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(env_sun_position_gcrf, m)?)?;
    m.add_function(wrap_pyfunction!(env_moon_position_gcrf, m)?)?;
    Ok(())
}
