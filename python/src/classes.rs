//! The stateful flight laws as Python classes: the error filter, the digital attitude law
//! and the whole executive with an ideal torque actuator (SPEC §5).
use crate::convert::{Finite, mat3, quat, quat_out, vec3, vec3_or_scalar, vec3_out};
use gnc_core::attitude::quat_from_euler312;
use gnc_core::control::{AttitudeLaw, AttitudeLawInput, AttitudeLawParams};
use gnc_core::filter::ErrorFilter;
use gnc_core::fsw::{Fsw, FswParams, IdealTorque, SensorPacket};
use gnc_core::{Mat3, ParamError, Vec3};
use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// `ParamError` → `ValueError` with its Display text (names the parameter and the range).
pub fn param_err(e: ParamError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// Two arrays of shape (3,) returned together.
type Pair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

fn arr3(v: &Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn opt_vec3(obj: Option<&Bound<'_, PyAny>>, name: &str, finite: Finite) -> PyResult<Vec3> {
    match obj {
        Some(o) if !o.is_none() => vec3(o, name, finite),
        _ => Ok(Vec3::zeros()),
    }
}

/// First-order discrete filter of the error quaternion's vector part (SPEC §5).
///
/// Per axis, ``W(s) = 1/(1 + T_f s)`` discretised without hold at period ``T_q``:
/// ``b1 = −exp(−T_q/T_f)``, ``x_{s+1} = −b1 x_s + b1 e_s``,
/// ``e^f_s = −(1 + b1) x_s + (1 + b1) e_s`` (unit DC gain). ``T_f = 0`` passes through.
///
/// Parameters
/// ----------
/// t_q_s : float
///     Sample period ``T_q`` (s), finite and > 0.
/// t_f_s : float
///     Time constant ``T_f`` (s), finite and ≥ 0.
///
/// Raises
/// ------
/// ValueError
///     When a parameter is out of range (the message names it).
#[pyclass(module = "gnc._gnc", name = "ErrorFilter")]
pub struct PyErrorFilter {
    inner: ErrorFilter,
    t_q_s: f64,
    t_f_s: f64,
}

#[pymethods]
impl PyErrorFilter {
    #[new]
    fn new(t_q_s: f64, t_f_s: f64) -> PyResult<Self> {
        Ok(Self {
            inner: ErrorFilter::new(t_q_s, t_f_s).map_err(param_err)?,
            t_q_s,
            t_f_s,
        })
    }

    /// One filter step.
    ///
    /// Parameters
    /// ----------
    /// e : array_like, shape (3,)
    ///     Input ``e_s`` (finite).
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (3,)
    ///     Output ``e^f_s``; the state advances to ``x_{s+1}``.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        e: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let e = vec3(e, "e", Finite::Required)?;
        let out = self.inner.step(&e).ok_or_else(|| {
            PyValueError::new_err("argument `e`: expected a finite array of shape (3,)")
        })?;
        Ok(vec3_out(py, &out))
    }

    /// Sets the state so that the constant input ``e`` is at steady state
    /// (``x = b1 e/(1 + b1)``): the next output equals ``e``.
    ///
    /// Parameters
    /// ----------
    /// e : array_like, shape (3,)
    fn prime(&mut self, e: &Bound<'_, PyAny>) -> PyResult<()> {
        let e = vec3(e, "e", Finite::Required)?;
        self.inner.prime(&e);
        Ok(())
    }

    /// float: The coefficient ``b1 = −exp(−T_q/T_f)`` (0 when ``T_f = 0``).
    #[getter]
    fn b1(&self) -> f64 {
        self.inner.b1()
    }

    /// numpy.ndarray, shape (3,): The internal state ``x_s``.
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec3_out(py, &self.inner.state())
    }

    /// float: Sample period ``T_q`` (s).
    #[getter]
    fn t_q_s(&self) -> f64 {
        self.t_q_s
    }

    /// float: Time constant ``T_f`` (s).
    #[getter]
    fn t_f_s(&self) -> f64 {
        self.t_f_s
    }

    fn __repr__(&self) -> String {
        format!(
            "ErrorFilter(t_q_s={}, t_f_s={}, b1={}, state={:?})",
            self.t_q_s,
            self.t_f_s,
            self.inner.b1(),
            arr3(&self.inner.state())
        )
    }
}

/// The digital attitude law of SPEC §5 (EO eq. 2, RV eq. 7), per axis ``i``:
///
/// ``a = (d τ1 − 1)/(d τ1 + 1)``, ``b = (d τ2 − 1)/(d τ2 + 1)``, ``d = 2/T_u``,
/// ``p = (1 − b)/(1 − a)``, ``c = p (b − a)``;
/// ``g_{k+1} = B g_k + C ε^f_k``, ``m̃_k = K (g_k + P ε^f_k)``,
/// ``M^g_k = ω × G + J (C_e ω̇ᵖ + [C_e ωᵖ ×] ω + m̃)``, ``G = J ω + H``.
///
/// Parameters
/// ----------
/// t_u_s : float
///     Control period ``T_u`` (s), > 0.
/// tau1_s : float or array_like, shape (3,)
///     Lead time constants ``τ1`` (s), > 0 (a scalar applies to all axes).
/// tau2_s : float or array_like, shape (3,)
///     Lag time constants ``τ2`` (s), > 0.
/// k_per_s2 : float or array_like, shape (3,)
///     Gains ``k`` (1/s²), > 0: the DC gain from ``ε`` to ``m̃``.
/// inertia_kg_m2 : array_like, shape (3, 3)
///     Inertia ``J`` (kg·m², body axes), symmetric positive definite.
///
/// Raises
/// ------
/// ValueError
///     When a parameter is out of range or has a wrong shape (the message names it).
#[pyclass(module = "gnc._gnc", name = "AttitudeLaw")]
pub struct PyAttitudeLaw {
    inner: AttitudeLaw,
}

fn law_params(
    t_u_s: f64,
    tau1_s: &Bound<'_, PyAny>,
    tau2_s: &Bound<'_, PyAny>,
    k_per_s2: &Bound<'_, PyAny>,
    inertia_kg_m2: &Bound<'_, PyAny>,
) -> PyResult<AttitudeLawParams> {
    let tau1 = vec3_or_scalar(tau1_s, "tau1_s")?;
    let tau2 = vec3_or_scalar(tau2_s, "tau2_s")?;
    let k = vec3_or_scalar(k_per_s2, "k_per_s2")?;
    let j: Mat3 = mat3(inertia_kg_m2, "inertia_kg_m2")?;
    Ok(AttitudeLawParams {
        t_u_s,
        tau1_s: arr3(&tau1),
        tau2_s: arr3(&tau2),
        k_per_s2: arr3(&k),
        inertia_kg_m2: j,
    })
}

#[pymethods]
impl PyAttitudeLaw {
    #[new]
    fn new(
        t_u_s: f64,
        tau1_s: &Bound<'_, PyAny>,
        tau2_s: &Bound<'_, PyAny>,
        k_per_s2: &Bound<'_, PyAny>,
        inertia_kg_m2: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let p = law_params(t_u_s, tau1_s, tau2_s, k_per_s2, inertia_kg_m2)?;
        Ok(Self {
            inner: AttitudeLaw::new(&p).map_err(param_err)?,
        })
    }

    /// Per-axis discrete coefficients.
    ///
    /// Returns
    /// -------
    /// dict
    ///     ``a``, ``b``, ``p``, ``c``: each an array of shape (3,), one entry per body axis.
    fn coefficients<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let co = self.inner.coefficients();
        let d = PyDict::new(py);
        d.set_item("a", PyArray1::from_iter(py, co.iter().map(|c| c.a)))?;
        d.set_item("b", PyArray1::from_iter(py, co.iter().map(|c| c.b)))?;
        d.set_item("p", PyArray1::from_iter(py, co.iter().map(|c| c.p)))?;
        d.set_item("c", PyArray1::from_iter(py, co.iter().map(|c| c.c)))?;
        Ok(d)
    }

    /// One control instant.
    ///
    /// Parameters
    /// ----------
    /// eps_f_rad : array_like, shape (3,)
    ///     Filtered error ``ε^f = −δφ`` (rad, body axes).
    /// omega_body_rad_s : array_like, shape (3,)
    ///     Body rate ``ω`` (rad/s).
    /// h_body_nms : array_like, shape (3,), optional
    ///     Actuator momentum ``H`` (N·m·s, body axes); zero when omitted.
    /// c_e : array_like, shape (3, 3), optional
    ///     ``C_e``, guidance → body; identity when omitted.
    /// omega_target_rad_s : array_like, shape (3,), optional
    ///     Guidance rate ``ωᵖ`` (rad/s, guidance axes); zero when omitted.
    /// omega_dot_target_rad_s2 : array_like, shape (3,), optional
    ///     Guidance acceleration ``ω̇ᵖ`` (rad/s², guidance axes); zero when omitted.
    ///
    /// Returns
    /// -------
    /// tuple of numpy.ndarray
    ///     ``(m_tilde_rad_s2, torque_body_nm)``, each of shape (3,); the state ``g`` advances.
    #[pyo3(signature = (eps_f_rad, omega_body_rad_s, h_body_nms=None, c_e=None,
                        omega_target_rad_s=None, omega_dot_target_rad_s2=None))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        eps_f_rad: &Bound<'py, PyAny>,
        omega_body_rad_s: &Bound<'py, PyAny>,
        h_body_nms: Option<&Bound<'py, PyAny>>,
        c_e: Option<&Bound<'py, PyAny>>,
        omega_target_rad_s: Option<&Bound<'py, PyAny>>,
        omega_dot_target_rad_s2: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Pair<'py>> {
        let c_e = match c_e {
            Some(c) if !c.is_none() => mat3(c, "c_e")?,
            _ => Mat3::identity(),
        };
        let input = AttitudeLawInput {
            eps_f_rad: vec3(eps_f_rad, "eps_f_rad", Finite::Required)?,
            omega_body_rad_s: vec3(omega_body_rad_s, "omega_body_rad_s", Finite::Required)?,
            h_body_nms: opt_vec3(h_body_nms, "h_body_nms", Finite::Required)?,
            c_e,
            omega_target_rad_s: opt_vec3(
                omega_target_rad_s,
                "omega_target_rad_s",
                Finite::Required,
            )?,
            omega_dot_target_rad_s2: opt_vec3(
                omega_dot_target_rad_s2,
                "omega_dot_target_rad_s2",
                Finite::Required,
            )?,
        };
        let out = self.inner.step(&input).ok_or_else(|| {
            PyValueError::new_err(
                "the law refused its inputs: the result would not be finite (inputs too large)",
            )
        })?;
        Ok((
            vec3_out(py, &out.m_tilde_rad_s2),
            vec3_out(py, &out.torque_body_nm),
        ))
    }

    /// numpy.ndarray, shape (3,): The working variable ``g_k``.
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec3_out(py, &self.inner.state())
    }

    /// Resets ``g`` to zero (mode change).
    fn reset(&mut self) {
        self.inner.reset();
    }

    fn __repr__(&self) -> String {
        format!("AttitudeLaw(state={:?})", arr3(&self.inner.state()))
    }
}

/// The flight application (SPEC §5) with an ideal torque actuator.
///
/// Wraps ``gnc_core::fsw::Fsw<IdealTorque>``: call :meth:`step` once per minor frame
/// ``T_q``; every ``T_u = n T_q`` (frames ``s ≡ 0 mod n``) the law runs and the command
/// ``Sat(max_torque_nm, M^g)`` is held until the next control instant. Guidance holds
/// ``target_euler312_deg`` relative to the orbital frame.
///
/// Parameters
/// ----------
/// t_q_s : float
///     Minor frame ``T_q`` (s), > 0.
/// t_f_s : float
///     Error-filter time constant ``T_f`` (s), ≥ 0 (0: no filter).
/// t_u_s : float
///     Control period ``T_u`` (s), an integer multiple (1..10000) of ``t_q_s``.
/// tau1_s, tau2_s, k_per_s2 : float or array_like, shape (3,)
///     Law tuning (see :class:`AttitudeLaw`).
/// inertia_kg_m2 : array_like, shape (3, 3)
///     Inertia (kg·m²), symmetric positive definite.
/// max_torque_nm : float
///     Per-axis torque limit (N·m), > 0 (``inf`` allowed).
/// target_euler312_deg : array_like, shape (3,), optional
///     Held attitude relative to the orbital frame, 3-1-2 (roll, yaw, pitch), degrees.
///
/// Raises
/// ------
/// ValueError
///     When a parameter is out of range or has a wrong shape (the message names it; the
///     control period is reported as ``law.t_u_s``).
#[pyclass(module = "gnc._gnc", name = "Fsw")]
pub struct PyFsw {
    inner: Fsw<IdealTorque>,
}

#[pymethods]
impl PyFsw {
    #[new]
    #[pyo3(signature = (t_q_s, t_f_s, t_u_s, tau1_s, tau2_s, k_per_s2, inertia_kg_m2,
                        max_torque_nm, target_euler312_deg=None))]
    fn new(
        t_q_s: f64,
        t_f_s: f64,
        t_u_s: f64,
        tau1_s: &Bound<'_, PyAny>,
        tau2_s: &Bound<'_, PyAny>,
        k_per_s2: &Bound<'_, PyAny>,
        inertia_kg_m2: &Bound<'_, PyAny>,
        max_torque_nm: f64,
        target_euler312_deg: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let law = law_params(t_u_s, tau1_s, tau2_s, k_per_s2, inertia_kg_m2)?;
        let target = opt_vec3(target_euler312_deg, "target_euler312_deg", Finite::Required)?;
        let params = FswParams {
            t_q_s,
            t_f_s,
            law,
            q_body_orb_target: quat_from_euler312(&target.map(f64::to_radians)),
            slew: None,
        };
        let actuator = IdealTorque::new(max_torque_nm).map_err(param_err)?;
        Ok(Self {
            inner: Fsw::new(&params, actuator).map_err(param_err)?,
        })
    }

    /// int: Minor frames per control period, ``n = T_u/T_q``.
    #[getter]
    fn frames_per_control(&self) -> u64 {
        self.inner.frames_per_control()
    }

    /// One minor frame.
    ///
    /// Inputs are shape-checked but not screened for finiteness here: the executive
    /// screens them itself and flags the frame (``status``) with a safe output.
    ///
    /// Parameters
    /// ----------
    /// t_s : float
    ///     Packet time (s).
    /// q_body_eci : array_like, shape (4,)
    ///     Measured attitude ``Λ`` (B in I), scalar first.
    /// omega_body_rad_s : array_like, shape (3,)
    ///     Measured body rate (rad/s).
    /// r_eci_m : array_like, shape (3,)
    ///     GNSS position (m, inertial).
    /// v_eci_m_s : array_like, shape (3,)
    ///     GNSS velocity (m/s, inertial).
    /// h_body_nms : array_like, shape (3,), optional
    ///     Actuator momentum (N·m·s, body axes); zero when omitted.
    ///
    /// Returns
    /// -------
    /// dict
    ///     ``torque_cmd_body_nm`` (3,) the held command; telemetry ``frame`` (int),
    ///     ``t_s``, ``control_frame`` (bool), ``q_target_eci`` (4,) the guidance target
    ///     attitude (``None`` when the orbital frame is undefined), ``q_err`` (4,), ``delta_phi_rad``,
    ///     ``delta_omega_rad_s``, ``eps_f_rad``, ``m_tilde_rad_s2``,
    ///     ``torque_required_body_nm``, ``torque_expected_body_nm`` (3,); ``status``
    ///     (int bit set, see ``STATUS_*``; 0 = nominal).
    #[pyo3(signature = (t_s, q_body_eci, omega_body_rad_s, r_eci_m, v_eci_m_s, h_body_nms=None))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        t_s: f64,
        q_body_eci: &Bound<'py, PyAny>,
        omega_body_rad_s: &Bound<'py, PyAny>,
        r_eci_m: &Bound<'py, PyAny>,
        v_eci_m_s: &Bound<'py, PyAny>,
        h_body_nms: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        // Fields this binding does not set (e.g. CMG gimbal angles) keep their defaults.
        #[allow(clippy::needless_update)]
        let packet = SensorPacket {
            t_s,
            q_body_eci: quat(q_body_eci, "q_body_eci", Finite::Allowed)?,
            omega_body_rad_s: vec3(omega_body_rad_s, "omega_body_rad_s", Finite::Allowed)?,
            r_eci_m: vec3(r_eci_m, "r_eci_m", Finite::Allowed)?,
            v_eci_m_s: vec3(v_eci_m_s, "v_eci_m_s", Finite::Allowed)?,
            h_body_nms: opt_vec3(h_body_nms, "h_body_nms", Finite::Allowed)?,
            ..SensorPacket::default()
        };
        let out = self.inner.step(&packet);
        let tm = &out.telemetry;
        let d = PyDict::new(py);
        d.set_item("torque_cmd_body_nm", vec3_out(py, &out.command))?;
        d.set_item("frame", tm.frame)?;
        d.set_item("t_s", tm.t_s)?;
        d.set_item("control_frame", tm.control_frame)?;
        match &tm.q_target_eci {
            Some(q) => d.set_item("q_target_eci", quat_out(py, q))?,
            None => d.set_item("q_target_eci", py.None())?,
        }
        d.set_item("q_err", quat_out(py, &tm.q_err))?;
        d.set_item("delta_phi_rad", vec3_out(py, &tm.delta_phi_rad))?;
        d.set_item("delta_omega_rad_s", vec3_out(py, &tm.delta_omega_rad_s))?;
        d.set_item("eps_f_rad", vec3_out(py, &tm.eps_f_rad))?;
        d.set_item("m_tilde_rad_s2", vec3_out(py, &tm.m_tilde_rad_s2))?;
        d.set_item(
            "torque_required_body_nm",
            vec3_out(py, &tm.torque_required_body_nm),
        )?;
        d.set_item(
            "torque_expected_body_nm",
            vec3_out(py, &tm.torque_expected_body_nm),
        )?;
        d.set_item("status", tm.status.0)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "Fsw(frames_per_control={})",
            self.inner.frames_per_control()
        )
    }
}
