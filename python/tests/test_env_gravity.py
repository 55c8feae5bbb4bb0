"""gnc.env.gravity_acceleration_itrf — spherical-harmonic Earth gravity (SPEC §7).

Reference numbers: closed forms (point mass; J2, Vallado 4th ed. eq. 8-30) and the
60-digit independent evaluation checked in at crates/sim/tests/data/gravity_mpmath.json
(tools/reference/gravity_mpmath.py)."""
import json
import pathlib

import numpy as np
import pytest

from gnc import env

MU = 3.986004415e14
RE = 6378136.3
# EGM96 C̄20 (NGA egm96_to360.ascii), J2 = −√5 C̄20
J2 = -np.sqrt(5.0) * -0.484165371736e-03
REF = pathlib.Path(__file__).resolve().parents[2] / "crates/sim/tests/data/gravity_mpmath.json"


def central(r):
    r = np.asarray(r, float)
    return -MU * r / np.linalg.norm(r) ** 3


def j2_closed_form(r):
    x, y, z = r
    rn = np.linalg.norm(r)
    k = -1.5 * J2 * MU * RE**2 / rn**5
    q = 5.0 * z * z / rn**2
    return k * np.array([x * (1 - q), y * (1 - q), z * (3 - q)])


def test_point_mass_and_j2_closed_forms():
    r = np.array([4.1e6, -3.3e6, 4.4e6])
    a0 = env.gravity_acceleration_itrf(r, degree=0)
    np.testing.assert_allclose(a0, central(r), rtol=1e-15, atol=0)
    a2 = env.gravity_acceleration_itrf(r, degree=2, order=0)
    pert = a2 - central(r)
    assert np.linalg.norm(pert - j2_closed_form(r)) <= 1e-12 * np.linalg.norm(pert)
    assert a2.shape == (3,) and a2.dtype == np.float64


def test_matches_the_independent_reference_at_8x8_and_36x36():
    doc = json.loads(REF.read_text())
    pos = np.array(doc["positions_itrf_m"])
    assert len(pos) >= 100
    for case in doc["cases"]:
        if (case["degree"], case["order"]) not in ((8, 8), (36, 36)):
            continue
        ref = np.array(case["pert_acc_m_s2"])
        for r, p in zip(pos, ref):
            a = env.gravity_acceleration_itrf(r, degree=case["degree"], order=case["order"])
            # perturbation by subtraction here: 1e-12 relative plus 4 ulp of |a|
            err = np.linalg.norm(a - central(r) - p)
            tol = 1e-12 * np.linalg.norm(p) + 4 * np.finfo(float).eps * np.linalg.norm(a)
            assert err <= tol, (r, a, p)


def test_defaults_poles_and_models():
    r = [7.0e6, 1.0e5, -2.0e5]
    np.testing.assert_array_equal(env.gravity_acceleration_itrf(r),
                                  env.gravity_acceleration_itrf(r, degree=8, order=8))
    np.testing.assert_array_equal(env.gravity_acceleration_itrf(r, degree=20),
                                  env.gravity_acceleration_itrf(r, 20, 20, "egm96"))
    pole = env.gravity_acceleration_itrf([0.0, 0.0, -6.9e6], degree=36)
    assert np.all(np.isfinite(pole)) and pole[2] > 8.0
    # 6.9 mm (1e-9 rad) off the pole: the field moves by ~ (μ/r³)·6.9 mm ≈ 8e-9 m/s²
    near = env.gravity_acceleration_itrf([6.9e-3, 0.0, -6.9e6], degree=36)
    assert np.linalg.norm(near - pole) < 2.0 * MU / 6.9e6**3 * 6.9e-3
    jgm3 = env.gravity_acceleration_itrf(r, degree=8, model="jgm3")
    egm96 = env.gravity_acceleration_itrf(r, degree=8)
    assert 0 < np.linalg.norm(jgm3 - egm96) < 1e-5  # two fits of the same field


@pytest.mark.parametrize(
    "kwargs, word",
    [
        (dict(degree=37), "degree"),
        (dict(degree=-1), "degree"),
        (dict(degree=2.5), "degree"),
        (dict(degree=4, order=5), "order"),
        (dict(model="egm2008"), "model"),
    ],
)
def test_bad_truncation_or_model_is_a_value_error(kwargs, word):
    with pytest.raises(ValueError, match=word):
        env.gravity_acceleration_itrf([7.0e6, 0.0, 0.0], **kwargs)


@pytest.mark.parametrize(
    "r",
    [[7.0e6, np.nan, 0.0], [7.0e3, 0.0, 0.0], [0.0, 0.0, 6.356e6], [7.0e6, 0.0], "x"],
)
def test_bad_position_is_a_value_error(r):
    with pytest.raises(ValueError, match="r_itrf_m"):
        env.gravity_acceleration_itrf(r)
