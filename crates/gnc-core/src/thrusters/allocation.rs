//! The explicit thruster allocation law — SPEC §3 (both papers).
//!
//! Given the impulses required over the coming period, `R^p` (N·s) and `M^p` (N·m·s about
//! O), body axes:
//!
//! ```text
//! t^p = {R^p/P^m ; M^p/(P^m ρ)}                          (s)
//! τ0  = (D^e)^# t^p,   (D^e)^# = (D^e)^t (D^e (D^e)^t)^-1  (precomputed)
//! τ   = τ0 + N c,      c such that min_p τ_p = 0
//! τ  ← τ · T_u^e / max_p τ_p   if max_p τ_p > T_u^e       (scale reported)
//! ```
//!
//! **Choice of `c`.** With 8 thrusters and rank 6 the family `τ0 + N c` is 2-D, so
//! "`min τ_p = 0`" alone does not fix `c`. The default ([`NullShift::AlongPositive`]) is
//! the papers' reading: move along the strictly positive null vector `n` (column 0 of the
//! layout's [`null_basis`](super::ThrusterLayout::null_basis); `(1, …, 1)/√8` for the box
//! layouts) by the smallest amount that makes every on-time non-negative,
//!
//! ```text
//! τ = τ0 + s n,   s = max_p (−τ0_p / n_p)
//! ```
//!
//! It is the minimum-propellant (`Σ τ_p`) member of the *line* `τ0 + s n` (Σ τ grows with
//! `s` since `n > 0`), also the one with the smallest `max_p τ_p` on that line (every
//! component grows with `s`), is continuous and piecewise linear in the demand, costs one
//! pass over 8 ratios, and is what the papers print. It is **not** in general the
//! minimum-propellant member of the whole 2-D family: for the box layouts, where
//! `Σ τ0 = 0` and `N = [1, w]/√8`, the exact minimum balances the two parity groups
//! (`w = ±1`) and can use up to half the propellant of the line rule (example: a demand
//! `t = D(e_0)` made by thruster 0 alone costs `Σ τ = 2` on the line, `1` at the optimum).
//! [`NullShift::MinPropellant`] solves that 2-variable LP exactly (all vertices
//! `τ_p = τ_q = 0` of the feasible polygon are enumerated: 28 2×2 solves) — still explicit,
//! fixed size, no iteration; `min τ_p = 0` holds there too.
//!
//! **Saturation.** If the largest on-time exceeds the period, all on-times are scaled by
//! `T_u^e / max τ_p`: the realised impulse keeps the demand's direction (in t-space) and
//! only its magnitude is reduced; the factor is reported in [`Allocation::scale`].
//!
//! **Failed-off thrusters** ([`ExplicitAllocator::with_failed`]): the columns of the
//! failed thrusters are removed (zeroed; on-times forced to 0) and everything above is
//! rebuilt for the remaining ones. With 7 working thrusters of a rank-6 layout the null
//! space is 1-D, `n` or `−n`. If a strictly positive null vector still exists nothing is
//! lost. Otherwise (always the case for the box layouts: the 1-D null vector is
//! `1 − w_f w`, zero on the three thrusters sharing the failed one's parity) the
//! reachable demands form a convex cone, described exactly in [`Capability`], and the
//! allocator falls back to the rule
//!
//! ```text
//! τ = max(0, τ0 + s n),  s ∈ {0} ∪ {−τ0_q / n_q}  minimising |D^e τ − t^p|, then Σ τ
//! ```
//!
//! (the candidates are the breakpoints of the piecewise-linear clip). For a reachable
//! demand one of them makes every on-time non-negative, so the demand is met exactly and
//! with the least propellant on the line; an unreachable one is approximated (the clipped
//! best breakpoint), flagged [`AllocationStatus::unreachable`], and the missing impulse is
//! in the residuals.
//!
//! Robustness: any `f64` input. Non-finite demands give zero on-times flagged
//! `invalid_input`. The law is positively homogeneous, so the demand is normalised by its
//! largest component before the algebra (no overflow for demands up to `f64::MAX`), and
//! the on-times are finally clamped into `[0, T_u^e]`.
use super::analysis::{self, Analysis, POSITIVE_TOL};
use super::layout::ThrusterLayout;
use crate::error::positive;
use crate::{ParamError, Vec3, finite};
use nalgebra::{SMatrix, SVector};

/// How the null-space component `N c` is chosen (module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NullShift {
    /// `τ = τ0 + s n` along the strictly positive null vector, smallest `s` with `τ ≥ 0`
    /// (the papers' explicit law).
    #[default]
    AlongPositive,
    /// Minimum `Σ τ_p` over the whole null space (exact 2-variable LP by vertex
    /// enumeration); equals `AlongPositive` when the null space is 1-D.
    MinPropellant,
}

/// Flags of one allocation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct AllocationStatus {
    /// The on-times were scaled down to fit the period (`scale < 1`).
    pub scaled: bool,
    /// The demand is outside what the working thrusters can make (lost capability): it
    /// was approximated and the residuals are not round-off.
    pub unreachable: bool,
    /// The demand was not finite: all on-times are zero.
    pub invalid_input: bool,
    /// The allocator has lost capability (failed thrusters): some demand directions are
    /// unreachable (see [`ExplicitAllocator::capability`]).
    pub lost_capability: bool,
}

/// On-times for one period and what they achieve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    /// `τ_p` (s), `0 ≤ τ_p ≤ T_u^e`; 0 for failed thrusters.
    pub on_times_s: [f64; 8],
    /// Factor applied to fit the period (1 = no scaling; the demand is met when
    /// `scale == 1` and the status has neither `unreachable` nor `invalid_input`).
    pub scale: f64,
    /// Demanded minus realised force impulse (N·s, body axes).
    pub residual_force_ns: Vec3,
    /// Demanded minus realised moment impulse about O (N·m·s, body axes).
    pub residual_torque_nms: Vec3,
    /// Propellant measure `Σ τ_p` (thruster-seconds).
    pub propellant_time_s: f64,
    /// Flags.
    pub status: AllocationStatus,
}

/// Maximum number of half-space constraints describing the reachable cone.
pub const MAX_HALF_SPACES: usize = 16;

/// What the working thrusters can still do, in the normalised demand space
/// `t = {R/P^m ; M/(P^m ρ)}` (s).
///
/// A demand `t` is reachable with non-negative on-times iff `u · t = 0` for every
/// `lost_subspace` vector (those directions cannot be made at all, `rank < 6`) and
/// `g · t ≥ 0` for every `half_spaces` normal (the open half-spaces `g · t < 0` are the
/// lost demand directions). With a 1-D (or no) null vector `n` of the working columns the
/// normals are exact (Fourier–Motzkin on the line `τ0 + s n`, `τ0 = (D^e)^# t`, `ℓ_q` the
/// rows of `(D^e)^#`): `ℓ_q` for each working `q` with `n_q = 0` (its on-time is fixed by
/// the demand), and `n_r ℓ_q − n_q ℓ_r` for each pair with `n_r > 0 > n_q`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capability {
    /// Rank of `D^e` over the working thrusters.
    pub rank: usize,
    /// Dimension of the null space of the working columns.
    pub null_dim: usize,
    /// A strictly positive null vector exists.
    pub positive_null: bool,
    /// `max min_p n_p` over unit null vectors of the working columns.
    pub margin: f64,
    /// Unit t-space directions that no on-times can make (`6 − rank` of them).
    pub lost_subspace: [SVector<f64, 6>; 6],
    /// Number of valid `lost_subspace` entries.
    pub lost_subspace_dim: usize,
    /// Unit t-space normals `g`: reachable demands satisfy `g · t ≥ 0`.
    pub half_spaces: [SVector<f64, 6>; MAX_HALF_SPACES],
    /// Number of valid `half_spaces` entries.
    pub half_space_count: usize,
    /// The lists describe the reachable set exactly (false only when the null space of
    /// the working columns is ≥ 2-D without a positive vector, after multiple failures).
    pub cone_exact: bool,
}

impl Capability {
    /// Every demand is reachable.
    pub fn full(&self) -> bool {
        self.rank == 6 && self.positive_null
    }

    /// `t` satisfies the lost-subspace and half-space conditions to `1e-9 |t|`.
    pub fn contains(&self, t: &SVector<f64, 6>) -> bool {
        let tol = 1e-9 * t.norm();
        self.lost_subspace
            .iter()
            .take(self.lost_subspace_dim)
            .all(|u| u.dot(t).abs() <= tol)
            && self
                .half_spaces
                .iter()
                .take(self.half_space_count)
                .all(|g| g.dot(t) >= -tol)
    }

    fn from_analysis(a: &Analysis, active: &[bool; 8]) -> Self {
        let mut cap = Self {
            rank: a.rank,
            null_dim: a.null_dim,
            positive_null: a.positive(),
            margin: a.margin,
            lost_subspace: a.left_null,
            lost_subspace_dim: a.left_null_dim,
            half_spaces: [SVector::<f64, 6>::zeros(); MAX_HALF_SPACES],
            half_space_count: 0,
            cone_exact: true,
        };
        if cap.positive_null {
            return cap;
        }
        if a.null_dim >= 2 {
            cap.cone_exact = false;
            return cap;
        }
        let n = a.n();
        // Rows ℓ_q of (D^e)^#, as t-space vectors.
        let mut rows = [SVector::<f64, 6>::zeros(); 8];
        for (slot, r) in rows.iter_mut().zip(a.pinv.row_iter()) {
            *slot = r.transpose();
        }
        let push = |g: SVector<f64, 6>, cap: &mut Self| {
            let nrm = g.norm();
            if nrm > 1e-12 && nrm.is_finite() {
                if let Some(slot) = cap.half_spaces.get_mut(cap.half_space_count) {
                    *slot = g / nrm;
                    cap.half_space_count += 1;
                } else {
                    cap.cone_exact = false;
                }
            }
        };
        for ((lq, nq), on) in rows.iter().zip(n.iter()).zip(active.iter()) {
            if !on {
                continue;
            }
            if nq.abs() <= POSITIVE_TOL {
                push(*lq, &mut cap);
            } else if *nq < 0.0 {
                for ((lr, nr), on_r) in rows.iter().zip(n.iter()).zip(active.iter()) {
                    if *on_r && *nr > POSITIVE_TOL {
                        push(lq * *nr - lr * *nq, &mut cap);
                    }
                }
            }
        }
        cap
    }
}

/// The explicit allocator for a layout, a period `T_u^e` and a failed-thruster mask.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExplicitAllocator {
    layout: ThrusterLayout,
    period_s: f64,
    shift: NullShift,
    failed: [bool; 8],
    active: [bool; 8],
    analysis: Analysis,
    capability: Capability,
}

impl ExplicitAllocator {
    /// Allocator for `layout` (already checked: full capability) with PWM period
    /// `period_s = T_u^e > 0` (s), all thrusters working, [`NullShift::AlongPositive`].
    pub fn new(layout: &ThrusterLayout, period_s: f64) -> Result<Self, ParamError> {
        let period_s = positive("period_s", period_s)?;
        let analysis = *layout.analysis();
        let active = [true; 8];
        Ok(Self {
            layout: *layout,
            period_s,
            shift: NullShift::AlongPositive,
            failed: [false; 8],
            active,
            capability: Capability::from_analysis(&analysis, &active),
            analysis,
        })
    }

    /// The same allocator with the null-space rule `shift`.
    pub fn with_null_shift(mut self, shift: NullShift) -> Self {
        self.shift = shift;
        self
    }

    /// Rebuilt allocator for the thrusters with `failed_mask[p] == true` failed off (the
    /// mask is the complete set, not added to the current one). Errors only if the
    /// decomposition of the reduced `D^e` fails; lost capability is not an error — see
    /// [`Self::capability`] and [`AllocationStatus::lost_capability`].
    pub fn with_failed(&self, failed_mask: [bool; 8]) -> Result<ExplicitAllocator, ParamError> {
        let mut active = [true; 8];
        for (a, f) in active.iter_mut().zip(failed_mask.iter()) {
            *a = !f;
        }
        let analysis = analysis::analyse(&self.layout.d_matrix(), &active)?;
        Ok(Self {
            layout: self.layout,
            period_s: self.period_s,
            shift: self.shift,
            failed: failed_mask,
            active,
            capability: Capability::from_analysis(&analysis, &active),
            analysis,
        })
    }

    /// The layout.
    pub fn layout(&self) -> &ThrusterLayout {
        &self.layout
    }

    /// `T_u^e` (s).
    pub fn period_s(&self) -> f64 {
        self.period_s
    }

    /// The null-space rule.
    pub fn null_shift(&self) -> NullShift {
        self.shift
    }

    /// Failed-off thrusters.
    pub fn failed_mask(&self) -> [bool; 8] {
        self.failed
    }

    /// What the working thrusters can do.
    pub fn capability(&self) -> &Capability {
        &self.capability
    }

    /// `D^e` over the working thrusters (failed columns zero).
    pub fn d_matrix(&self) -> SMatrix<f64, 6, 8> {
        self.analysis.d
    }

    /// `(D^e)^#` over the working thrusters (failed rows zero).
    pub fn pseudo_inverse(&self) -> SMatrix<f64, 8, 6> {
        self.analysis.pinv
    }

    /// The null vector `n` used for the shift (unit; zero when there is none).
    pub fn null_vector(&self) -> SVector<f64, 8> {
        self.analysis.n()
    }

    /// The demand `(R^p, M^p)` is reachable by the working thrusters with non-negative
    /// on-times (ignoring the period bound, which scaling handles). Exact when
    /// `capability().cone_exact`; otherwise only the lost-subspace test is applied.
    pub fn reachable(&self, impulse_force_body_ns: &Vec3, impulse_torque_body_nms: &Vec3) -> bool {
        if !(finite::vec3(impulse_force_body_ns) && finite::vec3(impulse_torque_body_nms)) {
            return false;
        }
        let k = impulse_force_body_ns
            .amax()
            .max(impulse_torque_body_nms.amax());
        if k == 0.0 {
            return true;
        }
        let t = self
            .layout
            .demand(&(impulse_force_body_ns / k), &(impulse_torque_body_nms / k));
        self.capability.contains(&t)
    }

    /// On-times for the impulses `R^p` (N·s) and `M^p` (N·m·s about O), body axes, to be
    /// produced over the coming period.
    pub fn allocate(
        &self,
        impulse_force_body_ns: &Vec3,
        impulse_torque_body_nms: &Vec3,
    ) -> Allocation {
        let lost = !self.capability.full();
        let zero = Allocation {
            on_times_s: [0.0; 8],
            scale: 1.0,
            residual_force_ns: Vec3::zeros(),
            residual_torque_nms: Vec3::zeros(),
            propellant_time_s: 0.0,
            status: AllocationStatus {
                lost_capability: lost,
                ..AllocationStatus::default()
            },
        };
        if !(finite::vec3(impulse_force_body_ns) && finite::vec3(impulse_torque_body_nms)) {
            return Allocation {
                status: AllocationStatus {
                    invalid_input: true,
                    ..zero.status
                },
                ..zero
            };
        }
        let k = impulse_force_body_ns
            .amax()
            .max(impulse_torque_body_nms.amax());
        if k == 0.0 {
            return zero;
        }
        // Normalised demand (largest input component = 1): the law is homogeneous.
        let t = self
            .layout
            .demand(&(impulse_force_body_ns / k), &(impulse_torque_body_nms / k));
        let (tau_unit, unreachable) = self.solve_unit(&t);
        let m = tau_unit.max();
        let (tau, scale, scaled) = if !(m > 0.0 && m.is_finite()) {
            (SVector::<f64, 8>::zeros(), 1.0, false)
        } else {
            let fit = self.period_s / m;
            if k > fit {
                (tau_unit * fit, fit / k, true)
            } else {
                (tau_unit * k, 1.0, false)
            }
        };
        let mut on_times = [0.0; 8];
        for ((slot, x), on) in on_times.iter_mut().zip(tau.iter()).zip(self.active.iter()) {
            *slot = if *on && x.is_finite() {
                x.clamp(0.0, self.period_s)
            } else {
                0.0
            };
        }
        let (r, mm) = self.layout.impulses(&on_times);
        let residual_force_ns = impulse_force_body_ns - r;
        let residual_torque_nms = impulse_torque_body_nms - mm;
        if !(finite::vec3(&residual_force_ns) && finite::vec3(&residual_torque_nms)) {
            return Allocation {
                status: AllocationStatus {
                    invalid_input: true,
                    ..zero.status
                },
                ..zero
            };
        }
        Allocation {
            on_times_s: on_times,
            scale,
            residual_force_ns,
            residual_torque_nms,
            propellant_time_s: on_times.iter().sum(),
            status: AllocationStatus {
                scaled,
                unreachable,
                invalid_input: false,
                lost_capability: lost,
            },
        }
    }

    /// The unsaturated law for a normalised demand: `(τ, unreachable)`.
    fn solve_unit(&self, t: &SVector<f64, 6>) -> (SVector<f64, 8>, bool) {
        let tau0 = self.analysis.pinv * t;
        if self.capability.positive_null {
            let line = self.along_positive(&tau0);
            let tau = match self.shift {
                NullShift::AlongPositive => line,
                NullShift::MinPropellant => self.min_propellant(&tau0).unwrap_or(line),
            };
            (self.clip(&tau), false)
        } else {
            self.fallback(&tau0, t)
        }
    }

    /// `max(0, τ)` on the working thrusters, 0 on the failed ones.
    fn clip(&self, tau: &SVector<f64, 8>) -> SVector<f64, 8> {
        let mut out = *tau;
        for (x, on) in out.iter_mut().zip(self.active.iter()) {
            *x = if *on && *x > 0.0 { *x } else { 0.0 };
        }
        out
    }

    /// `τ0 + s n`, `s = max_p (−τ0_p / n_p)` over the working thrusters (`n > 0` there).
    fn along_positive(&self, tau0: &SVector<f64, 8>) -> SVector<f64, 8> {
        let n = self.analysis.n();
        let s = tau0
            .iter()
            .zip(n.iter())
            .zip(self.active.iter())
            .filter(|((_, np), on)| **on && **np > POSITIVE_TOL)
            .map(|((t0, np), _)| -t0 / np)
            .fold(f64::NEG_INFINITY, f64::max);
        if s.is_finite() { tau0 + n * s } else { *tau0 }
    }

    /// Minimum `Σ τ` over `τ0 + N c ≥ 0`, `c ∈ R²`: the best feasible vertex
    /// `τ_p = τ_q = 0` (None when the null space is 1-D or no vertex is feasible).
    fn min_propellant(&self, tau0: &SVector<f64, 8>) -> Option<SVector<f64, 8>> {
        if self.analysis.null_dim < 2 {
            return None;
        }
        let b = &self.analysis.basis;
        let tol = 1e-12 * (1.0 + tau0.amax());
        let mut best: Option<(f64, SVector<f64, 8>)> = None;
        for p in 0..8 {
            for q in (p + 1)..8 {
                let (Some(true), Some(true)) = (self.active.get(p), self.active.get(q)) else {
                    continue;
                };
                let (Some(a00), Some(a01), Some(a10), Some(a11), Some(r0), Some(r1)) = (
                    b.get((p, 0)),
                    b.get((p, 1)),
                    b.get((q, 0)),
                    b.get((q, 1)),
                    tau0.get(p),
                    tau0.get(q),
                ) else {
                    continue;
                };
                let det = a00 * a11 - a01 * a10;
                if det.abs() < 1e-12 {
                    continue;
                }
                let c0 = (-r0 * a11 + r1 * a01) / det;
                let c1 = (-a00 * r1 + a10 * r0) / det;
                let tau = tau0 + b * nalgebra::Vector2::new(c0, c1);
                let feasible = tau
                    .iter()
                    .zip(self.active.iter())
                    .all(|(x, on)| !on || *x >= -tol);
                if !feasible || !tau.iter().all(|x| x.is_finite()) {
                    continue;
                }
                let cost: f64 = tau
                    .iter()
                    .zip(self.active.iter())
                    .filter(|(_, on)| **on)
                    .map(|(x, _)| *x)
                    .sum();
                if best.as_ref().is_none_or(|(c, _)| cost < *c) {
                    best = Some((cost, tau));
                }
            }
        }
        best.map(|(_, tau)| tau)
    }

    /// No strictly positive null vector: the clipped breakpoint with the least residual,
    /// then the least propellant (module docs).
    fn fallback(&self, tau0: &SVector<f64, 8>, t: &SVector<f64, 6>) -> (SVector<f64, 8>, bool) {
        let n = self.analysis.n();
        let d = &self.analysis.d;
        let tol = 1e-20 * t.norm_squared();
        let eval = |s: f64| -> (SVector<f64, 8>, f64, f64) {
            let tau = self.clip(&(tau0 + n * s));
            let res = (d * tau - t).norm_squared();
            (tau, res, tau.sum())
        };
        let mut best = eval(0.0);
        for ((t0, nq), on) in tau0.iter().zip(n.iter()).zip(self.active.iter()) {
            if !on || nq.abs() <= 1e-12 {
                continue;
            }
            let s = -t0 / nq;
            if !s.is_finite() {
                continue;
            }
            let cand = eval(s);
            if cand.1 < best.1 - tol || (cand.1 <= best.1 + tol && cand.2 < best.2) {
                best = cand;
            }
        }
        (best.0, best.1 > tol)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eo() -> ExplicitAllocator {
        ExplicitAllocator::new(&ThrusterLayout::eo_default().unwrap(), 32.0).unwrap()
    }

    #[test]
    fn single_thruster_demand_is_met() {
        let a = eo();
        let l = a.layout();
        let mut tau = [0.0; 8];
        tau[0] = 10.0;
        let (r, m) = l.impulses(&tau);
        let out = a.allocate(&r, &m);
        assert_eq!(out.scale, 1.0);
        assert!(out.residual_force_ns.norm() < 1e-12 && out.residual_torque_nms.norm() < 1e-12);
        // Line rule: thruster 0 at 10 s, the odd-parity four at 2.5 s (Σ = 20 s);
        // the 2-D optimum is thruster 0 alone (Σ = 10 s).
        assert!((out.propellant_time_s - 20.0).abs() < 1e-9, "{out:?}");
        let opt = a.with_null_shift(NullShift::MinPropellant).allocate(&r, &m);
        assert!((opt.propellant_time_s - 10.0).abs() < 1e-9, "{opt:?}");
        assert!((opt.on_times_s[0] - 10.0).abs() < 1e-9);
    }

    #[test]
    fn failed_thruster_loses_its_own_direction() {
        let a = eo();
        let mut mask = [false; 8];
        mask[0] = true;
        let f = a.with_failed(mask).unwrap();
        assert!(!f.capability().full());
        assert_eq!(f.capability().rank, 6);
        assert_eq!(f.capability().half_space_count, 3);
        let mut tau = [0.0; 8];
        tau[0] = 1.0;
        let (r, m) = a.layout().impulses(&tau);
        assert!(!f.reachable(&r, &m));
        assert!(f.reachable(&-r, &-m));
        let out = f.allocate(&r, &m);
        assert!(out.status.unreachable && out.status.lost_capability);
        assert_eq!(out.on_times_s[0], 0.0);
    }

    #[test]
    fn nan_and_huge_inputs() {
        let a = eo();
        let out = a.allocate(&Vec3::new(f64::NAN, 0.0, 0.0), &Vec3::zeros());
        assert!(out.status.invalid_input);
        assert_eq!(out.on_times_s, [0.0; 8]);
        let out = a.allocate(
            &Vec3::new(f64::MAX, -f64::MAX, 1.0),
            &Vec3::new(0.0, f64::MAX, 0.0),
        );
        assert!(out.status.scaled && !out.status.invalid_input);
        assert!(out.on_times_s.iter().all(|t| (0.0..=32.0).contains(t)));
    }
}
