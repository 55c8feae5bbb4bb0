"""Test positions (ITRF, m) shared by gravity_satkit.py and gravity_mpmath.py: LEO shell,
exact poles and points a hair off them, the equator, MEO, GEO, just above the surface.
Deterministic (numpy PCG64, seed 20150122)."""
from __future__ import annotations

import numpy as np

R_E = 6378136.3


def positions() -> list[list[float]]:
    rng = np.random.default_rng(20150122)
    pts: list[np.ndarray] = []

    def sph(r, colat, lon):
        return np.array([r * np.sin(colat) * np.cos(lon), r * np.sin(colat) * np.sin(lon),
                         r * np.cos(colat)])

    # exact poles (x = y = 0) at LEO, 7000 km, MEO, GEO
    for r in (6_978_137.0, 7_000_000.0, 26_560_000.0, 42_164_000.0):
        pts += [np.array([0.0, 0.0, r]), np.array([0.0, 0.0, -r])]
    # a hair off the poles: colatitude 1e-12 .. 1e-2 rad
    for colat in (1e-12, 1e-9, 1e-6, 1e-3, 1e-2):
        lon = rng.uniform(-np.pi, np.pi)
        pts += [sph(6_978_137.0, colat, lon), sph(6_978_137.0, np.pi - colat, lon)]
    # equator, exact axes
    pts += [np.array([7.0e6, 0.0, 0.0]), np.array([0.0, -7.0e6, 0.0]),
            np.array([-4.2164e7, 0.0, 0.0])]
    # LEO shell 200-1000 km, uniform on the sphere
    for _ in range(70):
        r = R_E + rng.uniform(200e3, 1000e3)
        colat = np.arccos(rng.uniform(-1.0, 1.0))
        pts.append(sph(r, colat, rng.uniform(-np.pi, np.pi)))
    # SSO-like: 600 km, |latitude| up to 82.2 deg
    for _ in range(6):
        colat = np.deg2rad(rng.uniform(7.8, 172.2))
        pts.append(sph(R_E + 600e3, colat, rng.uniform(-np.pi, np.pi)))
    # just above the surface (10 km)
    for _ in range(5):
        colat = np.arccos(rng.uniform(-1.0, 1.0))
        pts.append(sph(R_E + 10e3, colat, rng.uniform(-np.pi, np.pi)))
    # MEO (GNSS) and GEO (|lat| <= 5 deg) and inclined GEO-radius points
    for _ in range(5):
        colat = np.arccos(rng.uniform(-1.0, 1.0))
        pts.append(sph(26_560_000.0, colat, rng.uniform(-np.pi, np.pi)))
    for _ in range(10):
        colat = np.deg2rad(90.0 + rng.uniform(-5.0, 5.0))
        pts.append(sph(42_164_000.0, colat, rng.uniform(-np.pi, np.pi)))
    for _ in range(3):
        colat = np.arccos(rng.uniform(-1.0, 1.0))
        pts.append(sph(42_164_000.0, colat, rng.uniform(-np.pi, np.pi)))
    return [[float(c) for c in p] for p in pts]


# (degree, order) truncations checked against the references
TRUNCATIONS = [(2, 0), (2, 2), (8, 8), (20, 20), (36, 36), (20, 0), (36, 12), (8, 4)]
