//! GCRF → ITRF, equinox based (IERS TN 36 §5.1 eq. 5.1 in its classical form, SOFA
//! `eraC2teqx`): `r_itrf = W · R₃(GAST) · NPB · r_gcrf` with
//! * `NPB` = IAU 2006 bias–precession (Fukushima–Williams) with IAU 2000B nutation
//!   ([`precession_nutation_matrix`]),
//! * `GAST` = IAU 2006 GMST + IAU 2000B equation of the equinoxes ([`super::gast_rad`]),
//! * `W` = polar motion with `s′` ([`super::polar_motion`]).
//!
//! Nutation and the complementary terms come interpolated on 1/8-day nodes
//! ([`super::nutation_nodes`], ≤ 0.11 µas from the direct series).
//!
//! Equivalent to the CIO-based `W · R₃(ERA) · Q` up to the 2000B model itself; measured
//! against ERFA `eraC2t06a` (IAU 2006/2000A, the full model) it agrees to < 1 mas over
//! 1980–2050 (the cost of 2000B), and against the same chain built in ERFA with the 2000B
//! nutation to a few µas (tests in `crates/sim/tests/env_frames.rs`).
use super::earth_rotation::gast_from_parts;
use super::nutation_nodes::slow_terms;
use super::polar_motion::{EarthOrientation, polar_motion_matrix};
use super::precession::FukushimaWilliams;
use super::rotation::r3;
use super::time::julian_centuries_tt;
use hifitime::Epoch;
use nalgebra::Matrix3;

/// Precession–nutation matrix `NPB` (GCRF → true equator & equinox of date): IAU 2006
/// precession incl. frame bias and IAU 2000B nutation with the IAU 2006 adjustments
/// (the 2000B counterpart of ERFA `eraPnm06a`).
pub fn precession_nutation_matrix(epoch: Epoch) -> Matrix3<f64> {
    let t = julian_centuries_tt(epoch);
    let n = slow_terms(t);
    FukushimaWilliams::at(t).matrix(n.dpsi_rad, n.deps_rad)
}

/// GCRF → ITRF rotation, `r_itrf = M · r_gcrf` (equinox based, see the module docs), with
/// UT1 − UTC and the pole coordinates from `eop` (zeros by default: errors ≈ |ΔUT1| ×
/// 465 m/s and ≈ 10 m at the surface, see [`super::polar_motion`]).
///
/// The velocity transformation adds the Earth's rotation:
/// `v_itrf = M v_gcrf − ω⊕ ẑ × r_itrf` with [`super::OMEGA_EARTH_RAD_S`].
pub fn gcrf_to_itrf(epoch: Epoch, eop: &EarthOrientation) -> Matrix3<f64> {
    let t = julian_centuries_tt(epoch);
    let n = slow_terms(t);
    let npb = FukushimaWilliams::at(t).matrix(n.dpsi_rad, n.deps_rad);
    let gast = gast_from_parts(epoch, eop, t, n.dpsi_rad, n.ct_rad);
    polar_motion_matrix(eop, t) * r3(gast) * npb
}

/// ITRF → GCRF, the transpose of [`gcrf_to_itrf`].
pub fn itrf_to_gcrf(epoch: Epoch, eop: &EarthOrientation) -> Matrix3<f64> {
    gcrf_to_itrf(epoch, eop).transpose()
}
