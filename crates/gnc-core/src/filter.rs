//! First-order discrete filter of the error quaternion's vector part — SPEC §5.
//!
//! Per axis, `W(s) = 1/(1 + T_f s)` discretised without hold at period `T_q`:
//! `b1 = −exp(−T_q/T_f)`, `x_{s+1} = −b1 x_s + b1 e_s`,
//! `e^f_s = −(1 + b1) x_s + (1 + b1) e_s`; transfer `(1 + b1)/(1 + b1 z⁻¹)`, unit DC gain.
//! `T_f = 0` means no filtering (`b1 = 0`, `e^f = e`).
use crate::error::{non_negative, positive};
use crate::{ParamError, Vec3, finite};

/// The three-axis first-order filter (one time constant for all axes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorFilter {
    b1: f64,
    x: Vec3,
}

impl ErrorFilter {
    /// Filter with sample period `t_q_s > 0` and time constant `t_f_s ≥ 0`.
    pub fn new(t_q_s: f64, t_f_s: f64) -> Result<Self, ParamError> {
        let t_q = positive("t_q_s", t_q_s)?;
        let t_f = non_negative("t_f_s", t_f_s)?;
        let b1 = if t_f == 0.0 {
            0.0
        } else {
            -libm::exp(-t_q / t_f)
        };
        Ok(Self {
            b1,
            x: Vec3::zeros(),
        })
    }

    /// The coefficient `b1 = −exp(−T_q/T_f)`.
    pub fn b1(&self) -> f64 {
        self.b1
    }

    /// Internal state `x_s`.
    pub fn state(&self) -> Vec3 {
        self.x
    }

    /// Sets the state so that a constant input `e` is already at steady state
    /// (`x = b1 e/(1 + b1)`): the first output equals `e`, no start-up transient.
    pub fn prime(&mut self, e: &Vec3) {
        if finite::vec3(e) {
            self.x = e * (self.b1 / (1.0 + self.b1));
        }
    }

    /// One step: returns `e^f_s` and advances the state. A non-finite input leaves the
    /// state untouched and returns `None` (the caller flags the sample).
    pub fn step(&mut self, e: &Vec3) -> Option<Vec3> {
        if !finite::vec3(e) {
            return None;
        }
        let g = 1.0 + self.b1;
        let out = (e - self.x) * g;
        self.x = self.x * (-self.b1) + e * self.b1;
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn step_response_matches_closed_form() {
        // Unit step: e^f_s = (1 + b1) Σ_{k=0}^{s} (−b1)^k = 1 − (−b1)^{s+1}, −b1 = exp(−T_q/T_f).
        let (t_q, t_f) = (0.125, 0.4);
        let mut f = ErrorFilter::new(t_q, t_f).unwrap();
        let pole = libm::exp(-t_q / t_f);
        for s in 0..40 {
            let y = f.step(&Vec3::new(1.0, -2.0, 0.5)).unwrap();
            let expected = 1.0 - libm::pow(pole, (s + 1) as f64);
            assert_relative_eq!(y.x, expected, epsilon = 1e-14);
            assert_relative_eq!(y.y, -2.0 * expected, epsilon = 1e-14);
        }
    }

    #[test]
    fn zero_time_constant_is_pass_through_and_bad_params_rejected() {
        let mut f = ErrorFilter::new(0.125, 0.0).unwrap();
        assert_eq!(
            f.step(&Vec3::new(3.0, 2.0, 1.0)),
            Some(Vec3::new(3.0, 2.0, 1.0))
        );
        assert!(ErrorFilter::new(0.0, 1.0).is_err());
        assert!(ErrorFilter::new(0.1, -1.0).is_err());
        assert!(ErrorFilter::new(0.1, f64::NAN).is_err());
    }

    #[test]
    fn nan_input_is_rejected_without_corrupting_state() {
        let mut f = ErrorFilter::new(0.125, 0.5).unwrap();
        f.step(&Vec3::new(1.0, 1.0, 1.0));
        let before = f.state();
        assert!(f.step(&Vec3::new(f64::NAN, 0.0, 0.0)).is_none());
        assert_eq!(f.state(), before);
    }
}
