//! Pulse-width modulation of an on/off thruster — SPEC §3:
//!
//! ```text
//! p_p(t) = P^m · PWM(t − T_zu^e, t_r, τ_m, v),   t_r+1 = t_r + T_u^e
//! PWM(t, t_s, τ_m, v) = Sign v  for t ∈ [t_s, t_s + τ_s),  0 for t ∈ [t_s + τ_s, t_s+1)
//! τ_s = 0 if |v| ≤ τ_m,  else Sat(T_u^e, |v|)
//! ```
//!
//! `v` is the commanded on-time (s) computed at `t_r`, `τ_m` the minimum on-time (dead
//! zone), `T_zu^e` the command delay. So the single on-window of period r is
//!
//! ```text
//! [t_r + T_zu^e,  t_r + T_zu^e + τ_s)
//! ```
//!
//! — one window per period per thruster, lying inside the delayed period
//! `[t_r + T_zu^e, t_r + T_zu^e + T_u^e)`. The delay is a pure transport delay: the whole
//! pulse is shifted, even when it runs past `t_r + T_u^e` (SPEC **Reading**: the printed
//! domain `t ∈ [t_r, t_r+1)` would otherwise cut the tail of a long delayed pulse, which
//! the next period's formula does not pick up).
//!
//! A thruster only pushes one way, so the modulator output `Sign v` is read as a thrust
//! fraction in {0, 1}: **a negative (or NaN) `v` means off**, like `|v| ≤ τ_m`.
use crate::ParamError;
use crate::error::{non_negative, positive};

/// The PWM of SPEC §3 with validated `T_u^e`, `τ_m`, `T_zu^e`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pwm {
    period_s: f64,
    min_on_s: f64,
    delay_s: f64,
}

impl Pwm {
    /// `T_u^e > 0`, `0 ≤ τ_m < T_u^e`, `0 ≤ T_zu^e < T_u^e` (s).
    pub fn new(period_s: f64, min_on_s: f64, delay_s: f64) -> Result<Self, ParamError> {
        let period_s = positive("period_s", period_s)?;
        let min_on_s = non_negative("min_on_s", min_on_s)?;
        let delay_s = non_negative("delay_s", delay_s)?;
        if min_on_s >= period_s {
            return Err(ParamError::new(
                "min_on_s",
                min_on_s,
                "0 <= min_on_s < period_s",
            ));
        }
        if delay_s >= period_s {
            return Err(ParamError::new(
                "delay_s",
                delay_s,
                "0 <= delay_s < period_s",
            ));
        }
        Ok(Self {
            period_s,
            min_on_s,
            delay_s,
        })
    }

    /// `T_u^e` (s).
    pub fn period_s(&self) -> f64 {
        self.period_s
    }

    /// `τ_m` (s).
    pub fn min_on_s(&self) -> f64 {
        self.min_on_s
    }

    /// `T_zu^e` (s).
    pub fn delay_s(&self) -> f64 {
        self.delay_s
    }

    /// Pulse width `τ_s` for command `v`: 0 if `v ≤ τ_m` (dead zone; negative or NaN `v`
    /// is off), else `min(v, T_u^e)`.
    pub fn on_time_s(&self, v_s: f64) -> f64 {
        if v_s > self.min_on_s {
            v_s.min(self.period_s)
        } else {
            0.0
        }
    }

    /// The on-window `[t_on, t_off) = [t_r + T_zu^e, t_r + T_zu^e + τ_s)` of the period
    /// starting at `t_r` for command `v`, or `None` when `τ_s = 0` or `t_r` is not finite.
    pub fn window(&self, t_r_s: f64, v_s: f64) -> Option<(f64, f64)> {
        let width = self.on_time_s(v_s);
        let t_on = t_r_s + self.delay_s;
        if width > 0.0 && t_on.is_finite() {
            Some((t_on, t_on + width))
        } else {
            None
        }
    }

    /// Thrust fraction `p_p(t)/P^m` ∈ {0, 1} at time `t` for the command `v` issued at
    /// `t_r` (1 inside [`Self::window`], 0 elsewhere and for non-finite inputs).
    pub fn thrust_fraction(&self, t_s: f64, t_r_s: f64, v_s: f64) -> f64 {
        match self.window(t_r_s, v_s) {
            Some((on, off)) if t_s >= on && t_s < off => 1.0,
            _ => 0.0,
        }
    }

    /// Windows of eight thrusters for their commands `v` issued at `t_r`.
    pub fn windows(&self, t_r_s: f64, v_s: &[f64; 8]) -> [Option<(f64, f64)>; 8] {
        let mut out = [None; 8];
        for (slot, v) in out.iter_mut().zip(v_s.iter()) {
            *slot = self.window(t_r_s, *v);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_dead_zone_saturation_and_delay() {
        let p = Pwm::new(32.0, 0.5, 2.0).unwrap();
        assert_eq!(p.window(100.0, 0.5), None);
        assert_eq!(p.window(100.0, -10.0), None);
        assert_eq!(p.window(100.0, f64::NAN), None);
        assert_eq!(p.window(100.0, 3.0), Some((102.0, 105.0)));
        assert_eq!(p.window(100.0, 50.0), Some((102.0, 134.0)));
        assert_eq!(p.thrust_fraction(101.9, 100.0, 3.0), 0.0);
        assert_eq!(p.thrust_fraction(102.0, 100.0, 3.0), 1.0);
        assert_eq!(p.thrust_fraction(105.0, 100.0, 3.0), 0.0);
        assert!(Pwm::new(32.0, 32.0, 0.0).is_err());
        assert!(Pwm::new(32.0, 0.0, 32.0).is_err());
        assert!(Pwm::new(0.0, 0.0, 0.0).is_err());
        assert!(Pwm::new(4.0, -0.1, 0.0).is_err());
    }
}
