"""The 2-SPE CMG cluster (SPEC §2) through the gnc package: geometry, distribution
function, explicit law, envelope and inverse kinematics, digital command, three-CMG law,
CMG scenario runs, the /cmg/state MCAP topic and plot_cmg.

Expected values are computed here independently (numpy formulas written from SPEC §2,
finite differences, numpy linear algebra), not taken from the binding.
"""

import math
from pathlib import Path

import numpy as np
import pytest

import gnc

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"
CMG_SCENARIOS = ("eo_slew_cmg", "eo_slew_cmg_failure", "bench_attitude_cmg")
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
RHO = 0.5
K_F = 0.5


@pytest.fixture(scope="module")
def cmg():
    return gnc.Cmg2Spe(25.0, rho=RHO, k_f_per_s=K_F)


# ---------------------------------------------------------------- independent formulas


def h_np(beta):
    """h(β) of SPEC §2, vectorised over leading axes: (..., 4) → (..., 3)."""
    beta = np.asarray(beta, dtype=np.float64)
    c, s = np.cos(beta), np.sin(beta)
    return np.stack(
        [c.sum(axis=-1), s[..., 0] + s[..., 1], -(s[..., 2] + s[..., 3])], axis=-1
    )


def f_np(beta, rho=RHO):
    """f_ρ(β) = x̃12 − x̃34 + ρ (x̃12 x̃34 − 1) of SPEC §2."""
    c, s = np.cos(beta), np.sin(beta)
    x12, x34 = c[0] + c[1], c[2] + c[3]
    y, z = s[0] + s[1], -(s[2] + s[3])
    xt12 = x12 / math.sqrt(4.0 - y * y)
    xt34 = x34 / math.sqrt(4.0 - z * z)
    return xt12 - xt34 + rho * (xt12 * xt34 - 1.0)


def envelope_bound_np(h_y, h_z):
    return np.sqrt(4.0 - h_y**2) + np.sqrt(4.0 - h_z**2)


def central_difference(fun, beta, d=1e-6):
    beta = np.asarray(beta, dtype=np.float64)
    cols = []
    for p in range(4):
        bp, bm = beta.copy(), beta.copy()
        bp[p] += d
        bm[p] -= d
        cols.append((np.asarray(fun(bp)) - np.asarray(fun(bm))) / (2 * d))
    return np.stack(cols, axis=-1)


def random_h_inside(rng, n, max_ratio=0.95):
    """n normalised momenta uniformly in the envelope box, kept if envelope ratio ≤ max."""
    out = []
    while len(out) < n:
        h = rng.uniform([-4.0, -2.0, -2.0], [4.0, 2.0, 2.0])
        if abs(h[0]) <= max_ratio * envelope_bound_np(h[1], h[2]):
            out.append(h)
    return np.array(out)


def rotation(seed):
    q = np.random.default_rng(seed).normal(size=4)
    return gnc.dcm_from_quat(q / np.linalg.norm(q)).T


# ---------------------------------------------------------------- geometry


def test_zero_gimbal_angles_give_four_rotors_along_x(cmg):
    np.testing.assert_array_equal(cmg.momentum(np.zeros(4)), [4.0, 0.0, 0.0])
    np.testing.assert_array_equal(cmg.momentum_body_nms([0, 0, 0, 0]), [100.0, 0.0, 0.0])
    assert cmg.h_g_nms == 25.0 and cmg.rho == RHO and cmg.k_f_per_s == K_F
    assert cmg.delta_sing == 0.05 and cmg.lambda0 == 0.05
    np.testing.assert_array_equal(cmg.r_body_cluster, np.eye(3))


def test_momentum_matches_the_spec_formula_and_jacobian_its_differences(cmg):
    rng = np.random.default_rng(11)
    for beta in rng.uniform(-math.pi, math.pi, size=(20, 4)):
        np.testing.assert_allclose(cmg.momentum(beta), h_np(beta), atol=1e-15)
        a = cmg.jacobian(beta)
        assert a.shape == (3, 4) and a.dtype == np.float64
        np.testing.assert_allclose(a, central_difference(cmg.momentum, beta), atol=1e-9)
        # SPEC §2 layout: [−y1 −y2 −z3 −z4; x1 x2 0 0; 0 0 −x3 −x4]
        np.testing.assert_array_equal(a[1, 2:], 0.0)
        np.testing.assert_array_equal(a[2, :2], 0.0)


def test_mounted_cluster_momentum_and_torque_sign():
    r = rotation(3)
    c = gnc.Cmg2Spe(15.0, r_body_cluster=r)
    np.testing.assert_allclose(c.r_body_cluster, r, atol=1e-15)
    rng = np.random.default_rng(5)
    beta = rng.uniform(-3, 3, 4)
    beta_dot = rng.uniform(-0.1, 0.1, 4)
    np.testing.assert_allclose(c.momentum_body_nms(beta), 15.0 * r @ h_np(beta), atol=1e-13)
    # M = −Ḣ: the torque is minus the finite-difference rate of the body momentum.
    dt = 1e-6
    h_dot = (c.momentum_body_nms(beta + beta_dot * dt) - c.momentum_body_nms(beta - beta_dot * dt)) / (2 * dt)
    np.testing.assert_allclose(c.torque_body_nm(beta, beta_dot), -h_dot, atol=1e-8)
    m = np.array([0.03, -0.02, 0.05])
    np.testing.assert_allclose(c.rate_for_torque(m), -r.T @ m / 15.0, atol=1e-16)


def test_rates_from_the_law_give_the_required_body_torque():
    """Closed-loop sign: solve(β, rate_for_torque(M)) makes the body receive M."""
    c = gnc.Cmg2Spe(25.0, r_body_cluster=rotation(8))
    beta = c.gimbal_angles_for_body_momentum([2.5, 0.4, 0.8])
    for torque in ([0.1, 0.0, 0.0], [0.0, -0.2, 0.05], [0.03, 0.04, -0.05]):
        out = c.solve(beta, c.rate_for_torque(torque))
        assert not (out["near_singular_12"] or out["near_singular_34"] or out["invalid_input"])
        np.testing.assert_allclose(c.torque_body_nm(beta, out["v_rad_s"]), torque, atol=1e-13)


# ---------------------------------------------------------------- distribution and law


def test_f_rho_is_the_spec_formula_and_its_gradient_the_differences(cmg):
    rng = np.random.default_rng(2)
    for beta in rng.uniform(-math.pi, math.pi, size=(30, 4)):
        s = np.sin(beta)
        if max(abs(s[0] + s[1]), abs(s[2] + s[3])) > 1.9:  # keep q_y, q_z well away from 0
            continue
        assert cmg.f_rho(beta) == pytest.approx(f_np(beta), abs=1e-13)
        g = cmg.gradient(beta)
        assert g.shape == (4,)
        fd = central_difference(cmg.f_rho, beta)
        np.testing.assert_allclose(g, fd, rtol=1e-7, atol=1e-8)
        np.testing.assert_allclose(g, central_difference(f_np, beta), rtol=1e-7, atol=1e-8)


def test_solve_satisfies_the_four_rows_off_the_surface(cmg):
    """A_h v = m and a_fᵗ v = −k_f f_ρ on states perturbed off f_ρ = 0 (SPEC §2)."""
    rng = np.random.default_rng(7)
    checked = off_surface = 0
    for h in random_h_inside(rng, 200, max_ratio=0.9):
        beta = cmg.gimbal_angles_for_momentum(h) + rng.normal(0.0, 0.05, 4)
        m = rng.uniform(-0.05, 0.05, 3)
        out = cmg.solve(beta, m)
        assert not out["invalid_input"]
        if out["near_singular_12"] or out["near_singular_34"]:
            continue
        checked += 1
        v = out["v_rad_s"]
        assert v.shape == (4,) and v.dtype == np.float64
        f = cmg.f_rho(beta)
        off_surface += abs(f) > 1e-3
        # The gradient used for the check is itself checked against finite differences.
        a_f = cmg.gradient(beta)
        np.testing.assert_allclose(a_f, central_difference(cmg.f_rho, beta), rtol=1e-6, atol=1e-7)
        scale = max(1.0, float(np.max(np.abs(v))))
        np.testing.assert_allclose(cmg.jacobian(beta) @ v, m, rtol=0, atol=1e-12 * scale)
        assert abs(a_f @ v - (-K_F * f)) <= 1e-12 * scale
        # Health: pair determinants, system determinant and f_ρ.
        assert out["f_rho"] == f
        assert out["det_pair12"] == pytest.approx(math.sin(beta[1] - beta[0]), abs=1e-14)
        assert out["det_pair34"] == pytest.approx(math.sin(beta[2] - beta[3]), abs=1e-14)
        system = np.vstack([cmg.jacobian(beta), a_f])
        assert out["det_system"] == pytest.approx(np.linalg.det(system), rel=1e-9, abs=1e-12)
    assert checked >= 150 and off_surface >= 100


def test_solve_near_a_singular_pair_is_bounded_and_flagged(cmg):
    out = cmg.solve([0.3, 0.3, -0.5, 2.0], [0.01, 0.01, 0.0])
    assert out["near_singular_12"] and not out["near_singular_34"]
    assert abs(out["det_pair12"]) < 1e-15
    assert np.all(np.isfinite(out["v_rad_s"])) and np.max(np.abs(out["v_rad_s"])) < 10.0


def test_solve_screens_non_finite_input(cmg):
    for beta, m in (([math.nan, 0, 0, 0], [0, 0, 0]), ([0, 1, 0, 1], [0, math.inf, 0])):
        out = cmg.solve(beta, m)
        assert out["invalid_input"]
        np.testing.assert_array_equal(out["v_rad_s"], np.zeros(4))


# ---------------------------------------------------------------- envelope, inverse kinematics


def test_inverse_kinematics_round_trip_on_the_surface(cmg):
    rng = np.random.default_rng(3)
    hs = np.vstack([random_h_inside(rng, 300, max_ratio=0.999), np.zeros((1, 3)), [[3.9, 0.1, -0.2]]])
    for h in hs:
        beta = cmg.gimbal_angles_for_momentum(h)
        assert beta.shape == (4,)
        np.testing.assert_allclose(cmg.momentum(beta), h, atol=1e-12)
        np.testing.assert_allclose(h_np(beta), h, atol=1e-12)
        assert abs(cmg.f_rho(beta)) < 1e-12
        assert abs(f_np(beta)) < 1e-12
        assert math.sin(beta[1] - beta[0]) >= -1e-15
        assert math.sin(beta[2] - beta[3]) >= -1e-15
    # h = 0: x̃12 = (1 − √(1 − ρ²))/ρ, each pair spread by 2 acos(x̃12) (SPEC §2 surface).
    beta0 = cmg.gimbal_angles_for_momentum([0.0, 0.0, 0.0])
    t = (1.0 - math.sqrt(1.0 - RHO**2)) / RHO
    assert (beta0[1] - beta0[0]) / 2 == pytest.approx(math.acos(t), abs=1e-12)


def test_inverse_kinematics_from_body_momentum():
    r = rotation(21)
    c = gnc.Cmg2Spe(25.0, r_body_cluster=r, rho=0.3)
    h_body = np.array([30.0, -10.0, 20.0])
    beta = c.gimbal_angles_for_body_momentum(h_body)
    np.testing.assert_allclose(c.momentum_body_nms(beta), h_body, atol=1e-10)
    np.testing.assert_allclose(beta, c.gimbal_angles_for_momentum(r.T @ h_body / 25.0), atol=1e-14)
    assert abs(c.f_rho(beta)) < 1e-12


def test_envelope_closed_form_against_random_gimbal_angles(cmg):
    """Every h(β) obeys |h_x| ≤ √(4 − h_y²) + √(4 − h_z²); the bound is approached."""
    rng = np.random.default_rng(1)
    beta = rng.uniform(-math.pi, math.pi, size=(100_000, 4))
    h = h_np(beta)
    assert np.all(np.abs(h[:, 1:]) <= 2.0 + 1e-15)
    ratio = np.abs(h[:, 0]) / envelope_bound_np(h[:, 1], h[:, 2])
    assert ratio.max() <= 1.0 + 1e-12
    assert ratio.max() > 0.99  # the closed form is tight, not just a bound
    # The binding agrees with the closed form, and each reachable h is reachable on f_ρ = 0.
    for k in range(0, 100_000, 100):
        hy, hz = h[k, 1], h[k, 2]
        assert cmg.max_hx_on_envelope(hy, hz) == pytest.approx(envelope_bound_np(hy, hz), rel=1e-14)
        assert cmg.envelope_ratio(h[k]) == pytest.approx(ratio[k], rel=1e-12)
        assert cmg.in_envelope(h[k])
        if ratio[k] < 0.999:
            b = cmg.gimbal_angles_for_momentum(h[k])
            np.testing.assert_allclose(h_np(b), h[k], atol=1e-11)
    # Outside.
    assert cmg.envelope_ratio([4.1, 0.0, 0.0]) > 1.0
    assert cmg.envelope_ratio([0.0, 2.5, 0.0]) == math.inf
    assert not cmg.in_envelope([4.1, 0.0, 0.0])
    assert cmg.in_envelope([3.5, 0.0, 0.0]) and not cmg.in_envelope([3.5, 0.0, 0.0], margin=0.2)
    assert gnc.Cmg2Spe.max_hx_on_envelope(0.0, 0.0) == 4.0  # also a static method


# ---------------------------------------------------------------- digital command


def test_gimbal_rate_command_bounds_and_quantisation():
    rmax, q = 0.8, 1e-3
    cmd = gnc.GimbalRateCommand(rmax, q)
    assert cmd.rate_max_rad_s == rmax and cmd.quantum_rad_s == q
    rng = np.random.default_rng(4)
    n_sat = 0
    for v in rng.uniform(-1.6, 1.6, size=(500, 4)):
        u, sat = cmd.apply(v)
        assert u.shape == (4,) and isinstance(sat, bool)
        # Qntr(a, x) = a · E[x/a + 0.5 · Sign x], then Sat(β̇^m, ·) (SPEC §2).
        qn = q * np.trunc(v / q + 0.5 * np.sign(v))
        np.testing.assert_allclose(u, np.clip(qn, -rmax, rmax), rtol=0, atol=1e-15)
        assert np.all(np.abs(u) <= rmax)
        assert sat == bool(np.any(np.abs(qn) > rmax))
        n_sat += sat
        inner = np.abs(u) < rmax
        levels = u[inner] / q
        np.testing.assert_allclose(levels, np.round(levels), atol=1e-9)
        assert np.all(np.abs(u[inner] - v[inner]) <= q / 2 + 1e-15)
    assert 0 < n_sat < 500
    u, sat = cmd.apply([0.0, 0.4e-3, -0.6e-3, 0.8])
    np.testing.assert_allclose(u, [0.0, 0.0, -1e-3, 0.8], atol=1e-18)
    assert not sat


# ---------------------------------------------------------------- three-CMG law


def test_degraded_law_realises_the_demand_with_three_cmgs(cmg):
    law = gnc.DegradedCmgLaw(0.05, 0.05)
    assert law.delta_sing == 0.05 and law.lambda0 == 0.05
    beta = np.array([0.4, 2.6, -0.3, 2.9])
    m = np.array([0.01, -0.02, 0.015])
    a = cmg.jacobian(beta)
    for k in range(4):
        out = law.solve(beta, m, k)
        assert not out["near_singular"] and not out["invalid_input"]
        v = out["v_rad_s"]
        assert v[k] == 0.0
        np.testing.assert_allclose(a @ v, m, atol=1e-13)
        assert out["det"] == pytest.approx(np.linalg.det(np.delete(a, k, axis=1)), rel=1e-12)
    assert law.solve([math.nan, 0, 0, 0], m, 0)["invalid_input"]


# ---------------------------------------------------------------- argument errors


@pytest.mark.parametrize(
    "make, name",
    [
        (lambda: gnc.Cmg2Spe(0.0), "h_g_nms"),
        (lambda: gnc.Cmg2Spe(math.nan), "h_g_nms"),
        (lambda: gnc.Cmg2Spe(25.0, rho=1.0), "rho"),
        (lambda: gnc.Cmg2Spe(25.0, rho=0.0), "rho"),
        (lambda: gnc.Cmg2Spe(25.0, k_f_per_s=-1.0), "k_f_per_s"),
        (lambda: gnc.Cmg2Spe(25.0, delta_sing=0.0), "delta_sing"),
        (lambda: gnc.Cmg2Spe(25.0, lambda0=0.0), "lambda0"),
        (lambda: gnc.Cmg2Spe(25.0, r_body_cluster=np.diag([1.0, 1.0, -1.0])), "r_body_cluster"),
        (lambda: gnc.Cmg2Spe(25.0, r_body_cluster=2.0 * np.eye(3)), "r_body_cluster"),
        (lambda: gnc.Cmg2Spe(25.0, r_body_cluster=np.eye(2)), "r_body_cluster"),
        (lambda: gnc.GimbalRateCommand(0.0, 1e-4), "rate_max_rad_s"),
        (lambda: gnc.GimbalRateCommand(1.0, 0.0), "quantum_rad_s"),
        (lambda: gnc.GimbalRateCommand(1.0, 2.0), "quantum_rad_s"),
        (lambda: gnc.DegradedCmgLaw(1.0, 0.05), "delta_sing"),
        (lambda: gnc.DegradedCmgLaw(0.05, -1.0), "lambda0"),
    ],
)
def test_bad_parameters_raise_value_error_naming_them(make, name):
    with pytest.raises(ValueError, match=f"`{name}`"):
        make()


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda c: c.momentum([1.0, 2.0, 3.0]), "beta"),
        (lambda c: c.momentum([math.nan, 0, 0, 0]), "beta"),
        (lambda c: c.jacobian(np.zeros((4, 1))), "beta"),
        (lambda c: c.f_rho(["a", 0, 0, 0]), "beta"),
        (lambda c: c.gradient([0, 0, 0, math.inf]), "beta"),
        (lambda c: c.solve([0, 1, 0], [0, 0, 0]), "beta"),
        (lambda c: c.solve([0, 1, 0, 1], [0, 0]), "m_g"),
        (lambda c: c.torque_body_nm([0, 1, 0, 1], [0, 0, 0]), "beta_dot"),
        (lambda c: c.rate_for_torque([0, 0, math.nan]), "torque_body_nm"),
        (lambda c: c.envelope_ratio([0, 0]), "h"),
        (lambda c: c.in_envelope([0, 0, 0], margin=1.0), "margin"),
        (lambda c: c.in_envelope([0, 0, 0], margin=-0.1), "margin"),
        (lambda c: c.max_hx_on_envelope(2.1, 0.0), "h_y"),
        (lambda c: c.max_hx_on_envelope(0.0, -2.5), "h_z"),
        (lambda c: c.max_hx_on_envelope(math.nan, 0.0), "h_y"),
        (lambda c: c.gimbal_angles_for_momentum([4.1, 0.0, 0.0]), "h_normalised"),
        (lambda c: c.gimbal_angles_for_momentum([0.0, 2.01, 0.0]), "h_normalised"),
        (lambda c: c.gimbal_angles_for_momentum([0.0, 0.0]), "h_normalised"),
        (lambda c: c.gimbal_angles_for_body_momentum([0.0, 0.0, 60.0]), "h_body_nms"),
        (lambda c: gnc.GimbalRateCommand(1.0, 1e-4).apply([0.1, 0.2, 0.3]), "v"),
        (lambda c: gnc.GimbalRateCommand(1.0, 1e-4).apply([0.1, 0.2, 0.3, math.nan]), "v"),
        (lambda c: gnc.DegradedCmgLaw(0.05, 0.05).solve([0, 1, 0, 1], [0, 0, 0], 4), "failed_index"),
        (lambda c: gnc.DegradedCmgLaw(0.05, 0.05).solve([0, 1, 0, 1], [0, 0, 0], -1), "failed_index"),
        (lambda c: gnc.DegradedCmgLaw(0.05, 0.05).solve([0, 1, 0, 1], [0, 0], 1), "m_g"),
    ],
)
def test_bad_arguments_raise_value_error_naming_them(cmg, call, name):
    with pytest.raises(ValueError, match=f"`{name}`"):
        call(cmg)


# ---------------------------------------------------------------- scenario runs


def short_cmg_scenario(name, duration_s, settle_after_s):
    sc = gnc.load_scenario(SCENARIOS / f"{name}.toml")
    sc["simulation"]["duration_s"] = duration_s
    sc["metrics"]["settle_after_s"] = settle_after_s
    return sc


@pytest.fixture(scope="module")
def slew_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("cmg_run")
    return gnc.run(short_cmg_scenario("eo_slew_cmg", 200.0, 150.0), out_dir=out), out


def test_short_cmg_slew_logs_the_gimbal_series(slew_run):
    res, _ = slew_run
    s = res["series"]
    n = len(s["t_s"])
    assert n == int(200.0 / 0.25) + 1
    assert s["beta_rad"].shape == (n, 4) and s["beta_rad"].dtype == np.float64
    assert s["gimbal_rate_cmd_rad_s"].shape == (n, 4)
    assert s["f_rho"].shape == (n,)
    assert abs(s["f_rho"][-1]) < 1e-3
    # The logged momentum is the cluster's H = h_g R h(β) at the logged gimbal angles.
    c = gnc.Cmg2Spe(25.0)
    for k in range(0, n, 97):
        np.testing.assert_allclose(c.momentum_body_nms(s["beta_rad"][k]), s["h_body_nms"][k], atol=1e-12)
    # It starts at the requested H = (2.5, 0.4, 0.8) N·m·s on f_ρ = 0.
    np.testing.assert_allclose(s["beta_rad"][0], c.gimbal_angles_for_body_momentum([2.5, 0.4, 0.8]), atol=1e-12)
    # The held commands are quantised to β̇_0 = 1e-4 rad/s and within β̇^m = 1 rad/s.
    u = s["gimbal_rate_cmd_rad_s"]
    np.testing.assert_allclose(u / 1e-4, np.round(u / 1e-4), atol=1e-6)
    assert np.max(np.abs(u)) <= 1.0
    m = res["summary"]["metrics"]["cmg"]
    assert m["final_abs_f_rho"] < 1e-3 and m["max_envelope_ratio"] < 1.0
    assert res["summary"]["metrics"]["att_err_rms_arcsec"] < 10.0


def test_mounted_cluster_in_a_scenario_matches_the_binding():
    sc = short_cmg_scenario("eo_slew_cmg", 40.0, 35.0)
    sc["actuator"]["mount_euler312_deg"] = [10.0, -20.0, 35.0]
    s = gnc.run(sc)["series"]
    q = gnc.quat_from_euler312(np.radians(sc["actuator"]["mount_euler312_deg"]))
    c = gnc.Cmg2Spe(25.0, r_body_cluster=gnc.dcm_from_quat(q).T)
    np.testing.assert_allclose(s["beta_rad"][0], c.gimbal_angles_for_body_momentum([2.5, 0.4, 0.8]), atol=1e-12)
    np.testing.assert_allclose(c.momentum_body_nms(s["beta_rad"][-1]), s["h_body_nms"][-1], atol=1e-12)


@pytest.mark.parametrize("name", CMG_SCENARIOS)
def test_cmg_scenario_files_run_through_the_path_route(name):
    res = gnc.run(SCENARIOS / f"{name}.toml")
    s = res["series"]
    n = len(s["t_s"])
    assert n > 1000 and s["beta_rad"].shape == (n, 4) and s["f_rho"].shape == (n,)
    assert np.all(np.isfinite(s["beta_rad"]))
    assert isinstance(res["summary"]["metrics"]["cmg"], dict)
    assert res["summary"]["metrics"]["att_err_rms_arcsec"] < 10.0
    if name == "eo_slew_cmg_failure":
        # CMG 2 (index 1) is stuck from t = 90 s.
        after = s["beta_rad"][s["t_s"] >= 90.5, 1]
        assert np.ptp(after) == 0.0


def test_runs_without_cmgs_have_no_cmg_series():
    sc = gnc.default_scenario()
    sc["simulation"]["duration_s"] = 10.0
    sc["metrics"]["settle_after_s"] = 5.0
    res = gnc.run(sc)
    assert not {"beta_rad", "gimbal_rate_cmd_rad_s", "f_rho"} & set(res["series"])
    assert res["summary"]["metrics"]["cmg"] is None


def test_read_mcap_has_the_cmg_topic(slew_run):
    pytest.importorskip("mcap")
    res, out = slew_run
    topics = gnc.read_mcap(out / "run.mcap")
    cmg_state = topics["/cmg/state"]
    s = res["series"]
    n = len(s["t_s"])
    np.testing.assert_array_equal(cmg_state["t_s"], s["t_s"])
    for field in ("beta_rad", "rate_cmd_rad_s", "rate_actual_rad_s", "v_rad_s"):
        assert cmg_state[field].shape == (n, 4) and cmg_state[field].dtype == np.float64, field
    assert cmg_state["h_body_nms"].shape == (n, 3)
    np.testing.assert_array_equal(cmg_state["beta_rad"], s["beta_rad"])
    np.testing.assert_array_equal(cmg_state["rate_cmd_rad_s"], s["gimbal_rate_cmd_rad_s"])
    np.testing.assert_array_equal(cmg_state["f_rho"], s["f_rho"])
    assert cmg_state["health"].dtype == np.int64
    schemas = gnc.mcap_schemas(out / "run.mcap")
    assert set(schemas["/cmg/state"]["schema"]["properties"]) == set(cmg_state)


def test_plot_cmg_writes_png_from_a_result_and_from_an_mcap(slew_run, tmp_path):
    pytest.importorskip("matplotlib")
    from gnc.plot import cmg_series, plot_cmg

    res, out = slew_run
    png = plot_cmg(res, tmp_path / "fig" / "cmg.png", title="short CMG slew")
    data = Path(png).read_bytes()
    assert data[:8] == PNG_MAGIC and len(data) > 10_000

    pytest.importorskip("mcap")
    png2 = plot_cmg(out / "run.mcap", str(tmp_path / "cmg_mcap.png"))
    assert Path(png2).read_bytes()[:8] == PNG_MAGIC
    t, beta, rate, h, f, info = cmg_series(out / "run.mcap")
    assert info["scenario"] == "eo_slew_cmg"
    np.testing.assert_array_equal(beta, res["series"]["beta_rad"])
    assert rate.shape == (len(t), 4) and h.shape == (len(t), 3) and f.shape == (len(t),)

    sc = gnc.default_scenario()
    sc["simulation"]["duration_s"] = 5.0
    sc["metrics"]["settle_after_s"] = 1.0
    with pytest.raises(ValueError, match="CMG series"):
        plot_cmg(gnc.run(sc), tmp_path / "x.png")
