//! IGRF-14 Gauss coefficients at an epoch: linear interpolation in time between the
//! 5-year epochs of the embedded table, and the predictive secular variation for
//! 2025.0–2030.0 (SPEC §11; IGRF-14, Alken et al. 2025).
//!
//! The epoch `Y.0` of the table is the instant `Y-01-01T00:00:00 UTC`; between two epochs
//! `g(t) = g_i + (g_{i+1} − g_i)(t − t_i)/(t_{i+1} − t_i)` in elapsed time (the
//! interpolation of `ppigrf`, which our reference values come from). The official IGRF
//! Fortran code interpolates in decimal years instead; the two differ by < 1 day in
//! 5 years, i.e. < 0.1 nT anywhere at the 2025–2030 rates of change. The 2030.0 column
//! is `g(2025) + 5 ġ`, so the last interval applies the 2025–2030 secular variation `ġ`.
//! Before 2000 the file has zeros at degrees 11–13 (IGRF is degree 10 there); 1995–2000
//! interpolates them from 0, as `ppigrf` does.
//!
//! Validity: `1900-01-01T00:00 UTC ≤ t ≤ 2030-01-01T00:00 UTC`, else
//! [`EnvError::OutOfRange`] naming `utc` (value in decimal years).
use super::legendre::{MAX_DEGREE, N_TRI, tri};
use super::shc::{SHC_NAME, ShcTable, parse_shc};
use crate::env::EnvError;
use hifitime::Epoch;
use std::sync::LazyLock;

/// The embedded IGRF-14 coefficient file (IAGA V-MOD, via `ppigrf` 2.1.0, MIT licence;
/// see `crates/sim/data/README.md`).
pub const IGRF14_SHC: &str = include_str!("../../../data/igrf14.shc");

/// Allowed dates, as the error message gives them.
pub const IGRF14_VALIDITY: &str =
    "[1900-01-01T00:00:00, 2030-01-01T00:00:00] UTC (decimal years [1900.0, 2030.0])";

/// The parsed table with its epochs as instants (TAI seconds since J1900).
#[derive(Debug)]
struct Igrf14 {
    table: ShcTable,
    epochs_tai_s: Vec<f64>,
    /// Per interval `i`: `g_{i+1} − g_i`, `h_{i+1} − h_i` (nT).
    dg_nt: Vec<[f64; N_TRI]>,
    dh_nt: Vec<[f64; N_TRI]>,
}

fn differences(c: &[[f64; N_TRI]]) -> Vec<[f64; N_TRI]> {
    c.windows(2)
        .map(|w| std::array::from_fn(|k| w[1][k] - w[0][k]))
        .collect()
}

fn load() -> Result<Igrf14, EnvError> {
    let table = parse_shc(IGRF14_SHC)?;
    let mut epochs_tai_s = Vec::with_capacity(table.epochs_year.len());
    for &y in &table.epochs_year {
        if y.fract() != 0.0 || !(1800.0..=2200.0).contains(&y) {
            return Err(EnvError::Data {
                name: SHC_NAME,
                reason: format!("epoch {y} is not a whole year in 1800–2200"),
            });
        }
        epochs_tai_s.push(Epoch::from_gregorian_utc_at_midnight(y as i32, 1, 1).to_tai_seconds());
    }
    let (dg_nt, dh_nt) = (differences(&table.g_nt), differences(&table.h_nt));
    Ok(Igrf14 {
        table,
        epochs_tai_s,
        dg_nt,
        dh_nt,
    })
}

static IGRF14: LazyLock<Result<Igrf14, EnvError>> = LazyLock::new(load);

/// Schmidt semi-normalised Gauss coefficients `g_n^m`, `h_n^m` (nT) at one epoch.
#[derive(Debug, Clone, PartialEq)]
pub struct GaussCoefficients {
    /// `g_n^m` at [`tri`]`(n, m)` (nT).
    pub g_nt: [f64; N_TRI],
    /// `h_n^m` at [`tri`]`(n, m)` (nT); 0 for `m = 0`.
    pub h_nt: [f64; N_TRI],
}

/// Gauss coefficients by triangular index (nT), for the synthesis.
pub trait Coefficients {
    /// `(g_n^m, h_n^m)` at [`tri`]`(n, m)`.
    fn gh(&self, k: usize) -> (f64, f64);
}

impl Coefficients for GaussCoefficients {
    #[inline]
    fn gh(&self, k: usize) -> (f64, f64) {
        (self.g_nt[k], self.h_nt[k])
    }
}

/// The coefficients at one epoch as `c_i + w (c_{i+1} − c_i)`, evaluated term by term
/// (no table is built: the fast path of the synthesis).
#[derive(Debug, Clone, Copy)]
pub struct CoefficientInterval {
    g0: &'static [f64; N_TRI],
    dg: &'static [f64; N_TRI],
    h0: &'static [f64; N_TRI],
    dh: &'static [f64; N_TRI],
    w: f64,
}

impl Coefficients for CoefficientInterval {
    #[inline]
    fn gh(&self, k: usize) -> (f64, f64) {
        (
            self.g0[k] + self.w * self.dg[k],
            self.h0[k] + self.w * self.dh[k],
        )
    }
}

impl CoefficientInterval {
    /// The full table at this epoch.
    pub fn coefficients(&self) -> GaussCoefficients {
        let mut c = GaussCoefficients {
            g_nt: [0.0; N_TRI],
            h_nt: [0.0; N_TRI],
        };
        for k in 0..N_TRI {
            (c.g_nt[k], c.h_nt[k]) = self.gh(k);
        }
        c
    }
}

impl GaussCoefficients {
    /// `g_n^m` (nT), `1 ≤ n ≤ 13`, `m ≤ n` (0 outside).
    pub fn g(&self, n: usize, m: usize) -> f64 {
        if n <= MAX_DEGREE && m <= n {
            self.g_nt[tri(n, m)]
        } else {
            0.0
        }
    }
    /// `h_n^m` (nT), `1 ≤ n ≤ 13`, `m ≤ n` (0 outside).
    pub fn h(&self, n: usize, m: usize) -> f64 {
        if n <= MAX_DEGREE && m <= n {
            self.h_nt[tri(n, m)]
        } else {
            0.0
        }
    }
}

fn decimal_year(model: &Igrf14, t: f64) -> f64 {
    let (e, y) = (&model.epochs_tai_s, &model.table.epochs_year);
    let last = e.len() - 1;
    let i = match e.iter().rposition(|&ei| ei <= t) {
        Some(i) => i.min(last - 1),
        None => 0,
    };
    y[i] + (y[i + 1] - y[i]) * (t - e[i]) / (e[i + 1] - e[i])
}

/// The IGRF-14 coefficients at `epoch` (see the module documentation).
pub fn igrf14_coefficients(epoch: Epoch) -> Result<GaussCoefficients, EnvError> {
    Ok(igrf14_interval(epoch)?.coefficients())
}

/// The interpolation interval and weight of `epoch` (the same errors as
/// [`igrf14_coefficients`]).
pub fn igrf14_interval(epoch: Epoch) -> Result<CoefficientInterval, EnvError> {
    let model: &'static Igrf14 = IGRF14.as_ref().map_err(Clone::clone)?;
    let e = &model.epochs_tai_s;
    let t = epoch.to_tai_seconds();
    let last = e.len() - 1;
    if !(t >= e[0] && t <= e[last]) {
        return Err(EnvError::OutOfRange {
            argument: "utc",
            value: decimal_year(model, t),
            allowed: IGRF14_VALIDITY.to_string(),
        });
    }
    // Interval i with e[i] ≤ t ≤ e[i+1] (the last one includes 2030.0).
    let i = e[1..last].partition_point(|&ei| ei <= t);
    Ok(CoefficientInterval {
        g0: &model.table.g_nt[i],
        dg: &model.dg_nt[i],
        h0: &model.table.h_nt[i],
        dh: &model.dh_nt[i],
        w: (t - e[i]) / (e[i + 1] - e[i]),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn utc(y: i32, mo: u8, d: u8) -> Epoch {
        Epoch::from_gregorian_utc_at_midnight(y, mo, d)
    }

    #[test]
    fn epochs_reproduce_the_table_and_midpoints_interpolate() {
        // IGRF-14 published values (nT): 1900 g10 = −31543, 2025 g10 = −29350.0.
        assert_eq!(
            igrf14_coefficients(utc(1900, 1, 1)).unwrap().g(1, 0),
            -31543.0
        );
        assert_eq!(
            igrf14_coefficients(utc(2025, 1, 1)).unwrap().g(1, 0),
            -29350.0
        );
        // 2000 h11 = 5186.1, 2005 h11 = 5077.99: mid-interval = average (to < 1 day/5 yr).
        let mid = Epoch::from_tai_seconds(
            0.5 * (utc(2000, 1, 1).to_tai_seconds() + utc(2005, 1, 1).to_tai_seconds()),
        );
        let h11 = igrf14_coefficients(mid).unwrap().h(1, 1);
        assert!((h11 - 0.5 * (5186.1 + 5077.99)).abs() < 1e-9, "{h11}");
    }

    /// The 2025–2030 predictive secular variation of IGRF-14 (published, nT/yr):
    /// ġ10 = 12.6, ġ11 = 10.0, ḣ11 = −21.5: at 2030.0 the coefficients are g(2025) + 5 ġ.
    #[test]
    fn secular_variation_2025_2030() {
        let c = igrf14_coefficients(utc(2030, 1, 1)).unwrap();
        assert!((c.g(1, 0) - (-29350.0 + 5.0 * 12.6)).abs() < 1e-9);
        assert!((c.g(1, 1) - (-1410.3 + 5.0 * 10.0)).abs() < 1e-9);
        assert!((c.h(1, 1) - (4545.5 - 5.0 * 21.5)).abs() < 1e-9);
        // Degree 11 before 2000 is absent (IGRF is degree 10 until 1995 inclusive).
        assert_eq!(igrf14_coefficients(utc(1994, 6, 1)).unwrap().g(11, 0), 0.0);
    }

    #[test]
    fn dates_outside_1900_2030_name_utc() {
        for e in [utc(1899, 12, 31), utc(2030, 1, 2), utc(2100, 1, 1)] {
            let err = igrf14_coefficients(e).unwrap_err();
            let EnvError::OutOfRange {
                argument, value, ..
            } = &err
            else {
                panic!("{err}")
            };
            assert_eq!(*argument, "utc");
            assert!(!(1900.0..=2030.0).contains(value), "{value}");
            assert!(err.to_string().contains("1900-01-01"), "{err}");
        }
        let v = match igrf14_coefficients(utc(2031, 1, 1)).unwrap_err() {
            EnvError::OutOfRange { value, .. } => value,
            e => panic!("{e}"),
        };
        assert!((v - 2031.0).abs() < 0.01, "{v}");
    }
}
