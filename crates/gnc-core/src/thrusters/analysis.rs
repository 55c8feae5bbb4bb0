//! Construction-time linear algebra of the allocation matrix `D^e` (SPEC §3): rank,
//! pseudo-inverse `(D^e)^#`, null-space basis `N` and the "most positive" null vector.
//!
//! Everything here runs once, when a layout or an allocator is built (fixed-size
//! nalgebra types, bounded loops, no heap). The working thrusters are given by a mask;
//! the columns of the failed ones are zero and their rows of `(D^e)^#` and `N` are zero.
//!
//! - **Rank**: singular values of `D^e` (SVD, 6×8); rank = number of `σ_i > 1e-9 σ_max`.
//! - **Pseudo-inverse**: `(D^e)^# = (D^e)^t (D^e (D^e)^t)^-1` (Cholesky of the 6×6) at full
//!   row rank, as printed in the papers; otherwise the SVD pseudo-inverse (the two agree at
//!   full rank).
//! - **Null space** of the working columns: the projector `Π = I_a − (D^e)^# D^e`
//!   (`I_a` = identity on the working thrusters) has rank `n_a − rank`; its columns are
//!   orthonormalised by pivoted Gram–Schmidt (largest residual first, re-orthogonalised).
//! - **Most positive null vector**: with an orthonormal basis `{a, b}` of a 2-D null space
//!   every unit null vector is `n(θ) = a cos θ + b sin θ` and each component
//!   `n_p(θ) = a_p cos θ + b_p sin θ` is a sinusoid. `g(θ) = min_p n_p(θ)` is a minimum of
//!   sinusoids, so its maximum over the circle lies either at the peak of one component
//!   (`(cos θ, sin θ) ∥ (a_p, b_p)`) or where two components cross
//!   (`(cos θ, sin θ) ∥ ±(b_p − b_q, a_q − a_p)`): evaluating `g` at these 8 + 2·28
//!   candidates is an exhaustive, closed-form sweep (the "intersection of the 8 arcs on
//!   which `n_p > 0`" is non-empty iff `max g > 0`). A strictly positive null vector exists
//!   iff `max g > 1e-9` (`|n| = 1`). In 1-D the candidates are `±a`.
use crate::ParamError;
use nalgebra::{Cholesky, SMatrix, SVD, SVector};

/// Relative threshold on singular values for the rank.
pub(crate) const RANK_TOL: f64 = 1e-9;
/// A null vector is strictly positive when `min_p n_p > POSITIVE_TOL · |n|`.
pub(crate) const POSITIVE_TOL: f64 = 1e-9;
/// Residual column norm below which the projector is exhausted (columns have norm ≤ 1).
const GS_TOL: f64 = 1e-7;
/// Iteration cap of the SVD (bounded; 6×8 converges in a few dozen sweeps).
const SVD_MAX_ITER: usize = 10_000;

/// Result of the analysis of `D^e` over a set of working thrusters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Analysis {
    /// `D^e` with the failed columns zeroed.
    pub d: SMatrix<f64, 6, 8>,
    /// Singular values of `d`, descending.
    pub sigma: SVector<f64, 6>,
    /// Rank of `d`.
    pub rank: usize,
    /// `(D^e)^#` (8×6), zero rows for failed thrusters.
    pub pinv: SMatrix<f64, 8, 6>,
    /// Dimension of the null space of the working columns (`n_a − rank`).
    pub null_dim: usize,
    /// Orthonormal null basis; column 0 is the most positive null vector `n`, column 1
    /// completes the basis when `null_dim ≥ 2` (zero columns beyond `null_dim`).
    pub basis: SMatrix<f64, 8, 2>,
    /// Column 0 of `basis`: the most positive unit null vector (zero without null space).
    pub n: SVector<f64, 8>,
    /// Column 1 of `basis` (zero when `null_dim < 2`).
    pub n2: SVector<f64, 8>,
    /// `max_θ min_p n_p(θ)` over the working thrusters (`|n| = 1`); 0 without null space.
    pub margin: f64,
    /// Left null vectors of `d` (unit, t-space): demand directions no on-times can make.
    pub left_null: [SVector<f64, 6>; 6],
    /// Number of valid `left_null` entries (`6 − rank`).
    pub left_null_dim: usize,
}

impl Analysis {
    /// True when a strictly positive null vector exists.
    pub fn positive(&self) -> bool {
        self.null_dim >= 1 && self.margin > POSITIVE_TOL
    }

    /// The most positive null vector `n` (unit; zero without null space).
    pub fn n(&self) -> SVector<f64, 8> {
        self.n
    }
}

/// Analyses `d` over the thrusters with `active[p] == true`.
pub(crate) fn analyse(
    d_full: &SMatrix<f64, 6, 8>,
    active: &[bool; 8],
) -> Result<Analysis, ParamError> {
    let mut d = *d_full;
    for (mut col, on) in d.column_iter_mut().zip(active.iter()) {
        if !on {
            col.fill(0.0);
        }
    }
    if !d.iter().all(|x| x.is_finite()) {
        return Err(ParamError::new(
            "d_matrix",
            f64::NAN,
            "finite entries (positions and nozzle directions finite)",
        ));
    }
    let n_active = active.iter().filter(|a| **a).count();
    let svd = SVD::try_new(d, true, true, f64::EPSILON * 5.0, SVD_MAX_ITER).ok_or(
        ParamError::new("d_matrix", f64::NAN, "an SVD of D^e that converges"),
    )?;
    let sigma = svd.singular_values;
    let s_max = sigma.max();
    let rank = if s_max > 0.0 && s_max.is_finite() {
        sigma.iter().filter(|s| **s > RANK_TOL * s_max).count()
    } else {
        0
    };

    // Left null space: columns of U for the zero singular values.
    let mut left_null = [SVector::<f64, 6>::zeros(); 6];
    let mut left_null_dim = 0;
    if let Some(u) = svd.u {
        for (s, col) in sigma.iter().zip(u.column_iter()) {
            if !(rank > 0 && *s > RANK_TOL * s_max)
                && let Some(slot) = left_null.get_mut(left_null_dim)
            {
                *slot = col.into_owned();
                left_null_dim += 1;
            }
        }
    }

    // Pseudo-inverse: the papers' explicit form at full row rank, SVD otherwise.
    let ddt = d * d.transpose();
    let explicit = if rank == 6 {
        Cholesky::new(ddt).map(|c| d.transpose() * c.inverse())
    } else {
        None
    };
    let mut pinv = match explicit {
        Some(p) => p,
        None => svd
            .pseudo_inverse(RANK_TOL * s_max.max(f64::MIN_POSITIVE))
            .map_err(|_| ParamError::new("d_matrix", f64::NAN, "a pseudo-inverse of D^e"))?,
    };
    for (mut row, on) in pinv.row_iter_mut().zip(active.iter()) {
        if !on {
            row.fill(0.0);
        }
    }
    if !pinv.iter().all(|x| x.is_finite()) {
        return Err(ParamError::new(
            "d_matrix",
            f64::NAN,
            "a finite pseudo-inverse of D^e",
        ));
    }

    // Null space of the working columns from the projector Π = I_a − (D^e)^# D^e.
    let mut proj = -(pinv * d);
    for (p, on) in active.iter().enumerate() {
        if *on && let Some(x) = proj.get_mut((p, p)) {
            *x += 1.0;
        }
    }
    proj = (proj + proj.transpose()) * 0.5;
    for (mut row, on) in proj.row_iter_mut().zip(active.iter()) {
        if !on {
            row.fill(0.0);
        }
    }
    for (mut col, on) in proj.column_iter_mut().zip(active.iter()) {
        if !on {
            col.fill(0.0);
        }
    }
    let null_dim = n_active.saturating_sub(rank);
    let mut found = [SVector::<f64, 8>::zeros(); 2];
    let mut n_found = 0;
    for _ in 0..null_dim.min(2) {
        // Pivot: the column with the largest residual norm.
        let mut best = SVector::<f64, 8>::zeros();
        let mut best_norm = 0.0;
        for col in proj.column_iter() {
            let nrm = col.norm();
            if nrm > best_norm {
                best_norm = nrm;
                best = col.into_owned();
            }
        }
        if best_norm <= GS_TOL {
            break;
        }
        let mut v = best / best_norm;
        // Re-orthogonalise against the vectors already found (twice is enough).
        for _ in 0..2 {
            for prev in found.iter().take(n_found) {
                v -= prev * prev.dot(&v);
            }
            let nv = v.norm();
            if nv > 0.0 {
                v /= nv;
            }
        }
        for mut col in proj.column_iter_mut() {
            let c = v.dot(&col);
            col.axpy(-c, &v, 1.0);
        }
        if let Some(slot) = found.get_mut(n_found) {
            *slot = v;
            n_found += 1;
        }
    }
    // The projector should give exactly min(null_dim, 2) directions; trust what it gave.
    let null_dim = if n_found < null_dim.min(2) {
        n_found
    } else {
        null_dim
    };

    let (n, n2, margin) = most_positive(&found, n_found, active);
    Ok(Analysis {
        basis: SMatrix::<f64, 8, 2>::from_columns(&[n, n2]),
        n,
        n2,
        d,
        sigma,
        rank,
        pinv,
        null_dim,
        margin,
        left_null,
        left_null_dim,
    })
}

/// `min_p (a_p c0 + b_p c1)` over the working thrusters.
fn min_component(
    a: &SVector<f64, 8>,
    b: &SVector<f64, 8>,
    c0: f64,
    c1: f64,
    active: &[bool; 8],
) -> f64 {
    a.iter()
        .zip(b.iter())
        .zip(active.iter())
        .filter(|(_, on)| **on)
        .map(|((ap, bp), _)| ap * c0 + bp * c1)
        .fold(f64::INFINITY, f64::min)
}

/// Orients the basis so that its first vector is the most positive null vector (maximin
/// over the circle, closed form — see the module docs); returns `(n, n2, margin)`.
fn most_positive(
    found: &[SVector<f64, 8>; 2],
    n_found: usize,
    active: &[bool; 8],
) -> (SVector<f64, 8>, SVector<f64, 8>, f64) {
    let [a, b] = *found;
    let zero = SVector::<f64, 8>::zeros();
    match n_found {
        0 => (zero, zero, 0.0),
        1 => {
            let plus = min_component(&a, &zero, 1.0, 0.0, active);
            let minus = min_component(&a, &zero, -1.0, 0.0, active);
            let (n, m) = if minus > plus { (-a, minus) } else { (a, plus) };
            (n, zero, m)
        }
        _ => {
            let mut best = (1.0, 0.0);
            let mut best_val = f64::NEG_INFINITY;
            let mut consider = |c0: f64, c1: f64| {
                let h = libm::hypot(c0, c1);
                if h > 1e-300 && h.is_finite() {
                    let (u0, u1) = (c0 / h, c1 / h);
                    let g = min_component(&a, &b, u0, u1, active);
                    if g > best_val {
                        best_val = g;
                        best = (u0, u1);
                    }
                }
            };
            for (p, (ap, bp)) in a.iter().zip(b.iter()).enumerate() {
                if !active.get(p).copied().unwrap_or(false) {
                    continue;
                }
                consider(*ap, *bp);
                for (q, (aq, bq)) in a.iter().zip(b.iter()).enumerate().skip(p + 1) {
                    if !active.get(q).copied().unwrap_or(false) {
                        continue;
                    }
                    consider(bp - bq, aq - ap);
                    consider(bq - bp, ap - aq);
                }
            }
            let (c0, c1) = best;
            let n = a * c0 + b * c1;
            let mut m = -a * c1 + b * c0;
            // Deterministic sign of the complement: first clearly non-zero entry positive.
            if let Some(first) = m.iter().copied().find(|x| x.abs() > 1e-9)
                && first < 0.0
            {
                m = -m;
            }
            (n, m, best_val)
        }
    }
}
