//! The distribution function `f_ρ(β)` of SPEC §2 and its gradient `a_f = ∂f_ρ/∂β`.
//!
//! With `x12 = x1 + x2`, `x34 = x3 + x4`, `y = y1 + y2`, `z = −(z3 + z4)` (EO prints
//! `z1 + z2`: misprint), `q_s = (4 − s²)^½`, `x̃12 = x12/q_y`, `x̃34 = x34/q_z`:
//!
//! ```text
//! f_ρ(β) = x̃12 − x̃34 + ρ (x̃12 x̃34 − 1),   0 < ρ < 1
//! ```
//! `f_ρ = 0` ⇔ `x̃34 = (x̃12 − ρ)/(1 − ρ x̃12)`, a monotone map of `[−1, 1]` onto itself:
//! both pairs reach their collinear (saturated) state together, only on the envelope.
use super::Gimbals;
use crate::{ParamError, finite};
use nalgebra::Vector4;

/// Smallest `q_s` used in divisions (only the exact corner `|s| = 2`, `x = 0` reaches it;
/// `q_s³` stays representable).
pub(crate) const Q_MIN: f64 = 1e-100;

/// The pair quantities of SPEC §2 at one `β`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairState {
    /// `x_p = cos β_p`.
    pub x: Gimbals,
    /// `sin β_p` (`y_p` for p = 1, 2; `z_p` for p = 3, 4).
    pub s: Gimbals,
    /// `x12 = x1 + x2`.
    pub x12: f64,
    /// `x34 = x3 + x4`.
    pub x34: f64,
    /// `y = y1 + y2`.
    pub y: f64,
    /// `z = −(z3 + z4)`.
    pub z: f64,
    /// `q_y = (4 − y²)^½` (≥ `Q_MIN`).
    pub q_y: f64,
    /// `q_z = (4 − z²)^½` (≥ `Q_MIN`).
    pub q_z: f64,
    /// `x̃12 = x12/q_y`.
    pub xt12: f64,
    /// `x̃34 = x34/q_z`.
    pub xt34: f64,
}

impl PairState {
    /// Evaluates the pair quantities at `β`.
    pub fn at(beta: &Gimbals) -> Self {
        let [b1, b2, b3, b4] = *beta;
        let (s1, x1) = libm::sincos(b1);
        let (s2, x2) = libm::sincos(b2);
        let (s3, x3) = libm::sincos(b3);
        let (s4, x4) = libm::sincos(b4);
        let x12 = x1 + x2;
        let x34 = x3 + x4;
        let y = s1 + s2;
        let z = -(s3 + s4);
        // q_s = (4 − s²)^½ without cancellation near |s| = 2: x12² + y² = 4 cos²((β1 − β2)/2),
        // so 4 − y² = x12² + 4 sin²((β1 − β2)/2) (and likewise for pair 3-4).
        // Both legs lie in [−2, 2], so x² + y² cannot overflow, and it underflows only when
        // both are below ~1e-154, far under the Q_MIN clamp: a plain root gives hypot's value
        // (to an ulp) at a fraction of its cost.
        let leg = |a: f64, b: f64| libm::sqrt(a * a + b * b).max(Q_MIN);
        let q_y = leg(x12, 2.0 * libm::sin(0.5 * (b1 - b2)));
        let q_z = leg(x34, 2.0 * libm::sin(0.5 * (b3 - b4)));
        Self {
            x: [x1, x2, x3, x4],
            s: [s1, s2, s3, s4],
            x12,
            x34,
            y,
            z,
            q_y,
            q_z,
            xt12: x12 / q_y,
            xt34: x34 / q_z,
        }
    }
}

/// `f_ρ` with its parameter `ρ` and the return gain `k_f` of `Φ_ρ = −k_f f_ρ`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Distribution {
    rho: f64,
    k_f_per_s: f64,
}

impl Distribution {
    /// `0 < ρ < 1`, `k_f > 0` (1/s; SPEC §2 reading `Φ_ρ = −k_f f_ρ`, `k_f > 0`).
    pub fn new(rho: f64, k_f_per_s: f64) -> Result<Self, ParamError> {
        if !(rho.is_finite() && rho > 0.0 && rho < 1.0) {
            return Err(ParamError::new("rho", rho, "0 < rho < 1"));
        }
        if !(k_f_per_s.is_finite() && k_f_per_s > 0.0) {
            return Err(ParamError::new("k_f_per_s", k_f_per_s, "finite and > 0"));
        }
        Ok(Self { rho, k_f_per_s })
    }

    /// `ρ`.
    pub fn rho(&self) -> f64 {
        self.rho
    }

    /// `k_f` (1/s).
    pub fn k_f_per_s(&self) -> f64 {
        self.k_f_per_s
    }

    /// `f_ρ(β) = x̃12 − x̃34 + ρ (x̃12 x̃34 − 1)`.
    pub fn f(&self, p: &PairState) -> f64 {
        p.xt12 - p.xt34 + self.rho * (p.xt12 * p.xt34 - 1.0)
    }

    /// `Φ_ρ(f) = −k_f f` (SPEC §2 **Reading**).
    pub fn phi(&self, f: f64) -> f64 {
        -self.k_f_per_s * f
    }

    /// `∂f/∂x̃12 = 1 + ρ x̃34` and `∂f/∂x̃34 = ρ x̃12 − 1`.
    pub fn partials(&self, p: &PairState) -> (f64, f64) {
        (1.0 + self.rho * p.xt34, self.rho * p.xt12 - 1.0)
    }

    /// `a_f = ∂f_ρ/∂β` (analytic). With `∂x̃12/∂β_p = (∂x12/∂β_p)/q_y + x12 y (∂y/∂β_p)/q_y³`
    /// (`∂x12/∂β_p = −y_p`, `∂y/∂β_p = x_p`, p = 1, 2) and `∂x̃34/∂β_p = −z_p/q_z +
    /// x34 z (∂z/∂β_p)/q_z³` (`∂z/∂β_p = −x_p`, p = 3, 4).
    pub fn gradient(&self, p: &PairState) -> Vector4<f64> {
        let (d12, d34) = self.partials(p);
        let [x1, x2, x3, x4] = p.x;
        let [s1, s2, s3, s4] = p.s;
        let qy3 = p.q_y * p.q_y * p.q_y;
        let qz3 = p.q_z * p.q_z * p.q_z;
        let dxt12 = |xp: f64, yp: f64| -yp / p.q_y + p.x12 * p.y * xp / qy3;
        let dxt34 = |xp: f64, zp: f64| -zp / p.q_z - p.x34 * p.z * xp / qz3;
        Vector4::new(
            d12 * dxt12(x1, s1),
            d12 * dxt12(x2, s2),
            d34 * dxt34(x3, s3),
            d34 * dxt34(x4, s4),
        )
    }

    /// True when every input is finite (helper for callers screening `β`).
    pub fn finite_angles(beta: &Gimbals) -> bool {
        beta.iter().all(|b| b.is_finite()) && finite::vec3(&super::momentum(beta))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gradient_matches_central_differences() {
        let d = Distribution::new(0.5, 1.0).unwrap();
        for beta in [
            [0.3, 2.2, -0.4, 1.9],
            [1.0, 2.0, 3.0, 4.0],
            [-0.2, 1.7, 0.1, -2.5],
        ] {
            let a = d.gradient(&PairState::at(&beta));
            let h = 1e-6;
            for p in 0..4 {
                let mut bp = beta;
                let mut bm = beta;
                bp[p] += h;
                bm[p] -= h;
                let fd = (d.f(&PairState::at(&bp)) - d.f(&PairState::at(&bm))) / (2.0 * h);
                assert!(
                    (a[p] - fd).abs() < 1e-8 * (1.0 + fd.abs()),
                    "p={p}: {} vs {fd}",
                    a[p]
                );
            }
        }
    }

    #[test]
    fn surface_is_the_moebius_map() {
        // On f = 0, x̃34 = (x̃12 − ρ)/(1 − ρ x̃12): check f of a state built that way.
        let d = Distribution::new(0.4, 1.0).unwrap();
        let p = PairState {
            xt12: 0.3,
            xt34: (0.3 - 0.4) / (1.0 - 0.4 * 0.3),
            ..PairState::at(&[0.0; 4])
        };
        assert!(d.f(&p).abs() < 1e-15);
    }

    #[test]
    fn parameters_are_checked() {
        assert!(Distribution::new(0.0, 1.0).is_err());
        assert!(Distribution::new(1.0, 1.0).is_err());
        assert!(Distribution::new(0.5, -1.0).is_err());
        assert!(Distribution::new(f64::NAN, 1.0).is_err());
    }
}
