"""Reference geometric geocentric Sun and Moon positions from JPL DE421 (skyfield).

Writes ``crates/sim/tests/data/ephemeris_skyfield.json``, read by
``crates/sim/tests/env_ephemeris.rs``. Offline: skyfield 1.55 + skyfield-data 7.0, whose
``de421.bsp`` (JPL, public domain) spans 1899-07-29 .. 2053-10-09.

Geometric = ``(body - earth).at(t).position`` in ICRF/GCRF axes: no light time, no
aberration, no deflection. Epochs are Terrestrial Time Julian dates; skyfield evaluates the
ephemeris at the matching TDB.

Dates: 640 uniformly random (fixed seed) instants in 1950-01-01 .. 2050-01-01 TT (the
accuracy goal's span) plus 80 in 1900-01-01 .. 1950-01-01 and 2050-01-01 .. 2053-10-01
(the rest of the stated validity covered by DE421).

Run: /tmp/refenv/bin/python tools/reference/ephemeris_skyfield.py
"""
import json
import pathlib

import numpy as np
import skyfield
from skyfield.api import load
from skyfield_data import get_skyfield_data_path

OUT = pathlib.Path(__file__).resolve().parents[2] / "crates/sim/tests/data/ephemeris_skyfield.json"


def main() -> None:
    loader = load.__class__(get_skyfield_data_path())
    ts = loader.timescale(builtin=True)
    eph = loader("de421.bsp")
    earth, sun, moon = eph["earth"], eph["sun"], eph["moon"]

    rng = np.random.default_rng(20261213)
    jd = lambda y, m, d: ts.tt(y, m, d).tt  # noqa: E731
    core = rng.uniform(jd(1950, 1, 1), jd(2050, 1, 1), 640)
    early = rng.uniform(jd(1900, 1, 1), jd(1950, 1, 1), 50)
    late = rng.uniform(jd(2050, 1, 1), jd(2053, 10, 1), 30)
    jds = np.sort(np.concatenate([core, early, late]))

    t = ts.tt_jd(jds)
    r_sun_km = (sun - earth).at(t).position.km.T
    r_moon_km = (moon - earth).at(t).position.km.T
    utc = t.utc_iso(places=6)
    rows = [
        {
            "jd_tt": float(j),
            "utc_iso": u,
            "sun_gcrf_m": [float(x) * 1e3 for x in s],
            "moon_gcrf_m": [float(x) * 1e3 for x in m],
        }
        for j, u, s, m in zip(jds, utc, r_sun_km, r_moon_km)
    ]
    doc = {
        "source": f"skyfield {skyfield.__version__}, skyfield-data de421.bsp (JPL DE421)",
        "frame": "GCRF/ICRF axes, geometric geocentric (body - earth), metres",
        "time": "jd_tt = Terrestrial Time Julian date; utc_iso = the same instant in UTC "
        "(skyfield's leap-second table; before 1972 its rubber-second UTC differs from hifitime's)",
        "rows": rows,
    }
    head = json.dumps({k: v for k, v in doc.items() if k != "rows"})[:-1]
    body = ",\n".join(json.dumps(r) for r in rows)
    OUT.write_text(f'{head}, "rows": [\n{body}\n]}}\n')
    print(f"wrote {len(rows)} rows to {OUT}")


if __name__ == "__main__":
    main()
