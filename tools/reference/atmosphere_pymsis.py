"""Reference NRLMSISE-00 values from pymsis (version=0) for crates/sim/tests/env_atmosphere.rs.

    bash tools/reference/setup_refenv.sh          # once: /tmp/refenv with pymsis 0.13.0
    /tmp/refenv/bin/python tools/reference/atmosphere_pymsis.py

Writes crates/sim/tests/data/atmosphere_pymsis.json. pymsis (BSD-3, github.com/SWxTREC/pymsis)
wraps NRL's original Fortran NRLMSISE-00 (`gtd7d`, single precision, the total mass density
including anomalous oxygen). Its version-0 driver calls

    gtd7d(iyd, sec, alt_km, lat_deg, lon_deg mod 360, sec/3600 + (lon_deg mod 360)/15,
          f107a, f107, ap[7], mass=48, d, t)

with the model in metres (`meters(.true.)`), i.e. local apparent solar time
lst = UT/3600 + lon/15. Inputs are geodetic (WGS84 in pymsis's wording); `f107s` is the
previous day's daily F10.7, `f107as` the 81-day average centred on the day, `aps[0]` the daily
Ap. `geomagnetic_activity=1` (switch 9 = 1: daily Ap only) is passed explicitly, matching what
`sim::env::atmosphere` implements. pymsis converts its inputs to float32 before the Fortran
call, so every input below is chosen exactly representable in float32 (integers), and the day
of year and UT seconds are integers.

Grid: 60 scenarios = 4 UTC epochs (different seasons and times of day) x 5 (F10.7, F10.7a)
pairs ({70, 150, 250}, equal, plus one mixed pair each side) x Ap in {4, 15, 50}; in each, 3
(lat, lon) positions taken in turn from 12 spread over the globe (so local times spread over
the day), at 10 altitudes 200-800 km: 1800 points. Values are written with 7 significant
digits (the Fortran model is single precision).
"""

import datetime as dt
import json
import pathlib

import numpy as np
import pymsis

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "crates/sim/tests/data/atmosphere_pymsis.json"

ALTS_KM = [200, 250, 300, 350, 400, 450, 500, 600, 700, 800]
# (lat, lon) in degrees, geodetic
POSITIONS = [
    (-75, -120),
    (-30, 0),
    (0, 95),
    (45, -60),
    (80, 170),
    (15, 30),
    (-50, 140),
    (60, -10),
    (30, -150),
    (-10, 60),
    (70, 75),
    (-85, -30),
]
PER_SCENARIO = 3
EPOCHS = [
    "2015-01-22T08:00:00",  # SPEC section 8 epoch
    "2003-06-21T13:30:00",
    "2020-03-20T00:00:00",
    "2010-09-30T19:45:00",
]
# (f107 previous day, f107a 81-day centred average)
SOLAR = [(70, 70), (150, 150), (250, 250), (70, 90), (250, 200)]
APS = [4, 15, 50]

COLUMNS = [
    "utc",
    "lat_deg",
    "lon_deg",
    "alt_km",
    "f107",
    "f107a",
    "ap",
    "rho_kg_m3",
    "n2_m3",
    "o2_m3",
    "o_m3",
    "he_m3",
    "h_m3",
    "ar_m3",
    "n_m3",
    "anomalous_o_m3",
    "t_k",
]


def sig7(x: float) -> float:
    return float(f"{x:.7g}")


def main() -> None:
    rows = []
    scenario = 0
    for utc in EPOCHS:
        date = np.datetime64(utc)
        for f107, f107a in SOLAR:
            for ap in APS:
                for p in range(PER_SCENARIO):
                    lat, lon = POSITIONS[(PER_SCENARIO * scenario + p) % len(POSITIONS)]
                    n = len(ALTS_KM)
                    out = pymsis.calculate(
                        [date] * n,
                        [lon] * n,
                        [lat] * n,
                        ALTS_KM,
                        f107s=[f107] * n,
                        f107as=[f107a] * n,
                        aps=[[ap] * 7] * n,
                        version=0,
                        geomagnetic_activity=1,
                    )
                    V = pymsis.Variable
                    for k, alt in enumerate(ALTS_KM):
                        v = out[k]
                        rows.append(
                            [utc + "Z", lat, lon, alt, f107, f107a, ap]
                            + [
                                sig7(float(v[i]))
                                for i in (
                                    V.MASS_DENSITY,
                                    V.N2,
                                    V.O2,
                                    V.O,
                                    V.HE,
                                    V.H,
                                    V.AR,
                                    V.N,
                                    V.ANOMALOUS_O,
                                    V.TEMPERATURE,
                                )
                            ]
                        )
                scenario += 1
    doc = {
        "source": "pymsis "
        + pymsis.__version__
        + " calculate(..., version=0, geomagnetic_activity=1): NRL Fortran NRLMSISE-00 gtd7d",
        "generated": dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "generator": "tools/reference/atmosphere_pymsis.py",
        "conventions": "geodetic lat/lon (deg) and altitude (km); f107 = previous day's "
        "daily F10.7, f107a = 81-day centred average, ap = daily Ap (switch 9 = 1); "
        "lst = UT/3600 + lon/15 with lon in [0, 360); SI units (kg/m^3, m^-3, K)",
        "columns": COLUMNS,
        "rows": rows,
    }
    OUT.write_text(json.dumps(doc, separators=(",", ":")) + "\n")
    print(f"wrote {len(rows)} rows to {OUT.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
