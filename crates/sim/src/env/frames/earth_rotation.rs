//! Earth rotation: Earth rotation angle (IAU 2000), Greenwich mean sidereal time
//! (IAU 2006) and Greenwich apparent sidereal time (IAU 2006 GMST + IAU 2000B equation of
//! the equinoxes) — SPEC §1 `ρ_e` ("use GMST from the epoch"), IERS TN 36 §5.4.2, §5.5.7.
//!
//! * `ERA = 2π (0.779 057 273 264 0 + 1.002 737 811 911 354 48 D_U)`, `D_U` = days of UT1
//!   since J2000.0 (Capitaine, Guinot & McCarthy 2000; TN 36 eq. 5.15);
//! * `GMST = ERA + 0.014 506″ + 4612.156 534″ t + 1.391 581 7″ t² − 0.000 000 44″ t³
//!   − 0.000 029 956″ t⁴ − 0.000 000 036 8″ t⁵`, `t` in Julian centuries of TT (Capitaine
//!   et al. 2005; TN 36 eq. 5.32; ERFA `eraGmst06`);
//! * `GAST = GMST + EE` with `EE = Δψ cos ε_A + CT` from [`super::equinoxes`] (Δψ and CT
//!   interpolated on 1/8-day nodes, [`super::nutation_nodes`]).
//!
//! ΔUT1 comes from [`EarthOrientation`]; zero gives an angle error of `ω ΔUT1` (up to
//! 0.9 s × 7.29e-5 rad/s = 6.6e-5 rad ≈ 13.5″, ≈ 420 m along the equator).
use super::fundamental_arguments::ARCSEC_TO_RAD;
use super::nutation_nodes::slow_terms;
use super::polar_motion::EarthOrientation;
use super::precession::mean_obliquity_rad;
use super::time::{julian_centuries_tt, ut1_days_since_j2000};
use hifitime::Epoch;
use std::f64::consts::TAU;

/// Nominal mean angular velocity of the Earth (rad/s): the IERS / WGS84 value
/// 7.292 115 × 10⁻⁵ rad/s (IERS TN 36 Table 1.2; NIMA TR8350.2). The instantaneous rate
/// is `1.002 737 811 911 354 48 × 2π / 86 400 s` = 7.292 115 146 7 × 10⁻⁵ rad/s of UT1.
pub const OMEGA_EARTH_RAD_S: f64 = 7.292_115e-5;

/// Earth rotation angle (rad, in `[0, 2π)`), IAU 2000 (ERFA `eraEra00`), at `epoch` with
/// UT1 = UTC + `eop.dut1_s`.
pub fn earth_rotation_angle_rad(epoch: Epoch, eop: &EarthOrientation) -> f64 {
    let d = ut1_days_since_j2000(epoch, eop.dut1_s);
    // whole days contribute only through the 0.00273… part, the fraction exactly
    let turns = d.fraction + 0.779_057_273_264_0 + 0.002_737_811_911_354_48 * d.days();
    (TAU * turns.rem_euclid(1.0)).rem_euclid(TAU)
}

/// GMST − ERA (rad) at `t` Julian centuries of TT (IAU 2006).
fn gmst_minus_era_rad(t: f64) -> f64 {
    (0.014_506
        + (4_612.156_534
            + (1.391_581_7 + (-0.000_000_44 + (-0.000_029_956 + -0.000_000_036_8 * t) * t) * t)
                * t)
            * t)
        * ARCSEC_TO_RAD
}

/// Greenwich mean sidereal time (rad, in `[0, 2π)`), IAU 2006 (ERFA `eraGmst06`).
pub fn gmst_rad(epoch: Epoch, eop: &EarthOrientation) -> f64 {
    let t = julian_centuries_tt(epoch);
    (earth_rotation_angle_rad(epoch, eop) + gmst_minus_era_rad(t)).rem_euclid(TAU)
}

/// Greenwich apparent sidereal time (rad, in `[0, 2π)`): IAU 2006 GMST plus the IAU 2000B
/// equation of the equinoxes with its complementary terms. Agrees with ERFA `eraGst06a`
/// (IAU 2000A) to the 2000B nutation error (≲ 1 mas, see the tests).
pub fn gast_rad(epoch: Epoch, eop: &EarthOrientation) -> f64 {
    let t = julian_centuries_tt(epoch);
    let n = slow_terms(t);
    gast_from_parts(epoch, eop, t, n.dpsi_rad, n.ct_rad)
}

/// GAST from the pieces [`super::gcrf_to_itrf`] already has: `GMST + Δψ cos ε_A + CT`
/// (the equation of the equinoxes of [`super::equinoxes`]).
pub(crate) fn gast_from_parts(
    epoch: Epoch,
    eop: &EarthOrientation,
    t: f64,
    dpsi_rad: f64,
    ct_rad: f64,
) -> f64 {
    let ee = dpsi_rad * mean_obliquity_rad(t).cos() + ct_rad;
    (earth_rotation_angle_rad(epoch, eop) + gmst_minus_era_rad(t) + ee).rem_euclid(TAU)
}

#[cfg(test)]
mod tests {
    use super::*;
    use hifitime::TimeScale;

    #[test]
    fn era_matches_the_erfa_test_suite() {
        // ERFA t_erfa_c.c: eraEra00(2400000.5, 54388.0) = 0.4022837240028158102 (UT1).
        // MJD 54388.0 = 2007-10-15T00:00 UT1; with ΔUT1 = 0 this is UTC.
        let e = Epoch::from_gregorian(2007, 10, 15, 0, 0, 0, 0, TimeScale::UTC);
        let era = earth_rotation_angle_rad(e, &EarthOrientation::default());
        assert!((era - 0.402_283_724_002_815_8).abs() < 1e-12, "{era}");
    }

    #[test]
    fn sidereal_day_and_omega() {
        // one sidereal day of UT1 = 86400/1.00273781191135448 s turns ERA by 2π
        let e0 = Epoch::from_gregorian(2015, 1, 22, 8, 0, 0, 0, TimeScale::UTC);
        let eop = EarthOrientation::default();
        let dt = 86_400.0 / 1.002_737_811_911_354_6;
        let a0 = earth_rotation_angle_rad(e0, &eop);
        let a1 = earth_rotation_angle_rad(e0 + hifitime::Duration::from_seconds(dt), &eop);
        let diff = (a1 - a0 + 1.0).rem_euclid(TAU) - 1.0;
        assert!(diff.abs() < 1e-9, "{diff}");
        assert!((TAU * 1.002_737_811_911_354_6 / 86_400.0 - OMEGA_EARTH_RAD_S).abs() < 2e-12);
    }
}
