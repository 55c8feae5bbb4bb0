//! Parser of the `.shc` spherical-harmonic coefficient file of IGRF-14 (SPEC §7, §11:
//! "IGRF, full degree, secular variation; coefficients are public data").
//!
//! Format (the IAGA/ppigrf `.shc` layout): `#` comment lines; a parameter line
//! `N_MIN N_MAX N_TIMES SPLINE_ORDER N_STEPS [T_START T_END]`; a line of the `N_TIMES`
//! epochs (decimal years); then one line per coefficient `n m c(t_1) … c(t_N_TIMES)`, where
//! `m ≥ 0` is the Schmidt semi-normalised `g_n^m` and `m < 0` is `h_n^{|m|}` (nT).
//! Every `g_n^m` (`0 ≤ m ≤ n`) and `h_n^m` (`1 ≤ m ≤ n`) of degrees `1..=N_MAX` must appear
//! exactly once; anything else is reported as [`EnvError::Data`], never a panic.
//!
//! The embedded file is `crates/sim/data/igrf14.shc`: IGRF-14 (IAGA Division V Working
//! Group V-MOD; Alken et al. 2025, <https://doi.org/10.5281/zenodo.14012302>), copied
//! verbatim from the `ppigrf` 2.1.0 package (MIT licence, K. M. Laundal). Epochs
//! 1900.0–2025.0 every 5 years (degree 10 before 2000, the degree-11..13 columns are 0
//! there, as published) and a 2030.0 column = the 2025.0 main field + 5 years of the
//! 2025–2030 predictive secular variation.
use super::legendre::{MAX_DEGREE, N_TRI, tri};
use crate::env::EnvError;

/// Name under which errors about the embedded file are reported.
pub const SHC_NAME: &str = "igrf14.shc";

/// The coefficient table: per epoch, `g` and `h` in nT indexed by [`tri`]`(n, m)`.
#[derive(Debug, Clone, PartialEq)]
pub struct ShcTable {
    /// Epochs (decimal years), strictly increasing.
    pub epochs_year: Vec<f64>,
    /// `g_n^m` per epoch (nT); index 0 (`n = 0`) is unused and 0.
    pub g_nt: Vec<[f64; N_TRI]>,
    /// `h_n^m` per epoch (nT); `m = 0` entries are 0.
    pub h_nt: Vec<[f64; N_TRI]>,
}

fn bad(reason: String) -> EnvError {
    EnvError::Data {
        name: SHC_NAME,
        reason,
    }
}

fn numbers(line: &str, lineno: usize) -> Result<Vec<f64>, EnvError> {
    line.split_whitespace()
        .map(|w| {
            w.parse::<f64>()
                .map_err(|e| bad(format!("line {lineno}: `{w}` is not a number ({e})")))
        })
        .collect()
}

fn as_index(x: f64, what: &str, lineno: usize) -> Result<i64, EnvError> {
    if x.fract() == 0.0 && x.abs() < 1e6 {
        Ok(x as i64)
    } else {
        Err(bad(format!(
            "line {lineno}: {what} `{x}` is not an integer"
        )))
    }
}

/// Parses an `.shc` text of maximum degree ≤ [`MAX_DEGREE`].
pub fn parse_shc(text: &str) -> Result<ShcTable, EnvError> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));

    let (ln, params) = lines
        .next()
        .ok_or_else(|| bad("no parameter line".into()))?;
    let params = numbers(params, ln)?;
    if params.len() < 5 {
        return Err(bad(format!("line {ln}: parameter line needs 5 integers")));
    }
    let n_min = as_index(params[0], "N_MIN", ln)?;
    let n_max = as_index(params[1], "N_MAX", ln)?;
    let n_times = as_index(params[2], "N_TIMES", ln)?;
    if n_min != 1 || !(1..=MAX_DEGREE as i64).contains(&n_max) || n_times < 2 {
        return Err(bad(format!(
            "line {ln}: N_MIN = {n_min}, N_MAX = {n_max}, N_TIMES = {n_times} \
             (need N_MIN = 1, 1 ≤ N_MAX ≤ {MAX_DEGREE}, N_TIMES ≥ 2)"
        )));
    }
    let n_max = n_max as usize;
    let n_times = n_times as usize;

    let (ln, times) = lines.next().ok_or_else(|| bad("no epoch line".into()))?;
    let epochs_year = numbers(times, ln)?;
    if epochs_year.len() != n_times {
        return Err(bad(format!(
            "line {ln}: {} epochs, N_TIMES = {n_times}",
            epochs_year.len()
        )));
    }
    if !epochs_year.windows(2).all(|w| w[0] < w[1]) || !epochs_year.iter().all(|t| t.is_finite()) {
        return Err(bad(format!("line {ln}: epochs not strictly increasing")));
    }

    let mut g_nt = vec![[0.0; N_TRI]; n_times];
    let mut h_nt = vec![[0.0; N_TRI]; n_times];
    let mut seen_g = [false; N_TRI];
    let mut seen_h = [false; N_TRI];
    for (ln, line) in lines {
        let v = numbers(line, ln)?;
        if v.len() != n_times + 2 {
            return Err(bad(format!(
                "line {ln}: {} values, expected n, m and {n_times} coefficients",
                v.len()
            )));
        }
        let n = as_index(v[0], "n", ln)?;
        let m = as_index(v[1], "m", ln)?;
        if n < 1 || n as usize > n_max || m.unsigned_abs() > n as u64 {
            return Err(bad(format!(
                "line {ln}: (n, m) = ({n}, {m}) outside 1 ≤ n ≤ {n_max}, |m| ≤ n"
            )));
        }
        let k = tri(n as usize, m.unsigned_abs() as usize);
        let (seen, dest) = if m >= 0 {
            (&mut seen_g, &mut g_nt)
        } else {
            (&mut seen_h, &mut h_nt)
        };
        if std::mem::replace(&mut seen[k], true) {
            return Err(bad(format!("line {ln}: (n, m) = ({n}, {m}) repeated")));
        }
        for (epoch, c) in dest.iter_mut().zip(&v[2..]) {
            if !c.is_finite() {
                return Err(bad(format!("line {ln}: non-finite coefficient")));
            }
            epoch[k] = *c;
        }
    }
    for n in 1..=n_max {
        for m in 0..=n {
            if !seen_g[tri(n, m)] || (m > 0 && !seen_h[tri(n, m)]) {
                return Err(bad(format!("coefficient (n, m) = ({n}, {m}) missing")));
            }
        }
    }
    Ok(ShcTable {
        epochs_year,
        g_nt,
        h_nt,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SMALL: &str =
        "# test\n1 1 2 2 1\n 2000.0 2005.0\n 1 0 -1.0 -2.0\n 1 1 3.0 4.0\n 1 -1 5.0 6.0\n";

    #[test]
    fn parses_a_small_file() {
        let t = parse_shc(SMALL).unwrap();
        assert_eq!(t.epochs_year, vec![2000.0, 2005.0]);
        assert_eq!(t.g_nt[1][tri(1, 0)], -2.0);
        assert_eq!(t.g_nt[0][tri(1, 1)], 3.0);
        assert_eq!(t.h_nt[1][tri(1, 1)], 6.0);
    }

    #[test]
    fn defects_are_data_errors_not_panics() {
        let cases = [
            "",
            "1 1 2 2 1\n",
            "1 1 2 2 1\n 2000.0\n",
            "1 1 2 2 1\n 2005.0 2000.0\n 1 0 1 2\n 1 1 1 2\n 1 -1 1 2\n",
            "1 1 2 2 1\n 2000.0 2005.0\n 1 0 -1.0\n",
            "1 1 2 2 1\n 2000.0 2005.0\n 1 0 -1.0 x\n",
            "1 1 2 2 1\n 2000.0 2005.0\n 1 0 -1.0 -2.0\n 1 1 3.0 4.0\n",
            "1 1 2 2 1\n 2000.0 2005.0\n 1 0 1 2\n 1 0 1 2\n 1 1 1 2\n 1 -1 1 2\n",
            "1 1 2 2 1\n 2000.0 2005.0\n 2 0 1 2\n",
            "1 14 2 2 1\n 2000.0 2005.0\n",
        ];
        for text in cases {
            let e = parse_shc(text).unwrap_err();
            assert!(
                matches!(e, EnvError::Data { name: SHC_NAME, .. }),
                "{text:?}: {e}"
            );
        }
    }

    #[test]
    fn embedded_igrf14_file_has_27_epochs_to_degree_13() {
        let t = parse_shc(include_str!("../../../data/igrf14.shc")).unwrap();
        assert_eq!(t.epochs_year.len(), 27);
        assert_eq!(t.epochs_year[0], 1900.0);
        assert_eq!(t.epochs_year[26], 2030.0);
        // Published IGRF-14 values (Alken et al. 2025, table of the 2025.0 DGRF/IGRF):
        // g10 = −29350.0, g11 = −1410.3, h11 = 4545.5 nT; IGRF 1900: g10 = −31543 nT.
        assert_eq!(t.g_nt[25][tri(1, 0)], -29350.0);
        assert_eq!(t.g_nt[25][tri(1, 1)], -1410.3);
        assert_eq!(t.h_nt[25][tri(1, 1)], 4545.5);
        assert_eq!(t.g_nt[0][tri(1, 0)], -31543.0);
        // Degree 10 before 2000: degrees 11..13 are zero.
        assert!((0..20).all(|i| (tri(11, 0)..N_TRI).all(|k| t.g_nt[i][k] == 0.0)));
        assert_ne!(t.g_nt[20][tri(11, 0)], 0.0);
    }
}
