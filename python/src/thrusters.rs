//! The eight PWM thrusters of `gnc_core::thrusters` (layout, explicit allocation law, PWM)
//! and the optimal reference allocator of `sim::analysis::optimal_allocation` — SPEC §3.
//!
//! Thruster `p = 1..8` of the papers is index `p − 1`; per-thruster arrays have shape
//! `(8,)` (on-times, commands, failure masks) or `(8, 3)` (points, nozzle axes). Impulses
//! are body axes: force impulse `R^p` in N·s, moment impulse `M^p` about O in N·m·s.
use crate::classes::param_err;
use crate::convert::{Finite, mask8, rows_out, rows8x3, rows8x3_out, vec3, vec3_out, vec8};
use gnc_core::Vec3;
use gnc_core::thrusters::{
    Allocation, EO_PERIOD_S, EO_THRUST_N, ExplicitAllocator, NullShift, Pwm, RV_PERIOD_S,
    RV_THRUST_N, ThrusterLayout,
};
use nalgebra::SMatrix;
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sim::analysis::optimal_allocation::{OptimalAllocator, Stage2};

/// Two arrays of shape (3,) returned together (force, torque).
type Pair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// The eight thrusters of SPEC §3: points ``ρ_p``, unit nozzle axes ``e_p``, thrust
/// ``P^m``, and the checked allocation matrix ``D^e`` with its null space.
///
/// When on, thruster ``p`` pushes the body with ``P_p = −P^m e_p`` at ``ρ_p`` (the exhaust
/// leaves along ``+e_p``); total force ``R^e = Σ P_p``, moment about O
/// ``M^e = Σ ρ_p × P_p``. With on-times ``τ_p`` over a period
///
/// * ``{R ; M/ρ} = P^m D^e τ``, ``D^e`` (6×8) with columns ``{−e_p ; −r_p × e_p}``,
///   ``r_p = ρ_p/ρ``;
/// * demand ``t^p = {R^p/P^m ; M^p/(P^m ρ)}`` (s), to be met by ``D^e τ = t^p``;
/// * ``ρ`` is the common ``|ρ_p|`` of the symmetric layouts, ``max_p |ρ_p|`` otherwise.
///
/// Construction checks the capability: ``rank D^e = 6`` and a strictly positive null
/// vector (then every demand has non-negative on-times).
///
/// Parameters
/// ----------
/// positions_body_m : array_like, shape (8, 3)
///     Points ``ρ_p`` (m, body axes, about O), finite, not all zero.
/// nozzle_dirs_body : array_like, shape (8, 3)
///     Nozzle axes ``e_p`` (body axes; normalised here), finite and non-zero.
/// thrust_n : float
///     Thrust ``P^m`` (N), finite and > 0.
///
/// Raises
/// ------
/// ValueError
///     A wrong shape or out-of-range value, or a layout without full capability (rank < 6,
///     or no strictly positive null vector); the message names the argument.
#[pyclass(module = "gnc._gnc", name = "ThrusterLayout", frozen)]
pub struct PyThrusterLayout {
    pub(crate) inner: ThrusterLayout,
}

#[pymethods]
impl PyThrusterLayout {
    #[new]
    fn new(
        positions_body_m: &Bound<'_, PyAny>,
        nozzle_dirs_body: &Bound<'_, PyAny>,
        thrust_n: f64,
    ) -> PyResult<Self> {
        let pos = rows8x3(positions_body_m, "positions_body_m")?;
        let dirs = rows8x3(nozzle_dirs_body, "nozzle_dirs_body")?;
        Ok(Self {
            inner: ThrusterLayout::new(&pos, &dirs, thrust_n).map_err(param_err)?,
        })
    }

    /// The EO layout (SPEC §3): eight electric thrusters at the corners of a
    /// 2.0 × 1.6 × 1.4 m body (``b = (1.0, 0.8, 0.7)`` m), two groups of four on the ±x
    /// faces canted by ``α^e = β^e = 20°``, ``P^m = 83 mN``.
    ///
    /// Returns
    /// -------
    /// ThrusterLayout
    #[staticmethod]
    fn eo_default() -> PyResult<Self> {
        Ok(Self {
            inner: ThrusterLayout::eo_default().map_err(param_err)?,
        })
    }

    /// The RV layout (SPEC §3): eight DST-25 (``P^m = 25 N``) in the symmetric box scheme
    /// with cant angles ``α^e, β^e`` and offsets ``b_x, b_y, b_z``; the defaults are the
    /// project's choice (:meth:`rv_default_params`: 20°, 30°, 1.2 m, 1.0 m, 0.9 m).
    ///
    /// Corner signs ``(s_x, s_y, s_z)`` by index, ``ρ_p = (s_x b_x, s_y b_y, s_z b_z)``,
    /// ``e_p ∝ (s_x, s_y tan α^e, −s_z tan β^e)``.
    ///
    /// Parameters
    /// ----------
    /// alpha_deg, beta_deg : float, optional
    ///     Cant angles (deg), finite, ``|·| < 90``.
    /// b_x_m, b_y_m, b_z_m : float, optional
    ///     Box half-sizes (m), finite and > 0.
    ///
    /// Returns
    /// -------
    /// ThrusterLayout
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     A parameter out of range (the message names it).
    #[staticmethod]
    #[pyo3(signature = (alpha_deg=ThrusterLayout::rv_default_params().0,
                        beta_deg=ThrusterLayout::rv_default_params().1,
                        b_x_m=ThrusterLayout::rv_default_params().2,
                        b_y_m=ThrusterLayout::rv_default_params().3,
                        b_z_m=ThrusterLayout::rv_default_params().4),
           text_signature = "(alpha_deg=20.0, beta_deg=30.0, b_x_m=1.2, b_y_m=1.0, b_z_m=0.9)")]
    fn rv_default(
        alpha_deg: f64,
        beta_deg: f64,
        b_x_m: f64,
        b_y_m: f64,
        b_z_m: f64,
    ) -> PyResult<Self> {
        Ok(Self {
            inner: ThrusterLayout::rv_default(alpha_deg, beta_deg, b_x_m, b_y_m, b_z_m)
                .map_err(param_err)?,
        })
    }

    /// The project's RV layout parameters, the defaults of :meth:`rv_default`.
    ///
    /// Returns
    /// -------
    /// dict
    ///     ``alpha_deg``, ``beta_deg``, ``b_x_m``, ``b_y_m``, ``b_z_m`` (floats).
    #[staticmethod]
    fn rv_default_params(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
        let (a, b, x, y, z) = ThrusterLayout::rv_default_params();
        let d = PyDict::new(py);
        d.set_item("alpha_deg", a)?;
        d.set_item("beta_deg", b)?;
        d.set_item("b_x_m", x)?;
        d.set_item("b_y_m", y)?;
        d.set_item("b_z_m", z)?;
        Ok(d)
    }

    /// The symmetric box layout (SPEC §3 RV scheme) with any half-sizes, cant angles and
    /// thrust: ``ρ_p = (s_x b_x, s_y b_y, s_z b_z)``,
    /// ``e_p ∝ (s_x, s_y tan α^e, −s_z tan β^e)``, corner signs by index
    /// ``s_x = (+,+,+,+,−,−,−,−)``, ``s_y = (+,−,−,+,+,−,−,+)``, ``s_z = (+,+,−,−,+,+,−,−)``.
    ///
    /// Parameters
    /// ----------
    /// b_x_m, b_y_m, b_z_m : float
    ///     Half-sizes (m), finite and > 0.
    /// alpha_deg, beta_deg : float
    ///     Cant angles (deg), finite, ``|·| < 90``.
    /// thrust_n : float
    ///     ``P^m`` (N), finite and > 0.
    ///
    /// Returns
    /// -------
    /// ThrusterLayout
    #[staticmethod]
    fn box_symmetric(
        b_x_m: f64,
        b_y_m: f64,
        b_z_m: f64,
        alpha_deg: f64,
        beta_deg: f64,
        thrust_n: f64,
    ) -> PyResult<Self> {
        Ok(Self {
            inner: ThrusterLayout::box_symmetric(
                b_x_m, b_y_m, b_z_m, alpha_deg, beta_deg, thrust_n,
            )
            .map_err(param_err)?,
        })
    }

    /// float: EO thrust ``P^m`` (N), 0.083.
    #[classattr]
    #[allow(non_snake_case)]
    fn EO_THRUST_N() -> f64 {
        EO_THRUST_N
    }

    /// float: EO PWM period ``T_u^e`` (s), 32.
    #[classattr]
    #[allow(non_snake_case)]
    fn EO_PERIOD_S() -> f64 {
        EO_PERIOD_S
    }

    /// float: RV DST-25 thrust ``P^m`` (N), 25.
    #[classattr]
    #[allow(non_snake_case)]
    fn RV_THRUST_N() -> f64 {
        RV_THRUST_N
    }

    /// float: RV PWM period ``T_u^e`` (s), 4.
    #[classattr]
    #[allow(non_snake_case)]
    fn RV_PERIOD_S() -> f64 {
        RV_PERIOD_S
    }

    /// numpy.ndarray, shape (8, 3): Points ``ρ_p`` (m, body axes).
    #[getter]
    fn positions_body_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        rows8x3_out(py, self.inner.positions_body_m())
    }

    /// numpy.ndarray, shape (8, 3): Unit nozzle axes ``e_p`` (body axes); thrust is
    /// ``−P^m e_p``.
    #[getter]
    fn nozzle_dirs_body<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        rows8x3_out(py, self.inner.nozzle_dirs_body())
    }

    /// float: Thrust ``P^m`` (N).
    #[getter]
    fn thrust_n(&self) -> f64 {
        self.inner.thrust_n()
    }

    /// float: ``ρ`` (m): the common ``|ρ_p|``, or ``max_p |ρ_p|`` when the arms differ.
    #[getter]
    fn rho_m(&self) -> f64 {
        self.inner.rho_m()
    }

    /// bool: All ``|ρ_p|`` are equal (to 1e-9 relative), SPEC §3's symmetric case.
    #[getter]
    fn equal_arms(&self) -> bool {
        self.inner.equal_arms()
    }

    /// float: ``min_p n_p`` of :meth:`positive_null_vector` (> 0; ``1/√8`` for the box
    /// layouts).
    #[getter]
    fn positivity_margin(&self) -> f64 {
        self.inner.positivity_margin()
    }

    /// The allocation matrix ``D^e`` (SPEC §3): columns ``{−e_p ; −r_p × e_p}``,
    /// ``r_p = ρ_p/ρ``.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (6, 8)
    fn d_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let d = self.inner.d_matrix();
        matrix_out(py, &d)
    }

    /// Orthonormal null basis ``N`` of ``D^e`` (``D^e N = 0``): column 0 is the most
    /// positive unit null vector ``n`` (maximising ``min_p n_p``), column 1 completes the
    /// basis. For the box layouts ``N = [1, w]/√8``, ``w = s_x s_y s_z``.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (8, 2)
    fn null_basis<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let n = self.inner.null_basis();
        matrix_out(py, &n)
    }

    /// The most positive unit null vector ``n`` of ``D^e`` (column 0 of
    /// :meth:`null_basis`; ``(1, …, 1)/√8`` for the box layouts).
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (8,)
    fn positive_null_vector<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.positive_null_vector().as_slice())
    }

    /// Singular values of ``D^e``, descending.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (6,)
    fn singular_values<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.singular_values().as_slice())
    }

    /// Normalised demand ``t^p = {R^p/P^m ; M^p/(P^m ρ)}`` (s) of SPEC §3.
    ///
    /// Parameters
    /// ----------
    /// impulse_force_body_ns : array_like, shape (3,)
    ///     Force impulse ``R^p`` (N·s, body axes), finite.
    /// impulse_torque_body_nms : array_like, shape (3,)
    ///     Moment impulse ``M^p`` about O (N·m·s, body axes), finite.
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (6,)
    fn demand<'py>(
        &self,
        py: Python<'py>,
        impulse_force_body_ns: &Bound<'py, PyAny>,
        impulse_torque_body_nms: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (f, m) = impulse_args(
            impulse_force_body_ns,
            impulse_torque_body_nms,
            Finite::Required,
        )?;
        let t = self.inner.demand(&f, &m);
        Ok(PyArray1::from_slice(py, t.as_slice()))
    }

    /// Impulses of the on-times ``τ`` (SPEC §3): ``R = Σ −P^m τ_p e_p`` and
    /// ``M = Σ ρ_p × (−P^m τ_p e_p)`` (about O), body axes.
    ///
    /// Parameters
    /// ----------
    /// on_times_s : array_like, shape (8,)
    ///     On-times ``τ_p`` (s), finite (not bounded here).
    ///
    /// Returns
    /// -------
    /// tuple
    ///     ``(force_ns, torque_nms)``, arrays of shape (3,).
    fn impulses<'py>(
        &self,
        py: Python<'py>,
        on_times_s: &Bound<'py, PyAny>,
    ) -> PyResult<Pair<'py>> {
        let tau = vec8(on_times_s, "on_times_s", Finite::Required)?;
        let (r, m) = self.inner.impulses(&tau);
        Ok((vec3_out(py, &r), vec3_out(py, &m)))
    }

    fn __repr__(&self) -> String {
        format!(
            "ThrusterLayout(thrust_n={}, rho_m={}, equal_arms={})",
            self.inner.thrust_n(),
            self.inner.rho_m(),
            if self.inner.equal_arms() {
                "True"
            } else {
                "False"
            }
        )
    }
}

/// The two impulse arguments `R^p` (N·s) and `M^p` (N·m·s), shape `(3,)` each.
fn impulse_args(
    force: &Bound<'_, PyAny>,
    torque: &Bound<'_, PyAny>,
    finite: Finite,
) -> PyResult<(Vec3, Vec3)> {
    Ok((
        vec3(force, "impulse_force_body_ns", finite)?,
        vec3(torque, "impulse_torque_body_nms", finite)?,
    ))
}

/// `ndarray(R, C)` of a fixed-size matrix (row-major, `out[i, j] = m[(i, j)]`).
fn matrix_out<'py, const R: usize, const C: usize>(
    py: Python<'py>,
    m: &SMatrix<f64, R, C>,
) -> Bound<'py, PyArray2<f64>> {
    let values = (0..R)
        .flat_map(|i| (0..C).map(move |j| m[(i, j)]))
        .collect();
    rows_out(py, values, C)
}

fn null_shift_arg(name: &str) -> PyResult<NullShift> {
    match name {
        "along_positive" => Ok(NullShift::AlongPositive),
        "min_propellant" => Ok(NullShift::MinPropellant),
        other => Err(PyValueError::new_err(format!(
            "argument `null_shift` = {other:?} is not allowed \
             (allowed: \"along_positive\", \"min_propellant\")"
        ))),
    }
}

fn null_shift_name(s: NullShift) -> &'static str {
    match s {
        NullShift::AlongPositive => "along_positive",
        NullShift::MinPropellant => "min_propellant",
    }
}

fn build_allocator(
    layout: &ThrusterLayout,
    period_s: f64,
    failed: Option<&Bound<'_, PyAny>>,
    null_shift: &str,
) -> PyResult<ExplicitAllocator> {
    let mask = mask8(failed, "failed")?;
    let shift = null_shift_arg(null_shift)?;
    let base = ExplicitAllocator::new(layout, period_s)
        .map_err(param_err)?
        .with_null_shift(shift);
    if mask.iter().any(|f| *f) {
        base.with_failed(mask).map_err(param_err)
    } else {
        Ok(base)
    }
}

fn allocation_dict<'py>(py: Python<'py>, a: &Allocation) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("on_times_s", PyArray1::from_slice(py, &a.on_times_s))?;
    d.set_item("scale", a.scale)?;
    d.set_item("residual_force_ns", vec3_out(py, &a.residual_force_ns))?;
    d.set_item("residual_torque_nms", vec3_out(py, &a.residual_torque_nms))?;
    d.set_item("propellant_time_s", a.propellant_time_s)?;
    d.set_item("scaled", a.status.scaled)?;
    d.set_item("unreachable", a.status.unreachable)?;
    d.set_item("invalid_input", a.status.invalid_input)?;
    d.set_item("lost_capability", a.status.lost_capability)?;
    Ok(d)
}

/// The explicit thruster allocation law of SPEC §3 for a layout, a PWM period ``T_u^e``
/// and a failed-off mask (``gnc_core::thrusters::ExplicitAllocator``), built once and
/// reused for every demand.
///
/// * ``t^p = {R^p/P^m ; M^p/(P^m ρ)}``, ``τ0 = (D^e)^# t^p``,
///   ``(D^e)^# = (D^e)^t (D^e (D^e)^t)^-1``;
/// * ``τ = τ0 + N c`` with ``min_p τ_p = 0``: by default (``null_shift="along_positive"``,
///   the papers' law) ``τ = τ0 + s n``, ``s = max_p (−τ0_p / n_p)`` along the strictly
///   positive null vector ``n`` — the least ``Σ τ_p`` on that line; with
///   ``null_shift="min_propellant"`` the least ``Σ τ_p`` over the whole 2-D family
///   (exact vertex enumeration);
/// * if ``max_p τ_p > T_u^e`` every ``τ_p`` is scaled by ``T_u^e / max_p τ_p`` (direction
///   kept, ``scale`` reported);
/// * failed-off thrusters get ``τ_p = 0`` and the law is rebuilt for the others; for the
///   box layouts one failure loses a cone of demand directions (``lost_capability``), an
///   unreachable demand is approximated and flagged ``unreachable``.
///
/// Parameters
/// ----------
/// layout : ThrusterLayout
/// period_s : float
///     PWM period ``T_u^e`` (s), finite and > 0.
/// failed : sequence of 8 bool, optional
///     ``True`` for a failed-off thruster (index ``p − 1``); all working when omitted.
/// null_shift : {"along_positive", "min_propellant"}, optional
///     Rule for the null-space component (default ``"along_positive"``).
///
/// Raises
/// ------
/// ValueError
///     A parameter out of range or of a wrong shape (the message names it).
#[pyclass(module = "gnc._gnc", name = "ExplicitAllocator", frozen)]
pub struct PyExplicitAllocator {
    inner: ExplicitAllocator,
}

#[pymethods]
impl PyExplicitAllocator {
    #[new]
    #[pyo3(signature = (layout, period_s, failed=None, null_shift="along_positive"))]
    fn new(
        layout: PyRef<'_, PyThrusterLayout>,
        period_s: f64,
        failed: Option<&Bound<'_, PyAny>>,
        null_shift: &str,
    ) -> PyResult<Self> {
        Ok(Self {
            inner: build_allocator(&layout.inner, period_s, failed, null_shift)?,
        })
    }

    /// On-times for the impulses ``R^p`` and ``M^p`` to be produced over the coming period
    /// (SPEC §3 explicit law; see the class docs).
    ///
    /// The impulses are shape-checked but not screened for finiteness: the law screens
    /// them itself (zero on-times, ``invalid_input = True``).
    ///
    /// Parameters
    /// ----------
    /// impulse_force_body_ns : array_like, shape (3,)
    ///     Force impulse ``R^p`` (N·s, body axes).
    /// impulse_torque_body_nms : array_like, shape (3,)
    ///     Moment impulse ``M^p`` about O (N·m·s, body axes).
    ///
    /// Returns
    /// -------
    /// dict
    ///     ``on_times_s`` (8,) with ``0 ≤ τ_p ≤ T_u^e``; ``scale`` (1 = not scaled);
    ///     ``residual_force_ns``, ``residual_torque_nms`` (3,) demanded minus realised;
    ///     ``propellant_time_s`` ``Σ τ_p``; flags ``scaled``, ``unreachable``,
    ///     ``invalid_input``, ``lost_capability``.
    fn allocate<'py>(
        &self,
        py: Python<'py>,
        impulse_force_body_ns: &Bound<'py, PyAny>,
        impulse_torque_body_nms: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (f, m) = impulse_args(
            impulse_force_body_ns,
            impulse_torque_body_nms,
            Finite::Allowed,
        )?;
        allocation_dict(py, &self.inner.allocate(&f, &m))
    }

    /// Whether the working thrusters can make the impulses with non-negative on-times
    /// (ignoring the period bound, which scaling handles); ``False`` for non-finite input.
    /// Exact when ``capability()["cone_exact"]``.
    ///
    /// Parameters
    /// ----------
    /// impulse_force_body_ns : array_like, shape (3,)
    /// impulse_torque_body_nms : array_like, shape (3,)
    ///
    /// Returns
    /// -------
    /// bool
    fn reachable(
        &self,
        impulse_force_body_ns: &Bound<'_, PyAny>,
        impulse_torque_body_nms: &Bound<'_, PyAny>,
    ) -> PyResult<bool> {
        let (f, m) = impulse_args(
            impulse_force_body_ns,
            impulse_torque_body_nms,
            Finite::Allowed,
        )?;
        Ok(self.inner.reachable(&f, &m))
    }

    /// The unit null vector ``n`` of the working columns used for the shift (zero when
    /// there is none).
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (8,)
    fn null_vector<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.null_vector().as_slice())
    }

    /// ``D^e`` over the working thrusters (failed columns zero).
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (6, 8)
    fn d_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let d = self.inner.d_matrix();
        matrix_out(py, &d)
    }

    /// ``(D^e)^# = (D^e)^t (D^e (D^e)^t)^-1`` over the working thrusters (failed rows
    /// zero).
    ///
    /// Returns
    /// -------
    /// numpy.ndarray, shape (8, 6)
    fn pseudo_inverse<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let p = self.inner.pseudo_inverse();
        matrix_out(py, &p)
    }

    /// What the working thrusters can still do, in the demand space
    /// ``t = {R/P^m ; M/(P^m ρ)}``: ``t`` is reachable with ``τ ≥ 0`` iff ``u · t = 0`` for
    /// every ``lost_subspace`` row and ``g · t ≥ 0`` for every ``half_spaces`` row.
    ///
    /// Returns
    /// -------
    /// dict
    ///     ``rank``, ``null_dim`` (int); ``positive_null``, ``full``, ``cone_exact``
    ///     (bool); ``margin`` (float, best ``min_p n_p``); ``lost_subspace`` (k, 6) and
    ///     ``half_spaces`` (m, 6) unit vectors.
    fn capability<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let c = self.inner.capability();
        let rows = |vs: &[nalgebra::SVector<f64, 6>], n: usize| -> Vec<f64> {
            vs.iter()
                .take(n)
                .flat_map(|v| v.iter().copied().collect::<Vec<_>>())
                .collect()
        };
        let d = PyDict::new(py);
        d.set_item("rank", c.rank)?;
        d.set_item("null_dim", c.null_dim)?;
        d.set_item("positive_null", c.positive_null)?;
        d.set_item("full", c.full())?;
        d.set_item("margin", c.margin)?;
        d.set_item(
            "lost_subspace",
            rows_out(py, rows(&c.lost_subspace, c.lost_subspace_dim), 6),
        )?;
        d.set_item(
            "half_spaces",
            rows_out(py, rows(&c.half_spaces, c.half_space_count), 6),
        )?;
        d.set_item("cone_exact", c.cone_exact)?;
        Ok(d)
    }

    /// ThrusterLayout: The layout (a copy).
    #[getter]
    fn layout(&self) -> PyThrusterLayout {
        PyThrusterLayout {
            inner: *self.inner.layout(),
        }
    }

    /// float: PWM period ``T_u^e`` (s).
    #[getter]
    fn period_s(&self) -> f64 {
        self.inner.period_s()
    }

    /// numpy.ndarray of bool, shape (8,): The failed-off mask.
    #[getter]
    fn failed<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        PyArray1::from_slice(py, &self.inner.failed_mask())
    }

    /// str: The null-space rule, ``"along_positive"`` or ``"min_propellant"``.
    #[getter]
    fn null_shift(&self) -> &'static str {
        null_shift_name(self.inner.null_shift())
    }

    fn __repr__(&self) -> String {
        let failed: Vec<usize> = (0..8).filter(|&p| self.inner.failed_mask()[p]).collect();
        format!(
            "ExplicitAllocator(period_s={}, failed={:?}, null_shift={:?})",
            self.inner.period_s(),
            failed,
            null_shift_name(self.inner.null_shift())
        )
    }
}

/// One explicit allocation (SPEC §3): :class:`ExplicitAllocator` built for this call.
///
/// Parameters
/// ----------
/// layout : ThrusterLayout
/// impulse_force_body_ns : array_like, shape (3,)
///     Force impulse ``R^p`` (N·s, body axes); non-finite → ``invalid_input``.
/// impulse_torque_body_nms : array_like, shape (3,)
///     Moment impulse ``M^p`` about O (N·m·s, body axes).
/// period_s : float
///     PWM period ``T_u^e`` (s), finite and > 0.
/// failed : sequence of 8 bool, optional
///     Failed-off thrusters.
/// null_shift : {"along_positive", "min_propellant"}, optional
///
/// Returns
/// -------
/// dict
///     As :meth:`ExplicitAllocator.allocate`.
#[pyfunction]
#[pyo3(signature = (layout, impulse_force_body_ns, impulse_torque_body_nms, period_s,
                    failed=None, null_shift="along_positive"))]
pub fn allocate_explicit<'py>(
    py: Python<'py>,
    layout: PyRef<'py, PyThrusterLayout>,
    impulse_force_body_ns: &Bound<'py, PyAny>,
    impulse_torque_body_nms: &Bound<'py, PyAny>,
    period_s: f64,
    failed: Option<&Bound<'py, PyAny>>,
    null_shift: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let (f, m) = impulse_args(
        impulse_force_body_ns,
        impulse_torque_body_nms,
        Finite::Allowed,
    )?;
    let a = build_allocator(&layout.inner, period_s, failed, null_shift)?;
    allocation_dict(py, &a.allocate(&f, &m))
}

fn stage2_name(s: Stage2) -> &'static str {
    match s {
        Stage2::Equality => "equality",
        Stage2::Unique => "unique",
        Stage2::Band => "band",
        Stage2::Stage1Only => "stage1_only",
    }
}

/// The optimal reference allocation of SPEC §3 (``sim::analysis::optimal_allocation``,
/// interior-point solver clarabel), to measure the explicit law against.
///
/// Lexicographic, over the box ``0 ≤ τ_p ≤ T_u^e`` with ``τ_p = 0`` for failed
/// thrusters: first the least impulse error ``min ‖D^e τ − t^p‖`` (a QP), then the least
/// propellant ``min Σ τ_p`` among its minimisers (an LP), with an active-set polish. The
/// GIL is released while solving.
///
/// Parameters
/// ----------
/// layout : ThrusterLayout
/// impulse_force_body_ns : array_like, shape (3,)
///     Force impulse ``R^p`` (N·s, body axes), finite.
/// impulse_torque_body_nms : array_like, shape (3,)
///     Moment impulse ``M^p`` about O (N·m·s, body axes), finite.
/// period_s : float
///     PWM period ``T_u^e`` (s), finite and > 0.
/// failed : sequence of 8 bool, optional
///     Failed-off thrusters (at least one must work).
///
/// Returns
/// -------
/// dict
///     ``on_times_s`` (8,); ``error_norm`` ``‖D^e τ − t^p‖₂`` (s: impulse per ``P^m``,
///     torque rows also per ``ρ``); ``propellant_time_s`` ``Σ τ_p``; ``feasible`` (the
///     demand is met, relative error < 1e-9); ``residual_force_ns``,
///     ``residual_torque_nms`` (3,) demanded minus realised; ``iterations`` (int, all
///     interior-point solves); ``stage2`` (``"equality"``, ``"unique"``, ``"band"`` or
///     ``"stage1_only"``); ``polished`` (bool); ``solve_time_s`` (float).
///
/// Raises
/// ------
/// ValueError
///     A wrong shape, non-finite impulses, a period out of range, or every thruster
///     failed (the message names the argument).
/// RuntimeError
///     The solver failed.
#[pyfunction]
#[pyo3(signature = (layout, impulse_force_body_ns, impulse_torque_body_nms, period_s,
                    failed=None))]
pub fn allocate_optimal<'py>(
    py: Python<'py>,
    layout: PyRef<'py, PyThrusterLayout>,
    impulse_force_body_ns: &Bound<'py, PyAny>,
    impulse_torque_body_nms: &Bound<'py, PyAny>,
    period_s: f64,
    failed: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (f, m) = impulse_args(
        impulse_force_body_ns,
        impulse_torque_body_nms,
        Finite::Required,
    )?;
    if !(period_s.is_finite() && period_s > 0.0) {
        return Err(PyValueError::new_err(format!(
            "argument `period_s` = {period_s} is out of range (allowed: finite and > 0)"
        )));
    }
    let mask = mask8(failed, "failed")?;
    if mask.iter().all(|x| *x) {
        return Err(PyValueError::new_err(
            "argument `failed`: every thruster is failed (at least one must work)",
        ));
    }
    let l = layout.inner;
    let t = l.demand(&f, &m);
    if !t.iter().all(|x| x.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "arguments `impulse_force_body_ns`, `impulse_torque_body_nms`: the demand \
             t^p = {{R^p/P^m ; M^p/(P^m rho)}} overflows ({:?})",
            t.as_slice()
        )));
    }
    let out = py.detach(move || {
        let mut alloc =
            OptimalAllocator::new(&l.d_matrix(), l.thrust_n(), l.rho_m(), period_s, mask)?;
        alloc.allocate(&f, &m)
    });
    let out = out.map_err(|e| PyRuntimeError::new_err(format!("optimal allocation: {e}")))?;
    let (r, mm): (Vec3, Vec3) = l.impulses(&out.on_times_s);
    let d = PyDict::new(py);
    d.set_item("on_times_s", PyArray1::from_slice(py, &out.on_times_s))?;
    d.set_item("error_norm", out.error_norm)?;
    d.set_item("propellant_time_s", out.propellant_time_s)?;
    d.set_item("feasible", out.feasible)?;
    d.set_item("residual_force_ns", vec3_out(py, &(f - r)))?;
    d.set_item("residual_torque_nms", vec3_out(py, &(m - mm)))?;
    d.set_item("iterations", out.iterations)?;
    d.set_item("stage2", stage2_name(out.stage2))?;
    d.set_item("polished", out.polished)?;
    d.set_item("solve_time_s", out.solve_time_s)?;
    Ok(d)
}

/// Pulse-width modulation of an on/off thruster (SPEC §3):
///
/// * ``p_p(t) = P^m · PWM(t − T_zu^e, t_r, τ_m, v)``, ``t_r+1 = t_r + T_u^e``;
/// * ``PWM(t, t_s, τ_m, v) = Sign v`` for ``t ∈ [t_s, t_s + τ_s)``, 0 after;
/// * ``τ_s = 0`` if ``|v| ≤ τ_m`` (dead zone), else ``Sat(T_u^e, |v|)``.
///
/// So the single on-window of the period starting at ``t_r`` is
/// ``[t_r + T_zu^e, t_r + T_zu^e + τ_s)`` (a pure transport delay: the whole pulse is
/// shifted). A thruster pushes one way only: a negative or NaN command means off.
///
/// Parameters
/// ----------
/// period_s : float
///     ``T_u^e`` (s), finite and > 0.
/// min_on_s : float, optional
///     Minimum on-time ``τ_m`` (s), ``0 ≤ τ_m < T_u^e`` (default 0).
/// delay_s : float, optional
///     Command delay ``T_zu^e`` (s), ``0 ≤ T_zu^e < T_u^e`` (default 0).
///
/// Raises
/// ------
/// ValueError
///     A parameter out of range (the message names it).
#[pyclass(module = "gnc._gnc", name = "Pwm", frozen)]
pub struct PyPwm {
    inner: Pwm,
}

#[pymethods]
impl PyPwm {
    #[new]
    #[pyo3(signature = (period_s, min_on_s=0.0, delay_s=0.0))]
    fn new(period_s: f64, min_on_s: f64, delay_s: f64) -> PyResult<Self> {
        Ok(Self {
            inner: Pwm::new(period_s, min_on_s, delay_s).map_err(param_err)?,
        })
    }

    /// Pulse width ``τ_s`` for the command ``v``: 0 if ``v ≤ τ_m`` (negative or NaN is
    /// off), else ``min(v, T_u^e)``.
    ///
    /// Parameters
    /// ----------
    /// v_s : float
    ///     Commanded on-time (s).
    ///
    /// Returns
    /// -------
    /// float
    fn on_time_s(&self, v_s: f64) -> f64 {
        self.inner.on_time_s(v_s)
    }

    /// The on-window ``(t_on, t_off) = (t_r + T_zu^e, t_r + T_zu^e + τ_s)`` (half-open) of
    /// the period starting at ``t_r`` for the command ``v``.
    ///
    /// Parameters
    /// ----------
    /// t_r_s : float
    ///     Start of the period (s).
    /// v_s : float
    ///     Commanded on-time (s).
    ///
    /// Returns
    /// -------
    /// tuple of (float, float) or None
    ///     ``None`` when ``τ_s = 0`` or ``t_r`` is not finite.
    fn window(&self, t_r_s: f64, v_s: f64) -> Option<(f64, f64)> {
        self.inner.window(t_r_s, v_s)
    }

    /// The windows of eight thrusters for their commands issued at ``t_r``.
    ///
    /// Parameters
    /// ----------
    /// t_r_s : float
    ///     Start of the period (s).
    /// v_s : array_like, shape (8,)
    ///     Commanded on-times (s); NaN entries are off.
    ///
    /// Returns
    /// -------
    /// list
    ///     Eight entries, each ``(t_on, t_off)`` or ``None``.
    fn windows(&self, t_r_s: f64, v_s: &Bound<'_, PyAny>) -> PyResult<Vec<Option<(f64, f64)>>> {
        let v = vec8(v_s, "v_s", Finite::Allowed)?;
        Ok(self.inner.windows(t_r_s, &v).to_vec())
    }

    /// Thrust fraction ``p_p(t)/P^m ∈ {0, 1}`` at ``t`` for the command ``v`` issued at
    /// ``t_r``: 1 inside :meth:`window`, 0 elsewhere and for non-finite inputs.
    ///
    /// Parameters
    /// ----------
    /// t_s, t_r_s, v_s : float
    ///
    /// Returns
    /// -------
    /// float
    fn thrust_fraction(&self, t_s: f64, t_r_s: f64, v_s: f64) -> f64 {
        self.inner.thrust_fraction(t_s, t_r_s, v_s)
    }

    /// float: ``T_u^e`` (s).
    #[getter]
    fn period_s(&self) -> f64 {
        self.inner.period_s()
    }

    /// float: ``τ_m`` (s).
    #[getter]
    fn min_on_s(&self) -> f64 {
        self.inner.min_on_s()
    }

    /// float: ``T_zu^e`` (s).
    #[getter]
    fn delay_s(&self) -> f64 {
        self.inner.delay_s()
    }

    fn __repr__(&self) -> String {
        format!(
            "Pwm(period_s={}, min_on_s={}, delay_s={})",
            self.inner.period_s(),
            self.inner.min_on_s(),
            self.inner.delay_s()
        )
    }
}
