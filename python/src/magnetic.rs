//! The magnetic drive of `gnc_core::magnetic` (momentum unloading law and dipole PWM) —
//! SPEC §4 (EO).
//!
//! Torque convention (SPEC §4 *Reading*): the magnetorquer torque on the body is the
//! physical law ``M^m = L^m × B`` (EO prints ``−L^m × V``). Body axes throughout; dipoles
//! in A·m², induction in T, momenta and torque impulses in N·m·s.
use crate::classes::param_err;
use crate::convert::{Finite, vec3, vec3_out};
use gnc_core::magnetic::unloading::KAPPA_THRUSTER_THRESHOLD;
use gnc_core::magnetic::{DipolePwm, MagneticUnloading, UnloadingPlan};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The magnetic momentum-unloading law of one PWM period (SPEC §4), with the per-axis
/// dipole PWM that executes its plans.
///
/// At ``t_r = r T_u^m``, given the required decrease ``H_r^a`` of the cluster momentum
/// and the induction ``B_r`` (body axes):
///
/// * ``M_r^p = −H_r^a`` (required torque impulse);
/// * ``b_r = B_r/|B_r|``, ``m_r = −H_r^a/|H_r^a|``, ``κ = ⟨b_r, m_r⟩``;
/// * ``M_r^pm = b_r × (M_r^p × b_r)`` (⊥ B: magnetorquers),
///   ``M_r^pe = b_r ⟨M_r^p, b_r⟩`` (∥ B: thrusters, used only when ``|κ| > cos(π/3) = 1/2``);
/// * ``L_r^mp = b_r × M_r^pm / |B_r|`` (dipole impulse, A·m²·s);
/// * ``s_i = Sign l_i^mp``, ``τ̃_i = |l_i^mp| / l^m``; if ``max_i τ̃_i > T_u^m`` then
///   ``τ_i = T_u^m τ̃_i / max_i τ̃_i`` (direction kept);
/// * PWM: axis ``i`` at ``s_i l^m`` for ``t ∈ [t_r + T_zu^m, t_r + T_zu^m + τ_i)``; the
///   torque is ``M^m = L^m × B``, so with ``B`` held the delivered torque impulse is
///   ``(Σ_i s_i l^m τ_i e_i) × B_r = scale · M_r^pm``.
///
/// Parameters
/// ----------
/// dipole_max_am2 : float
///     Per-axis dipole limit ``l^m`` (A·m²), finite and > 0 (EO: 50).
/// period_s : float
///     PWM period ``T_u^m`` (s), finite and > 0 (EO: 32); ``l^m T_u^m`` finite.
/// delay_s : float, optional
///     Command delay ``T_zu^m`` (s), ``0 ≤ T_zu^m < T_u^m`` (default 0).
///
/// Raises
/// ------
/// ValueError
///     A parameter out of range (the message names it).
#[pyclass(module = "gnc._gnc", name = "MagneticUnloading", frozen)]
pub struct PyMagneticUnloading {
    inner: MagneticUnloading,
}

#[pymethods]
impl PyMagneticUnloading {
    #[new]
    #[pyo3(signature = (dipole_max_am2, period_s, delay_s=0.0))]
    fn new(dipole_max_am2: f64, period_s: f64, delay_s: f64) -> PyResult<Self> {
        Ok(Self {
            inner: MagneticUnloading::new(dipole_max_am2, period_s, delay_s).map_err(param_err)?,
        })
    }

    /// The plan of one period (SPEC §4 unloading law; see the class docs).
    ///
    /// The inputs are shape-checked but not screened for finiteness: non-finite ``H`` or
    /// ``B``, ``B = 0`` or an overflow give the safe plan (all zeros,
    /// ``invalid_input = True``). ``H = 0`` gives a valid plan with zero on-times and
    /// ``κ = 0``.
    ///
    /// Parameters
    /// ----------
    /// h_excess_body_nms : array_like, shape (3,)
    ///     ``H_r^a``: the required decrease of the cluster momentum (N·m·s, body axes).
    /// b_body_t : array_like, shape (3,)
    ///     ``B_r``: the geomagnetic induction (T, body axes).
    ///
    /// Returns
    /// -------
    /// UnloadingPlan
    fn plan(
        &self,
        h_excess_body_nms: &Bound<'_, PyAny>,
        b_body_t: &Bound<'_, PyAny>,
    ) -> PyResult<PyUnloadingPlan> {
        let h = vec3(h_excess_body_nms, "h_excess_body_nms", Finite::Allowed)?;
        let b = vec3(b_body_t, "b_body_t", Finite::Allowed)?;
        Ok(PyUnloadingPlan {
            plan: self.inner.plan(&h, &b),
            pwm: self.inner.pwm(),
        })
    }

    /// float: ``cos(π/3) = 1/2``: above this ``|κ|`` the part of ``M_r^p`` parallel to
    /// ``B`` goes to the thrusters.
    #[classattr]
    #[allow(non_snake_case)]
    fn KAPPA_THRUSTER_THRESHOLD() -> f64 {
        KAPPA_THRUSTER_THRESHOLD
    }

    /// float: ``l^m`` (A·m²).
    #[getter]
    fn dipole_max_am2(&self) -> f64 {
        self.inner.dipole_max_am2()
    }

    /// float: ``T_u^m`` (s).
    #[getter]
    fn period_s(&self) -> f64 {
        self.inner.period_s()
    }

    /// float: ``T_zu^m`` (s).
    #[getter]
    fn delay_s(&self) -> f64 {
        self.inner.delay_s()
    }

    fn __repr__(&self) -> String {
        format!(
            "MagneticUnloading(dipole_max_am2={}, period_s={}, delay_s={})",
            self.inner.dipole_max_am2(),
            self.inner.period_s(),
            self.inner.delay_s()
        )
    }
}

/// The unloading plan of one period (SPEC §4), made by :meth:`MagneticUnloading.plan`;
/// it remembers the law's ``l^m``, ``T_u^m``, ``T_zu^m`` to execute itself
/// (:meth:`windows`, :meth:`dipole_at`). Read-only; :meth:`as_dict` gives every field.
#[pyclass(module = "gnc._gnc", name = "UnloadingPlan", frozen)]
pub struct PyUnloadingPlan {
    plan: UnloadingPlan,
    pwm: DipolePwm,
}

fn pyf(b: bool) -> &'static str {
    if b { "True" } else { "False" }
}

#[pymethods]
impl PyUnloadingPlan {
    /// float: ``κ = ⟨b_r, m_r⟩ ∈ [−1, 1]`` (0 when ``H_r^a = 0``).
    #[getter]
    fn kappa(&self) -> f64 {
        self.plan.kappa
    }

    /// numpy.ndarray, shape (3,): ``M_r^p = −H_r^a`` (N·m·s).
    #[getter]
    fn torque_impulse_nms<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec3_out(py, &self.plan.torque_impulse_nms)
    }

    /// numpy.ndarray, shape (3,): ``M_r^pm = b_r × (M_r^p × b_r)`` (N·m·s), the part ⊥ B
    /// for the magnetorquers.
    #[getter]
    fn torque_impulse_mag_nms<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec3_out(py, &self.plan.torque_impulse_mag_nms)
    }

    /// numpy.ndarray, shape (3,): ``M_r^pe = b_r ⟨M_r^p, b_r⟩`` (N·m·s), the part ∥ B
    /// (for the thrusters when :attr:`use_thrusters`, otherwise not realised this period).
    #[getter]
    fn torque_impulse_thr_nms<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec3_out(py, &self.plan.torque_impulse_thr_nms)
    }

    /// bool: ``|κ| > 1/2``: hand :attr:`torque_impulse_thr_nms` to the thruster allocator.
    #[getter]
    fn use_thrusters(&self) -> bool {
        self.plan.use_thrusters
    }

    /// numpy.ndarray, shape (3,): ``L_r^mp = b_r × M_r^pm / |B_r|`` (A·m²·s), before any
    /// scaling.
    #[getter]
    fn dipole_impulse_am2s<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec3_out(py, &self.plan.dipole_impulse_am2s)
    }

    /// numpy.ndarray, shape (3,): ``s_i = Sign l_i^mp ∈ {−1, 0, 1}`` per body axis.
    #[getter]
    fn signs<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.plan.signs)
    }

    /// numpy.ndarray, shape (3,): ``τ_i ∈ [0, T_u^m]`` (s), on-time of axis i at full
    /// dipole ``s_i l^m``.
    #[getter]
    fn on_times_s<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.plan.on_times_s)
    }

    /// float: ``τ_i = scale · τ̃_i``: 1 when not scaled, ``T_u^m / max_i τ̃_i`` when scaled,
    /// 0 for an invalid input.
    #[getter]
    fn scale(&self) -> f64 {
        self.plan.scale
    }

    /// numpy.ndarray, shape (3,): What the plan delivers with ``B`` held:
    /// ``(Σ_i s_i l^m τ_i e_i) × B_r`` (N·m·s), ``= scale · M_r^pm`` up to round-off.
    #[getter]
    fn expected_torque_impulse_nms<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec3_out(py, &self.plan.expected_torque_impulse_nms)
    }

    /// bool: The inputs could not be used; the plan is all zeros.
    #[getter]
    fn invalid_input(&self) -> bool {
        self.plan.flags.invalid_input
    }

    /// bool: ``max_i τ̃_i > T_u^m``: the on-times were scaled by :attr:`scale`.
    #[getter]
    fn scaled(&self) -> bool {
        self.plan.flags.scaled
    }

    /// The torque impulse to pass to the thruster allocator (SPEC §3) this period:
    /// ``M_r^pe`` when :attr:`use_thrusters`, else zero.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (3,)
    fn thruster_demand_nms<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec3_out(py, &self.plan.thruster_demand_nms())
    }

    /// The dipole of each axis while on, ``Σ_i s_i l^m e_i`` (A·m²).
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (3,)
    fn dipole_level_am2<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec3_out(py, &self.pwm.dipole_level_am2(&self.plan))
    }

    /// The dipole impulse the PWM delivers over the period, ``Σ_i s_i l^m τ_i e_i``
    /// (A·m²·s) (``= scale · L_r^mp``).
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (3,)
    fn delivered_dipole_impulse_am2s<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec3_out(py, &self.pwm.dipole_impulse_am2s(&self.plan))
    }

    /// The on/off edges of each axis for the plan made at ``t_r``:
    /// ``(t_r + T_zu^m, t_r + T_zu^m + τ_i)``, half-open (:meth:`dipole_at` is non-zero on
    /// axis i exactly for ``t ∈ [on, off)``).
    ///
    /// Parameters
    /// ----------
    /// t_r_s : float
    ///     Time the plan was made (start of the period, s).
    ///
    /// Returns
    /// -------
    /// list
    ///     Three entries (body x, y, z), each ``(t_on, t_off)`` or ``None`` when the axis
    ///     stays off (zero sign or on-time, or a non-finite ``t_r``).
    fn windows(&self, t_r_s: f64) -> Vec<Option<(f64, f64)>> {
        self.pwm.windows(&self.plan, t_r_s).to_vec()
    }

    /// The commanded dipole ``L^m(t)`` (A·m², body axes): ``s_i l^m`` on axis i inside its
    /// window, else 0; ``|l_i| ≤ l^m``; a NaN time gives zero.
    ///
    /// Parameters
    /// ----------
    /// t_s : float
    ///     Time (s).
    /// t_r_s : float
    ///     Time the plan was made (s).
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (3,)
    fn dipole_at<'py>(&self, py: Python<'py>, t_s: f64, t_r_s: f64) -> Bound<'py, PyArray1<f64>> {
        vec3_out(py, &self.pwm.dipole_at(&self.plan, t_s, t_r_s))
    }

    /// Every field of the plan as a dict.
    ///
    /// Returns
    /// -------
    /// dict
    ///     ``kappa``, ``torque_impulse_nms``, ``torque_impulse_mag_nms``,
    ///     ``torque_impulse_thr_nms``, ``use_thrusters``, ``dipole_impulse_am2s``,
    ///     ``signs``, ``on_times_s``, ``scale``, ``expected_torque_impulse_nms``,
    ///     ``invalid_input``, ``scaled`` (arrays of shape (3,), floats and bools).
    fn as_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let p = &self.plan;
        let d = PyDict::new(py);
        d.set_item("kappa", p.kappa)?;
        d.set_item("torque_impulse_nms", vec3_out(py, &p.torque_impulse_nms))?;
        d.set_item(
            "torque_impulse_mag_nms",
            vec3_out(py, &p.torque_impulse_mag_nms),
        )?;
        d.set_item(
            "torque_impulse_thr_nms",
            vec3_out(py, &p.torque_impulse_thr_nms),
        )?;
        d.set_item("use_thrusters", p.use_thrusters)?;
        d.set_item("dipole_impulse_am2s", vec3_out(py, &p.dipole_impulse_am2s))?;
        d.set_item("signs", PyArray1::from_slice(py, &p.signs))?;
        d.set_item("on_times_s", PyArray1::from_slice(py, &p.on_times_s))?;
        d.set_item("scale", p.scale)?;
        d.set_item(
            "expected_torque_impulse_nms",
            vec3_out(py, &p.expected_torque_impulse_nms),
        )?;
        d.set_item("invalid_input", p.flags.invalid_input)?;
        d.set_item("scaled", p.flags.scaled)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        let p = &self.plan;
        format!(
            "UnloadingPlan(kappa={}, on_times_s={:?}, signs={:?}, scale={}, \
             use_thrusters={}, scaled={}, invalid_input={})",
            p.kappa,
            p.on_times_s,
            p.signs,
            p.scale,
            pyf(p.use_thrusters),
            pyf(p.flags.scaled),
            pyf(p.flags.invalid_input)
        )
    }
}
