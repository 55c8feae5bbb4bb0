"""gnc.env atmosphere: NRLMSISE-00 against pymsis (version=0) reference values and the
exponential model against Vallado (2013) table 8-4 (both checked in under
crates/sim/tests/data/, generated offline by tools/reference/atmosphere_pymsis.py)."""

import json
import math
import pathlib

import pytest

from gnc import env

DATA = pathlib.Path(__file__).resolve().parents[2] / "crates/sim/tests/data"


def pymsis_rows():
    doc = json.loads((DATA / "atmosphere_pymsis.json").read_text())
    cols = doc["columns"]
    return [dict(zip(cols, row)) for row in doc["rows"]]


def test_nrlmsise00_matches_pymsis_within_one_percent():
    rows = pymsis_rows()
    assert len(rows) == 1800
    worst = 0.0
    for r in rows:
        rho = env.nrlmsise00_density(
            r["utc"], r["lat_deg"], r["lon_deg"], r["alt_km"] * 1e3,
            f107=r["f107"], f107a=r["f107a"], ap=r["ap"],
        )
        worst = max(worst, abs(rho / r["rho_kg_m3"] - 1.0))
    assert worst <= 0.01, worst


def test_nrlmsise00_defaults_are_150_150_4():
    args = ("2015-01-22T08:00:00Z", 10.0, 90.0, 600e3)
    assert env.nrlmsise00_density(*args) == env.nrlmsise00_density(
        *args, f107=150, f107a=150, ap=4
    )
    assert env.nrlmsise00_density(*args, ap=50) > env.nrlmsise00_density(*args)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(utc_iso="not a date"), "utc_iso"),
        (dict(lat_deg=91.0), "lat_deg"),
        (dict(lat_deg=math.nan), "lat_deg"),
        (dict(lon_deg=math.inf), "lon_deg"),
        (dict(alt_m=-5.0), "alt_m"),
        (dict(alt_m=2e6), "alt_m"),
        (dict(f107=10.0), "f107"),
        (dict(f107a=1000.0), "f107a"),
        (dict(ap=-1.0), "ap"),
    ],
)
def test_nrlmsise00_bad_input_names_the_argument(kwargs, name):
    args = dict(utc_iso="2015-01-22T08:00:00Z", lat_deg=0.0, lon_deg=0.0, alt_m=4e5)
    args.update(kwargs)
    with pytest.raises(ValueError, match=f"`{name}`"):
        env.nrlmsise00_density(**args)


def test_exponential_reproduces_vallado_table_8_4():
    rows = [
        [float(x) for x in line.split(",")]
        for line in (DATA / "atmosphere_vallado_table8_4.csv").read_text().splitlines()
        if line and not line.startswith("#")
    ]
    assert len(rows) == 28
    for h0_km, rho0, _ in rows:
        assert env.exponential_density(h0_km * 1e3) == pytest.approx(rho0, rel=1e-12)
    with pytest.raises(ValueError, match="`alt_m`"):
        env.exponential_density(-1.0)
    with pytest.raises(ValueError, match="`alt_m`"):
        env.exponential_density(1.5e6)
