//! Schmidt semi-normalised associated Legendre functions `P_n^m(cos θ)`, their colatitude
//! derivatives `dP_n^m/dθ`, and the pole-safe quotients `P_n^m / sin θ` (SPEC §11, the
//! geomagnetic field of IGRF).
//!
//! Recursion (Wertz, *Spacecraft Attitude Determination and Control*, 1978, App. H; the
//! same as `ppigrf.get_legendre` and the IGRF reference synthesis): in Gauss normalisation
//! `P^{0,0} = 1`, `P^{n,n} = sin θ P^{n−1,n−1}`,
//! `P^{n,m} = cos θ P^{n−1,m} − K^{n,m} P^{n−2,m}`, `K^{n,m} = ((n−1)² − m²)/((2n−1)(2n−3))`,
//! differentiated term by term for `dP/dθ`; Schmidt semi-normalisation multiplies by
//! `S_{n,0} = S_{n−1,0} (2n−1)/n`, `S_{n,m} = S_{n,m−1} √((n−m+1)(δ_{m1}+1)/(n+m))`.
//!
//! The quotient `Q^{n,m} = P^{n,m}/sin θ` (`m ≥ 1`) obeys the same three-term recursion in
//! `n` (its coefficients depend on `cos θ` only) from `Q^{1,1} = 1`,
//! `Q^{n,n} = sin θ Q^{n−1,n−1}`, so the east component `B_φ ∝ Σ m P_n^m / sin θ` has no
//! `0/0` at the geographic poles.
use std::sync::LazyLock;

/// Highest degree of IGRF-14.
pub const MAX_DEGREE: usize = 13;
/// Number of `(n, m)` pairs with `0 ≤ m ≤ n ≤ MAX_DEGREE`.
pub const N_TRI: usize = (MAX_DEGREE + 1) * (MAX_DEGREE + 2) / 2;

/// Triangular index of `(n, m)`, `0 ≤ m ≤ n ≤ MAX_DEGREE`.
#[inline]
pub const fn tri(n: usize, m: usize) -> usize {
    n * (n + 1) / 2 + m
}

/// Recursion constants `K^{n,m}` and Schmidt factors `S_{n,m}`.
struct Constants {
    k: [f64; N_TRI],
    s: [f64; N_TRI],
}

static CONSTANTS: LazyLock<Constants> = LazyLock::new(|| {
    let mut k = [0.0; N_TRI];
    let mut s = [0.0; N_TRI];
    s[0] = 1.0;
    for n in 1..=MAX_DEGREE {
        let nf = n as f64;
        for m in 0..=n {
            let mf = m as f64;
            if n > 1 {
                k[tri(n, m)] =
                    ((nf - 1.0).powi(2) - mf * mf) / ((2.0 * nf - 1.0) * (2.0 * nf - 3.0));
            }
            s[tri(n, m)] = if m == 0 {
                s[tri(n - 1, 0)] * (2.0 * nf - 1.0) / nf
            } else {
                let delta = if m == 1 { 2.0 } else { 1.0 };
                s[tri(n, m - 1)] * ((nf - mf + 1.0) * delta / (nf + mf)).sqrt()
            };
        }
    }
    Constants { k, s }
});

/// Calls `f(n, m, P_n^m, dP_n^m/dθ, P_n^m / sin θ)` (Schmidt semi-normalised; the last is
/// 0 for `m = 0`) for every `1 ≤ n ≤ n_max` (clamped to 13), `0 ≤ m ≤ n`, order by order
/// (`m` outer, `n` inner), from `cos θ`, `sin θ ≥ 0` of the colatitude θ. Only the two
/// previous degrees are kept, so the synthesis needs no tables.
#[inline]
pub fn for_each_schmidt(
    cos_theta: f64,
    sin_theta: f64,
    n_max: usize,
    mut f: impl FnMut(usize, usize, f64, f64, f64),
) {
    let n_max = n_max.min(MAX_DEGREE);
    let c = &*CONSTANTS;
    let (ct, st) = (cos_theta, sin_theta);
    // Diagonal P^{m,m}, dP^{m,m}, Q^{m,m} (Gauss normalisation), starting at m = 0.
    let (mut pd, mut dpd, mut qd) = (1.0, 0.0, 0.0);
    for m in 0..=n_max {
        if m == 1 {
            (pd, dpd, qd) = (st, ct, 1.0);
        } else if m > 1 {
            (pd, dpd, qd) = (st * pd, st * dpd + ct * pd, st * qd);
        }
        // Column n = m, m+1, …: (p1, dp1, q1) at n − 1, (p2, dp2, q2) at n − 2.
        let (mut p1, mut dp1, mut q1) = (pd, dpd, qd);
        let (mut p2, mut dp2, mut q2) = (0.0, 0.0, 0.0);
        if m >= 1 {
            let s = c.s[tri(m, m)];
            f(m, m, s * pd, s * dpd, s * qd);
        }
        for n in (m + 1)..=n_max {
            let i = tri(n, m);
            let k = c.k[i];
            let p = ct * p1 - k * p2;
            let dp = ct * dp1 - st * p1 - k * dp2;
            let q = ct * q1 - k * q2;
            let s = c.s[i];
            f(n, m, s * p, s * dp, s * q);
            (p2, dp2, q2) = (p1, dp1, q1);
            (p1, dp1, q1) = (p, dp, q);
        }
    }
}

/// `P_n^m`, `dP_n^m/dθ` and `P_n^m / sin θ` (Schmidt semi-normalised) at one colatitude,
/// as tables (from [`for_each_schmidt`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SchmidtLegendre {
    /// `P_n^m(cos θ)` at [`tri`]`(n, m)`.
    pub p: [f64; N_TRI],
    /// `dP_n^m/dθ`.
    pub dp: [f64; N_TRI],
    /// `P_n^m / sin θ` for `m ≥ 1` (finite at the poles); 0 for `m = 0`.
    pub q: [f64; N_TRI],
}

impl SchmidtLegendre {
    /// The functions to degree `n_max ≤ MAX_DEGREE` (higher entries are 0) from
    /// `cos θ`, `sin θ ≥ 0` of the colatitude θ.
    pub fn new(cos_theta: f64, sin_theta: f64, n_max: usize) -> Self {
        let mut out = Self {
            p: [0.0; N_TRI],
            dp: [0.0; N_TRI],
            q: [0.0; N_TRI],
        };
        out.p[0] = 1.0;
        for_each_schmidt(cos_theta, sin_theta, n_max, |n, m, p, dp, q| {
            let i = tri(n, m);
            (out.p[i], out.dp[i], out.q[i]) = (p, dp, q);
        });
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed forms of the Schmidt semi-normalised functions (e.g. Langel 1987, Table 2;
    /// Winch et al. 2005): P10 = c, P11 = s, P20 = (3c² − 1)/2, P21 = √3 c s,
    /// P22 = (√3/2) s², P33 = √(5/8) s³, P30 = (5c³ − 3c)/2.
    #[test]
    fn low_degrees_match_closed_forms() {
        for theta in [
            0.0,
            0.3,
            1.1,
            std::f64::consts::FRAC_PI_2,
            2.5,
            std::f64::consts::PI,
        ] {
            let (s, c) = f64::sin_cos(theta);
            let l = SchmidtLegendre::new(c, s, 13);
            let want = [
                (tri(1, 0), c, -s),
                (tri(1, 1), s, c),
                (tri(2, 0), 1.5 * c * c - 0.5, -3.0 * c * s),
                (
                    tri(2, 1),
                    3f64.sqrt() * c * s,
                    3f64.sqrt() * (c * c - s * s),
                ),
                (tri(2, 2), 0.5 * 3f64.sqrt() * s * s, 3f64.sqrt() * s * c),
                (
                    tri(3, 0),
                    2.5 * c.powi(3) - 1.5 * c,
                    (-7.5 * c * c + 1.5) * s,
                ),
                (
                    tri(3, 3),
                    (5.0f64 / 8.0).sqrt() * s.powi(3),
                    3.0 * (5.0f64 / 8.0).sqrt() * s * s * c,
                ),
            ];
            for (k, p, dp) in want {
                assert!((l.p[k] - p).abs() < 1e-14, "θ = {theta} k = {k}");
                assert!((l.dp[k] - dp).abs() < 1e-14, "θ = {theta} k = {k}");
            }
            // Q = P / sin θ: P21/s = √3 c, P11/s = 1, P22/s = (√3/2) s.
            assert!((l.q[tri(1, 1)] - 1.0).abs() < 1e-15);
            assert!((l.q[tri(2, 1)] - 3f64.sqrt() * c).abs() < 1e-14);
            assert!((l.q[tri(2, 2)] - 0.5 * 3f64.sqrt() * s).abs() < 1e-14);
        }
    }

    /// Schmidt semi-normalisation: Σ_m (P_n^m)² = 1 for every n and θ (addition theorem).
    #[test]
    fn schmidt_sum_rule_and_quotient_consistency() {
        for theta in [1e-9, 0.2, 0.9, 1.6, 2.9] {
            let (s, c) = f64::sin_cos(theta);
            let l = SchmidtLegendre::new(c, s, 13);
            for n in 1..=MAX_DEGREE {
                let sum: f64 = (0..=n).map(|m| l.p[tri(n, m)].powi(2)).sum();
                assert!((sum - 1.0).abs() < 1e-13, "θ = {theta} n = {n}: {sum}");
                for m in 1..=n {
                    let k = tri(n, m);
                    assert!((l.q[k] * s - l.p[k]).abs() < 1e-14);
                }
            }
        }
    }
}
