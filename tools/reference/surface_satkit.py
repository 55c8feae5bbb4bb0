"""Reference values for the conical Earth shadow (crates/sim/src/env/surface/shadow.rs).

Generated OFFLINE with satkit 0.24.1 (`satkit.sun.shadowfunc`, Montenbruck & Gill,
*Satellite Orbits* §3.4.2; Sun radius 695 700 km, Earth radius 6 378 137 m) and its
analytic Sun position `satkit.sun.pos_gcrf`:

    SATKIT_OFFLINE=1 /tmp/refenv/bin/python tools/reference/surface_satkit.py

writes crates/sim/tests/data/surface_satkit.json with
- `orbit`: the circular 600 km SSO of SPEC §8 (i = 97.8°, Ω = 331.36°, epoch
  2015-01-22T08:00:00 UTC) with the Sun held fixed at its epoch position; positions are
  r(t) = R (cos Ω cos u − sin Ω sin u cos i, sin Ω cos u + cos Ω sin u cos i, sin u sin i),
  u = n t, n = sqrt(μ/R³);
- `events`: penumbra entry (ν leaves 1), umbra entry (ν reaches 0), umbra exit, penumbra
  exit over the first orbit, found by bisection on satkit's shadow fraction to 1e-7 s;
- `orbit_samples`: (t, ν) along the orbit, dense through both penumbra passages;
- `cases`: random geometries (radii from 6 600 km to 4e9 m, including the annular region
  beyond ~1.4e9 m on the anti-Sun axis) with satkit's ν.
Each sample and case also carries `nu_mp`: the same M&G formula evaluated with mpmath at
50 digits (satkit's double-precision `acos` form loses up to ~1e-6 near the penumbra
edges when the Earth's disc is much larger than the Sun's).
"""
import json
import math
import os

import mpmath as mp
import numpy as np
import satkit as sk

MU = 3.986004418e14
R_EARTH = 6378137.0
ALT = 600e3
INC = math.radians(97.8)
RAAN = math.radians(331.36)
R = R_EARTH + ALT
N = math.sqrt(MU / R**3)
PERIOD = 2 * math.pi / N

t0 = sk.time(2015, 1, 22, 8, 0, 0)
sun = np.array(sk.sun.pos_gcrf(t0))


def pos(t):
    u = N * t
    cu, su = math.cos(u), math.sin(u)
    co, so = math.cos(RAAN), math.sin(RAAN)
    ci, si = math.cos(INC), math.sin(INC)
    return np.array([R * (co * cu - so * su * ci), R * (so * cu + co * su * ci), R * su * si])


mp.mp.dps = 50
R_SUN = mp.mpf(695700000)


def nu_mp(r_sat, r_sun):
    """M&G §3.4.2 in 50-digit arithmetic (the textbook acos form)."""
    r = [mp.mpf(float(x)) for x in r_sat]
    s = [mp.mpf(float(x)) for x in r_sun]
    ts = [s[i] - r[i] for i in range(3)]
    te = [-x for x in r]
    nr = mp.sqrt(sum(x * x for x in r))
    ns = mp.sqrt(sum(x * x for x in ts))
    a = mp.asin(R_SUN / ns)
    b = mp.asin(mp.mpf(R_EARTH) / nr) if nr > R_EARTH else mp.pi / 2
    c = mp.acos(sum(te[i] * ts[i] for i in range(3)) / (nr * ns))
    if c >= a + b:
        return 1.0
    if c <= b - a:
        return 0.0
    if c <= a - b:
        return float(1 - b * b / (a * a))
    x = (c * c + a * a - b * b) / (2 * c)
    y = mp.sqrt(a * a - x * x)
    area = a * a * mp.acos(x / a) + b * b * mp.acos((c - x) / b) - c * y
    return float(1 - area / (mp.pi * a * a))


def nu(t):
    return float(sk.sun.shadowfunc(sun, pos(t)))


# coarse scan for the transitions
ts = np.linspace(0.0, PERIOD, 20001)
vals = [nu(t) for t in ts]


def bisect(lo, hi, pred):
    # pred(lo) False, pred(hi) True
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if pred(mid):
            hi = mid
        else:
            lo = mid
        if hi - lo < 1e-7:
            break
    return 0.5 * (lo + hi)


events = {}
for k in range(len(ts) - 1):
    a, b = vals[k], vals[k + 1]
    if a == 1.0 and b < 1.0:
        events["penumbra_entry_s"] = bisect(ts[k], ts[k + 1], lambda t: nu(t) < 1.0)
    if a > 0.0 and b == 0.0:
        events["umbra_entry_s"] = bisect(ts[k], ts[k + 1], lambda t: nu(t) == 0.0)
    if a == 0.0 and b > 0.0:
        events["umbra_exit_s"] = bisect(ts[k], ts[k + 1], lambda t: nu(t) > 0.0)
    if a < 1.0 and b == 1.0:
        events["penumbra_exit_s"] = bisect(ts[k], ts[k + 1], lambda t: nu(t) == 1.0)
assert len(events) == 4, events

samples = []
for t in np.linspace(0.0, PERIOD, 361):
    samples.append([float(t), nu(t), nu_mp(pos(t), sun)])
for lo, hi in [
    (events["penumbra_entry_s"], events["umbra_entry_s"]),
    (events["umbra_exit_s"], events["penumbra_exit_s"]),
]:
    for t in np.linspace(lo, hi, 101):
        samples.append([float(t), nu(t), nu_mp(pos(t), sun)])

rng = np.random.default_rng(20150122)
cases = []
anti = -sun / np.linalg.norm(sun)
for k in range(300):
    if k < 200:
        rad = float(np.exp(rng.uniform(np.log(6.6e6), np.log(5e7))))
    else:
        rad = float(np.exp(rng.uniform(np.log(5e7), np.log(4e9))))
    d = rng.normal(size=3)
    d /= np.linalg.norm(d)
    # bias half the cases toward the anti-Sun side so shadowed geometries are well covered
    if k % 2 == 0:
        spread = R_EARTH / rad * rng.uniform(0.0, 1.5)
        d = anti + spread * d
        d /= np.linalg.norm(d)
    r_sat = rad * d
    cases.append({"r_sat_m": r_sat.tolist(), "r_sun_m": sun.tolist(),
                  "nu": float(sk.sun.shadowfunc(sun, r_sat)), "nu_mp": nu_mp(r_sat, sun)})

out = {
    "source": "satkit 0.24.1 satkit.sun.shadowfunc / satkit.sun.pos_gcrf (tools/reference/surface_satkit.py)",
    "orbit": {"mu_m3_s2": MU, "radius_m": R, "inc_rad": INC, "raan_rad": RAAN,
              "period_s": PERIOD, "epoch_utc": "2015-01-22T08:00:00Z",
              "r_sun_m": sun.tolist()},
    "events": events,
    "orbit_samples": samples,
    "cases": cases,
}
path = os.path.join(os.path.dirname(__file__), "..", "..", "crates", "sim", "tests", "data",
                    "surface_satkit.json")
with open(path, "w") as f:
    json.dump(out, f, indent=1)
print(path, events, {k: v for k, v in events.items()})
print("eclipse (penumbra) duration", events["penumbra_exit_s"] - events["penumbra_entry_s"])
print("max |satkit - mp|", max(abs(x[1] - x[2]) for x in samples), max(abs(c["nu"] - c["nu_mp"]) for c in cases))
print("shadowed cases", sum(1 for c in cases if c["nu"] < 1.0), "partial", sum(1 for c in cases if 0 < c["nu"] < 1))
