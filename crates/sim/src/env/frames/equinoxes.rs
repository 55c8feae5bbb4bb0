//! Equation of the equinoxes `EE = Δψ cos ε_A + CT` (GAST − GMST), with the complementary
//! terms `CT` of Capitaine & Gontier (1993) in their IAU 2000 form (Capitaine, Wallace &
//! McCarthy 2003, A&A 406, 1135; IERS TN 36 eq. 5.30, Table 5.2e): 33 terms of order t⁰
//! and one of order t¹. Coefficients: ERFA `eect00.c` (BSD-3-Clause, © NumFOCUS / IAU SOFA
//! Board). With Δψ from IAU 2000B, `EE` is the "2000B" equation of the equinoxes.
use super::fundamental_arguments::{ARCSEC_TO_RAD, Harmonics};

/// A complementary term in the Delaunay arguments only: multiples of `l, l', F, D, Ω`,
/// sine and cosine coefficients (µas).
struct Ct {
    n: [i8; 5],
    s: f64,
    c: f64,
}

#[rustfmt::skip]
const CT0: [Ct; 31] = [
    Ct { n: [0, 0, 0, 0, 1], s: 2640.96, c: -0.39 },
    Ct { n: [0, 0, 0, 0, 2], s: 63.52, c: -0.02 },
    Ct { n: [0, 0, 2, -2, 3], s: 11.75, c: 0.01 },
    Ct { n: [0, 0, 2, -2, 1], s: 11.21, c: 0.01 },
    Ct { n: [0, 0, 2, -2, 2], s: -4.55, c: 0.00 },
    Ct { n: [0, 0, 2, 0, 3], s: 2.02, c: 0.00 },
    Ct { n: [0, 0, 2, 0, 1], s: 1.98, c: 0.00 },
    Ct { n: [0, 0, 0, 0, 3], s: -1.72, c: 0.00 },
    Ct { n: [0, 1, 0, 0, 1], s: -1.41, c: -0.01 },
    Ct { n: [0, 1, 0, 0, -1], s: -1.26, c: -0.01 },
    Ct { n: [1, 0, 0, 0, -1], s: -0.63, c: 0.00 },
    Ct { n: [1, 0, 0, 0, 1], s: -0.63, c: 0.00 },
    Ct { n: [0, 1, 2, -2, 3], s: 0.46, c: 0.00 },
    Ct { n: [0, 1, 2, -2, 1], s: 0.45, c: 0.00 },
    Ct { n: [0, 0, 4, -4, 4], s: 0.36, c: 0.00 },
    // term 16 (with planetary arguments) is in `planetary_terms_uas`
    Ct { n: [0, 0, 2, 0, 0], s: 0.32, c: 0.00 },
    Ct { n: [0, 0, 2, 0, 2], s: 0.28, c: 0.00 },
    Ct { n: [1, 0, 2, 0, 3], s: 0.27, c: 0.00 },
    Ct { n: [1, 0, 2, 0, 1], s: 0.26, c: 0.00 },
    Ct { n: [0, 0, 2, -2, 0], s: -0.21, c: 0.00 },
    Ct { n: [0, 1, -2, 2, -3], s: 0.19, c: 0.00 },
    Ct { n: [0, 1, -2, 2, -1], s: 0.18, c: 0.00 },
    // term 24 (planetary) is in `planetary_terms_uas`
    Ct { n: [0, 0, 0, 2, 0], s: 0.15, c: 0.00 },
    Ct { n: [2, 0, -2, 0, -1], s: -0.14, c: 0.00 },
    Ct { n: [1, 0, 0, -2, 1], s: 0.14, c: 0.00 },
    Ct { n: [0, 1, 2, -2, 2], s: -0.14, c: 0.00 },
    Ct { n: [1, 0, 0, -2, -1], s: 0.14, c: 0.00 },
    Ct { n: [0, 0, 4, -2, 4], s: 0.13, c: 0.00 },
    Ct { n: [0, 0, 2, -2, 4], s: -0.11, c: 0.00 },
    Ct { n: [1, 0, -2, 0, -3], s: 0.11, c: 0.00 },
    Ct { n: [1, 0, -2, 0, -1], s: 0.11, c: 0.00 },
];

/// The two terms with planetary arguments (µas): `F − D + Ω − 8 L_Ve + 12 L_E` and
/// `8 L_Ve − 13 L_E − p_A`, with the IERS 2003 mean longitudes of Venus and the Earth and
/// the general precession in longitude (IERS TN 36 eq. 5.44).
fn planetary_terms_uas(t: f64, f_rad: f64, d_rad: f64, om_rad: f64) -> f64 {
    let l_ve = 3.176_146_697 + 1_021.328_554_621_1 * t;
    let l_e = 1.753_470_314 + 628.307_584_999_1 * t;
    let p_a = (0.024_381_750 + 0.000_005_386_91 * t) * t;
    let a16 = f_rad - d_rad + om_rad - 8.0 * l_ve + 12.0 * l_e;
    let a24 = 8.0 * l_ve - 13.0 * l_e - p_a;
    let (s16, c16) = a16.sin_cos();
    let (s24, c24) = a24.sin_cos();
    -0.24 * s16 - 0.12 * c16 - 0.10 * s24 + 0.05 * c24
}

/// Complementary terms `CT` (rad) at `t` Julian centuries of TT (ERFA `eraEect00`).
pub fn complementary_terms_rad(t: f64, h: &Harmonics) -> f64 {
    let a = h.args();
    let mut s0 = 0.0;
    for term in CT0.iter().rev() {
        let (c, s) = h.cos_sin(&term.n);
        s0 += term.s * s + term.c * c;
    }
    s0 += planetary_terms_uas(t, a[2], a[3], a[4]);
    let (_, s_om) = h.cos_sin(&[0, 0, 0, 0, 1]);
    let s1 = -0.87 * s_om;
    (s0 + s1 * t) * 1e-6 * ARCSEC_TO_RAD
}

/// Equation of the equinoxes `Δψ cos ε_A + CT` (rad).
pub fn equation_of_equinoxes_rad(t: f64, dpsi_rad: f64, eps_a_rad: f64, h: &Harmonics) -> f64 {
    dpsi_rad * eps_a_rad.cos() + complementary_terms_rad(t, h)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn complementary_terms_match_the_erfa_test_suite() {
        // ERFA t_erfa_c.c: eraEect00(2400000.5, 53736.0) = 0.2046085004885125264e-8
        // (|err| < 1e-20 there; here the Delaunay arguments omit their t² terms, < 1e-13 rad).
        let t = (2_453_736.5 - 2_451_545.0) / 36_525.0;
        let ct = complementary_terms_rad(t, &Harmonics::at(t));
        assert!((ct - 2.046_085_004_885_125e-09).abs() < 1e-13, "{ct:e}");
    }
}
