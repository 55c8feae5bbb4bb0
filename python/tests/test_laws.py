"""The error filter, the digital attitude law and the executive (SPEC §5)."""

import math

import numpy as np
import pytest

import gnc

J = np.diag([1200.0, 1000.0, 800.0])
EO = dict(t_u_s=0.25, tau1_s=7.9, tau2_s=0.79, k_per_s2=0.0506, inertia_kg_m2=J)


# ---------------------------------------------------------------- filter


@pytest.mark.parametrize("t_q, t_f", [(0.125, 0.4), (0.125, 0.25), (0.5, 3.0)])
def test_filter_step_response_is_one_minus_pole_power(t_q, t_f):
    f = gnc.ErrorFilter(t_q, t_f)
    pole = math.exp(-t_q / t_f)
    assert f.b1 == pytest.approx(-pole, rel=1e-15)
    u = np.array([1.0, -2.0, 0.5])
    for s in range(60):
        y = f.step(u)
        np.testing.assert_allclose(y, u * (1.0 - pole ** (s + 1)), atol=1e-14)
    assert f.state.shape == (3,)


def test_filter_without_time_constant_passes_through_and_prime_removes_transient():
    f = gnc.ErrorFilter(0.125, 0.0)
    assert f.b1 == 0.0
    np.testing.assert_array_equal(f.step([3.0, 2.0, 1.0]), [3.0, 2.0, 1.0])
    g = gnc.ErrorFilter(0.125, 0.5)
    e = np.array([1e-3, -2e-3, 4e-4])
    g.prime(e)
    b1 = g.b1
    np.testing.assert_allclose(g.state, b1 * e / (1 + b1), atol=1e-18)
    for _ in range(5):
        np.testing.assert_allclose(g.step(e), e, atol=1e-17)


def test_filter_bad_parameters_and_inputs():
    with pytest.raises(ValueError, match="`t_q_s`"):
        gnc.ErrorFilter(0.0, 1.0)
    with pytest.raises(ValueError, match="`t_f_s`.*>= 0"):
        gnc.ErrorFilter(0.1, -1.0)
    with pytest.raises(ValueError, match="`t_f_s`"):
        gnc.ErrorFilter(0.1, math.nan)
    f = gnc.ErrorFilter(0.125, 0.5)
    f.step([1, 1, 1])
    before = f.state.copy()
    with pytest.raises(ValueError, match=r"argument `e`.*\(3,\)"):
        f.step([math.nan, 0, 0])
    with pytest.raises(ValueError, match=r"argument `e`.*\(3,\)"):
        f.step([1, 2, 3, 4])
    np.testing.assert_array_equal(f.state, before)


# ---------------------------------------------------------------- law


def test_law_coefficients_are_the_tustin_image_of_the_lead_network():
    t_u = 0.25
    tau1 = np.array([3.0, 7.9, 1.0])
    tau2 = np.array([0.5, 0.79, 0.2])
    law = gnc.AttitudeLaw(t_u, tau1, tau2, [0.1, 0.2, 0.3], J)
    co = law.coefficients()
    assert set(co) == {"a", "b", "p", "c"}
    for key in co:
        assert co[key].shape == (3,)
    d = 2.0 / t_u
    np.testing.assert_allclose(co["a"], (d * tau1 - 1) / (d * tau1 + 1), atol=1e-15)
    np.testing.assert_allclose(co["b"], (d * tau2 - 1) / (d * tau2 + 1), atol=1e-15)
    # Tustin s = d (z − 1)/(z + 1) in (1 + τ1 s)/(1 + τ2 s), at test points z.
    for z in (1.7, -0.3, 0.5 + 0.8j):
        s = d * (z - 1) / (z + 1)
        analog = (1 + tau1 * s) / (1 + tau2 * s)
        digital = co["p"] + co["c"] / (z - co["b"])
        np.testing.assert_allclose(digital, analog, rtol=1e-12)
    # Unit DC gain of the network at z = 1.
    np.testing.assert_allclose(co["p"] + co["c"] / (1 - co["b"]), 1.0, rtol=1e-12)


def test_law_dc_gain_from_eps_to_m_tilde_is_k():
    k = np.array([0.0506, 0.1, 0.02])
    law = gnc.AttitudeLaw(0.25, 7.9, 0.79, k, J)
    eps = np.array([1e-3, -2e-3, 5e-4])
    for _ in range(3000):
        m_tilde, _torque = law.step(eps, [0, 0, 0])
    np.testing.assert_allclose(m_tilde, k * eps, rtol=1e-12)
    # With ω = 0 and no guidance motion the torque is J m̃.
    _, torque = law.step(eps, [0, 0, 0])
    np.testing.assert_allclose(torque, J @ (k * eps), rtol=1e-12)
    co = law.coefficients()
    np.testing.assert_allclose(law.state, co["c"] * eps / (1 - co["b"]), rtol=1e-10)
    law.reset()
    np.testing.assert_array_equal(law.state, [0, 0, 0])


def test_law_first_step_is_direct_gain_and_state_update():
    law = gnc.AttitudeLaw(**EO)
    co = law.coefficients()
    eps = np.array([2e-4, 1e-4, -3e-4])
    m1, _ = law.step(eps, [0, 0, 0])
    np.testing.assert_allclose(m1, 0.0506 * co["p"] * eps, rtol=1e-14)
    np.testing.assert_allclose(law.state, co["c"] * eps, rtol=1e-14)
    m2, _ = law.step(eps, [0, 0, 0])
    np.testing.assert_allclose(m2, 0.0506 * (co["c"] * eps + co["p"] * eps), rtol=1e-14)


def test_law_gyroscopic_and_guidance_feedforward():
    law = gnc.AttitudeLaw(**EO)
    omega = np.array([0.01, -0.02, 0.005])
    h = np.array([2.5, 0.4, 0.8])
    _, torque = law.step([0, 0, 0], omega, h)
    np.testing.assert_allclose(torque, np.cross(omega, J @ omega + h), rtol=1e-14)
    # Guidance terms: J (C_e ω̇ᵖ + (C_e ωᵖ) × ω).
    c_e = gnc.dcm_from_quat(gnc.quat_normalize([0.9, 0.1, 0.2, -0.3]))
    wp = np.array([0.0, 0.0, 1.1e-3])
    wdp = np.array([1e-6, -2e-6, 3e-7])
    law.reset()
    _, torque = law.step([0, 0, 0], omega, h, c_e, wp, wdp)
    expected = np.cross(omega, J @ omega + h) + J @ (c_e @ wdp + np.cross(c_e @ wp, omega))
    np.testing.assert_allclose(torque, expected, rtol=1e-13)


def test_law_bad_parameters_name_the_field():
    with pytest.raises(ValueError, match=r"`tau2_s\[1\]`"):
        gnc.AttitudeLaw(0.25, 7.9, [0.79, -1.0, 0.79], 0.05, J)
    with pytest.raises(ValueError, match=r"`k_per_s2\[2\]`"):
        gnc.AttitudeLaw(0.25, 7.9, 0.79, [0.05, 0.05, 0.0], J)
    with pytest.raises(ValueError, match="`t_u_s`"):
        gnc.AttitudeLaw(math.nan, 7.9, 0.79, 0.05, J)
    asym = J.copy()
    asym[0, 1] = 5.0
    with pytest.raises(ValueError, match="`inertia_kg_m2`.*symmetric"):
        gnc.AttitudeLaw(0.25, 7.9, 0.79, 0.05, asym)
    with pytest.raises(ValueError, match="`inertia_kg_m2`.*positive definite"):
        gnc.AttitudeLaw(0.25, 7.9, 0.79, 0.05, np.diag([1200.0, 1000.0, -800.0]))
    with pytest.raises(ValueError, match=r"argument `inertia_kg_m2`.*\(3, 3\).*got shape \(3,\)"):
        gnc.AttitudeLaw(0.25, 7.9, 0.79, 0.05, [1200.0, 1000.0, 800.0])
    with pytest.raises(ValueError, match=r"argument `tau1_s`.*\(3,\)"):
        gnc.AttitudeLaw(0.25, [7.9, 7.9], 0.79, 0.05, J)
    law = gnc.AttitudeLaw(**EO)
    with pytest.raises(ValueError, match=r"argument `c_e`.*\(3, 3\)"):
        law.step([0, 0, 0], [0, 0, 0], [0, 0, 0], np.eye(2))
    with pytest.raises(ValueError, match=r"argument `eps_f_rad`.*\(3,\)"):
        law.step([0, 0, math.inf], [0, 0, 0])


# ---------------------------------------------------------------- executive

R = np.array([6.978e6, 0.0, 0.0])
V = np.array([0.0, 7.557e3 * math.cos(math.radians(97.8)), 7.557e3 * math.sin(math.radians(97.8))])


def make_fsw(**kw):
    args = dict(
        t_q_s=0.125,
        t_f_s=0.25,
        t_u_s=0.25,
        tau1_s=7.9,
        tau2_s=0.79,
        k_per_s2=0.0506,
        inertia_kg_m2=J,
        max_torque_nm=20.0,
    )
    args.update(kw)
    return gnc.Fsw(**args)


def test_fsw_control_frames_and_wiring_match_the_standalone_law():
    fsw = make_fsw()
    assert fsw.frames_per_control == 2
    orb = gnc.orbital_frame(R, V)
    offset = gnc.quat_exp_rotation([1e-3, -2e-3, 5e-4])
    q = gnc.quat_mul(orb["q_orb_eci"], offset)
    omega = gnc.dcm_from_quat(offset) @ orb["omega_orb_rad_s"] + [1e-5, 0, -2e-5]
    h = np.array([0.1, -0.2, 0.05])
    out = fsw.step(0.0, q, omega, R, V, h)
    expected_keys = {
        "torque_cmd_body_nm", "frame", "t_s", "control_frame", "q_target_eci", "q_err",
        "delta_phi_rad",
        "delta_omega_rad_s", "eps_f_rad", "m_tilde_rad_s2", "torque_required_body_nm",
        "torque_expected_body_nm", "status",
    }
    assert set(out) == expected_keys
    assert out["frame"] == 0 and out["control_frame"] is True and out["status"] == 0
    # Identity target: the guidance target is the orbital frame itself.
    np.testing.assert_allclose(out["q_target_eci"], orb["q_orb_eci"], atol=1e-15)
    # First frame: the filter is primed, so ε^f = −δφ exactly.
    np.testing.assert_allclose(out["eps_f_rad"], -out["delta_phi_rad"], atol=1e-18)
    err = gnc.attitude_error(q, omega, orb["q_orb_eci"], orb["omega_orb_rad_s"])
    np.testing.assert_allclose(out["delta_phi_rad"], err["delta_phi_rad"], atol=1e-15)
    # The same numbers through the standalone law give the same torque.
    law = gnc.AttitudeLaw(**EO)
    m_tilde, torque = law.step(
        out["eps_f_rad"], omega, h, err["c_e"], orb["omega_orb_rad_s"], orb["omega_dot_orb_rad_s2"]
    )
    np.testing.assert_allclose(out["m_tilde_rad_s2"], m_tilde, rtol=1e-12)
    np.testing.assert_allclose(out["torque_required_body_nm"], torque, rtol=1e-12)
    np.testing.assert_allclose(out["torque_cmd_body_nm"], torque, rtol=1e-12)
    # Frame 1 is not a control frame: the command is held.
    out1 = fsw.step(0.125, q, omega, R, V, h)
    assert out1["frame"] == 1 and out1["control_frame"] is False
    np.testing.assert_array_equal(out1["torque_cmd_body_nm"], out["torque_cmd_body_nm"])


def test_fsw_saturates_and_flags_invalid_inputs():
    fsw = make_fsw(max_torque_nm=0.01)
    orb = gnc.orbital_frame(R, V)
    q = gnc.quat_mul(orb["q_orb_eci"], gnc.quat_exp_rotation([0.2, 0, 0]))
    out = fsw.step(0.0, q, orb["omega_orb_rad_s"], R, V)
    assert out["status"] & gnc.STATUS_ACTUATOR_LIMITED
    assert np.max(np.abs(out["torque_cmd_body_nm"])) == pytest.approx(0.01)

    fsw = make_fsw()
    out = fsw.step(0.0, [math.nan, 0, 0, 1], [0, 0, 0], R, V)  # NaN passes to the FSW
    assert out["status"] & gnc.STATUS_ATTITUDE_INVALID
    assert out["status"] & gnc.STATUS_SAFE_COMMAND
    np.testing.assert_array_equal(out["torque_cmd_body_nm"], [0, 0, 0])
    fsw.step(0.125, [1, 0, 0, 0], [0, 0, 0], R, V)
    out = fsw.step(0.25, [1, 0, 0, 0], [0, 0, 0], R, R * 1e-3)  # r ∥ v
    assert out["status"] & gnc.STATUS_NAVIGATION_INVALID
    assert out["q_target_eci"] is None
    with pytest.raises(ValueError, match=r"argument `r_eci_m`.*\(3,\)"):
        fsw.step(0.375, [1, 0, 0, 0], [0, 0, 0], [1.0, 2.0], V)


def test_fsw_holds_the_target_attitude_offset():
    target_deg = np.array([5.0, -3.0, 10.0])
    fsw = make_fsw(target_euler312_deg=target_deg)
    orb = gnc.orbital_frame(R, V)
    q = gnc.quat_mul(orb["q_orb_eci"], gnc.quat_from_euler312(np.radians(target_deg)))
    out = fsw.step(0.0, q, [0, 0, 0], R, V)
    np.testing.assert_allclose(out["delta_phi_rad"], [0, 0, 0], atol=1e-12)
    np.testing.assert_allclose(out["q_target_eci"], q, atol=1e-15)


def test_fsw_bad_parameters_name_the_field():
    with pytest.raises(ValueError, match=r"`law\.t_u_s`.*multiple"):
        make_fsw(t_u_s=0.3)
    with pytest.raises(ValueError, match="`t_q_s`"):
        make_fsw(t_q_s=-0.125)
    with pytest.raises(ValueError, match="`max_torque_nm`"):
        make_fsw(max_torque_nm=0.0)
    with pytest.raises(ValueError, match=r"`tau1_s\[0\]`"):
        make_fsw(tau1_s=[-1.0, 7.9, 7.9])
    with pytest.raises(ValueError, match=r"argument `target_euler312_deg`.*\(3,\)"):
        make_fsw(target_euler312_deg=[1.0, 2.0])
    assert make_fsw(max_torque_nm=math.inf).frames_per_control == 2
