"""Reference values of the IGRF-14 field for crates/sim/tests/env_geomag.rs (issue 5).

Library: ppigrf 2.1.0 (K. M. Laundal, MIT licence; IGRF-14 coefficients of IAGA V-MOD,
Alken et al. 2025), `ppigrf.igrf(lon, lat, h_km, date)` -> (Be, Bn, Bu) nT, geodetic WGS84
inputs, dates interpolated linearly in elapsed time between the 5-year epochs.

Run offline in the reference venv (bash tools/reference/setup_refenv.sh):
    /tmp/refenv/bin/python tools/reference/geomag_ppigrf.py
Writes crates/sim/tests/data/geomag_ppigrf.json: one record per point with the UTC date
(ISO and as [Y, M, D, h, m, s]), geodetic lat/lon (deg), altitude (m) and the field
b_ned_nt = [north, east, down] (nT) = [Bn, Be, -Bu].

ppigrf divides by sin(colatitude), so exactly at the poles it returns NaN; for the points
at lat = ±90° the reference is evaluated at ref_lat_deg = ±(90 - 1e-8)° (1 mm away; the
field changes by < 1e-4 nT there), and the test evaluates our model at exactly ±90° along
the same meridian.
"""
import json
import os
import warnings
from datetime import datetime, timedelta

import numpy as np
import ppigrf

OUT = os.path.join(os.path.dirname(__file__), "..", "..", "crates", "sim", "tests", "data",
                   "geomag_ppigrf.json")
ALTITUDES_M = {"ground": 0.0, "leo_600km": 600e3, "geo": 35_786e3}
N_RANDOM = 80  # per altitude
T0 = datetime(1900, 1, 1)
T1 = datetime(2029, 12, 31, 23, 59, 59)


def record(set_name, when, lat, lon, alt_m):
    ref_lat = lat
    if abs(lat) == 90.0:
        ref_lat = np.sign(lat) * (90.0 - 1e-8)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        be, bn, bu = ppigrf.igrf(lon, ref_lat, alt_m / 1e3, when)
    b = [float(np.ravel(bn)[0]), float(np.ravel(be)[0]), -float(np.ravel(bu)[0])]
    assert all(np.isfinite(b)), (when, lat, lon, alt_m, b)
    return {
        "set": set_name,
        "utc": when.strftime("%Y-%m-%dT%H:%M:%S"),
        "ymdhms": [when.year, when.month, when.day, when.hour, when.minute, when.second],
        "lat_deg": float(lat),
        "lon_deg": float(lon),
        "alt_m": float(alt_m),
        "ref_lat_deg": float(ref_lat),
        "b_ned_nt": b,
    }


def main():
    rng = np.random.default_rng(20250514)
    span_s = int((T1 - T0).total_seconds())
    records = []
    for set_name, alt in ALTITUDES_M.items():
        fixed_lats = [90.0, -90.0, 89.9, -89.9, 0.0, 45.0, -45.0, 60.39299]
        lats = fixed_lats + list(np.degrees(np.arcsin(rng.uniform(-1, 1, N_RANDOM))))
        for lat in lats:
            lon = float(rng.uniform(-180.0, 180.0))
            when = T0 + timedelta(seconds=int(rng.integers(0, span_s)))
            records.append(record(set_name, when, float(lat), lon, alt))
        # The epoch knots, the 1995-2000 degree-10 -> 13 transition and the 2025-2030
        # secular-variation interval, including the 2030-01-01 end of validity.
        for when in [datetime(1900, 1, 1), datetime(1997, 7, 2, 12), datetime(2000, 1, 1),
                     datetime(2025, 1, 1), datetime(2027, 3, 14, 6, 30), datetime(2030, 1, 1)]:
            lat = float(np.degrees(np.arcsin(rng.uniform(-1, 1))))
            lon = float(rng.uniform(-180.0, 180.0))
            records.append(record(set_name, when, lat, lon, alt))
    doc = {
        "source": "ppigrf 2.1.0 (IGRF-14), tools/reference/geomag_ppigrf.py",
        "frame": "geodetic WGS84 NED, nT",
        "points": records,
    }
    with open(OUT, "w") as f:  # one point per line
        f.write('{"source": %s,\n "frame": %s,\n "points": [\n' % (
            json.dumps(doc["source"]), json.dumps(doc["frame"])))
        f.write(",\n".join("  " + json.dumps(r) for r in records))
        f.write("\n ]\n}\n")
    print(f"wrote {len(records)} points to {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
