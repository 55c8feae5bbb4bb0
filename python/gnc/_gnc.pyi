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
        """Keys: ``torque_cmd_body_nm``, ``frame``, ``t_s``, ``control_frame``, ``q_err``,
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
# --- env: gravity ---
# --- env: ephemeris ---
# --- env: atmosphere ---
# --- env: surface ---
# --- env: geomag ---
# --- env: orbit ---
