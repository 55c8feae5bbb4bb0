//! IAU 2006 precession with the IAU 2000 frame bias, in the Fukushima–Williams
//! parametrisation (Capitaine et al. 2003, A&A 412, 567 "P03"; Hilton et al. 2006;
//! IERS TN 36 eqs. 5.39–5.40; the polynomials of ERFA `eraPfw06`/`eraObl06`, BSD-3).
//!
//! The four angles `γ̄, φ̄, ψ̄, ε_A` give the bias–precession matrix
//! `PB = R₁(−ε_A) R₃(−ψ̄) R₁(φ̄) R₃(γ̄)` (GCRF → mean equator & equinox of date) and, with
//! the nutation added (`ψ̄ + Δψ`, `ε_A + Δε`), the full NPB (GCRF → true of date). The
//! mean ecliptic of date sits at `R₁(ε_A)` from the mean equator, so the GCRF → mean
//! ecliptic & equinox of date matrix is `R₃(−ψ̄) R₁(φ̄) R₃(γ̄)` (ERFA `eraEcm06`).
use super::fundamental_arguments::ARCSEC_TO_RAD;
use super::rotation::{r1, r3};
use super::time::julian_centuries_tt;
use hifitime::Epoch;
use nalgebra::Matrix3;

/// Fukushima–Williams angles (rad) of IAU 2006 precession incl. frame bias.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FukushimaWilliams {
    /// `γ̄`: GCRS x-axis to the intersection of the ecliptic of date with the GCRS equator.
    pub gamma_bar_rad: f64,
    /// `φ̄`: obliquity of the ecliptic of date on the GCRS equator.
    pub phi_bar_rad: f64,
    /// `ψ̄`: precession in longitude along the ecliptic of date.
    pub psi_bar_rad: f64,
    /// `ε_A`: mean obliquity of date (IAU 2006).
    pub eps_a_rad: f64,
}

fn poly(c: [f64; 6], t: f64) -> f64 {
    (c[0] + (c[1] + (c[2] + (c[3] + (c[4] + c[5] * t) * t) * t) * t) * t) * ARCSEC_TO_RAD
}

/// Mean obliquity of the ecliptic of date, IAU 2006 (IERS TN 36 eq. 5.40), `t` in Julian
/// centuries of TT.
pub fn mean_obliquity_rad(t: f64) -> f64 {
    poly(
        [
            84_381.406,
            -46.836_769,
            -0.000_183_1,
            0.002_003_40,
            -0.000_000_576,
            -0.000_000_043_4,
        ],
        t,
    )
}

impl FukushimaWilliams {
    /// The angles at `t` Julian centuries of TT since J2000.0.
    pub fn at(t: f64) -> Self {
        Self {
            gamma_bar_rad: poly(
                [
                    -0.052_928,
                    10.556_378,
                    0.493_204_4,
                    -0.000_312_38,
                    -0.000_002_788,
                    0.000_000_026_0,
                ],
                t,
            ),
            phi_bar_rad: poly(
                [
                    84_381.412_819,
                    -46.811_016,
                    0.051_126_8,
                    0.000_532_89,
                    -0.000_000_440,
                    -0.000_000_017_6,
                ],
                t,
            ),
            psi_bar_rad: poly(
                [
                    -0.041_775,
                    5_038.481_484,
                    1.558_417_5,
                    -0.000_185_22,
                    -0.000_026_452,
                    -0.000_000_014_8,
                ],
                t,
            ),
            eps_a_rad: mean_obliquity_rad(t),
        }
    }

    /// `R₁(−(ε_A + Δε)) R₃(−(ψ̄ + Δψ)) R₁(φ̄) R₃(γ̄)`: GCRF → true of date when given the
    /// nutation, GCRF → mean of date (bias–precession) with zeros.
    pub fn matrix(&self, dpsi_rad: f64, deps_rad: f64) -> Matrix3<f64> {
        r1(-(self.eps_a_rad + deps_rad)) * self.gcrf_to_ecliptic_with(dpsi_rad)
    }

    fn gcrf_to_ecliptic_with(&self, dpsi_rad: f64) -> Matrix3<f64> {
        r3(-(self.psi_bar_rad + dpsi_rad)) * r1(self.phi_bar_rad) * r3(self.gamma_bar_rad)
    }
}

/// Bias–precession matrix `PB` (GCRF → mean equator & equinox of date), IAU 2006
/// (ERFA `eraPmat06`).
pub fn bias_precession_matrix(epoch: Epoch) -> Matrix3<f64> {
    FukushimaWilliams::at(julian_centuries_tt(epoch)).matrix(0.0, 0.0)
}

/// Mean ecliptic & equinox of date → GCRF (IAU 2006 precession + frame bias): the
/// transpose of `R₃(−ψ̄) R₁(φ̄) R₃(γ̄)` (ERFA `eraEcm06`, transposed), so
/// `r_gcrf = M · r_ecliptic_of_date`. For analytic Sun/Moon theories given in the mean
/// ecliptic and equinox of date (SPEC §7).
pub fn ecliptic_of_date_to_gcrf(epoch: Epoch) -> Matrix3<f64> {
    FukushimaWilliams::at(julian_centuries_tt(epoch))
        .gcrf_to_ecliptic_with(0.0)
        .transpose()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_match_the_erfa_test_suite() {
        // ERFA t_erfa_c.c, eraPfw06 at MJD(TT) 50123.9999, |err| < 1e-16
        let t = (2_450_124.499_9 - 2_451_545.0) / 36_525.0;
        let fw = FukushimaWilliams::at(t);
        assert!((fw.gamma_bar_rad - -2.243_387_670_997_995_8e-06).abs() < 1e-15);
        assert!((fw.phi_bar_rad - 0.409_101_460_239_131_3).abs() < 1e-12);
        assert!((fw.psi_bar_rad - -0.000_950_195_417_801_301_5).abs() < 1e-14);
        assert!((fw.eps_a_rad - 0.409_101_431_658_736_75).abs() < 1e-12);
    }
}
