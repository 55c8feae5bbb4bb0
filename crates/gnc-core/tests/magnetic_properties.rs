//! Property tests of the magnetic unloading law and the dipole PWM of SPEC §4.
//!
//! Conventions under test: torque on the body `M^m = L^m × B` (physical `m × B`; EO prints
//! `−L^m × V`, SPEC §4 Reading); the attitude loop holds the body, so the cluster absorbs
//! the magnetic torque, `ΔH_cluster = +∫ M^m dt`; the law is fed `H_r^a` = the cluster
//! momentum to remove and plans `M_r^p = −H_r^a`.
//!
//! The delivered torque impulse is computed here independently of `src/`: from the PWM
//! windows and the dipole levels sampled with `dipole_at`, `Σ_i (l_i e_i × B)(off_i − on_i)`
//! with `B` held constant over the period; the split `⊥/∥ B` and `κ` are written out by
//! hand below.
// Test code: helper functions (not only #[test] fns) may unwrap, index and panic;
// clippy.toml's allow-*-in-tests covers only the #[test] functions themselves.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]
use gnc_core::Vec3;
use gnc_core::magnetic::{DipolePwm, MagneticUnloading, UnloadingPlan};
use proptest::prelude::*;
use std::f64::consts::TAU;

// ---------------------------------------------------------------------------------------
// Independent helpers
// ---------------------------------------------------------------------------------------

/// Torque impulse delivered by `plan` executed from `t_r`, `B` constant: summed over the
/// windows, each axis at the level `dipole_at` reports inside its window. Also checks that
/// the dipole is off just before each window and at its (open) end.
fn delivered(pwm: &DipolePwm, plan: &UnloadingPlan, b: &Vec3, t_r: f64) -> Vec3 {
    let mut d = Vec3::zeros();
    for (i, w) in pwm.windows(plan, t_r).iter().enumerate() {
        let Some((on, off)) = *w else {
            continue;
        };
        assert!(off > on);
        let mid = 0.5 * (on + off);
        let level = pwm.dipole_at(plan, mid, t_r)[i];
        assert_eq!(pwm.dipole_at(plan, on, t_r)[i], level);
        assert_eq!(pwm.dipole_at(plan, off, t_r)[i], 0.0);
        assert_eq!(
            pwm.dipole_at(plan, on - 1e-6 * (1.0 + on.abs()), t_r)[i],
            0.0
        );
        let mut e = Vec3::zeros();
        e[i] = level;
        d += e.cross(b) * (off - on);
    }
    d
}

/// Part of `a` perpendicular to the unit vector `u`, and parallel to it.
fn split(a: &Vec3, u: &Vec3) -> (Vec3, Vec3) {
    let par = u * a.dot(u);
    (a - par, par)
}

/// Active rotation of `v` by `phi` about the unit axis `a` (Rodrigues).
fn rotate(v: &Vec3, a: &Vec3, phi: f64) -> Vec3 {
    let (s, c) = phi.sin_cos();
    v * c + a.cross(v) * s + a * (a.dot(v) * (1.0 - c))
}

/// A unit vector perpendicular to the unit `a`.
fn perp(a: &Vec3) -> Vec3 {
    let t = if a.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    a.cross(&t).normalize()
}

// ---------------------------------------------------------------------------------------
// Strategies
// ---------------------------------------------------------------------------------------

fn normal() -> impl Strategy<Value = f64> {
    (1e-300..1.0f64, 0.0..1.0f64).prop_map(|(u1, u2)| (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos())
}

fn unit_vec() -> impl Strategy<Value = Vec3> {
    (normal(), normal(), normal())
        .prop_filter("non-degenerate", |(a, b, c)| a * a + b * b + c * c > 1e-6)
        .prop_map(|(a, b, c)| Vec3::new(a, b, c).normalize())
}

/// Cluster momentum to unload: uniform direction, magnitude log-uniform in [1e-4, 5] N·m·s.
fn momentum() -> impl Strategy<Value = Vec3> {
    (unit_vec(), -4.0..0.7f64).prop_map(|(e, lg)| e * 10f64.powf(lg))
}

/// Geomagnetic induction: uniform direction, 20–50 µT.
fn field() -> impl Strategy<Value = Vec3> {
    (unit_vec(), 20e-6..50e-6f64).prop_map(|(e, m)| e * m)
}

/// `(l^m, T_u^m, T_zu^m)`: 1–100 A·m², 1–60 s, delay in [0, 0.99 T_u^m).
fn params() -> impl Strategy<Value = MagneticUnloading> {
    (1.0..100.0f64, 1.0..60.0f64, 0.0..0.99f64)
        .prop_map(|(l, t, f)| MagneticUnloading::new(l, t, f * t).unwrap())
}

/// Start of the period `t_r = r T_u^m`.
fn period_index() -> impl Strategy<Value = u32> {
    0..100_000u32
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
// The law is SPEC §4 and the PWM delivers it
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(2048))]

    /// `M^p = −H^a`, `M^pm = b × (M^p × b)`, `M^pe = b ⟨M^p, b⟩`, `κ = ⟨b, −H/|H|⟩`,
    /// `L^mp = b × M^pm/|B|`, `s_i = Sign l_i`, `τ_i = scale |l_i|/l^m`.
    #[test]
    fn plan_is_the_spec_formulas(u in params(), h in momentum(), b in field()) {
        let p = u.plan(&h, &b);
        prop_assert!(!p.flags.invalid_input);
        let bh = b / b.norm();
        let mp = -h;
        let (perp_part, par_part) = split(&mp, &bh);
        let tol = 1e-12 * mp.norm();
        prop_assert!((p.torque_impulse_nms - mp).norm() == 0.0);
        prop_assert!((p.torque_impulse_mag_nms - perp_part).norm() <= tol);
        prop_assert!((p.torque_impulse_thr_nms - par_part).norm() <= tol);
        prop_assert!((p.torque_impulse_mag_nms + p.torque_impulse_thr_nms - mp).norm() <= tol);
        let kappa = bh.dot(&(-h / h.norm()));
        prop_assert!((p.kappa - kappa).abs() <= 1e-12);
        prop_assert_eq!(p.use_thrusters, kappa.abs() > 0.5);
        let l = bh.cross(&perp_part) / b.norm();
        prop_assert!((p.dipole_impulse_am2s - l).norm() <= 1e-12 * l.norm() + 1e-300);
        let tilde: Vec<f64> = (0..3).map(|i| l[i].abs() / u.dipole_max_am2()).collect();
        let tmax = tilde.iter().copied().fold(0.0, f64::max);
        // Scaled exactly when max τ̃ > T_u^m (the hand value may differ by round-off).
        if tmax > u.period_s() * (1.0 + 1e-12) {
            prop_assert!(p.flags.scaled);
        } else if tmax < u.period_s() * (1.0 - 1e-12) {
            prop_assert!(!p.flags.scaled);
        }
        let scale = if p.flags.scaled { u.period_s() / tmax } else { 1.0 };
        prop_assert!((p.scale - scale).abs() <= 1e-12);
        for i in 0..3 {
            prop_assert!((p.on_times_s[i] - scale * tilde[i]).abs() <= 1e-12 * u.period_s());
            if p.on_times_s[i] > 0.0 {
                prop_assert_eq!(p.signs[i], l[i].signum());
            }
        }
    }

    /// The PWM windows deliver `M^pm` (not scaled, to round-off) or `scale · M^pm` (scaled,
    /// parallel to `M^pm`), `⊥ B`, equal to the plan's `expected_torque_impulse_nms`.
    #[test]
    fn delivered_impulse_is_the_magnetorquer_part(
        u in params(), h in momentum(), b in field(), r in period_index(),
    ) {
        let p = u.plan(&h, &b);
        let t_r = f64::from(r) * u.period_s();
        let d = delivered(&u.pwm(), &p, &b, t_r);
        let mpm = p.torque_impulse_mag_nms;
        // Edges are absolute times: `off − on` carries the round-off of `t_r` (≈ 1 ulp of
        // up to 6e6 s per edge), worth `l^m |B|` per second of window error.
        let edge = 4.0 * f64::EPSILON * (t_r + 2.0 * u.period_s());
        let tol = 1e-9 * h.norm() + 3.0 * u.dipole_max_am2() * b.norm() * edge;
        prop_assert!((d - p.expected_torque_impulse_nms).norm() <= tol);
        prop_assert!(d.dot(&b).abs() <= 1e-9 * d.norm() * b.norm() + 1e-300, "not ⊥ B");
        if p.flags.scaled {
            prop_assert!(p.scale > 0.0 && p.scale < 1.0);
            prop_assert!(d.cross(&mpm).norm() <= (1e-9 * d.norm() + tol) * mpm.norm());
            prop_assert!(d.dot(&mpm) > 0.0);
            prop_assert!((d.norm() - p.scale * mpm.norm()).abs() <= tol);
        } else {
            prop_assert_eq!(p.scale, 1.0);
            prop_assert!((d - mpm).norm() <= tol, "d {d} vs M^pm {mpm}");
        }
    }

    /// `ΔH_cluster = +delivered`, so `|H + ΔH| ≤ |H|` (in particular whenever `|κ| ≤ 1/2`,
    /// when the magnetorquers act alone); with `|κ| > 1/2` the parallel part goes to the
    /// thrusters and magnetorquers + thrusters remove all of `H` when not scaled.
    #[test]
    fn never_increases_the_cluster_momentum(
        u in params(), h in momentum(), b in field(),
    ) {
        let p = u.plan(&h, &b);
        let d = delivered(&u.pwm(), &p, &b, 0.0);
        let after = h + d;
        prop_assert!(after.norm() <= h.norm() * (1.0 + 1e-12), "{} > {}", after.norm(), h.norm());
        // What stays is the parallel part plus the unscaled remainder of the perpendicular one.
        let bh = b / b.norm();
        let (h_perp, h_par) = split(&h, &bh);
        prop_assert!((after - (h_par + h_perp * (1.0 - p.scale))).norm() <= 1e-9 * h.norm());
        if p.kappa.abs() <= 0.5 {
            prop_assert!(!p.use_thrusters);
            prop_assert_eq!(p.thruster_demand_nms(), Vec3::zeros());
        } else {
            prop_assert!(p.use_thrusters);
            let thr = p.thruster_demand_nms();
            prop_assert!((thr + h_par).norm() <= 1e-12 * h.norm());
            let both = h + d + thr;
            prop_assert!(both.norm() <= h.norm() * (1.0 + 1e-12));
            if !p.flags.scaled {
                prop_assert!(both.norm() <= 1e-9 * h.norm());
            }
        }
    }

    /// Hardware bounds: `|l_i(t)| ≤ l^m` at any time, `l_i ∈ {−l^m, 0, l^m}`,
    /// `0 ≤ τ_i ≤ T_u^m`, `s_i ∈ {−1, 0, 1}`, windows start at `t_r + T_zu^m` and end by
    /// `t_r + T_zu^m + T_u^m`, and the dipole is zero outside them.
    #[test]
    fn bounds_hold(
        u in params(), h in momentum(), b in field(), r in period_index(),
        frac in prop::collection::vec(-1.0..2.5f64, 16),
    ) {
        let p = u.plan(&h, &b);
        let pwm = u.pwm();
        let (lm, tu, tz) = (u.dipole_max_am2(), u.period_s(), u.delay_s());
        let t_r = f64::from(r) * tu;
        for i in 0..3 {
            prop_assert!(p.on_times_s[i] >= 0.0 && p.on_times_s[i] <= tu);
            prop_assert!([-1.0, 0.0, 1.0].contains(&p.signs[i]));
        }
        let w = pwm.windows(&p, t_r);
        for wi in w.iter().flatten() {
            prop_assert_eq!(wi.0, t_r + tz);
            prop_assert!(wi.1 <= t_r + tz + tu * (1.0 + 1e-15) + 1e-9);
        }
        for f in frac {
            let t = t_r + f * tu;
            let l = pwm.dipole_at(&p, t, t_r);
            for i in 0..3 {
                prop_assert!([-lm, 0.0, lm].contains(&l[i]));
                let inside = w[i].is_some_and(|(on, off)| t >= on && t < off);
                prop_assert_eq!(l[i] != 0.0, inside);
            }
        }
    }

    /// Unusable inputs give the flagged zero plan: no dipole, no windows.
    #[test]
    fn bad_input_gives_flagged_zero_output(
        u in params(), h in momentum(), b in field(), which in 0..6usize, axis in 0..3usize,
    ) {
        let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
        let (hh, bb) = match which {
            0 => (h, Vec3::zeros()),
            1..=3 => { let mut x = b; x[axis] = bad[which - 1]; (h, x) }
            _ => { let mut x = h; x[axis] = bad[which - 4]; (x, b) }
        };
        let p = u.plan(&hh, &bb);
        prop_assert!(p.flags.invalid_input);
        prop_assert_eq!(p, UnloadingPlan::INVALID);
        prop_assert_eq!(p.on_times_s, [0.0; 3]);
        prop_assert_eq!(p.thruster_demand_nms(), Vec3::zeros());
        prop_assert_eq!(u.pwm().windows(&p, 0.0), [None; 3]);
        prop_assert_eq!(u.pwm().dipole_at(&p, u.delay_s(), 0.0), Vec3::zeros());
        // Zero H is not invalid: zero on-times, finite numbers.
        let z = u.plan(&Vec3::zeros(), &b);
        prop_assert!(!z.flags.invalid_input && !z.use_thrusters);
        prop_assert_eq!(z.on_times_s, [0.0; 3]);
        prop_assert_eq!(z.kappa, 0.0);
    }
}

// ---------------------------------------------------------------------------------------
// Repeated periods with a turning field
// ---------------------------------------------------------------------------------------

/// Runs the law period after period with `B` turning by `delta` per period about `axis`
/// (held constant within each period), magnetorquers only; returns the number of periods to
/// bring `|H|` to `frac |H_0|` (None if not within `max_periods`), checking `|H|` never
/// grows.
fn periods_to_unload(
    u: &MagneticUnloading,
    h0: Vec3,
    b0: Vec3,
    axis: Vec3,
    delta: f64,
    frac: f64,
    max_periods: usize,
) -> Option<usize> {
    let pwm = u.pwm();
    let mut h = h0;
    for k in 0..max_periods {
        if h.norm() <= frac * h0.norm() {
            return Some(k);
        }
        let b = rotate(&b0, &axis, delta * k as f64);
        let t_r = k as f64 * u.period_s();
        let p = u.plan(&h, &b);
        assert!(!p.flags.invalid_input);
        let next = h + delivered(&pwm, &p, &b, t_r);
        assert!(next.norm() <= h.norm() * (1.0 + 1e-12));
        h = next;
    }
    (h.norm() <= frac * h0.norm()).then_some(max_periods)
}

proptest! {
    #![proptest_config(config(64))]

    /// A field sweeping a cone of half-angle ≥ 45° about a generic axis at 0.05–0.3 rad per
    /// period drives `|H|` to 10 % of the start (EO-like l^m = 50 A·m², T_u^m = 32 s).
    /// Once the perpendicular part is gone `H ∥ B` and each period only removes what the
    /// turn of `B` made perpendicular: `|H|` falls by `cos δ'` per period, with `δ'` the
    /// angle between successive `b` (`cos δ' = cos²θ + sin²θ cos δ`), hence the budget:
    /// `ln 0.1 / ln cos δ'` plus the saturated start.
    #[test]
    fn rotating_field_drives_h_to_zero(
        h0 in (unit_vec(), 0.1..3.0f64).prop_map(|(e, m)| e * m),
        axis in unit_vec(), cone_deg in 45.0..90.0f64, phase in 0.0..TAU,
        bmag in 20e-6..50e-6f64, delta in 0.05..0.3f64,
    ) {
        let u = MagneticUnloading::new(50.0, 32.0, 0.25).unwrap();
        let cone = cone_deg.to_radians();
        let side = rotate(&perp(&axis), &axis, phase);
        let b0 = (axis * cone.cos() + side * cone.sin()) * bmag;
        let cos_d = cone.cos().powi(2) + cone.sin().powi(2) * delta.cos();
        let capacity = 50.0 * 32.0 * bmag; // |M^m| per period on one saturated axis
        let budget = (0.1f64.ln() / cos_d.ln()).ceil() as usize
            + (3.0 * h0.norm() / capacity).ceil() as usize + 10;
        let n = periods_to_unload(&u, h0, b0, axis, delta, 0.1, budget);
        prop_assert!(n.is_some(), "not unloaded within {budget} periods");
    }
}

#[test]
fn fixed_field_leaves_exactly_the_parallel_part() {
    let u = MagneticUnloading::new(50.0, 32.0, 0.0).unwrap();
    let b = Vec3::new(1e-5, -2e-5, 3e-5);
    let h0 = Vec3::new(0.05, 0.02, -0.03);
    let bh = b / b.norm();
    let mut h = h0;
    for k in 0..50 {
        let p = u.plan(&h, &b);
        h += delivered(&u.pwm(), &p, &b, k as f64 * 32.0);
    }
    assert!((h - bh * h0.dot(&bh)).norm() < 1e-12);
}

// ---------------------------------------------------------------------------------------
// EO numbers (SPEC §9): H = {2.5, 0.4, 0.8} N·m·s, l^m = 50 A·m², T_u^m = 32 s
// ---------------------------------------------------------------------------------------

/// Simple geomagnetic model for the figure: centred tilted dipole (IGRF-12 epoch 2015:
/// moment 7.72e22 A·m², boreal geomagnetic pole at 80.37°N, 72.62°W), Earth rotating from
/// GMST 241.36° (= Ω − L_Ω of SPEC §8). Returns `B` in inertial axes (T).
fn dipole_field_eci(r_eci: &Vec3, t: f64) -> Vec3 {
    let k = 1e-7 * 7.72e22; // μ0/4π · m
    let (lat, lon) = (80.37f64.to_radians(), (-72.62f64).to_radians());
    let theta = 241.36f64.to_radians() + 7.292_115e-5 * t;
    // Moment points to the geographic south (towards the austral geomagnetic pole).
    let m_ecef = -Vec3::new(lat.cos() * lon.cos(), lat.cos() * lon.sin(), lat.sin());
    let m = rotate(&m_ecef, &Vec3::z(), theta);
    let r = r_eci.norm();
    let rh = r_eci / r;
    (rh * (3.0 * m.dot(&rh)) - m) * (k / (r * r * r))
}

/// Circular SSO of SPEC §8 (600 km, i = 97.8°, Ω = 331.36°), argument of latitude
/// `u = n t` from the ascending node at t = 0. Returns `(o1, o2, o3)` (radial, transverse,
/// normal) and `r` in inertial axes, and the orbital rate `n`.
fn orbit(t: f64) -> ([Vec3; 3], Vec3, f64) {
    let mu: f64 = 3.986_004_418e14;
    let a = 6_378_137.0 + 600e3;
    let n = (mu / (a * a * a)).sqrt();
    let (inc, raan) = (97.8f64.to_radians(), 331.36f64.to_radians());
    let node = rotate(&Vec3::x(), &Vec3::z(), raan);
    let normal = rotate(&rotate(&Vec3::z(), &Vec3::x(), inc), &Vec3::z(), raan);
    let o1 = rotate(&node, &normal, n * t);
    let o3 = normal;
    let o2 = o3.cross(&o1);
    ([o1, o2, o3], o1 * a, n)
}

/// Body axes held fixed in the orbital frame O: body axis i is `o_{perm[i]}` (0-based:
/// o1 radial/zenith, o2 transverse/along-track, o3 orbit normal).
#[derive(Clone, Copy)]
struct Geometry {
    name: &'static str,
    perm: [usize; 3],
}

/// EO's figure 1 is not reproduced; the default takes body x along-track, y along the
/// orbit normal, z radial (zenith) — the geometry in which EO's `|κ| ≤ 1/2` holds.
const ALONG_NORMAL_ZENITH: Geometry = Geometry {
    name: "x = o2 (along-track), y = o3 (normal), z = o1 (zenith)",
    perm: [1, 2, 0],
};
/// Body axes = O axes (x radial, y transverse, z normal), for comparison.
const BODY_IS_O: Geometry = Geometry {
    name: "x = o1 (zenith), y = o2 (along-track), z = o3 (normal)",
    perm: [0, 1, 2],
};

impl Geometry {
    /// Components in body axes of an inertial vector, at time t.
    fn body(&self, o: &[Vec3; 3], v: &Vec3) -> Vec3 {
        Vec3::new(
            o[self.perm[0]].dot(v),
            o[self.perm[1]].dot(v),
            o[self.perm[2]].dot(v),
        )
    }

    /// `B` in body axes (T) at t.
    fn field_body(&self, t: f64) -> Vec3 {
        let (o, r, _) = orbit(t);
        self.body(&o, &dipole_field_eci(&r, t))
    }

    /// Unit body-rate axis (the orbit normal o3) in body axes.
    fn rate_axis(&self) -> Vec3 {
        let (o, _, _) = orbit(0.0);
        self.body(&o, &o[2])
    }
}

struct EoRun {
    periods_to_10pct: Option<usize>,
    kappa_pass: Vec<f64>,
    h_after_pass: f64,
    thruster_periods: usize,
    thruster_impulse_nms: f64,
    scaled_periods: usize,
}

/// Closed-loop momentum only: the body is held in O (rotating at `n` about o3), so in body
/// axes `Ḣ = M^m − ω × H` with `ω = n o3`; `M^m(t) = L^m(t) × B(t)` with the true turning
/// field, integrated exactly between PWM edges (midpoint sub-steps ≤ 0.5 s, the rotation
/// split around the torque kick). Each period plans with `H^a = H(t_r)` and `B` predicted
/// at the middle of the delayed period. With `thrusters`, `M^pe` is applied as an ideal
/// impulse at `t_r` when `|κ| > 1/2`.
fn eo_run(g: Geometry, t_start: f64, thrusters: bool, max_periods: usize) -> EoRun {
    let u = MagneticUnloading::new(50.0, 32.0, 0.25).unwrap();
    let pwm = u.pwm();
    let (tu, tz) = (u.period_s(), u.delay_s());
    let (_, _, n) = orbit(0.0);
    let w_axis = g.rate_axis();
    let h0 = Vec3::new(2.5, 0.4, 0.8);
    let mut h = h0;
    let mut run = EoRun {
        periods_to_10pct: None,
        kappa_pass: Vec::new(),
        h_after_pass: 0.0,
        thruster_periods: 0,
        thruster_impulse_nms: 0.0,
        scaled_periods: 0,
    };
    for k in 0..max_periods {
        if h.norm() <= 0.1 * h0.norm() {
            run.periods_to_10pct = Some(k);
            break;
        }
        let t_r = t_start + k as f64 * tu;
        let p = u.plan(&h, &g.field_body(t_r + tz + 0.5 * tu));
        assert!(!p.flags.invalid_input);
        if t_r < 1000.0 {
            run.kappa_pass.push(p.kappa);
        }
        run.scaled_periods += usize::from(p.flags.scaled);
        if thrusters && p.use_thrusters {
            let thr = p.thruster_demand_nms();
            h += thr;
            run.thruster_periods += 1;
            run.thruster_impulse_nms += thr.norm();
        }
        // Edges of the governed interval [t_r + T_zu, t_r + T_zu + T_u).
        let mut edges = vec![t_r + tz, t_r + tz + tu];
        for (on, off) in pwm.windows(&p, t_r).iter().flatten() {
            edges.push(*on);
            edges.push(*off);
        }
        edges.sort_by(f64::total_cmp);
        for seg in edges.windows(2) {
            let (a, b) = (seg[0], seg[1]);
            if b <= a {
                continue;
            }
            let m = ((b - a) / 0.5).ceil().max(1.0);
            let dt = (b - a) / m;
            for j in 0..m as usize {
                let tm = a + (j as f64 + 0.5) * dt;
                let torque = pwm.dipole_at(&p, tm, t_r).cross(&g.field_body(tm));
                h = rotate(&h, &w_axis, -0.5 * n * dt);
                h += torque * dt;
                h = rotate(&h, &w_axis, -0.5 * n * dt);
            }
        }
        if t_r < 1000.0 && t_r + tu >= 1000.0 {
            run.h_after_pass = h.norm();
        }
    }
    run
}

fn report(g: Geometry) -> (EoRun, EoRun) {
    let (_, _, n) = orbit(0.0);
    let orbit_s = TAU / n;
    let b0 = g.field_body(820.0);
    let mag = eo_run(g, 820.0, false, 20_000);
    let thr = eo_run(g, 820.0, true, 20_000);
    let p_mag = mag
        .periods_to_10pct
        .expect("magnetorquers unload within 20000 periods");
    let p_thr = thr.periods_to_10pct.expect("with thrusters");
    println!("EO geometry: body {}", g.name);
    println!(
        "  |B(820 s)| = {:.1} µT, orbit {:.0} s, B turns {:.2}° in the first period",
        b0.norm() * 1e6,
        orbit_s,
        b0.angle(&g.field_body(852.0)).to_degrees()
    );
    let ks: Vec<String> = mag.kappa_pass.iter().map(|k| format!("{k:.2}")).collect();
    println!(
        "  κ per period during the pass 820–1000 s: [{}]",
        ks.join(", ")
    );
    println!(
        "  |H| at t ≈ 1000 s: {:.3} N·m·s (start {:.3})",
        mag.h_after_pass,
        Vec3::new(2.5, 0.4, 0.8).norm()
    );
    println!(
        "  magnetorquers only: |H| ≤ 10 % after {p_mag} periods = {:.0} s = {:.2} orbits ({} periods scaled)",
        p_mag as f64 * 32.0,
        p_mag as f64 * 32.0 / orbit_s,
        mag.scaled_periods
    );
    println!(
        "  + thrusters when |κ| > 1/2: {p_thr} periods = {:.0} s = {:.2} orbits; thrusters in {} periods, Σ|M^pe| = {:.3} N·m·s",
        p_thr as f64 * 32.0,
        p_thr as f64 * 32.0 / orbit_s,
        thr.thruster_periods,
        thr.thruster_impulse_nms
    );
    (mag, thr)
}

/// EO (SPEC §9) figures: with the body held in the orbital frame from t* = 820 s, how many
/// 32 s periods the magnetorquers need to bring `|H|` from 2.65 N·m·s to 10 %. Printed
/// (`cargo test -p gnc-core --test magnetic_properties eo_ -- --nocapture`).
#[test]
fn eo_unloading_figures() {
    let (mag, thr) = report(ALONG_NORMAL_ZENITH);
    // EO's statement: |κ| ≤ 1/2 throughout the pass (magnetorquers only).
    assert!(mag.kappa_pass.iter().all(|k| k.abs() <= 0.5));
    assert!(mag.h_after_pass < Vec3::new(2.5, 0.4, 0.8).norm());
    assert!(thr.periods_to_10pct <= mag.periods_to_10pct);
    let (mag_o, _) = report(BODY_IS_O);
    assert!(mag_o.periods_to_10pct.is_some());
}
