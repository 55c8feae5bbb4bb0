#!/usr/bin/env python3
"""Independent high-precision reference for the spherical-harmonic field: the perturbing
potential written in closed polynomial form and differentiated numerically, all in mpmath
at 60 significant digits — no recursion shared with the Rust code.

    U_pert(x, y, z) = GM/r Σ_{n=1..N} Σ_{m=0..min(n,M)} (R/r)^n N_nm [d^m P_n/dt^m](z/r)
                      · (C̄nm Re(x + iy)^m + S̄nm Im(x + iy)^m) / r^m,
    N_nm = √((2 − δ_m0)(2n + 1)(n − m)!/(n + m)!),

with P_n the Legendre polynomial (exact rational coefficients from Rodrigues' formula,
Python `fractions`), so P̄nm(sin φ) cos mλ = N_nm (d^m P_n/dt^m)(t) · Re(x + iy)^m / r^m
without the Condon–Shortley phase (geodesy convention, Heiskanen & Moritz 1967 §1-14).
The acceleration is ∇U_pert by a central difference with h = 1e-12 |r| (truncation error
~ (n h/r)² ≈ 1e-21 relative; 60 digits leave ≥ 25 after the cancellations of the degree-36
polynomials and of the difference), i.e. exact to double precision.

Coefficients: crates/sim/data/egm96_36.txt, each decimal rounded to f64 first (the values
the Rust code uses), then exact in mpmath. GM 3.986004415e14, R 6378136.3.

    /tmp/refenv/bin/pip install mpmath==1.4.1     # once
    /tmp/refenv/bin/python tools/reference/gravity_mpmath.py

writes crates/sim/tests/data/gravity_mpmath.json: positions and, per truncation, the
perturbing acceleration (m/s², ITRF, central term excluded) and potential (m²/s²).
"""
from __future__ import annotations

import json
import pathlib
import sys
from fractions import Fraction
from math import comb, factorial

import mpmath as mp

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from gravity_positions import TRUNCATIONS, positions  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
NMAX = 36
mp.mp.dps = 60


def read_coefficients():
    gm = re = None
    c, s = {}, {}
    for line in (ROOT / "crates/sim/data/egm96_36.txt").read_text(encoding="utf-8").splitlines():
        if not line or line.startswith("#"):
            continue
        p = line.split()
        if p[0] == "gm":
            gm = float(p[1])
        elif p[0] == "radius":
            re = float(p[1])
        elif p[0] == "max_degree":
            pass
        else:
            n, m = int(p[0]), int(p[1])
            c[(n, m)], s[(n, m)] = mp.mpf(float(p[2])), mp.mpf(float(p[3]))
    return mp.mpf(gm), mp.mpf(re), c, s


def legendre_derivative_polys():
    """d^m P_n/dt^m as exact coefficient lists (ascending powers), 0 <= m <= n <= NMAX."""
    polys = {}
    for n in range(NMAX + 1):
        # Rodrigues: P_n = 1/(2^n n!) d^n/dt^n (t^2 - 1)^n
        base = [Fraction(0)] * (2 * n + 1)
        for k in range(n + 1):
            base[2 * k] = Fraction(comb(n, k) * (-1) ** (n - k))
        p = base
        for _ in range(n):
            p = [i * p[i] for i in range(1, len(p))]
        p = [x / (2 ** n * factorial(n)) for x in p]
        d = p
        for m in range(n + 1):
            polys[(n, m)] = [mp.mpf(x.numerator) / x.denominator for x in d]
            d = [i * d[i] for i in range(1, len(d))] or [Fraction(0)]
    return polys


def norm(n, m):
    k = 1 if m == 0 else 2
    return mp.sqrt(mp.mpf(k * (2 * n + 1) * factorial(n - m)) / factorial(n + m))


def term_table(x, y, z, gm, re, c, s, polys, norms):
    """T[(n, m)]: the (n, m) term of U_pert at (x, y, z)."""
    r = mp.sqrt(x * x + y * y + z * z)
    t = z / r
    xy = [mp.mpc(1)]
    for _ in range(NMAX):
        xy.append(xy[-1] * mp.mpc(x, y))
    out = {}
    for n in range(1, NMAX + 1):
        q = gm / r * (re / r) ** n
        for m in range(n + 1):
            poly = polys[(n, m)]
            pv = mp.mpf(0)
            for coef in reversed(poly):
                pv = pv * t + coef
            trig = (c[(n, m)] * xy[m].real + s[(n, m)] * xy[m].imag) / r ** m
            out[(n, m)] = q * norms[(n, m)] * pv * trig
    return out


def truncated(table, n_max, m_max):
    return mp.fsum(v for (n, m), v in table.items() if n <= n_max and m <= m_max)


def main() -> int:
    gm, re, c, s = read_coefficients()
    polys = legendre_derivative_polys()
    norms = {(n, m): norm(n, m) for n in range(NMAX + 1) for m in range(n + 1)}
    pts = positions()
    cases = {tr: {"acc": [], "pot": []} for tr in TRUNCATIONS}
    for i, p in enumerate(pts):
        x, y, z = (mp.mpf(v) for v in p)
        h = mp.mpf(10) ** -12 * mp.sqrt(x * x + y * y + z * z)
        centre = term_table(x, y, z, gm, re, c, s, polys, norms)
        plus, minus = [], []
        for axis in range(3):
            dp = [x, y, z]
            dm = [x, y, z]
            dp[axis] += h
            dm[axis] -= h
            plus.append(term_table(*dp, gm, re, c, s, polys, norms))
            minus.append(term_table(*dm, gm, re, c, s, polys, norms))
        for (n, m) in TRUNCATIONS:
            acc = [float((truncated(plus[a], n, m) - truncated(minus[a], n, m)) / (2 * h))
                   for a in range(3)]
            cases[(n, m)]["acc"].append(acc)
            cases[(n, m)]["pot"].append(float(truncated(centre, n, m)))
        if i % 20 == 0:
            print(f"{i}/{len(pts)}", flush=True)
    out = {
        "source": f"mpmath {mp.__version__}, 60 digits: closed-form Legendre polynomials "
                  "(Rodrigues), numerical gradient; EGM96 from crates/sim/data/egm96_36.txt",
        "generator": "tools/reference/gravity_mpmath.py",
        "mu_m3_s2": float(gm),
        "re_m": float(re),
        "positions_itrf_m": pts,
        "cases": [{"model": "egm96", "degree": n, "order": m,
                   "pert_acc_m_s2": v["acc"], "pert_potential_m2_s2": v["pot"]}
                  for (n, m), v in cases.items()],
    }
    path = ROOT / "crates" / "sim" / "tests" / "data" / "gravity_mpmath.json"
    path.write_text(json.dumps(out) + "\n")
    print(f"wrote {path.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
