#!/usr/bin/env python3
"""Reference orbits for crates/sim/tests/env_orbit.rs from satkit 0.24.1 (offline).

    SATKIT_OFFLINE=1 /tmp/refenv/bin/python tools/reference/orbit_satkit.py

Writes crates/sim/tests/data/orbit_satkit.json. The orbit is the SSO of SPEC §8: circular,
r = 6378137 + 600 km, i = 97.8°, Ω = 331.36°, at the ascending node (u = 0) at
2015-01-22T08:00:00 UTC, speed sqrt(GM/r) with EGM96's GM = 3.986004415e14 m³/s².

satkit settings are chosen to match our force model switch by switch:
  - gravity: EGM96 (satkit compiles it in, tide-free C20, GM/R from the .gfc header, the
    same as ours), degree/order as the case says, evaluated in ITRF with satkit's IERS EOP
    (the EOP at the epoch are recorded so the Rust test can pass the same polar motion and
    UT1-UTC);
  - tides off (tidemodel.none), relativity off, Sun/Moon as the case says (satkit uses
    JPL DE440, we use analytic series);
  - drag: cannonball C_d A/m with NRLMSISE-00 at the default indices F10.7 = F10.7a = 150,
    Ap = 4 (use_spaceweather=False), co-rotating atmosphere;
  - SRP: cannonball C_r A/m with satkit's shadow model.
Tolerances 1e-13 (abs and rel) with the default rkv98 integrator; rows from satkit's dense
interpolant every 600 s.
"""
import json
import math
import os
import pathlib
import sys

os.environ.setdefault("SATKIT_OFFLINE", "1")
import numpy as np  # noqa: E402
import satkit as sk  # noqa: E402

GM = 3.986004415e14
R = 6378137.0 + 600e3
INC = math.radians(97.8)
RAAN = math.radians(331.36)


def sso_state():
    v = math.sqrt(GM / R)
    so, co = math.sin(RAAN), math.cos(RAAN)
    si, ci = math.sin(INC), math.cos(INC)
    p = np.array([co, so, 0.0])
    q = np.array([-so * ci, co * ci, si])
    return p * R, q * v


def run(case, degree, order, sun, moon, cdaoverm, craoverm, duration_s=86400.0, step_s=600.0):
    t0 = sk.time(2015, 1, 22, 8, 0, 0)
    r0, v0 = sso_state()
    settings = sk.propsettings(
        abs_error=1e-13,
        rel_error=1e-13,
        gravity_degree=degree,
        gravity_order=order,
        gravity_model=sk.gravmodel.egm96,
        use_spaceweather=False,
        use_sun_gravity=sun,
        use_moon_gravity=moon,
        tide_model=sk.tidemodel.none,
        use_relativistic_correction=False,
        enable_interp=True,
    )
    props = sk.satproperties(cdaoverm=cdaoverm, craoverm=craoverm)
    res = sk.propagate(
        np.concatenate([r0, v0]), t0, duration_secs=duration_s,
        propsettings=settings, satproperties=props,
    )
    rows = []
    n = int(round(duration_s / step_s))
    for k in range(n + 1):
        t = k * step_s
        st = res.interp(t0 + sk.duration.from_seconds(t)) if k else np.concatenate([r0, v0])
        st = np.asarray(st, dtype=float).ravel()
        rows.append([t] + [float(x) for x in st[:6]])
    return {
        "case": case,
        "degree": degree,
        "order": order,
        "sun": sun,
        "moon": moon,
        "cd_a_over_m": cdaoverm,
        "cr_a_over_m": craoverm,
        "rows_t_r_v": rows,
    }


def main():
    t0 = sk.time(2015, 1, 22, 8, 0, 0)
    eop = sk.frametransform.earth_orientation_params(t0)
    ut1_utc, xp, yp = (float(eop[0]), float(eop[1]), float(eop[2])) if eop is not None else (0.0, 0.0, 0.0)
    r0, v0 = sso_state()
    out = {
        "source": "satkit 0.24.1 + satkit-data 0.9.0 (tools/reference/orbit_satkit.py)",
        "epoch_utc": "2015-01-22T08:00:00Z",
        "gm_m3_s2": GM,
        "r0_m": list(map(float, r0)),
        "v0_m_s": list(map(float, v0)),
        "eop_at_epoch": {"dut1_s": ut1_utc, "xp_arcsec": xp, "yp_arcsec": yp},
        "cases": [
            run("point_mass", 0, 0, False, False, 0.0, 0.0),
            run("j2", 2, 0, False, False, 0.0, 0.0),
            run("full", 8, 8, True, True, 0.11, 0.06),
            run("gravity8_sun_moon", 8, 8, True, True, 0.0, 0.0),
        ],
    }
    path = pathlib.Path(__file__).resolve().parents[2] / "crates/sim/tests/data/orbit_satkit.json"
    path.write_text(json.dumps(out, indent=1) + "\n")
    print("wrote", path, file=sys.stderr)


if __name__ == "__main__":
    main()
