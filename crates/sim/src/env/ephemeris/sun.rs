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
//! truncation stays at 2.1″ max (0.0006°) vs DE421 over 1950–2050, ≈ 17× inside the goal,
//! for ≈ 8k instructions a call; Meeus's low-accuracy ch. 25 formula sits right at 0.01°.
//! The 43 distinct frequencies C are integer combinations of eight VSOP87 mean motions
//! (column `args`), so e^{iCτ} comes from 8 `sin_cos` calls and complex products (plus 4
//! direct ones), not from 94 cosines.
use super::constants::AU_M;
use super::phasor::Cs;
use crate::env::frames::{ecliptic_of_date_to_gcrf, julian_centuries_tt};
use hifitime::{Epoch, TimeScale};
use nalgebra::{Matrix3, Vector3};
use std::sync::OnceLock;

/// The truncated VSOP87A Earth series (au, rad, rad/millennium); source in the file header.
const TABLE: &str = include_str!("../../../data/vsop87a_earth_truncated.csv");

/// Mean motions (rad per Julian millennium) of the VSOP87 arguments (Bretagnon & Francou
/// 1988: mean longitudes of Venus, the Earth, Mars, Jupiter, Saturn and the Moon's D, F,
/// l). The table's frequencies C are integer combinations of them (column `args`, checked
/// at parse time to 1e-8 rad/millennium), so e^{iCτ} is a product of powers of these
/// eight phasors.
const BASES: [(&str, f64); 8] = [
    ("Ve", 10_213.285_546_211),
    ("Ea", 6_283.075_849_991_4),
    ("Ma", 3_340.612_426_699_8),
    ("Ju", 529.690_965_094_6),
    ("Sa", 213.299_095_438),
    ("D", 77_713.771_468_120_5),
    ("F", 84_334.661_581_308_3),
    ("l", 83_286.914_269_553_6),
];

/// Largest |multiplier| of a base in `args`.
const MAX_K: usize = 8;

/// How the phasor e^{iCτ} of a frequency is formed.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// Product of up to three `(base index, multiplier)` powers (unused slots: k = 0).
    Combo([(usize, i8); 3]),
    /// One `sin_cos(C τ)` (the few frequencies that are no short combination).
    Direct(f64),
}

/// One term `A cos(B + C τ) τ^α = τ^α (A cos B · cos Cτ − A sin B · sin Cτ)` of
/// coordinate `coord` (0 = x, 1 = y, 2 = z); `freq` indexes the distinct frequencies.
#[derive(Debug, Clone, Copy)]
struct Term {
    coord: usize,
    alpha: usize,
    a_cos_b: f64,
    a_sin_b: f64,
    freq: usize,
}

/// Terms `terms[start..end]` all belong to coordinate `coord` and power `alpha`.
#[derive(Debug, Clone, Copy)]
struct Group {
    coord: usize,
    alpha: usize,
    start: usize,
    end: usize,
}

/// The parsed series: distinct frequencies, the terms that use them (sorted by coordinate
/// and power of τ) and the runs of equal (coordinate, power).
struct Series {
    phases: Vec<Phase>,
    terms: Vec<Term>,
    groups: Vec<Group>,
}

/// Highest power of τ in the embedded table, plus one.
const MAX_ALPHA: usize = 6;

/// Room for the distinct frequencies of the table (43 used); a power of two.
const MAX_FREQS: usize = 64;

fn parse_args(args: &str, c: f64) -> Result<Phase, String> {
    if args.trim().is_empty() {
        return Ok(Phase::Direct(c));
    }
    let mut combo = [(0usize, 0i8); 3];
    for (n, tok) in args.split_whitespace().enumerate() {
        if n >= combo.len() {
            return Err(format!("more than three arguments in `{args}`"));
        }
        let at = tok
            .find(['+', '-'])
            .ok_or_else(|| format!("bad args `{tok}`"))?;
        let base = BASES
            .iter()
            .position(|(name, _)| *name == &tok[..at])
            .ok_or_else(|| format!("unknown argument `{tok}`"))?;
        let k: i8 = tok[at..]
            .parse()
            .map_err(|_| format!("bad multiplier `{tok}`"))?;
        if k == 0 || usize::from(k.unsigned_abs()) > MAX_K {
            return Err(format!("multiplier out of range `{tok}`"));
        }
        combo[n] = (base, k);
    }
    let sum: f64 = combo.iter().map(|&(b, k)| f64::from(k) * BASES[b].1).sum();
    if (sum - c).abs() > 1e-8 {
        return Err(format!("`{args}` = {sum} rad/millennium, not C = {c}"));
    }
    Ok(Phase::Combo(combo))
}

fn parse_table(text: &str) -> Result<Series, String> {
    let mut series = Series {
        phases: Vec::new(),
        terms: Vec::new(),
        groups: Vec::new(),
    };
    let mut freqs: Vec<f64> = Vec::new();
    for (n, line) in text.lines().enumerate() {
        if line.starts_with('#') || line.starts_with("coord") || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        let bad = |why: &str| format!("line {}: `{line}` ({why})", n + 1);
        if f.len() != 6 {
            return Err(bad("6 fields expected"));
        }
        let coord = match f[0] {
            "x" => 0,
            "y" => 1,
            "z" => 2,
            _ => return Err(bad("coordinate x, y or z")),
        };
        let alpha: usize = f[1].parse().map_err(|_| bad("alpha"))?;
        if alpha >= MAX_ALPHA {
            return Err(bad("alpha too large"));
        }
        let num = |s: &str| s.parse::<f64>().map_err(|_| bad("number"));
        let (a, b, c) = (num(f[2])?, num(f[3])?, num(f[4])?);
        let freq = match freqs.iter().position(|&x| x == c) {
            Some(i) => i,
            None => {
                series
                    .phases
                    .push(parse_args(f[5], c).map_err(|e| bad(&e))?);
                freqs.push(c);
                freqs.len() - 1
            }
        };
        series.terms.push(Term {
            coord,
            alpha,
            a_cos_b: a * b.cos(),
            a_sin_b: a * b.sin(),
            freq,
        });
    }
    series.terms.sort_by_key(|t| (t.coord, t.alpha));
    for (i, t) in series.terms.iter().enumerate() {
        match series.groups.last_mut() {
            Some(g) if g.coord == t.coord && g.alpha == t.alpha => g.end = i + 1,
            _ => series.groups.push(Group {
                coord: t.coord,
                alpha: t.alpha,
                start: i,
                end: i + 1,
            }),
        }
    }
    Ok(series)
}

fn series() -> &'static Series {
    static SERIES: OnceLock<Series> = OnceLock::new();
    // The table is a checked-in build input; `tests::table_parses` guards it.
    SERIES.get_or_init(|| {
        let s = parse_table(TABLE).expect("embedded vsop87a_earth_truncated.csv");
        assert!(
            s.phases.len() <= MAX_FREQS,
            "vsop87a_earth_truncated.csv: too many frequencies"
        );
        s
    })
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
    // powers[b][k] = e^{i k n_b τ}, k = 0..=MAX_K.
    let mut powers = [[Cs::ONE; MAX_K + 1]; BASES.len()];
    for (p, (_, n)) in powers.iter_mut().zip(BASES) {
        p[1] = Cs::of(n * tau);
        for k in 2..=MAX_K {
            p[k] = p[k - 1].mul(p[1]);
        }
    }
    let s = series();
    let mut phasors = [Cs::ONE; MAX_FREQS];
    for (z, phase) in phasors.iter_mut().zip(&s.phases) {
        *z = match phase {
            Phase::Direct(c) => Cs::of(c * tau),
            Phase::Combo(combo) => combo.iter().fold(Cs::ONE, |z, &(b, k)| {
                let p = powers[b % BASES.len()][usize::from(k.unsigned_abs()) % (MAX_K + 1)];
                match k {
                    0 => z,
                    1.. => z.mul(p),
                    _ => z.mul(p.conj()),
                }
            }),
        };
    }
    let mut r = [0.0; 3];
    for g in &s.groups {
        let mut sum = 0.0;
        for t in &s.terms[g.start..g.end] {
            // MAX_FREQS is a power of two and `freq < MAX_FREQS` (checked at parse time).
            let z = phasors[t.freq & (MAX_FREQS - 1)];
            sum += t.a_cos_b * z.c - t.a_sin_b * z.s;
        }
        r[g.coord] += sum * pow[g.alpha];
    }
    Vector3::new(r[0], r[1], r[2])
}

/// Geometric geocentric position of the Sun in GCRF, m (no light time, no aberration).
///
/// SPEC §7; truncated VSOP87A (see the module doc). Measured against JPL DE421
/// (`crates/sim/tests/env_ephemeris.rs`, 640 dates 1950–2050): direction max 2.1″,
/// RMS 0.67″; distance max 870 km (6e-6 relative), RMS 280 km. Validated span
/// [`super::VALID_FROM_YEAR`]–[`super::VALID_TO_YEAR`]; no check is made here (use
/// [`super::check_epoch`]).
pub fn sun_position_gcrf_m(epoch: Epoch) -> Vector3<f64> {
    // TT for TDB (module doc of `ephemeris`: < 1e-4″).
    let tau = julian_centuries_tt(epoch) / 10.0;
    -(ecliptic_j2000_to_gcrf() * earth_heliocentric_ecliptic_j2000_au(tau)) * AU_M
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_parses() {
        let s = parse_table(TABLE).unwrap();
        assert_eq!((s.terms.len(), s.phases.len()), (94, 43));
        let direct = s
            .phases
            .iter()
            .filter(|p| matches!(p, Phase::Direct(_)))
            .count();
        assert_eq!(direct, 5); // C = 0 and the four frequencies without a short combination
        assert!(parse_table("x,9,1,2,3,").is_err() && parse_table("w,0,1,2,3,").is_err());
        // A combination that does not reproduce C is refused.
        assert!(parse_table("x,0,1,2,6283.0758499914,Ea+2").is_err());
        assert!(parse_table("x,0,1,2,6283.0758499914,Ea+1").is_ok());
        assert!(parse_table("x,0,1,2,6283.0758499914,Xy+1").is_err());
    }

    /// The phasor products reproduce `A cos(B + Cτ)` evaluated directly, term by term.
    #[test]
    fn phasor_products_equal_direct_cosines() {
        let raw: Vec<Vec<f64>> = TABLE
            .lines()
            .filter(|l| !l.starts_with('#') && !l.starts_with("coord"))
            .map(|l| {
                l.split(',')
                    .skip(1)
                    .take(4)
                    .map(|x| x.parse().unwrap())
                    .collect()
            })
            .collect();
        for tau in [-0.1, -0.03, 0.0, 0.017, 0.1] {
            let mut want = 0.0;
            for r in &raw {
                want += r[1] * (r[2] + r[3] * tau).cos() * tau.powi(r[0] as i32);
            }
            let got = earth_heliocentric_ecliptic_j2000_au(tau);
            // want sums x, y and z terms together: compare with the sum of the components.
            assert!((got.x + got.y + got.z - want).abs() < 1e-13, "τ={tau}");
        }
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
