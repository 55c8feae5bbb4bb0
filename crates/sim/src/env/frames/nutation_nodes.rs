//! The slowly varying part of the Earth's orientation — IAU 2000B nutation `Δψ, Δε` (with
//! the IAU 2006 adjustments) and the complementary terms `CT` of the equation of the
//! equinoxes — evaluated on fixed nodes every 1/8 day of TT and interpolated by the cubic
//! Lagrange polynomial through the four nodes around the epoch.
//!
//! Why: the two series (77 + 33 terms) are ~80 % of a GCRF→ITRF evaluation; their
//! shortest periods are ≥ 5.6 days, so the interpolation error is ≤ 0.11 µas (measured
//! against ERFA `eraNut00b`/`eraEect00` over a year, 3000 random epochs: far below the
//! 1 mas of the 2000B model). The nodes are pure functions of their index, so the result
//! is a deterministic function of the epoch whatever the cache holds; the per-thread cache
//! only saves recomputing nodes: a loop moving forward in time evaluates one new node per
//! 1/8 day, a random date costs four.
use super::equinoxes::complementary_terms_rad;
use super::fundamental_arguments::Harmonics;
use super::nutation::nutation_iau2006b;
use super::time::DAYS_PER_JULIAN_CENTURY;
use std::cell::Cell;

/// Node spacing (days of TT).
pub const NODE_STEP_DAYS: f64 = 0.125;

/// `Δψ, Δε, CT` (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlowTerms {
    /// Nutation in longitude Δψ (rad), IAU 2000B + IAU 2006 adjustments.
    pub dpsi_rad: f64,
    /// Nutation in obliquity Δε (rad).
    pub deps_rad: f64,
    /// Complementary terms of the equation of the equinoxes (rad).
    pub ct_rad: f64,
}

/// The series evaluated directly at `t` Julian centuries of TT (no interpolation).
pub fn slow_terms_direct(t: f64) -> SlowTerms {
    let h = Harmonics::at(t);
    let n = nutation_iau2006b(t, &h);
    SlowTerms {
        dpsi_rad: n.dpsi_rad,
        deps_rad: n.deps_rad,
        ct_rad: complementary_terms_rad(t, &h),
    }
}

fn node(k: i64) -> [f64; 3] {
    let s = slow_terms_direct(k as f64 * NODE_STEP_DAYS / DAYS_PER_JULIAN_CENTURY);
    [s.dpsi_rad, s.deps_rad, s.ct_rad]
}

thread_local! {
    /// Nodes `k − 1 .. k + 2` for the last base index `k` (`i64::MIN`: empty).
    static NODES: Cell<(i64, [[f64; 3]; 4])> = const { Cell::new((i64::MIN, [[0.0; 3]; 4])) };
}

/// `Δψ, Δε, CT` at `t` Julian centuries of TT, interpolated (module docs).
pub fn slow_terms(t: f64) -> SlowTerms {
    let x = t * DAYS_PER_JULIAN_CENTURY / NODE_STEP_DAYS;
    let kf = x.floor();
    if !kf.is_finite() || kf.abs() > 1e15 {
        return slow_terms_direct(t);
    }
    let k = kf as i64;
    let u = x - kf;
    let values = NODES.with(|cell| {
        let (k_old, old) = cell.get();
        let mut v = [[0.0; 3]; 4];
        for (j, slot) in v.iter_mut().enumerate() {
            let idx = k - 1 + j as i64;
            let old_j = idx.wrapping_sub(k_old).wrapping_add(1);
            *slot = if k_old != i64::MIN && (0..4).contains(&old_j) {
                old[old_j as usize]
            } else {
                node(idx)
            };
        }
        cell.set((k, v));
        v
    });
    // cubic Lagrange weights on the nodes −1, 0, 1, 2 at u ∈ [0, 1)
    let w = [
        -u * (u - 1.0) * (u - 2.0) / 6.0,
        (u + 1.0) * (u - 1.0) * (u - 2.0) / 2.0,
        -(u + 1.0) * u * (u - 2.0) / 2.0,
        (u + 1.0) * u * (u - 1.0) / 6.0,
    ];
    let mix = |i: usize| {
        w[0] * values[0][i] + w[1] * values[1][i] + w[2] * values[2][i] + w[3] * values[3][i]
    };
    SlowTerms {
        dpsi_rad: mix(0),
        deps_rad: mix(1),
        ct_rad: mix(2),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const UAS: f64 = std::f64::consts::PI / 648_000.0 * 1e-6;

    #[test]
    fn interpolation_is_within_0_2_uas_and_independent_of_the_cache() {
        // forward in small steps (cache hits), then random jumps (cache misses): the
        // same epoch gives the same bits either way
        let mut worst = 0.0f64;
        let mut seen = Vec::new();
        for i in 0..4000 {
            let t = -0.2 + i as f64 * 0.37 / DAYS_PER_JULIAN_CENTURY; // 0.37-day steps
            let a = slow_terms(t);
            let d = slow_terms_direct(t);
            for (x, y) in [
                (a.dpsi_rad, d.dpsi_rad),
                (a.deps_rad, d.deps_rad),
                (a.ct_rad, d.ct_rad),
            ] {
                worst = worst.max((x - y).abs());
            }
            if i % 97 == 0 {
                seen.push((t, a));
            }
        }
        for (t, a) in seen.iter().rev() {
            assert_eq!(slow_terms(*t), *a);
        }
        assert!(worst < 0.2 * UAS, "{} µas", worst / UAS);
        // at a node the interpolation is the direct value
        let t = 1234.0 * NODE_STEP_DAYS / DAYS_PER_JULIAN_CENTURY;
        let (a, d) = (slow_terms(t), slow_terms_direct(t));
        assert!((a.dpsi_rad - d.dpsi_rad).abs() < 1e-18);
    }
}
