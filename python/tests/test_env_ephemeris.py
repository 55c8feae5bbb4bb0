"""gnc.env.sun_position_gcrf / moon_position_gcrf vs JPL DE421 (issue 5).

Reference: crates/sim/tests/data/ephemeris_skyfield.json — geometric geocentric GCRF
positions from skyfield + skyfield-data's de421.bsp, written offline by
tools/reference/ephemeris_skyfield.py. Only dates from 1973 on are used here: before 1972
skyfield's UTC (rubber seconds) and hifitime's differ by seconds, i.e. arcseconds of Moon.
"""
import json
import pathlib

import numpy as np
import pytest

from gnc import env

REF = pathlib.Path(__file__).resolve().parents[2] / "crates/sim/tests/data/ephemeris_skyfield.json"
ARCSEC = np.degrees(1.0) * 3600.0


def _rows():
    rows = json.loads(REF.read_text())["rows"]
    return [r for r in rows if "1973-01-01" <= r["utc_iso"] < "2050-01-01"]


def _angle_arcsec(a, b):
    return np.arctan2(np.linalg.norm(np.cross(a, b)), np.dot(a, b)) * ARCSEC


@pytest.mark.parametrize(
    "fn, key, goal_arcsec, measured_arcsec, range_km",
    [
        (env.sun_position_gcrf, "sun_gcrf_m", 36.0, 3.0, 1500.0),
        (env.moon_position_gcrf, "moon_gcrf_m", 180.0, 20.0, 20.0),
    ],
)
def test_matches_de421(fn, key, goal_arcsec, measured_arcsec, range_km):
    rows = _rows()
    assert len(rows) >= 300
    angles, dr_km = [], []
    for r in rows:
        ours, truth = fn(r["utc_iso"]), np.array(r[key])
        assert ours.shape == (3,) and ours.dtype == np.float64
        angles.append(_angle_arcsec(ours, truth))
        dr_km.append(abs(np.linalg.norm(ours) - np.linalg.norm(truth)) / 1e3)
    # Issue-5 goals (0.01° Sun, 0.05° Moon) and the measured level (regression guard).
    assert max(angles) <= min(goal_arcsec, measured_arcsec), max(angles)
    assert max(dr_km) <= range_km, max(dr_km)


def test_sun_is_about_one_au_and_moon_about_60_earth_radii():
    sun = env.sun_position_gcrf("2015-01-22T08:00:00Z")
    moon = env.moon_position_gcrf("2015-01-22T08:00:00Z")
    # Early January is perihelion: 0.983 au; the Moon is between 356 000 and 407 000 km.
    assert 0.983 < np.linalg.norm(sun) / 149_597_870_700.0 < 0.985
    assert 3.56e8 < np.linalg.norm(moon) < 4.07e8


@pytest.mark.parametrize("fn", [env.sun_position_gcrf, env.moon_position_gcrf])
@pytest.mark.parametrize(
    "text, words",
    [
        ("not a date", ["utc_iso", "parse"]),
        ("2015-13-01", ["utc_iso"]),
        ("1899-12-31T00:00:00Z", ["utc_iso", "[1900, 2100]"]),
        ("2100-06-01", ["utc_iso", "[1900, 2100]"]),
    ],
)
def test_bad_dates_raise_value_error(fn, text, words):
    with pytest.raises(ValueError) as err:
        fn(text)
    for w in words:
        assert w in str(err.value), str(err.value)
