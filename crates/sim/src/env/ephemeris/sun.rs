//! Geometric geocentric position of the Sun from a truncated VSOP87A series of the Earth.
//!
//! VSOP87A (Bretagnon & Francou 1988, A&A 202, 309) gives the heliocentric rectangular
//! coordinates of the Earth referred to the J2000 ecliptic and equinox as
//! `X = Σ_α τ^α Σ_k A_k cos(B_k + C_k τ)`, τ = TDB Julian millennia from J2000. The
//! embedded table (`crates/sim/data/vsop87a_earth_truncated.csv`, made by
//! `tools/reference/ephemeris_vsop87_truncate.py`) keeps the 94 of 3536 terms with
//! `|A| 0.1^α ≥ 1e-6 au`. The Sun is `−X_earth`, rotated from the J2000 ecliptic to GCRF
//! with the IAU 2006 ecliptic at J2000 (obliquity 84381.406″ + frame bias).
//!
//! Why this choice (issue 5: ≤ 0.01° and ≤ 1–2 µs): the full series (the `vsop87` crate)
//! costs ≈ 3500 cosines (tens of µs, 15 MB of source to compile) for 0.09″; the 94-term
//! truncation costs < 1 µs and stays at ≈ 2″ max (0.0006°) vs DE421 over 1950–2050,
//! ≈ 17× inside the goal; Meeus's low-accuracy ch. 25 formula sits right at 0.01°.
use super::constants::AU_M;
use crate::env::frames::{ecliptic_of_date_to_gcrf, julian_centuries_tdb};
use hifitime::{Epoch, TimeScale};
use nalgebra::{Matrix3, Vector3};
use std::sync::OnceLock;

/// The truncated VSOP87A Earth series (au, rad, rad/millennium); source in the file header.
const TABLE: &str = include_str!("../../../data/vsop87a_earth_truncated.csv");

/// One term `A cos(B + C τ) τ^α` of coordinate `coord` (0 = x, 1 = y, 2 = z).
#[derive(Debug, Clone, Copy)]
struct Term {
    coord: usize,
    alpha: usize,
    a_au: f64,
    b_rad: f64,
    c_rad: f64,
}

/// Highest power of τ in the embedded table, plus one.
const MAX_ALPHA: usize = 6;

fn parse_table(text: &str) -> Result<Vec<Term>, String> {
    let mut terms = Vec::new();
    for (n, line) in text.lines().enumerate() {
        if line.starts_with('#') || line.starts_with("coord") || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        let bad = || format!("line {}: `{line}`", n + 1);
        if f.len() != 5 {
            return Err(bad());
        }
        let coord = match f[0] {
            "x" => 0,
            "y" => 1,
            "z" => 2,
            _ => return Err(bad()),
        };
        let alpha: usize = f[1].parse().map_err(|_| bad())?;
        if alpha >= MAX_ALPHA {
            return Err(bad());
        }
        let num = |s: &str| s.parse::<f64>().map_err(|_| bad());
        terms.push(Term {
            coord,
            alpha,
            a_au: num(f[2])?,
            b_rad: num(f[3])?,
            c_rad: num(f[4])?,
        });
    }
    Ok(terms)
}

fn terms() -> &'static [Term] {
    static TERMS: OnceLock<Vec<Term>> = OnceLock::new();
    // The table is a checked-in build input; `tests::table_parses` guards it.
    TERMS.get_or_init(|| parse_table(TABLE).expect("embedded vsop87a_earth_truncated.csv"))
}

/// J2000 ecliptic & equinox → GCRF: the IAU 2006 ecliptic of date at J2000.0 TT.
fn ecliptic_j2000_to_gcrf() -> &'static Matrix3<f64> {
    static M: OnceLock<Matrix3<f64>> = OnceLock::new();
    M.get_or_init(|| {
        ecliptic_of_date_to_gcrf(Epoch::from_gregorian(
            2000,
            1,
            1,
            12,
            0,
            0,
            0,
            TimeScale::TT,
        ))
    })
}

/// Heliocentric Earth, J2000 ecliptic & equinox, au, at `tau` TDB Julian millennia.
fn earth_heliocentric_ecliptic_j2000_au(tau: f64) -> Vector3<f64> {
    let mut pow = [1.0; MAX_ALPHA];
    for k in 1..MAX_ALPHA {
        pow[k] = pow[k - 1] * tau;
    }
    let mut r = [0.0; 3];
    for t in terms() {
        r[t.coord] += t.a_au * (t.b_rad + t.c_rad * tau).cos() * pow[t.alpha];
    }
    Vector3::new(r[0], r[1], r[2])
}

/// Geometric geocentric position of the Sun in GCRF, m (no light time, no aberration).
///
/// SPEC §7; truncated VSOP87A (see the module doc). Measured against JPL DE421
/// (`crates/sim/tests/env_ephemeris.rs`, 640 dates 1950–2050): direction max 2.1″,
/// RMS 0.7″; distance max ≈ 900 km (6e-6 relative). Validated span
/// [`super::VALID_FROM_YEAR`]–[`super::VALID_TO_YEAR`]; no check is made here (use
/// [`super::check_epoch`]).
pub fn sun_position_gcrf_m(epoch: Epoch) -> Vector3<f64> {
    let tau = julian_centuries_tdb(epoch) / 10.0;
    -(ecliptic_j2000_to_gcrf() * earth_heliocentric_ecliptic_j2000_au(tau)) * AU_M
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_parses() {
        let t = parse_table(TABLE).unwrap();
        assert_eq!(t.len(), 94);
        assert!(parse_table("x,9,1,2,3").is_err() && parse_table("w,0,1,2,3").is_err());
    }

    /// VSOP87A Earth from the check file `vsop87.chk` of Bretagnon & Francou (the values
    /// the `vsop87` crate's `tests/vsop87a_tests.rs` assert): JD 2451545.0 (J2000) and
    /// 2415020.0 (τ = −0.1). The truncation keeps |Δ| below its dropped-amplitude budget.
    #[test]
    fn earth_matches_the_vsop87_check_values() {
        let cases = [
            (
                0.0,
                Vector3::new(-0.177_135_458_6, 0.967_241_623_7, -0.000_003_9),
            ),
            (
                -0.1,
                Vector3::new(-0.188_307_964_9, 0.965_068_884_4, 0.000_215_0),
            ),
        ];
        for (tau, want) in cases {
            let r = earth_heliocentric_ecliptic_j2000_au(tau);
            assert!((r - want).norm() < 1.5e-5, "τ={tau}: {r} vs {want}");
        }
    }

    /// Kepler: the Earth's heliocentric distance stays within a(1 ± e), a = 1.000001 au,
    /// e = 0.0167 (with 1e-4 au for the Moon's wobble and planetary perturbations).
    #[test]
    fn distance_stays_between_perihelion_and_aphelion() {
        for k in 0..400 {
            let tau = -0.05 + 0.1 * f64::from(k) / 400.0;
            let d = earth_heliocentric_ecliptic_j2000_au(tau).norm();
            assert!((0.9833 - 1e-4..=1.0167 + 1e-4).contains(&d), "τ={tau}: {d}");
        }
    }
}
