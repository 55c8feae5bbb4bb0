//! The explicit distribution law — SPEC §2. The gimbal rates `v` solve
//!
//! ```text
//! A_h(β) v = m^g          (3 rows: commanded normalised momentum rate, cluster axes)
//! a_f^t(β) v = −k_f f_ρ   (1 row: return to the surface f_ρ = 0)
//! ```
//! in closed form. Pair 1-2 alone makes `ḣ_y` and pair 3-4 alone `ḣ_z`; the x-rate is
//! split as `ẋ12 = u12`, `ẋ34 = m_x − u12`, and the distribution row fixes `u12`:
//!
//! ```text
//! ḟ = d12 (u12/q_y + x12 y m_y/q_y³) + d34 ((m_x − u12)/q_z + x34 z m_z/q_z³) = −k_f f
//! d12 = 1 + ρ x̃34,  d34 = ρ x̃12 − 1,  u12 = [−k_f f − d12 x12 y m_y/q_y³
//!                                            − d34 (m_x/q_z + x34 z m_z/q_z³)] / D,
//! D = d12/q_y − d34/q_z  (> 0 for |x̃12|, |x̃34| ≤ 1)
//! ```
//! then two 2×2 solves: `[−y1 −y2; x1 x2] (v1, v2) = (u12, m_y)` with determinant
//! `sin(β2 − β1)`, `[−z3 −z4; −x3 −x4] (v3, v4) = (u34, m_z)` with `sin(β3 − β4)`.
//! Near a pair's singular (collinear or anti-collinear) state, `|det| < δ`, the pair uses
//! the singularity-robust inverse `Aᵗ(AAᵗ + λ²I)⁻¹` with `λ = λ0 (1 − |det|/δ)`
//! (continuous at `δ`), and the output is flagged.
use super::Gimbals;
use super::distribution::{Distribution, PairState};
use crate::error::positive;
use crate::{ParamError, Vec3, finite};

/// Health of the cluster at one solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CmgHealth {
    /// `sin(β2 − β1)`: pair 1-2 determinant (0 = singular).
    pub det_pair12: f64,
    /// `sin(β3 − β4)`: pair 3-4 determinant (0 = singular).
    pub det_pair34: f64,
    /// Determinant of the 4×4 system `[A_h; a_fᵗ]`.
    pub det_system: f64,
    /// `f_ρ(β)` (0 on the surface).
    pub f_rho: f64,
    /// Pair 1-2 used the damped inverse.
    pub near_singular_12: bool,
    /// Pair 3-4 used the damped inverse.
    pub near_singular_34: bool,
    /// Inputs were not finite: the output is zero rates.
    pub invalid_input: bool,
}

impl CmgHealth {
    /// True when the exact closed form was used on valid input.
    pub fn nominal(&self) -> bool {
        !(self.near_singular_12 || self.near_singular_34 || self.invalid_input)
    }
}

/// Rates and health from one solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteeringOutput {
    /// Gimbal rates `v` (rad/s).
    pub v_rad_s: Gimbals,
    /// Health.
    pub health: CmgHealth,
}

/// The explicit law with its parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExplicitLaw {
    dist: Distribution,
    delta_sing: f64,
    lambda0: f64,
}

/// Solves one pair `[a b; c d] v = r` exactly, or with the damped inverse near `det = 0`.
fn solve_pair(
    a: f64,
    b: f64,
    c: f64,
    d: f64,
    r0: f64,
    r1: f64,
    delta: f64,
    lambda0: f64,
) -> (f64, f64, f64, bool) {
    let det = a * d - b * c;
    if det.abs() >= delta {
        return (
            (d * r0 - b * r1) / det,
            (-c * r0 + a * r1) / det,
            det,
            false,
        );
    }
    let lam = lambda0 * (1.0 - det.abs() / delta);
    let l2 = lam * lam;
    // M = A Aᵗ + λ² I, w = M⁻¹ r, v = Aᵗ w.
    let m00 = a * a + b * b + l2;
    let m01 = a * c + b * d;
    let m11 = c * c + d * d + l2;
    let mdet = m00 * m11 - m01 * m01;
    if mdet.is_nan() || mdet.abs() <= 1e-300 {
        return (0.0, 0.0, det, true);
    }
    let w0 = (m11 * r0 - m01 * r1) / mdet;
    let w1 = (-m01 * r0 + m00 * r1) / mdet;
    (a * w0 + c * w1, b * w0 + d * w1, det, true)
}

/// The flagged safe output for non-finite input: zero rates, `invalid_input` set.
const INVALID_INPUT: SteeringOutput = SteeringOutput {
    v_rad_s: [0.0; 4],
    health: CmgHealth {
        det_pair12: 0.0,
        det_pair34: 0.0,
        det_system: 0.0,
        f_rho: 0.0,
        near_singular_12: false,
        near_singular_34: false,
        invalid_input: true,
    },
};

impl ExplicitLaw {
    /// Law with distribution `ρ`, `k_f`, singular threshold `delta_sing` on the pair
    /// determinants (`0 < δ < 1`) and damping `lambda0 > 0`.
    pub fn new(dist: Distribution, delta_sing: f64, lambda0: f64) -> Result<Self, ParamError> {
        if !(delta_sing.is_finite() && delta_sing > 0.0 && delta_sing < 1.0) {
            return Err(ParamError::new(
                "delta_sing",
                delta_sing,
                "0 < delta_sing < 1",
            ));
        }
        Ok(Self {
            dist,
            delta_sing,
            lambda0: positive("lambda0", lambda0)?,
        })
    }

    /// The distribution function used.
    pub fn distribution(&self) -> &Distribution {
        &self.dist
    }

    /// Gimbal rates for the normalised momentum rate `m^g` (cluster axes, 1/s) at `β`.
    pub fn solve(&self, beta: &Gimbals, m_g: &Vec3) -> SteeringOutput {
        if !beta.iter().all(|b| b.is_finite()) {
            return INVALID_INPUT;
        }
        self.solve_at(&PairState::at(beta), m_g)
    }

    /// [`solve`](Self::solve) with the pair quantities of `β` already evaluated (so that a
    /// caller that also needs `sin β_p`, `cos β_p` evaluates them once). `p` must come from
    /// [`PairState::at`] of finite angles.
    pub fn solve_at(&self, p: &PairState, m_g: &Vec3) -> SteeringOutput {
        if !finite::vec3(m_g) {
            return INVALID_INPUT;
        }
        let p = *p;
        let f = self.dist.f(&p);
        let (d12, d34) = self.dist.partials(&p);
        let (qy3, qz3) = (p.q_y * p.q_y * p.q_y, p.q_z * p.q_z * p.q_z);
        let big_d = d12 / p.q_y - d34 / p.q_z;
        let rhs = self.dist.phi(f)
            - d12 * p.x12 * p.y * m_g.y / qy3
            - d34 * (m_g.x / p.q_z + p.x34 * p.z * m_g.z / qz3);
        let u12 = rhs / big_d;
        let u34 = m_g.x - u12;
        let [x1, x2, x3, x4] = p.x;
        let [y1, y2, z3, z4] = p.s;
        let (v1, v2, det12, ns12) =
            solve_pair(-y1, -y2, x1, x2, u12, m_g.y, self.delta_sing, self.lambda0);
        let (v3, v4, det34, ns34) = solve_pair(
            -z3,
            -z4,
            -x3,
            -x4,
            u34,
            m_g.z,
            self.delta_sing,
            self.lambda0,
        );
        let v = [v1, v2, v3, v4];
        if !v.iter().all(|x| x.is_finite()) || !big_d.is_finite() {
            return INVALID_INPUT;
        }
        SteeringOutput {
            v_rad_s: v,
            health: CmgHealth {
                det_pair12: det12,
                det_pair34: det34,
                det_system: self.system_determinant(&p),
                f_rho: f,
                near_singular_12: ns12,
                near_singular_34: ns34,
                invalid_input: false,
            },
        }
    }

    /// `det [A_h; a_fᵗ]` from the pair quantities (rows as in SPEC §2).
    fn system_determinant(&self, p: &PairState) -> f64 {
        let [x1, x2, x3, x4] = p.x;
        let [y1, y2, z3, z4] = p.s;
        let g = self.dist.gradient(p);
        // Laplace expansion along rows 2, 3 (`[x1 x2 0 0]`, `[0 0 −x3 −x4]`): only the four
        // column pairs with one column from each pair are non-zero, each times the
        // complementary 2×2 minor of rows 1, 4 (test `system_determinant_is_the_lu_one`).
        // Minor of rows 1 (`[−y1 −y2 −z3 −z4]`) and 4 (`a_fᵗ`) on columns (j, k):
        // `r1_j g_k − r1_k g_j`.
        let minor = |r1j: f64, gj: f64, r1k: f64, gk: f64| r1j * gk - r1k * gj;
        let (m24, m23) = (minor(-y2, g.y, -z4, g.w), minor(-y2, g.y, -z3, g.z));
        let (m14, m13) = (minor(-y1, g.x, -z4, g.w), minor(-y1, g.x, -z3, g.z));
        x1 * x3 * m24 - x1 * x4 * m23 - x2 * x3 * m14 + x2 * x4 * m13
    }

    /// The same determinant by LU of the assembled 4×4 (reference for the tests).
    #[cfg(test)]
    fn system_determinant_lu(&self, p: &PairState) -> f64 {
        let [x1, x2, x3, x4] = p.x;
        let [y1, y2, z3, z4] = p.s;
        let g = self.dist.gradient(p);
        nalgebra::Matrix4::new(
            -y1, -y2, -z3, -z4, //
            x1, x2, 0.0, 0.0, //
            0.0, 0.0, -x3, -x4, //
            g.x, g.y, g.z, g.w,
        )
        .determinant()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cmg::geometry::jacobian;
    use approx::assert_relative_eq;
    use nalgebra::Vector4;

    fn law() -> ExplicitLaw {
        ExplicitLaw::new(Distribution::new(0.5, 0.5).unwrap(), 0.05, 0.05).unwrap()
    }

    #[test]
    fn system_determinant_is_the_lu_one() {
        let l = law();
        let mut worst = 0.0_f64;
        // A deterministic sweep of gimbal states (an LCG), including near-singular pairs.
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 6.4 - 3.2
        };
        for _ in 0..2000 {
            let beta = [next(), next(), next(), next()];
            let p = PairState::at(&beta);
            let (a, b) = (l.system_determinant(&p), l.system_determinant_lu(&p));
            worst = worst.max((a - b).abs() / b.abs().max(1.0));
        }
        assert!(worst < 1e-12, "{worst:e}");
    }

    #[test]
    fn solves_the_four_by_four_system() {
        let l = law();
        let beta = [0.4, 2.6, -0.3, 2.9];
        let m = Vec3::new(0.01, -0.02, 0.015);
        let out = l.solve(&beta, &m);
        assert!(out.health.nominal());
        let v = Vector4::from(out.v_rad_s);
        assert_relative_eq!(jacobian(&beta) * v, m, epsilon = 1e-14);
        let p = PairState::at(&beta);
        let d = l.distribution();
        assert_relative_eq!(d.gradient(&p).dot(&v), d.phi(d.f(&p)), epsilon = 1e-14);
    }

    #[test]
    fn singular_pair_gives_bounded_flagged_rates() {
        // β1 = β2: pair 1-2 collinear.
        let out = law().solve(&[0.3, 0.3, -0.5, 2.0], &Vec3::new(0.01, 0.01, 0.0));
        assert!(out.health.near_singular_12);
        assert!(out.v_rad_s.iter().all(|v| v.is_finite() && v.abs() < 10.0));
    }

    #[test]
    fn nan_gives_zero_rates() {
        let out = law().solve(&[f64::NAN, 0.0, 0.0, 0.0], &Vec3::zeros());
        assert!(out.health.invalid_input);
        assert_eq!(out.v_rad_s, [0.0; 4]);
    }
}
