//! Three-CMG law for one failed gyrodyne (our fault-tolerant law; SPEC §2 asks for one).
//!
//! With CMG `k` failed (gimbal stuck or rotor off), the remaining three columns of
//! `A_h(β)` form a square 3×3 matrix `A_3`: the rates are `v = A_3⁻¹ m^g` (no redundancy
//! left, so no distribution row), the failed gimbal gets `v_k = 0`. Near the three-CMG
//! singular set (`|det A_3| < δ`) the singularity-robust inverse
//! `A_3ᵗ (A_3 A_3ᵗ + λ² I)⁻¹` with `λ = λ0 (1 − |det|/δ)` keeps the rates bounded, at the
//! cost of a torque error, and the output is flagged. Losing a CMG shrinks the envelope:
//! the failed pair can make at most 1 (instead of 2) units of momentum.
use super::Gimbals;
use super::geometry::jacobian;
use crate::{Mat3, ParamError, Vec3, finite};

/// Output of the three-CMG solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DegradedOutput {
    /// Gimbal rates (rad/s); the failed one is 0.
    pub v_rad_s: Gimbals,
    /// `det A_3`.
    pub det: f64,
    /// The damped inverse was used.
    pub near_singular: bool,
    /// Input was invalid (zero rates).
    pub invalid_input: bool,
}

/// The three-CMG law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DegradedLaw {
    delta: f64,
    lambda0: f64,
}

impl DegradedLaw {
    /// Singular threshold `0 < δ < 1` on `|det A_3|`, damping `λ0 > 0`.
    pub fn new(delta: f64, lambda0: f64) -> Result<Self, ParamError> {
        if !(delta.is_finite() && delta > 0.0 && delta < 1.0) {
            return Err(ParamError::new("delta_sing", delta, "0 < delta_sing < 1"));
        }
        if !(lambda0.is_finite() && lambda0 > 0.0) {
            return Err(ParamError::new("lambda0", lambda0, "finite and > 0"));
        }
        Ok(Self { delta, lambda0 })
    }

    /// Rates for `m^g` at `β` with CMG index `failed` (0..4) out of the loop.
    pub fn solve(&self, beta: &Gimbals, m_g: &Vec3, failed: usize) -> DegradedOutput {
        let bad = DegradedOutput {
            v_rad_s: [0.0; 4],
            det: 0.0,
            near_singular: false,
            invalid_input: true,
        };
        if failed > 3 || !beta.iter().all(|b| b.is_finite()) || !finite::vec3(m_g) {
            return bad;
        }
        let a = jacobian(beta);
        let mut cols = [Vec3::zeros(); 3];
        let mut idx = [0usize; 3];
        let mut n = 0;
        for (p, col) in a.column_iter().enumerate() {
            if p != failed {
                if let (Some(c), Some(i)) = (cols.get_mut(n), idx.get_mut(n)) {
                    *c = col.into_owned();
                    *i = p;
                }
                n += 1;
            }
        }
        let [c0, c1, c2] = cols;
        let a3 = Mat3::from_columns(&[c0, c1, c2]);
        let det = a3.determinant();
        let (w, near) = if det.abs() >= self.delta {
            (a3.try_inverse().map(|inv| inv * m_g), false)
        } else {
            let lam = self.lambda0 * (1.0 - det.abs() / self.delta);
            let m = a3 * a3.transpose() + Mat3::identity() * (lam * lam);
            (
                m.try_inverse().map(|inv| a3.transpose() * (inv * m_g)),
                true,
            )
        };
        let Some(w) = w.filter(finite::vec3) else {
            return bad;
        };
        let mut v = [0.0; 4];
        for (i, val) in idx.iter().zip(w.iter()) {
            if let Some(slot) = v.get_mut(*i) {
                *slot = *val;
            }
        }
        DegradedOutput {
            v_rad_s: v,
            det,
            near_singular: near,
            invalid_input: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use nalgebra::Vector4;

    #[test]
    fn three_cmgs_realise_the_demand_away_from_singularity() {
        let law = DegradedLaw::new(0.05, 0.05).unwrap();
        let beta = [0.4, 2.6, -0.3, 2.9];
        let m = Vec3::new(0.01, -0.02, 0.015);
        for failed in 0..4 {
            let out = law.solve(&beta, &m, failed);
            assert!(
                !out.near_singular && !out.invalid_input,
                "failed {failed}: det {}",
                out.det
            );
            assert_eq!(out.v_rad_s[failed], 0.0);
            assert_relative_eq!(
                jacobian(&beta) * Vector4::from(out.v_rad_s),
                m,
                epsilon = 1e-13
            );
        }
    }
}
