"""gnc.env — the environment models of ``sim::env`` (SPEC §7–§11) on numpy arrays.

Positions are metres, velocities m/s, fields nT, densities kg/m³; inertial vectors are in
GCRF axes; times are UTC ISO-8601 strings (``"2015-01-15T12:00:00Z"``). Bad input (a
position below the surface, a date outside a model's validity, NaN, an unknown force name)
raises :class:`ValueError` naming the argument and the allowed range.

Each section below is owned by one model area.
"""
from __future__ import annotations

from . import _gnc  # noqa: F401

# --- frames ---
# --- gravity ---
# --- ephemeris ---
# --- atmosphere ---
# --- surface ---
# --- geomag ---
# --- orbit ---
