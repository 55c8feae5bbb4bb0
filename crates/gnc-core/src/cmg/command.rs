//! The digital gimbal-rate command — SPEC §2: `u_pk = Sat(β̇^m, Qntr(β̇_0, v_pk))`, held
//! over the control period `T_u` by the executive.
use super::Gimbals;
use crate::ParamError;
use crate::discrete::{Quantizer, sat};
use crate::error::positive;

/// Saturation `β̇^m` and rate quantum `β̇_0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GimbalRateCommand {
    rate_max_rad_s: f64,
    quantizer: Quantizer,
}

impl GimbalRateCommand {
    /// `rate_max_rad_s = β̇^m > 0`, `quantum_rad_s = β̇_0` with `0 < β̇_0 ≤ β̇^m`.
    pub fn new(rate_max_rad_s: f64, quantum_rad_s: f64) -> Result<Self, ParamError> {
        let m = positive("rate_max_rad_s", rate_max_rad_s)?;
        let q = positive("rate_quantum_rad_s", quantum_rad_s)?;
        if q > m {
            return Err(ParamError::new(
                "rate_quantum_rad_s",
                q,
                "<= rate_max_rad_s",
            ));
        }
        Ok(Self {
            rate_max_rad_s: m,
            quantizer: Quantizer::new(q)?,
        })
    }

    /// `β̇^m` (rad/s).
    pub fn rate_max_rad_s(&self) -> f64 {
        self.rate_max_rad_s
    }

    /// `β̇_0` (rad/s).
    pub fn quantum_rad_s(&self) -> f64 {
        self.quantizer.step()
    }

    /// `u_p = Sat(β̇^m, Qntr(β̇_0, v_p))` per gimbal; returns the command and whether any
    /// component saturated.
    pub fn apply(&self, v_rad_s: &Gimbals) -> (Gimbals, bool) {
        let mut saturated = false;
        let u = v_rad_s.map(|v| {
            let q = self.quantizer.apply(v);
            if q.abs() > self.rate_max_rad_s {
                saturated = true;
            }
            sat(self.rate_max_rad_s, q)
        });
        (u, saturated)
    }
}
