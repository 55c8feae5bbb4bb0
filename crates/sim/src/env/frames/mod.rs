//! Time scales and reference frames (SPEC §1 frames **I** and **G**, §7): the inertial
//! GCRF (J2000/ICRS axes), the Earth-fixed ITRF, WGS84 geodetic coordinates and local
//! north–east–down axes.
//!
//! * [`time`]: UTC parsing, TT (hifitime, leap seconds built in), UT1 = UTC + ΔUT1, TDB;
//! * [`earth_rotation`]: ERA (IAU 2000), GMST (IAU 2006), GAST (IAU 2006 + 2000B equation
//!   of the equinoxes with its complementary terms), [`OMEGA_EARTH_RAD_S`];
//! * [`precession`] (IAU 2006, Fukushima–Williams angles incl. frame bias) and
//!   [`nutation`] (IAU 2000B, 77 terms + planetary offsets, ERFA table), interpolated on
//!   1/8-day nodes by [`nutation_nodes`] (≤ 0.11 µas; deterministic in the epoch);
//! * [`polar_motion`]: [`EarthOrientation`] (ΔUT1, x_p, y_p; zeros by default) and `W`;
//! * [`gcrf_itrf`]: `r_itrf = W R₃(GAST) NPB r_gcrf` — **equinox based** (IERS TN 36
//!   §5.1, SOFA `eraC2teqx` form);
//! * [`geodetic`]: WGS84, closed-form inverse valid everywhere.
//!
//! Accuracy (tests in `crates/sim/tests/env_frames.rs`, references from ERFA/pyerfa):
//! GCRF→ITRF agrees with ERFA `eraC2t06a` (IAU 2006/2000A) to < 1 mas over 1980–2050 —
//! the cost of the 2000B nutation — with ΔUT1 and the pole given. With the defaults
//! (ΔUT1 = x_p = y_p = 0) the *physical* error is that of the missing parameters:
//! ≈ |ΔUT1| × 465 m/s along the equator (up to ≈ 420 m) and ≈ 10 m (0.3″) for polar
//! motion at the surface.
//!
//! The orbital frame **O** (SPEC §1: `o1` along r, `o3` along the orbit normal) is not
//! here: it is flight software, `gnc_core::attitude::orbital_frame`.
pub mod earth_rotation;
pub mod equinoxes;
pub mod fundamental_arguments;
pub mod gcrf_itrf;
pub mod geodetic;
pub mod nutation;
pub mod nutation_nodes;
pub mod polar_motion;
pub mod precession;
pub mod rotation;
pub mod time;

pub use earth_rotation::{OMEGA_EARTH_RAD_S, earth_rotation_angle_rad, gast_rad, gmst_rad};
pub use gcrf_itrf::{gcrf_to_itrf, itrf_to_gcrf, precession_nutation_matrix};
pub use geodetic::{
    Geodetic, WGS84_A_M, WGS84_B_M, WGS84_E2, WGS84_F, geodetic_from_itrf, itrf_from_geodetic,
    ned_to_itrf,
};
pub use polar_motion::EarthOrientation;
pub use precession::{bias_precession_matrix, ecliptic_of_date_to_gcrf};
pub use time::{
    julian_centuries_tdb, julian_centuries_tt, parse_utc, tt_days_since_j2000,
    ut1_days_since_j2000, utc_days_since_j2000,
};
