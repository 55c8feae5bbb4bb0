//! Atmospheric density of `sim::env::atmosphere` (SPEC §7, issue 5): NRLMSISE-00
//! (Picone et al. 2002) and the exponential model of Vallado (2013) table 8-4.
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use sim::env::EnvError;
use sim::env::atmosphere::{ExponentialAtmosphere, SpaceWeather, nrlmsise00_density_kg_m3};
use sim::env::error::require_in_range;
use sim::env::frames::parse_utc;

fn value_error(e: EnvError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// NRLMSISE-00 total mass density (anomalous oxygen included, the reference's ``gtd7d``),
/// kg/m³, at a geodetic (WGS84) position.
///
/// Parameters
/// ----------
/// utc_iso : str
///     UTC epoch, ISO 8601 (``"2015-01-22T08:00:00Z"``); the model uses its day of year and
///     UT seconds, and the local solar time ``UT/3600 + lon/15`` h.
/// lat_deg : float
///     Geodetic latitude, degrees in [-90, 90].
/// lon_deg : float
///     East longitude, degrees (any finite value).
/// alt_m : float
///     Altitude above the WGS84 ellipsoid, m in [0, 1e6].
/// f107 : float, default 150
///     Previous day's daily F10.7 solar flux, sfu in [50, 400].
/// f107a : float, default 150
///     81-day centred average F10.7, sfu in [50, 400].
/// ap : float, default 4
///     Daily planetary Ap index in [0, 400] (daily-Ap mode).
///
/// Returns
/// -------
/// float
///     Total mass density, kg/m³.
///
/// Raises
/// ------
/// ValueError
///     An unparsable date, a non-finite value or a value outside its range; the message
///     names the argument and the allowed range.
#[pyfunction]
#[pyo3(signature = (utc_iso, lat_deg, lon_deg, alt_m, f107=150.0, f107a=150.0, ap=4.0))]
fn env_nrlmsise00_density(
    utc_iso: &str,
    lat_deg: f64,
    lon_deg: f64,
    alt_m: f64,
    f107: f64,
    f107a: f64,
    ap: f64,
) -> PyResult<f64> {
    let epoch = parse_utc("utc_iso", utc_iso).map_err(value_error)?;
    // Checked in the caller's units (degrees) so the message names the Python argument.
    require_in_range("lat_deg", lat_deg, -90.0, 90.0, "deg").map_err(value_error)?;
    sim::env::error::require_finite("lon_deg", lon_deg).map_err(value_error)?;
    let sw = SpaceWeather { f107, f107a, ap };
    nrlmsise00_density_kg_m3(
        epoch,
        lat_deg.to_radians(),
        lon_deg.to_radians(),
        alt_m,
        &sw,
    )
    .map_err(value_error)
}

/// Exponential-model density (Vallado 2013, table 8-4), kg/m³.
///
/// Parameters
/// ----------
/// alt_m : float
///     Altitude, m in [0, 1e6].
///
/// Returns
/// -------
/// float
///     Density, kg/m³.
///
/// Raises
/// ------
/// ValueError
///     A non-finite ``alt_m`` or one outside [0, 1e6] m.
#[pyfunction]
fn env_exponential_density(alt_m: f64) -> PyResult<f64> {
    ExponentialAtmosphere::density_kg_m3(alt_m).map_err(value_error)
}

/// Adds this area's functions to the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(env_nrlmsise00_density, m)?)?;
    m.add_function(wrap_pyfunction!(env_exponential_density, m)?)?;
    Ok(())
}
