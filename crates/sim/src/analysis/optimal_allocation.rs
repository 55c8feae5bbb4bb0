//! Reference (optimal) allocation of the 8 PWM thrusters of SPEC §3, solved exactly with
//! the interior-point conic solver [clarabel].
//!
//! This is the yardstick for the explicit pseudo-inverse law of the flight code: it is
//! slow (two or three convex programs per demand) and heap-allocating, and lives in the
//! simulator only.
//!
//! # Problem
//!
//! Columns of `D^e` (6×8) are `{−e_p ; −r_p × e_p}`, the demand is
//! `t^p = {R^p/P^m ; M^p/(P^m ρ)}` (seconds), the unknowns are the on-times
//! `0 ≤ τ_p ≤ T_u^e`, with `τ_p = 0` for a failed thruster. The allocation is
//! lexicographic:
//!
//! 1. **Impulse error** — `f₁ = min ‖D^e τ − t^p‖` over the box (a second-order-cone
//!    program; same minimisers as the least-squares QP `min ‖·‖²`);
//! 2. **Propellant** — `min Σ τ_p` over the box among the minimisers of stage 1 (an LP).
//!
//! # Formulation (what is handed to clarabel)
//!
//! Internally the unknowns are the duty fractions `u = τ/T_u^e ∈ [0, 1]`, the demand is
//! `t̂ = t^p/T_u^e`, and a failed thruster is not a variable at all (its column is
//! dropped), so every problem is well scaled and has a non-empty interior.
//!
//! - **Stage 1** (variables `(u, σ)`): `min σ` s.t. `(σ, D u − t̂) ∈ SOC(7)`, `u ≥ 0`,
//!   `u ≤ 1` (non-negative cone). Minimising the *norm* rather than its square matters:
//!   with `½‖r‖²` the solver's absolute gap tolerance (1e-10) only resolves `‖r‖` to
//!   ~1e-5, and near-reachable demands (error 1e-5 of the demand) came out with the wrong
//!   active set and an error larger than the explicit law's; with `‖r‖` the gap is on the
//!   error itself and the bound multipliers are `O(1)` whatever `‖r‖` is. Only `b` depends
//!   on the demand.
//! - **Stage 2, feasible demand** (LP, variables `u`): `min Σ u` s.t. `D u = t̂` (zero cone),
//!   `0 ≤ u ≤ 1`. Tried when the (polished) stage-1 error is below [`TRY_EQUALITY_REL`];
//!   the demand is declared met (`feasible`) when the final error is below
//!   [`FEASIBLE_REL_TOL`] (both relative to `max(1, ‖t̂‖)`). A demand that only looked
//!   feasible makes clarabel report primal infeasibility, and the forms below are used
//!   instead.
//! - **Stage 2, unreachable demand, unique minimiser**: every stage-1 minimiser has the
//!   same image `y* = D u` (the projection of `t̂` on the convex polytope `D [0, 1]^8`),
//!   hence the same gradient `Dᵀ(y* − t̂)`; if the columns with a zero gradient component
//!   are linearly independent, the polished stage-1 point is the only minimiser and
//!   stage 2 has nothing to choose (no LP).
//! - **Stage 2, unreachable demand, several minimisers** (LP, epsilon-constraint form):
//!   `min Σ u` s.t. `|D u − y*|_i ≤ ε` for each of the 6 rows, `0 ≤ u ≤ 1`, `y*` from the
//!   polished stage-1 point. The set of stage-1 minimisers is exactly
//!   `{u ∈ box : D u = y*}`; the row-wise band of half-width [`EPSILON_ROW`] turns that
//!   thin set, which has no interior, into one an interior-point method handles, and it
//!   is never empty because the stage-1 point is in it. The polish below then puts `D u`
//!   back on `y*`. Rejected alternative: the constraint `‖D u − t̂‖ ≤ f₁ + tol` (a second
//!   cone) — same optimum, but a curved feasible set whose tolerance must be tuned to the
//!   scale of `f₁`, while the band's half-width is an absolute tolerance on the impulse.
//!   If the banded LP fails, the band is widened ×10 up to three times, and finally the
//!   stage-1 point is returned ([`Stage2::Stage1Only`]; not seen in testing). This case
//!   is *common* with symmetric layouts: the test box layout has 12 six-column subsets of
//!   rank 5, so many facets of the zonotope `D [0, 1]^8` are spanned by 6 columns.
//!
//! # Polish (active-set refinement)
//!
//! An interior-point solution sits at a distance ~μ/z from its active bounds (1e-7…1e-5
//! of a period here, even with tight tolerances) and meets `D u = t̂` only to the solver
//! tolerance. After every solve, the bounds are classified from the solver's slacks `s`
//! and duals `z` (active when `s < z`, or `s` < 1e-9; retried with 1e-6 and 1e-4 if the
//! result is rejected, and finally with every free/fixed assignment of the ≤ 4
//! components within 1e-4 of a bound, certified results only), active components are snapped to 0
//! or 1, and the free ones get the minimum-norm correction `δ = D_F⁺ (y − D u)` (SVD
//! least-squares, `y` = `t̂` in stages 1 and 2-equality, `y*` in stage 2-band).
//!
//! - Stage 1: the result is the exact least-squares point on the identified face; the KKT
//!   signs of the fixed bounds are then checked and a wrongly fixed one is freed and the
//!   face re-solved (a primal active-set method started from the interior-point guess).
//! - Stage 2: the equality is restored exactly and the propellant is unchanged to first
//!   order; the point is accepted if it carries an LP optimality certificate (reduced
//!   costs `1 − Dᵀλ` of the right signs, `λ` the refined interior-point multiplier), or
//!   else if it adds no more propellant than the LP's sensitivity allows.
//!
//! A polished point is kept only if it stays in the box and its error is no worse than
//! the interior-point one's; otherwise the clipped interior-point point is returned and
//! [`OptimalAllocation::polished`] is `false` (on-times then accurate to ~1e-6 s only).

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
use nalgebra::{DMatrix, DVector, SMatrix, Vector3};

/// Final impulse error (in `t̂ = t^p/T_u^e` units, relative to `max(1, ‖t̂‖)`) under which
/// the demand counts as met (`feasible`).
pub const FEASIBLE_REL_TOL: f64 = 1e-9;
/// Stage-1 error (same units) under which stage 2 tries the equality form first.
pub const TRY_EQUALITY_REL: f64 = 1e-6;
/// Half-width of the band `|D u − y*|_i ≤ ε` of the infeasible-demand stage 2, in duty
/// units (`t̂`; ×`T_u^e` gives seconds of impulse per `P^m`).
pub const EPSILON_ROW: f64 = 1e-9;
/// Interior-point tolerances (gap abs/rel and feasibility).
const SOLVER_TOL: f64 = 1e-10;
/// Iteration cap per solve.
const MAX_ITER: u32 = 200;
/// A bound whose slack is below this (duty units) is active whatever its dual.
const ACTIVE_SLACK: f64 = 1e-9;
/// Slacks tried in turn by the polish: a degenerate solve (a bound active with a ~0
/// multiplier) can leave a component 1e-6…1e-4 off its bound with `s > z`; the
/// acceptance tests (KKT signs in stage 1, LP certificate or propellant bound in stage 2)
/// reject a wrong guess, so the wider classifications are safe retries.
const ACTIVE_SLACKS: [f64; 3] = [ACTIVE_SLACK, 1e-6, 1e-4];
/// Components closer than this to a bound are "ambiguous" in the last polish retry.
const AMBIGUOUS_SLACK: f64 = 1e-4;
/// Largest number of ambiguous components whose assignments are enumerated.
const AMBIGUOUS_MAX: usize = 4;
/// Out-of-box excursion (duty units) tolerated in a polished point before clipping.
const POLISH_BOX_TOL: f64 = 1e-9;
/// `|g_p| = |(Dᵀ r)_p|`, relative to `‖r‖` (plus 1e-14), under which a gradient
/// component counts as zero: a bound with such a multiplier is weakly active (its
/// component may move among the stage-1 minimisers), a fixed bound with a larger one of
/// the wrong sign is released by the stage-1 polish.
const GRADIENT_ZERO_REL: f64 = 1e-9;
/// Tolerance on the reduced costs of the stage-2 LP optimality certificate.
const DUAL_TOL: f64 = 1e-9;
/// Singular values of `D_F` below this are treated as zero in the polish.
const POLISH_SVD_EPS: f64 = 1e-12;

/// How stage 2 (least propellant among the least-error on-times) was settled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Stage2 {
    /// Demand met: LP with `D u = t̂` as equality constraints.
    Equality,
    /// Demand not met, stage-1 minimiser provably unique: no LP needed.
    Unique,
    /// Demand not met, several minimisers: LP in the band `|D u − y*|_i ≤ ε`.
    Band,
    /// Every stage-2 attempt failed: the stage-1 point is returned (propellant not
    /// minimised).
    Stage1Only,
}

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
    /// `true` when the demand is met (error below [`FEASIBLE_REL_TOL`] after stage 2).
    pub feasible: bool,
    /// Interior-point iterations, all solves together.
    pub iterations: u32,
    /// How stage 2 was settled.
    pub stage2: Stage2,
    /// Whether the final point is the active-set polish of the interior-point one
    /// (exact to rounding) rather than the clipped interior-point point itself.
    pub polished: bool,
    /// Wall-clock time of the whole allocation (all solves, data updates and polish).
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
    /// `D^e` restricted to the working thrusters (6 × n_a).
    d_active: DMatrix<f64>,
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
pub(crate) fn csc_from_fn(
    rows: usize,
    cols: usize,
    f: impl Fn(usize, usize) -> f64,
) -> CscMatrix<f64> {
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

pub(crate) fn settings() -> Result<DefaultSettings<f64>, String> {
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

pub(crate) fn accepted(status: SolverStatus) -> bool {
    matches!(status, SolverStatus::Solved | SolverStatus::AlmostSolved)
}

fn norm6(v: &[f64; 6]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// What a polish refines (see [`OptimalAllocator::polished`]).
#[derive(Clone, Copy)]
enum Polish {
    /// Stage 1: the bounded least-squares problem, KKT-checked.
    LeastSquares,
    /// Stage 2: the propellant LP; `lambda` is the interior-point multiplier of the
    /// demand rows, `prop_tol` the propellant increase allowed without a certificate.
    Lp { lambda: [f64; 6], prop_tol: f64 },
}

/// Propellant (duty units) a polished stage-2 point may add to the interior-point one
/// (`prop_tol` of [`OptimalAllocator::polished`]): the LP's first-order sensitivity to the
/// demand rows, `Σ|z_i| · slack`, where `slack` is how far the interior-point point may
/// legitimately stray from the polish target (band half-width or solver residual), plus
/// a floor of 1e-9.
fn propellant_tolerance(z_rows: &[f64], slack: f64) -> f64 {
    1e-9 + z_rows.iter().map(|z| z.abs()).sum::<f64>() * slack
}

impl OptimalAllocator {
    /// Allocator for `D^e` (columns `{−e_p; −r_p × e_p}`), thrust `P^m` (N), reference
    /// radius `ρ` (m), PWM period `T_u^e` (s) and failed-off thrusters `failed`.
    ///
    /// Builds the three clarabel solvers (a few tens of µs in release).
    pub fn new(
        d_e: &SMatrix<f64, 6, 8>,
        thrust_n: f64,
        rho_m: f64,
        period_s: f64,
        failed: [bool; 8],
    ) -> Result<Self, String> {
        let ok = |x: f64| x > 0.0 && x.is_finite();
        if !(ok(thrust_n) && ok(rho_m) && ok(period_s)) {
            return Err(format!(
                "thrust ({thrust_n}), radius ({rho_m}) and period ({period_s}) must be finite and > 0"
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
        let d_active = DMatrix::from_fn(6, na, |i, j| d_e[(i, active[j])]);
        let d = |i: usize, j: usize| d_active[(i, j)];

        // Stage 1: x = (u [na], σ); min σ; (σ, D u − t̂) ∈ SOC(7); −u ≤ 0; u ≤ 1.
        let n1 = na + 1;
        let p1 = CscMatrix::<f64>::zeros((n1, n1));
        let mut q1 = vec![0.0; n1];
        q1[na] = 1.0;
        let a1 = csc_from_fn(7 + 2 * na, n1, |i, j| {
            if i == 0 {
                if j == na { -1.0 } else { 0.0 }
            } else if i < 7 {
                if j < na { -d(i - 1, j) } else { 0.0 }
            } else if j < na && i == 7 + j {
                -1.0
            } else if j < na && i == 7 + na + j {
                1.0
            } else {
                0.0
            }
        });
        let mut b1 = vec![0.0; 7 + 2 * na];
        b1[7 + na..].fill(1.0);
        let cones_soc = [
            SupportedConeT::SecondOrderConeT(7),
            SupportedConeT::NonnegativeConeT(2 * na),
        ];
        let stage1 = DefaultSolver::new(&p1, &q1, &a1, &b1, &cones_soc, settings()?)
            .map_err(|e| format!("clarabel stage 1 setup: {e}"))?;
        let cones1 = [
            SupportedConeT::ZeroConeT(6),
            SupportedConeT::NonnegativeConeT(2 * na),
        ];

        // Stage 2 (equality): x = u; min Σu; D u = t̂; −u ≤ 0; u ≤ 1.
        let p2 = CscMatrix::<f64>::zeros((na, na));
        let q2 = vec![1.0; na];
        let a_eq = csc_from_fn(6 + 2 * na, na, |i, j| {
            if i < 6 {
                d(i, j)
            } else if i == 6 + j {
                -1.0
            } else if i == 6 + na + j {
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
            } else if i == 12 + j {
                -1.0
            } else if i == 12 + na + j {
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
            d_active,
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

    /// `D u` (duty units) of the active thrusters' duty fractions.
    fn image_u(&self, u: &[f64]) -> [f64; 6] {
        let mut y = [0.0; 6];
        for (i, yi) in y.iter_mut().enumerate() {
            *yi = u
                .iter()
                .enumerate()
                .map(|(k, uk)| self.d_active[(i, k)] * uk)
                .sum();
        }
        y
    }

    fn distance_u(&self, u: &[f64], target: &[f64; 6]) -> f64 {
        let y = self.image_u(u);
        norm6(&core::array::from_fn(|i| y[i] - target[i]))
    }

    /// Active-set refinement of an interior-point point `x[..n_a]` (see the module doc).
    /// `bound_row0` is the first row of the `−u ≤ 0` block in the solver's constraints
    /// (the `u ≤ 1` block follows). In stage 1 the KKT signs are checked and a wrongly
    /// fixed bound is freed (up to `n_a` rounds). In stage 2 the polished point is accepted
    /// if it carries an LP optimality certificate ([`Self::lp_optimal`]) or, failing
    /// that, adds at most `prop_tol` of propellant. Returns the polished point and `true`,
    /// or the box-clipped interior-point point and `false` if the polish failed.
    fn polished(
        &self,
        x: &[f64],
        s: &[f64],
        z: &[f64],
        bound_row0: usize,
        target: &[f64; 6],
        mode: Polish,
    ) -> (Vec<f64>, bool) {
        let na = self.active.len();
        // Bound state per component: Some(0.0) / Some(1.0) fixed at a bound, None free.
        let classify = |active_slack: f64| -> Vec<Option<f64>> {
            (0..na)
                .map(|k| {
                    let (s_lo, z_lo) = (s[bound_row0 + k], z[bound_row0 + k]);
                    let (s_hi, z_hi) = (s[bound_row0 + na + k], z[bound_row0 + na + k]);
                    if s_lo < z_lo || s_lo < active_slack {
                        Some(0.0)
                    } else if s_hi < z_hi || s_hi < active_slack {
                        Some(1.0)
                    } else {
                        None
                    }
                })
                .collect()
        };
        let mut out = (Vec::new(), false);
        for active_slack in ACTIVE_SLACKS {
            out = self.polish_once(x, target, mode, classify(active_slack), false);
            if out.1 {
                return out;
            }
        }
        // Degenerate vertex: try every free/fixed assignment of the components that sit
        // near a bound (at most 2^AMBIGUOUS_MAX attempts), accepting only a certified one.
        let ambiguous: Vec<usize> = (0..na)
            .filter(|&k| s[bound_row0 + k].min(s[bound_row0 + na + k]) < AMBIGUOUS_SLACK)
            .collect();
        if ambiguous.len() <= AMBIGUOUS_MAX {
            let base = classify(ACTIVE_SLACK);
            for mask in 0u32..(1 << ambiguous.len()) {
                let mut state = base.clone();
                for (bit, &k) in ambiguous.iter().enumerate() {
                    state[k] = if mask >> bit & 1 == 1 {
                        None
                    } else if s[bound_row0 + k] < s[bound_row0 + na + k] {
                        Some(0.0)
                    } else {
                        Some(1.0)
                    };
                }
                if state == base {
                    continue;
                }
                let attempt = self.polish_once(x, target, mode, state, true);
                if attempt.1 {
                    return attempt;
                }
            }
        }
        out
    }

    /// One polish attempt of [`Self::polished`] from the bound classification `state`.
    /// `certified_only`: in stage 2, accept only a point with an LP optimality
    /// certificate (not the propellant-bound fallback).
    fn polish_once(
        &self,
        x: &[f64],
        target: &[f64; 6],
        mode: Polish,
        mut state: Vec<Option<f64>>,
        certified_only: bool,
    ) -> (Vec<f64>, bool) {
        let na = self.active.len();
        let clipped: Vec<f64> = x[..na].iter().map(|v| v.clamp(0.0, 1.0)).collect();
        let mut u = clipped.clone();
        // Stage 1 also checks the KKT signs and frees a wrongly fixed bound (at most n_a
        // rounds: a primal active-set method started from the interior-point guess).
        let rounds = if matches!(mode, Polish::LeastSquares) {
            na + 1
        } else {
            1
        };
        for round in 0..rounds {
            for (uk, st) in u.iter_mut().zip(&state) {
                if let Some(b) = st {
                    *uk = *b;
                }
            }
            let free: Vec<usize> = (0..na).filter(|&k| state[k].is_none()).collect();
            if !free.is_empty() {
                let y = self.image_u(&u);
                let res = DVector::from_fn(6, |i, _| target[i] - y[i]);
                let d_f = DMatrix::from_fn(6, free.len(), |i, j| self.d_active[(i, free[j])]);
                let Ok(delta) = d_f.svd(true, true).solve(&res, POLISH_SVD_EPS) else {
                    return (clipped, false);
                };
                for (j, &k) in free.iter().enumerate() {
                    let v = u[k] + delta[j];
                    if !(-POLISH_BOX_TOL..=1.0 + POLISH_BOX_TOL).contains(&v) {
                        return (clipped, false);
                    }
                    u[k] = v.clamp(0.0, 1.0);
                }
            }
            if !matches!(mode, Polish::LeastSquares) {
                break;
            }
            // KKT of min ½‖D u − y‖²: g = Dᵀ(D u − y) ≥ 0 at 0, ≤ 0 at 1.
            let y = self.image_u(&u);
            let r = DVector::from_fn(6, |i, _| y[i] - target[i]);
            let g = self.d_active.transpose() * &r;
            let tol = 1e-14 + GRADIENT_ZERO_REL * r.norm();
            let worst = (0..na)
                .filter_map(|k| match state[k] {
                    Some(b) if b == 0.0 && g[k] < -tol => Some((k, -g[k])),
                    Some(b) if b == 1.0 && g[k] > tol => Some((k, g[k])),
                    _ => None,
                })
                .max_by(|a, b| a.1.total_cmp(&b.1));
            match worst {
                None => break,
                Some(_) if round + 1 == rounds => return (clipped, false),
                Some((k, _)) => state[k] = None,
            }
        }
        let err_ipm = self.distance_u(&clipped, target);
        let err_pol = self.distance_u(&u, target);
        let ok_err = err_pol <= err_ipm * (1.0 + 1e-12) + 1e-15;
        let ok_prop = match mode {
            Polish::LeastSquares => true,
            Polish::Lp { lambda, prop_tol } => {
                self.lp_optimal(&u, &state, lambda)
                    || (!certified_only
                        && u.iter().sum::<f64>() <= clipped.iter().sum::<f64>() + prop_tol)
            }
        };
        if ok_err && ok_prop {
            (u, true)
        } else {
            (clipped, false)
        }
    }

    /// LP optimality certificate of a polished stage-2 point `u` (bound `state` from the
    /// polish) for `min Σ u` s.t. `D u = y`, `0 ≤ u ≤ 1`: with the multiplier `λ` of the
    /// equality rows (the interior-point estimate, refined so that the reduced costs
    /// `c = 1 − Dᵀλ` vanish on the free components), `c_k ≥ 0` at 0 and `c_k ≤ 0` at 1
    /// (to [`DUAL_TOL`]). When it holds, `u` is exactly optimal.
    fn lp_optimal(&self, u: &[f64], state: &[Option<f64>], lambda: [f64; 6]) -> bool {
        let na = self.active.len();
        let mut lam = DVector::from_column_slice(&lambda);
        let free: Vec<usize> = (0..na).filter(|&k| state[k].is_none()).collect();
        if !free.is_empty() {
            let d_ft = DMatrix::from_fn(free.len(), 6, |j, i| self.d_active[(i, free[j])]);
            let res = DVector::from_fn(free.len(), |j, _| 1.0 - (d_ft.row(j) * &lam)[0]);
            let Ok(dl) = d_ft.clone().svd(true, true).solve(&res, POLISH_SVD_EPS) else {
                return false;
            };
            lam += dl;
            let worst = (0..free.len())
                .map(|j| (1.0 - (d_ft.row(j) * &lam)[0]).abs())
                .fold(0.0, f64::max);
            if worst > DUAL_TOL {
                return false;
            }
        }
        let c = DVector::from_element(na, 1.0) - self.d_active.transpose() * &lam;
        (0..na).all(|k| match state[k] {
            Some(0.0) => u[k] == 0.0 && c[k] >= -DUAL_TOL,
            Some(_) => u[k] == 1.0 && c[k] <= DUAL_TOL,
            None => true,
        })
    }

    /// Whether the (exactly polished) stage-1 point `u` is the only minimiser of the
    /// bounded least-squares problem. Every minimiser has the same residual `r = D u − t̂`,
    /// hence the same gradient `g = Dᵀ r`, and by the KKT conditions a component with
    /// `g_p ≠ 0` sits at the same bound in all of them; the rest (`g_p ≈ 0`: free or
    /// weakly active) can move only along the kernel of their columns `D_Z`. So `u` is
    /// unique iff `D_Z` has full column rank. (The usual case for an unreachable demand:
    /// the projection lands on a facet of the zonotope `D [0, 1]^8` spanned by 5 columns.)
    fn unique_minimiser(&self, u: &[f64], t_hat: &[f64; 6]) -> bool {
        let y = self.image_u(u);
        let r = DVector::from_fn(6, |i, _| y[i] - t_hat[i]);
        let g = self.d_active.transpose() * &r;
        let tol = 1e-14 + GRADIENT_ZERO_REL * r.norm();
        let zero: Vec<usize> = (0..g.len()).filter(|&k| g[k].abs() <= tol).collect();
        if zero.is_empty() {
            return true;
        }
        if zero.len() > 6 {
            return false;
        }
        let d_z = DMatrix::from_fn(6, zero.len(), |i, j| self.d_active[(i, zero[j])]);
        let sv = d_z.singular_values();
        let smax = sv.max();
        sv.iter().all(|&x| x > 1e-9 * smax.max(1e-300))
    }

    /// Duty fractions of the active thrusters → on-times of all 8 (s).
    fn on_times(&self, u: &[f64]) -> [f64; 8] {
        let mut tau = [0.0; 8];
        for (k, &p) in self.active.iter().enumerate() {
            tau[p] = u[k].clamp(0.0, 1.0) * self.period_s;
        }
        tau
    }

    /// Optimal on-times for a force impulse `R^p` (N·s) and a torque impulse `M^p`
    /// (N·m·s) in body axes: least impulse error first, then least propellant.
    ///
    /// Errors only if clarabel fails on stage 1 (non-finite demand, numerical failure).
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
        let t_hat: [f64; 6] = core::array::from_fn(|i| t[i] / self.period_s);
        let scale = norm6(&t_hat).max(1.0);
        let mut iterations = 0u32;

        // Stage 1: bounded least squares.
        for (b, t) in self.b1[1..7].iter_mut().zip(&t_hat) {
            *b = -t;
        }
        self.stage1
            .update_b(&self.b1)
            .map_err(|e| format!("clarabel stage 1 update: {e}"))?;
        self.stage1.solve();
        let sol = &self.stage1.solution;
        iterations += sol.iterations;
        if !accepted(sol.status) {
            return Err(format!("stage 1 (least squares): {:?}", sol.status));
        }
        let (u1, exact1) = self.polished(&sol.x, &sol.s, &sol.z, 7, &t_hat, Polish::LeastSquares);
        let err1 = self.distance_u(&u1, &t_hat);

        let mut best: Option<(Vec<f64>, Stage2, bool)> = None;
        if err1 <= TRY_EQUALITY_REL * scale {
            // Stage 2, equality form.
            self.b_eq[..6].copy_from_slice(&t_hat);
            self.stage2_eq
                .update_b(&self.b_eq)
                .map_err(|e| format!("clarabel stage 2 update: {e}"))?;
            self.stage2_eq.solve();
            let sol = &self.stage2_eq.solution;
            iterations += sol.iterations;
            if accepted(sol.status) {
                let slack = self.distance_u(&sol.x, &t_hat) + SOLVER_TOL * scale;
                let mode = Polish::Lp {
                    // 1 + Dᵀz_eq − z_lb + z_ub = 0  ⇒  λ = −z_eq
                    lambda: core::array::from_fn(|i| -sol.z[i]),
                    prop_tol: propellant_tolerance(&sol.z[..6], slack),
                };
                let (u, exact) = self.polished(&sol.x, &sol.s, &sol.z, 6, &t_hat, mode);
                if self.distance_u(&u, &t_hat) <= FEASIBLE_REL_TOL * scale {
                    best = Some((u, Stage2::Equality, exact));
                }
            }
        }
        if best.is_none() && exact1 && self.unique_minimiser(&u1, &t_hat) {
            // Stage 1's minimiser is unique: nothing is left for stage 2 to choose.
            best = Some((u1.clone(), Stage2::Unique, true));
        }
        if best.is_none() {
            // Stage 2, band around the stage-1 image.
            let y1 = self.image_u(&u1);
            let mut eps = EPSILON_ROW;
            for _ in 0..4 {
                for (i, y) in y1.iter().enumerate() {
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
                    let mode = Polish::Lp {
                        // 1 + Dᵀ(z_up − z_dn) − z_lb + z_ub = 0  ⇒  λ = z_dn − z_up
                        lambda: core::array::from_fn(|i| sol.z[6 + i] - sol.z[i]),
                        prop_tol: propellant_tolerance(&sol.z[..12], 2.0 * eps),
                    };
                    let (u, exact) = self.polished(&sol.x, &sol.s, &sol.z, 12, &y1, mode);
                    // keep the lexicographic order: never trade impulse error for propellant
                    if self.distance_u(&u, &t_hat) <= err1 + 3.0 * eps {
                        best = Some((u, Stage2::Band, exact));
                        break;
                    }
                }
                eps *= 10.0;
            }
        }
        let (u, stage2, polished) = best.unwrap_or((u1, Stage2::Stage1Only, exact1));
        let on_times_s = self.on_times(&u);
        let error_norm = self.distance_u(&u, &t_hat) * self.period_s;
        Ok(OptimalAllocation {
            on_times_s,
            error_norm,
            propellant_time_s: on_times_s.iter().sum(),
            feasible: error_norm <= FEASIBLE_REL_TOL * scale * self.period_s,
            iterations,
            stage2,
            polished,
            solve_time_s: start.elapsed().as_secs_f64(),
        })
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use nalgebra::SymmetricEigen;
    use rand::{RngExt, SeedableRng};
    use rand_pcg::Pcg64Mcg;

    /// Test layout: the 8 corners `(±a, ±b, ±c)` of a 1 × 0.8 × 0.7 m box; every nozzle
    /// is canted 45° off the ±x axis (outward), toward ±y on the corners with
    /// `s_x s_y s_z = +1` and toward ±z on the others (two groups of four, x = ±a).
    pub(crate) fn box_layout() -> (SMatrix<f64, 6, 8>, f64) {
        let (a, b, c): (f64, f64, f64) = (0.5, 0.4, 0.35);
        let rho = (a * a + b * b + c * c).sqrt();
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

    /// Null-space basis (columns) of `D` restricted to the `active` columns, from the
    /// eigenvectors of `DᵀD` with ~0 eigenvalues.
    fn null_basis(d: &SMatrix<f64, 6, 8>, active: &[usize]) -> DMatrix<f64> {
        let na = active.len();
        let da = DMatrix::from_fn(6, na, |i, j| d[(i, active[j])]);
        let eig = SymmetricEigen::new(da.transpose() * &da);
        let cols: Vec<DVector<f64>> = (0..na)
            .filter(|&k| eig.eigenvalues[k].abs() < 1e-10)
            .map(|k| eig.eigenvectors.column(k).into_owned())
            .collect();
        assert_eq!(cols.len(), na - 6, "D^e (active) must have rank 6");
        DMatrix::from_columns(&cols)
    }

    /// Brute-force minimum of `Σ τ` over `{τ : D τ = t, 0 ≤ τ ≤ T, τ_failed = 0}`: the
    /// family `τ = τ₀ + N c` (k = 1 or 2 free parameters) is a polytope in `c`; its
    /// vertices are where k of the 2·n_a bound hyperplanes meet. `None` if empty.
    pub(crate) fn brute_force_min_propellant(
        d: &SMatrix<f64, 6, 8>,
        failed: [bool; 8],
        period: f64,
        t: &[f64; 6],
    ) -> Option<f64> {
        let active: Vec<usize> = (0..8).filter(|&p| !failed[p]).collect();
        let na = active.len();
        let da = DMatrix::from_fn(6, na, |i, j| d[(i, active[j])]);
        let tv = DVector::from_column_slice(t);
        let tau0 = da.transpose() * (&da * da.transpose()).try_inverse().unwrap() * &tv;
        let n = null_basis(d, &active);
        let k = n.ncols();
        // hyperplane h: (row p, value v): tau0_p + N_p c = v, v ∈ {0, T}
        let planes: Vec<(usize, f64)> = (0..na).flat_map(|p| [(p, 0.0), (p, period)]).collect();
        let tol = 1e-9 * period;
        let mut best: Option<f64> = None;
        let mut consider = |c: &DVector<f64>| {
            let tau = &tau0 + &n * c;
            if tau.iter().all(|&x| x >= -tol && x <= period + tol) {
                let s: f64 = tau.sum();
                best = Some(best.map_or(s, |b: f64| b.min(s)));
            }
        };
        if k == 1 {
            for &(p, v) in &planes {
                if n[(p, 0)].abs() > 1e-12 {
                    consider(&DVector::from_element(1, (v - tau0[p]) / n[(p, 0)]));
                }
            }
        } else {
            assert_eq!(k, 2);
            for (i, &(p, v)) in planes.iter().enumerate() {
                for &(q, w) in &planes[i + 1..] {
                    let m = nalgebra::Matrix2::new(n[(p, 0)], n[(p, 1)], n[(q, 0)], n[(q, 1)]);
                    if m.determinant().abs() < 1e-12 {
                        continue;
                    }
                    let c =
                        m.try_inverse().unwrap() * nalgebra::Vector2::new(v - tau0[p], w - tau0[q]);
                    consider(&DVector::from_column_slice(c.as_slice()));
                }
            }
        }
        best
    }

    fn impulses(t: &[f64; 6], thrust: f64, rho: f64) -> (Vector3<f64>, Vector3<f64>) {
        (
            Vector3::new(t[0], t[1], t[2]) * thrust,
            Vector3::new(t[3], t[4], t[5]) * thrust * rho,
        )
    }

    fn image(d: &SMatrix<f64, 6, 8>, tau: &[f64; 8]) -> [f64; 6] {
        let y = d * nalgebra::SVector::<f64, 8>::from_column_slice(tau);
        core::array::from_fn(|i| y[i])
    }

    const THRUST: f64 = 0.083;
    const PERIOD: f64 = 32.0;

    fn feasible_demand(rng: &mut Pcg64Mcg, d: &SMatrix<f64, 6, 8>, failed: [bool; 8]) -> [f64; 6] {
        let tau: [f64; 8] = core::array::from_fn(|p| {
            if failed[p] {
                0.0
            } else {
                rng.random::<f64>() * PERIOD
            }
        });
        image(d, &tau)
    }

    #[test]
    fn layout_has_rank_6_and_positive_null_vector() {
        let (d, _) = box_layout();
        let n = null_basis(&d, &(0..8).collect::<Vec<_>>());
        // some combination of the two basis vectors is strictly positive: search a circle
        let positive = (0..360).any(|k| {
            let a = f64::from(k).to_radians();
            let v = n.column(0) * a.cos() + n.column(1) * a.sin();
            v.iter().all(|&x| x > 1e-3)
        });
        assert!(positive);
    }

    fn check_feasible(
        d: &SMatrix<f64, 6, 8>,
        rho: f64,
        failed: [bool; 8],
        seed: u64,
        count: usize,
    ) {
        let d = *d;
        let mut alloc = OptimalAllocator::new(&d, THRUST, rho, PERIOD, failed).unwrap();
        let mut rng = Pcg64Mcg::seed_from_u64(seed);
        for _ in 0..count {
            let t = feasible_demand(&mut rng, &d, failed);
            let (f, m) = impulses(&t, THRUST, rho);
            let a = alloc.allocate(&f, &m).unwrap();
            assert!(a.feasible, "{a:?}");
            assert!(a.polished, "{a:?}");
            assert_eq!(a.stage2, Stage2::Equality);
            let y = image(&d, &a.on_times_s);
            for i in 0..6 {
                assert!((y[i] - t[i]).abs() < 1e-8, "row {i}: {} vs {}", y[i], t[i]);
            }
            assert!(a.error_norm < 1e-8);
            for (tau, off) in a.on_times_s.iter().zip(failed) {
                assert!((0.0..=PERIOD).contains(tau));
                if off {
                    assert_eq!(*tau, 0.0);
                }
            }
            let best = brute_force_min_propellant(&d, failed, PERIOD, &t).unwrap();
            assert!(
                (a.propellant_time_s - best).abs() < 1e-7,
                "propellant {} vs brute force {best}",
                a.propellant_time_s
            );
        }
    }

    #[test]
    fn feasible_demand_met_exactly_with_minimum_propellant() {
        let (d, rho) = box_layout();
        check_feasible(&d, rho, [false; 8], 1, 200);
    }

    #[test]
    fn failed_thruster_stays_off_and_feasible_demand_is_still_met() {
        let mut failed = [false; 8];
        failed[2] = true;
        let (d, rho) = box_layout();
        check_feasible(&d, rho, failed, 2, 200);
    }

    #[test]
    fn zero_demand_gives_zero_on_times() {
        let (d, rho) = box_layout();
        let mut alloc = OptimalAllocator::new(&d, THRUST, rho, PERIOD, [false; 8]).unwrap();
        let a = alloc
            .allocate(&Vector3::zeros(), &Vector3::zeros())
            .unwrap();
        assert!(a.feasible);
        assert!(a.on_times_s.iter().all(|&x| x < 1e-8), "{a:?}");
    }

    /// KKT conditions of `min ½‖Dτ − t‖²` on the box, gradient `g = Dᵀ(Dτ − t)`:
    /// `g_p = 0` for free components, `g_p ≥ 0` at 0, `g_p ≤ 0` at `T`.
    fn assert_kkt(d: &SMatrix<f64, 6, 8>, failed: [bool; 8], tau: &[f64; 8], t: &[f64; 6]) {
        let y = image(d, tau);
        let r = nalgebra::SVector::<f64, 6>::from_fn(|i, _| y[i] - t[i]);
        let g = d.transpose() * r;
        let tol = 1e-7 * (1.0 + r.norm());
        let at = 1e-9 * PERIOD;
        for p in (0..8).filter(|&p| !failed[p]) {
            if tau[p] <= at {
                assert!(g[p] >= -tol, "p={p} at 0 with g={}", g[p]);
            } else if tau[p] >= PERIOD - at {
                assert!(g[p] <= tol, "p={p} at T with g={}", g[p]);
            } else {
                assert!(
                    g[p].abs() <= tol,
                    "p={p} free (τ={}) with g={}",
                    tau[p],
                    g[p]
                );
            }
        }
    }

    /// Random demands up to ~3 full periods on every thruster (mostly unreachable):
    /// bounds, failed thrusters, KKT of stage 1, stage-2 propellant against brute force.
    /// Returns how often each stage-2 path was taken.
    fn check_infeasible(
        d: &SMatrix<f64, 6, 8>,
        rho: f64,
        failed: [bool; 8],
        seed: u64,
        count: usize,
    ) -> [usize; 4] {
        let mut alloc = OptimalAllocator::new(d, THRUST, rho, PERIOD, failed).unwrap();
        let mut rng = Pcg64Mcg::seed_from_u64(seed);
        let mut n_infeasible = 0;
        let mut paths = [0usize; 4];
        for _ in 0..count {
            let dir: [f64; 6] = core::array::from_fn(|_| rng.random::<f64>() * 2.0 - 1.0);
            let scale = rng.random::<f64>() * 3.0 * PERIOD;
            let t: [f64; 6] = core::array::from_fn(|i| dir[i] * scale);
            let (f, m) = impulses(&t, THRUST, rho);
            let a = alloc.allocate(&f, &m).unwrap();
            paths[a.stage2 as usize] += 1;
            assert!(a.polished, "{a:?}");
            for (tau, off) in a.on_times_s.iter().zip(failed) {
                assert!((0.0..=PERIOD).contains(tau));
                if off {
                    assert_eq!(*tau, 0.0);
                }
            }
            assert_kkt(d, failed, &a.on_times_s, &t);
            if !a.feasible {
                n_infeasible += 1;
                assert!(a.error_norm > 1e-9);
            }
            // lexicographic stage 2: least propellant among the impulse-error minimisers
            let y = image(d, &a.on_times_s);
            let best = brute_force_min_propellant(d, failed, PERIOD, &y).unwrap();
            assert!(
                (a.propellant_time_s - best).abs() < 1e-7,
                "propellant {} vs brute force {best} ({:?})",
                a.propellant_time_s,
                a.stage2
            );
        }
        assert!(n_infeasible > count / 4, "{n_infeasible}");
        paths
    }

    #[test]
    fn infeasible_demand_gives_bounded_least_squares_optimum() {
        let (d, rho) = box_layout();
        let paths = check_infeasible(&d, rho, [false; 8], 3, 200);
        assert_eq!(paths[Stage2::Stage1Only as usize], 0);
    }

    #[test]
    fn infeasible_demand_with_failed_thruster() {
        let (d, rho) = box_layout();
        let mut failed = [false; 8];
        failed[5] = true;
        let paths = check_infeasible(&d, rho, failed, 4, 200);
        assert_eq!(paths[Stage2::Stage1Only as usize], 0);
    }

    /// A degenerate layout (thruster 8 is a half-strength copy of thruster 7) makes the
    /// least-squares minimiser non-unique whenever thrusters 7 and 8 are not both at a
    /// bound, so stage 2 must run in the band form and prefer the stronger thruster.
    #[test]
    fn non_unique_least_squares_minimiser_goes_through_the_band_lp() {
        let (mut d, rho) = box_layout();
        let c6 = d.column(6).into_owned();
        d.set_column(7, &(c6 * 0.5));
        let paths = check_infeasible(&d, rho, [false; 8], 5, 200);
        assert!(paths[Stage2::Band as usize] > 10, "{paths:?}");
        assert_eq!(paths[Stage2::Stage1Only as usize], 0);
    }

    /// The flight layout of gnc-core (EO: 1.0 × 0.8 × 0.7 m half-sizes, cant 20°/20°).
    #[test]
    fn eo_flight_layout_feasible_infeasible_and_failed() {
        let layout = gnc_core::thrusters::ThrusterLayout::eo_default().unwrap();
        assert_eq!(layout.thrust_n(), THRUST);
        let (d, rho) = (layout.d_matrix(), layout.rho_m());
        check_feasible(&d, rho, [false; 8], 21, 100);
        check_infeasible(&d, rho, [false; 8], 22, 100);
        let mut failed = [false; 8];
        failed[3] = true;
        check_feasible(&d, rho, failed, 23, 100);
        check_infeasible(&d, rho, failed, 24, 100);
    }

    /// Pure force along −x (the thrust of the +x group, p = 0..3, is −x in the EO
    /// layout): by symmetry the y, z and torque contributions of the four +x thrusters
    /// cancel when they fire equally, and that is also the cheapest (each gives its
    /// largest −x share), so τ = (F/(4 P^m u_x)) on p = 0..3, 0 on p = 4..7.
    #[test]
    fn pure_axial_force_has_closed_form_optimum() {
        let layout = gnc_core::thrusters::ThrusterLayout::eo_default().unwrap();
        let (d, rho) = (layout.d_matrix(), layout.rho_m());
        let mut alloc = OptimalAllocator::new(&d, THRUST, rho, PERIOD, [false; 8]).unwrap();
        let ux = -d[(0, 0)]; // |x-component| of e_0
        let impulse = 41.0 / 11.0; // one of the 11 periods of the SPEC §8 41 N·s session
        let a = alloc
            .allocate(&Vector3::new(-impulse, 0.0, 0.0), &Vector3::zeros())
            .unwrap();
        let tau = impulse / (4.0 * THRUST * ux);
        assert!(tau < PERIOD);
        for p in 0..4 {
            assert!((a.on_times_s[p] - tau).abs() < 1e-9, "{a:?} vs {tau}");
        }
        for p in 4..8 {
            assert!(a.on_times_s[p].abs() < 1e-9, "{a:?}");
        }
        assert!(a.feasible);
    }

    #[test]
    fn rejects_bad_parameters() {
        let (d, rho) = box_layout();
        assert!(OptimalAllocator::new(&d, 0.0, rho, PERIOD, [false; 8]).is_err());
        assert!(OptimalAllocator::new(&d, THRUST, rho, PERIOD, [true; 8]).is_err());
    }

    #[test]
    #[ignore = "timing probe; run with --ignored --nocapture --release"]
    fn timing_probe() {
        let (d, rho) = box_layout();
        let t0 = Instant::now();
        let mut alloc = OptimalAllocator::new(&d, THRUST, rho, PERIOD, [false; 8]).unwrap();
        println!("setup {:.1} µs", t0.elapsed().as_secs_f64() * 1e6);
        let mut rng = Pcg64Mcg::seed_from_u64(9);
        let mut times = Vec::new();
        let mut iters = Vec::new();
        let mut paths = [0usize; 4];
        let mut unpolished = 0;
        for k in 0..2000 {
            let t = if k % 2 == 0 {
                feasible_demand(&mut rng, &d, [false; 8])
            } else {
                core::array::from_fn(|_| (rng.random::<f64>() * 2.0 - 1.0) * 3.0 * PERIOD)
            };
            let (f, m) = impulses(&t, THRUST, rho);
            let a = alloc.allocate(&f, &m).unwrap();
            times.push(a.solve_time_s);
            iters.push(a.iterations);
            paths[a.stage2 as usize] += 1;
            unpolished += usize::from(!a.polished);
        }
        times.sort_by(f64::total_cmp);
        println!(
            "solve p50 {:.1} µs, p99 {:.1} µs; mean iterations {:.1}",
            times[1000] * 1e6,
            times[1980] * 1e6,
            f64::from(iters.iter().sum::<u32>()) / 2000.0
        );
        println!("stage-2 paths [eq, unique, band, none] {paths:?}; unpolished {unpolished}");
    }
}
