//! Property tests of the thrusters of SPEC §3: layouts, the explicit allocation law, PWM,
//! failed-off thrusters.
//!
//! Everything expected here is written out in this file, never taken from `src/`:
//! - the box layouts: corner signs `(s_x, s_y, s_z)` by index, `ρ_p = (s_x b_x, s_y b_y,
//!   s_z b_z)`, `e_p = (s_x, s_y tan α, −s_z tan β)/ℓ`;
//! - impulses of on-times `τ`: `R = Σ −P^m τ_p e_p`, `M = Σ ρ_p × (−P^m τ_p e_p)`;
//! - `D^e` columns `{−e_p ; −(ρ_p/ρ) × e_p}` and its null vectors `1` and `w = s_x s_y s_z`
//!   (checked to be null here), the singular values `√8 |u_i|, √8 |k_i|` (`u = e_0`,
//!   `k = r_0 × u`);
//! - PWM: window `[t_r + T_zu, t_r + T_zu + τ_s)`, `τ_s = 0` if `v ≤ τ_m` else
//!   `min(v, T_u)`, integrated by sampling;
//! - with thruster `f` failed, the null vector of the other seven is `1 − w_f w` (zero on
//!   the three thrusters of the same parity), so a demand is reachable iff the on-times of
//!   those three, fixed by the demand, are non-negative — computed here with nalgebra's
//!   SVD pseudo-inverse of the hand-written 6×7 matrix.
//!
//! Figures (singular values, null vectors, propellant of the line rule against the 2-D
//! minimum, lost directions after each single failure) are printed: run with
//! `-- --nocapture` to see them.
// Test code: helper functions (not only #[test] fns) may unwrap, index and panic;
// clippy.toml's allow-*-in-tests covers only the #[test] functions themselves.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]
use gnc_core::Vec3;
use gnc_core::thrusters::{
    Allocation, EO_PERIOD_S, EO_THRUST_N, ExplicitAllocator, NullShift, Pwm, RV_PERIOD_S,
    RV_THRUST_N, ThrusterLayout,
};
use nalgebra::{SMatrix, SVector};
use proptest::prelude::*;

// ---------------------------------------------------------------------------------------
// Hand-written geometry
// ---------------------------------------------------------------------------------------

/// Corner signs by thruster index (module docs of `layout.rs`, restated).
const SIGNS: [[f64; 3]; 8] = [
    [1.0, 1.0, 1.0],
    [1.0, -1.0, 1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, 1.0, 1.0],
    [-1.0, -1.0, 1.0],
    [-1.0, -1.0, -1.0],
    [-1.0, 1.0, -1.0],
];

/// Parity `w_p = s_x s_y s_z`.
fn parity(p: usize) -> f64 {
    SIGNS[p][0] * SIGNS[p][1] * SIGNS[p][2]
}

/// A layout written out: points, unit nozzle axes, thrust, period.
#[derive(Clone, Copy, Debug)]
struct Geom {
    pos: [Vec3; 8],
    dir: [Vec3; 8],
    thrust: f64,
    period: f64,
}

fn box_geom(b: [f64; 3], alpha_deg: f64, beta_deg: f64, thrust: f64, period: f64) -> Geom {
    let (ta, tb) = (alpha_deg.to_radians().tan(), beta_deg.to_radians().tan());
    let l = (1.0 + ta * ta + tb * tb).sqrt();
    let mut pos = [Vec3::zeros(); 8];
    let mut dir = [Vec3::zeros(); 8];
    for p in 0..8 {
        let [sx, sy, sz] = SIGNS[p];
        pos[p] = Vec3::new(sx * b[0], sy * b[1], sz * b[2]);
        dir[p] = Vec3::new(sx, sy * ta, -sz * tb) / l;
    }
    Geom {
        pos,
        dir,
        thrust,
        period,
    }
}

fn eo_geom() -> Geom {
    box_geom([1.0, 0.8, 0.7], 20.0, 20.0, 0.083, 32.0)
}

fn rv_geom() -> Geom {
    box_geom([1.2, 1.0, 0.9], 20.0, 30.0, 25.0, 4.0)
}

fn eo() -> ThrusterLayout {
    ThrusterLayout::eo_default().unwrap()
}

fn rv() -> ThrusterLayout {
    let (a, b, x, y, z) = ThrusterLayout::rv_default_params();
    ThrusterLayout::rv_default(a, b, x, y, z).unwrap()
}

/// `(layout, hand geometry)` for EO (`i = 0`) and RV (`i = 1`).
fn case(i: usize) -> (ThrusterLayout, Geom) {
    if i == 0 {
        (eo(), eo_geom())
    } else {
        (rv(), rv_geom())
    }
}

/// `R = Σ −P τ_p e_p`, `M = Σ ρ_p × (−P τ_p e_p)`.
fn impulses(g: &Geom, tau: &[f64; 8]) -> (Vec3, Vec3) {
    let mut r = Vec3::zeros();
    let mut m = Vec3::zeros();
    for ((t, e), rho_p) in tau.iter().zip(g.dir.iter()).zip(g.pos.iter()) {
        let f = -e * (g.thrust * t);
        r += f;
        m += rho_p.cross(&f);
    }
    (r, m)
}

/// `ρ` of the box (all arms equal).
fn rho(g: &Geom) -> f64 {
    g.pos[0].norm()
}

/// `D^e` written out: columns `{−e_p ; −(ρ_p/ρ) × e_p}`.
fn d_hand(g: &Geom) -> SMatrix<f64, 6, 8> {
    let mut d = SMatrix::<f64, 6, 8>::zeros();
    for p in 0..8 {
        let e = g.dir[p];
        let m = -(g.pos[p] / rho(g)).cross(&e);
        for i in 0..3 {
            d[(i, p)] = -e[i];
            d[(i + 3, p)] = m[i];
        }
    }
    d
}

/// Normalised demand `t = {R/P ; M/(P ρ)}`.
fn t_of(g: &Geom, r: &Vec3, m: &Vec3) -> SVector<f64, 6> {
    let f = r / g.thrust;
    let mm = m / (g.thrust * rho(g));
    SVector::<f64, 6>::new(f.x, f.y, f.z, mm.x, mm.y, mm.z)
}

/// Scale of impulses for tolerances: `P T_u (1 + ρ)`.
fn imp_scale(g: &Geom) -> f64 {
    g.thrust * g.period * (1.0 + rho(g))
}

/// Checks the invariants every allocation must satisfy and returns the hand-computed
/// realised impulses.
fn check_bounds(g: &Geom, a: &Allocation, failed: &[bool; 8]) -> (Vec3, Vec3) {
    for (p, (&t, &off)) in a.on_times_s.iter().zip(failed.iter()).enumerate() {
        assert!(
            t.is_finite() && (0.0..=g.period).contains(&t),
            "τ_{p} = {t}"
        );
        if off {
            assert_eq!(t, 0.0, "failed thruster {p} fired");
        }
    }
    assert!(a.scale.is_finite() && (0.0..=1.0).contains(&a.scale));
    assert!(a.residual_force_ns.iter().all(|x| x.is_finite()));
    assert!(a.residual_torque_nms.iter().all(|x| x.is_finite()));
    let sum: f64 = a.on_times_s.iter().sum();
    assert!((a.propellant_time_s - sum).abs() <= 1e-12 * (1.0 + sum));
    impulses(g, &a.on_times_s)
}

fn vec6(v: [f64; 6]) -> (Vec3, Vec3) {
    (Vec3::new(v[0], v[1], v[2]), Vec3::new(v[3], v[4], v[5]))
}

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        // Integration tests have no lib.rs beside them: keep failures in the report only.
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

// ---------------------------------------------------------------------------------------
// Deterministic generator for the bulk statistics
// ---------------------------------------------------------------------------------------

/// SplitMix64 (Steele, Lea, Flood 2014).
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let u1 = self.uniform().max(1e-300);
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

// ---------------------------------------------------------------------------------------
// Layouts
// ---------------------------------------------------------------------------------------

#[test]
fn layouts_match_the_hand_geometry_and_pass_the_check() {
    for (name, i) in [("EO", 0), ("RV", 1)] {
        let (l, g) = case(i);
        assert!(l.equal_arms());
        assert_eq!(l.thrust_n(), g.thrust);
        assert!((l.rho_m() - rho(&g)).abs() < 1e-15);
        for p in 0..8 {
            assert!((l.positions_body_m()[p] - g.pos[p]).norm() < 1e-15);
            assert!((l.nozzle_dirs_body()[p] - g.dir[p]).norm() < 1e-15);
            assert!((g.pos[p].norm() - rho(&g)).abs() < 1e-15);
        }
        let d = d_hand(&g);
        assert!((l.d_matrix() - d).amax() < 1e-15, "{name}: D^e differs");
        // Null vectors written out: 1 and w.
        let ones = SVector::<f64, 8>::repeat(1.0);
        let w = SVector::<f64, 8>::from_fn(|p, _| parity(p));
        assert!((d * ones).amax() < 1e-14 && (d * w).amax() < 1e-14);
        let n = l.null_basis();
        let s8 = 1.0 / 8f64.sqrt();
        assert!((n.column(0) - ones * s8).amax() < 1e-12, "{name}: {n}");
        assert!((n.column(1) - w * s8).amax() < 1e-12, "{name}: {n}");
        assert!((n.transpose() * n - nalgebra::Matrix2::identity()).amax() < 1e-12);
        assert!((l.positive_null_vector() - ones * s8).amax() < 1e-12);
        assert!((l.positivity_margin() - s8).abs() < 1e-12);
        // Singular values √8 |u_i|, √8 |k_i|.
        let u = g.dir[0];
        let k = (g.pos[0] / rho(&g)).cross(&u);
        let mut expect: Vec<f64> = [u.x, u.y, u.z, k.x, k.y, k.z]
            .iter()
            .map(|c| 8f64.sqrt() * c.abs())
            .collect();
        expect.sort_by(|a, b| b.partial_cmp(a).unwrap());
        let sv = l.singular_values();
        for (a, b) in sv.iter().zip(expect.iter()) {
            assert!((a - b).abs() < 1e-12, "{name}: σ {sv} vs {expect:?}");
        }
        println!(
            "{name}: P^m = {} N, ρ = {:.6} m, e_0 = {:.6?}, σ(D^e) = {:.4?} (cond {:.3}), \
             null basis = [1, w]/√8, margin {:.6}",
            l.thrust_n(),
            l.rho_m(),
            [u.x, u.y, u.z],
            sv.as_slice(),
            sv[0] / sv[5],
            l.positivity_margin()
        );
    }
}

#[test]
fn degenerate_layouts_are_rejected_with_a_clear_message() {
    let g = eo_geom();
    // All nozzles parallel: force rows of rank 1, D^e of rank ≤ 4.
    let err = ThrusterLayout::new(&g.pos, &[Vec3::new(1.0, 0.2, 0.1); 8], 1.0).unwrap_err();
    println!("parallel nozzles: {err}");
    assert_eq!(err.field, "nozzle_dirs_body");
    assert!(err.allowed.contains("rank") && err.value < 6.0, "{err}");
    // One nozzle reversed: rank 6 but no strictly positive null vector.
    let mut dir = g.dir;
    dir[0] = -dir[0];
    let err = ThrusterLayout::new(&g.pos, &dir, 1.0).unwrap_err();
    println!("one nozzle reversed: {err}");
    assert!(
        err.allowed.contains("strictly positive null vector"),
        "{err}"
    );
    assert!(err.allowed.contains("negative on-times"), "{err}");
    assert!(err.value <= 0.0);
    // Plain parameter errors.
    let mut bad = g.dir;
    bad[3] = Vec3::zeros();
    assert!(ThrusterLayout::new(&g.pos, &bad, 1.0).is_err());
    bad[3] = Vec3::new(f64::NAN, 0.0, 1.0);
    assert!(ThrusterLayout::new(&g.pos, &bad, 1.0).is_err());
    let mut pos = g.pos;
    pos[5].y = f64::INFINITY;
    assert!(ThrusterLayout::new(&pos, &g.dir, 1.0).is_err());
    assert!(ThrusterLayout::new(&g.pos, &g.dir, 0.0).is_err());
    assert!(ThrusterLayout::new(&g.pos, &g.dir, f64::NAN).is_err());
    assert!(ThrusterLayout::box_symmetric(1.0, 1.0, 1.0, 90.0, 10.0, 1.0).is_err());
    assert!(ThrusterLayout::box_symmetric(1.0, -1.0, 1.0, 20.0, 10.0, 1.0).is_err());
    // α = 0: no y-force and a lost torque axis: rank 5.
    let err = ThrusterLayout::box_symmetric(1.0, 0.8, 0.7, 0.0, 20.0, 1.0).unwrap_err();
    assert!(err.allowed.contains("rank") && err.value == 5.0, "{err}");
    // Non-normalised axes are normalised.
    let mut long = g.dir;
    long[2] *= 7.5;
    let l = ThrusterLayout::new(&g.pos, &long, g.thrust).unwrap();
    assert!((l.nozzle_dirs_body()[2] - g.dir[2]).norm() < 1e-15);
}

#[test]
fn unequal_arms_use_the_largest_and_stay_exact() {
    let mut g = eo_geom();
    g.pos[1] *= 0.9;
    g.pos[6] = Vec3::new(-1.1, -0.7, -0.75);
    let l = ThrusterLayout::new(&g.pos, &g.dir, g.thrust).unwrap();
    assert!(!l.equal_arms());
    let rho_max = g.pos.iter().map(|r| r.norm()).fold(0.0, f64::max);
    assert_eq!(l.rho_m(), rho_max);
    let a = ExplicitAllocator::new(&l, g.period).unwrap();
    let tau = [3.0, 0.0, 1.0, 9.0, 4.0, 2.0, 0.5, 7.0];
    let (r, m) = impulses(&g, &tau);
    let out = a.allocate(&r, &m);
    let (rr, mm) = check_bounds(&g, &out, &[false; 8]);
    assert!(!out.status.scaled);
    assert!(
        (rr - r).norm() < 1e-12 && (mm - m).norm() < 1e-12,
        "{out:?}"
    );
}

// ---------------------------------------------------------------------------------------
// The explicit law on feasible demands
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(256))]

    /// τ* ∈ [0, T/2]^8: both rules realise the demand exactly and never scale (the line
    /// rule's largest on-time is ≤ 2 max τ* for the box layouts); min τ = 0; the 2-D
    /// minimum uses no more than τ*, the line rule no more than twice the 2-D minimum.
    #[test]
    fn feasible_demands_are_realised(
        i in 0usize..2,
        u in prop::array::uniform8(0.0f64..0.5),
    ) {
        let (l, g) = case(i);
        let tau_star = u.map(|x| x * g.period);
        let (r, m) = impulses(&g, &tau_star);
        let tol = 1e-12 * imp_scale(&g);
        let base = ExplicitAllocator::new(&l, g.period).unwrap();
        let mut sums = [0.0; 2];
        for (k, shift) in [NullShift::AlongPositive, NullShift::MinPropellant].into_iter().enumerate() {
            let out = base.with_null_shift(shift).allocate(&r, &m);
            let (rr, mm) = check_bounds(&g, &out, &[false; 8]);
            prop_assert!(!out.status.scaled && out.scale == 1.0);
            prop_assert!(!out.status.unreachable && !out.status.lost_capability);
            prop_assert!((rr - r).norm() <= tol, "{shift:?}: force {} vs {}", rr, r);
            prop_assert!((mm - m).norm() <= tol, "{shift:?}: torque {} vs {}", mm, m);
            prop_assert!((out.residual_force_ns).norm() <= tol);
            prop_assert!((out.residual_torque_nms).norm() <= tol);
            let min = out.on_times_s.iter().copied().fold(f64::INFINITY, f64::min);
            prop_assert!(min <= 1e-12 * g.period, "{shift:?}: min τ = {min}");
            sums[k] = out.propellant_time_s;
        }
        let star: f64 = tau_star.iter().sum();
        prop_assert!(sums[1] <= star + 1e-9 * g.period, "2-D minimum {} > Σ τ* {}", sums[1], star);
        prop_assert!(sums[1] <= sums[0] + 1e-9 * g.period);
        prop_assert!(sums[0] <= 2.0 * sums[1] + 1e-9 * g.period);
    }

    /// τ* ∈ [0, 0.8 T]^8: met exactly unless scaled; when scaled the realised impulse is
    /// `scale ×` the demand (direction kept), the largest on-time is exactly T_u, and the
    /// line rule never needs `scale < 1/1.6`.
    #[test]
    fn feasible_demands_up_to_the_bound(
        i in 0usize..2,
        u in prop::array::uniform8(0.0f64..0.8),
        opt in any::<bool>(),
    ) {
        let (l, g) = case(i);
        let tau_star = u.map(|x| x * g.period);
        let (r, m) = impulses(&g, &tau_star);
        let shift = if opt { NullShift::MinPropellant } else { NullShift::AlongPositive };
        let out = ExplicitAllocator::new(&l, g.period).unwrap().with_null_shift(shift).allocate(&r, &m);
        let (rr, mm) = check_bounds(&g, &out, &[false; 8]);
        let tol = 1e-12 * imp_scale(&g);
        prop_assert!((rr - r * out.scale).norm() <= tol);
        prop_assert!((mm - m * out.scale).norm() <= tol);
        if out.status.scaled {
            let max = out.on_times_s.iter().copied().fold(0.0, f64::max);
            prop_assert!((max - g.period).abs() <= 1e-12 * g.period);
            if !opt {
                prop_assert!(out.scale >= 1.0 / 1.6 - 1e-12, "scale {}", out.scale);
            }
        } else {
            prop_assert_eq!(out.scale, 1.0);
        }
    }

    /// Any demand direction, magnitudes from tiny to far beyond the capability: the
    /// realised impulse is `scale ×` the demand (in force and torque together).
    #[test]
    fn scaling_keeps_the_direction(
        i in 0usize..2,
        dir in prop::array::uniform6(-1.0f64..1.0),
        log_mag in -6.0f64..4.0,
        opt in any::<bool>(),
    ) {
        let (l, g) = case(i);
        let mag = 10f64.powf(log_mag) * g.thrust * g.period;
        let (r, m) = vec6(dir.map(|x| x * mag));
        let m = m * rho(&g);
        let shift = if opt { NullShift::MinPropellant } else { NullShift::AlongPositive };
        let out = ExplicitAllocator::new(&l, g.period).unwrap().with_null_shift(shift).allocate(&r, &m);
        let (rr, mm) = check_bounds(&g, &out, &[false; 8]);
        prop_assert!(!out.status.unreachable);
        let tol = 1e-12 * imp_scale(&g) + 1e-12 * mag;
        prop_assert!((rr - r * out.scale).norm() <= tol, "{} vs {}", rr, r * out.scale);
        prop_assert!((mm - m * out.scale).norm() <= tol * (1.0 + rho(&g)));
        prop_assert_eq!(out.status.scaled, out.scale < 1.0);
        if out.status.scaled {
            let max = out.on_times_s.iter().copied().fold(0.0, f64::max);
            prop_assert!((max - g.period).abs() <= 1e-12 * g.period);
        }
    }

    /// Any f64 input (NaN, ±∞, subnormals, ±f64::MAX, …), full and failed allocators:
    /// `0 ≤ τ ≤ T_u`, finite outputs, non-finite input flagged with zero on-times.
    #[test]
    fn bounds_hold_for_any_input(
        i in 0usize..2,
        v in prop::array::uniform6(prop_oneof![
            any::<f64>(),
            Just(f64::MAX), Just(-f64::MAX), Just(f64::MIN_POSITIVE), Just(5e-324),
            -1e3f64..1e3,
        ]),
        failed in 0usize..9,
        opt in any::<bool>(),
    ) {
        let (l, g) = case(i);
        let mut mask = [false; 8];
        if failed < 8 {
            mask[failed] = true;
        }
        let shift = if opt { NullShift::MinPropellant } else { NullShift::AlongPositive };
        let a = ExplicitAllocator::new(&l, g.period).unwrap().with_null_shift(shift).with_failed(mask).unwrap();
        let (r, m) = vec6(v);
        let out = a.allocate(&r, &m);
        check_bounds(&g, &out, &mask);
        let finite = v.iter().all(|x| x.is_finite());
        prop_assert_eq!(out.status.invalid_input, !finite);
        if !finite {
            prop_assert_eq!(out.on_times_s, [0.0; 8]);
        }
        prop_assert_eq!(out.status.lost_capability, failed < 8);
    }

    /// The line rule gives the minimum-Σ τ member of the line `τ + s·1` with τ ≥ 0
    /// (brute force over s on a fine grid), and the 2-D rule the minimum over the plane
    /// `τ + c1·1 + c2·w` (brute force over a grid of c).
    #[test]
    fn result_is_the_minimum_propellant_member(
        i in 0usize..2,
        dir in prop::array::uniform6(-1.0f64..1.0),
        mag in 0.01f64..0.2,
    ) {
        let (l, g) = case(i);
        let (r, m) = vec6(dir.map(|x| x * mag * g.thrust * g.period));
        let m = m * rho(&g);
        let a = ExplicitAllocator::new(&l, g.period).unwrap();
        let ones = [1.0; 8];
        let w: [f64; 8] = std::array::from_fn(parity);
        let feasible = |t: &[f64; 8]| t.iter().all(|x| *x >= -1e-12 * g.period);
        let total = |t: &[f64; 8]| t.iter().sum::<f64>();
        // Line.
        let line = a.allocate(&r, &m);
        prop_assume!(!line.status.scaled);
        let tau = line.on_times_s;
        let span = g.period;
        let steps = 4000;
        let mut best = f64::INFINITY;
        for k in 0..=steps {
            let s = -span + 2.0 * span * k as f64 / steps as f64;
            let cand: [f64; 8] = std::array::from_fn(|p| tau[p] + s * ones[p]);
            if feasible(&cand) {
                best = best.min(total(&cand));
            }
        }
        prop_assert!(best >= total(&tau) - 1e-9 * g.period, "grid {} < law {}", best, total(&tau));
        // One grid step below is infeasible: min τ = 0 on the line.
        let below: [f64; 8] = std::array::from_fn(|p| tau[p] - 2.0 * span / steps as f64);
        prop_assert!(!feasible(&below));
        // Plane.
        let opt = a.with_null_shift(NullShift::MinPropellant).allocate(&r, &m);
        prop_assume!(!opt.status.scaled);
        let tau = opt.on_times_s;
        let n = 200;
        let mut best = f64::INFINITY;
        for k1 in 0..=n {
            for k2 in 0..=n {
                let c1 = -span + 2.0 * span * k1 as f64 / n as f64;
                let c2 = -span + 2.0 * span * k2 as f64 / n as f64;
                let cand: [f64; 8] = std::array::from_fn(|p| tau[p] + c1 + c2 * w[p]);
                if feasible(&cand) {
                    best = best.min(total(&cand));
                }
            }
        }
        prop_assert!(best >= total(&tau) - 1e-9 * g.period, "grid {} < law {}", best, total(&tau));
        prop_assert!(total(&tau) <= line.propellant_time_s + 1e-9 * g.period);
    }
}

/// Bulk statistics (fixed seed): how often the rules scale feasible demands, and the
/// propellant of the line rule relative to the 2-D minimum.
#[test]
fn line_rule_against_the_two_dimensional_minimum() {
    let samples = if cfg!(debug_assertions) {
        20_000
    } else {
        200_000
    };
    for (name, i) in [("EO", 0), ("RV", 1)] {
        let (l, g) = case(i);
        let line = ExplicitAllocator::new(&l, g.period).unwrap();
        let opt = line.with_null_shift(NullShift::MinPropellant);
        let mut rng = Rng(0x5EED_0000 + i as u64);
        let (mut scaled_line, mut scaled_opt) = (0usize, 0usize);
        let (mut ratio_sum, mut ratio_max) = (0.0, 0.0f64);
        let mut rnd_ratio_sum = 0.0;
        for _ in 0..samples {
            // Feasible demand from τ* ∈ [0, 0.8 T]^8.
            let tau: [f64; 8] = std::array::from_fn(|_| 0.8 * g.period * rng.uniform());
            let (r, m) = impulses(&g, &tau);
            let a = line.allocate(&r, &m);
            let b = opt.allocate(&r, &m);
            scaled_line += usize::from(a.status.scaled);
            scaled_opt += usize::from(b.status.scaled);
            // Random-direction demand, small enough never to scale.
            let d: [f64; 6] = std::array::from_fn(|_| rng.normal());
            let (rr, mm) = vec6(d.map(|x| x * 0.02 * g.thrust * g.period));
            let mm = mm * rho(&g);
            let c = line.allocate(&rr, &mm);
            let e = opt.allocate(&rr, &mm);
            assert!(!c.status.scaled && !e.status.scaled);
            let q = c.propellant_time_s / e.propellant_time_s;
            assert!((1.0 - 1e-12..=2.0 + 1e-12).contains(&q), "ratio {q}");
            ratio_sum += q;
            ratio_max = ratio_max.max(q);
            if !a.status.scaled && !b.status.scaled {
                rnd_ratio_sum += a.propellant_time_s / b.propellant_time_s;
            }
        }
        let nf = samples as f64;
        println!(
            "{name}: τ* ∈ [0, 0.8 T]^8 → scaled: line {:.2} %, 2-D min {:.2} %; \
             random directions: Σ τ line / 2-D min mean {:.4}, max {:.4}; \
             feasible demands: mean {:.4}",
            100.0 * scaled_line as f64 / nf,
            100.0 * scaled_opt as f64 / nf,
            ratio_sum / nf,
            ratio_max,
            rnd_ratio_sum / (nf - scaled_line.max(scaled_opt) as f64)
        );
    }
}

// ---------------------------------------------------------------------------------------
// PWM
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(512))]

    /// Dead zone, saturation, delay, one window inside the delayed period, and the
    /// thrust fraction integrating to τ_s.
    #[test]
    fn pwm_window_properties(
        period in 0.5f64..64.0,
        fm in 0.0f64..0.2,
        fd in 0.0f64..0.9,
        t_r in -1e4f64..1e4,
        fv in -2.0f64..2.0,
    ) {
        let (tm, tz, v) = (fm * period, fd * period, fv * period);
        let pwm = Pwm::new(period, tm, tz).unwrap();
        let expect = if v > tm { v.min(period) } else { 0.0 };
        prop_assert_eq!(pwm.on_time_s(v), expect);
        match pwm.window(t_r, v) {
            None => prop_assert!(v <= tm),
            Some((on, off)) => {
                prop_assert!(v > tm);
                prop_assert_eq!(on, t_r + tz);
                prop_assert!(((off - on) - expect).abs() <= 1e-12 * (1.0 + t_r.abs()));
                prop_assert!(off <= t_r + tz + period + 1e-12 * (1.0 + t_r.abs()));
                prop_assert_eq!(pwm.thrust_fraction(on, t_r, v), 1.0);
                prop_assert_eq!(pwm.thrust_fraction(off, t_r, v), 0.0);
            }
        }
        // Sampled over two periods from t_r (midpoint rule): the pulse integrates to τ_s,
        // and nothing fires before the delay.
        let n = 20_000;
        let h = 2.0 * period / n as f64;
        let mut integral = 0.0;
        for k in 0..n {
            let t = t_r + (k as f64 + 0.5) * h;
            let f = pwm.thrust_fraction(t, t_r, v);
            prop_assert!(f == 0.0 || f == 1.0);
            if t < t_r + tz {
                prop_assert_eq!(f, 0.0);
            }
            integral += f * h;
        }
        prop_assert!((integral - expect).abs() <= 2.0 * h + 1e-9, "{} vs {}", integral, expect);
    }
}

#[test]
fn pwm_edges() {
    let p = Pwm::new(EO_PERIOD_S, 0.5, 1.0).unwrap();
    assert_eq!(p.window(0.0, 0.5), None, "|v| = τ_m is in the dead zone");
    assert!(p.window(0.0, 0.5 + 1e-12).is_some());
    assert_eq!(p.window(0.0, 1e9), Some((1.0, 1.0 + EO_PERIOD_S)));
    assert_eq!(p.window(0.0, -5.0), None, "negative v is off");
    assert_eq!(p.window(f64::NAN, 5.0), None);
    assert_eq!(p.window(0.0, f64::INFINITY), Some((1.0, 1.0 + EO_PERIOD_S)));
    assert_eq!(p.thrust_fraction(f64::NAN, 0.0, 5.0), 0.0);
    let w = p.windows(10.0, &[1.0, 0.0, 40.0, -1.0, 0.4, 2.0, 32.0, f64::NAN]);
    assert_eq!(w[0], Some((11.0, 12.0)));
    assert_eq!(w[1], None);
    assert_eq!(w[2], Some((11.0, 43.0)));
    assert_eq!(w[3], None);
    assert_eq!(w[4], None);
    assert_eq!(w[7], None);
    // Validation.
    assert!(Pwm::new(RV_PERIOD_S, 0.0, 0.0).is_ok());
    assert!(Pwm::new(RV_PERIOD_S, RV_PERIOD_S, 0.0).is_err());
    assert!(Pwm::new(RV_PERIOD_S, 0.1, RV_PERIOD_S).is_err());
    assert!(Pwm::new(RV_PERIOD_S, -0.1, 0.0).is_err());
    assert!(Pwm::new(RV_PERIOD_S, 0.1, -0.1).is_err());
    assert!(Pwm::new(f64::INFINITY, 0.1, 0.0).is_err());
    assert!(Pwm::new(-1.0, 0.0, 0.0).is_err());
}

// ---------------------------------------------------------------------------------------
// Failed-off thrusters
// ---------------------------------------------------------------------------------------

/// Hand-made reachability with thruster `f` failed: the seven-column pseudo-inverse
/// (nalgebra SVD) gives `τ0`; the null vector of the seven is `1 − w_f w`, zero on the
/// three other thrusters of parity `w_f`, whose on-times `τ0_q` the demand therefore fixes.
fn reachable_by_hand(g: &Geom, f: usize, t: &SVector<f64, 6>) -> (bool, [f64; 8]) {
    let d = d_hand(g);
    let cols: Vec<usize> = (0..8).filter(|p| *p != f).collect();
    let d7 = SMatrix::<f64, 6, 7>::from_fn(|i, j| d[(i, cols[j])]);
    let pinv = d7.svd(true, true).pseudo_inverse(1e-12).unwrap();
    let tau0 = pinv * t;
    let n7 = SVector::<f64, 7>::from_fn(|j, _| 1.0 - parity(f) * parity(cols[j]));
    assert!((d7 * n7).amax() < 1e-13, "hand null vector");
    let mut ok = true;
    let mut fixed = [f64::NAN; 8];
    for j in 0..7 {
        if n7[j] == 0.0 {
            fixed[cols[j]] = tau0[j];
            ok &= tau0[j] >= -1e-9 * t.norm();
        }
    }
    (ok, fixed)
}

#[test]
fn single_failures_lose_three_half_spaces() {
    for (name, i) in [("EO", 0), ("RV", 1)] {
        let (l, g) = case(i);
        let base = ExplicitAllocator::new(&l, g.period).unwrap();
        assert!(base.capability().full());
        println!(
            "{name}: single failures (t = {{R/P^m ; M/(P^m ρ)}}; reachable iff g·t ≥ 0 for the three g)"
        );
        for f in 0..8 {
            let mut mask = [false; 8];
            mask[f] = true;
            let a = base.with_failed(mask).unwrap();
            let cap = a.capability();
            assert!(!cap.full() && cap.cone_exact);
            assert_eq!((cap.rank, cap.null_dim, cap.lost_subspace_dim), (6, 1, 0));
            assert!(!cap.positive_null && cap.margin.abs() < 1e-12);
            assert_eq!(cap.half_space_count, 3, "{name} f={f}");
            // Null vector ∝ 1 − w_f w.
            let n = a.null_vector();
            for p in 0..8 {
                let hand = if p == f {
                    0.0
                } else {
                    (1.0 - parity(f) * parity(p)) / 4.0
                };
                assert!((n[p] - hand).abs() < 1e-12, "{name} f={f}: n = {n}");
            }
            // The failed thruster's own force/torque is lost, its opposite is not.
            let mut own = [0.0; 8];
            own[f] = 1.0;
            let (r, m) = impulses(&g, &own);
            assert!(!a.reachable(&r, &m) && a.reachable(&-r, &-m));
            let out = a.allocate(&r, &m);
            assert!(out.status.unreachable && out.on_times_s[f] == 0.0);
            let same: Vec<usize> = (0..8)
                .filter(|p| *p != f && parity(*p) == parity(f))
                .collect();
            let lines: Vec<String> = cap.half_spaces[..3]
                .iter()
                .map(|h| {
                    let s: Vec<String> = h.iter().map(|x| format!("{x:+.3}")).collect();
                    format!("[{}]", s.join(" "))
                })
                .collect();
            println!(
                "  {name} thruster {f} failed: on-times of {same:?} fixed by the demand; \
                 lost: g·t < 0 for g = {}",
                lines.join(", ")
            );
        }
    }
}

proptest! {
    #![proptest_config(config(256))]

    /// With one thruster failed: its on-time is 0, demands made by the other seven
    /// (τ* ∈ [0, T/2]^7) are met exactly, and for random demand directions the
    /// capability description, the unreachable flag and the hand reachability agree
    /// (reachable demands met to round-off).
    #[test]
    fn failed_thruster_reallocation(
        i in 0usize..2,
        f in 0usize..8,
        u in prop::array::uniform8(0.0f64..0.5),
        dir in prop::array::uniform6(-1.0f64..1.0),
        opt in any::<bool>(),
    ) {
        let (l, g) = case(i);
        let mut mask = [false; 8];
        mask[f] = true;
        let shift = if opt { NullShift::MinPropellant } else { NullShift::AlongPositive };
        let a = ExplicitAllocator::new(&l, g.period).unwrap().with_null_shift(shift).with_failed(mask).unwrap();
        prop_assert_eq!(a.failed_mask(), mask);
        let tol = 1e-12 * imp_scale(&g);
        // Demand made by the other seven.
        let mut tau_star = u.map(|x| x * g.period);
        tau_star[f] = 0.0;
        let (r, m) = impulses(&g, &tau_star);
        prop_assert!(a.reachable(&r, &m));
        let out = a.allocate(&r, &m);
        let (rr, mm) = check_bounds(&g, &out, &mask);
        prop_assert!(out.status.lost_capability && !out.status.unreachable);
        if !out.status.scaled {
            prop_assert!((rr - r).norm() <= tol && (mm - m).norm() <= tol, "{:?}", out);
        } else {
            prop_assert!((rr - r * out.scale).norm() <= tol && (mm - m * out.scale).norm() <= tol);
        }
        // Random direction.
        let (r, m) = vec6(dir.map(|x| x * 0.05 * g.thrust * g.period));
        let m = m * rho(&g);
        let t = t_of(&g, &r, &m);
        let (hand, _) = reachable_by_hand(&g, f, &t);
        let out = a.allocate(&r, &m);
        let (rr, mm) = check_bounds(&g, &out, &mask);
        // Hand and capability agree except within round-off of a boundary.
        let margin = a.capability().half_spaces[..3].iter().map(|h| h.dot(&t).abs()).fold(f64::INFINITY, f64::min);
        if margin > 1e-9 * t.norm() {
            prop_assert_eq!(a.reachable(&r, &m), hand);
            prop_assert_eq!(out.status.unreachable, !hand);
        }
        if hand && !out.status.unreachable {
            prop_assert!((rr - r * out.scale).norm() <= tol && (mm - m * out.scale).norm() <= tol);
        }
        if !hand {
            prop_assert!(out.residual_force_ns.norm() + out.residual_torque_nms.norm() > 0.0);
        }
    }
}

#[test]
fn double_failure_and_all_failed() {
    let (l, g) = case(0);
    let base = ExplicitAllocator::new(&l, g.period).unwrap();
    // Thrusters 0 and 6 (opposite corners, opposite parity).
    let mut mask = [false; 8];
    mask[0] = true;
    mask[6] = true;
    let a = base.with_failed(mask).unwrap();
    let cap = a.capability();
    println!(
        "EO thrusters 0 and 6 failed: rank {}, null dim {}, half-spaces {}, exact {}",
        cap.rank, cap.null_dim, cap.half_space_count, cap.cone_exact
    );
    assert_eq!(cap.rank, 6);
    let tau = [0.0, 3.0, 4.0, 1.0, 2.0, 5.0, 0.0, 1.5];
    let (r, m) = impulses(&g, &tau);
    let out = a.allocate(&r, &m);
    let (rr, mm) = check_bounds(&g, &out, &mask);
    assert!(!out.status.unreachable);
    assert!((rr - r).norm() < 1e-12 && (mm - m).norm() < 1e-12);
    // Everything failed: zero on-times, everything lost.
    let none = base.with_failed([true; 8]).unwrap();
    assert_eq!(none.capability().rank, 0);
    assert_eq!(none.capability().lost_subspace_dim, 6);
    let out = none.allocate(&r, &m);
    assert_eq!(out.on_times_s, [0.0; 8]);
    assert!(out.status.unreachable && out.status.lost_capability);
    assert!((out.residual_force_ns - r).norm() < 1e-15);
    // Repairing restores the full allocator.
    let back = none.with_failed([false; 8]).unwrap();
    assert!(back.capability().full());
    assert_eq!(back.d_matrix(), base.d_matrix());
    assert!((back.pseudo_inverse() - base.pseudo_inverse()).amax() < 1e-15);
    // Sanity of the constants.
    assert_eq!((EO_THRUST_N, RV_THRUST_N), (0.083, 25.0));
}
