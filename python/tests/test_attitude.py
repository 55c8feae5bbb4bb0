"""Attitude kinematics of gnc._gnc against closed forms written here by hand (SPEC §1)."""

import math

import numpy as np
import pytest

import gnc

H = math.sqrt(0.5)
RNG_SEED = 20240601


def cx(a):
    """Passive elementary rotation about x (inertial → body components)."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, s], [0, -s, c]], dtype=float)


def cy(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]], dtype=float)


def cz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]], dtype=float)


def hamilton(a, b):
    """Hamilton product written out component by component (scalar first)."""
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return np.array(
        [
            a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
        ]
    )


def axis_quat(axis, angle):
    e = np.asarray(axis, dtype=float)
    e = e / np.linalg.norm(e)
    return np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * e])


def random_quats(n, rng):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def same_rotation(q1, q2, tol=1e-12):
    """q and −q are the same attitude."""
    q1, q2 = np.asarray(q1), np.asarray(q2)
    return min(np.max(np.abs(q1 - q2)), np.max(np.abs(q1 + q2))) < tol


# ---------------------------------------------------------------- closed forms


def test_z_then_x_quarter_turns_give_half_ones():
    qz = [H, 0, 0, H]
    qx = [H, H, 0, 0]
    np.testing.assert_allclose(gnc.quat_mul(qz, qx), [0.5, 0.5, 0.5, 0.5], atol=1e-15)


def test_product_matches_hand_written_hamilton_on_random_samples():
    rng = np.random.default_rng(RNG_SEED)
    for a, b in zip(random_quats(50, rng), random_quats(50, rng)):
        np.testing.assert_allclose(gnc.quat_mul(a, b), hamilton(a, b), atol=1e-15)


def test_accepts_lists_tuples_and_integer_arrays():
    np.testing.assert_array_equal(gnc.quat_conj((1, 2, 3, 4)), [1.0, -2.0, -3.0, -4.0])
    out = gnc.quat_conj(np.array([1, 2, 3, 4], dtype=np.int32))
    assert out.dtype == np.float64 and out.shape == (4,)
    # Non-contiguous views are read in logical order.
    m = np.arange(8.0).reshape(4, 2)
    np.testing.assert_array_equal(gnc.quat_conj(m[:, 1]), [1.0, -3.0, -5.0, -7.0])


def test_dcm_of_z_rotation_is_the_passive_elementary_matrix():
    a = math.radians(30.0)
    c = gnc.dcm_from_quat([math.cos(a / 2), 0, 0, math.sin(a / 2)])
    expected = np.array(
        [
            [math.cos(a), math.sin(a), 0.0],
            [-math.sin(a), math.cos(a), 0.0],
            [0.0, 0.0, 1.0],
        ]
    )
    np.testing.assert_allclose(c, expected, atol=1e-15)
    # Inertial x seen in body axes after a +30° body rotation about z.
    np.testing.assert_allclose(c @ [1, 0, 0], [math.cos(a), -math.sin(a), 0], atol=1e-15)


def test_dcm_of_product_is_product_of_passive_dcms():
    rng = np.random.default_rng(RNG_SEED + 1)
    for a, b in zip(random_quats(20, rng), random_quats(20, rng)):
        c_ab = gnc.dcm_from_quat(gnc.quat_mul(a, b))
        np.testing.assert_allclose(c_ab, gnc.dcm_from_quat(b) @ gnc.dcm_from_quat(a), atol=1e-14)


def test_quat_from_dcm_inverts_dcm_from_quat():
    rng = np.random.default_rng(RNG_SEED + 2)
    for q in random_quats(100, rng):
        back = gnc.quat_from_dcm(gnc.dcm_from_quat(q))
        assert back[0] >= 0.0
        assert same_rotation(back, q, 1e-12)
    # A matrix built by hand: 90° about x.
    np.testing.assert_allclose(gnc.quat_from_dcm(cx(math.pi / 2)), [H, H, 0, 0], atol=1e-15)


def test_quat_from_dcm_rejects_non_rotations():
    with pytest.raises(ValueError, match=r"`c`.*\(3, 3\)"):
        gnc.quat_from_dcm(2.0 * np.eye(3))
    with pytest.raises(ValueError, match=r"`c`"):
        gnc.quat_from_dcm(np.diag([1.0, 1.0, -1.0]))  # a reflection
    with pytest.raises(ValueError, match=r"argument `c`.*shape \(3, 3\).*got shape \(9,\)"):
        gnc.quat_from_dcm(np.eye(3).ravel())


def test_normalize():
    np.testing.assert_allclose(gnc.quat_normalize([0, 3, 0, 4]), [0, 0.6, 0, 0.8], atol=1e-16)
    for bad in ([0, 0, 0, 0], [1e-300, 0, 0, 0], [math.nan, 0, 0, 1], [math.inf, 0, 0, 1]):
        with pytest.raises(ValueError, match="`q`"):
            gnc.quat_normalize(bad)


def test_propagation_is_exact_for_constant_rate():
    q = gnc.quat_propagate([1, 0, 0, 0], [0, 0.3, 0], 7.0)
    a = 0.5 * 0.3 * 7.0
    np.testing.assert_allclose(q, [math.cos(a), 0, math.sin(a), 0], atol=1e-14)
    # Backwards undoes forwards.
    q0 = gnc.quat_normalize([0.3, -0.2, 0.9, 0.1])
    w = [0.01, -0.02, 0.03]
    np.testing.assert_allclose(
        gnc.quat_propagate(gnc.quat_propagate(q0, w, 5.0), w, -5.0), q0, atol=1e-14
    )
    with pytest.raises(ValueError, match="dt_s"):
        gnc.quat_propagate(q0, w, math.nan)


def test_quat_rate_is_the_derivative_of_the_propagation():
    rng = np.random.default_rng(RNG_SEED + 3)
    h = 1e-5
    for q in random_quats(10, rng):
        w = rng.normal(scale=0.1, size=3)
        fd = (gnc.quat_propagate(q, w, h) - gnc.quat_propagate(q, w, -h)) / (2 * h)
        np.testing.assert_allclose(gnc.quat_rate(q, w), fd, atol=1e-10)
        np.testing.assert_allclose(gnc.quat_rate(q, w), 0.5 * hamilton(q, [0, *w]), atol=1e-16)


def test_exp_rotation_and_skew():
    np.testing.assert_allclose(
        gnc.quat_exp_rotation([0, 0, math.pi / 2]), [H, 0, 0, H], atol=1e-15
    )
    np.testing.assert_array_equal(gnc.quat_exp_rotation([0, 0, 0]), [1, 0, 0, 0])
    a, b = np.array([1.0, -2.0, 3.0]), np.array([0.5, 4.0, -1.0])
    np.testing.assert_allclose(gnc.skew(a) @ b, np.cross(a, b), atol=1e-15)


# ---------------------------------------------------------------- 3-1-2 angles


def test_euler312_matches_product_of_elementary_matrices():
    ang = np.array([0.3, -1.1, 2.0])  # roll φ1 (x), yaw φ2 (y), pitch φ3 (z)
    c = gnc.dcm_from_quat(gnc.quat_from_euler312(ang))
    np.testing.assert_allclose(c, cy(ang[1]) @ cx(ang[0]) @ cz(ang[2]), atol=1e-14)


def test_single_axis_angles_land_on_their_axis():
    a = 0.25
    np.testing.assert_allclose(gnc.euler312_from_quat(axis_quat([1, 0, 0], a)), [a, 0, 0], atol=1e-15)
    np.testing.assert_allclose(gnc.euler312_from_quat(axis_quat([0, 1, 0], a)), [0, a, 0], atol=1e-15)
    np.testing.assert_allclose(gnc.euler312_from_quat(axis_quat([0, 0, 1], a)), [0, 0, a], atol=1e-15)


def test_quat_euler312_round_trips_on_random_samples():
    rng = np.random.default_rng(RNG_SEED + 4)
    for q in random_quats(200, rng):
        ang = gnc.euler312_from_quat(q)
        assert -math.pi / 2 <= ang[0] <= math.pi / 2
        assert same_rotation(gnc.quat_from_euler312(ang), q, 1e-12)
    for _ in range(200):
        ang = np.array(
            [rng.uniform(-1.5, 1.5), rng.uniform(-3.1, 3.1), rng.uniform(-3.1, 3.1)]
        )
        np.testing.assert_allclose(
            gnc.euler312_from_quat(gnc.quat_from_euler312(ang)), ang, atol=1e-11
        )


# ---------------------------------------------------------------- MRP


def test_mrp_of_axis_rotation_is_tan_quarter_angle():
    phi = 1.2
    np.testing.assert_allclose(
        gnc.mrp_from_quat(axis_quat([0, 0, 1], phi)), [0, 0, math.tan(phi / 4)], atol=1e-15
    )
    # −q is the same attitude: the short way is taken, |σ| ≤ 1.
    np.testing.assert_allclose(
        gnc.mrp_from_quat(-axis_quat([0, 0, 1], phi)), [0, 0, math.tan(phi / 4)], atol=1e-15
    )


def test_shadow_of_270_degrees_is_minus_90_degrees():
    s = [math.tan(math.radians(67.5)), 0, 0]
    expected = [-math.tan(math.radians(22.5)), 0, 0]
    np.testing.assert_allclose(gnc.mrp_shadow(s), expected, atol=1e-14)
    np.testing.assert_allclose(gnc.mrp_switch(s), expected, atol=1e-14)
    small = [0.1, 0.2, -0.3]
    np.testing.assert_array_equal(gnc.mrp_switch(small), small)
    np.testing.assert_array_equal(gnc.mrp_shadow([0, 0, 0]), [0, 0, 0])
    # Shadow and original are the same attitude.
    big = np.array([1.5, -0.4, 0.7])
    assert same_rotation(gnc.quat_from_mrp(big), gnc.quat_from_mrp(gnc.mrp_shadow(big)), 1e-14)


def test_quat_mrp_round_trips_on_random_samples():
    rng = np.random.default_rng(RNG_SEED + 5)
    for q in random_quats(200, rng):
        s = gnc.mrp_from_quat(q)
        assert np.linalg.norm(s) <= 1.0 + 1e-15
        assert same_rotation(gnc.quat_from_mrp(s), q, 1e-12)
        # quat → euler312 → quat → MRP gives the same σ.
        q2 = gnc.quat_from_euler312(gnc.euler312_from_quat(q))
        np.testing.assert_allclose(gnc.mrp_from_quat(q2), s, atol=1e-11)


def test_mrp_rate_matches_finite_difference_of_quaternion_propagation():
    rng = np.random.default_rng(RNG_SEED + 6)
    h = 1e-5
    for q in random_quats(30, rng):
        s = gnc.mrp_from_quat(q)
        if np.linalg.norm(s) > 0.9:  # stay away from the switching surface
            continue
        w = rng.normal(scale=0.2, size=3)
        s_plus = gnc.mrp_from_quat(gnc.quat_propagate(q, w, h))
        s_minus = gnc.mrp_from_quat(gnc.quat_propagate(q, w, -h))
        np.testing.assert_allclose(gnc.mrp_rate(s, w), (s_plus - s_minus) / (2 * h), atol=1e-9)


# ---------------------------------------------------------------- error and frames


def test_small_rotation_error_is_the_rotation_vector():
    p = gnc.quat_normalize([0.9, 0.1, -0.3, 0.2])
    d = [math.cos(5e-4), 0, math.sin(5e-4), 0]
    err = gnc.attitude_error(gnc.quat_mul(p, d), [0, 0, 0], p, [0, 0, 0])
    assert set(err) == {"q_err", "delta_phi_rad", "c_e", "delta_omega_rad_s"}
    np.testing.assert_allclose(err["delta_phi_rad"], [0, math.sin(1e-3), 0], atol=1e-15)
    np.testing.assert_allclose(err["q_err"], d, atol=1e-15)
    np.testing.assert_allclose(err["c_e"], cy(1e-3), atol=1e-15)


def test_rate_error_vanishes_when_the_body_follows_guidance():
    p = [0.5, 0.5, -0.5, 0.5]
    d = [0.8, 0.0, 0.6, 0.0]
    omega_p = np.array([0.01, -0.02, 0.03])
    omega_b = gnc.dcm_from_quat(d) @ omega_p
    err = gnc.attitude_error(gnc.quat_mul(p, d), omega_b, p, omega_p)
    np.testing.assert_allclose(err["delta_omega_rad_s"], [0, 0, 0], atol=1e-15)


def test_orbital_frame_of_equatorial_orbit_is_inertial():
    f = gnc.orbital_frame([7.0e6, 0, 0], [0, 7.5e3, 0])
    np.testing.assert_allclose(f["q_orb_eci"], [1, 0, 0, 0], atol=1e-15)
    np.testing.assert_allclose(f["omega_orb_rad_s"], [0, 0, 7.5e3 / 7.0e6], atol=1e-18)
    np.testing.assert_allclose(f["omega_dot_orb_rad_s2"], [0, 0, 0], atol=1e-20)


def test_orbital_frame_axes_on_an_inclined_orbit():
    r = np.array([6.0e6, 2.0e6, 1.5e6])
    v = np.array([-1.0e3, 5.0e3, 5.0e3])
    c = gnc.dcm_from_quat(gnc.orbital_frame(r, v, [0, 0, 0])["q_orb_eci"])
    np.testing.assert_allclose(c @ r, [np.linalg.norm(r), 0, 0], rtol=1e-13, atol=1e-13 * np.linalg.norm(r))
    hvec = np.cross(r, v)
    np.testing.assert_allclose(
        c @ hvec, [0, 0, np.linalg.norm(hvec)], rtol=1e-13, atol=1e-13 * np.linalg.norm(hvec)
    )
    assert (c @ v)[1] > 0  # o2 is the along-track axis


def test_orbital_frame_undefined_raises():
    r = [7.0e6, 0, 0]
    with pytest.raises(ValueError, match="undefined"):
        gnc.orbital_frame(r, [7.0, 0, 0])  # r ∥ v
    with pytest.raises(ValueError, match="undefined"):
        gnc.orbital_frame([0, 0, 0], [0, 1, 0])
    with pytest.raises(ValueError, match=r"argument `a_eci_m_s2`.*\(3,\)"):
        gnc.orbital_frame(r, [0, 7.5e3, 0], [0, 0])


# ---------------------------------------------------------------- misuse


@pytest.mark.parametrize(
    "call, arg, shape",
    [
        (lambda: gnc.quat_mul([1, 0, 0], [1, 0, 0, 0]), "a", "(4,)"),
        (lambda: gnc.quat_mul([1, 0, 0, 0], [[1, 0, 0, 0]]), "b", "(4,)"),
        (lambda: gnc.quat_rate([1, 0, 0, 0], [1, 2]), "omega_body_rad_s", "(3,)"),
        (lambda: gnc.quat_propagate([1, 0, 0, 0], np.zeros((3, 1)), 1.0), "omega_body_rad_s", "(3,)"),
        (lambda: gnc.dcm_from_quat(1.0), "q", "(4,)"),
        (lambda: gnc.quat_from_euler312([0.1, 0.2]), "angles_rad", "(3,)"),
        (lambda: gnc.mrp_rate([0, 0, 0], [0, 0, 0, 0]), "omega_body_rad_s", "(3,)"),
        (lambda: gnc.quat_from_mrp("abc"), "sigma", "(3,)"),
        (lambda: gnc.attitude_error([1, 0, 0, 0], [0, 0, 0], [1, 0, 0], [0, 0, 0]), "q_target_eci", "(4,)"),
        (lambda: gnc.orbital_frame([7e6, 0], [0, 7e3, 0]), "r_eci_m", "(3,)"),
        (lambda: gnc.euler312_from_quat([math.nan, 0, 0, 1]), "q", "(4,)"),
        (lambda: gnc.mrp_from_quat([1, 0, math.inf, 0]), "q", "(4,)"),
    ],
)
def test_bad_shapes_and_values_raise_value_error_naming_the_argument(call, arg, shape):
    with pytest.raises(ValueError) as info:
        call()
    msg = str(info.value)
    assert f"`{arg}`" in msg
    assert shape in msg
