//! The 2-SPE gyrodyne (CMG) cluster of `gnc_core::cmg` as Python classes — SPEC §2.
//!
//! Gimbal angles and rates are arrays of shape `(4,)`, CMG `p = 1..4` at index `0..4`;
//! momenta in cluster axes are normalised (units of `h_g`), in body axes in N·m·s.
use crate::classes::param_err;
use crate::convert::{Finite, gimbals, gimbals_out, mat3, mat3_out, rows_out, vec3, vec3_out};
use gnc_core::cmg::degraded::DegradedLaw;
use gnc_core::cmg::envelope::{
    envelope_ratio, gimbal_angles_on_surface, in_envelope, max_hx_on_envelope,
};
use gnc_core::cmg::{
    Cluster2Spe, Distribution, ExplicitLaw, GimbalRateCommand, PairState, jacobian, momentum,
};
use gnc_core::{Mat3, ParamError, Vec3};
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The 2-SPE CMG cluster with its explicit distribution law (SPEC §2).
///
/// Four single-gimbal CMGs of rotor momentum ``h_g`` in two scissored pairs, gimbal
/// angles ``β_p`` from ``+x_c`` in the cluster basis ``Ox_c y_c z_c``:
///
/// * ``h_p = (cos β_p, sin β_p, 0)`` for p = 1, 2 and ``h_p = (cos β_p, 0, −sin β_p)`` for
///   p = 3, 4; ``h(β) = Σ h_p``; ``H = h_g R h(β)`` (``R``: cluster → body);
/// * ``A_h(β) = ∂h/∂β = [−y1 −y2 −z3 −z4; x1 x2 0 0; 0 0 −x3 −x4]``;
/// * torque on the body ``M^g = −Ḣ = −h_g R A_h(β) β̇`` (SPEC §2 *Reading*);
/// * distribution function ``f_ρ(β) = x̃12 − x̃34 + ρ (x̃12 x̃34 − 1)`` with
///   ``x̃12 = x12/(4 − y²)^½``, ``x̃34 = x34/(4 − z²)^½``, ``z = −(z3 + z4)``;
/// * explicit law: the rates ``v`` solve ``A_h(β) v = m^g`` and
///   ``a_fᵗ(β) v = Φ_ρ = −k_f f_ρ(β)`` in closed form (two 2×2 pair solves), with the
///   singularity-robust inverse ``Aᵗ(AAᵗ + λ²I)⁻¹``, ``λ = λ0 (1 − |det|/δ)``, for a pair
///   whose determinant ``|sin(β2 − β1)|`` or ``|sin(β3 − β4)|`` is below ``δ``;
/// * momentum envelope under ``f_ρ = 0``: ``|h_y| ≤ 2``, ``|h_z| ≤ 2``,
///   ``|h_x| ≤ (4 − h_y²)^½ + (4 − h_z²)^½``.
///
/// Parameters
/// ----------
/// h_g_nms : float
///     Rotor momentum ``h_g`` (N·m·s), finite and > 0.
/// r_body_cluster : array_like, shape (3, 3), optional
///     Mounting ``R`` (cluster → body; columns: ``x_c, y_c, z_c`` in body components), a
///     rotation matrix (``RᵗR = I``, ``det R = +1`` to 1e-9); identity when omitted.
/// rho : float, optional
///     Distribution parameter ``ρ``, ``0 < ρ < 1`` (default 0.5).
/// k_f_per_s : float, optional
///     Return gain ``k_f`` of ``Φ_ρ = −k_f f_ρ`` (1/s), finite and ≥ 0 (default 0.5).
/// delta_sing : float, optional
///     Singular threshold ``δ`` on the pair determinants, ``0 < δ < 1`` (default 0.05).
/// lambda0 : float, optional
///     Damping ``λ0`` of the singularity-robust inverse, finite and > 0 (default 0.05).
///
/// Raises
/// ------
/// ValueError
///     When a parameter is out of range or has a wrong shape (the message names it).
#[pyclass(module = "gnc._gnc", name = "Cmg2Spe")]
pub struct PyCmg2Spe {
    cluster: Cluster2Spe,
    law: ExplicitLaw,
    delta_sing: f64,
    lambda0: f64,
}

impl PyCmg2Spe {
    fn dist(&self) -> &Distribution {
        self.law.distribution()
    }

    /// Gimbal angles on `f_ρ = 0` for the normalised momentum `h`, or a `ValueError`
    /// naming `name`.
    fn surface_angles(&self, h: &Vec3, name: &str) -> PyResult<[f64; 4]> {
        gimbal_angles_on_surface(h, self.dist().rho()).ok_or_else(|| {
            let ratio = envelope_ratio(h);
            let why = if ratio > 1.0 {
                format!(
                    "is outside the momentum envelope (|h_y| <= 2, |h_z| <= 2, \
                     |h_x| <= (4 - h_y^2)^(1/2) + (4 - h_z^2)^(1/2); envelope ratio {ratio})"
                )
            } else {
                "is a degenerate boundary point of the envelope with no unique gimbal angles \
                 on f_rho = 0"
                    .to_string()
            };
            PyValueError::new_err(format!(
                "argument `{name}`: the normalised momentum {:?} {why}",
                [h.x, h.y, h.z]
            ))
        })
    }
}

#[pymethods]
impl PyCmg2Spe {
    #[new]
    #[pyo3(signature = (h_g_nms, r_body_cluster=None, rho=0.5, k_f_per_s=0.5,
                        delta_sing=0.05, lambda0=0.05))]
    fn new(
        h_g_nms: f64,
        r_body_cluster: Option<&Bound<'_, PyAny>>,
        rho: f64,
        k_f_per_s: f64,
        delta_sing: f64,
        lambda0: f64,
    ) -> PyResult<Self> {
        let r = match r_body_cluster {
            Some(o) if !o.is_none() => mat3(o, "r_body_cluster")?,
            _ => Mat3::identity(),
        };
        let cluster = Cluster2Spe::new(h_g_nms, &r).map_err(param_err)?;
        let dist = Distribution::new(rho, k_f_per_s).map_err(param_err)?;
        let law = ExplicitLaw::new(dist, delta_sing, lambda0).map_err(param_err)?;
        Ok(Self {
            cluster,
            law,
            delta_sing,
            lambda0,
        })
    }

    /// Normalised cluster momentum ``h(β) = Σ h_p`` (SPEC §2), cluster axes, units of ``h_g``.
    ///
    /// Parameters
    /// ----------
    /// beta : array_like, shape (4,)
    ///     Gimbal angles ``β_p`` (rad), finite.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (3,)
    ///     ``(x1 + x2 + x3 + x4, y1 + y2, −(z3 + z4))``; ``h(0) = (4, 0, 0)``.
    fn momentum<'py>(
        &self,
        py: Python<'py>,
        beta: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let beta = gimbals(beta, "beta", Finite::Required)?;
        Ok(vec3_out(py, &momentum(&beta)))
    }

    /// Cluster momentum in body axes, ``H = h_g R h(β)`` (SPEC §2), N·m·s.
    ///
    /// Parameters
    /// ----------
    /// beta : array_like, shape (4,)
    ///     Gimbal angles (rad), finite.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (3,)
    fn momentum_body_nms<'py>(
        &self,
        py: Python<'py>,
        beta: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let beta = gimbals(beta, "beta", Finite::Required)?;
        Ok(vec3_out(py, &self.cluster.momentum_body_nms(&beta)))
    }

    /// Jacobian ``A_h(β) = ∂h/∂β = [−y1 −y2 −z3 −z4; x1 x2 0 0; 0 0 −x3 −x4]`` (SPEC §2).
    ///
    /// Parameters
    /// ----------
    /// beta : array_like, shape (4,)
    ///     Gimbal angles (rad), finite.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (3, 4)
    ///     Column ``p`` is ``∂h/∂β_p`` (cluster axes).
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        beta: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let beta = gimbals(beta, "beta", Finite::Required)?;
        let a = jacobian(&beta);
        let rows: Vec<f64> = (0..3)
            .flat_map(|i| (0..4).map(move |j| (i, j)))
            .map(|(i, j)| a[(i, j)])
            .collect();
        Ok(rows_out(py, rows, 4))
    }

    /// Distribution function ``f_ρ(β) = x̃12 − x̃34 + ρ (x̃12 x̃34 − 1)`` (SPEC §2).
    ///
    /// Parameters
    /// ----------
    /// beta : array_like, shape (4,)
    ///     Gimbal angles (rad), finite.
    ///
    /// Returns
    /// -------
    /// float
    ///     0 on the distribution surface.
    fn f_rho(&self, beta: &Bound<'_, PyAny>) -> PyResult<f64> {
        let beta = gimbals(beta, "beta", Finite::Required)?;
        Ok(self.dist().f(&PairState::at(&beta)))
    }

    /// Gradient ``a_f(β) = ∂f_ρ/∂β`` (SPEC §2, the distribution row of the explicit law).
    ///
    /// Parameters
    /// ----------
    /// beta : array_like, shape (4,)
    ///     Gimbal angles (rad), finite.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (4,)
    fn gradient<'py>(
        &self,
        py: Python<'py>,
        beta: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let beta = gimbals(beta, "beta", Finite::Required)?;
        let g = self.dist().gradient(&PairState::at(&beta));
        Ok(gimbals_out(py, &[g.x, g.y, g.z, g.w]))
    }

    /// The explicit distribution law (SPEC §2): gimbal rates ``v`` solving
    /// ``A_h(β) v = m^g`` (3 rows) and ``a_fᵗ(β) v = −k_f f_ρ(β)`` (1 row), in closed form.
    ///
    /// Inputs are shape-checked but not screened for finiteness: the law screens them
    /// itself and returns zero rates with ``invalid_input = True``.
    ///
    /// Parameters
    /// ----------
    /// beta : array_like, shape (4,)
    ///     Measured gimbal angles ``β_k`` (rad).
    /// m_g : array_like, shape (3,)
    ///     Commanded normalised momentum rate ``m^g`` (cluster axes, 1/s); see
    ///     :meth:`rate_for_torque`.
    ///
    /// Returns
    /// -------
    /// dict
    ///     ``v_rad_s`` (4,) the rates; ``det_pair12 = sin(β2 − β1)``,
    ///     ``det_pair34 = sin(β3 − β4)``, ``det_system = det [A_h; a_fᵗ]``, ``f_rho``
    ///     (floats); ``near_singular_12``, ``near_singular_34`` (the pair used the damped
    ///     inverse, so the rows hold only approximately), ``invalid_input`` (bools).
    fn solve<'py>(
        &self,
        py: Python<'py>,
        beta: &Bound<'py, PyAny>,
        m_g: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let beta = gimbals(beta, "beta", Finite::Allowed)?;
        let m_g = vec3(m_g, "m_g", Finite::Allowed)?;
        let out = self.law.solve(&beta, &m_g);
        let h = &out.health;
        let d = PyDict::new(py);
        d.set_item("v_rad_s", gimbals_out(py, &out.v_rad_s))?;
        d.set_item("det_pair12", h.det_pair12)?;
        d.set_item("det_pair34", h.det_pair34)?;
        d.set_item("det_system", h.det_system)?;
        d.set_item("f_rho", h.f_rho)?;
        d.set_item("near_singular_12", h.near_singular_12)?;
        d.set_item("near_singular_34", h.near_singular_34)?;
        d.set_item("invalid_input", h.invalid_input)?;
        Ok(d)
    }

    /// Torque on the body for gimbal rates ``β̇``: ``M^g = −h_g R A_h(β) β̇`` (SPEC §2
    /// *Reading*), N·m, body axes.
    ///
    /// Parameters
    /// ----------
    /// beta : array_like, shape (4,)
    ///     Gimbal angles (rad), finite.
    /// beta_dot : array_like, shape (4,)
    ///     Gimbal rates (rad/s), finite.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (3,)
    fn torque_body_nm<'py>(
        &self,
        py: Python<'py>,
        beta: &Bound<'py, PyAny>,
        beta_dot: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let beta = gimbals(beta, "beta", Finite::Required)?;
        let rate = gimbals(beta_dot, "beta_dot", Finite::Required)?;
        Ok(vec3_out(py, &self.cluster.torque_body_nm(&beta, &rate)))
    }

    /// Normalised momentum rate ``m^g = −Rᵗ M / h_g`` (cluster axes, 1/s) that makes the
    /// body receive the torque ``M`` (SPEC §2 *Reading*): the right-hand side of
    /// :meth:`solve`.
    ///
    /// Parameters
    /// ----------
    /// torque_body_nm : array_like, shape (3,)
    ///     Required torque ``M`` (N·m, body axes), finite.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (3,)
    fn rate_for_torque<'py>(
        &self,
        py: Python<'py>,
        torque_body_nm: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let m = vec3(torque_body_nm, "torque_body_nm", Finite::Required)?;
        Ok(vec3_out(py, &self.cluster.normalised_rate_for_torque(&m)))
    }

    /// Envelope usage ``|h_x| / ((4 − h_y²)^½ + (4 − h_z²)^½)`` of a normalised momentum
    /// (SPEC §2 envelope under ``f_ρ = 0``).
    ///
    /// Parameters
    /// ----------
    /// h : array_like, shape (3,)
    ///     Normalised momentum (cluster axes), finite.
    ///
    /// Returns
    /// -------
    /// float
    ///     Below 1 inside, 1 on the boundary, ``inf`` when ``|h_y| > 2`` or ``|h_z| > 2``.
    #[staticmethod]
    fn envelope_ratio(h: &Bound<'_, PyAny>) -> PyResult<f64> {
        let h = vec3(h, "h", Finite::Required)?;
        Ok(envelope_ratio(&h))
    }

    /// Whether a normalised momentum is inside the envelope with a relative margin
    /// (SPEC §2): ``envelope_ratio(h) ≤ 1 − margin`` and ``|h_y|, |h_z| ≤ 2 (1 − margin)``.
    ///
    /// Parameters
    /// ----------
    /// h : array_like, shape (3,)
    ///     Normalised momentum (cluster axes), finite.
    /// margin : float, optional
    ///     Relative margin, ``0 ≤ margin < 1`` (default 0).
    ///
    /// Returns
    /// -------
    /// bool
    #[staticmethod]
    #[pyo3(signature = (h, margin=0.0))]
    fn in_envelope(h: &Bound<'_, PyAny>, margin: f64) -> PyResult<bool> {
        let h = vec3(h, "h", Finite::Required)?;
        if !(margin.is_finite() && (0.0..1.0).contains(&margin)) {
            return Err(PyValueError::new_err(format!(
                "argument `margin` = {margin} is out of range (allowed: 0 <= margin < 1)"
            )));
        }
        Ok(in_envelope(&h, margin))
    }

    /// Largest ``|h_x|`` reachable on ``f_ρ = 0`` for given ``h_y``, ``h_z`` (normalised):
    /// ``(4 − h_y²)^½ + (4 − h_z²)^½`` (SPEC §2 envelope).
    ///
    /// Parameters
    /// ----------
    /// h_y, h_z : float
    ///     Normalised momentum components, ``|h_y| ≤ 2``, ``|h_z| ≤ 2``.
    ///
    /// Returns
    /// -------
    /// float
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     When ``|h_y| > 2`` or ``|h_z| > 2`` or not finite (outside the envelope; the
    ///     message names the argument).
    #[staticmethod]
    fn max_hx_on_envelope(h_y: f64, h_z: f64) -> PyResult<f64> {
        max_hx_on_envelope(h_y, h_z).ok_or_else(|| {
            let (name, value) = if h_y.is_finite() && h_y.abs() <= 2.0 {
                ("h_z", h_z)
            } else {
                ("h_y", h_y)
            };
            PyValueError::new_err(format!(
                "argument `{name}` = {value} is outside the momentum envelope \
                 (allowed: finite and |{name}| <= 2)"
            ))
        })
    }

    /// Inverse kinematics on the distribution surface (SPEC §2): gimbal angles with
    /// ``h(β) = h`` and ``f_ρ(β) = 0`` (``gnc_core::cmg::envelope::gimbal_angles_on_surface``).
    ///
    /// ``x̃12 = t`` is the root in ``[−1, 1]`` of
    /// ``ρ q_y t² − (q_y + q_z + ρ h_x) t + (ρ q_z + h_x) = 0``; each pair then spreads
    /// symmetrically about its momentum direction with ``sin(β2 − β1) ≥ 0`` and
    /// ``sin(β3 − β4) ≥ 0``. On the faces ``|h_y| = 2`` or ``|h_z| = 2`` of the envelope a
    /// pair is collinear, ``x̃12`` or ``x̃34`` is 0/0 and :meth:`f_rho` of the returned
    /// angles is not 0 (``h(β) = h`` still holds); inside, ``f_ρ(β) = 0`` to rounding.
    ///
    /// Parameters
    /// ----------
    /// h_normalised : array_like, shape (3,)
    ///     Normalised momentum (cluster axes, units of ``h_g``), finite, inside the envelope.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (4,)
    ///     Gimbal angles (rad).
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     When ``h_normalised`` is outside the envelope (or has a wrong shape).
    fn gimbal_angles_for_momentum<'py>(
        &self,
        py: Python<'py>,
        h_normalised: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let h = vec3(h_normalised, "h_normalised", Finite::Required)?;
        Ok(gimbals_out(py, &self.surface_angles(&h, "h_normalised")?))
    }

    /// Inverse kinematics from a body-axes momentum: gimbal angles on ``f_ρ = 0`` with
    /// ``h_g R h(β) = H`` (SPEC §2), i.e. :meth:`gimbal_angles_for_momentum` of
    /// ``Rᵗ H / h_g``.
    ///
    /// Parameters
    /// ----------
    /// h_body_nms : array_like, shape (3,)
    ///     Cluster momentum ``H`` (N·m·s, body axes), finite, inside the envelope.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (4,)
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     When ``h_body_nms`` is outside the envelope (or has a wrong shape).
    fn gimbal_angles_for_body_momentum<'py>(
        &self,
        py: Python<'py>,
        h_body_nms: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let hb = vec3(h_body_nms, "h_body_nms", Finite::Required)?;
        let h = self.cluster.r_body_cluster().transpose() * hb / self.cluster.h_g_nms();
        Ok(gimbals_out(py, &self.surface_angles(&h, "h_body_nms")?))
    }

    /// float: Rotor momentum ``h_g`` (N·m·s).
    #[getter]
    fn h_g_nms(&self) -> f64 {
        self.cluster.h_g_nms()
    }

    /// numpy.ndarray, shape (3, 3): Mounting ``R`` (cluster → body).
    #[getter]
    fn r_body_cluster<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        mat3_out(py, &self.cluster.r_body_cluster())
    }

    /// float: Distribution parameter ``ρ``.
    #[getter]
    fn rho(&self) -> f64 {
        self.dist().rho()
    }

    /// float: Return gain ``k_f`` (1/s).
    #[getter]
    fn k_f_per_s(&self) -> f64 {
        self.dist().k_f_per_s()
    }

    /// float: Singular threshold ``δ`` on the pair determinants.
    #[getter]
    fn delta_sing(&self) -> f64 {
        self.delta_sing
    }

    /// float: Damping ``λ0`` of the singularity-robust inverse.
    #[getter]
    fn lambda0(&self) -> f64 {
        self.lambda0
    }

    fn __repr__(&self) -> String {
        format!(
            "Cmg2Spe(h_g_nms={}, rho={}, k_f_per_s={}, delta_sing={}, lambda0={})",
            self.cluster.h_g_nms(),
            self.dist().rho(),
            self.dist().k_f_per_s(),
            self.delta_sing,
            self.lambda0
        )
    }
}

/// `gnc-core` names the quantum `rate_quantum_rad_s` (as `CmgActuatorParams`); report it
/// under the Python argument name.
fn command_param_err(e: ParamError) -> PyErr {
    PyValueError::new_err(e.to_string().replace("rate_quantum_rad_s", "quantum_rad_s"))
}

/// The digital gimbal-rate command of SPEC §2: ``u_p = Sat(β̇^m, Qntr(β̇_0, v_p))`` with
/// the level quantiser ``Qntr(a, x) = a · E[x/a + 0.5 · Sign x]`` (``E``: integer part),
/// held over the control period ``T_u`` by the executive.
///
/// Parameters
/// ----------
/// rate_max_rad_s : float
///     Saturation ``β̇^m`` (rad/s), finite and > 0.
/// quantum_rad_s : float
///     Rate quantum ``β̇_0`` (rad/s), ``0 < β̇_0 ≤ β̇^m``.
///
/// Raises
/// ------
/// ValueError
///     When a parameter is out of range (the message names it).
#[pyclass(module = "gnc._gnc", name = "GimbalRateCommand")]
pub struct PyGimbalRateCommand {
    inner: GimbalRateCommand,
}

#[pymethods]
impl PyGimbalRateCommand {
    #[new]
    fn new(rate_max_rad_s: f64, quantum_rad_s: f64) -> PyResult<Self> {
        Ok(Self {
            inner: GimbalRateCommand::new(rate_max_rad_s, quantum_rad_s)
                .map_err(command_param_err)?,
        })
    }

    /// Quantise and saturate gimbal rates: ``u_p = Sat(β̇^m, Qntr(β̇_0, v_p))``.
    ///
    /// Parameters
    /// ----------
    /// v : array_like, shape (4,)
    ///     Law rates ``v`` (rad/s), finite.
    ///
    /// Returns
    /// -------
    /// tuple
    ///     ``(u, saturated)``: the command (4,) (each a multiple of ``β̇_0`` or ``±β̇^m``)
    ///     and whether any component saturated.
    fn apply<'py>(
        &self,
        py: Python<'py>,
        v: &Bound<'py, PyAny>,
    ) -> PyResult<(Bound<'py, PyArray1<f64>>, bool)> {
        let v = gimbals(v, "v", Finite::Required)?;
        let (u, saturated) = self.inner.apply(&v);
        Ok((gimbals_out(py, &u), saturated))
    }

    /// float: Saturation ``β̇^m`` (rad/s).
    #[getter]
    fn rate_max_rad_s(&self) -> f64 {
        self.inner.rate_max_rad_s()
    }

    /// float: Rate quantum ``β̇_0`` (rad/s).
    #[getter]
    fn quantum_rad_s(&self) -> f64 {
        self.inner.quantum_rad_s()
    }

    fn __repr__(&self) -> String {
        format!(
            "GimbalRateCommand(rate_max_rad_s={}, quantum_rad_s={})",
            self.inner.rate_max_rad_s(),
            self.inner.quantum_rad_s()
        )
    }
}

/// The three-CMG law for one failed gyrodyne (SPEC §2 degraded mode;
/// ``gnc_core::cmg::degraded``).
///
/// With CMG ``k`` failed, the other three columns of ``A_h(β)`` form ``A_3`` and the rates
/// are ``v = A_3⁻¹ m^g`` (no redundancy left, no distribution row), ``v_k = 0``. Near the
/// three-CMG singular set (``|det A_3| < δ``) the singularity-robust inverse
/// ``A_3ᵗ (A_3 A_3ᵗ + λ² I)⁻¹``, ``λ = λ0 (1 − |det|/δ)``, keeps the rates bounded (at the
/// cost of a torque error) and the output is flagged.
///
/// Parameters
/// ----------
/// delta_sing : float
///     Singular threshold ``δ`` on ``|det A_3|``, ``0 < δ < 1``.
/// lambda0 : float
///     Damping ``λ0``, finite and > 0.
///
/// Raises
/// ------
/// ValueError
///     When a parameter is out of range (the message names it).
#[pyclass(module = "gnc._gnc", name = "DegradedCmgLaw")]
pub struct PyDegradedCmgLaw {
    inner: DegradedLaw,
    delta_sing: f64,
    lambda0: f64,
}

#[pymethods]
impl PyDegradedCmgLaw {
    #[new]
    fn new(delta_sing: f64, lambda0: f64) -> PyResult<Self> {
        Ok(Self {
            inner: DegradedLaw::new(delta_sing, lambda0).map_err(param_err)?,
            delta_sing,
            lambda0,
        })
    }

    /// Gimbal rates of the three healthy CMGs for the normalised momentum rate ``m^g``.
    ///
    /// Inputs are shape-checked but not screened for finiteness: the law screens them
    /// itself and returns zero rates with ``invalid_input = True``.
    ///
    /// Parameters
    /// ----------
    /// beta : array_like, shape (4,)
    ///     Gimbal angles (rad).
    /// m_g : array_like, shape (3,)
    ///     Normalised momentum rate ``m^g`` (cluster axes, 1/s).
    /// failed_index : int
    ///     The failed CMG, 0-based (0..3 for CMG 1..4).
    ///
    /// Returns
    /// -------
    /// dict
    ///     ``v_rad_s`` (4,) with ``v_rad_s[failed_index] = 0``; ``det`` (``det A_3``);
    ///     ``near_singular`` (the damped inverse was used), ``invalid_input`` (bools).
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     When ``failed_index`` is not in 0..3 or an array has a wrong shape.
    fn solve<'py>(
        &self,
        py: Python<'py>,
        beta: &Bound<'py, PyAny>,
        m_g: &Bound<'py, PyAny>,
        failed_index: i64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let beta = gimbals(beta, "beta", Finite::Allowed)?;
        let m_g = vec3(m_g, "m_g", Finite::Allowed)?;
        let failed = usize::try_from(failed_index)
            .ok()
            .filter(|k| *k < 4)
            .ok_or_else(|| {
                PyValueError::new_err(format!(
                    "argument `failed_index` = {failed_index} is out of range \
                     (allowed: 0..3, the 0-based CMG index)"
                ))
            })?;
        let out = self.inner.solve(&beta, &m_g, failed);
        let d = PyDict::new(py);
        d.set_item("v_rad_s", gimbals_out(py, &out.v_rad_s))?;
        d.set_item("det", out.det)?;
        d.set_item("near_singular", out.near_singular)?;
        d.set_item("invalid_input", out.invalid_input)?;
        Ok(d)
    }

    /// float: Singular threshold ``δ`` on ``|det A_3|``.
    #[getter]
    fn delta_sing(&self) -> f64 {
        self.delta_sing
    }

    /// float: Damping ``λ0``.
    #[getter]
    fn lambda0(&self) -> f64 {
        self.lambda0
    }

    fn __repr__(&self) -> String {
        format!(
            "DegradedCmgLaw(delta_sing={}, lambda0={})",
            self.delta_sing, self.lambda0
        )
    }
}
