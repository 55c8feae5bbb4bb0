"""The eight PWM thrusters (SPEC §3) through the gnc package: layout and D^e, the explicit
allocation law (with failed thrusters and saturation), the optimal reference allocator,
the PWM, the EO orbit-raise run, its /thrusters/state MCAP topic and plot_thrusters.

Expected values are computed here independently (numpy formulas written from SPEC §3,
numpy SVD and pseudo-inverse, brute force over the null line), not taken from the binding.
"""

import math
from pathlib import Path

import numpy as np
import pytest

import gnc

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
T_EO = 32.0
T_RV = 4.0
# Corner signs (s_x, s_y, s_z) of the box layout by thruster index (SPEC §3 layout docs).
SIGNS = np.array(
    [
        [1, 1, 1],
        [1, -1, 1],
        [1, -1, -1],
        [1, 1, -1],
        [-1, 1, 1],
        [-1, -1, 1],
        [-1, -1, -1],
        [-1, 1, -1],
    ],
    dtype=np.float64,
)
MU_EARTH = 3.986004418e14


@pytest.fixture(scope="module")
def eo():
    return gnc.ThrusterLayout.eo_default()


@pytest.fixture(scope="module")
def rv():
    return gnc.ThrusterLayout.rv_default()


def layouts():
    return [
        ("eo", gnc.ThrusterLayout.eo_default(), T_EO),
        ("rv", gnc.ThrusterLayout.rv_default(), T_RV),
    ]


# ---------------------------------------------------------------- independent formulas


def box_np(b, alpha_deg, beta_deg):
    """ρ_p and unit e_p of the symmetric box layout, written from the SPEC §3 docs."""
    pos = SIGNS * np.asarray(b, dtype=np.float64)
    ta, tb = math.tan(math.radians(alpha_deg)), math.tan(math.radians(beta_deg))
    e = np.stack([SIGNS[:, 0], SIGNS[:, 1] * ta, -SIGNS[:, 2] * tb], axis=1)
    return pos, e / np.linalg.norm(e, axis=1, keepdims=True)


def d_np(pos, e):
    """D^e (6×8): columns {−e_p ; −r_p × e_p}, r_p = ρ_p/ρ, ρ = max_p |ρ_p|."""
    rho = np.max(np.linalg.norm(pos, axis=1))
    return np.vstack([-e.T, -np.cross(pos / rho, e).T]), rho


def impulses_np(pos, e, thrust, tau):
    """R = Σ −P τ_p e_p, M = Σ ρ_p × (−P τ_p e_p)."""
    p = -thrust * np.asarray(tau)[:, None] * e
    return p.sum(axis=0), np.cross(pos, p).sum(axis=0)


def demand_from_tau(layout, tau):
    """Impulses (R, M) made by on-times τ, from the layout's geometry in numpy."""
    return impulses_np(layout.positions_body_m, layout.nozzle_dirs_body, layout.thrust_n, tau)


def t_of(layout, force, torque):
    return np.concatenate([force / layout.thrust_n, torque / (layout.thrust_n * layout.rho_m)])


def t_error(layout, tau, force, torque):
    """‖D^e τ − t^p‖ with D^e and t^p from numpy."""
    d, _ = d_np(layout.positions_body_m, layout.nozzle_dirs_body)
    return float(np.linalg.norm(d @ tau - t_of(layout, force, torque)))


def assert_realises(layout, tau, force, torque, rel=1e-9):
    r, m = demand_from_tau(layout, tau)
    scale = max(np.linalg.norm(force), np.linalg.norm(torque) / layout.rho_m, 1e-300)
    assert np.linalg.norm(r - force) <= rel * scale, (r, force)
    assert np.linalg.norm(m - torque) <= rel * scale * layout.rho_m, (m, torque)


# ---------------------------------------------------------------- layout and D^e


def test_eo_and_rv_layouts_are_the_documented_boxes(eo, rv):
    pos, e = box_np((1.0, 0.8, 0.7), 20.0, 20.0)
    np.testing.assert_allclose(eo.positions_body_m, pos, atol=1e-15)
    np.testing.assert_allclose(eo.nozzle_dirs_body, e, atol=1e-15)
    assert eo.thrust_n == 0.083 == gnc.ThrusterLayout.EO_THRUST_N
    assert gnc.ThrusterLayout.EO_PERIOD_S == T_EO
    assert math.isclose(eo.rho_m, math.sqrt(1.0 + 0.64 + 0.49), rel_tol=1e-15)
    assert eo.equal_arms

    params = gnc.ThrusterLayout.rv_default_params()
    assert params == {"alpha_deg": 20.0, "beta_deg": 30.0, "b_x_m": 1.2, "b_y_m": 1.0, "b_z_m": 0.9}
    pos, e = box_np((1.2, 1.0, 0.9), 20.0, 30.0)
    np.testing.assert_allclose(rv.positions_body_m, pos, atol=1e-15)
    np.testing.assert_allclose(rv.nozzle_dirs_body, e, atol=1e-15)
    assert rv.thrust_n == 25.0 == gnc.ThrusterLayout.RV_THRUST_N
    assert gnc.ThrusterLayout.RV_PERIOD_S == T_RV
    again = gnc.ThrusterLayout.rv_default(**params)
    np.testing.assert_array_equal(again.d_matrix(), rv.d_matrix())
    other = gnc.ThrusterLayout.rv_default(alpha_deg=10.0, b_z_m=0.5)
    pos, e = box_np((1.2, 1.0, 0.5), 10.0, 30.0)
    np.testing.assert_allclose(other.positions_body_m, pos, atol=1e-15)
    np.testing.assert_allclose(other.nozzle_dirs_body, e, atol=1e-15)
    box = gnc.ThrusterLayout.box_symmetric(1.2, 1.0, 0.5, 10.0, 30.0, 25.0)
    np.testing.assert_array_equal(box.d_matrix(), other.d_matrix())


@pytest.mark.parametrize("name,layout,period", layouts())
def test_d_matrix_columns_are_minus_e_and_minus_r_cross_e(name, layout, period):
    d = layout.d_matrix()
    assert d.shape == (6, 8) and d.dtype == np.float64
    expected, rho = d_np(layout.positions_body_m, layout.nozzle_dirs_body)
    assert math.isclose(layout.rho_m, rho, rel_tol=1e-15)
    np.testing.assert_allclose(d, expected, atol=1e-14)
    np.testing.assert_allclose(np.linalg.norm(layout.nozzle_dirs_body, axis=1), 1.0, atol=1e-15)
    np.testing.assert_allclose(layout.singular_values(), np.linalg.svd(expected, compute_uv=False), atol=1e-12)


@pytest.mark.parametrize("name,layout,period", layouts())
def test_null_basis_is_orthonormal_and_positive(name, layout, period):
    n = layout.null_basis()
    assert n.shape == (8, 2)
    d, _ = d_np(layout.positions_body_m, layout.nozzle_dirs_body)
    np.testing.assert_allclose(d @ n, 0.0, atol=1e-13)
    np.testing.assert_allclose(n.T @ n, np.eye(2), atol=1e-13)
    pos_n = layout.positive_null_vector()
    assert pos_n.shape == (8,)
    np.testing.assert_allclose(pos_n, n[:, 0], atol=0)
    # For the box layouts all thrusters firing equally cancel: n = (1, …, 1)/√8.
    np.testing.assert_allclose(d @ np.ones(8), 0.0, atol=1e-13)
    np.testing.assert_allclose(pos_n, np.full(8, 1 / math.sqrt(8)), atol=1e-12)
    assert math.isclose(layout.positivity_margin, 1 / math.sqrt(8), rel_tol=1e-12)


def test_general_layout_accepts_arrays_and_normalises_the_axes(eo):
    pos = eo.positions_body_m.copy()
    pos[0] *= 1.05  # unequal arms
    dirs = eo.nozzle_dirs_body * 3.0  # not unit
    lay = gnc.ThrusterLayout(pos.tolist(), dirs, 0.1)
    assert not lay.equal_arms
    np.testing.assert_allclose(lay.nozzle_dirs_body, eo.nozzle_dirs_body, atol=1e-15)
    expected, rho = d_np(pos, eo.nozzle_dirs_body)
    assert math.isclose(lay.rho_m, rho, rel_tol=1e-15)
    np.testing.assert_allclose(lay.d_matrix(), expected, atol=1e-14)
    assert "ThrusterLayout(" in repr(lay)


def test_demand_and_impulses_match_numpy(eo):
    rng = np.random.default_rng(1)
    for _ in range(20):
        tau = rng.uniform(0.0, 40.0, 8)
        r, m = eo.impulses(tau)
        r_np, m_np = demand_from_tau(eo, tau)
        np.testing.assert_allclose(r, r_np, atol=1e-14)
        np.testing.assert_allclose(m, m_np, atol=1e-14)
        # {R ; M/ρ} = P^m D^e τ
        t = eo.demand(r, m)
        np.testing.assert_allclose(t, t_of(eo, r_np, m_np), rtol=1e-15, atol=1e-14)
        np.testing.assert_allclose(t, eo.d_matrix() @ tau, atol=1e-12)


# ---------------------------------------------------------------- explicit allocation


def random_feasible(layout, period, rng):
    """Impulses made by τ* ∈ [0, T/2]^8: reachable and (for the box layouts) never scaled."""
    tau = rng.uniform(0.0, period / 2, 8)
    return demand_from_tau(layout, tau)


@pytest.mark.parametrize("name,layout,period", layouts())
def test_explicit_allocation_realises_feasible_demands(name, layout, period):
    rng = np.random.default_rng(2)
    alloc = gnc.ExplicitAllocator(layout, period)
    for _ in range(200):
        force, torque = random_feasible(layout, period, rng)
        out = alloc.allocate(force, torque)
        tau = out["on_times_s"]
        assert tau.shape == (8,) and tau.dtype == np.float64
        assert np.all(tau >= 0.0) and np.all(tau <= period)
        assert out["scale"] == 1.0 and not out["scaled"]
        assert not (out["unreachable"] or out["invalid_input"] or out["lost_capability"])
        assert_realises(layout, tau, force, torque)
        assert math.isclose(out["propellant_time_s"], tau.sum(), rel_tol=1e-12)
        r, m = demand_from_tau(layout, tau)
        np.testing.assert_allclose(out["residual_force_ns"], force - r, atol=1e-9 * np.abs(force).max())
        np.testing.assert_allclose(out["residual_torque_nms"], torque - m, atol=1e-9 * np.abs(torque).max())
        assert alloc.reachable(force, torque)
        # min τ_p = 0 (SPEC §3)
        assert tau.min() <= 1e-12 * period


@pytest.mark.parametrize("name,layout,period", layouts())
def test_explicit_solution_is_the_least_propellant_point_of_the_null_line(name, layout, period):
    rng = np.random.default_rng(3)
    d, _ = d_np(layout.positions_body_m, layout.nozzle_dirs_body)
    pinv = np.linalg.pinv(d)
    n = np.ones(8) / math.sqrt(8)  # D 1 = 0 (checked above)
    alloc = gnc.ExplicitAllocator(layout, period)
    np.testing.assert_allclose(alloc.null_vector(), n, atol=1e-12)
    np.testing.assert_allclose(alloc.pseudo_inverse(), pinv, atol=1e-12)
    s_grid = np.linspace(-3 * period, 3 * period, 600_001)
    step = s_grid[1] - s_grid[0]
    for _ in range(10):
        force, torque = random_feasible(layout, period, rng)
        tau0 = pinv @ t_of(layout, force, torque)
        taus = tau0[None, :] + s_grid[:, None] * n[None, :]
        feasible = np.all(taus >= 0.0, axis=1)
        cost = np.where(feasible, taus.sum(axis=1), np.inf)
        best = taus[np.argmin(cost)]
        out = alloc.allocate(force, torque)
        np.testing.assert_allclose(out["on_times_s"], best, atol=step)
        assert out["propellant_time_s"] <= cost.min() + 1e-9


def test_min_propellant_rule_uses_the_whole_null_space(eo):
    # A demand made by thruster 0 alone for 10 s: the line rule fires thruster 0 and the
    # other parity group (Σ τ = 20 s), the 2-D optimum thruster 0 alone (Σ τ = 10 s).
    tau = np.zeros(8)
    tau[0] = 10.0
    force, torque = demand_from_tau(eo, tau)
    line = gnc.allocate_explicit(eo, force, torque, T_EO)
    assert math.isclose(line["propellant_time_s"], 20.0, rel_tol=1e-12)
    best = gnc.allocate_explicit(eo, force, torque, T_EO, null_shift="min_propellant")
    np.testing.assert_allclose(best["on_times_s"], tau, atol=1e-9)
    rng = np.random.default_rng(4)
    for _ in range(50):
        force, torque = random_feasible(eo, T_EO, rng)
        a = gnc.allocate_explicit(eo, force, torque, T_EO)
        b = gnc.allocate_explicit(eo, force, torque, T_EO, null_shift="min_propellant")
        assert b["propellant_time_s"] <= a["propellant_time_s"] + 1e-9
        assert np.all(b["on_times_s"] >= 0.0) and np.all(b["on_times_s"] <= T_EO)
        assert_realises(eo, b["on_times_s"], force, torque)


def test_class_and_function_agree(rv):
    rng = np.random.default_rng(5)
    alloc = gnc.ExplicitAllocator(rv, T_RV)
    assert alloc.period_s == T_RV and alloc.null_shift == "along_positive"
    assert alloc.failed.dtype == bool and not alloc.failed.any()
    np.testing.assert_array_equal(alloc.layout.d_matrix(), rv.d_matrix())
    assert "ExplicitAllocator(" in repr(alloc)
    for _ in range(10):
        force, torque = rng.normal(size=3) * 20.0, rng.normal(size=3) * 20.0
        a = alloc.allocate(force, torque)
        b = gnc.allocate_explicit(rv, force, torque, T_RV)
        assert a.keys() == b.keys()
        for k in a:
            np.testing.assert_array_equal(a[k], b[k])


@pytest.mark.parametrize("name,layout,period", layouts())
def test_large_demands_are_scaled_keeping_the_direction(name, layout, period):
    rng = np.random.default_rng(6)
    d, _ = d_np(layout.positions_body_m, layout.nozzle_dirs_body)
    for _ in range(50):
        tau_star = rng.uniform(0.0, 4 * period, 8)
        tau_star[rng.integers(8)] = 4 * period
        force, torque = demand_from_tau(layout, tau_star)
        out = gnc.allocate_explicit(layout, force, torque, period)
        tau = out["on_times_s"]
        assert out["scaled"] and 0.0 < out["scale"] < 1.0
        assert np.all(tau >= 0.0) and np.all(tau <= period)
        assert math.isclose(tau.max(), period, rel_tol=1e-12)
        # realised t = scale · t^p: same direction, reduced magnitude
        t = t_of(layout, force, torque)
        np.testing.assert_allclose(d @ tau, out["scale"] * t, atol=1e-9 * np.abs(t).max())


def test_non_finite_and_huge_demands(eo):
    out = gnc.allocate_explicit(eo, [np.nan, 0, 0], [0, 0, 0], T_EO)
    assert out["invalid_input"] and not out["scaled"]
    np.testing.assert_array_equal(out["on_times_s"], np.zeros(8))
    out = gnc.ExplicitAllocator(eo, T_EO).allocate([0, 0, 0], [0, np.inf, 0])
    assert out["invalid_input"]
    big = np.finfo(np.float64).max
    out = gnc.allocate_explicit(eo, [big, -big, 1.0], [0.0, big, 0.0], T_EO)
    assert out["scaled"] and not out["invalid_input"]
    assert np.all(out["on_times_s"] >= 0.0) and np.all(out["on_times_s"] <= T_EO)
    zero = gnc.allocate_explicit(eo, np.zeros(3), np.zeros(3), T_EO)
    np.testing.assert_array_equal(zero["on_times_s"], np.zeros(8))
    assert not gnc.ExplicitAllocator(eo, T_EO).reachable([np.nan, 0, 0], [0, 0, 0])


def seven_column_reachable(d, failed, t):
    """Whether t = D τ has τ ≥ 0 with τ_failed = 0, by brute force on the 1-D null line."""
    keep = [p for p in range(8) if p != failed]
    d7 = d[:, keep]
    tau0, *_ = np.linalg.lstsq(d7, t, rcond=None)
    if np.linalg.norm(d7 @ tau0 - t) > 1e-9 * np.linalg.norm(t):
        return False
    _, _, vt = np.linalg.svd(d7)
    v = vt[-1]
    lo, hi = -np.inf, np.inf
    for t0, vp in zip(tau0, v):
        if abs(vp) < 1e-12:
            if t0 < -1e-9:
                return False
        elif vp > 0:
            lo = max(lo, -t0 / vp)
        else:
            hi = min(hi, -t0 / vp)
    return lo <= hi + 1e-9


@pytest.mark.parametrize("failed", [0, 3, 6])
def test_failed_thruster_is_off_and_loses_its_own_direction(eo, failed):
    mask = [p == failed for p in range(8)]
    alloc = gnc.ExplicitAllocator(eo, T_EO, failed=np.array(mask))
    np.testing.assert_array_equal(alloc.failed, mask)
    cap = alloc.capability()
    assert cap["rank"] == 6 and cap["null_dim"] == 1 and not cap["full"]
    assert not cap["positive_null"] and cap["cone_exact"]
    assert cap["half_spaces"].shape[1] == 6 and cap["lost_subspace"].shape == (0, 6)
    np.testing.assert_array_equal(alloc.d_matrix()[:, failed], np.zeros(6))
    d, _ = d_np(eo.positions_body_m, eo.nozzle_dirs_body)

    # The failed thruster's own push is lost; its opposite (all others equally) is not.
    tau = np.zeros(8)
    tau[failed] = 10.0
    force, torque = demand_from_tau(eo, tau)
    assert not seven_column_reachable(d, failed, t_of(eo, force, torque))
    assert not alloc.reachable(force, torque)
    out = alloc.allocate(force, torque)
    assert out["unreachable"] and out["lost_capability"] and out["on_times_s"][failed] == 0.0
    assert np.all(out["on_times_s"] >= 0.0) and np.all(out["on_times_s"] <= T_EO)
    assert seven_column_reachable(d, failed, -t_of(eo, force, torque))
    assert alloc.reachable(-force, -torque)
    out = alloc.allocate(-force, -torque)
    assert not out["unreachable"] and out["lost_capability"]
    assert_realises(eo, out["on_times_s"], -force, -torque)

    # Random demands: reachable iff the brute force says so; reachable ones are met.
    rng = np.random.default_rng(7 + failed)
    n_reach = 0
    for _ in range(100):
        force, torque = random_feasible(eo, T_EO, rng)
        force, torque = force * rng.choice([-1, 1]), torque
        t = t_of(eo, force, torque)
        expected = seven_column_reachable(d, failed, t)
        assert alloc.reachable(force, torque) == expected
        out = alloc.allocate(force, torque)
        assert out["on_times_s"][failed] == 0.0
        assert out["unreachable"] == (not expected)
        if expected and not out["scaled"]:
            n_reach += 1
            assert_realises(eo, out["on_times_s"], force, torque)
    assert n_reach > 5


# ---------------------------------------------------------------- optimal allocation


@pytest.mark.parametrize("name,layout,period", layouts())
def test_optimal_never_uses_more_propellant_on_feasible_demands(name, layout, period):
    rng = np.random.default_rng(8)
    for _ in range(30):
        force, torque = random_feasible(layout, period, rng)
        exp = gnc.allocate_explicit(layout, force, torque, period)
        opt = gnc.allocate_optimal(layout, force, torque, period)
        tau = opt["on_times_s"]
        assert opt["feasible"] and opt["stage2"] in {"equality", "band", "unique", "stage1_only"}
        assert np.all(tau >= 0.0) and np.all(tau <= period)
        assert_realises(layout, tau, force, torque)
        assert opt["propellant_time_s"] <= exp["propellant_time_s"] + 1e-9 * period
        assert math.isclose(opt["propellant_time_s"], tau.sum(), rel_tol=1e-12)
        assert opt["error_norm"] <= t_error(layout, exp["on_times_s"], force, torque) + 1e-9
        assert math.isclose(opt["error_norm"], t_error(layout, tau, force, torque), abs_tol=1e-9)
        assert isinstance(opt["iterations"], int) and opt["solve_time_s"] >= 0.0


@pytest.mark.parametrize("name,layout,period", layouts())
def test_optimal_error_is_at_most_the_explicit_one_when_saturated(name, layout, period):
    rng = np.random.default_rng(9)
    for _ in range(20):
        force, torque = demand_from_tau(layout, rng.uniform(0.0, 3 * period, 8))
        exp = gnc.allocate_explicit(layout, force, torque, period)
        opt = gnc.allocate_optimal(layout, force, torque, period)
        e_exp = t_error(layout, exp["on_times_s"], force, torque)
        e_opt = t_error(layout, opt["on_times_s"], force, torque)
        assert e_opt <= e_exp + 1e-9
        assert np.all(opt["on_times_s"] >= 0.0) and np.all(opt["on_times_s"] <= period)


def test_optimal_with_a_failed_thruster(eo):
    mask = [False] * 8
    mask[2] = True
    tau = np.zeros(8)
    tau[2] = 10.0
    force, torque = demand_from_tau(eo, tau)  # unreachable without thruster 2
    exp = gnc.allocate_explicit(eo, force, torque, T_EO, failed=mask)
    opt = gnc.allocate_optimal(eo, force, torque, T_EO, failed=mask)
    assert opt["on_times_s"][2] == 0.0 and not opt["feasible"]
    assert t_error(eo, opt["on_times_s"], force, torque) <= t_error(eo, exp["on_times_s"], force, torque) + 1e-9
    # The optimum's residual is the demand minus what its on-times make.
    r, m = demand_from_tau(eo, opt["on_times_s"])
    np.testing.assert_allclose(opt["residual_force_ns"], force - r, atol=1e-12)
    np.testing.assert_allclose(opt["residual_torque_nms"], torque - m, atol=1e-12)


# ---------------------------------------------------------------- PWM


def test_pwm_dead_zone_saturation_and_delay():
    pwm = gnc.Pwm(32.0, min_on_s=0.5, delay_s=2.0)
    assert (pwm.period_s, pwm.min_on_s, pwm.delay_s) == (32.0, 0.5, 2.0)
    assert "Pwm(" in repr(pwm)
    # dead zone: |v| ≤ τ_m → off; negative or NaN → off (a thruster pushes one way)
    for v in (0.0, 0.2, 0.5, -3.0, float("nan")):
        assert pwm.window(100.0, v) is None
        assert pwm.on_time_s(v) == 0.0
    assert pwm.window(100.0, 0.5000001) == (102.0, 102.5000001)
    # width = v, shifted by the delay
    assert pwm.window(100.0, 3.0) == (102.0, 105.0)
    assert pwm.on_time_s(3.0) == 3.0
    # saturation at T_u^e; the delayed pulse may run past t_r + T_u^e
    assert pwm.window(100.0, 50.0) == (102.0, 134.0)
    assert pwm.on_time_s(50.0) == 32.0
    assert pwm.window(float("nan"), 3.0) is None
    # half-open window [t_on, t_off)
    assert pwm.thrust_fraction(101.999, 100.0, 3.0) == 0.0
    assert pwm.thrust_fraction(102.0, 100.0, 3.0) == 1.0
    assert pwm.thrust_fraction(104.999, 100.0, 3.0) == 1.0
    assert pwm.thrust_fraction(105.0, 100.0, 3.0) == 0.0
    assert pwm.thrust_fraction(float("nan"), 100.0, 3.0) == 0.0
    v = np.array([0.0, 1.0, 2.0, 0.3, 40.0, np.nan, -1.0, 7.5])
    ws = pwm.windows(100.0, v)
    assert isinstance(ws, list) and len(ws) == 8
    assert ws == [pwm.window(100.0, float(x)) for x in v]
    no_delay = gnc.Pwm(4.0)
    assert no_delay.window(8.0, 1.0) == (8.0, 9.0)
    assert no_delay.window(8.0, 1e-9) == (8.0, 8.0 + 1e-9)


# ---------------------------------------------------------------- errors


def test_value_errors_name_the_argument(eo):
    pos, dirs = eo.positions_body_m, eo.nozzle_dirs_body
    with pytest.raises(ValueError, match="positions_body_m.*shape \\(8, 3\\)"):
        gnc.ThrusterLayout(pos[:7], dirs, 1.0)
    with pytest.raises(ValueError, match="nozzle_dirs_body"):
        gnc.ThrusterLayout(pos, dirs.T, 1.0)
    bad = pos.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match="positions_body_m"):
        gnc.ThrusterLayout(bad, dirs, 1.0)
    with pytest.raises(ValueError, match="thrust_n"):
        gnc.ThrusterLayout(pos, dirs, 0.0)
    with pytest.raises(ValueError, match="thrust_n"):
        gnc.ThrusterLayout(pos, dirs, float("inf"))
    with pytest.raises(ValueError, match="nozzle_dirs_body.*rank"):
        gnc.ThrusterLayout(pos, np.tile([1.0, 0.0, 0.0], (8, 1)), 1.0)
    zero_dir = dirs.copy()
    zero_dir[0] = 0.0
    with pytest.raises(ValueError, match="nozzle_dirs_body"):
        gnc.ThrusterLayout(pos, zero_dir, 1.0)
    flipped = dirs.copy()
    flipped[0] *= -1.0  # rank 6 still, but no strictly positive null vector
    with pytest.raises(ValueError, match="nozzle_dirs_body.*positive null"):
        gnc.ThrusterLayout(pos, flipped, 1.0)
    with pytest.raises(ValueError, match="alpha_deg"):
        gnc.ThrusterLayout.rv_default(alpha_deg=95.0)
    with pytest.raises(ValueError, match="b_y_m"):
        gnc.ThrusterLayout.rv_default(b_y_m=-1.0)
    with pytest.raises(ValueError, match="b_x_m"):
        gnc.ThrusterLayout.box_symmetric(0.0, 1.0, 1.0, 20.0, 20.0, 1.0)

    with pytest.raises(ValueError, match="period_s"):
        gnc.ExplicitAllocator(eo, 0.0)
    with pytest.raises(ValueError, match="period_s"):
        gnc.allocate_explicit(eo, np.zeros(3), np.zeros(3), -1.0)
    with pytest.raises(ValueError, match="failed.*7 entries"):
        gnc.ExplicitAllocator(eo, T_EO, failed=[False] * 7)
    with pytest.raises(ValueError, match="failed.*entry 2"):
        gnc.ExplicitAllocator(eo, T_EO, failed=[False, False, 1, False, False, False, False, False])
    with pytest.raises(ValueError, match="failed"):
        gnc.ExplicitAllocator(eo, T_EO, failed=3)
    with pytest.raises(ValueError, match="null_shift"):
        gnc.ExplicitAllocator(eo, T_EO, null_shift="cheapest")
    alloc = gnc.ExplicitAllocator(eo, T_EO)
    with pytest.raises(ValueError, match="impulse_force_body_ns.*\\(3,\\)"):
        alloc.allocate(np.zeros(4), np.zeros(3))
    with pytest.raises(ValueError, match="impulse_torque_body_nms"):
        alloc.reachable(np.zeros(3), [[0.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match="impulse_torque_body_nms"):
        gnc.allocate_explicit(eo, np.zeros(3), "abc", T_EO)
    with pytest.raises(ValueError, match="on_times_s.*\\(8,\\)"):
        eo.impulses(np.zeros(7))
    with pytest.raises(ValueError, match="impulse_force_body_ns"):
        eo.demand([np.nan, 0, 0], np.zeros(3))

    with pytest.raises(ValueError, match="impulse_force_body_ns"):
        gnc.allocate_optimal(eo, [np.nan, 0, 0], np.zeros(3), T_EO)
    with pytest.raises(ValueError, match="period_s"):
        gnc.allocate_optimal(eo, np.zeros(3), np.zeros(3), 0.0)
    with pytest.raises(ValueError, match="failed"):
        gnc.allocate_optimal(eo, np.zeros(3), np.zeros(3), T_EO, failed=[True] * 8)

    with pytest.raises(ValueError, match="period_s"):
        gnc.Pwm(0.0)
    with pytest.raises(ValueError, match="min_on_s"):
        gnc.Pwm(32.0, min_on_s=32.0)
    with pytest.raises(ValueError, match="min_on_s"):
        gnc.Pwm(32.0, min_on_s=-0.1)
    with pytest.raises(ValueError, match="delay_s"):
        gnc.Pwm(32.0, delay_s=32.0)
    with pytest.raises(ValueError, match="v_s.*\\(8,\\)"):
        gnc.Pwm(32.0).windows(0.0, np.zeros(3))


# ---------------------------------------------------------------- EO orbit raise run


@pytest.fixture(scope="module")
def orbit_raise(tmp_path_factory):
    out = tmp_path_factory.mktemp("orbit_raise")
    return gnc.run(SCENARIOS / "eo_orbit_raise.toml", out_dir=out), out


def test_orbit_raise_session_and_plot(orbit_raise, tmp_path):
    pytest.importorskip("mcap")
    pytest.importorskip("matplotlib")
    from gnc.plot import plot_thrusters, thruster_series

    res, out = orbit_raise
    mcap_path = out / "run.mcap"
    png = plot_thrusters(mcap_path, tmp_path / "fig" / "thrusters.png")
    data = Path(png).read_bytes()
    assert data[:8] == PNG_MAGIC and len(data) > 10_000

    s = thruster_series(mcap_path)
    # the series dict (or a read_mcap() result, or its topic) is a source too
    png2 = plot_thrusters(s, tmp_path / "zoom.png", t_range_s=(690.0, 1060.0))
    assert Path(png2).read_bytes()[:8] == PNG_MAGIC
    assert s["info"]["scenario"] == "eo_orbit_raise"
    t, f = s["t_s"], s["force_body_n"]
    assert f.shape == (len(t), 3) and s["firing"].shape == (len(t),)
    # The session: 11 periods of 32 s from 700 s, thrust along body x (along-track).
    on = s["firing"] > 0
    assert on.any() and t[on].min() >= 700.0 - 1e-9 and t[on].max() < 700.0 + 11 * T_EO
    dt = np.diff(t).mean()
    impulse = f.sum(axis=0) * dt
    assert abs(impulse[0] - 41.0) < 0.05 * 41.0, impulse
    assert abs(impulse[1]) < 0.01 * 41.0 and abs(impulse[2]) < 0.01 * 41.0
    # Δa ≈ 2 a Δv / v (SPEC §8 check), Δv = 41 N·s / 1000 kg.
    a0 = s["semi_major_axis_m"][0]
    v = math.sqrt(MU_EARTH / a0)
    expected = 2.0 * a0 * (41.0 / 1000.0) / v
    assert abs(s["delta_a_m"][-1] - expected) < 0.02 * expected, (s["delta_a_m"][-1], expected)
    assert s["mass_kg"][-1] < s["mass_kg"][0]

    with pytest.raises(ValueError, match="/thrusters/state"):
        thruster_series({"/truth/state": {}})
    with pytest.raises(TypeError):
        thruster_series(42)
