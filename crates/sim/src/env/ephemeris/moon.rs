//! Geometric geocentric position of the Moon: Meeus, *Astronomical Algorithms*, 2nd ed.
//! (Willmann-Bell 1998), chapter 47 — the ELP-2000/82 theory of Chapront-Touzé & Chapront
//! truncated to the 60 + 60 periodic terms of table 47.A (longitude Σl, distance Σr) and the
//! 60 of table 47.B (latitude Σb), with the eccentricity factor E on terms in M and the
//! additive terms in A1, A2, A3 (Venus, Jupiter, flattening of the Earth).
//!
//! The tables are embedded from `crates/sim/data/meeus_moon_47.csv`. Each periodic term
//! `E^|m| sin/cos(d D + m M + m′ M′ + f F)` is one complex product of an entry of a
//! (D, M) table and one of an (M′, F) table, both built from the multiples of the four
//! fundamental arguments (six `sin_cos` and two `sin` calls in all, not 180).
//!
//! Meeus's λ, β are referred to the mean ecliptic and equinox of date; the mean longitude
//! L′ includes the constant light-time term −0.70″ (Meeus p. 338), which we remove to get
//! the geometric position; then GCRF = `ecliptic_of_date_to_gcrf(epoch)` · r_ecl.
use super::phasor::Cs;
use crate::env::frames::{ecliptic_of_date_to_gcrf, julian_centuries_tt};
use hifitime::Epoch;
use nalgebra::Vector3;
use std::sync::OnceLock;

/// Tables 47.A and 47.B of Meeus (source and transcription check in the file header).
const TABLE: &str = include_str!("../../../data/meeus_moon_47.csv");

/// Meeus's constant light-time term of L′ (p. 338), degrees (0.70″).
const LIGHT_TIME_DEG: f64 = 0.70 / 3600.0;

/// Ranges of the multipliers in tables 47.A/47.B: D 0..=4, M −2..=2, M′ −4..=4, F −3..=3.
const D_MAX: i8 = 4;
const M_MAX: i8 = 2;
const MP_MAX: i8 = 4;
const F_MAX: i8 = 3;
/// Entries of the (D, M) and (M′, F) product tables.
const N_DM: usize = ((D_MAX + 1) * (2 * M_MAX + 1)) as usize;
const N_MPF: usize = ((2 * MP_MAX + 1) * (2 * F_MAX + 1)) as usize;

/// `e^{i k x}` for k = −n..=n, index k + n.
fn multiples<const L: usize>(x_rad: f64) -> [Cs; L] {
    let n = L / 2;
    let mut m = [Cs::ONE; L];
    let one = Cs::of(x_rad);
    for k in 1..=n {
        m[n + k] = m[n + k - 1].mul(one);
        m[n - k] = m[n + k].conj();
    }
    m
}

/// One periodic term: its indices in the (D, M) and (M′, F) product tables and its
/// sine/cosine coefficients; `sin/cos(dD + mM + m′M′ + fF) E^|m|` = Im/Re of
/// `dm[i_dm] · mpf[i_mpf]`.
#[derive(Debug, Clone, Copy)]
struct Term {
    i_dm: usize,
    i_mpf: usize,
    coef_sin: f64,
    coef_cos: f64,
}

/// Table 47.A (Σl in 1e-6°, Σr in 1e-3 km) and table 47.B (Σb in 1e-6°).
struct Tables {
    lr: Vec<Term>,
    b: Vec<Term>,
}

fn parse_tables(text: &str) -> Result<Tables, String> {
    let (mut lr, mut b) = (Vec::new(), Vec::new());
    for (n, line) in text.lines().enumerate() {
        if line.starts_with('#') || line.starts_with("table") || line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        let bad = || format!("line {}: `{line}`", n + 1);
        if f.len() != 7 {
            return Err(bad());
        }
        let int = |s: &str, lo: i8, hi: i8| match s.parse::<i8>() {
            Ok(k) if (lo..=hi).contains(&k) => Ok(k),
            _ => Err(bad()),
        };
        let d = int(f[1], 0, D_MAX)?;
        let m = int(f[2], -M_MAX, M_MAX)?;
        let mp = int(f[3], -MP_MAX, MP_MAX)?;
        let ff = int(f[4], -F_MAX, F_MAX)?;
        let num = |s: &str| s.parse::<f64>().map_err(|_| bad());
        let term = Term {
            i_dm: dm_index(d, m),
            i_mpf: mpf_index(mp, ff),
            coef_sin: num(f[5])?,
            coef_cos: num(f[6])?,
        };
        match f[0] {
            "lr" => lr.push(term),
            "b" => b.push(term),
            _ => return Err(bad()),
        }
    }
    Ok(Tables { lr, b })
}

fn dm_index(d: i8, m: i8) -> usize {
    (d as usize) * (2 * M_MAX as usize + 1) + (m + M_MAX) as usize
}

fn mpf_index(mp: i8, f: i8) -> usize {
    ((mp + MP_MAX) as usize) * (2 * F_MAX as usize + 1) + (f + F_MAX) as usize
}

/// `e^{i(dD + mM)} E^|m|` for every (d, m) of the tables, indexed by [`dm_index`].
fn dm_table(d_rad: f64, m_rad: f64, e: f64) -> [Cs; N_DM] {
    let dd: [Cs; (2 * D_MAX + 1) as usize] = multiples(d_rad);
    let mm: [Cs; (2 * M_MAX + 1) as usize] = multiples(m_rad);
    let e_pow = [e * e, e, 1.0, e, e * e];
    let mut out = [Cs::ONE; N_DM];
    for d in 0..=D_MAX {
        for m in -M_MAX..=M_MAX {
            let z = dd[(d + D_MAX) as usize].mul(mm[(m + M_MAX) as usize]);
            let k = e_pow[(m + M_MAX) as usize];
            out[dm_index(d, m)] = Cs {
                c: z.c * k,
                s: z.s * k,
            };
        }
    }
    out
}

/// `e^{i(m′M′ + fF)}` for every (m′, f) of the tables, indexed by [`mpf_index`].
fn mpf_table(mp_rad: f64, f_rad: f64) -> [Cs; N_MPF] {
    let mm: [Cs; (2 * MP_MAX + 1) as usize] = multiples(mp_rad);
    let ff: [Cs; (2 * F_MAX + 1) as usize] = multiples(f_rad);
    let mut out = [Cs::ONE; N_MPF];
    for mp in -MP_MAX..=MP_MAX {
        for f in -F_MAX..=F_MAX {
            out[mpf_index(mp, f)] = mm[(mp + MP_MAX) as usize].mul(ff[(f + F_MAX) as usize]);
        }
    }
    out
}

fn tables() -> &'static Tables {
    static T: OnceLock<Tables> = OnceLock::new();
    // The table is a checked-in build input; `tests::tables_parse` guards it.
    T.get_or_init(|| parse_tables(TABLE).expect("embedded meeus_moon_47.csv"))
}

/// Meeus's chapter-47 quantities at `t` Julian centuries (TDB) from J2000 (the
/// intermediate sums are read by the example-47.a test).
#[derive(Debug, Clone, Copy)]
#[cfg_attr(not(test), allow(dead_code))]
pub(crate) struct Meeus47 {
    /// Mean longitude L′ (degrees, reduced to [0, 360)).
    pub mean_lon_deg: f64,
    /// Σl (1e-6°), Σb (1e-6°), Σr (1e-3 km), additive terms included.
    pub sigma_l: f64,
    pub sigma_b: f64,
    pub sigma_r: f64,
    /// λ, β (degrees, mean ecliptic & equinox of date, with Meeus's light-time term) and
    /// Δ (km, centre to centre).
    pub lon_deg: f64,
    pub lat_deg: f64,
    pub dist_km: f64,
}

fn poly_deg(t: f64, c: [f64; 5]) -> f64 {
    (c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * c[4])))).rem_euclid(360.0)
}

/// Meeus eqs. 47.1–47.6 and tables 47.A/47.B.
pub(crate) fn meeus47(t: f64) -> Meeus47 {
    let lp = poly_deg(
        t,
        [
            218.316_447_7,
            481_267.881_234_21,
            -0.001_578_6,
            1.0 / 538_841.0,
            -1.0 / 65_194_000.0,
        ],
    );
    let d = poly_deg(
        t,
        [
            297.850_192_1,
            445_267.111_403_4,
            -0.001_881_9,
            1.0 / 545_868.0,
            -1.0 / 113_065_000.0,
        ],
    );
    let m = poly_deg(
        t,
        [
            357.529_109_2,
            35_999.050_290_9,
            -0.000_153_6,
            1.0 / 24_490_000.0,
            0.0,
        ],
    );
    let mp = poly_deg(
        t,
        [
            134.963_396_4,
            477_198.867_505_5,
            0.008_741_4,
            1.0 / 69_699.0,
            -1.0 / 14_712_000.0,
        ],
    );
    let f = poly_deg(
        t,
        [
            93.272_095_0,
            483_202.017_523_3,
            -0.003_653_9,
            -1.0 / 3_526_000.0,
            1.0 / 863_310_000.0,
        ],
    );
    let a1 = (119.75 + 131.849 * t).to_radians();
    let a2 = (53.09 + 479_264.290 * t).to_radians();
    let a3 = (313.45 + 481_266.484 * t).to_radians();
    let e = 1.0 - t * (0.002_516 + t * 0.000_007_4);
    let dm = dm_table(d.to_radians(), m.to_radians(), e);
    let mpf = mpf_table(mp.to_radians(), f.to_radians());
    let tab = tables();
    let (mut sl, mut sr, mut sb) = (0.0, 0.0, 0.0);
    for term in &tab.lr {
        let z = dm[term.i_dm].mul(mpf[term.i_mpf]);
        sl += term.coef_sin * z.s;
        sr += term.coef_cos * z.c;
    }
    for term in &tab.b {
        sb += term.coef_sin * dm[term.i_dm].mul(mpf[term.i_mpf]).s;
    }
    // Additive terms (Meeus p. 338): A1 Venus, A2 Jupiter, L′ − F and the others the
    // flattening of the Earth.
    let lp_cs = Cs::of(lp.to_radians());
    let a1_cs = Cs::of(a1);
    let f_cs = mpf[mpf_index(0, 1)];
    let mp_cs = mpf[mpf_index(1, 0)];
    sl += 3958.0 * a1_cs.s + 1962.0 * lp_cs.mul(f_cs.conj()).s + 318.0 * a2.sin();
    sb += -2235.0 * lp_cs.s
        + 382.0 * a3.sin()
        + 175.0 * a1_cs.mul(f_cs.conj()).s
        + 175.0 * a1_cs.mul(f_cs).s
        + 127.0 * lp_cs.mul(mp_cs.conj()).s
        - 115.0 * lp_cs.mul(mp_cs).s;
    Meeus47 {
        mean_lon_deg: lp,
        sigma_l: sl,
        sigma_b: sb,
        sigma_r: sr,
        lon_deg: lp + sl * 1e-6,
        lat_deg: sb * 1e-6,
        dist_km: 385_000.56 + sr * 1e-3,
    }
}

/// Geometric geocentric position of the Moon in GCRF, m (no light time, no aberration).
///
/// SPEC §7; Meeus ch. 47 (see the module doc), evaluated at TT (for TDB: < 1e-3″).
/// Measured against JPL
/// DE421 (`crates/sim/tests/env_ephemeris.rs`, 640 dates 1950–2050): direction 12.3″ max,
/// 3.0″ RMS; distance 12.2 km max, 3.0 km RMS. Validated span [`super::VALID_FROM_YEAR`]–
/// [`super::VALID_TO_YEAR`]; no check is made here (use [`super::check_epoch`]).
pub fn moon_position_gcrf_m(epoch: Epoch) -> Vector3<f64> {
    let m = meeus47(julian_centuries_tt(epoch));
    let lon = (m.lon_deg + LIGHT_TIME_DEG).to_radians();
    let lat = m.lat_deg.to_radians();
    let (sl, cl) = lon.sin_cos();
    let (sb, cb) = lat.sin_cos();
    let r_ecl_m = Vector3::new(cb * cl, cb * sl, sb) * (m.dist_km * 1e3);
    ecliptic_of_date_to_gcrf(epoch) * r_ecl_m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_parse() {
        let t = parse_tables(TABLE).unwrap();
        assert_eq!((t.lr.len(), t.b.len()), (60, 60));
        assert!(
            parse_tables("lr,5,0,0,0,1,2").is_err()
                && parse_tables("b,0,3,0,0,1,0").is_err()
                && parse_tables("q,0,0,0,0,1,2").is_err()
        );
    }

    /// Meeus example 47.a: 1992 April 12, 0h TD (JDE 2448724.5). The book gives
    /// L′ = 134.290182°, Σl = −1 127 527, Σb = −3 229 126, Σr = −16 590 875,
    /// λ = 133.162655°, β = −3.229126°, Δ = 368 409.7 km.
    #[test]
    fn reproduces_meeus_example_47a() {
        let t = (2_448_724.5 - 2_451_545.0) / 36_525.0;
        let m = meeus47(t);
        assert!(
            (m.mean_lon_deg - 134.290_182).abs() < 2e-6,
            "{}",
            m.mean_lon_deg
        );
        assert!((m.sigma_l - -1_127_527.0).abs() < 1.0, "Σl {}", m.sigma_l);
        assert!((m.sigma_b - -3_229_126.0).abs() < 1.0, "Σb {}", m.sigma_b);
        assert!((m.sigma_r - -16_590_875.0).abs() < 1.0, "Σr {}", m.sigma_r);
        assert!((m.lon_deg - 133.162_655).abs() < 2e-6, "λ {}", m.lon_deg);
        assert!((m.lat_deg - -3.229_126).abs() < 2e-6, "β {}", m.lat_deg);
        assert!((m.dist_km - 368_409.7).abs() < 0.1, "Δ {}", m.dist_km);
    }

    /// The product tables agree with direct sines/cosines of the argument (E = 1).
    #[test]
    fn product_tables_equal_direct_trigonometry() {
        let x = [1.234_f64, -2.5, 0.3, 5.9];
        let (dm, mpf) = (dm_table(x[0], x[1], 1.0), mpf_table(x[2], x[3]));
        for k in [
            [2i8, -1, -1, 0],
            [4, 0, -3, 0],
            [0, 2, 1, 0],
            [2, 0, 0, -3],
            [1, -2, 4, 3],
        ] {
            let z = dm[dm_index(k[0], k[1])].mul(mpf[mpf_index(k[2], k[3])]);
            let arg: f64 = (0..4).map(|i| f64::from(k[i]) * x[i]).sum();
            assert!((z.s - arg.sin()).abs() < 1e-14 && (z.c - arg.cos()).abs() < 1e-14);
        }
        // E enters as E^|m|.
        let dm_e = dm_table(x[0], x[1], 0.5);
        assert!((dm_e[dm_index(3, -2)].c - 0.25 * dm[dm_index(3, -2)].c).abs() < 1e-15);
    }
}
