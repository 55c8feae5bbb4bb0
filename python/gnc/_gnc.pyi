"""Type stubs of the native module ``gnc._gnc`` (Rust, pyo3; see python/src/)."""

import os
from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, Union, final

import numpy as np
import numpy.typing as npt

_F64 = npt.NDArray[np.float64]
_Arr = npt.ArrayLike
_Path = Union[str, "os.PathLike[str]"]
_Vec3OrScalar = Union[float, npt.ArrayLike]
_Mask = Optional[Union[Sequence[bool], npt.NDArray[np.bool_]]]
_NullShift = Literal["along_positive", "min_propellant"]
_Window = Optional[Tuple[float, float]]

__all__ = [
    "quat_mul",
    "quat_conj",
    "quat_normalize",
    "quat_rate",
    "quat_propagate",
    "quat_exp_rotation",
    "skew",
    "dcm_from_quat",
    "quat_from_dcm",
    "euler312_from_quat",
    "quat_from_euler312",
    "mrp_from_quat",
    "quat_from_mrp",
    "mrp_shadow",
    "mrp_switch",
    "mrp_rate",
    "attitude_error",
    "orbital_frame",
    "ErrorFilter",
    "AttitudeLaw",
    "Fsw",
    "Cmg2Spe",
    "GimbalRateCommand",
    "DegradedCmgLaw",
    "ThrusterLayout",
    "ExplicitAllocator",
    "allocate_explicit",
    "allocate_optimal",
    "Pwm",
    "MagneticUnloading",
    "UnloadingPlan",
    "STATUS_ATTITUDE_INVALID",
    "STATUS_NAVIGATION_INVALID",
    "STATUS_LAW_INVALID",
    "STATUS_ACTUATOR_LIMITED",
    "STATUS_SAFE_COMMAND",
    "run",
    "run_file",
    "default_scenario_json",
    "load_scenario_file",
    "validate_scenario_json",
    "DEFAULT_SCENARIO_TOML",
    "ARCSEC_PER_RAD",
    "__version__",
]
__version__: str
ARCSEC_PER_RAD: float
DEFAULT_SCENARIO_TOML: str
STATUS_ATTITUDE_INVALID: int
STATUS_NAVIGATION_INVALID: int
STATUS_LAW_INVALID: int
STATUS_ACTUATOR_LIMITED: int
STATUS_SAFE_COMMAND: int

# Attitude (SPEC §1). Quaternions: shape (4,), scalar first (λ0, λ1, λ2, λ3).
def quat_mul(a: _Arr, b: _Arr) -> _F64: ...
def quat_conj(q: _Arr) -> _F64: ...
def quat_normalize(q: _Arr) -> _F64: ...
def quat_rate(q: _Arr, omega_body_rad_s: _Arr) -> _F64: ...
def quat_propagate(q: _Arr, omega_body_rad_s: _Arr, dt_s: float) -> _F64: ...
def quat_exp_rotation(theta_rad: _Arr) -> _F64: ...
def skew(a: _Arr) -> _F64: ...
def dcm_from_quat(q: _Arr) -> _F64: ...
def quat_from_dcm(c: _Arr) -> _F64: ...
def euler312_from_quat(q: _Arr) -> _F64: ...
def quat_from_euler312(angles_rad: _Arr) -> _F64: ...
def mrp_from_quat(q: _Arr) -> _F64: ...
def quat_from_mrp(sigma: _Arr) -> _F64: ...
def mrp_shadow(sigma: _Arr) -> _F64: ...
def mrp_switch(sigma: _Arr) -> _F64: ...
def mrp_rate(sigma: _Arr, omega_body_rad_s: _Arr) -> _F64: ...
def attitude_error(
    q_body_eci: _Arr,
    omega_body_rad_s: _Arr,
    q_target_eci: _Arr,
    omega_target_rad_s: _Arr,
) -> Dict[str, _F64]:
    """Keys: ``q_err`` (4,), ``delta_phi_rad`` (3,), ``c_e`` (3, 3), ``delta_omega_rad_s`` (3,)."""
    ...

def orbital_frame(
    r_eci_m: _Arr, v_eci_m_s: _Arr, a_eci_m_s2: Optional[_Arr] = None
) -> Dict[str, _F64]:
    """Keys: ``q_orb_eci`` (4,), ``omega_orb_rad_s`` (3,), ``omega_dot_orb_rad_s2`` (3,)."""
    ...

# Laws (SPEC §5).
@final
class ErrorFilter:
    def __new__(cls, t_q_s: float, t_f_s: float) -> "ErrorFilter": ...
    def step(self, e: _Arr) -> _F64: ...
    def prime(self, e: _Arr) -> None: ...
    @property
    def b1(self) -> float: ...
    @property
    def state(self) -> _F64: ...
    @property
    def t_q_s(self) -> float: ...
    @property
    def t_f_s(self) -> float: ...

@final
class AttitudeLaw:
    def __new__(
        cls,
        t_u_s: float,
        tau1_s: _Vec3OrScalar,
        tau2_s: _Vec3OrScalar,
        k_per_s2: _Vec3OrScalar,
        inertia_kg_m2: _Arr,
    ) -> "AttitudeLaw": ...
    def coefficients(self) -> Dict[str, _F64]:
        """Keys ``a``, ``b``, ``p``, ``c``: arrays of shape (3,)."""
        ...
    def step(
        self,
        eps_f_rad: _Arr,
        omega_body_rad_s: _Arr,
        h_body_nms: Optional[_Arr] = None,
        c_e: Optional[_Arr] = None,
        omega_target_rad_s: Optional[_Arr] = None,
        omega_dot_target_rad_s2: Optional[_Arr] = None,
    ) -> Tuple[_F64, _F64]:
        """Returns ``(m_tilde_rad_s2, torque_body_nm)``."""
        ...
    @property
    def state(self) -> _F64: ...
    def reset(self) -> None: ...

@final
class Fsw:
    def __new__(
        cls,
        t_q_s: float,
        t_f_s: float,
        t_u_s: float,
        tau1_s: _Vec3OrScalar,
        tau2_s: _Vec3OrScalar,
        k_per_s2: _Vec3OrScalar,
        inertia_kg_m2: _Arr,
        max_torque_nm: float,
        target_euler312_deg: Optional[_Arr] = None,
    ) -> "Fsw": ...
    @property
    def frames_per_control(self) -> int: ...
    def step(
        self,
        t_s: float,
        q_body_eci: _Arr,
        omega_body_rad_s: _Arr,
        r_eci_m: _Arr,
        v_eci_m_s: _Arr,
        h_body_nms: Optional[_Arr] = None,
    ) -> Dict[str, Any]:
        """Keys: ``torque_cmd_body_nm``, ``frame``, ``t_s``, ``control_frame``, ``q_target_eci``, ``q_err``,
        ``delta_phi_rad``, ``delta_omega_rad_s``, ``eps_f_rad``, ``m_tilde_rad_s2``,
        ``torque_required_body_nm``, ``torque_expected_body_nm``, ``status``."""
        ...

# 2-SPE CMG cluster (SPEC §2). Gimbal angles/rates: shape (4,), CMG p = 1..4 at [0..4].
@final
class Cmg2Spe:
    def __new__(
        cls,
        h_g_nms: float,
        r_body_cluster: Optional[_Arr] = None,
        rho: float = 0.5,
        k_f_per_s: float = 0.5,
        delta_sing: float = 0.05,
        lambda0: float = 0.05,
    ) -> "Cmg2Spe": ...
    def momentum(self, beta: _Arr) -> _F64:
        """Normalised ``h(β)`` (3,), cluster axes."""
        ...
    def momentum_body_nms(self, beta: _Arr) -> _F64:
        """``H = h_g R h(β)`` (3,), N·m·s, body axes."""
        ...
    def jacobian(self, beta: _Arr) -> _F64:
        """``A_h(β)`` (3, 4)."""
        ...
    def f_rho(self, beta: _Arr) -> float: ...
    def gradient(self, beta: _Arr) -> _F64:
        """``a_f = ∂f_ρ/∂β`` (4,)."""
        ...
    def solve(self, beta: _Arr, m_g: _Arr) -> Dict[str, Any]:
        """Keys: ``v_rad_s`` (4,), ``det_pair12``, ``det_pair34``, ``det_system``,
        ``f_rho`` (float), ``near_singular_12``, ``near_singular_34``, ``invalid_input``
        (bool)."""
        ...
    def torque_body_nm(self, beta: _Arr, beta_dot: _Arr) -> _F64: ...
    def rate_for_torque(self, torque_body_nm: _Arr) -> _F64:
        """``m^g = −Rᵗ M / h_g`` (3,), 1/s."""
        ...
    @staticmethod
    def envelope_ratio(h: _Arr) -> float: ...
    @staticmethod
    def in_envelope(h: _Arr, margin: float = 0.0) -> bool: ...
    @staticmethod
    def max_hx_on_envelope(h_y: float, h_z: float) -> float: ...
    def gimbal_angles_for_momentum(self, h_normalised: _Arr) -> _F64: ...
    def gimbal_angles_for_body_momentum(self, h_body_nms: _Arr) -> _F64: ...
    @property
    def h_g_nms(self) -> float: ...
    @property
    def r_body_cluster(self) -> _F64: ...
    @property
    def rho(self) -> float: ...
    @property
    def k_f_per_s(self) -> float: ...
    @property
    def delta_sing(self) -> float: ...
    @property
    def lambda0(self) -> float: ...

@final
class GimbalRateCommand:
    def __new__(cls, rate_max_rad_s: float, quantum_rad_s: float) -> "GimbalRateCommand": ...
    def apply(self, v: _Arr) -> Tuple[_F64, bool]:
        """Returns ``(u, saturated)``, ``u = Sat(β̇^m, Qntr(β̇_0, v))`` of shape (4,)."""
        ...
    @property
    def rate_max_rad_s(self) -> float: ...
    @property
    def quantum_rad_s(self) -> float: ...

@final
class DegradedCmgLaw:
    def __new__(cls, delta_sing: float, lambda0: float) -> "DegradedCmgLaw": ...
    def solve(self, beta: _Arr, m_g: _Arr, failed_index: int) -> Dict[str, Any]:
        """Keys: ``v_rad_s`` (4,), ``det`` (float), ``near_singular``, ``invalid_input``
        (bool). ``failed_index`` is 0-based (0..3)."""
        ...
    @property
    def delta_sing(self) -> float: ...
    @property
    def lambda0(self) -> float: ...

# Thrusters with PWM (SPEC §3). Thruster p = 1..8 at index p − 1; impulses in body axes.
@final
class ThrusterLayout:
    EO_THRUST_N: float
    EO_PERIOD_S: float
    RV_THRUST_N: float
    RV_PERIOD_S: float
    def __new__(
        cls, positions_body_m: _Arr, nozzle_dirs_body: _Arr, thrust_n: float
    ) -> "ThrusterLayout": ...
    @staticmethod
    def eo_default() -> "ThrusterLayout": ...
    @staticmethod
    def rv_default(
        alpha_deg: float = 20.0,
        beta_deg: float = 30.0,
        b_x_m: float = 1.2,
        b_y_m: float = 1.0,
        b_z_m: float = 0.9,
    ) -> "ThrusterLayout": ...
    @staticmethod
    def rv_default_params() -> Dict[str, float]:
        """Keys ``alpha_deg``, ``beta_deg``, ``b_x_m``, ``b_y_m``, ``b_z_m``."""
        ...
    @staticmethod
    def box_symmetric(
        b_x_m: float,
        b_y_m: float,
        b_z_m: float,
        alpha_deg: float,
        beta_deg: float,
        thrust_n: float,
    ) -> "ThrusterLayout": ...
    @property
    def positions_body_m(self) -> _F64:
        """``ρ_p`` (8, 3), m."""
        ...
    @property
    def nozzle_dirs_body(self) -> _F64:
        """Unit ``e_p`` (8, 3); thrust is ``−P^m e_p``."""
        ...
    @property
    def thrust_n(self) -> float: ...
    @property
    def rho_m(self) -> float: ...
    @property
    def equal_arms(self) -> bool: ...
    @property
    def positivity_margin(self) -> float: ...
    def d_matrix(self) -> _F64:
        """``D^e`` (6, 8), columns ``{−e_p ; −r_p × e_p}``."""
        ...
    def null_basis(self) -> _F64:
        """``N`` (8, 2), column 0 the most positive unit null vector."""
        ...
    def positive_null_vector(self) -> _F64:
        """``n`` (8,)."""
        ...
    def singular_values(self) -> _F64:
        """(6,), descending."""
        ...
    def demand(self, impulse_force_body_ns: _Arr, impulse_torque_body_nms: _Arr) -> _F64:
        """``t^p = {R^p/P^m ; M^p/(P^m ρ)}`` (6,), s."""
        ...
    def impulses(self, on_times_s: _Arr) -> Tuple[_F64, _F64]:
        """``(R, M)``: ``Σ −P^m τ_p e_p`` (N·s), ``Σ ρ_p × (−P^m τ_p e_p)`` (N·m·s)."""
        ...

@final
class ExplicitAllocator:
    def __new__(
        cls,
        layout: ThrusterLayout,
        period_s: float,
        failed: _Mask = None,
        null_shift: _NullShift = "along_positive",
    ) -> "ExplicitAllocator": ...
    def allocate(
        self, impulse_force_body_ns: _Arr, impulse_torque_body_nms: _Arr
    ) -> Dict[str, Any]:
        """Keys: ``on_times_s`` (8,), ``scale``, ``residual_force_ns`` (3,),
        ``residual_torque_nms`` (3,), ``propellant_time_s``, ``scaled``, ``unreachable``,
        ``invalid_input``, ``lost_capability``."""
        ...
    def reachable(self, impulse_force_body_ns: _Arr, impulse_torque_body_nms: _Arr) -> bool: ...
    def null_vector(self) -> _F64: ...
    def d_matrix(self) -> _F64: ...
    def pseudo_inverse(self) -> _F64:
        """``(D^e)^#`` (8, 6)."""
        ...
    def capability(self) -> Dict[str, Any]:
        """Keys: ``rank``, ``null_dim`` (int), ``positive_null``, ``full``, ``cone_exact``
        (bool), ``margin`` (float), ``lost_subspace`` (k, 6), ``half_spaces`` (m, 6)."""
        ...
    @property
    def layout(self) -> ThrusterLayout: ...
    @property
    def period_s(self) -> float: ...
    @property
    def failed(self) -> npt.NDArray[np.bool_]: ...
    @property
    def null_shift(self) -> str: ...

def allocate_explicit(
    layout: ThrusterLayout,
    impulse_force_body_ns: _Arr,
    impulse_torque_body_nms: _Arr,
    period_s: float,
    failed: _Mask = None,
    null_shift: _NullShift = "along_positive",
) -> Dict[str, Any]:
    """Keys as :meth:`ExplicitAllocator.allocate`."""
    ...

def allocate_optimal(
    layout: ThrusterLayout,
    impulse_force_body_ns: _Arr,
    impulse_torque_body_nms: _Arr,
    period_s: float,
    failed: _Mask = None,
) -> Dict[str, Any]:
    """Keys: ``on_times_s`` (8,), ``error_norm``, ``propellant_time_s``, ``feasible``,
    ``residual_force_ns`` (3,), ``residual_torque_nms`` (3,), ``iterations``, ``stage2``
    (``"equality"``, ``"unique"``, ``"band"``, ``"stage1_only"``), ``polished``,
    ``solve_time_s``."""
    ...

@final
class Pwm:
    def __new__(cls, period_s: float, min_on_s: float = 0.0, delay_s: float = 0.0) -> "Pwm": ...
    def on_time_s(self, v_s: float) -> float: ...
    def window(self, t_r_s: float, v_s: float) -> _Window: ...
    def windows(self, t_r_s: float, v_s: _Arr) -> List[_Window]: ...
    def thrust_fraction(self, t_s: float, t_r_s: float, v_s: float) -> float: ...
    @property
    def period_s(self) -> float: ...
    @property
    def min_on_s(self) -> float: ...
    @property
    def delay_s(self) -> float: ...

# Magnetic drive and momentum unloading (SPEC §4). Torque M^m = L^m × B, body axes.
@final
class MagneticUnloading:
    KAPPA_THRUSTER_THRESHOLD: float
    def __new__(
        cls, dipole_max_am2: float, period_s: float, delay_s: float = 0.0
    ) -> "MagneticUnloading": ...
    def plan(self, h_excess_body_nms: _Arr, b_body_t: _Arr) -> "UnloadingPlan": ...
    @property
    def dipole_max_am2(self) -> float: ...
    @property
    def period_s(self) -> float: ...
    @property
    def delay_s(self) -> float: ...

@final
class UnloadingPlan:
    @property
    def kappa(self) -> float: ...
    @property
    def torque_impulse_nms(self) -> _F64: ...
    @property
    def torque_impulse_mag_nms(self) -> _F64: ...
    @property
    def torque_impulse_thr_nms(self) -> _F64: ...
    @property
    def use_thrusters(self) -> bool: ...
    @property
    def dipole_impulse_am2s(self) -> _F64: ...
    @property
    def signs(self) -> _F64: ...
    @property
    def on_times_s(self) -> _F64: ...
    @property
    def scale(self) -> float: ...
    @property
    def expected_torque_impulse_nms(self) -> _F64: ...
    @property
    def invalid_input(self) -> bool: ...
    @property
    def scaled(self) -> bool: ...
    def thruster_demand_nms(self) -> _F64: ...
    def dipole_level_am2(self) -> _F64: ...
    def delivered_dipole_impulse_am2s(self) -> _F64: ...
    def windows(self, t_r_s: float) -> List[_Window]:
        """Three entries (body x, y, z): ``(t_on, t_off)`` or ``None``."""
        ...
    def dipole_at(self, t_s: float, t_r_s: float) -> _F64: ...
    def as_dict(self) -> Dict[str, Any]: ...

# Simulator.
def run(
    scenario_json: str,
    source_name: str = "<dict>",
    seed: Optional[int] = None,
    out_dir: Optional[_Path] = None,
) -> Tuple[str, Dict[str, npt.NDArray[Any]]]: ...
def run_file(
    path: _Path, seed: Optional[int] = None, out_dir: Optional[_Path] = None
) -> Tuple[str, Dict[str, npt.NDArray[Any]]]: ...
def default_scenario_json() -> str: ...
def load_scenario_file(path: _Path) -> str: ...
def validate_scenario_json(scenario_json: str, source_name: str = "<dict>") -> str: ...

# --- env: frames ---
def env_gcrf_to_itrf(
    utc_iso: str, dut1_s: float = 0.0, xp_rad: float = 0.0, yp_rad: float = 0.0
) -> _F64:
    """GCRF -> ITRF rotation (3, 3), r_itrf = M @ r_gcrf; IAU 2006/2000B, equinox based,
    < 1 mas from eraC2t06a. dut1_s in [-1, 1] s, xp_rad/yp_rad in ±9.7e-6 rad; zero
    defaults cost ≈ |dut1| × 465 m/s and ≈ 10 m at the surface. ValueError on bad input."""
    ...
def env_gmst(utc_iso: str, dut1_s: float = 0.0) -> float:
    """Greenwich mean sidereal time (rad, [0, 2π)), IAU 2006."""
    ...
def env_gast(utc_iso: str, dut1_s: float = 0.0) -> float:
    """Greenwich apparent sidereal time (rad, [0, 2π)), IAU 2006 + 2000B equation of the
    equinoxes."""
    ...
def env_geodetic_to_itrf(lat_deg: float, lon_deg: float, alt_m: float) -> _F64:
    """ITRF position (m), shape (3,), of a WGS84 geodetic point; lat_deg in [-90, 90]."""
    ...
def env_itrf_to_geodetic(r_itrf_m: _Arr) -> Tuple[float, float, float]:
    """WGS84 (lat_deg, lon_deg, alt_m) of an ITRF position (m), closed form, valid
    everywhere (centre of the Earth to beyond GEO)."""
    ...
# --- env: gravity ---
def env_gravity_acceleration_itrf(
    r_itrf_m: _Arr,
    degree: int = 8,
    order: Optional[int] = None,
    model: Literal["egm96", "jgm3"] = "egm96",
) -> _F64:
    """Earth gravity (m/s², ITRF axes), shape (3,): central term + fully normalised EGM96
    (tide-free) or JGM3 harmonics to degree in [0, 36], order in [0, degree] (default:
    degree), with the model's GM = 3.986004415e14 m³/s², R = 6378136.3 m. Pole-safe
    Cunningham recursion. ValueError on a wrong shape, NaN, a position inside the WGS84
    ellipsoid, a degree/order out of range or an unknown model."""
    ...
# --- env: ephemeris ---
def env_sun_position_gcrf(utc_iso: str) -> _F64:
    """Geometric geocentric Sun position in GCRF (m), shape (3,); truncated VSOP87A, 2.1″
    max vs DE421 (1950–2050). ValueError on an unparseable date or one outside 1900–2100."""
    ...
def env_moon_position_gcrf(utc_iso: str) -> _F64:
    """Geometric geocentric Moon position in GCRF (m), shape (3,); Meeus ch. 47, 12.3″ max
    vs DE421 (1950–2050). ValueError on an unparseable date or one outside 1900–2100."""
    ...
# --- env: atmosphere ---
def env_nrlmsise00_density(
    utc_iso: str,
    lat_deg: float,
    lon_deg: float,
    alt_m: float,
    f107: float = 150.0,
    f107a: float = 150.0,
    ap: float = 4.0,
) -> float:
    """NRLMSISE-00 total mass density (kg/m³) at a geodetic position; ValueError naming
    the argument on bad input (lat in [-90, 90] deg, alt in [0, 1e6] m, F10.7 and F10.7a in
    [50, 400] sfu, Ap in [0, 400])."""
    ...
def env_exponential_density(alt_m: float) -> float:
    """Vallado (2013) table 8-4 exponential-model density (kg/m³), alt in [0, 1e6] m."""
    ...
# --- env: surface ---
def env_shadow_fraction(r_sat_m: npt.ArrayLike, r_sun_m: npt.ArrayLike) -> float:
    """Conical Earth shadow (Montenbruck & Gill §3.4.2): fraction of the solar disc seen,
    1 sunlit, 0 umbra. Geocentric positions (m, same axes), shape (3,); ValueError on a
    wrong shape, NaN, or the Sun within its radius of the satellite."""
    ...
def env_shadow_function(r_sat_m: npt.ArrayLike, r_sun_m: npt.ArrayLike) -> float:
    """Penumbra event function c − (a + b) (rad): > 0 sunlit, < 0 in shadow, 0 at eclipse
    entry/exit."""
    ...
def env_umbra_function(r_sat_m: npt.ArrayLike, r_sun_m: npt.ArrayLike) -> float:
    """Umbra event function c − (b − a) (rad): < 0 in the umbra, 0 at total-eclipse
    entry/exit."""
    ...
class env_PlateModel:
    """Body plates (one-sided) + Sun-tracking panels (two-sided) + drag coefficient.
    plates: dicts with area_m2, normal_body, centre_of_pressure_body_m, specular, diffuse;
    panels: dicts with area_m2, axis_body, reference_normal_body,
    centre_of_pressure_body_m, specular, diffuse; cd in (0, 10]."""
    def __init__(
        self,
        plates: Sequence[Dict[str, Any]],
        panels: Optional[Sequence[Dict[str, Any]]] = None,
        cd: float = 2.2,
    ) -> None: ...
    @staticmethod
    def eo_default() -> "env_PlateModel":
        """EO: 2.0 × 1.6 × 1.4 m box bus and two 25 m² panels about body y, cd 2.2."""
        ...
    @property
    def cd(self) -> float: ...
    @property
    def total_area_m2(self) -> float: ...
    def projected_area_m2(self, dir_body: npt.ArrayLike, sun_dir_body: npt.ArrayLike) -> float: ...
    def panel_normals_body(self, sun_dir_body: npt.ArrayLike) -> _F64: ...
def env_drag_force_torque(
    v_rel_body_m_s: npt.ArrayLike,
    rho_kg_m3: float,
    sun_dir_body: npt.ArrayLike,
    com_body_m: Optional[npt.ArrayLike] = None,
    model: Optional[env_PlateModel] = None,
) -> Tuple[_F64, _F64]:
    """Flat-plate drag force (N) and torque about the com (N·m), body axes; EO model by
    default. ValueError on a wrong shape, NaN or a negative density."""
    ...
def env_srp_force_torque(
    sun_from_sat_body_m: npt.ArrayLike,
    shadow_fraction: float,
    com_body_m: Optional[npt.ArrayLike] = None,
    model: Optional[env_PlateModel] = None,
) -> Tuple[_F64, _F64]:
    """Flat-plate SRP force (N) and torque about the com (N·m), body axes, pressure
    ν·1367/c·(1 AU/d)²; EO model by default. ValueError on bad input."""
    ...
def env_atmosphere_relative_velocity(r_gcrf_m: npt.ArrayLike, v_gcrf_m_s: npt.ArrayLike) -> _F64:
    """v − ω_E × r (m/s), ω_E = 7.292115e-5 rad/s about GCRF z."""
    ...
def env_cannonball_drag_acceleration(
    rho_kg_m3: float, v_rel_m_s: npt.ArrayLike, cd_a_over_m_m2_kg: float
) -> _F64:
    """−½ ρ (C_d A/m) |v_rel| v_rel (m/s²)."""
    ...
def env_cannonball_srp_acceleration(
    r_sat_m: npt.ArrayLike, r_sun_m: npt.ArrayLike, cr_a_over_m_m2_kg: float, shadow_fraction: float
) -> _F64:
    """ν P₀ (AU/d)² (C_r A/m) (r_sat − r_sun)/d (m/s²), P₀ = 1367/c N/m²."""
    ...
# --- env: geomag ---
def env_igrf_ned(utc_iso: str, lat_deg: float, lon_deg: float, alt_m: float) -> _F64:
    """IGRF-14 field (north, east, down) in nT at a geodetic WGS84 position; ValueError
    naming the argument on bad input (date in [1900-01-01, 2030-01-01] UTC, lat in
    [-90, 90] deg, alt >= -1000 m)."""
    ...
def env_igrf_itrf(utc_iso: str, r_itrf_m: npt.ArrayLike) -> _F64:
    """IGRF-14 field in Earth-fixed (ITRF) axes, tesla, at r_itrf_m (m, shape (3,));
    ValueError on a date outside [1900-01-01, 2030-01-01] UTC, a non-finite entry or a
    position more than 1 km below the ellipsoid."""
    ...
# --- env: orbit ---
def env_propagate(
    r0_m: _Arr,
    v0_m_s: _Arr,
    epoch_utc_iso: str,
    duration_s: float,
    output_step_s: float,
    forces: dict[str, Any] | None = None,
    constants: dict[str, float] | None = None,
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def env_osculating_elements(
    r_m: _Arr, v_m_s: _Arr, mu_m3_s2: float = 3.986004415e14
) -> dict[str, float]: ...
def env_mean_elements(
    r_m: _Arr,
    v_m_s: _Arr,
    mu_m3_s2: float = 3.986004415e14,
    re_m: float = 6378136.3,
    j2: float = 1.0826266835531513e-3,
) -> dict[str, float]: ...
