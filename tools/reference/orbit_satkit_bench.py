#!/usr/bin/env python3
"""Times satkit 0.24.1 on the 10-day SSO of SPEC §8, next to benches/orbit_propagation.rs.

    SATKIT_OFFLINE=1 /tmp/refenv/bin/python tools/reference/orbit_satkit_bench.py

1. satkit's default settings (EGM2008 4x4, Sun, Moon, space weather, solid tides,
   relativity, rkv98 at 1e-8/1e-8) with C_d A/m = 0.11, C_r A/m = 0.06;
2. our force switches (EGM96 8x8, Sun, Moon, NRLMSISE-00 at 150/150/4, no tides, no
   relativity) at the default 1e-8 tolerances, and its error against the same run at
   1e-13 (the "accuracy" a side-by-side comparison has to match).
Best of 5 wall-clock runs each; end state only (enable_interp=False as in a bench).
"""
import math
import os
import time

os.environ.setdefault("SATKIT_OFFLINE", "1")
import numpy as np  # noqa: E402
import satkit as sk  # noqa: E402

GM = 3.986004415e14
R = 6378137.0 + 600e3
INC, RAAN = math.radians(97.8), math.radians(331.36)
v = math.sqrt(GM / R)
p = np.array([math.cos(RAAN), math.sin(RAAN), 0.0])
q = np.array([-math.sin(RAAN) * math.cos(INC), math.cos(RAAN) * math.cos(INC), math.sin(INC)])
STATE = np.concatenate([p * R, q * v])
T0 = sk.time(2015, 1, 22, 8, 0, 0)
PROPS = sk.satproperties(cdaoverm=0.11, craoverm=0.06)


def timed(settings, days=10.0, reps=5):
    best, res = float("inf"), None
    for _ in range(reps):
        t = time.perf_counter()
        res = sk.propagate(STATE, T0, duration_days=days, propsettings=settings, satproperties=PROPS)
        best = min(best, time.perf_counter() - t)
    return best, res


def ours(tol):
    return sk.propsettings(abs_error=tol, rel_error=tol, gravity_degree=8, gravity_order=8,
                           gravity_model=sk.gravmodel.egm96, use_spaceweather=False,
                           use_sun_gravity=True, use_moon_gravity=True,
                           tide_model=sk.tidemodel.none, use_relativistic_correction=False,
                           enable_interp=False)


t_def, r_def = timed(sk.propsettings(enable_interp=False))
print(f"satkit default settings, 10 days: {t_def:.3f} s, {r_def.stats.num_eval} evaluations")
t8, r8 = timed(ours(1e-8))
_, rtight = timed(ours(1e-13), reps=1)
err = np.linalg.norm(np.asarray(r8.pos) - np.asarray(rtight.pos))
print(f"satkit 8x8+Sun+Moon+drag+SRP at 1e-8, 10 days: {t8:.3f} s, "
      f"{r8.stats.num_eval} evaluations, |dr| vs 1e-13 = {err:.3f} m")
print("end position (1e-13):", list(map(float, rtight.pos)))
