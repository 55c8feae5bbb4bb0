//! Spherical-harmonic acceleration and potential by the Cunningham (1970) recursion of the
//! solid harmonics `V̄nm + i W̄nm`, fully normalised, in Earth-fixed Cartesian coordinates —
//! singularity-free (no latitude, no `1/cos φ`, exact at the poles). SPEC §7.
//!
//! Unnormalised form: Montenbruck & Gill, *Satellite Orbits* (Springer 2000), §3.2.4–3.2.5,
//! eqs. 3.28–3.33:
//!
//! - `Vnm = (R/r)^(n+1) Pnm(sin φ) cos mλ`, `Wnm = (R/r)^(n+1) Pnm(sin φ) sin mλ`,
//!   `V00 = R/r`;
//! - `Vmm + i Wmm = (2m − 1)(x₀ + i y₀)(V(m−1)(m−1) + i W(m−1)(m−1))` with
//!   `x₀, y₀, z₀ = R x/r², R y/r², R z/r²`, `ρ = R²/r²`;
//! - `Vnm = (2n − 1)/(n − m) z₀ V(n−1)m − (n + m − 1)/(n − m) ρ V(n−2)m` (same for `W`);
//! - `ẍ = GM/R² Σ ẍnm`, with `ẍn0 = −Cn0 V(n+1)1`, and for `m > 0`
//!   `ẍnm = ½[−Cnm V(n+1)(m+1) − Snm W(n+1)(m+1)] + ½ (n−m+2)!/(n−m)! [Cnm V(n+1)(m−1) + Snm W(n+1)(m−1)]`,
//!   `ÿ` likewise with `(V, W) → (W, −V)`, `z̈nm = (n − m + 1)[−Cnm V(n+1)m − Snm W(n+1)m]`.
//!
//! Here every `V, W, C, S` is replaced by its fully normalised counterpart
//! (`X̄nm = Nnm Xnm` for `V, W`, `C̄nm = Cnm/Nnm`, `Nnm = √((2 − δ0m)(2n + 1)(n − m)!/(n + m)!)`),
//! which turns each integer factor into the ratio of normalisations below (the same
//! normalised recursion as Holmes & Featherstone 2002 in its "standard forward column"
//! form, Cartesian instead of spherical). Stable to degree 36 in f64 (all factors ≤ 40).
//!
//! Only the perturbation (`n ≥ 1`) is summed here; the central term `−GM r/r³` is added in
//! closed form by the caller, so the perturbation keeps its own relative precision.
use std::sync::OnceLock;

use nalgebra::Vector3;

use super::coefficients::{GravityField, MAX_DEGREE};

/// Rows of the `V̄, W̄` columns: degree `0 ..= MAX_DEGREE + 1`.
const ROWS: usize = MAX_DEGREE + 2;
/// Degrees of the coefficient tables: `0 ..= MAX_DEGREE`.
const DEG: usize = MAX_DEGREE + 1;

/// Recursion and summation factors (ratios of normalisations), computed once, stored by
/// degree (`[n][m]`): the recursion and the sums run over the order `m` at fixed `n`.
pub(crate) struct Factors {
    /// `V̄mm + iW̄mm = diag[m] (x₀ + i y₀)(V̄(m−1)(m−1) + i W̄(m−1)(m−1))`.
    diag: [f64; ROWS],
    /// `a[n][m]`: factor of `z₀ V̄(n−1)m` (n ≥ m + 1).
    a: [[f64; ROWS]; ROWS],
    /// `b[n][m]`: factor of `ρ V̄(n−2)m` (n ≥ m + 2).
    b: [[f64; ROWS]; ROWS],
    /// Factor of the `(n+1, m+1)` terms of `ẍ, ÿ` (includes the ½ for `m > 0`).
    e1: [[f64; DEG]; DEG],
    /// Factor of the `(n+1, m−1)` terms of `ẍ, ÿ` (`m > 0`).
    e2: [[f64; DEG]; DEG],
    /// Factor of the `(n+1, m)` terms of `z̈`.
    e3: [[f64; DEG]; DEG],
}

fn compute_factors() -> Factors {
    let mut f = Factors {
        diag: [0.0; ROWS],
        a: [[0.0; ROWS]; ROWS],
        b: [[0.0; ROWS]; ROWS],
        e1: [[0.0; DEG]; DEG],
        e2: [[0.0; DEG]; DEG],
        e3: [[0.0; DEG]; DEG],
    };
    for m in 1..ROWS {
        let mf = m as f64;
        // N_mm / N_(m−1)(m−1) · (2m − 1) = √(k_m/k_(m−1) · (2m + 1)/(2m)), k_0 = 1, k_m = 2.
        f.diag[m] = if m == 1 {
            3f64.sqrt()
        } else {
            ((2.0 * mf + 1.0) / (2.0 * mf)).sqrt()
        };
    }
    for n in 1..ROWS {
        for m in 0..n {
            let (nf, mf) = (n as f64, m as f64);
            f.a[n][m] = ((2.0 * nf + 1.0) * (2.0 * nf - 1.0) / ((nf - mf) * (nf + mf))).sqrt();
            if n >= m + 2 {
                f.b[n][m] = ((2.0 * nf + 1.0) * (nf + mf - 1.0) * (nf - mf - 1.0)
                    / ((2.0 * nf - 3.0) * (nf - mf) * (nf + mf)))
                    .sqrt();
            }
        }
    }
    for n in 0..DEG {
        for m in 0..=n {
            let (nf, mf) = (n as f64, m as f64);
            let q = (2.0 * nf + 1.0) / (2.0 * nf + 3.0);
            f.e3[n][m] = (q * (nf + mf + 1.0) * (nf - mf + 1.0)).sqrt();
            if m == 0 {
                f.e1[n][m] = (q * (nf + 1.0) * (nf + 2.0) / 2.0).sqrt();
            } else {
                f.e1[n][m] = 0.5 * (q * (nf + mf + 1.0) * (nf + mf + 2.0)).sqrt();
                let kk = if m == 1 { 2.0 } else { 1.0 };
                f.e2[n][m] = 0.5 * (kk * q * (nf - mf + 2.0) * (nf - mf + 1.0)).sqrt();
            }
        }
    }
    f
}

/// Tesseral coefficients multiplied by their summation factors once per field:
/// `c1 = C̄nm e1`, `s1 = S̄nm e1`, `c2 = C̄nm e2`, … (`m ≥ 1`; the zonal column, which the
/// J2 override touches, uses `C̄n0` and the factors directly).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Weighted {
    c1: [[f64; DEG]; DEG],
    s1: [[f64; DEG]; DEG],
    c2: [[f64; DEG]; DEG],
    s2: [[f64; DEG]; DEG],
    c3: [[f64; DEG]; DEG],
    s3: [[f64; DEG]; DEG],
}

impl Weighted {
    /// The weighted tables of `c`, `s` (`[n][m]`).
    pub(crate) fn new(c: &[[f64; DEG]; DEG], s: &[[f64; DEG]; DEG]) -> Box<Self> {
        let f = factors();
        let z = [[0.0; DEG]; DEG];
        let mut w = Box::new(Self {
            c1: z,
            s1: z,
            c2: z,
            s2: z,
            c3: z,
            s3: z,
        });
        for n in 1..DEG {
            for m in 1..=n {
                w.c1[n][m] = c[n][m] * f.e1[n][m];
                w.s1[n][m] = s[n][m] * f.e1[n][m];
                w.c2[n][m] = c[n][m] * f.e2[n][m];
                w.s2[n][m] = s[n][m] * f.e2[n][m];
                w.c3[n][m] = c[n][m] * f.e3[n][m];
                w.s3[n][m] = s[n][m] * f.e3[n][m];
            }
        }
        w
    }
}

/// The shared factor table.
pub(crate) fn factors() -> &'static Factors {
    static FACTORS: OnceLock<Factors> = OnceLock::new();
    FACTORS.get_or_init(compute_factors)
}

/// What one harmonic sum needs: the field, its truncation and the constants in front.
#[derive(Clone, Copy)]
pub(crate) struct Series<'a> {
    pub field: &'a GravityField,
    pub factors: &'a Factors,
    /// Highest degree `N ≤ MAX_DEGREE`.
    pub degree: usize,
    /// Highest order `M ≤ N`.
    pub order: usize,
    /// `GM` (m³/s²).
    pub mu_m3_s2: f64,
    /// `R` (m).
    pub re_m: f64,
    /// `C̄20` used in place of the field's (J2 override).
    pub c20: f64,
}

/// One degree `n` of `V̄nm, W̄nm` (`m = 0 ..= min(n, M + 1)` valid).
type Row = [f64; ROWS];

/// Rolling rows `n − 2, n − 1, n` of the recursion (the only memory it needs: 6 × 38
/// doubles on the stack, no heap).
struct Rows<'a> {
    f: &'a Factors,
    x0: f64,
    y0: f64,
    z0: f64,
    rho: f64,
    /// Highest order generated (`M + 1` for the acceleration, `M` for the potential).
    mtop: usize,
    /// Degree of `cur`.
    n: usize,
    prev2: (&'a mut Row, &'a mut Row),
    prev: (&'a mut Row, &'a mut Row),
    cur: (&'a mut Row, &'a mut Row),
}

impl<'a> Rows<'a> {
    /// Rows 0 and 1 at `r` with reference radius `re`.
    fn new(
        f: &'a Factors,
        re: f64,
        r: &Vector3<f64>,
        mtop: usize,
        buf: &'a mut [[Row; 2]; 3],
    ) -> Self {
        let r2 = r.norm_squared();
        let [[v2, w2], [v1, w1], [v0, w0]] = buf;
        let rows = Self {
            f,
            x0: re * r.x / r2,
            y0: re * r.y / r2,
            z0: re * r.z / r2,
            rho: re * re / r2,
            mtop,
            n: 1,
            prev2: (v2, w2),
            prev: (v1, w1),
            cur: (v0, w0),
        };
        // Row 0 into `prev`, row 1 into `cur`.
        rows.prev.0[0] = re / r2.sqrt();
        rows.prev.1[0] = 0.0;
        rows.cur.0[0] = f.a[1][0] * rows.z0 * rows.prev.0[0];
        rows.cur.1[0] = 0.0;
        if mtop >= 1 {
            let (v00, w00) = (rows.prev.0[0], rows.prev.1[0]);
            rows.cur.0[1] = f.diag[1] * (rows.x0 * v00 - rows.y0 * w00);
            rows.cur.1[1] = f.diag[1] * (rows.x0 * w00 + rows.y0 * v00);
        }
        rows
    }

    /// Advances to degree `n + 1`.
    #[inline(always)]
    fn advance(&mut self) {
        core::mem::swap(&mut self.prev2, &mut self.prev);
        core::mem::swap(&mut self.prev, &mut self.cur);
        // now: prev2 = n − 1, prev = n, cur = (old n − 2, overwritten with n + 1)
        let k = self.n + 1;
        let f = self.f;
        let (v, w) = (&mut *self.cur.0, &mut *self.cur.1);
        let (v1, w1) = (&*self.prev.0, &*self.prev.1);
        let (v2, w2) = (&*self.prev2.0, &*self.prev2.1);
        let (z0, rho) = (self.z0, self.rho);
        // Full recursion for m ≤ k − 2 (all independent over m).
        let len = (k - 1).min(self.mtop + 1);
        {
            let (a, b) = (&f.a[k][..len], &f.b[k][..len]);
            let (v, w) = (&mut v[..len], &mut w[..len]);
            let (v1, w1, v2, w2) = (&v1[..len], &w1[..len], &v2[..len], &w2[..len]);
            for m in 0..len {
                let (am, bm) = (a[m] * z0, b[m] * rho);
                v[m] = am * v1[m] - bm * v2[m];
                w[m] = am * w1[m] - bm * w2[m];
            }
        }
        // m = k − 1: first step off the diagonal; m = k: the diagonal.
        if k - 1 <= self.mtop {
            let am = f.a[k][k - 1] * z0;
            v[k - 1] = am * v1[k - 1];
            w[k - 1] = am * w1[k - 1];
        }
        if k <= self.mtop {
            let d = f.diag[k];
            let (vd, wd) = (v1[k - 1], w1[k - 1]);
            v[k] = d * (self.x0 * vd - self.y0 * wd);
            w[k] = d * (self.x0 * wd + self.y0 * vd);
        }
        self.n = k;
    }
}

impl Series<'_> {
    #[inline(always)]
    fn c(&self, n: usize, m: usize) -> f64 {
        if n == 2 && m == 0 {
            self.c20
        } else {
            self.field.c[n][m]
        }
    }

    /// Acceleration of the terms `1 ≤ n ≤ N`, `m ≤ min(n, M)` (m/s², axes of `r`).
    pub fn acceleration(&self, r: &Vector3<f64>) -> Vector3<f64> {
        if self.degree == 0 {
            return Vector3::zeros();
        }
        let f = self.factors;
        let mut buf = [[[0.0; ROWS]; 2]; 3];
        let mut rows = Rows::new(f, self.re_m, r, self.order + 1, &mut buf);
        // Per-degree partial sums, added from the highest degree down at the end.
        let mut part = [[0.0f64; 3]; DEG];
        for (n, pn) in part.iter_mut().enumerate().take(self.degree + 1).skip(1) {
            rows.advance(); // row n + 1
            let (v, w) = (&*rows.cur.0, &*rows.cur.1);
            let c0 = self.c(n, 0);
            let (mut sx, mut sy) = (-c0 * f.e1[n][0] * v[1], -c0 * f.e1[n][0] * w[1]);
            let mut sz = -c0 * f.e3[n][0] * v[0];
            let len = n.min(self.order);
            if len > 0 {
                // m = 1 ..= len: (n+1, m−1), (n+1, m), (n+1, m+1) terms.
                let wt = &*self.field.weighted;
                let (c1, s1) = (&wt.c1[n][1..=len], &wt.s1[n][1..=len]);
                let (c2, s2) = (&wt.c2[n][1..=len], &wt.s2[n][1..=len]);
                let (c3, s3) = (&wt.c3[n][1..=len], &wt.s3[n][1..=len]);
                let (vl, wl) = (&v[..len], &w[..len]);
                let (vm, wm) = (&v[1..=len], &w[1..=len]);
                let (vh, wh) = (&v[2..len + 2], &w[2..len + 2]);
                for i in 0..len {
                    sx += (c2[i] * vl[i] + s2[i] * wl[i]) - (c1[i] * vh[i] + s1[i] * wh[i]);
                    sy += (s2[i] * vl[i] - c2[i] * wl[i]) + (s1[i] * vh[i] - c1[i] * wh[i]);
                    sz -= c3[i] * vm[i] + s3[i] * wm[i];
                }
            }
            *pn = [sx, sy, sz];
        }
        let (mut ax, mut ay, mut az) = (0.0, 0.0, 0.0);
        for p in part[1..=self.degree].iter().rev() {
            ax += p[0];
            ay += p[1];
            az += p[2];
        }
        let k = self.mu_m3_s2 / (self.re_m * self.re_m);
        Vector3::new(ax, ay, az) * k
    }

    /// Potential of the terms `1 ≤ n ≤ N`, `m ≤ min(n, M)` (m²/s², sign: `a = +∇U`).
    pub fn potential(&self, r: &Vector3<f64>) -> f64 {
        if self.degree == 0 {
            return 0.0;
        }
        let mut buf = [[[0.0; ROWS]; 2]; 3];
        let mut rows = Rows::new(self.factors, self.re_m, r, self.order, &mut buf);
        let mut part = [0.0f64; DEG];
        for (n, pn) in part.iter_mut().enumerate().take(self.degree + 1).skip(1) {
            if n > 1 {
                rows.advance(); // row n
            }
            let (v, w) = (&*rows.cur.0, &*rows.cur.1);
            let mut sum = self.c(n, 0) * v[0];
            for m in 1..=n.min(self.order) {
                sum += self.field.c[n][m] * v[m] + self.field.s[n][m] * w[m];
            }
            *pn = sum;
        }
        let u: f64 = part[1..=self.degree].iter().rev().sum();
        u * self.mu_m3_s2 / self.re_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalisation_ratios_match_factorial_forms() {
        // N_nm from its definition (exact factorials in f64 to degree 20), then the ratios.
        fn norm(n: usize, m: usize) -> f64 {
            let fact = |k: usize| (1..=k).map(|i| i as f64).product::<f64>();
            let k = if m == 0 { 1.0 } else { 2.0 };
            (k * (2 * n + 1) as f64 * fact(n - m) / fact(n + m)).sqrt()
        }
        let f = factors();
        for n in 2..=19 {
            for m in 0..=n {
                let e3 = (n - m + 1) as f64 * norm(n, m) / norm(n + 1, m);
                assert!((f.e3[n][m] / e3 - 1.0).abs() < 1e-13, "e3 {n} {m}");
                let e1 = if m == 0 { 1.0 } else { 0.5 } * norm(n, m) / norm(n + 1, m + 1);
                assert!((f.e1[n][m] / e1 - 1.0).abs() < 1e-13, "e1 {n} {m}");
                if m > 0 {
                    let e2 =
                        0.5 * ((n - m + 2) * (n - m + 1)) as f64 * norm(n, m) / norm(n + 1, m - 1);
                    assert!((f.e2[n][m] / e2 - 1.0).abs() < 1e-13, "e2 {n} {m}");
                }
                if n > m {
                    let a = (2 * n - 1) as f64 / (n - m) as f64 * norm(n, m) / norm(n - 1, m);
                    assert!((f.a[n][m] / a - 1.0).abs() < 1e-13, "a {n} {m}");
                }
                if n > m + 1 {
                    let b = (n + m - 1) as f64 / (n - m) as f64 * norm(n, m) / norm(n - 2, m);
                    assert!((f.b[n][m] / b - 1.0).abs() < 1e-13, "b {n} {m}");
                }
            }
            let d = (2 * n - 1) as f64 * norm(n, n) / norm(n - 1, n - 1);
            assert!((f.diag[n] / d - 1.0).abs() < 1e-13, "diag {n}");
        }
    }
}
