//! Surface forces of `sim::env::surface` (SPEC §7, issue 5): the conical Earth shadow
//! (Montenbruck & Gill §3.4.2), flat-plate drag and solar radiation pressure with their
//! torques on a plate model (EO's by default), and the cannonball forms.
use crate::convert::{Finite, vec3, vec3_out};
use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sim::env::EnvError;
use sim::env::error::{require_finite, require_in_range};
use sim::env::surface::{
    Plate, PlateModel, SunTrackingPanel, atmosphere_relative_velocity,
    cannonball_drag_acceleration_m_s2, cannonball_srp_acceleration_m_s2, drag_force_torque_body,
    shadow_fraction, shadow_function, srp_force_torque_body, umbra_function,
};

/// Two arrays of shape (3,) returned together (force, torque).
type Pair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

fn value_error(e: EnvError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn finite3(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<nalgebra::Vector3<f64>> {
    vec3(obj, name, Finite::Required)
}

/// Fraction of the solar disc seen from a satellite (1 sunlit, 0 umbra, between in the
/// penumbra): conical Earth shadow of Montenbruck & Gill, *Satellite Orbits* §3.4.2, with
/// the IAU 2015 solar radius 695 700 km and the WGS84 equatorial radius for the Earth.
///
/// Parameters
/// ----------
/// r_sat_m : array_like, shape (3,)
///     Geocentric satellite position (m, GCRF), finite.
/// r_sun_m : array_like, shape (3,)
///     Geocentric Sun position (m, same axes), finite, farther than the solar radius.
///
/// Returns
/// -------
/// float
///     Shadow fraction ν in [0, 1].
///
/// Raises
/// ------
/// ValueError
///     A wrong shape, a non-finite entry, or ``|r_sun_m − r_sat_m|`` within the solar radius.
#[pyfunction]
fn env_shadow_fraction(r_sat_m: &Bound<'_, PyAny>, r_sun_m: &Bound<'_, PyAny>) -> PyResult<f64> {
    let (r, s) = shadow_args(r_sat_m, r_sun_m)?;
    Ok(shadow_fraction(&r, &s))
}

/// Penumbra event function ``c − (a + b)`` (rad; apparent Earth–Sun separation minus the
/// sum of the apparent radii): continuous, positive in full sunlight, negative in penumbra
/// or umbra; zero at eclipse entry and exit. Arguments as :func:`shadow_fraction`.
#[pyfunction]
fn env_shadow_function(r_sat_m: &Bound<'_, PyAny>, r_sun_m: &Bound<'_, PyAny>) -> PyResult<f64> {
    let (r, s) = shadow_args(r_sat_m, r_sun_m)?;
    Ok(shadow_function(&r, &s))
}

/// Umbra event function ``c − (b − a)`` (rad): negative inside the umbra (ν = 0), positive
/// outside; zero at total-eclipse entry and exit. Arguments as :func:`shadow_fraction`.
#[pyfunction]
fn env_umbra_function(r_sat_m: &Bound<'_, PyAny>, r_sun_m: &Bound<'_, PyAny>) -> PyResult<f64> {
    let (r, s) = shadow_args(r_sat_m, r_sun_m)?;
    Ok(umbra_function(&r, &s))
}

fn shadow_args(
    r_sat_m: &Bound<'_, PyAny>,
    r_sun_m: &Bound<'_, PyAny>,
) -> PyResult<(nalgebra::Vector3<f64>, nalgebra::Vector3<f64>)> {
    let r = finite3(r_sat_m, "r_sat_m")?;
    let s = finite3(r_sun_m, "r_sun_m")?;
    let d = (s - r).norm();
    if d <= sim::env::surface::SUN_RADIUS_M {
        return Err(PyValueError::new_err(format!(
            "argument `r_sun_m`: the Sun must be farther than its radius ({} m) from the \
             satellite, got |r_sun_m − r_sat_m| = {d} m",
            sim::env::surface::SUN_RADIUS_M
        )));
    }
    Ok((r, s))
}

/// A plate model: body plates (one-sided, outward normals) plus solar panels turned about
/// one body axis so their normal is the one closest to the Sun (two-sided), and the drag
/// coefficient (SPEC §7–§8).
///
/// Parameters
/// ----------
/// plates : sequence of dict
///     Body plates, each with exactly the keys ``area_m2`` (> 0), ``normal_body`` (unit,
///     shape (3,)), ``centre_of_pressure_body_m`` (shape (3,), m, about the body origin),
///     ``specular`` and ``diffuse`` (fractions in [0, 1], sum ≤ 1; absorbed is the rest).
/// panels : sequence of dict, default ()
///     Sun-tracking panels, each with the keys of a plate except ``normal_body``, plus
///     ``axis_body`` (unit rotation axis) and ``reference_normal_body`` (unit, ⊥ axis; used
///     when the Sun lies on the axis).
/// cd : float, default 2.2
///     Free-molecular drag coefficient, in (0, 10].
///
/// Raises
/// ------
/// ValueError
///     A missing or unknown key, a wrong shape, a non-unit normal or axis, a coefficient
///     out of range, or no plate at all; the message names the field.
#[pyclass(module = "gnc._gnc", name = "env_PlateModel", frozen)]
pub struct PyPlateModel {
    inner: PlateModel,
}

const PLATE_KEYS: [&str; 5] = [
    "area_m2",
    "normal_body",
    "centre_of_pressure_body_m",
    "specular",
    "diffuse",
];
const PANEL_KEYS: [&str; 6] = [
    "area_m2",
    "axis_body",
    "reference_normal_body",
    "centre_of_pressure_body_m",
    "specular",
    "diffuse",
];

fn dict_fields<'py>(
    obj: &Bound<'py, PyAny>,
    what: &str,
    index: usize,
    keys: &[&str],
) -> PyResult<Bound<'py, PyDict>> {
    let d = obj.cast::<PyDict>().map_err(|_| {
        PyValueError::new_err(format!(
            "{what}[{index}]: expected a dict with keys {keys:?}"
        ))
    })?;
    for k in d.keys() {
        let k: String = k.extract()?;
        if !keys.contains(&k.as_str()) {
            return Err(PyValueError::new_err(format!(
                "{what}[{index}]: unknown key `{k}` (allowed: {keys:?})"
            )));
        }
    }
    for k in keys {
        if d.get_item(k)?.is_none() {
            return Err(PyValueError::new_err(format!(
                "{what}[{index}]: missing key `{k}` (required: {keys:?})"
            )));
        }
    }
    Ok(d.clone())
}

fn field<'py>(d: &Bound<'py, PyDict>, key: &str) -> PyResult<Bound<'py, PyAny>> {
    d.get_item(key)?
        .ok_or_else(|| PyValueError::new_err(format!("missing key `{key}`")))
}

fn with_context(what: &str, index: usize, e: PyErr, py: Python<'_>) -> PyErr {
    PyValueError::new_err(format!("{what}[{index}]: {}", e.value(py)))
}

#[pymethods]
impl PyPlateModel {
    #[new]
    #[pyo3(signature = (plates, panels=None, cd=2.2))]
    fn new(
        py: Python<'_>,
        plates: &Bound<'_, PyAny>,
        panels: Option<&Bound<'_, PyAny>>,
        cd: f64,
    ) -> PyResult<Self> {
        let mut body = Vec::new();
        for (i, item) in plates.try_iter()?.enumerate() {
            let item = item?;
            let d = dict_fields(&item, "plates", i, &PLATE_KEYS)?;
            let plate = (|| -> PyResult<Plate> {
                Plate::new(
                    field(&d, "area_m2")?.extract()?,
                    finite3(&field(&d, "normal_body")?, "normal_body")?,
                    finite3(
                        &field(&d, "centre_of_pressure_body_m")?,
                        "centre_of_pressure_body_m",
                    )?,
                    field(&d, "specular")?.extract()?,
                    field(&d, "diffuse")?.extract()?,
                )
                .map_err(value_error)
            })()
            .map_err(|e| with_context("plates", i, e, py))?;
            body.push(plate);
        }
        let mut tracking = Vec::new();
        if let Some(panels) = panels.filter(|p| !p.is_none()) {
            for (i, item) in panels.try_iter()?.enumerate() {
                let item = item?;
                let d = dict_fields(&item, "panels", i, &PANEL_KEYS)?;
                let panel = (|| -> PyResult<SunTrackingPanel> {
                    SunTrackingPanel::new(
                        finite3(&field(&d, "axis_body")?, "axis_body")?,
                        finite3(
                            &field(&d, "reference_normal_body")?,
                            "reference_normal_body",
                        )?,
                        field(&d, "area_m2")?.extract()?,
                        finite3(
                            &field(&d, "centre_of_pressure_body_m")?,
                            "centre_of_pressure_body_m",
                        )?,
                        field(&d, "specular")?.extract()?,
                        field(&d, "diffuse")?.extract()?,
                    )
                    .map_err(value_error)
                })()
                .map_err(|e| with_context("panels", i, e, py))?;
                tracking.push(panel);
            }
        }
        let inner = PlateModel::new(body, tracking)
            .and_then(|m| m.with_drag_coefficient(cd))
            .map_err(value_error)?;
        Ok(Self { inner })
    }

    /// EO's satellite (SPEC §8): a 2.0 × 1.6 × 1.4 m box bus centred on the body origin
    /// (x along-track, y orbit normal, z zenith; MLI ρ_s = ρ_d = 0.2) and two 2.5 m × 10 m
    /// panels (25 m² each, centres of pressure at y = ±6.3 m, ρ_s = ρ_d = 0.1) turning about
    /// body y; ``cd`` = 2.2.
    ///
    /// Returns
    /// -------
    /// env_PlateModel
    #[staticmethod]
    fn eo_default() -> Self {
        Self {
            inner: PlateModel::eo_default(),
        }
    }

    /// Drag coefficient ``C_d``.
    #[getter]
    fn cd(&self) -> f64 {
        self.inner.drag_coefficient()
    }

    /// Total plate area (m², panels counted once).
    #[getter]
    fn total_area_m2(&self) -> f64 {
        self.inner.total_area_m2()
    }

    /// Area (m²) seen by a flow along ``dir_body``, the panels turned to ``sun_dir_body``
    /// (both shape (3,), finite; ``dir_body`` non-zero).
    fn projected_area_m2(
        &self,
        dir_body: &Bound<'_, PyAny>,
        sun_dir_body: &Bound<'_, PyAny>,
    ) -> PyResult<f64> {
        let d = finite3(dir_body, "dir_body")?;
        if d.norm() == 0.0 {
            return Err(PyValueError::new_err(
                "argument `dir_body`: expected a non-zero vector",
            ));
        }
        let e = finite3(sun_dir_body, "sun_dir_body")?;
        Ok(self.inner.projected_area_m2(&d, &e))
    }

    /// Panel normals (unit, body axes), shape (n_panels, 3), for the Sun direction
    /// ``sun_dir_body``.
    fn panel_normals_body<'py>(
        &self,
        py: Python<'py>,
        sun_dir_body: &Bound<'_, PyAny>,
    ) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        let e = finite3(sun_dir_body, "sun_dir_body")?;
        let values = self
            .inner
            .panels()
            .iter()
            .flat_map(|p| {
                let n = p.normal_body(&e);
                [n.x, n.y, n.z]
            })
            .collect();
        Ok(crate::convert::rows_out(py, values, 3))
    }

    fn __repr__(&self) -> String {
        format!(
            "env_PlateModel({} body plates, {} panels, cd={}, total_area_m2={})",
            self.inner.body_plates().len(),
            self.inner.panels().len(),
            self.inner.drag_coefficient(),
            self.inner.total_area_m2()
        )
    }
}

fn model_or_eo(model: Option<&Bound<'_, PyPlateModel>>) -> PlateModel {
    model.map_or_else(PlateModel::eo_default, |m| m.get().inner.clone())
}

/// Free-molecular flat-plate drag and its torque, body axes: each plate whose face meets
/// the flow takes ``F = −½ ρ C_d A (n·v̂) |v|² v̂`` at its centre of pressure (either face
/// of a panel), ``M = Σ (r_cp − com) × F``.
///
/// Parameters
/// ----------
/// v_rel_body_m_s : array_like, shape (3,)
///     Velocity relative to the atmosphere (m/s, body axes); see
///     :func:`atmosphere_relative_velocity`.
/// rho_kg_m3 : float
///     Density (kg/m³), finite and ≥ 0.
/// sun_dir_body : array_like, shape (3,)
///     Direction to the Sun (body axes, any length); turns the panels.
/// com_body_m : array_like, shape (3,), default (0, 0, 0)
///     Centre of mass (m, body axes).
/// model : env_PlateModel, optional
///     Plate model; EO's (:meth:`env_PlateModel.eo_default`) if omitted.
///
/// Returns
/// -------
/// (ndarray, ndarray)
///     Force (N) and torque about the centre of mass (N·m), shape (3,) each.
///
/// Raises
/// ------
/// ValueError
///     A wrong shape, a non-finite entry or a negative density.
#[pyfunction]
#[pyo3(signature = (v_rel_body_m_s, rho_kg_m3, sun_dir_body, com_body_m=None, model=None))]
fn env_drag_force_torque<'py>(
    py: Python<'py>,
    v_rel_body_m_s: &Bound<'_, PyAny>,
    rho_kg_m3: f64,
    sun_dir_body: &Bound<'_, PyAny>,
    com_body_m: Option<&Bound<'_, PyAny>>,
    model: Option<&Bound<'_, PyPlateModel>>,
) -> PyResult<Pair<'py>> {
    let v = finite3(v_rel_body_m_s, "v_rel_body_m_s")?;
    let e = finite3(sun_dir_body, "sun_dir_body")?;
    let com = com_or_zero(com_body_m)?;
    let m = model_or_eo(model);
    let ft = drag_force_torque_body(&m, &v, rho_kg_m3, &e, &com).map_err(value_error)?;
    Ok((
        vec3_out(py, &ft.force_body_n),
        vec3_out(py, &ft.torque_body_nm),
    ))
}

/// Solar radiation pressure on the plates and its torque, body axes: pressure
/// ``ν · 1367/c · (1 AU/d)²`` N/m², each lit plate taking
/// ``F = −P A cos θ [(1 − ρ_s) e + 2 (ρ_s cos θ + ρ_d/3) n]`` (Montenbruck & Gill eq. 3.75
/// with Lambertian diffuse reflection), ``M = Σ (r_cp − com) × F``.
///
/// Parameters
/// ----------
/// sun_from_sat_body_m : array_like, shape (3,)
///     Vector from the satellite to the Sun (m, body axes); its length scales the
///     pressure, its direction turns the panels.
/// shadow_fraction : float
///     ν in [0, 1] (see :func:`shadow_fraction`).
/// com_body_m : array_like, shape (3,), default (0, 0, 0)
///     Centre of mass (m, body axes).
/// model : env_PlateModel, optional
///     Plate model; EO's if omitted.
///
/// Returns
/// -------
/// (ndarray, ndarray)
///     Force (N) and torque about the centre of mass (N·m), shape (3,) each.
///
/// Raises
/// ------
/// ValueError
///     A wrong shape, a non-finite entry, ``shadow_fraction`` outside [0, 1], or a Sun
///     distance within the solar radius.
#[pyfunction]
#[pyo3(signature = (sun_from_sat_body_m, shadow_fraction, com_body_m=None, model=None))]
fn env_srp_force_torque<'py>(
    py: Python<'py>,
    sun_from_sat_body_m: &Bound<'_, PyAny>,
    shadow_fraction: f64,
    com_body_m: Option<&Bound<'_, PyAny>>,
    model: Option<&Bound<'_, PyPlateModel>>,
) -> PyResult<Pair<'py>> {
    let s = finite3(sun_from_sat_body_m, "sun_from_sat_body_m")?;
    let com = com_or_zero(com_body_m)?;
    let m = model_or_eo(model);
    let ft = srp_force_torque_body(&m, &s, shadow_fraction, &com).map_err(value_error)?;
    Ok((
        vec3_out(py, &ft.force_body_n),
        vec3_out(py, &ft.torque_body_nm),
    ))
}

fn com_or_zero(com_body_m: Option<&Bound<'_, PyAny>>) -> PyResult<nalgebra::Vector3<f64>> {
    match com_body_m.filter(|c| !c.is_none()) {
        Some(c) => finite3(c, "com_body_m"),
        None => Ok(nalgebra::Vector3::zeros()),
    }
}

/// Velocity relative to the co-rotating atmosphere ``v − ω_E × r`` (m/s, GCRF), with
/// ``ω_E = 7.292115e-5`` rad/s about GCRF z (precession–nutation neglected, < 1 m/s).
///
/// Parameters
/// ----------
/// r_gcrf_m, v_gcrf_m_s : array_like, shape (3,)
///     Position (m) and velocity (m/s), finite.
///
/// Returns
/// -------
/// ndarray, shape (3,)
#[pyfunction]
fn env_atmosphere_relative_velocity<'py>(
    py: Python<'py>,
    r_gcrf_m: &Bound<'_, PyAny>,
    v_gcrf_m_s: &Bound<'_, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let r = finite3(r_gcrf_m, "r_gcrf_m")?;
    let v = finite3(v_gcrf_m_s, "v_gcrf_m_s")?;
    Ok(vec3_out(py, &atmosphere_relative_velocity(&r, &v)))
}

/// Cannonball drag acceleration ``−½ ρ (C_d A/m) |v_rel| v_rel`` (m/s²).
///
/// Parameters
/// ----------
/// rho_kg_m3 : float
///     Density, kg/m³ ≥ 0.
/// v_rel_m_s : array_like, shape (3,)
///     Velocity relative to the atmosphere, m/s.
/// cd_a_over_m_m2_kg : float
///     ``C_d A/m``, m²/kg in [0, 100].
///
/// Returns
/// -------
/// ndarray, shape (3,)
#[pyfunction]
fn env_cannonball_drag_acceleration<'py>(
    py: Python<'py>,
    rho_kg_m3: f64,
    v_rel_m_s: &Bound<'_, PyAny>,
    cd_a_over_m_m2_kg: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    require_finite("rho_kg_m3", rho_kg_m3).map_err(value_error)?;
    require_in_range("rho_kg_m3", rho_kg_m3, 0.0, f64::MAX, "kg/m³").map_err(value_error)?;
    require_in_range("cd_a_over_m_m2_kg", cd_a_over_m_m2_kg, 0.0, 100.0, "m²/kg")
        .map_err(value_error)?;
    let v = finite3(v_rel_m_s, "v_rel_m_s")?;
    Ok(vec3_out(
        py,
        &cannonball_drag_acceleration_m_s2(rho_kg_m3, &v, cd_a_over_m_m2_kg),
    ))
}

/// Cannonball SRP acceleration ``ν P₀ (AU/d)² (C_r A/m) (r_sat − r_sun)/d`` (m/s²), away
/// from the Sun; ``P₀ = 1367/c`` N/m².
///
/// Parameters
/// ----------
/// r_sat_m, r_sun_m : array_like, shape (3,)
///     Geocentric satellite and Sun positions (m, same axes).
/// cr_a_over_m_m2_kg : float
///     ``C_r A/m``, m²/kg in [0, 100].
/// shadow_fraction : float
///     ν in [0, 1].
///
/// Returns
/// -------
/// ndarray, shape (3,)
#[pyfunction]
fn env_cannonball_srp_acceleration<'py>(
    py: Python<'py>,
    r_sat_m: &Bound<'_, PyAny>,
    r_sun_m: &Bound<'_, PyAny>,
    cr_a_over_m_m2_kg: f64,
    shadow_fraction: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (r, s) = shadow_args(r_sat_m, r_sun_m)?;
    require_in_range("cr_a_over_m_m2_kg", cr_a_over_m_m2_kg, 0.0, 100.0, "m²/kg")
        .map_err(value_error)?;
    require_in_range("shadow_fraction", shadow_fraction, 0.0, 1.0, "").map_err(value_error)?;
    Ok(vec3_out(
        py,
        &cannonball_srp_acceleration_m_s2(&r, &s, cr_a_over_m_m2_kg, shadow_fraction),
    ))
}

/// Adds this area's functions to the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyPlateModel>()?;
    m.add_function(wrap_pyfunction!(env_shadow_fraction, m)?)?;
    m.add_function(wrap_pyfunction!(env_shadow_function, m)?)?;
    m.add_function(wrap_pyfunction!(env_umbra_function, m)?)?;
    m.add_function(wrap_pyfunction!(env_drag_force_torque, m)?)?;
    m.add_function(wrap_pyfunction!(env_srp_force_torque, m)?)?;
    m.add_function(wrap_pyfunction!(env_atmosphere_relative_velocity, m)?)?;
    m.add_function(wrap_pyfunction!(env_cannonball_drag_acceleration, m)?)?;
    m.add_function(wrap_pyfunction!(env_cannonball_srp_acceleration, m)?)?;
    Ok(())
}
