"""gnc.env.propagate and the orbit elements (issue 5): closed-form two-body checks,
the J2 node rate, the full model's behaviour, and the errors of the public API."""
import math
import threading

import numpy as np
import pytest

from gnc import env

GM = 3.986004415e14
R = 6378137.0 + 600e3
INC = math.radians(97.8)
RAAN = math.radians(331.36)
EPOCH = "2015-01-22T08:00:00Z"


def sso():
    v = math.sqrt(GM / R)
    p = np.array([math.cos(RAAN), math.sin(RAAN), 0.0])
    q = np.array([-math.sin(RAAN) * math.cos(INC), math.cos(RAAN) * math.cos(INC), math.sin(INC)])
    return p * R, q * v


def test_point_mass_circular_orbit_is_closed_form():
    r0, v0 = sso()
    period = 2 * math.pi * math.sqrt(R**3 / GM)
    t, r, v = env.propagate(r0, v0, EPOCH, period, period / 8, forces={})
    assert t.shape == (9,) and r.shape == (9, 3) and v.shape == (9, 3)
    assert t[0] == 0.0 and t[-1] == pytest.approx(period)
    # Circular two-body: after a quarter period the position is along q, radius constant.
    np.testing.assert_allclose(np.linalg.norm(r, axis=1), R, rtol=1e-11)
    q = v0 / np.linalg.norm(v0)
    np.testing.assert_allclose(r[2], q * R, atol=1e-3)
    np.testing.assert_allclose(r[-1], r0, atol=1e-3)


def test_rows_from_zero_to_duration_inclusive():
    r0, v0 = sso()
    t, r, _ = env.propagate(r0, v0, EPOCH, 1000.0, 300.0)
    np.testing.assert_array_equal(t, [0.0, 300.0, 600.0, 900.0, 1000.0])
    np.testing.assert_array_equal(r[0], r0)


def test_j2_node_rate_is_the_closed_form():
    r0, v0 = sso()
    t, r, v = env.propagate(r0, v0, EPOCH, 86400.0, 60.0, forces={"degree": 2, "order": 0})
    raan = np.unwrap([math.radians(env.mean_elements(ri, vi)["raan_deg"]) for ri, vi in zip(r, v)])
    rate = np.polyfit(t, raan, 1)[0] * 86400.0
    j2, re = 1.0826266835531513e-3, 6378136.3
    n = math.sqrt(GM / R**3)
    closed = -1.5 * n * j2 * (re / R) ** 2 * math.cos(INC) * 86400.0
    assert math.degrees(rate) == pytest.approx(math.degrees(closed), rel=0.01)
    assert math.degrees(rate) == pytest.approx(0.99, abs=0.03)


def test_full_model_decays_and_constants_override():
    r0, v0 = sso()
    full = {"degree": 8, "order": 8, "sun": True, "moon": True,
            "drag": {"cd_a_over_m": 0.11}, "srp": {"cr_a_over_m": 0.06},
            "space_weather": {"f107": 150, "f107a": 150, "ap": 4}}
    t, r, v = env.propagate(r0, v0, EPOCH, 86400.0, 60.0, forces=full)
    a = np.array([env.mean_elements(ri, vi)["a_m"] for ri, vi in zip(r, v)])
    assert np.polyfit(t, a, 1)[0] * 86400.0 < -10.0
    # constants: J2 scaled by 0.9 changes the node rate by 10 %: over one day the node
    # moves 0.1 deg less (~12 km at 7000 km), and re scales J2's effect by (re/r)^2.
    j2 = {"degree": 2, "order": 0}
    _, r1, v1 = env.propagate(r0, v0, EPOCH, 86400.0, 86400.0, forces=j2)
    _, r2, v2 = env.propagate(r0, v0, EPOCH, 86400.0, 86400.0, forces=j2,
                              constants={"j2": 0.9 * 1.0826266835531513e-3})
    d_node = env.mean_elements(r1[-1], v1[-1])["raan_deg"] - env.mean_elements(r2[-1], v2[-1])["raan_deg"]
    assert d_node == pytest.approx(0.1 * 0.99, rel=0.05)
    _, r3, _ = env.propagate(r0, v0, EPOCH, 86400.0, 86400.0, forces=j2,
                             constants={"mu": 3.986004418e14, "re": 6378137.0})
    # mu +7.5e-10 relative: the mean motion changes by ~1e-9, i.e. ~1 m along-track after
    # 15 orbits (2 pi 7e6 m x 15 x 1e-9 = 0.7 m).
    assert 0.3 < np.linalg.norm(r3[-1] - r1[-1]) < 3.0


def test_osculating_elements_of_the_sso():
    r0, v0 = sso()
    el = env.osculating_elements(r0, v0)
    assert el["a_m"] == pytest.approx(R, rel=1e-12)
    assert el["e"] < 1e-10
    assert el["i_deg"] == pytest.approx(97.8, abs=1e-10)
    assert el["raan_deg"] == pytest.approx(331.36, abs=1e-10)


@pytest.mark.parametrize("forces,key", [
    ({"degre": 2}, "degre"),
    ({"drag": {"cd": 0.1}}, "cd"),
    ({"srp": {"cr_a_over_m": -1.0}}, "cr_a_over_m"),
    ({"space_weather": {"f10.7": 150}}, "f10.7"),
    ({"degree": 2, "order": 5}, "order"),
])
def test_bad_forces_are_value_errors_naming_the_key(forces, key):
    r0, v0 = sso()
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        env.propagate(r0, v0, EPOCH, 100.0, 10.0, forces=forces)


def test_bad_inputs_are_value_errors():
    r0, v0 = sso()
    with pytest.raises(ValueError, match="GM.*mu, re, j2"):
        env.propagate(r0, v0, EPOCH, 100.0, 10.0, constants={"GM": 1.0})
    with pytest.raises(ValueError, match="constants.re"):
        env.propagate(r0, v0, EPOCH, 100.0, 10.0, constants={"re": 1.0})
    with pytest.raises(ValueError, match="r_m"):
        env.propagate(r0 * 0.5, v0, EPOCH, 100.0, 10.0)
    with pytest.raises(ValueError, match="r0_m"):
        env.propagate([np.nan, 0, 0], v0, EPOCH, 100.0, 10.0)
    with pytest.raises(ValueError, match="epoch_utc_iso"):
        env.propagate(r0, v0, "yesterday", 100.0, 10.0)
    with pytest.raises(ValueError, match="output_step_s"):
        env.propagate(r0, v0, EPOCH, 100.0, 0.0)
    with pytest.raises(ValueError, match="v_m_s"):
        env.osculating_elements(r0, v0 * 2.0)


def test_gil_is_released():
    r0, v0 = sso()
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(1)
            stop.wait(0.001)

    th = threading.Thread(target=tick)
    th.start()
    env.propagate(r0, v0, EPOCH, 5 * 86400.0, 600.0, forces={"degree": 8, "order": 8})
    stop.set()
    th.join()
    assert len(ticks) > 5
