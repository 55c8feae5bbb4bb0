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
# GCRF -> ITRF (IAU 2006 precession + IAU 2000B nutation, equinox based; < 1 mas from
# IAU 2006/2000A), sidereal time, WGS84 geodetic <-> ITRF; see sim::env::frames.
from ._gnc import env_gast as gast  # noqa: E402
from ._gnc import env_gcrf_to_itrf as gcrf_to_itrf  # noqa: E402
from ._gnc import env_geodetic_to_itrf as geodetic_to_itrf  # noqa: E402
from ._gnc import env_gmst as gmst  # noqa: E402
from ._gnc import env_itrf_to_geodetic as itrf_to_geodetic  # noqa: E402
# --- gravity ---
# Spherical-harmonic Earth gravity in ITRF axes (m/s²): embedded EGM96/JGM3 to degree and
# order 36, pole-safe Cunningham recursion; see sim::env::gravity.
from ._gnc import env_gravity_acceleration_itrf as gravity_acceleration_itrf  # noqa: E402
# --- ephemeris ---
# Geometric geocentric Sun (truncated VSOP87A) and Moon (Meeus ch. 47) positions in GCRF,
# metres, for UTC ISO-8601 dates in 1900–2100; see sim::env::ephemeris.
from ._gnc import env_moon_position_gcrf as moon_position_gcrf  # noqa: E402
from ._gnc import env_sun_position_gcrf as sun_position_gcrf  # noqa: E402
# --- atmosphere ---
# NRLMSISE-00 (Picone et al. 2002) total mass density and Vallado's exponential model
# (table 8-4); see sim::env::atmosphere.
from ._gnc import env_exponential_density as exponential_density  # noqa: E402
from ._gnc import env_nrlmsise00_density as nrlmsise00_density  # noqa: E402
# --- surface ---
# Conical Earth shadow (Montenbruck & Gill §3.4.2), flat-plate drag and solar radiation
# pressure with torques on a plate model (EO's by default), cannonball forms; see
# sim::env::surface.
from ._gnc import env_PlateModel as PlateModel  # noqa: E402
from ._gnc import env_atmosphere_relative_velocity as atmosphere_relative_velocity  # noqa: E402
from ._gnc import env_cannonball_drag_acceleration as cannonball_drag_acceleration  # noqa: E402
from ._gnc import env_cannonball_srp_acceleration as cannonball_srp_acceleration  # noqa: E402
from ._gnc import env_drag_force_torque as drag_force_torque  # noqa: E402
from ._gnc import env_shadow_fraction as shadow_fraction  # noqa: E402
from ._gnc import env_shadow_function as shadow_function  # noqa: E402
from ._gnc import env_srp_force_torque as srp_force_torque  # noqa: E402
from ._gnc import env_umbra_function as umbra_function  # noqa: E402
# --- geomag ---
# IGRF-14 (IAGA V-MOD, Alken et al. 2025) to degree 13 with secular variation, valid
# 1900-01-01 - 2030-01-01 UTC; see sim::env::geomag.
from ._gnc import env_igrf_itrf as igrf_itrf  # noqa: E402
from ._gnc import env_igrf_ned as igrf_ned  # noqa: E402
# --- orbit ---
from ._gnc import env_mean_elements as mean_elements  # noqa: E402,F401
from ._gnc import env_osculating_elements as osculating_elements  # noqa: E402,F401
from ._gnc import env_propagate as _env_propagate  # noqa: E402


def propagate(r0_m, v0_m_s, epoch_utc_iso, duration_s, output_step_s, forces=None,
              constants=None):
    """Propagate an Earth orbit (GCRF) with DOP853 and dense output.

    Returns ``(t_s, r_m, v_m_s)``: arrays of shape ``(n,)``, ``(n, 3)``, ``(n, 3)``, one row
    per output step from 0 to ``duration_s`` inclusive. ``forces={}`` (or None) is a point
    mass; ``{"degree": 2, "order": 0}`` is J2 only; a full model reads
    ``{"degree": 8, "order": 8, "sun": True, "moon": True, "drag": {"cd_a_over_m": 0.11},
    "srp": {"cr_a_over_m": 0.06}, "space_weather": {"f107": 150, "f107a": 150, "ap": 4}}``.
    ``constants={"mu": ..., "re": ..., "j2": ...}`` overrides the gravity constants.
    Unknown keys raise :class:`ValueError` naming the key and the allowed keys. The GIL is
    released while propagating.
    """
    return _env_propagate(r0_m, v0_m_s, epoch_utc_iso, duration_s, output_step_s,
                          forces, constants)
