//! Spherical-harmonic Earth gravity of `sim::env::gravity` (SPEC §7, issue 5): embedded
//! EGM96 (Lemoine et al. 1998, NASA/TP-1998-206861) and JGM3 (Tapley et al. 1996) to
//! degree/order 36, Cunningham/Montenbruck–Gill recursion (pole-safe).
use crate::convert::{Finite, vec3, vec3_out};
use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use sim::env::gravity::{GravityModel, MAX_DEGREE};

fn value_error(e: sim::env::EnvError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A truncation argument as an integer in `[lo, hi]`, else `ValueError` naming it.
fn truncation(name: &str, value: &Bound<'_, PyAny>, lo: i64, hi: i64) -> PyResult<usize> {
    let v: i64 = value.extract().map_err(|_| {
        PyValueError::new_err(format!(
            "argument `{name}`: expected an integer in [{lo}, {hi}]"
        ))
    })?;
    if (lo..=hi).contains(&v) {
        Ok(v as usize)
    } else {
        Err(PyValueError::new_err(format!(
            "argument `{name}` = {v} is outside the allowed range [{lo}, {hi}]"
        )))
    }
}

/// Earth gravitational acceleration in Earth-fixed (ITRF) axes, m/s² — central term plus
/// the fully normalised spherical harmonics of EGM96 (or JGM3) to ``degree``/``order``,
/// with the model's own constants ``GM = 3.986004415e14 m³/s²``, ``R = 6378136.3 m``.
///
/// Evaluated by the Cunningham (Montenbruck & Gill, *Satellite Orbits* §3.2.5) recursion
/// in Cartesian coordinates: no singularity at the poles. EGM96 is tide-free.
///
/// Parameters
/// ----------
/// r_itrf_m : array_like, shape (3,)
///     Position in ITRF axes (m), finite, on or outside the WGS84 ellipsoid.
/// degree : int, optional
///     Highest degree, in [0, 36] (default 8; 0 is the point mass, 2 with ``order=0`` J2).
/// order : int, optional
///     Highest order, in [0, degree] (default: ``degree``).
/// model : str, optional
///     ``"egm96"`` (default) or ``"jgm3"``.
///
/// Returns
/// -------
/// ndarray, shape (3,)
///     Acceleration (m/s², ITRF axes).
///
/// Raises
/// ------
/// ValueError
///     A wrong shape, a non-finite component, a position below the WGS84 surface, a degree
///     or order out of range, or an unknown model; the message names the argument.
#[pyfunction]
#[pyo3(signature = (r_itrf_m, degree = None, order = None, model = "egm96"))]
fn env_gravity_acceleration_itrf<'py>(
    py: Python<'py>,
    r_itrf_m: &Bound<'py, PyAny>,
    degree: Option<&Bound<'py, PyAny>>,
    order: Option<&Bound<'py, PyAny>>,
    model: &str,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let r = vec3(r_itrf_m, "r_itrf_m", Finite::Required)?;
    let n = match degree {
        Some(d) => truncation("degree", d, 0, MAX_DEGREE as i64)?,
        None => 8,
    };
    let m = match order {
        Some(o) => truncation("order", o, 0, n as i64)?,
        None => n,
    };
    let g = match model {
        "egm96" => GravityModel::egm96(n, m),
        "jgm3" => GravityModel::jgm3(n, m),
        other => {
            return Err(PyValueError::new_err(format!(
                "argument `model`: unknown gravity model `{other}` (allowed: \"egm96\", \"jgm3\")"
            )));
        }
    }
    .map_err(value_error)?;
    let a = g.checked_acceleration_itrf_m_s2(&r).map_err(value_error)?;
    Ok(vec3_out(py, &a))
}

/// Adds this area's functions to the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(env_gravity_acceleration_itrf, m)?)?;
    Ok(())
}
