//! `(sin β, cos β)` of the four gimbal angles, carried through one RK4 step by the angle
//! addition formulas instead of four `sin_cos` calls per stage.
//!
//! Without a servo lag the gimbal rate `β̇ = Sat(β̇_hw, u)` is the held command, constant
//! over a step (SPEC §2, §6), so the RK4 stages see `β_0`, `β_0 + β̇ h/2` (twice) and
//! `β_0 + β̇ h`. Their sines and cosines follow exactly from those of `β_0` and of the
//! increments `δ = β̇ h/2`, `β̇ h`:
//!
//! ```text
//! sin(β + δ) = sin β cos δ + cos β sin δ,   cos(β + δ) = cos β cos δ − sin β sin δ
//! ```
//!
//! (no approximation: only the rounding differs, by about one ulp). The increments are
//! small (|β̇| ≤ 1 rad/s, h = 0.125 s in EO), where [`sin_cos_small`] evaluates the Taylor
//! series to below half an ulp of truncation error; larger arguments go to `f64::sin_cos`.
use gnc_core::cmg::Gimbals;

/// `(sin β_p, cos β_p)` for the four gimbals.
pub type GimbalTrig = [(f64, f64); 4];

/// `(sin β_p, cos β_p)` with `f64::sin_cos`.
pub fn gimbal_trig(beta: &Gimbals) -> GimbalTrig {
    beta.map(f64::sin_cos)
}

/// Largest |x| for which [`sin_cos_small`] uses its series.
pub const SMALL_ANGLE_RAD: f64 = 0.25;

/// `(sin x, cos x)`. For |x| ≤ [`SMALL_ANGLE_RAD`] the Maclaurin series to x¹³ (sin) and
/// x¹⁴ (cos): the alternating series' truncation error is below the first omitted term,
/// 0.25¹⁵/15! ≈ 7·10⁻²² (≈ 10⁻²¹ relative to sin x ≥ 0.6 x … far below the 1.1·10⁻¹⁶ ulp);
/// otherwise `f64::sin_cos`.
pub fn sin_cos_small(x: f64) -> (f64, f64) {
    if x.abs() > SMALL_ANGLE_RAD {
        return x.sin_cos();
    }
    let x2 = x * x;
    // 1/n! coefficients.
    const S3: f64 = -1.0 / 6.0;
    const S5: f64 = 1.0 / 120.0;
    const S7: f64 = -1.0 / 5040.0;
    const S9: f64 = 1.0 / 362_880.0;
    const S11: f64 = -1.0 / 39_916_800.0;
    const S13: f64 = 1.0 / 6_227_020_800.0;
    const C2: f64 = -0.5;
    const C4: f64 = 1.0 / 24.0;
    const C6: f64 = -1.0 / 720.0;
    const C8: f64 = 1.0 / 40_320.0;
    const C10: f64 = -1.0 / 3_628_800.0;
    const C12: f64 = 1.0 / 479_001_600.0;
    const C14: f64 = -1.0 / 87_178_291_200.0;
    let ps = S3 + x2 * (S5 + x2 * (S7 + x2 * (S9 + x2 * (S11 + x2 * S13))));
    let pc = C4 + x2 * (C6 + x2 * (C8 + x2 * (C10 + x2 * (C12 + x2 * C14))));
    let s = x + x * x2 * ps;
    let c = 1.0 + x2 * (C2 + x2 * pc);
    (s, c)
}

/// `(sin, cos)` of `β_p + δ_p` from those of `β_p` and `δ_p` (angle addition).
pub fn rotate(trig: &GimbalTrig, inc: &GimbalTrig) -> GimbalTrig {
    std::array::from_fn(|p| {
        let (s, c) = trig[p];
        let (sd, cd) = inc[p];
        (s * cd + c * sd, c * cd - s * sd)
    })
}

/// `(sin, cos)` of `rates_p · dt` for the four gimbals.
pub fn increments(rates: &Gimbals, dt_s: f64) -> GimbalTrig {
    rates.map(|w| sin_cos_small(w * dt_s))
}

/// `(sin 2δ, cos 2δ)` from `(sin δ, cos δ)`: `2 sin δ cos δ` and `1 − 2 sin² δ` (the
/// double-angle formulas; for the small increments here, within 3 ulp of `sin_cos(2δ)`).
pub fn doubled(inc: &GimbalTrig) -> GimbalTrig {
    inc.map(|(s, c)| (2.0 * s * c, 1.0 - 2.0 * s * s))
}

/// The stage increments of one RK4 step, `(sin, cos)` of `β̇ h/2` and `β̇ h`, kept while the
/// held rates and the step stay the same (a command is held over `T_u`, several steps).
/// The full-step increments are the half-step ones doubled ([`doubled`]).
#[derive(Clone, Copy, Debug, Default)]
pub struct IncrementCache {
    key: Option<(Gimbals, f64)>,
    half: GimbalTrig,
    full: GimbalTrig,
}

impl IncrementCache {
    /// `(half-step, full-step)` increments for `rates` and step `h_s` (recomputed only when
    /// either changed; exact comparison, so the result is the same as without the cache).
    pub fn get(&mut self, rates: &Gimbals, h_s: f64) -> (&GimbalTrig, &GimbalTrig) {
        if self.key != Some((*rates, h_s)) {
            self.half = increments(rates, 0.5 * h_s);
            self.full = doubled(&self.half);
            self.key = Some((*rates, h_s));
        }
        (&self.half, &self.full)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in ulps of `b` from `a`.
    fn ulps(a: f64, b: f64) -> f64 {
        (a - b).abs() / (a.abs().max(f64::MIN_POSITIVE) * f64::EPSILON)
    }

    #[test]
    fn series_matches_libm_to_an_ulp_on_its_range() {
        // Reference: the platform libm (correctly rounded to < 1 ulp); 2·10⁵ points across
        // [−0.25, 0.25], plus the end points and tiny arguments.
        let mut worst_s = 0.0_f64;
        let mut worst_c = 0.0_f64;
        let n = 200_000;
        let mut xs: Vec<f64> = (0..=n)
            .map(|i| -SMALL_ANGLE_RAD + 2.0 * SMALL_ANGLE_RAD * i as f64 / n as f64)
            .collect();
        xs.extend([1e-300, -1e-12, 3e-9, SMALL_ANGLE_RAD, -SMALL_ANGLE_RAD]);
        for x in xs {
            let (s, c) = sin_cos_small(x);
            let (s0, c0) = x.sin_cos();
            if s0 != 0.0 {
                worst_s = worst_s.max(ulps(s0, s));
            } else {
                assert_eq!(s, 0.0);
            }
            worst_c = worst_c.max(ulps(c0, c));
        }
        assert!(worst_s <= 1.0, "sin: {worst_s} ulp");
        assert!(worst_c <= 1.0, "cos: {worst_c} ulp");
        assert_eq!(sin_cos_small(0.0), (0.0, 1.0));
        // Beyond the range: libm itself.
        assert_eq!(sin_cos_small(1.3), 1.3_f64.sin_cos());
    }

    #[test]
    fn doubled_half_step_is_the_full_step_increment() {
        // Reference: libm's sin_cos of the full increment, across the rates a gimbal can
        // have (|β̇| ≤ 4 rad/s, h = 0.125 s: |β̇ h| ≤ 0.5, past the series' range too).
        let h = 0.125;
        let mut worst = 0.0_f64;
        for i in 0..=20_000 {
            let w = -4.0 + 8.0 * f64::from(i) / 20_000.0;
            let mut cache = IncrementCache::default();
            let (_, full) = cache.get(&[w, -w, 0.5 * w, 0.0], h);
            for (p, &(s, c)) in full.iter().enumerate() {
                let (s0, c0) = ([w, -w, 0.5 * w, 0.0][p] * h).sin_cos();
                if s0 != 0.0 {
                    worst = worst.max(ulps(s0, s));
                } else {
                    assert_eq!(s, 0.0);
                }
                worst = worst.max(ulps(c0, c));
            }
        }
        assert!(worst <= 3.0, "{worst} ulp");
    }

    #[test]
    fn angle_addition_gives_the_trig_of_the_sum() {
        let beta = [0.3, 2.0, -0.5, 1.1e3];
        let rates = [0.1, -0.9, 0.0, 0.45];
        let dt = 0.0625;
        let r = rotate(&gimbal_trig(&beta), &increments(&rates, dt));
        for p in 0..4 {
            // The reference rounds β + δ first: an error of up to ½ ulp(β) in the angle.
            let tol = 4.0 * f64::EPSILON * beta[p].abs().max(1.0);
            let (s, c) = (beta[p] + rates[p] * dt).sin_cos();
            assert!((r[p].0 - s).abs() < tol, "sin {p}: {} vs {s}", r[p].0);
            assert!((r[p].1 - c).abs() < tol, "cos {p}: {} vs {c}", r[p].1);
        }
        // A zero rate (stuck gimbal) leaves the angle's trig bit for bit unchanged.
        assert_eq!(r[2], beta[2].sin_cos());
    }
}
