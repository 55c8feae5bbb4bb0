//! Reference (optimal) allocation of the 8 PWM thrusters of SPEC §3, solved exactly with
//! the interior-point conic solver [clarabel].
//!
//! This is the yardstick for the explicit pseudo-inverse law of the flight code: it is
//! slow (two convex programs per demand) and heap-allocating, and lives in the simulator
//! only.
//!
//! # Problem
//!
//! Columns of `D^e` (6×8) are `{−e_p ; −r_p × e_p}`, the demand is
//! `t^p = {R^p/P^m ; M^p/(P^m ρ)}` (seconds), the unknowns are the on-times
//! `0 ≤ τ_p ≤ T_u^e`, with `τ_p = 0` for a failed thruster. The allocation is
//! lexicographic:
//!
//! 1. **Impulse error** — `f₁ = min ‖D^e τ − t^p‖²` over the box (a QP);
//! 2. **Propellant** — `min Σ τ_p` over the box among the minimisers of stage 1 (an LP).
//!
//! # Formulation (what is handed to clarabel)
//!
//! Internally the unknowns are the duty fractions `u = τ/T_u^e ∈ [0, 1]`, the demand is
//! `t̂ = t^p/T_u^e`, and a failed thruster is not a variable at all (its column is
//! dropped), so every problem is well scaled and has a non-empty interior.
//!
//! - **Stage 1** (QP, variables `(u, r)`, `r ∈ R^6` the residual):
//!   `min ½‖r‖²` s.t. `D u − r = t̂` (zero cone, 6 rows), `u ≥ 0`, `u ≤ 1` (non-negative
//!   cone). Writing the residual as a variable avoids forming `DᵀD` (squared condition
//!   number) and keeps `P` constant; only `b` depends on the demand.
//! - **Stage 2, feasible demand** (LP, variables `u`): `min Σ u` s.t. `D u = t̂` (zero cone),
//!   `0 ≤ u ≤ 1`. Used when the stage-1 error is below [`FEASIBLE_REL_TOL`]
//!   (relative to `max(1, ‖t̂‖)`) *and* the LP solves; the result then meets the demand to
//!   solver precision.
//! - **Stage 2, infeasible demand** (LP, epsilon-constraint form): with `y* = D u₁` the
//!   impulse actually delivered by the (box-clipped) stage-1 solution,
//!   `min Σ u` s.t. `|D u − y*|_i ≤ ε` for each of the 6 rows, `0 ≤ u ≤ 1`. Because the
//!   bounded least-squares problem has a *unique* optimal image `D u` (the projection of
//!   `t̂` on the convex polytope `D [0, 1]^8`), the set of stage-1 minimisers is exactly
//!   `{u ∈ box : D u = y*}`; the row-wise band of half-width [`EPSILON_ROW`] turns that
//!   (thin, interior-less) set into one an interior-point method can handle, and it is
//!   never empty because `u₁` itself is in it. The price is that the impulse error may
//!   grow by at most `√6 ε` (in `t̂` units) over the stage-1 optimum. Rejected
//!   alternative: the quadratic constraint `‖D u − t̂‖² ≤ f₁ + tol` (a second-order cone)
//!   — same optimum, but a curved feasible set whose tolerance has to be tuned to the
//!   scale of `f₁`, while the band's half-width is an absolute tolerance on the impulse.
//!   If the banded LP fails (it has not in testing), the band is widened ×10 up to
//!   three times, and finally the stage-1 solution is returned.
//!
//! After each solve the interior-point solution is clipped to the box (it can sit
//! ~1e-12 outside it).
//!
//! # Reuse
//!
//! The three clarabel solvers (stage 1, stage 2 equality, stage 2 band) are built once in
//! [`OptimalAllocator::new`] (presolve off, so that clarabel accepts data updates); each
//! call to [`OptimalAllocator::allocate`] only overwrites their `b` vectors with
//! `DefaultSolver::update_b` (clarabel 0.11 re-applies the stored equilibration) and
//! solves again. `q`, `P` and `A` never change. Clarabel has no warm start: every solve
//! starts from its default initial point.

use std::time::Instant;

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::{SMatrix, Vector3};

/// Stage-1 error (in `t̂ = t^p/T_u^e` units, relative to `max(1, ‖t̂‖)`) under which the
/// demand is deemed feasible and stage 2 uses the equality form.
pub const FEASIBLE_REL_TOL: f64 = 1e-9;
/// Half-width of the band `|D u − y*|_i ≤ ε` of the infeasible-demand stage 2, in duty
/// units (`t̂`): ×`T_u^e` gives seconds of impulse per `P^m`.
pub const EPSILON_ROW: f64 = 1e-10;
/// Interior-point tolerances (gap abs/rel and feasibility).
const SOLVER_TOL: f64 = 1e-11;
/// Iteration cap per solve.
const MAX_ITER: u32 = 200;

/// Result of one optimal allocation.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct OptimalAllocation {
    /// On-times `τ_p` (s), `0 ≤ τ_p ≤ T_u^e`, zero for failed thrusters.
    pub on_times_s: [f64; 8],
    /// Impulse error `‖D^e τ − t^p‖₂` in `t^p` units (s, i.e. impulse divided by `P^m`,
    /// torque rows also by `ρ`).
    pub error_norm: f64,
    /// Propellant measure `Σ τ_p` (thruster-seconds).
    pub propellant_time_s: f64,
    /// `true` when the demand is met (stage 2 in equality form succeeded).
    pub feasible: bool,
    /// Interior-point iterations, both stages together.
    pub iterations: u32,
    /// Wall-clock time of the whole allocation (both stages, data updates included).
    pub solve_time_s: f64,
}

/// The optimal allocator: `D^e`, thruster data and three pre-built clarabel solvers.
pub struct OptimalAllocator {
    d_e: SMatrix<f64, 6, 8>,
    thrust_n: f64,
    rho_m: f64,
    period_s: f64,
    failed: [bool; 8],
    /// Indices of the working thrusters (the variables of every problem).
    active: Vec<usize>,
    stage1: DefaultSolver<f64>,
    stage2_eq: DefaultSolver<f64>,
    stage2_band: DefaultSolver<f64>,
    b1: Vec<f64>,
    b_eq: Vec<f64>,
    b_band: Vec<f64>,
}

impl core::fmt::Debug for OptimalAllocator {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("OptimalAllocator")
            .field("d_e", &self.d_e)
            .field("thrust_n", &self.thrust_n)
            .field("rho_m", &self.rho_m)
            .field("period_s", &self.period_s)
            .field("failed", &self.failed)
            .finish_non_exhaustive()
    }
}

/// Column-compressed matrix of a dense `rows × cols` one given entry-wise (exact zeros
/// are left out: the matrices here are never updated).
fn csc_from_fn(rows: usize, cols: usize, f: impl Fn(usize, usize) -> f64) -> CscMatrix<f64> {
    let mut colptr = Vec::with_capacity(cols + 1);
    let mut rowval = Vec::new();
    let mut nzval = Vec::new();
    colptr.push(0);
    for j in 0..cols {
        for i in 0..rows {
            let v = f(i, j);
            if v != 0.0 {
                rowval.push(i);
                nzval.push(v);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(rows, cols, colptr, rowval, nzval)
}

fn settings() -> Result<DefaultSettings<f64>, String> {
    DefaultSettingsBuilder::default()
        .verbose(false)
        .presolve_enable(false)
        .tol_gap_abs(SOLVER_TOL)
        .tol_gap_rel(SOLVER_TOL)
        .tol_feas(SOLVER_TOL)
        .max_iter(MAX_ITER)
        .build()
        .map_err(|e| format!("clarabel settings: {e}"))
}

fn accepted(status: SolverStatus) -> bool {
    matches!(status, SolverStatus::Solved | SolverStatus::AlmostSolved)
}

impl OptimalAllocator {
    /// Allocator for `D^e` (columns `{−e_p; −r_p × e_p}`), thrust `P^m` (N), reference
    /// radius `ρ` (m), PWM period `T_u^e` (s) and failed-off thrusters `failed`.
    pub fn new(
        d_e: &SMatrix<f64, 6, 8>,
        thrust_n: f64,
        rho_m: f64,
        period_s: f64,
        failed: [bool; 8],
    ) -> Result<Self, String> {
        if !(thrust_n > 0.0 && rho_m > 0.0 && period_s > 0.0) {
            return Err(format!(
                "thrust ({thrust_n}), radius ({rho_m}) and period ({period_s}) must be > 0"
            ));
        }
        if d_e.iter().any(|v| !v.is_finite()) {
            return Err("D^e has a non-finite entry".into());
        }
        let active: Vec<usize> = (0..8).filter(|&p| !failed[p]).collect();
        let na = active.len();
        if na == 0 {
            return Err("all thrusters failed".into());
        }
        let d = |i: usize, j: usize| d_e[(i, active[j])];

        // Stage 1: x = (u [na], r [6]); min ½‖r‖²; [D −I] x = t̂; −u ≤ 0; u ≤ 1.
        let n1 = na + 6;
        let p1 = csc_from_fn(n1, n1, |i, j| if i == j && i >= na { 1.0 } else { 0.0 });
        let q1 = vec![0.0; n1];
        let a1 = csc_from_fn(6 + 2 * na, n1, |i, j| {
            if i < 6 {
                if j < na {
                    d(i, j)
                } else if j - na == i {
                    -1.0
                } else {
                    0.0
                }
            } else if j < na && i - 6 == j {
                -1.0
            } else if j < na && i - 6 - na == j {
                1.0
            } else {
                0.0
            }
        });
        let mut b1 = vec![0.0; 6 + 2 * na];
        b1[6 + na..].fill(1.0);
        let cones1 = [
            SupportedConeT::ZeroConeT(6),
            SupportedConeT::NonnegativeConeT(2 * na),
        ];
        let stage1 = DefaultSolver::new(&p1, &q1, &a1, &b1, &cones1, settings()?)
            .map_err(|e| format!("clarabel stage 1 setup: {e}"))?;

        // Stage 2 (equality): x = u; min Σu; D u = t̂; −u ≤ 0; u ≤ 1.
        let p2 = CscMatrix::<f64>::zeros((na, na));
        let q2 = vec![1.0; na];
        let a_eq = csc_from_fn(6 + 2 * na, na, |i, j| {
            if i < 6 {
                d(i, j)
            } else if i - 6 == j {
                -1.0
            } else if i - 6 - na == j {
                1.0
            } else {
                0.0
            }
        });
        let mut b_eq = vec![0.0; 6 + 2 * na];
        b_eq[6 + na..].fill(1.0);
        let stage2_eq = DefaultSolver::new(&p2, &q2, &a_eq, &b_eq, &cones1, settings()?)
            .map_err(|e| format!("clarabel stage 2 (equality) setup: {e}"))?;

        // Stage 2 (band): x = u; min Σu; D u ≤ y*+ε; −D u ≤ −(y*−ε); −u ≤ 0; u ≤ 1.
        let a_band = csc_from_fn(12 + 2 * na, na, |i, j| {
            if i < 6 {
                d(i, j)
            } else if i < 12 {
                -d(i - 6, j)
            } else if i - 12 == j {
                -1.0
            } else if i - 12 - na == j {
                1.0
            } else {
                0.0
            }
        });
        let mut b_band = vec![0.0; 12 + 2 * na];
        b_band[12 + na..].fill(1.0);
        let cones_band = [SupportedConeT::NonnegativeConeT(12 + 2 * na)];
        let stage2_band = DefaultSolver::new(&p2, &q2, &a_band, &b_band, &cones_band, settings()?)
            .map_err(|e| format!("clarabel stage 2 (band) setup: {e}"))?;

        for s in [&stage1, &stage2_eq, &stage2_band] {
            if !s.is_data_update_allowed() {
                return Err("clarabel refuses data updates".into());
            }
        }
        Ok(Self {
            d_e: *d_e,
            thrust_n,
            rho_m,
            period_s,
            failed,
            active,
            stage1,
            stage2_eq,
            stage2_band,
            b1,
            b_eq,
            b_band,
        })
    }

    /// `D^e`.
    pub fn d_e(&self) -> &SMatrix<f64, 6, 8> {
        &self.d_e
    }
    /// `P^m` (N).
    pub fn thrust_n(&self) -> f64 {
        self.thrust_n
    }
    /// `ρ` (m).
    pub fn rho_m(&self) -> f64 {
        self.rho_m
    }
    /// `T_u^e` (s).
    pub fn period_s(&self) -> f64 {
        self.period_s
    }
    /// Failed-off thrusters.
    pub fn failed(&self) -> [bool; 8] {
        self.failed
    }

    /// `t^p = {R^p/P^m ; M^p/(P^m ρ)}` (s) of a force impulse (N·s) and a torque impulse
    /// (N·m·s), both in body axes.
    pub fn demand(
        &self,
        impulse_force_body_ns: &Vector3<f64>,
        impulse_torque_body_nms: &Vector3<f64>,
    ) -> [f64; 6] {
        let f = impulse_force_body_ns / self.thrust_n;
        let m = impulse_torque_body_nms / (self.thrust_n * self.rho_m);
        [f.x, f.y, f.z, m.x, m.y, m.z]
    }

    /// `u` (duty fractions of the active thrusters) → on-times of all 8 (s).
    fn on_times(&self, u: &[f64]) -> [f64; 8] {
        let mut tau = [0.0; 8];
        for (k, &p) in self.active.iter().enumerate() {
            tau[p] = u[k].clamp(0.0, 1.0) * self.period_s;
        }
        tau
    }

    /// `D^e τ` (s).
    fn image(&self, tau: &[f64; 8]) -> [f64; 6] {
        let mut y = [0.0; 6];
        for (i, yi) in y.iter_mut().enumerate() {
            *yi = (0..8).map(|p| self.d_e[(i, p)] * tau[p]).sum();
        }
        y
    }

    fn error_norm(&self, tau: &[f64; 8], t: &[f64; 6]) -> f64 {
        let y = self.image(tau);
        y.iter()
            .zip(t)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt()
    }

    /// Optimal on-times for a force impulse `R^p` (N·s) and a torque impulse `M^p`
    /// (N·m·s) in body axes: least impulse error first, then least propellant.
    pub fn allocate(
        &mut self,
        impulse_force_body_ns: &Vector3<f64>,
        impulse_torque_body_nms: &Vector3<f64>,
    ) -> Result<OptimalAllocation, String> {
        let start = Instant::now();
        let t = self.demand(impulse_force_body_ns, impulse_torque_body_nms);
        if t.iter().any(|v| !v.is_finite()) {
            return Err("non-finite demand".into());
        }
        let inv_period = 1.0 / self.period_s;
        let t_hat: [f64; 6] = core::array::from_fn(|i| t[i] * inv_period);
        let na = self.active.len();
        let mut iterations = 0u32;

        // Stage 1: bounded least squares.
        self.b1[..6].copy_from_slice(&t_hat);
        self.stage1
            .update_b(&self.b1)
            .map_err(|e| format!("clarabel stage 1 update: {e}"))?;
        self.stage1.solve();
        let sol1 = &self.stage1.solution;
        iterations += sol1.iterations;
        if !accepted(sol1.status) {
            return Err(format!("stage 1 (least squares): {:?}", sol1.status));
        }
        let tau1 = self.on_times(&sol1.x[..na]);
        let err1 = self.error_norm(&tau1, &t) * inv_period;
        let t_hat_norm = t_hat.iter().map(|v| v * v).sum::<f64>().sqrt();

        let mut best: Option<([f64; 8], bool)> = None;
        if err1 <= FEASIBLE_REL_TOL * t_hat_norm.max(1.0) {
            // Stage 2, equality form.
            self.b_eq[..6].copy_from_slice(&t_hat);
            self.stage2_eq
                .update_b(&self.b_eq)
                .map_err(|e| format!("clarabel stage 2 update: {e}"))?;
            self.stage2_eq.solve();
            let sol = &self.stage2_eq.solution;
            iterations += sol.iterations;
            if accepted(sol.status) {
                best = Some((self.on_times(&sol.x), true));
            }
        }
        if best.is_none() {
            // Stage 2, band around the stage-1 image.
            let y1 = self.image(&tau1);
            let mut eps = EPSILON_ROW;
            for _ in 0..4 {
                for i in 0..6 {
                    let y = y1[i] * inv_period;
                    self.b_band[i] = y + eps;
                    self.b_band[6 + i] = -(y - eps);
                }
                self.stage2_band
                    .update_b(&self.b_band)
                    .map_err(|e| format!("clarabel stage 2 update: {e}"))?;
                self.stage2_band.solve();
                let sol = &self.stage2_band.solution;
                iterations += sol.iterations;
                if accepted(sol.status) {
                    best = Some((self.on_times(&sol.x), false));
                    break;
                }
                eps *= 10.0;
            }
        }
        let (on_times_s, feasible) = best.unwrap_or((tau1, false));
        let error_norm = self.error_norm(&on_times_s, &t);
        Ok(OptimalAllocation {
            on_times_s,
            error_norm,
            propellant_time_s: on_times_s.iter().sum(),
            feasible,
            iterations,
            solve_time_s: start.elapsed().as_secs_f64(),
        })
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use nalgebra::{SMatrix, SymmetricEigen, Vector3};

    /// Test layout: the 8 corners `(±a, ±b, ±c)` of a 1 × 0.8 × 0.7 m box; every nozzle
    /// is canted 45° off the ±x axis (outward), toward ±y on the corners with
    /// `s_x s_y s_z = +1` and toward ±z on the others (two groups of four, x = ±a).
    pub(crate) fn box_layout() -> (SMatrix<f64, 6, 8>, f64) {
        let (a, b, c) = (0.5, 0.4, 0.35);
        let rho = (a * a + b * b + c * c as f64).sqrt();
        let h = core::f64::consts::FRAC_1_SQRT_2;
        let mut d = SMatrix::<f64, 6, 8>::zeros();
        let mut k = 0;
        for sx in [1.0, -1.0] {
            for sy in [1.0, -1.0] {
                for sz in [1.0, -1.0] {
                    let r = Vector3::new(sx * a, sy * b, sz * c) / rho;
                    let e = if sx * sy * sz > 0.0 {
                        Vector3::new(sx * h, sy * h, 0.0)
                    } else {
                        Vector3::new(sx * h, 0.0, sz * h)
                    };
                    let f = -e;
                    let m = -r.cross(&e);
                    for i in 0..3 {
                        d[(i, k)] = f[i];
                        d[(3 + i, k)] = m[i];
                    }
                    k += 1;
                }
            }
        }
        (d, rho)
    }

    #[test]
    fn scratch_layout() {
        let (d, _) = box_layout();
        let g = d.transpose() * d;
        let eig = SymmetricEigen::new(g);
        println!("eig {:?}", eig.eigenvalues);
        println!("vecs {}", eig.eigenvectors);
    }
}
