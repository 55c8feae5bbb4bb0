//! Fundamental (Delaunay) arguments of the luni-solar nutation, linear in time, as used
//! by the IAU 2000B model (McCarthy & Luzum 2003; Simon et al. 1994, A&A 282, 663; the
//! constants are those of ERFA `eraNut00b`, BSD-3 © NumFOCUS / IAU SOFA Board), and the
//! harmonics `e^{i k a}`, `k = 0..4`, from which every series term is built by complex
//! products (one `sin_cos` per argument instead of one per term).
//!
//! The same arguments serve the complementary terms of the equation of the equinoxes
//! (`super::equinoxes`): IERS 2003 adds t² and higher terms to them (e.g. 7.47″ t² for
//! Ω), which changes those terms by < 0.03 µas over 1950–2050, so they are left out.

/// Arcseconds to radians.
pub const ARCSEC_TO_RAD: f64 = std::f64::consts::PI / 648_000.0;
/// Arcseconds in a full turn.
const TURN_ARCSEC: f64 = 1_296_000.0;

/// Largest multiple of an argument in the series (|k| ≤ 4).
pub const MAX_MULTIPLE: usize = 4;

/// The five Delaunay arguments `l, l', F, D, Ω` (rad) at `t` Julian centuries of TT.
pub fn delaunay_rad(t: f64) -> [f64; 5] {
    let arg = |c0: f64, c1: f64| (c0 + c1 * t).rem_euclid(TURN_ARCSEC) * ARCSEC_TO_RAD;
    [
        arg(485_868.249_036, 1_717_915_923.217_8), // l  mean anomaly of the Moon
        arg(1_287_104.793_05, 129_596_581.048_1),  // l' mean anomaly of the Sun
        arg(335_779.526_232, 1_739_527_262.847_8), // F  mean argument of latitude of the Moon
        arg(1_072_260.703_69, 1_602_961_601.209_0), // D  mean elongation of the Moon from the Sun
        arg(450_160.398_036, -6_962_890.543_1),    // Ω  mean longitude of the Moon's node
    ]
}

/// `(cos k a_j, sin k a_j)` for the five arguments and `k = −4..=4` (index `k + 4`), so
/// that a term is four complex products without a branch.
#[derive(Debug, Clone, Copy)]
pub struct Harmonics {
    e: [[(f64, f64); 2 * MAX_MULTIPLE + 1]; 5],
    args: [f64; 5],
}

impl Harmonics {
    /// Harmonics of the Delaunay arguments at `t` Julian centuries of TT.
    pub fn at(t: f64) -> Self {
        Self::of(&delaunay_rad(t))
    }

    /// Harmonics of given arguments (rad).
    pub fn of(args: &[f64; 5]) -> Self {
        let m = MAX_MULTIPLE;
        let mut e = [[(1.0, 0.0); 2 * MAX_MULTIPLE + 1]; 5];
        for (row, a) in e.iter_mut().zip(args) {
            let (s1, c1) = a.sin_cos();
            for k in 1..=m {
                let (c, s) = row[m + k - 1];
                let next = (c * c1 - s * s1, s * c1 + c * s1);
                row[m + k] = next;
                row[m - k] = (next.0, -next.1);
            }
        }
        Self { e, args: *args }
    }

    /// The arguments `l, l', F, D, Ω` (rad).
    pub fn args(&self) -> &[f64; 5] {
        &self.args
    }

    /// `(cos θ, sin θ)` of `θ = Σ n_j a_j` (each |n_j| ≤ 4).
    #[inline]
    pub fn cos_sin(&self, n: &[i8; 5]) -> (f64, f64) {
        let idx = |j: usize| (n[j] + MAX_MULTIPLE as i8) as usize;
        let (mut c, mut s) = self.e[0][idx(0)];
        for j in 1..5 {
            let (ck, sk) = self.e[j][idx(j)];
            (c, s) = (c * ck - s * sk, s * ck + c * sk);
        }
        (c, s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn harmonic_products_match_direct_evaluation() {
        for t in [-0.3, 0.0, 0.151, 0.5] {
            let h = Harmonics::at(t);
            let a = delaunay_rad(t);
            for n in [
                [1i8, 0, 2, -2, 2],
                [-1, 0, 2, 4, 2],
                [0, -2, 2, -2, 1],
                [3, 0, 2, 0, 2],
            ] {
                let theta: f64 = n.iter().zip(a).map(|(&k, x)| f64::from(k) * x).sum();
                let (c, s) = h.cos_sin(&n);
                assert!((c - theta.cos()).abs() < 1e-14 && (s - theta.sin()).abs() < 1e-14);
            }
        }
    }
}
