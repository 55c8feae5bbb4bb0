"""gnc.env geomag: IGRF-14 against ppigrf 2.1.0 reference values (checked in under
crates/sim/tests/data/geomag_ppigrf.json, generated offline by
tools/reference/geomag_ppigrf.py), the NED/ITRF consistency, the poles and bad input."""

import json
import math
import pathlib

import numpy as np
import pytest

from gnc import env

DATA = pathlib.Path(__file__).resolve().parents[2] / "crates/sim/tests/data"


def points():
    return json.loads((DATA / "geomag_ppigrf.json").read_text())["points"]


def test_igrf_ned_matches_ppigrf_within_0p1_nt():
    pts = points()
    assert len(pts) >= 200
    worst = {}
    for p in pts:
        b = env.igrf_ned(p["utc"] + "Z", p["lat_deg"], p["lon_deg"], p["alt_m"])
        assert b.shape == (3,) and b.dtype == np.float64
        err = float(np.max(np.abs(b - np.array(p["b_ned_nt"]))))
        worst[p["set"]] = max(worst.get(p["set"], 0.0), err)
    assert set(worst) == {"ground", "leo_600km", "geo"}
    assert max(worst.values()) <= 0.1, worst


def _itrf(lat_deg, lon_deg, h):
    # WGS84 (NIMA TR8350.2) geodetic -> Earth-fixed, written out independently.
    a, f = 6378137.0, 1 / 298.257223563
    e2 = f * (2 - f)
    lat, lon = math.radians(lat_deg), math.radians(lon_deg)
    n = a / math.sqrt(1 - e2 * math.sin(lat) ** 2)
    return np.array([
        (n + h) * math.cos(lat) * math.cos(lon),
        (n + h) * math.cos(lat) * math.sin(lon),
        (n * (1 - e2) + h) * math.sin(lat),
    ])


def test_igrf_itrf_is_the_ned_field_in_earth_fixed_axes():
    lat_deg, lon_deg, h = 60.39299, 5.32415, 600e3
    lat, lon = math.radians(lat_deg), math.radians(lon_deg)
    north = np.array([-math.sin(lat) * math.cos(lon), -math.sin(lat) * math.sin(lon), math.cos(lat)])
    east = np.array([-math.sin(lon), math.cos(lon), 0.0])
    down = -np.array([math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)])
    utc = "2021-03-28T00:00:00Z"
    b_ned = env.igrf_ned(utc, lat_deg, lon_deg, h)
    b_itrf = env.igrf_itrf(utc, _itrf(lat_deg, lon_deg, h))
    want = (b_ned[0] * north + b_ned[1] * east + b_ned[2] * down) * 1e-9
    assert np.allclose(b_itrf, want, rtol=0, atol=1e-15)
    # Magnitude at 600 km is tens of µT.
    assert 1e-5 < np.linalg.norm(b_itrf) < 6e-5


def test_poles_are_finite():
    for lat in (90.0, -90.0):
        b = env.igrf_ned("2024-06-01T00:00:00Z", lat, 10.0, 0.0)
        assert np.all(np.isfinite(b))
    for z in (6356752.3, -7.0e6):
        b = env.igrf_itrf("2024-06-01", [0.0, 0.0, z])
        assert np.all(np.isfinite(b)) and np.linalg.norm(b) > 1e-5


@pytest.mark.parametrize(
    "args, words",
    [
        (("1899-12-31T23:59:59Z", 0.0, 0.0, 0.0), ["utc_iso", "1900-01-01", "2030-01-01"]),
        (("2030-01-01T00:00:01Z", 0.0, 0.0, 0.0), ["utc_iso", "2030-01-01"]),
        (("not a date", 0.0, 0.0, 0.0), ["utc_iso"]),
        (("2015-01-01", 90.5, 0.0, 0.0), ["lat_deg", "[-90, 90] deg"]),
        (("2015-01-01", float("nan"), 0.0, 0.0), ["lat_deg"]),
        (("2015-01-01", 0.0, float("inf"), 0.0), ["lon_deg"]),
        (("2015-01-01", 0.0, 0.0, -1500.0), ["alt_m", "-1000"]),
        (("2015-01-01", 0.0, 0.0, float("nan")), ["alt_m"]),
    ],
)
def test_igrf_ned_bad_input_names_the_argument(args, words):
    with pytest.raises(ValueError) as e:
        env.igrf_ned(*args)
    for w in words:
        assert w in str(e.value), str(e.value)


@pytest.mark.parametrize(
    "args, words",
    [
        (("2031-01-01", [7e6, 0, 0]), ["utc_iso", "2030-01-01"]),
        (("2015-01-01", [7e6, float("nan"), 0]), ["r_itrf_m"]),
        (("2015-01-01", [7e6, 0]), ["r_itrf_m", "(3,)"]),
        (("2015-01-01", [0.0, 0.0, 0.0]), ["r_itrf_m", "-1000"]),
    ],
)
def test_igrf_itrf_bad_input_names_the_argument(args, words):
    with pytest.raises(ValueError) as e:
        env.igrf_itrf(*args)
    for w in words:
        assert w in str(e.value), str(e.value)
