"""The magnetic drive (SPEC §4) through the gnc package: the unloading law (split of the
required torque impulse ⊥/∥ B, κ, dipole impulse, signs, on-times, scaling), the dipole
PWM of a plan, the EO unloading run, its /magnetic/state MCAP topic and plot_dipole.

Expected values are computed here independently (numpy formulas written from SPEC §4),
not taken from the binding.
"""

import math
from pathlib import Path

import numpy as np
import pytest

import gnc

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
L_MAX = 50.0
T_U = 32.0
DELAY = 0.25


@pytest.fixture(scope="module")
def law():
    return gnc.MagneticUnloading(L_MAX, T_U, delay_s=DELAY)


def plan_np(h, b, l_max=L_MAX, period=T_U):
    """The SPEC §4 unloading law in numpy."""
    h, b = np.asarray(h, dtype=np.float64), np.asarray(b, dtype=np.float64)
    m_p = -h
    b_hat = b / np.linalg.norm(b)
    kappa = float(b_hat @ (m_p / np.linalg.norm(m_p))) if np.any(h) else 0.0
    m_pm = np.cross(b_hat, np.cross(m_p, b_hat))
    m_pe = b_hat * (m_p @ b_hat)
    l_mp = np.cross(b_hat, m_pm) / np.linalg.norm(b)
    signs = np.sign(l_mp)
    tilde = np.abs(l_mp) / l_max
    scale = period / tilde.max() if tilde.max() > period else 1.0
    return {
        "kappa": kappa,
        "torque_impulse_nms": m_p,
        "torque_impulse_mag_nms": m_pm,
        "torque_impulse_thr_nms": m_pe,
        "use_thrusters": abs(kappa) > 0.5,
        "dipole_impulse_am2s": l_mp,
        "signs": signs,
        "on_times_s": tilde * scale,
        "scale": scale,
    }


def delivered_np(signs, on_times, b, l_max=L_MAX):
    """Torque impulse of the PWM with B held: Σ_i s_i l^m τ_i e_i × B (M^m = L^m × B)."""
    return np.cross(np.asarray(signs) * l_max * np.asarray(on_times), b)


def random_field(rng):
    """A LEO-like induction, |B| ∈ [2e-5, 5e-5] T, random direction."""
    d = rng.normal(size=3)
    return d / np.linalg.norm(d) * rng.uniform(2e-5, 5e-5)


def test_unscaled_plans_match_the_spec_and_deliver_the_perpendicular_part(law):
    rng = np.random.default_rng(1)
    n_thr = n_mag = 0
    for _ in range(300):
        b = random_field(rng)
        h = rng.normal(size=3) * 0.01  # small enough never to saturate 32 s at 50 A·m²
        p = law.plan(h, b)
        e = plan_np(h, b)
        assert not p.scaled and not p.invalid_input and p.scale == 1.0
        assert math.isclose(p.kappa, e["kappa"], abs_tol=1e-12)
        # κ = ⟨b, −H/|H|⟩, computed once more from its definition
        assert math.isclose(p.kappa, float(b @ -h) / (np.linalg.norm(b) * np.linalg.norm(h)), abs_tol=1e-12)
        for key in ("torque_impulse_nms", "torque_impulse_mag_nms", "torque_impulse_thr_nms"):
            np.testing.assert_allclose(getattr(p, key), e[key], atol=1e-15)
        np.testing.assert_allclose(p.dipole_impulse_am2s, e["dipole_impulse_am2s"], rtol=1e-12, atol=1e-9)
        np.testing.assert_array_equal(p.signs, e["signs"])
        np.testing.assert_allclose(p.on_times_s, e["on_times_s"], rtol=1e-12, atol=1e-12)
        assert np.all(p.on_times_s >= 0.0) and np.all(p.on_times_s <= T_U)
        # split: M^p = M^pm + M^pe, M^pm ⊥ B, M^pe ∥ B
        np.testing.assert_allclose(p.torque_impulse_mag_nms + p.torque_impulse_thr_nms, -h, atol=1e-15)
        assert abs(p.torque_impulse_mag_nms @ b) <= 1e-12 * np.linalg.norm(h) * np.linalg.norm(b)
        assert np.linalg.norm(np.cross(p.torque_impulse_thr_nms, b)) <= 1e-12 * np.linalg.norm(h) * np.linalg.norm(b)
        # delivered Σ s_i l^m τ_i e_i × B = M^pm = b × (M^p × b) with M^p = −H
        m_pm = np.cross(b / np.linalg.norm(b), np.cross(-h, b / np.linalg.norm(b)))
        got = delivered_np(p.signs, p.on_times_s, b)
        np.testing.assert_allclose(got, m_pm, rtol=0, atol=1e-9 * np.linalg.norm(m_pm))
        np.testing.assert_allclose(p.expected_torque_impulse_nms, m_pm, atol=1e-9 * np.linalg.norm(m_pm))
        np.testing.assert_allclose(p.delivered_dipole_impulse_am2s(), p.signs * L_MAX * p.on_times_s, rtol=1e-15)
        np.testing.assert_allclose(p.dipole_level_am2(), p.signs * L_MAX, rtol=0)
        # thrusters only when |κ| > 1/2
        assert p.use_thrusters == (abs(e["kappa"]) > 0.5)
        if p.use_thrusters:
            n_thr += 1
            np.testing.assert_array_equal(p.thruster_demand_nms(), p.torque_impulse_thr_nms)
        else:
            n_mag += 1
            np.testing.assert_array_equal(p.thruster_demand_nms(), np.zeros(3))
    assert n_thr > 20 and n_mag > 20


@pytest.mark.parametrize("angle_deg,use", [(0, True), (50, True), (70, False), (90, False), (115, False), (130, True), (180, True)])
def test_kappa_threshold_is_half(law, angle_deg, use):
    b = np.array([0.0, 0.0, 3e-5])
    a = math.radians(angle_deg)
    m_p = 0.02 * np.array([math.sin(a), 0.0, math.cos(a)])  # at angle_deg from B
    p = law.plan(-m_p, b)
    assert math.isclose(p.kappa, math.cos(a), abs_tol=1e-12)
    assert p.use_thrusters is use
    if abs(math.cos(a)) <= 0.5:
        assert not p.use_thrusters


def test_large_momentum_is_scaled_keeping_the_direction(law):
    # SPEC §9: H(t*) = {2.5, 0.4, 0.8} N·m·s is far more than one period can unload.
    rng = np.random.default_rng(2)
    for _ in range(50):
        b = random_field(rng)
        h = np.array([2.5, 0.4, 0.8]) * rng.uniform(0.5, 2.0)
        p = law.plan(h, b)
        e = plan_np(h, b)
        assert p.scaled and 0.0 < p.scale < 1.0
        assert math.isclose(p.scale, e["scale"], rel_tol=1e-12)
        assert math.isclose(p.on_times_s.max(), T_U, rel_tol=1e-12) and p.on_times_s.max() <= T_U
        np.testing.assert_allclose(p.on_times_s, e["on_times_s"], rtol=1e-12, atol=1e-12)
        m_pm = e["torque_impulse_mag_nms"]
        got = delivered_np(p.signs, p.on_times_s, b)
        np.testing.assert_allclose(got, p.scale * m_pm, atol=1e-9 * np.linalg.norm(m_pm))
        np.testing.assert_allclose(p.expected_torque_impulse_nms, got, atol=1e-9 * np.linalg.norm(m_pm))


def test_hand_example_and_the_pwm_of_the_plan(law):
    # B along z, H^a = (0.01, 0, 0.02): M^pm = (−0.01, 0, 0), L^mp = z × M^pm / |B|
    # = (0, −250, 0) A·m²·s → axis y at −50 A·m² for 5 s.
    b = np.array([0.0, 0.0, 4e-5])
    p = law.plan([0.01, 0.0, 0.02], b)
    assert p.use_thrusters and math.isclose(p.kappa, -0.02 / math.sqrt(0.0005), rel_tol=1e-12)
    np.testing.assert_allclose(p.dipole_impulse_am2s, [0.0, -250.0, 0.0], atol=1e-9)
    np.testing.assert_array_equal(p.signs, [0.0, -1.0, 0.0])
    np.testing.assert_allclose(p.on_times_s, [0.0, 5.0, 0.0], atol=1e-12)
    t_r = 64.0
    w = p.windows(t_r)
    assert isinstance(w, list) and len(w) == 3 and w[0] is None and w[2] is None
    on, off = w[1]
    assert on == t_r + DELAY and math.isclose(off, t_r + DELAY + 5.0, rel_tol=1e-15)
    np.testing.assert_array_equal(p.dipole_at(t_r + DELAY - 1e-9, t_r), np.zeros(3))
    np.testing.assert_array_equal(p.dipole_at(on, t_r), [0.0, -L_MAX, 0.0])
    np.testing.assert_array_equal(p.dipole_at(off - 1e-6, t_r), [0.0, -L_MAX, 0.0])
    np.testing.assert_array_equal(p.dipole_at(off, t_r), np.zeros(3))
    np.testing.assert_array_equal(p.dipole_at(float("nan"), t_r), np.zeros(3))
    assert p.windows(float("nan")) == [None, None, None]
    # ∫ L^m dt over the period by sampling = the delivered dipole impulse
    ts = np.arange(t_r, t_r + T_U + DELAY, 1e-3)
    integral = np.sum([p.dipole_at(t, t_r) for t in ts], axis=0) * 1e-3
    np.testing.assert_allclose(integral, p.delivered_dipole_impulse_am2s(), atol=0.1)


def test_windows_of_a_random_plan(law):
    rng = np.random.default_rng(3)
    for _ in range(30):
        b = random_field(rng)
        p = law.plan(rng.normal(size=3) * 0.5, b)
        t_r = float(rng.uniform(0.0, 1e4))
        for i, w in enumerate(p.windows(t_r)):
            if p.signs[i] == 0.0 or p.on_times_s[i] == 0.0:
                assert w is None
            else:
                assert w == (t_r + DELAY, t_r + DELAY + p.on_times_s[i])
                mid = 0.5 * (w[0] + w[1])
                assert p.dipole_at(mid, t_r)[i] == p.signs[i] * L_MAX
        for t in rng.uniform(t_r - 5, t_r + 40, 20):
            assert np.all(np.abs(p.dipole_at(t, t_r)) <= L_MAX)


def test_invalid_and_zero_inputs(law):
    b = np.array([1e-5, 2e-5, 3e-5])
    for h, field in [
        ([1.0, 0.0, 0.0], [0.0, 0.0, 0.0]),
        ([1.0, 0.0, 0.0], [np.nan, 0.0, 0.0]),
        ([1.0, 0.0, 0.0], [np.inf, 0.0, 0.0]),
        ([np.nan, 0.0, 0.0], b),
        ([0.0, -np.inf, 0.0], b),
    ]:
        p = law.plan(h, field)
        assert p.invalid_input and p.scale == 0.0 and not p.use_thrusters
        np.testing.assert_array_equal(p.on_times_s, np.zeros(3))
        assert p.windows(0.0) == [None, None, None]
    p = law.plan(np.zeros(3), b)
    assert not p.invalid_input and not p.scaled and p.kappa == 0.0 and not p.use_thrusters
    np.testing.assert_array_equal(p.on_times_s, np.zeros(3))
    np.testing.assert_array_equal(p.expected_torque_impulse_nms, np.zeros(3))


def test_as_dict_and_attributes_agree(law):
    p = law.plan([0.3, -0.2, 0.1], [2e-5, -1e-5, 3e-5])
    d = p.as_dict()
    assert set(d) == {
        "kappa",
        "torque_impulse_nms",
        "torque_impulse_mag_nms",
        "torque_impulse_thr_nms",
        "use_thrusters",
        "dipole_impulse_am2s",
        "signs",
        "on_times_s",
        "scale",
        "expected_torque_impulse_nms",
        "invalid_input",
        "scaled",
    }
    for k, v in d.items():
        np.testing.assert_array_equal(v, getattr(p, k))
    assert "UnloadingPlan(" in repr(p)
    assert (law.dipole_max_am2, law.period_s, law.delay_s) == (L_MAX, T_U, DELAY)
    assert gnc.MagneticUnloading.KAPPA_THRUSTER_THRESHOLD == 0.5
    assert gnc.MagneticUnloading(10.0, 4.0).delay_s == 0.0
    assert "MagneticUnloading(" in repr(law)


def test_value_errors_name_the_argument(law):
    with pytest.raises(ValueError, match="dipole_max_am2"):
        gnc.MagneticUnloading(0.0, T_U)
    with pytest.raises(ValueError, match="dipole_max_am2"):
        gnc.MagneticUnloading(float("nan"), T_U)
    with pytest.raises(ValueError, match="period_s"):
        gnc.MagneticUnloading(L_MAX, -1.0)
    with pytest.raises(ValueError, match="delay_s"):
        gnc.MagneticUnloading(L_MAX, T_U, delay_s=T_U)
    with pytest.raises(ValueError, match="delay_s"):
        gnc.MagneticUnloading(L_MAX, T_U, delay_s=-0.1)
    with pytest.raises(ValueError, match="h_excess_body_nms.*\\(3,\\)"):
        law.plan(np.zeros(4), [0.0, 0.0, 3e-5])
    with pytest.raises(ValueError, match="b_body_t"):
        law.plan(np.zeros(3), [[0.0, 0.0, 3e-5]])
    with pytest.raises(ValueError, match="b_body_t"):
        law.plan(np.zeros(3), "north")


# ---------------------------------------------------------------- EO unloading run


@pytest.fixture(scope="module")
def unloading_run(tmp_path_factory):
    sc = gnc.load_scenario(SCENARIOS / "eo_unloading.toml")
    sc["simulation"]["duration_s"] = 1100.0  # unloading from 820 s: ~9 periods
    out = tmp_path_factory.mktemp("unloading")
    return gnc.run(sc, out_dir=out), out


def test_unloading_run_topic_and_plot(unloading_run, tmp_path):
    pytest.importorskip("mcap")
    pytest.importorskip("matplotlib")
    from gnc.plot import dipole_series, plot_dipole, plot_thrusters

    res, out = unloading_run
    mcap_path = out / "run.mcap"
    topics = gnc.read_mcap(mcap_path)
    assert "/magnetic/state" in topics and "/thrusters/state" not in topics
    png = plot_dipole(mcap_path, tmp_path / "fig" / "dipole.png")
    data = Path(png).read_bytes()
    assert data[:8] == PNG_MAGIC and len(data) > 10_000
    assert Path(plot_dipole(topics, tmp_path / "d2.png")).read_bytes()[:8] == PNG_MAGIC

    s = dipole_series(topics)
    t, dip, b, torque = s["t_s"], s["dipole_body_am2"], s["b_body_t"], s["torque_body_nm"]
    assert dip.shape == b.shape == torque.shape == (len(t), 3)
    # |l_i| ≤ l^m, nothing before the start at 820 s
    assert np.all(np.abs(dip) <= L_MAX + 1e-12)
    assert np.all(dip[t < 820.0] == 0.0)
    # the logged torque is the physical law M^m = L^m × B (SPEC §4 Reading)
    np.testing.assert_allclose(torque, np.cross(dip, b), atol=1e-12)
    # one plan per period T_u^m from 820 s
    tp = s["plan_t_s"]
    assert len(tp) >= 8 and tp[0] == 820.0
    np.testing.assert_allclose(np.diff(tp), T_U, atol=1e-9)
    assert np.all(np.abs(s["plan_kappa"]) <= 1.0)
    hn = np.linalg.norm(s["plan_h_body_nms"], axis=1)
    assert abs(hn[0] - np.linalg.norm([2.5, 0.4, 0.8])) < 0.1 * hn[0]
    assert np.all(np.diff(hn[:6]) < 0.0)  # the cluster momentum goes down
    # each axis is on for ≈ its planned on-time (log step 1 s) within its period
    step = float(np.median(np.diff(t)))
    for k, tr in enumerate(tp[:-1]):
        in_period = (t >= tr) & (t < tr + T_U)
        on_s = np.count_nonzero(dip[in_period] != 0.0, axis=0) * step
        np.testing.assert_allclose(on_s, s["plan_on_times_s"][k], atol=1.5 * step)

    with pytest.raises(ValueError, match="/thrusters/state"):
        plot_thrusters(mcap_path, tmp_path / "none.png")
    with pytest.raises(ValueError, match="/magnetic/state"):
        dipole_series({"/truth/state": {}})
