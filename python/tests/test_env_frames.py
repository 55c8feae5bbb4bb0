"""gnc.env frames functions (issue 5) vs ERFA, the BSD clone of IAU SOFA.

Reference: crates/sim/tests/data/frames_erfa.json, written offline by
tools/reference/frames_erfa.py (pyerfa): eraC2t06a (IAU 2006/2000A) with the date's
dut1/xp/yp, eraGmst06, eraGd2gc (WGS84) at 64 dates 1980-2050 and 400 positions.
"""
import json
import pathlib

import numpy as np
import pytest

from gnc import env

REF = pathlib.Path(__file__).resolve().parents[2] / "crates/sim/tests/data/frames_erfa.json"
MAS = np.radians(1.0) / 3600e3
DOC = json.loads(REF.read_text())


def _angle(a, b):
    r = a @ b.T
    return 0.5 * np.linalg.norm([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])


def test_gcrf_to_itrf_within_1_mas_of_erfa_c2t06a():
    worst = 0.0
    for e in DOC["epochs"]:
        m = env.gcrf_to_itrf(e["utc"], e["dut1_s"], e["xp_rad"], e["yp_rad"])
        assert m.shape == (3, 3)
        np.testing.assert_allclose(m @ m.T, np.eye(3), atol=1e-15)
        worst = max(worst, _angle(m, np.array(e["c2t06a"])))
    assert worst < 1.0 * MAS, worst / MAS


def test_gcrf_to_itrf_defaults_are_zero_eop():
    e = DOC["epochs"][1]
    a = env.gcrf_to_itrf(e["utc"])
    b = env.gcrf_to_itrf(e["utc"], dut1_s=0.0, xp_rad=0.0, yp_rad=0.0)
    np.testing.assert_array_equal(a, b)
    assert _angle(a, np.array(e["c2t06b_noeop"])) < 0.02 * MAS


def test_gmst_and_gast_match_erfa():
    for e in DOC["epochs"]:
        d = (env.gmst(e["utc"], e["dut1_s"]) - e["gmst06"] + np.pi) % (2 * np.pi) - np.pi
        assert abs(d) < 1e-3 * MAS
        d = (env.gast(e["utc"], e["dut1_s"]) - e["gst06a"] + np.pi) % (2 * np.pi) - np.pi
        assert abs(d) < 3 * MAS  # 2000B vs 2000A in Δψ cos ε


def test_geodetic_both_ways_match_erfa():
    for p in DOC["geodetic_wgs84"]:
        lat, lon, alt = np.degrees(p["lat_rad"]), np.degrees(p["lon_rad"]), p["alt_m"]
        r = env.geodetic_to_itrf(lat, lon, alt)
        scale = max(np.linalg.norm(r), 6378137.0)
        assert np.linalg.norm(r - p["r_itrf_m"]) < 1e-15 * scale
        lat2, lon2, alt2 = env.itrf_to_geodetic(p["r_itrf_m"])
        assert abs(lat2 - lat) < 1e-12 and abs((lon2 - lon + 180) % 360 - 180) < 1e-12
        assert abs(alt2 - alt) < 2e-15 * scale


def test_poles_and_centre():
    lat, lon, alt = env.itrf_to_geodetic([0.0, 0.0, -6356752.314245179 - 100.0])
    assert lat == -90.0 and abs(alt - 100.0) < 1e-8
    lat, _, alt = env.itrf_to_geodetic(np.zeros(3))
    assert lat == 90.0 and abs(alt + 6356752.314245179) < 1e-8


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: env.gcrf_to_itrf("2015-13-01T00:00:00Z"), "utc_iso"),
        (lambda: env.gcrf_to_itrf("2015-01-22T08:00:00Z", dut1_s=1.5), "dut1_s"),
        (lambda: env.gcrf_to_itrf("2015-01-22T08:00:00Z", xp_rad=float("nan")), "xp_rad"),
        (lambda: env.gcrf_to_itrf("2015-01-22T08:00:00Z", yp_rad=1e-3), "yp_rad"),
        (lambda: env.gmst("noon"), "utc_iso"),
        (lambda: env.geodetic_to_itrf(91.0, 0.0, 0.0), "lat_deg"),
        (lambda: env.geodetic_to_itrf(0.0, float("inf"), 0.0), "lon_deg"),
        (lambda: env.geodetic_to_itrf(0.0, 0.0, float("nan")), "alt_m"),
        (lambda: env.itrf_to_geodetic([1.0, 2.0]), "r_itrf_m"),
        (lambda: env.itrf_to_geodetic([1.0, np.nan, 2.0]), "r_itrf_m"),
    ],
)
def test_bad_input_names_the_argument(call, name):
    with pytest.raises(ValueError, match=name):
        call()
