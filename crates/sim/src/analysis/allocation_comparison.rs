//! How far an explicit thruster allocation law (SPEC §3: pseudo-inverse, null-space shift,
//! common scaling) is from the optimal one of [`super::optimal_allocation`], over many
//! random demands.
//!
//! # Demands
//!
//! `n` demands from a seeded PCG-64 (`Pcg64Mcg`), alternating between two families:
//!
//! - **feasible** (even draws): `τ*` uniform in `[0, T_u^e]^8` (0 for failed thrusters),
//!   `t^p = D^e τ*` — always reachable, often needing several thrusters near saturation;
//! - **boundary** (odd draws): a random direction `d̂ = (cos θ f̂, sin θ m̂)` in `t^p`
//!   space (`f̂`, `m̂` uniform on the unit sphere, `θ` uniform in `[0, π/2]`, so pure
//!   force, pure torque and every mix occur), its capacity `α_max(d̂) = max{α : α d̂ =
//!   D^e τ, 0 ≤ τ ≤ T_u^e}` from an exact LP (clarabel), and the magnitude uniform in
//!   `[0, 2 α_max]` — so about half of them are beyond what the layout can give. With
//!   failed thrusters some directions cannot be made at all (`α_max = 0`, lost
//!   capability); those are scaled by the healthy layout's `α_max` instead (counted in
//!   `n_lost_direction_draws`), so they show up as unreachable demands, not as zeros.
//!
//! `t^p` is turned back into impulses `R^p = P^m t_f`, `M^p = P^m ρ t_m` for both laws.
//!
//! # Metrics
//!
//! - impulse error, relative: `‖D^e τ − t^p‖ / ‖t^p‖` (0 for a zero demand);
//! - extra propellant of the explicit law: `Σ τ_explicit − Σ τ_optimal` (s) and the same
//!   divided by `Σ τ_optimal` (negative when the explicit law scales down and misses the
//!   demand);
//! - coincidence: `max_p |τ_explicit − τ_optimal| < 1e-6 T_u^e`;
//! - wall-clock time per call of each law;
//! - sanity counters that must be 0: the explicit law with a smaller impulse error than
//!   the optimum, or, when both meet the demand, with less propellant.
//!
//! Distributions are reported as count / mean / min / p50 / p90 / p99 / max
//! (nearest-rank percentiles).
//!
//! The explicit law is any closure `(R^p, M^p) → (on-times, scale)`; its on-times are
//! taken as final (already scaled and clamped), `scale < 1` is counted as "scaled".

use std::time::Instant;

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSolver, IPSolver, SupportedConeT};
use nalgebra::{SMatrix, SVector, Vector3};
use rand::{RngExt, SeedableRng};
use rand_distr::{Distribution, StandardNormal};
use rand_pcg::Pcg64Mcg;

use super::optimal_allocation::{OptimalAllocator, Stage2, accepted, csc_from_fn, settings};

/// Tolerance (fraction of `T_u^e`) under which two allocations coincide.
pub const COINCIDE_TOL: f64 = 1e-6;
/// Relative impulse error under which a law "meets" the demand.
pub const MEET_REL_TOL: f64 = 1e-9;
/// Slack of the sanity counters: impulse error relative to `max(‖t^p‖, T_u^e)` (the scale
/// of the optimal allocator's own tolerances), propellant relative to
/// `max(Σ τ_optimal, T_u^e)`.
const SANITY_TOL: f64 = 1e-7;
/// Capacity (duty units) below which a direction counts as unreachable.
const CAPACITY_ZERO: f64 = 1e-7;

/// Distribution summary of one metric.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Percentiles {
    /// Number of samples.
    pub count: usize,
    /// Mean (NaN if empty).
    pub mean: f64,
    /// Minimum.
    pub min: f64,
    /// Median.
    pub p50: f64,
    /// 90th percentile.
    pub p90: f64,
    /// 99th percentile.
    pub p99: f64,
    /// Maximum.
    pub max: f64,
}

impl Percentiles {
    /// Summary of `v` (NaN fields if empty; NaN samples are dropped).
    pub fn of(v: &[f64]) -> Self {
        let mut s: Vec<f64> = v.iter().copied().filter(|x| !x.is_nan()).collect();
        s.sort_by(f64::total_cmp);
        let n = s.len();
        let rank = |q: f64| -> f64 {
            if n == 0 {
                return f64::NAN;
            }
            // nearest rank: ceil(q n), 1-based
            let k = ((q * n as f64).ceil() as usize).clamp(1, n);
            s[k - 1]
        };
        Self {
            count: n,
            mean: if n == 0 {
                f64::NAN
            } else {
                s.iter().sum::<f64>() / n as f64
            },
            min: rank(0.0),
            p50: rank(0.5),
            p90: rank(0.9),
            p99: rank(0.99),
            max: rank(1.0),
        }
    }
}

/// How often each stage-2 path of the optimal allocator was taken.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct Stage2Counts {
    /// Demand met, equality LP.
    pub equality: usize,
    /// Unreachable demand, unique least-squares minimiser.
    pub unique: usize,
    /// Unreachable demand, band LP.
    pub band: usize,
    /// Stage 2 failed, stage-1 point returned.
    pub stage1_only: usize,
    /// Results that are not the active-set polish (clipped interior-point points).
    pub unpolished: usize,
}

/// Result of [`compare`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ComparisonReport {
    /// Number of demands drawn.
    pub n: usize,
    /// Seed of the generator.
    pub seed: u64,
    /// `P^m` (N).
    pub thrust_n: f64,
    /// `ρ` (m).
    pub rho_m: f64,
    /// `T_u^e` (s).
    pub period_s: f64,
    /// Failed-off thrusters.
    pub failed: [bool; 8],
    /// Demands from the feasible family (`t = D τ*`).
    pub n_feasible_draws: usize,
    /// Demands from the boundary family (random direction, up to 2× capacity).
    pub n_boundary_draws: usize,
    /// Demands the optimal allocator meets (reachable).
    pub n_reachable: usize,
    /// Demands the explicit law meets (relative error < [`MEET_REL_TOL`]).
    pub n_explicit_meets: usize,
    /// Reachable demands the explicit law does *not* meet.
    pub n_reachable_missed_by_explicit: usize,
    /// Explicit allocations with `scale < 1`.
    pub n_explicit_scaled: usize,
    /// Optimal allocations that returned an error (left out of every statistic).
    pub n_optimal_failures: usize,
    /// Boundary draws whose capacity LP failed (replaced by feasible draws).
    pub n_capacity_failures: usize,
    /// Boundary draws along a direction the failed layout cannot make at all (capacity 0):
    /// their magnitude is drawn against the healthy layout's capacity instead.
    pub n_lost_direction_draws: usize,
    /// Sanity: explicit impulse error below the optimum by more than 1e-7 of
    /// `max(‖t^p‖, T_u^e)` (must be 0).
    pub n_explicit_better_error: usize,
    /// Sanity: both meet the demand and the explicit law uses less propellant by more
    /// than 1e-7 relative (must be 0).
    pub n_explicit_less_propellant: usize,
    /// Explicit relative impulse error, all demands.
    pub explicit_error_rel: Percentiles,
    /// Optimal relative impulse error, all demands.
    pub optimal_error_rel: Percentiles,
    /// Explicit relative impulse error on reachable demands.
    pub explicit_error_rel_reachable: Percentiles,
    /// Explicit relative impulse error on unreachable demands.
    pub explicit_error_rel_unreachable: Percentiles,
    /// Optimal relative impulse error on unreachable demands.
    pub optimal_error_rel_unreachable: Percentiles,
    /// `Σ τ_explicit − Σ τ_optimal` (s), all demands.
    pub extra_propellant_s: Percentiles,
    /// `(Σ τ_explicit − Σ τ_optimal) / Σ τ_optimal`, all demands with `Σ τ_optimal > 0`.
    pub extra_propellant_rel: Percentiles,
    /// Same, restricted to demands both laws meet (pure cost of the null-space choice).
    pub extra_propellant_rel_both_meet: Percentiles,
    /// Fraction of demands where the on-times coincide (`< 1e-6 T_u^e`).
    pub coincide_fraction: f64,
    /// Same, among demands both laws meet.
    pub coincide_fraction_both_meet: f64,
    /// Explicit law, wall-clock seconds per call.
    pub explicit_time_s: Percentiles,
    /// Optimal allocator, wall-clock seconds per call.
    pub optimal_time_s: Percentiles,
    /// Optimal allocator, interior-point iterations per call.
    pub optimal_iterations: Percentiles,
    /// Optimal allocator, stage-2 paths.
    pub optimal_stage2: Stage2Counts,
}

/// `max α` s.t. `D_a u = α d̂`, `0 ≤ u ≤ 1`, `α ≥ 0` (duty units: ×`T_u^e` for seconds),
/// over the working thrusters. A fresh clarabel solver per call (the direction sits in
/// `A`), ~tens of µs.
fn capacity_along(
    d_e: &SMatrix<f64, 6, 8>,
    failed: [bool; 8],
    dir: &[f64; 6],
) -> Result<f64, String> {
    let active: Vec<usize> = (0..8).filter(|&p| !failed[p]).collect();
    let na = active.len();
    let n = na + 1;
    let p = CscMatrix::<f64>::zeros((n, n));
    let mut q = vec![0.0; n];
    q[na] = -1.0;
    let a = csc_from_fn(6 + 2 * na + 1, n, |i, j| {
        if i < 6 {
            if j < na { d_e[(i, active[j])] } else { -dir[i] }
        } else if i == 6 + j && j < na {
            -1.0
        } else if i == 6 + na + j && j < na {
            1.0
        } else if i == 6 + 2 * na && j == na {
            -1.0
        } else {
            0.0
        }
    });
    let mut b = vec![0.0; 6 + 2 * na + 1];
    b[6 + na..6 + 2 * na].fill(1.0);
    let cones = [
        SupportedConeT::ZeroConeT(6),
        SupportedConeT::NonnegativeConeT(2 * na + 1),
    ];
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings()?)
        .map_err(|e| format!("capacity LP setup: {e}"))?;
    solver.solve();
    if !accepted(solver.solution.status) {
        return Err(format!("capacity LP: {:?}", solver.solution.status));
    }
    // A direction outside the reachable cone (lost capability) comes out as interior-point
    // noise (~1e-10) rather than 0.
    let alpha = solver.solution.x[na];
    Ok(if alpha < CAPACITY_ZERO { 0.0 } else { alpha })
}

fn unit3(rng: &mut Pcg64Mcg) -> Vector3<f64> {
    loop {
        let v = Vector3::<f64>::from_fn(|_, _| StandardNormal.sample(rng));
        let n = v.norm();
        if n > 1e-9 {
            return v / n;
        }
    }
}

fn norm6(v: &SVector<f64, 6>) -> f64 {
    v.norm()
}

/// Compares `explicit` with `optimal` on `n` seeded random demands (module docs).
/// `d_e`, `thrust_n`, `rho_m` must be those `optimal` was built with (they define the
/// demands and the errors); the period and the failed thrusters are taken from `optimal`.
pub fn compare(
    explicit: impl Fn(&Vector3<f64>, &Vector3<f64>) -> ([f64; 8], f64),
    optimal: &mut OptimalAllocator,
    d_e: &SMatrix<f64, 6, 8>,
    thrust_n: f64,
    rho_m: f64,
    n: usize,
    seed: u64,
) -> ComparisonReport {
    let period = optimal.period_s();
    let failed = optimal.failed();
    let mut rng = Pcg64Mcg::seed_from_u64(seed);

    let mut err_e = Vec::with_capacity(n);
    let mut err_o = Vec::with_capacity(n);
    let mut err_e_reach = Vec::new();
    let mut err_e_unreach = Vec::new();
    let mut err_o_unreach = Vec::new();
    let mut extra_s = Vec::with_capacity(n);
    let mut extra_rel = Vec::with_capacity(n);
    let mut extra_rel_both = Vec::new();
    let mut time_e = Vec::with_capacity(n);
    let mut time_o = Vec::with_capacity(n);
    let mut iters = Vec::with_capacity(n);
    let mut stage2 = Stage2Counts::default();
    let (mut n_feasible_draws, mut n_boundary_draws) = (0, 0);
    let (mut n_reachable, mut n_explicit_meets, mut n_reach_missed, mut n_scaled) = (0, 0, 0, 0);
    let (mut n_opt_fail, mut n_cap_fail, mut n_lost_direction) = (0, 0, 0);
    let (mut n_better_err, mut n_less_prop) = (0, 0);
    let (mut n_coincide, mut n_both_meet, mut n_coincide_both) = (0usize, 0usize, 0usize);
    let mut n_compared = 0usize;

    for k in 0..n {
        // --- draw a demand t (s) ---
        let feasible_draw = |rng: &mut Pcg64Mcg| -> SVector<f64, 6> {
            let tau = SVector::<f64, 8>::from_fn(|p, _| {
                let x = rng.random::<f64>() * period;
                if failed[p] { 0.0 } else { x }
            });
            d_e * tau
        };
        let t: SVector<f64, 6> = if k % 2 == 0 {
            n_feasible_draws += 1;
            feasible_draw(&mut rng)
        } else {
            let f = unit3(&mut rng);
            let m = unit3(&mut rng);
            let theta = rng.random::<f64>() * core::f64::consts::FRAC_PI_2;
            let (s, c) = theta.sin_cos();
            let dir = [c * f.x, c * f.y, c * f.z, s * m.x, s * m.y, s * m.z];
            let mag = rng.random::<f64>() * 2.0;
            // a direction the failed layout cannot make at all is scaled by what the
            // healthy layout could give
            let capacity = capacity_along(d_e, failed, &dir).and_then(|a| {
                if a > 0.0 || !failed.iter().any(|&f| f) {
                    Ok(a)
                } else {
                    n_lost_direction += 1;
                    capacity_along(d_e, [false; 8], &dir)
                }
            });
            match capacity {
                Ok(alpha) => {
                    n_boundary_draws += 1;
                    SVector::<f64, 6>::from_fn(|i, _| dir[i] * alpha * mag * period)
                }
                Err(_) => {
                    n_cap_fail += 1;
                    n_feasible_draws += 1;
                    feasible_draw(&mut rng)
                }
            }
        };
        let force = Vector3::new(t[0], t[1], t[2]) * thrust_n;
        let torque = Vector3::new(t[3], t[4], t[5]) * (thrust_n * rho_m);
        let t_norm = norm6(&t);
        let abs_err =
            |tau: &[f64; 8]| norm6(&(d_e * SVector::<f64, 8>::from_column_slice(tau) - t));
        let rel = |e: f64| if t_norm > 0.0 { e / t_norm } else { e / period };

        // --- both laws ---
        let t0 = Instant::now();
        let (tau_e, scale) = explicit(&force, &torque);
        let dt_e = t0.elapsed().as_secs_f64();
        let opt = match optimal.allocate(&force, &torque) {
            Ok(a) => a,
            Err(_) => {
                n_opt_fail += 1;
                continue;
            }
        };
        n_compared += 1;
        time_e.push(dt_e);
        time_o.push(opt.solve_time_s);
        iters.push(f64::from(opt.iterations));
        match opt.stage2 {
            Stage2::Equality => stage2.equality += 1,
            Stage2::Unique => stage2.unique += 1,
            Stage2::Band => stage2.band += 1,
            Stage2::Stage1Only => stage2.stage1_only += 1,
        }
        stage2.unpolished += usize::from(!opt.polished);

        let (a_e, a_o) = (abs_err(&tau_e), abs_err(&opt.on_times_s));
        let (e_e, e_o) = (rel(a_e), rel(a_o));
        err_e.push(e_e);
        err_o.push(e_o);
        let explicit_meets = e_e < MEET_REL_TOL;
        n_explicit_meets += usize::from(explicit_meets);
        n_scaled += usize::from(scale < 1.0);
        if opt.feasible {
            n_reachable += 1;
            err_e_reach.push(e_e);
            n_reach_missed += usize::from(!explicit_meets);
        } else {
            err_e_unreach.push(e_e);
            err_o_unreach.push(e_o);
        }
        if a_o - a_e > SANITY_TOL * t_norm.max(period) {
            n_better_err += 1;
        }

        let prop_e: f64 = tau_e.iter().sum();
        let prop_o = opt.propellant_time_s;
        extra_s.push(prop_e - prop_o);
        if prop_o > 0.0 {
            extra_rel.push((prop_e - prop_o) / prop_o);
        }
        let coincide = tau_e
            .iter()
            .zip(&opt.on_times_s)
            .all(|(a, b)| (a - b).abs() < COINCIDE_TOL * period);
        n_coincide += usize::from(coincide);
        if explicit_meets && opt.feasible {
            n_both_meet += 1;
            n_coincide_both += usize::from(coincide);
            if prop_o > 0.0 {
                extra_rel_both.push((prop_e - prop_o) / prop_o);
            }
            if prop_e < prop_o - SANITY_TOL * prop_o.max(period) {
                n_less_prop += 1;
            }
        }
    }

    let frac = |a: usize, b: usize| {
        if b == 0 {
            f64::NAN
        } else {
            a as f64 / b as f64
        }
    };
    ComparisonReport {
        n,
        seed,
        thrust_n,
        rho_m,
        period_s: period,
        failed,
        n_feasible_draws,
        n_boundary_draws,
        n_reachable,
        n_explicit_meets,
        n_reachable_missed_by_explicit: n_reach_missed,
        n_explicit_scaled: n_scaled,
        n_optimal_failures: n_opt_fail,
        n_capacity_failures: n_cap_fail,
        n_lost_direction_draws: n_lost_direction,
        n_explicit_better_error: n_better_err,
        n_explicit_less_propellant: n_less_prop,
        explicit_error_rel: Percentiles::of(&err_e),
        optimal_error_rel: Percentiles::of(&err_o),
        explicit_error_rel_reachable: Percentiles::of(&err_e_reach),
        explicit_error_rel_unreachable: Percentiles::of(&err_e_unreach),
        optimal_error_rel_unreachable: Percentiles::of(&err_o_unreach),
        extra_propellant_s: Percentiles::of(&extra_s),
        extra_propellant_rel: Percentiles::of(&extra_rel),
        extra_propellant_rel_both_meet: Percentiles::of(&extra_rel_both),
        coincide_fraction: frac(n_coincide, n_compared),
        coincide_fraction_both_meet: frac(n_coincide_both, n_both_meet),
        explicit_time_s: Percentiles::of(&time_e),
        optimal_time_s: Percentiles::of(&time_o),
        optimal_iterations: Percentiles::of(&iters),
        optimal_stage2: stage2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::optimal_allocation::tests::box_layout;
    use gnc_core::thrusters::{
        EO_PERIOD_S, ExplicitAllocator, NullShift, RV_PERIOD_S, ThrusterLayout,
    };

    const THRUST: f64 = 0.083;
    const PERIOD: f64 = 32.0;

    /// The papers' explicit law written out for the test (independent of gnc-core):
    /// `τ = D⁺ t + s n` along a strictly positive null vector `n` with the smallest `s`
    /// making `min τ = 0`, then a common scale-down if `max τ > T`.
    fn explicit_law(
        d: &SMatrix<f64, 6, 8>,
        rho: f64,
    ) -> impl Fn(&Vector3<f64>, &Vector3<f64>) -> ([f64; 8], f64) {
        let pinv = d.transpose() * (d * d.transpose()).try_inverse().unwrap();
        // positive null vector: the kernel of D is spanned by the two smallest
        // eigenvectors of DᵀD; pick the combination with the largest minimum entry
        let eig = nalgebra::SymmetricEigen::new(d.transpose() * d);
        let mut idx: Vec<usize> = (0..8).collect();
        idx.sort_by(|&a, &b| {
            eig.eigenvalues[a]
                .abs()
                .total_cmp(&eig.eigenvalues[b].abs())
        });
        let (n1, n2) = (
            eig.eigenvectors.column(idx[0]),
            eig.eigenvectors.column(idx[1]),
        );
        let mut null = SVector::<f64, 8>::zeros();
        let mut best = f64::NEG_INFINITY;
        for k in 0..3600 {
            let a = f64::from(k).to_radians() / 10.0;
            let v = n1 * a.cos() + n2 * a.sin();
            if v.min() > best {
                best = v.min();
                null = v;
            }
        }
        assert!(best > 0.0);
        move |f, m| {
            let t = SVector::<f64, 6>::new(
                f.x / THRUST,
                f.y / THRUST,
                f.z / THRUST,
                m.x / (THRUST * rho),
                m.y / (THRUST * rho),
                m.z / (THRUST * rho),
            );
            let tau0 = pinv * t;
            let s = (0..8)
                .map(|p| -tau0[p] / null[p])
                .fold(f64::NEG_INFINITY, f64::max);
            let mut tau = tau0 + null * s;
            let mx = tau.max();
            let scale = if mx > PERIOD { PERIOD / mx } else { 1.0 };
            tau *= scale;
            (core::array::from_fn(|p| tau[p].clamp(0.0, PERIOD)), scale)
        }
    }

    #[test]
    fn percentiles_nearest_rank() {
        let v: Vec<f64> = (1..=100).map(f64::from).collect();
        let p = Percentiles::of(&v);
        assert_eq!(
            (p.count, p.min, p.p50, p.p90, p.p99, p.max),
            (100, 1.0, 50.0, 90.0, 99.0, 100.0)
        );
        assert!((p.mean - 50.5).abs() < 1e-12);
        assert!(Percentiles::of(&[]).p50.is_nan());
    }

    #[test]
    fn capacity_of_a_feasible_direction_covers_it() {
        let (d, _) = box_layout();
        let mut rng = Pcg64Mcg::seed_from_u64(7);
        for _ in 0..20 {
            let tau = SVector::<f64, 8>::from_fn(|_, _| rng.random::<f64>());
            let y = d * tau;
            let dir: [f64; 6] = core::array::from_fn(|i| y[i] / y.norm());
            let alpha = capacity_along(&d, [false; 8], &dir).unwrap();
            assert!(alpha >= y.norm() * (1.0 - 1e-8), "{alpha} < {}", y.norm());
        }
    }

    fn run(failed: [bool; 8], n: usize, seed: u64) -> ComparisonReport {
        let (d, rho) = box_layout();
        let mut opt = OptimalAllocator::new(&d, THRUST, rho, PERIOD, failed).unwrap();
        let law = explicit_law(&d, rho);
        compare(law, &mut opt, &d, THRUST, rho, n, seed)
    }

    #[test]
    fn comparison_on_2000_demands() {
        let r = run([false; 8], 2000, 11);
        assert_eq!(r.n, 2000);
        assert_eq!((r.n_feasible_draws, r.n_boundary_draws), (1000, 1000));
        assert_eq!(r.n_optimal_failures, 0);
        assert_eq!(r.n_capacity_failures, 0);
        // the optimal allocator is never beaten and meets every feasible draw
        assert_eq!(r.n_explicit_better_error, 0, "{r:#?}");
        assert_eq!(r.n_explicit_less_propellant, 0, "{r:#?}");
        assert!(r.n_reachable >= 1000 + 300, "{}", r.n_reachable);
        assert!(r.n_reachable <= 1000 + 700, "{}", r.n_reachable);
        assert!(r.optimal_error_rel.p50 < 1e-12);
        assert!(r.optimal_error_rel_unreachable.min > 0.0);
        assert_eq!(r.optimal_stage2.stage1_only, 0);
        assert_eq!(r.optimal_stage2.unpolished, 0);
        // the explicit law misses reachable demands it scales down (saturation)
        assert!(r.n_reachable_missed_by_explicit > 0);
        assert!(r.extra_propellant_rel_both_meet.min > -1e-7);
        assert!((0.0..=1.0).contains(&r.coincide_fraction));
        let json = serde_json::to_string(&r).unwrap();
        assert!(json.contains("\"extra_propellant_rel\""));
    }

    #[test]
    fn comparison_with_a_failed_thruster() {
        let mut failed = [false; 8];
        failed[0] = true;
        let (d, rho) = box_layout();
        let mut opt = OptimalAllocator::new(&d, THRUST, rho, PERIOD, failed).unwrap();
        // explicit stand-in: the optimal allocator itself (so the two must coincide)
        let mut inner = OptimalAllocator::new(&d, THRUST, rho, PERIOD, failed).unwrap();
        let cell = std::cell::RefCell::new(&mut inner);
        let law = |f: &Vector3<f64>, m: &Vector3<f64>| {
            let a = cell.borrow_mut().allocate(f, m).unwrap();
            (a.on_times_s, 1.0)
        };
        let r = compare(law, &mut opt, &d, THRUST, rho, 200, 12);
        assert_eq!(r.n_optimal_failures, 0);
        assert!(r.coincide_fraction > 0.999, "{r:#?}");
        assert!(r.extra_propellant_s.max.abs() < 1e-6);
    }

    /// gnc-core's explicit allocator (the papers' law, shift along the positive null
    /// vector) against the optimum on the EO flight layout.
    fn run_flight(
        layout: &ThrusterLayout,
        period: f64,
        shift: NullShift,
        failed: [bool; 8],
        n: usize,
        seed: u64,
    ) -> ComparisonReport {
        let explicit = ExplicitAllocator::new(layout, period)
            .unwrap()
            .with_null_shift(shift)
            .with_failed(failed)
            .unwrap();
        let (d, thrust, rho) = (layout.d_matrix(), layout.thrust_n(), layout.rho_m());
        let mut opt = OptimalAllocator::new(&d, thrust, rho, period, failed).unwrap();
        let law = |f: &Vector3<f64>, m: &Vector3<f64>| {
            let a = explicit.allocate(f, m);
            (a.on_times_s, a.scale)
        };
        compare(law, &mut opt, &d, thrust, rho, n, seed)
    }

    #[test]
    fn flight_explicit_law_is_never_better_than_the_optimum() {
        let layout = ThrusterLayout::eo_default().unwrap();
        let mut one_failed = [false; 8];
        one_failed[1] = true;
        for (shift, failed) in [
            (NullShift::AlongPositive, [false; 8]),
            (NullShift::MinPropellant, [false; 8]),
            (NullShift::AlongPositive, one_failed),
        ] {
            let r = run_flight(&layout, EO_PERIOD_S, shift, failed, 400, 31);
            assert_eq!(r.n_optimal_failures, 0);
            assert_eq!(r.n_explicit_better_error, 0, "{shift:?} {failed:?}: {r:#?}");
            assert_eq!(
                r.n_explicit_less_propellant, 0,
                "{shift:?} {failed:?}: {r:#?}"
            );
            assert_eq!(r.optimal_stage2.stage1_only, 0);
        }
    }

    fn print_report(title: &str, r: &ComparisonReport, secs: f64) {
        println!("=== {title} ({secs:.1} s) ===");
        println!("{}", serde_json::to_string_pretty(r).unwrap());
    }

    /// The 100 000-demand comparisons (run with
    /// `cargo test -p sim --release --lib allocation_comparison -- --ignored --nocapture`):
    /// gnc-core's explicit law on the EO flight layout (papers' null shift and the
    /// min-propellant variant, all thrusters and thruster 1 failed) and on the RV layout.
    #[test]
    #[ignore = "long: 4 × 100 000 demands; run in release with --ignored --nocapture"]
    fn comparison_100k_flight_layouts() {
        let eo = ThrusterLayout::eo_default().unwrap();
        let (a, b, bx, by, bz) = ThrusterLayout::rv_default_params();
        let rv = ThrusterLayout::rv_default(a, b, bx, by, bz).unwrap();
        let mut one_failed = [false; 8];
        one_failed[0] = true;
        let along = NullShift::AlongPositive;
        let cases = [
            (
                "EO, explicit AlongPositive (papers' law)",
                &eo,
                EO_PERIOD_S,
                along,
                [false; 8],
            ),
            (
                "EO, explicit MinPropellant",
                &eo,
                EO_PERIOD_S,
                NullShift::MinPropellant,
                [false; 8],
            ),
            (
                "EO, thruster 1 failed, explicit AlongPositive",
                &eo,
                EO_PERIOD_S,
                along,
                one_failed,
            ),
            (
                "RV, explicit AlongPositive (papers' law)",
                &rv,
                RV_PERIOD_S,
                along,
                [false; 8],
            ),
        ];
        for (title, layout, period, shift, failed) in cases {
            let t0 = Instant::now();
            let r = run_flight(layout, period, shift, failed, 100_000, 2024);
            print_report(title, &r, t0.elapsed().as_secs_f64());
            assert_eq!(r.n_explicit_better_error, 0);
            assert_eq!(r.n_explicit_less_propellant, 0);
        }
    }

    /// The 100 000-demand comparison (run with
    /// `cargo test -p sim --release --lib allocation_comparison -- --ignored --nocapture`).
    #[test]
    #[ignore = "long: 100 000 demands; run in release with --ignored --nocapture"]
    fn comparison_100k_box_layout() {
        let t0 = Instant::now();
        let r = run([false; 8], 100_000, 2024);
        print_report(
            "test box layout, test explicit law",
            &r,
            t0.elapsed().as_secs_f64(),
        );
        assert_eq!(r.n_explicit_better_error, 0);
    }
}
