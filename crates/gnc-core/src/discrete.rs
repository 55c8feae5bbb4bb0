//! Digital command primitives — SPEC §2 notation.
//!
//! `Zh(t_k, T_u, x_k) = x_k` for `t ∈ [t_k, t_k+1)` (zero-order hold),
//! `Qntr(a, x) = a · E[x/a + 0.5 · Sign x]` (level quantiser, step `a`, `E` = truncation
//! toward zero), `Sat(b, x)` = `x` clamped to `[−b, b]`.
use crate::error::positive;
use crate::{ParamError, Vec3};

/// `Sign x ∈ {−1, 0, 1}` (NaN gives 0).
#[inline]
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// `Sat(b, x)`: `x` clamped to `[−b, b]` (`b ≥ 0`). A NaN `x` gives 0 — the safe value
/// for a command about to reach hardware.
#[inline]
pub fn sat(b: f64, x: f64) -> f64 {
    if x.is_nan() {
        0.0
    } else {
        x.clamp(-b.abs(), b.abs())
    }
}

/// `Sat(b, x)` per component.
#[inline]
pub fn sat3(b: f64, x: &Vec3) -> Vec3 {
    Vec3::new(sat(b, x.x), sat(b, x.y), sat(b, x.z))
}

/// The level quantiser `Qntr(a, ·)` with a validated step `a > 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quantizer {
    step: f64,
}

impl Quantizer {
    /// Quantiser with level step `step > 0`.
    pub fn new(step: f64) -> Result<Self, ParamError> {
        Ok(Self {
            step: positive("quantizer step", step)?,
        })
    }

    /// The step `a`.
    pub fn step(&self) -> f64 {
        self.step
    }

    /// `Qntr(a, x) = a · E[x/a + 0.5 · Sign x]`: rounds half away from zero to a multiple
    /// of `a`. A non-finite `x` gives 0.
    #[inline]
    pub fn apply(&self, x: f64) -> f64 {
        if !x.is_finite() {
            return 0.0;
        }
        let n = x / self.step;
        // Beyond 2^52 levels every representable x is already on the grid (and x/a may
        // overflow): return x itself.
        if !n.is_finite() || n.abs() >= 4.503_599_627_370_496e15 {
            return x;
        }
        self.step * libm::trunc(n + 0.5 * sign(x))
    }
}

/// Zero-order hold `Zh`: keeps the value sampled at `t_k` until the next sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZeroOrderHold<T: Copy> {
    value: T,
    t_k_s: f64,
}

impl<T: Copy> ZeroOrderHold<T> {
    /// A hold that outputs `initial` until the first sample.
    pub const fn new(initial: T) -> Self {
        Self {
            value: initial,
            t_k_s: f64::NEG_INFINITY,
        }
    }

    /// Samples `x_k` at `t_k`.
    pub fn sample(&mut self, t_k_s: f64, x_k: T) {
        self.value = x_k;
        self.t_k_s = t_k_s;
    }

    /// `Zh(t_k, T_u, x_k)` for any `t ≥ t_k`: the held value.
    pub fn value(&self) -> T {
        self.value
    }

    /// Time of the held sample.
    pub fn sampled_at_s(&self) -> f64 {
        self.t_k_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiser_rounds_half_away_from_zero() {
        let q = Quantizer::new(0.5).unwrap();
        // E[x/a + 0.5 Sign x] by hand: 0.74/0.5 = 1.48 → E[1.98] = 1 → 0.5; 0.75 → E[2.0] = 2 → 1.0.
        assert_eq!(q.apply(0.74), 0.5);
        assert_eq!(q.apply(0.75), 1.0);
        assert_eq!(q.apply(-0.75), -1.0);
        assert_eq!(q.apply(-0.24), 0.0);
        assert_eq!(q.apply(0.0), 0.0);
        assert_eq!(q.apply(f64::NAN), 0.0);
        assert!(Quantizer::new(0.0).is_err());
    }

    #[test]
    fn saturation_bounds_and_nan() {
        assert_eq!(sat(2.0, 3.0), 2.0);
        assert_eq!(sat(2.0, -3.0), -2.0);
        assert_eq!(sat(2.0, 1.5), 1.5);
        assert_eq!(sat(2.0, f64::NAN), 0.0);
        assert_eq!(sat(2.0, f64::NEG_INFINITY), -2.0);
    }

    #[test]
    fn hold_keeps_the_sample() {
        let mut h = ZeroOrderHold::new(0.0);
        h.sample(1.0, 5.0);
        assert_eq!(h.value(), 5.0);
        assert_eq!(h.sampled_at_s(), 1.0);
    }
}
