//! `gnc_core::attitude` on numpy arrays — SPEC §1.
//!
//! Quaternions are arrays of shape `(4,)`, scalar first `(λ0, λ1, λ2, λ3)`, Hamilton
//! product; `Λ` is the body frame B in the inertial frame I and `C(Λ)` maps inertial
//! components to body components.
use crate::convert::{Finite, mat3, mat3_out, quat, quat_out, vec3, vec3_out};
use gnc_core::Vec3;
use gnc_core::attitude as att;
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Hamilton product ``a ∘ b`` of two quaternions.
///
/// Parameters
/// ----------
/// a, b : array_like, shape (4,)
///     Quaternions, scalar first ``(λ0, λ1, λ2, λ3)``.
///
/// Returns
/// -------
/// numpy.ndarray, shape (4,)
///     ``a ∘ b``. With ``a`` = B1 in I and ``b`` = B2 in B1 the product is B2 in I
///     (rotations composed in body axes: first ``a``, then ``b``).
#[pyfunction]
pub fn quat_mul<'py>(
    py: Python<'py>,
    a: &Bound<'py, PyAny>,
    b: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let a = quat(a, "a", Finite::Required)?;
    let b = quat(b, "b", Finite::Required)?;
    Ok(quat_out(py, &att::quat_mul(&a, &b)))
}

/// Conjugate ``Λ̃ = (λ0, −λ)``.
///
/// Parameters
/// ----------
/// q : array_like, shape (4,)
///     Quaternion, scalar first.
///
/// Returns
/// -------
/// numpy.ndarray, shape (4,)
#[pyfunction]
pub fn quat_conj<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q = quat(q, "q", Finite::Required)?;
    Ok(quat_out(py, &att::quat_conj(&q)))
}

/// Unit quaternion ``q/|q|``.
///
/// Parameters
/// ----------
/// q : array_like, shape (4,)
///     Quaternion, scalar first.
///
/// Returns
/// -------
/// numpy.ndarray, shape (4,)
///
/// Raises
/// ------
/// ValueError
///     When ``q`` has a wrong shape, a non-finite entry or a (near-)zero norm (≤ 1e-12).
#[pyfunction]
pub fn quat_normalize<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q = quat(q, "q", Finite::Required)?;
    att::quat_normalize(&q)
        .map(|u| quat_out(py, &u))
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "argument `q`: cannot normalise a quaternion of norm {} \
                 (expected shape (4,), finite, norm > 1e-12)",
                q.norm()
            ))
        })
}

/// Rate ``Λ̇ = Λ ∘ (0, ω) / 2``.
///
/// Parameters
/// ----------
/// q : array_like, shape (4,)
///     Attitude ``Λ`` (B in I), scalar first.
/// omega_body_rad_s : array_like, shape (3,)
///     Body rate ``ω`` in body axes (rad/s).
///
/// Returns
/// -------
/// numpy.ndarray, shape (4,)
///     ``Λ̇`` (1/s).
#[pyfunction]
pub fn quat_rate<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    omega_body_rad_s: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q = quat(q, "q", Finite::Required)?;
    let w = vec3(omega_body_rad_s, "omega_body_rad_s", Finite::Required)?;
    Ok(quat_out(py, &att::quat_rate(&q, &w)))
}

/// Propagates ``Λ̇ = Λ ∘ ω/2`` over ``dt_s`` at constant body rate.
///
/// ``Λ(t + dt) = Λ(t) ∘ exp(ω dt / 2)``: exact for constant ``ω``, re-normalised.
///
/// Parameters
/// ----------
/// q : array_like, shape (4,)
///     Attitude ``Λ(t)`` (B in I), scalar first.
/// omega_body_rad_s : array_like, shape (3,)
///     Constant body rate in body axes (rad/s).
/// dt_s : float
///     Time step (s), finite (may be negative: backwards).
///
/// Returns
/// -------
/// numpy.ndarray, shape (4,)
///     ``Λ(t + dt)``.
#[pyfunction]
pub fn quat_propagate<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
    omega_body_rad_s: &Bound<'py, PyAny>,
    dt_s: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q = quat(q, "q", Finite::Required)?;
    let w = vec3(omega_body_rad_s, "omega_body_rad_s", Finite::Required)?;
    if !dt_s.is_finite() {
        return Err(PyValueError::new_err(format!(
            "argument `dt_s`: expected a finite float, got {dt_s}"
        )));
    }
    Ok(quat_out(py, &att::quat_propagate(&q, &w, dt_s)))
}

/// Rotation quaternion of a rotation vector: ``(cos(|θ|/2), θ/|θ| sin(|θ|/2))``.
///
/// Parameters
/// ----------
/// theta_rad : array_like, shape (3,)
///     Rotation vector (axis × angle, rad).
///
/// Returns
/// -------
/// numpy.ndarray, shape (4,)
#[pyfunction]
pub fn quat_exp_rotation<'py>(
    py: Python<'py>,
    theta_rad: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let t = vec3(theta_rad, "theta_rad", Finite::Required)?;
    Ok(quat_out(py, &att::quat_exp_rotation(&t)))
}

/// Skew matrix ``[a×]`` with ``[a×] b = a × b``.
///
/// Parameters
/// ----------
/// a : array_like, shape (3,)
///
/// Returns
/// -------
/// numpy.ndarray, shape (3, 3)
#[pyfunction]
pub fn skew<'py>(py: Python<'py>, a: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let a = vec3(a, "a", Finite::Required)?;
    Ok(mat3_out(py, &att::skew(&a)))
}

/// Direction-cosine matrix ``C(Λ) = I3 − 2[λ×] Q^t(λ)``, ``Q(λ) = I3 λ0 + [λ×]``.
///
/// Parameters
/// ----------
/// q : array_like, shape (4,)
///     Attitude ``Λ`` (B in I), scalar first. Used as given: normalise it first.
///
/// Returns
/// -------
/// numpy.ndarray, shape (3, 3)
///     ``C`` mapping inertial components to body components (``x_B = C @ x_I``).
#[pyfunction]
pub fn dcm_from_quat<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let q = quat(q, "q", Finite::Required)?;
    Ok(mat3_out(py, &att::dcm_from_quat(&q)))
}

/// The unit quaternion ``Λ`` with ``C(Λ) = c`` (Shepperd's method, ``λ0 ≥ 0``).
///
/// Parameters
/// ----------
/// c : array_like, shape (3, 3)
///     Proper orthonormal matrix (inertial → body components).
///
/// Returns
/// -------
/// numpy.ndarray, shape (4,)
///
/// Raises
/// ------
/// ValueError
///     When ``c`` is not 3×3, not finite, or not a rotation (``|c cᵀ − I| > 1e-6`` or
///     ``det c ≤ 0``).
#[pyfunction]
pub fn quat_from_dcm<'py>(
    py: Python<'py>,
    c: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let m = mat3(c, "c")?;
    let ortho = (m * m.transpose() - gnc_core::Mat3::identity()).amax();
    let det = m.determinant();
    if !(ortho <= 1e-6 && det > 0.0) {
        return Err(PyValueError::new_err(format!(
            "argument `c`: expected a rotation matrix of shape (3, 3) \
             (orthonormal to 1e-6, det > 0); got max|c cᵀ − I| = {ortho:e}, det = {det}"
        )));
    }
    Ok(quat_out(py, &att::quat_from_dcm(&m)))
}

/// 3-1-2 Euler angles ``(φ1, φ2, φ3)`` = (roll about x, yaw about y, pitch about z).
///
/// ``Λ = [φ3]_3 ∘ [φ1]_1 ∘ [φ2]_2`` and ``C = C_y(φ2) C_x(φ1) C_z(φ3)``. At the
/// singularity ``φ1 = ±π/2`` only ``φ2 ± φ3`` is defined; ``φ3`` is then returned as 0.
///
/// Parameters
/// ----------
/// q : array_like, shape (4,)
///     Unit quaternion, scalar first.
///
/// Returns
/// -------
/// numpy.ndarray, shape (3,)
///     ``(φ1, φ2, φ3)`` in rad; ``φ1 ∈ [−π/2, π/2]``, ``φ2, φ3 ∈ (−π, π]``.
#[pyfunction]
pub fn euler312_from_quat<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q = quat(q, "q", Finite::Required)?;
    Ok(vec3_out(py, &att::euler312_from_quat(&q)))
}

/// Quaternion ``Λ = [φ3]_3 ∘ [φ1]_1 ∘ [φ2]_2`` of 3-1-2 Euler angles.
///
/// Parameters
/// ----------
/// angles_rad : array_like, shape (3,)
///     ``(φ1, φ2, φ3)`` = (roll about x, yaw about y, pitch about z), rad, stored by axis.
///
/// Returns
/// -------
/// numpy.ndarray, shape (4,)
#[pyfunction]
pub fn quat_from_euler312<'py>(
    py: Python<'py>,
    angles_rad: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let a = vec3(angles_rad, "angles_rad", Finite::Required)?;
    Ok(quat_out(py, &att::quat_from_euler312(&a)))
}

/// Modified Rodrigues parameters ``σ = λ/(1 + λ0)`` of the short-way quaternion.
///
/// Parameters
/// ----------
/// q : array_like, shape (4,)
///     Unit quaternion, scalar first (``−q`` gives the same ``σ``).
///
/// Returns
/// -------
/// numpy.ndarray, shape (3,)
///     ``σ = e tan(Φ/4)`` with ``|σ| ≤ 1``.
#[pyfunction]
pub fn mrp_from_quat<'py>(
    py: Python<'py>,
    q: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let q = quat(q, "q", Finite::Required)?;
    Ok(vec3_out(py, &att::mrp_from_quat(&q)))
}

/// Quaternion of MRP ``σ``: ``λ0 = (1 − σ²)/(1 + σ²)``, ``λ = 2σ/(1 + σ²)``.
///
/// Parameters
/// ----------
/// sigma : array_like, shape (3,)
///
/// Returns
/// -------
/// numpy.ndarray, shape (4,)
#[pyfunction]
pub fn quat_from_mrp<'py>(
    py: Python<'py>,
    sigma: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let s = vec3(sigma, "sigma", Finite::Required)?;
    Ok(quat_out(py, &att::quat_from_mrp(&s)))
}

/// Shadow MRP set ``σˢ = −σ/σ²`` (the same attitude).
///
/// Parameters
/// ----------
/// sigma : array_like, shape (3,)
///
/// Returns
/// -------
/// numpy.ndarray, shape (3,)
///     The shadow set; the zero vector (shadow at infinity) is returned unchanged.
#[pyfunction]
pub fn mrp_shadow<'py>(
    py: Python<'py>,
    sigma: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let s = vec3(sigma, "sigma", Finite::Required)?;
    Ok(vec3_out(py, &att::mrp_shadow(&s)))
}

/// Switches to the shadow set when ``|σ| > 1`` (keeps ``|σ| ≤ 1``).
///
/// Parameters
/// ----------
/// sigma : array_like, shape (3,)
///
/// Returns
/// -------
/// numpy.ndarray, shape (3,)
#[pyfunction]
pub fn mrp_switch<'py>(
    py: Python<'py>,
    sigma: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let s = vec3(sigma, "sigma", Finite::Required)?;
    Ok(vec3_out(py, &att::mrp_switch(&s)))
}

/// MRP kinematics ``σ̇ = (1 − σ²) ω/4 + (σ × ω)/2 + σ ⟨σ, ω⟩/2``.
///
/// Parameters
/// ----------
/// sigma : array_like, shape (3,)
/// omega_body_rad_s : array_like, shape (3,)
///     Body rate in body axes (rad/s).
///
/// Returns
/// -------
/// numpy.ndarray, shape (3,)
///     ``σ̇`` (1/s).
#[pyfunction]
pub fn mrp_rate<'py>(
    py: Python<'py>,
    sigma: &Bound<'py, PyAny>,
    omega_body_rad_s: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let s = vec3(sigma, "sigma", Finite::Required)?;
    let w = vec3(omega_body_rad_s, "omega_body_rad_s", Finite::Required)?;
    Ok(vec3_out(py, &att::mrp_rate(&s, &w)))
}

/// Attitude and rate error against guidance.
///
/// ``E = Λ̃ᵖ ∘ Λ`` (short way, ``e0 ≥ 0``), ``δφ = 2 e0 e``, ``C_e = C(E)``,
/// ``δω = ω − C_e ωᵖ``. The control loop uses ``ε = −δφ``.
///
/// Parameters
/// ----------
/// q_body_eci : array_like, shape (4,)
///     Attitude ``Λ`` (B in I).
/// omega_body_rad_s : array_like, shape (3,)
///     Body rate ``ω`` (rad/s, body axes).
/// q_target_eci : array_like, shape (4,)
///     Guidance ``Λᵖ`` (P in I).
/// omega_target_rad_s : array_like, shape (3,)
///     Guidance rate ``ωᵖ`` (rad/s, guidance axes).
///
/// Returns
/// -------
/// dict
///     ``q_err`` (4,), ``delta_phi_rad`` (3,), ``c_e`` (3, 3) guidance → body,
///     ``delta_omega_rad_s`` (3,).
#[pyfunction]
pub fn attitude_error<'py>(
    py: Python<'py>,
    q_body_eci: &Bound<'py, PyAny>,
    omega_body_rad_s: &Bound<'py, PyAny>,
    q_target_eci: &Bound<'py, PyAny>,
    omega_target_rad_s: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    let q = quat(q_body_eci, "q_body_eci", Finite::Required)?;
    let w = vec3(omega_body_rad_s, "omega_body_rad_s", Finite::Required)?;
    let qp = quat(q_target_eci, "q_target_eci", Finite::Required)?;
    let wp = vec3(omega_target_rad_s, "omega_target_rad_s", Finite::Required)?;
    let e = att::attitude_error(&q, &w, &qp, &wp);
    let d = PyDict::new(py);
    d.set_item("q_err", quat_out(py, &e.q_err))?;
    d.set_item("delta_phi_rad", vec3_out(py, &e.delta_phi_rad))?;
    d.set_item("c_e", mat3_out(py, &e.c_e))?;
    d.set_item("delta_omega_rad_s", vec3_out(py, &e.delta_omega_rad_s))?;
    Ok(d)
}

/// Orbital frame O from position and velocity.
///
/// ``o1 = r/|r|`` (radial), ``o3 = (r × v)/|r × v|`` (orbit normal), ``o2 = o3 × o1``
/// (transverse, along-track). ``ω_o = (r a3/|h|, 0, |h|/r²)`` in O axes.
///
/// Parameters
/// ----------
/// r_eci_m : array_like, shape (3,)
///     Position (m, inertial).
/// v_eci_m_s : array_like, shape (3,)
///     Velocity (m/s, inertial).
/// a_eci_m_s2 : array_like, shape (3,), optional
///     Total acceleration (m/s², inertial); zero when omitted.
///
/// Returns
/// -------
/// dict
///     ``q_orb_eci`` (4,) O in I, ``omega_orb_rad_s`` (3,) and ``omega_dot_orb_rad_s2``
///     (3,) in O axes.
///
/// Raises
/// ------
/// ValueError
///     When the frame is undefined (``|r| < 1 m``, ``|r| > 1e13 m`` or ``r ∥ v``), or on a
///     bad shape.
#[pyfunction]
#[pyo3(signature = (r_eci_m, v_eci_m_s, a_eci_m_s2=None))]
pub fn orbital_frame<'py>(
    py: Python<'py>,
    r_eci_m: &Bound<'py, PyAny>,
    v_eci_m_s: &Bound<'py, PyAny>,
    a_eci_m_s2: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let r = vec3(r_eci_m, "r_eci_m", Finite::Required)?;
    let v = vec3(v_eci_m_s, "v_eci_m_s", Finite::Required)?;
    let a = match a_eci_m_s2 {
        Some(a) if !a.is_none() => vec3(a, "a_eci_m_s2", Finite::Required)?,
        _ => Vec3::zeros(),
    };
    let o = att::orbital_frame(&r, &v, &a).ok_or_else(|| {
        PyValueError::new_err(format!(
            "arguments `r_eci_m`, `v_eci_m_s`: the orbital frame is undefined \
             (needs finite r, v with 1 m ≤ |r| ≤ 1e13 m and r not parallel to v); got r = {:?}, v = {:?}",
            [r.x, r.y, r.z],
            [v.x, v.y, v.z]
        ))
    })?;
    let d = PyDict::new(py);
    d.set_item("q_orb_eci", quat_out(py, &o.q_orb_eci))?;
    d.set_item("omega_orb_rad_s", vec3_out(py, &o.omega_orb_rad_s))?;
    d.set_item(
        "omega_dot_orb_rad_s2",
        vec3_out(py, &o.omega_dot_orb_rad_s2),
    )?;
    Ok(d)
}
