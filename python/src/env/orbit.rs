//! Orbit propagation of `sim::env::orbit` (SPEC §7–§8, issue 5): `gnc.env.propagate` and
//! the osculating / J2 mean elements. GCRF axes, metres, m/s, seconds; dates are UTC
//! ISO-8601 strings.
use crate::convert::{Finite, rows_out, vec3};
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyString};
use serde_json::{Map, Number, Value};
use sim::env::EnvError;
use sim::env::frames::parse_utc;
use sim::env::orbit::{
    ConstantsOverride, ForceModel, ForceOptions, IntegrationError, KeplerianElements, MeanElements,
    PropagationError, propagate,
};

fn value_err(e: EnvError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn prop_err(e: PropagationError) -> PyErr {
    match e {
        IntegrationError::Model(e) => value_err(e),
        IntegrationError::BadOption { .. } => PyValueError::new_err(e.to_string()),
        other => PyRuntimeError::new_err(other.to_string()),
    }
}

/// A Python mapping/scalar as JSON (bool, int, float, str, None, dict with str keys),
/// refusing anything else with the path of the offending entry.
fn to_json(obj: &Bound<'_, PyAny>, path: &str) -> PyResult<Value> {
    if obj.is_none() {
        return Ok(Value::Null);
    }
    if obj.is_instance_of::<PyBool>() {
        return Ok(Value::Bool(obj.extract::<bool>()?));
    }
    if obj.is_instance_of::<PyInt>() {
        let i: i64 = obj.extract().map_err(|_| {
            PyValueError::new_err(format!("argument `{path}`: integer out of range"))
        })?;
        return Ok(Value::Number(i.into()));
    }
    if obj.is_instance_of::<PyFloat>() || obj.hasattr("__float__")? {
        let x: f64 = obj
            .extract()
            .map_err(|_| PyValueError::new_err(format!("argument `{path}`: expected a number")))?;
        return Number::from_f64(x).map(Value::Number).ok_or_else(|| {
            PyValueError::new_err(format!("argument `{path}` is not finite ({x})"))
        });
    }
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(Value::String(s.extract::<String>()?));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        let mut map = Map::new();
        for (k, v) in d.iter() {
            let key: String = k.extract().map_err(|_| {
                PyValueError::new_err(format!("argument `{path}`: keys must be strings"))
            })?;
            let sub = format!("{path}.{key}");
            map.insert(key, to_json(&v, &sub)?);
        }
        return Ok(Value::Object(map));
    }
    Err(PyValueError::new_err(format!(
        "argument `{path}`: expected a dict, number, bool or str, got {}",
        obj.get_type().name()?
    )))
}

/// The triple returned by `propagate`.
type Rows<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
);

/// Propagates an Earth orbit with the adaptive DOP853 integrator (dense output) and
/// returns one row per output step from 0 to ``duration_s`` inclusive (the last row is
/// ``duration_s`` itself when it is not a multiple of ``output_step_s``).
///
/// Parameters
/// ----------
/// r0_m, v0_m_s : array_like, shape (3,)
///     Initial position (m) and velocity (m/s), GCRF, finite; above the surface.
/// epoch_utc_iso : str
///     Epoch of the initial state, UTC ISO-8601 (``"2015-01-22T08:00:00Z"``).
/// duration_s : float
///     Span (s), in [0, 3.2e8].
/// output_step_s : float
///     Output interval (s), > 0.
/// forces : dict, optional
///     ``{}`` or None: point mass (EGM96 GM). Keys: ``degree`` (0 or 2–36), ``order``
///     (≤ degree; default = degree) of EGM96 (``gravity_model``: ``"egm96"``/``"jgm3"``),
///     ``sun``, ``moon`` (bool), ``drag`` (``{"cd_a_over_m": m²/kg, "atmosphere":
///     "nrlmsise00"|"exponential"}``), ``srp`` (``{"cr_a_over_m": m²/kg}``, conical
///     shadow), ``space_weather`` (``{"f107", "f107a", "ap"}``, default 150/150/4),
///     ``tolerance`` (``{"rtol": 1e-11, "atol": 1e-6}``). ``{"degree": 2, "order": 0}`` is
///     J2 only.
/// constants : dict, optional
///     ``{"mu": m³/s², "re": m, "j2": –}`` overrides of the gravity constants.
///
/// Returns
/// -------
/// (t_s, r_m, v_m_s) : ndarray (n,), ndarray (n, 3), ndarray (n, 3)
///
/// Raises
/// ------
/// ValueError
///     Bad input (names the argument and the allowed range or keys), e.g. an unknown
///     force key, a position below the surface.
/// RuntimeError
///     The integrator failed (step size too small, too many steps).
#[pyfunction]
#[pyo3(signature = (r0_m, v0_m_s, epoch_utc_iso, duration_s, output_step_s, forces=None, constants=None))]
fn env_propagate<'py>(
    py: Python<'py>,
    r0_m: &Bound<'py, PyAny>,
    v0_m_s: &Bound<'py, PyAny>,
    epoch_utc_iso: &str,
    duration_s: f64,
    output_step_s: f64,
    forces: Option<&Bound<'py, PyAny>>,
    constants: Option<&Bound<'py, PyAny>>,
) -> PyResult<Rows<'py>> {
    let r0 = vec3(r0_m, "r0_m", Finite::Required)?;
    let v0 = vec3(v0_m_s, "v0_m_s", Finite::Required)?;
    let epoch = parse_utc("epoch_utc_iso", epoch_utc_iso).map_err(value_err)?;
    let forces = match forces {
        Some(f) if !f.is_none() => to_json(f, "forces")?,
        _ => Value::Object(Map::new()),
    };
    let mut opts = ForceOptions::from_json(&forces).map_err(value_err)?;
    if let Some(c) = constants {
        opts.constants =
            ConstantsOverride::from_json(&to_json(c, "constants")?).map_err(value_err)?;
    }
    let mut model = ForceModel::new(&opts, epoch).map_err(value_err)?;
    let out = py
        .detach(move || {
            propagate(
                &mut model,
                &r0,
                &v0,
                duration_s,
                output_step_s,
                &mut [],
                opts.integrator,
            )
        })
        .map_err(prop_err)?;
    let r: Vec<f64> = out.states.iter().flat_map(|y| [y[0], y[1], y[2]]).collect();
    let v: Vec<f64> = out.states.iter().flat_map(|y| [y[3], y[4], y[5]]).collect();
    Ok((
        PyArray1::from_vec(py, out.t_s),
        rows_out(py, r, 3),
        rows_out(py, v, 3),
    ))
}

/// Osculating Keplerian elements of a GCRF state (two-body, Vallado RV2COE).
///
/// Parameters
/// ----------
/// r_m, v_m_s : array_like, shape (3,)
/// mu_m3_s2 : float, optional
///     Gravitational parameter (default EGM96 3.986004415e14).
///
/// Returns
/// -------
/// dict
///     ``a_m``, ``e``, ``i_deg``, ``raan_deg``, ``argp_deg``, ``true_anomaly_deg``,
///     ``arg_latitude_deg``.
///
/// Raises
/// ------
/// ValueError
///     Non-finite input or a non-elliptic state.
#[pyfunction]
#[pyo3(signature = (r_m, v_m_s, mu_m3_s2=3.986_004_415e14))]
fn env_osculating_elements<'py>(
    py: Python<'py>,
    r_m: &Bound<'py, PyAny>,
    v_m_s: &Bound<'py, PyAny>,
    mu_m3_s2: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let r = vec3(r_m, "r_m", Finite::Required)?;
    let v = vec3(v_m_s, "v_m_s", Finite::Required)?;
    let el = KeplerianElements::from_state(mu_m3_s2, &r, &v).map_err(value_err)?;
    let d = PyDict::new(py);
    d.set_item("a_m", el.a_m)?;
    d.set_item("e", el.e)?;
    d.set_item("i_deg", el.i_rad.to_degrees())?;
    d.set_item("raan_deg", el.raan_rad.to_degrees())?;
    d.set_item("argp_deg", el.argp_rad.to_degrees())?;
    d.set_item("true_anomaly_deg", el.true_anomaly_rad.to_degrees())?;
    d.set_item("arg_latitude_deg", el.arg_latitude_rad().to_degrees())?;
    Ok(d)
}

/// J2 mean elements (osculating minus Kozai's first-order short-period terms) of a GCRF
/// state: the altitude and node without the J2 ripple (residual O(J2²) ≈ tens of metres
/// in ``a_m`` for a 600 km orbit).
///
/// Parameters
/// ----------
/// r_m, v_m_s : array_like, shape (3,)
/// mu_m3_s2, re_m, j2 : float, optional
///     Constants (default EGM96: 3.986004415e14, 6378136.3, 1.0826266835531513e-3).
///
/// Returns
/// -------
/// dict
///     ``a_m``, ``i_deg``, ``raan_deg``, ``e_osc``.
#[pyfunction]
#[pyo3(signature = (r_m, v_m_s, mu_m3_s2=3.986_004_415e14, re_m=6_378_136.3, j2=1.082_626_683_553_151_3e-3))]
fn env_mean_elements<'py>(
    py: Python<'py>,
    r_m: &Bound<'py, PyAny>,
    v_m_s: &Bound<'py, PyAny>,
    mu_m3_s2: f64,
    re_m: f64,
    j2: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let r = vec3(r_m, "r_m", Finite::Required)?;
    let v = vec3(v_m_s, "v_m_s", Finite::Required)?;
    let m = MeanElements::from_state(mu_m3_s2, re_m, j2, &r, &v).map_err(value_err)?;
    let d = PyDict::new(py);
    d.set_item("a_m", m.a_m)?;
    d.set_item("i_deg", m.i_rad.to_degrees())?;
    d.set_item("raan_deg", m.raan_rad.to_degrees())?;
    d.set_item("e_osc", m.e_osc)?;
    Ok(d)
}

/// Adds this area's functions to the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(env_propagate, m)?)?;
    m.add_function(wrap_pyfunction!(env_osculating_elements, m)?)?;
    m.add_function(wrap_pyfunction!(env_mean_elements, m)?)?;
    Ok(())
}
