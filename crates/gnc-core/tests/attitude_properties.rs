//! Property tests of the attitude kinematics of SPEC §1.
//!
//! Conventions under test (SPEC §1): `Λ = (λ0, λ)` scalar-first, Hamilton product `∘`,
//! `Λ` is B in I, `Λ̇ = Λ ∘ ω/2` (ω in body axes), `C(Λ) = I3 − 2[λ×] Q^t(λ)`,
//! `Q(λ) = I3 λ0 + [λ×]` maps inertial components to body components (passive),
//! Euler angles 3-1-2 with `C = C_y(φ2) C_x(φ1) C_z(φ3)`, MRP `σ = λ/(1 + λ0)`.
//!
//! Every reference value here is computed independently of `src/`: the Hamilton product,
//! the elementary passive matrices, the axis-angle matrix and the orbital frame are written
//! out by hand below.
// Test code: helper functions (not only #[test] fns) may unwrap, index and panic;
// clippy.toml's allow-*-in-tests covers only the #[test] functions themselves.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]
use gnc_core::attitude::{
    attitude_error, dcm_from_quat, euler312_from_quat, mrp_from_quat, mrp_rate, mrp_shadow,
    mrp_switch, orbital_frame, quat_from_dcm, quat_from_euler312, quat_from_mrp, quat_propagate,
    quat_rate,
};
use gnc_core::{Mat3, Quat, Vec3};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

// ---------------------------------------------------------------------------------------
// Independent helpers
// ---------------------------------------------------------------------------------------

/// Hamilton product written out by hand, scalar-first `[w, x, y, z]`:
/// `a ∘ b = (a0 b0 − a·b, a0 b + b0 a + a × b)`.
fn ham(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    let [a0, a1, a2, a3] = a;
    let [b0, b1, b2, b3] = b;
    [
        a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
        a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
        a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
        a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0,
    ]
}

fn arr(q: &Quat) -> [f64; 4] {
    [q.w, q.i, q.j, q.k]
}

fn conj(q: [f64; 4]) -> [f64; 4] {
    [q[0], -q[1], -q[2], -q[3]]
}

/// Elementary passive rotations `[α]_i` (SPEC §1): components of a fixed vector in a frame
/// turned by `α` about axis i.
fn c_x(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    Mat3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c)
}
fn c_y(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    Mat3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c)
}
fn c_z(a: f64) -> Mat3 {
    let (s, c) = a.sin_cos();
    Mat3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Passive axis-angle matrix (Rodrigues): `C = cos φ I + (1 − cos φ) e eᵗ − sin φ [e×]`.
fn c_axis_angle(e: &Vec3, phi: f64) -> Mat3 {
    let (s, c) = phi.sin_cos();
    let ex = Mat3::new(0.0, -e.z, e.y, e.z, 0.0, -e.x, -e.y, e.x, 0.0);
    Mat3::identity() * c + (e * e.transpose()) * (1.0 - c) - ex * s
}

/// Largest absolute entry difference.
fn mat_diff(a: &Mat3, b: &Mat3) -> f64 {
    (a - b).abs().max()
}

/// `min(|a − b|, |a + b|)`: q and −q are the same rotation.
fn quat_diff_pm(a: &Quat, b: &Quat) -> f64 {
    let d1 = (a.coords - b.coords).abs().max();
    let d2 = (a.coords + b.coords).abs().max();
    d1.min(d2)
}

/// Rotation angle between two unit quaternions (independent of sign): 2 acos|⟨a, b⟩|,
/// computed robustly as 2 atan2(|vec(ã ∘ b)|, |scalar(ã ∘ b)|).
fn angle_between(a: &Quat, b: &Quat) -> f64 {
    let d = ham(conj(arr(a)), arr(b));
    let v = (d[1] * d[1] + d[2] * d[2] + d[3] * d[3]).sqrt();
    2.0 * v.atan2(d[0].abs())
}

/// `α` wrapped into (−π, π].
fn wrap(a: f64) -> f64 {
    let mut x = a % TAU;
    if x > PI {
        x -= TAU;
    }
    if x <= -PI {
        x += TAU;
    }
    x
}

// ---------------------------------------------------------------------------------------
// Strategies
// ---------------------------------------------------------------------------------------

/// One standard normal by Box–Muller from two uniforms.
fn normal() -> impl Strategy<Value = f64> {
    (1e-300..1.0f64, 0.0..1.0f64).prop_map(|(u1, u2)| (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos())
}

/// Uniformly distributed unit quaternion: four normals, normalised (any sign of λ0).
fn unit_quat() -> impl Strategy<Value = Quat> {
    (normal(), normal(), normal(), normal())
        .prop_filter("non-degenerate", |(a, b, c, d)| {
            a * a + b * b + c * c + d * d > 1e-6
        })
        .prop_map(|(a, b, c, d)| Quat::new(a, b, c, d).normalize())
}

/// Uniform unit vector: three normals, normalised.
fn unit_vec() -> impl Strategy<Value = Vec3> {
    (normal(), normal(), normal())
        .prop_filter("non-degenerate", |(a, b, c)| a * a + b * b + c * c > 1e-6)
        .prop_map(|(a, b, c)| Vec3::new(a, b, c).normalize())
}

/// Random body rate: uniform direction, magnitude log-uniform in [1e-9, 2] rad/s (covers
/// the small-angle series branch of the exponential as well as fast spins).
fn rate() -> impl Strategy<Value = Vec3> {
    (unit_vec(), -9.0..0.3f64).prop_map(|(e, lg)| e * 10f64.powf(lg))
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
// Quaternion ↔ DCM
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(1024))]

    /// `C(Λ)` is orthonormal with det 1, and `quat_from_dcm(C(Λ)) = ±Λ` with `λ0 ≥ 0`.
    #[test]
    fn quat_dcm_round_trip(q in unit_quat()) {
        let c = dcm_from_quat(&q);
        prop_assert!(mat_diff(&(c * c.transpose()), &Mat3::identity()) < 1e-14);
        prop_assert!((c.determinant() - 1.0).abs() < 1e-14);
        let back = quat_from_dcm(&c);
        prop_assert!(back.w >= 0.0);
        prop_assert!((back.norm() - 1.0).abs() < 1e-14);
        prop_assert!(quat_diff_pm(&back, &q) < 1e-13, "q = {q:?}, back = {back:?}");
    }

    /// Near-180° rotations (λ0 ≈ 0) exercise the non-trace branches of Shepperd's method.
    #[test]
    fn quat_dcm_round_trip_near_half_turn(e in unit_vec(), w in -1e-4..1e-4f64) {
        let q = Quat::from_parts(w, e * (1.0 - w * w).sqrt());
        let back = quat_from_dcm(&dcm_from_quat(&q));
        prop_assert!(quat_diff_pm(&back, &q) < 1e-13, "q = {q:?}, back = {back:?}");
    }

    /// Composition: `C(a ∘ b) = C(b) C(a)` (so `Λ = Λ_o ∘ Λ^o` gives `C = C(Λ^o) C(Λ_o)`).
    #[test]
    fn dcm_of_product_is_reversed_product(a in unit_quat(), b in unit_quat()) {
        let ab = a * b;
        prop_assert!(mat_diff(&dcm_from_quat(&ab), &(dcm_from_quat(&b) * dcm_from_quat(&a))) < 1e-14);
    }

    /// `C(Λ) v = vec(Λ̃ ∘ (0, v) ∘ Λ)`, Hamilton product written by hand.
    #[test]
    fn dcm_is_conjugation_by_the_quaternion(q in unit_quat(), e in unit_vec(), m in 0.0..1e3f64) {
        let v = e * m;
        let p = ham(ham(conj(arr(&q)), [0.0, v.x, v.y, v.z]), arr(&q));
        let cv = dcm_from_quat(&q) * v;
        let tol = 1e-14 * (1.0 + m);
        prop_assert!(p[0].abs() < tol);
        prop_assert!((cv - Vec3::new(p[1], p[2], p[3])).abs().max() < tol);
    }

    /// The library product is the Hamilton product.
    #[test]
    fn library_product_is_hamilton(a in unit_quat(), b in unit_quat()) {
        let lib = gnc_core::attitude::quat_mul(&a, &b);
        let hand = ham(arr(&a), arr(&b));
        for (x, y) in arr(&lib).iter().zip(hand.iter()) {
            prop_assert!((x - y).abs() < 1e-15);
        }
    }
}

// ---------------------------------------------------------------------------------------
// Euler angles 3-1-2
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(1024))]

    /// `C(quat_from_euler312(φ)) = C_y(φ2) C_x(φ1) C_z(φ3)` (elementary passive matrices by
    /// hand) for any angles.
    #[test]
    fn euler312_is_product_of_elementary_matrices(
        p1 in -PI..PI, p2 in -PI..PI, p3 in -PI..PI
    ) {
        let q = quat_from_euler312(&Vec3::new(p1, p2, p3));
        prop_assert!((q.norm() - 1.0).abs() < 1e-15);
        let expected = c_y(p2) * c_x(p1) * c_z(p3);
        prop_assert!(mat_diff(&dcm_from_quat(&q), &expected) < 1e-14);
    }

    /// quaternion → 3-1-2 → quaternion away from |φ1| = 90°: same DCM, angles in range
    /// φ1 ∈ [−π/2, π/2], φ2, φ3 ∈ (−π, π].
    #[test]
    fn quat_euler312_round_trip(q in unit_quat()) {
        let c = dcm_from_quat(&q);
        // C23 = sin φ1: stay 0.5° away from the singularity.
        prop_assume!(c.m23.abs() < (FRAC_PI_2 - 0.5f64.to_radians()).sin());
        let ang = euler312_from_quat(&q);
        prop_assert!((-FRAC_PI_2..=FRAC_PI_2).contains(&ang.x));
        prop_assert!(ang.y > -PI && ang.y <= PI);
        prop_assert!(ang.z > -PI && ang.z <= PI);
        let c2 = dcm_from_quat(&quat_from_euler312(&ang));
        prop_assert!(mat_diff(&c, &c2) < 1e-12, "angles {ang:?}");
    }

    /// 3-1-2 → quaternion → 3-1-2 returns the angles themselves (φ2, φ3 modulo 2π).
    #[test]
    fn euler312_angles_round_trip(
        p1 in -(FRAC_PI_2 - 1e-2)..(FRAC_PI_2 - 1e-2), p2 in -PI..PI, p3 in -PI..PI
    ) {
        let ang = euler312_from_quat(&quat_from_euler312(&Vec3::new(p1, p2, p3)));
        prop_assert!((ang.x - p1).abs() < 1e-11, "{ang:?}");
        prop_assert!(wrap(ang.y - p2).abs() < 1e-11, "{ang:?}");
        prop_assert!(wrap(ang.z - p3).abs() < 1e-11, "{ang:?}");
    }

    /// At gimbal lock (φ1 = ±90°) the returned angles still give the same attitude.
    #[test]
    fn euler312_gimbal_lock_keeps_attitude(
        up in proptest::bool::ANY, p2 in -PI..PI, p3 in -PI..PI
    ) {
        let p1 = if up { FRAC_PI_2 } else { -FRAC_PI_2 };
        let q = quat_from_euler312(&Vec3::new(p1, p2, p3));
        let ang = euler312_from_quat(&q);
        let c2 = dcm_from_quat(&quat_from_euler312(&ang));
        prop_assert!(mat_diff(&dcm_from_quat(&q), &c2) < 1e-6, "{ang:?}");
    }
}

// ---------------------------------------------------------------------------------------
// Modified Rodrigues parameters
// ---------------------------------------------------------------------------------------

/// Random MRP vector, |σ| log-uniform in [1e-3, 1e3].
fn mrp_any() -> impl Strategy<Value = Vec3> {
    (unit_vec(), -3.0..3.0f64).prop_map(|(e, lg)| e * 10f64.powf(lg))
}

/// One RK4 step of the MRP kinematics `σ̇ = mrp_rate(σ, ω)` (constant ω).
fn mrp_rk4(s: &Vec3, w: &Vec3, h: f64) -> Vec3 {
    let k1 = mrp_rate(s, w);
    let k2 = mrp_rate(&(s + k1 * (0.5 * h)), w);
    let k3 = mrp_rate(&(s + k2 * (0.5 * h)), w);
    let k4 = mrp_rate(&(s + k3 * h), w);
    s + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
}

proptest! {
    #![proptest_config(config(1024))]

    /// `quat_from_mrp(mrp_from_quat(q)) = ±q`, `|σ| ≤ 1`, and σ = e tan(Φ/4) by hand.
    #[test]
    fn mrp_quat_round_trip(q in unit_quat()) {
        let s = mrp_from_quat(&q);
        prop_assert!(s.norm() <= 1.0 + 1e-15);
        let back = quat_from_mrp(&s);
        prop_assert!((back.norm() - 1.0).abs() < 1e-15);
        prop_assert!(quat_diff_pm(&back, &q) < 1e-14);
        // σ = λ/(1 + λ0) of the short-way quaternion, by hand.
        let qs = if q.w < 0.0 { -q } else { q };
        prop_assert!((s - qs.imag() / (1.0 + qs.w)).abs().max() < 1e-15);
    }

    /// The shadow set `−σ/σ²` is the same rotation; `mrp_switch` keeps `|σ| ≤ 1` and the rotation.
    #[test]
    fn mrp_shadow_is_same_rotation(s in mrp_any()) {
        let q = quat_from_mrp(&s);
        let qs = quat_from_mrp(&mrp_shadow(&s));
        // The shadow is the opposite quaternion: −q.
        prop_assert!((qs.coords + q.coords).abs().max() < 1e-14, "{q:?} {qs:?}");
        let sw = mrp_switch(&s);
        prop_assert!(sw.norm() <= 1.0 + 1e-15);
        prop_assert!(quat_diff_pm(&quat_from_mrp(&sw), &q) < 1e-14);
        if s.norm() <= 1.0 {
            prop_assert_eq!(sw, s);
        }
    }

    /// `σ̇ = (1 − σ²) ω/4 + (σ × ω)/2 + σ⟨σ, ω⟩/2` equals the central finite difference of
    /// `mrp_from_quat(quat_propagate(q, ω, ±dt))` (away from |σ| = 1, where the short-way
    /// choice jumps). The step is scaled so that the rotation per step is 1e-4 rad.
    #[test]
    fn mrp_rate_matches_finite_difference(q in unit_quat(), e in unit_vec(), lg in -2.0..0.5f64) {
        let s = mrp_from_quat(&q);
        prop_assume!(s.norm() < 0.9);
        let w = e * 10f64.powf(lg);
        let dt = 1e-4 / w.norm();
        let sp = mrp_from_quat(&quat_propagate(&q, &w, dt));
        let sm = mrp_from_quat(&quat_propagate(&q, &w, -dt));
        let fd = (sp - sm) / (2.0 * dt);
        let an = mrp_rate(&s, &w);
        prop_assert!((fd - an).norm() <= 1e-7 * an.norm(), "fd {fd:?} analytic {an:?}");
    }

    /// `quat_propagate` for constant ω is the closed-form axis-angle rotation
    /// `Λ(t) = Λ0 ∘ (cos(|ω|t/2), ω̂ sin(|ω|t/2))`, `C(Λ(t)) = C_aa(ω̂, |ω|t) C(Λ0)`, unit norm.
    #[test]
    fn quat_propagate_is_axis_angle(q in unit_quat(), w in rate(), t in -50.0..50.0f64) {
        let out = quat_propagate(&q, &w, t);
        prop_assert!((out.norm() - 1.0).abs() < 1e-15);
        let phi = w.norm() * t;
        let e = w / w.norm();
        let (sh, ch) = (0.5 * phi).sin_cos();
        let hand = ham(arr(&q), [ch, e.x * sh, e.y * sh, e.z * sh]);
        for (x, y) in arr(&out).iter().zip(hand.iter()) {
            prop_assert!((x - y).abs() < 1e-13, "{out:?} vs {hand:?}");
        }
        let c_expected = c_axis_angle(&e, phi) * dcm_from_quat(&q);
        prop_assert!(mat_diff(&dcm_from_quat(&out), &c_expected) < 1e-13);
        // Group property: two steps make one.
        let two = quat_propagate(&quat_propagate(&q, &w, 0.3 * t), &w, 0.7 * t);
        prop_assert!((two.coords - out.coords).abs().max() < 1e-13);
    }

    /// `quat_rate = Λ ∘ ω/2` is the derivative of `quat_propagate` at dt → 0 (central difference).
    #[test]
    fn quat_rate_is_derivative_of_propagation(q in unit_quat(), e in unit_vec(), lg in -3.0..0.5f64) {
        let w = e * 10f64.powf(lg);
        let dt = 1e-4 / w.norm();
        let fd = (quat_propagate(&q, &w, dt).coords - quat_propagate(&q, &w, -dt).coords) / (2.0 * dt);
        let an = quat_rate(&q, &w).coords;
        prop_assert!((fd - an).norm() <= 1e-7 * an.norm(), "fd {fd:?} analytic {an:?}");
        // And it is Λ ∘ (0, ω)/2 by hand.
        let hand = ham(arr(&q), [0.0, w.x, w.y, w.z]);
        let an_q = quat_rate(&q, &w);
        for (x, y) in arr(&an_q).iter().zip(hand.iter()) {
            prop_assert!((x - 0.5 * y).abs() < 1e-15);
        }
    }
}

proptest! {
    #![proptest_config(config(256))]

    /// Shadow-set continuity over a full 2π turn: integrate `σ̇ = mrp_rate(σ, ω)` (RK4, 2000
    /// steps), apply `mrp_switch` at each step. Then `|σ| ≤ 1` always, consecutive MRP
    /// vectors are rotations differing by the step angle only (no jump at the switch), the
    /// integrated attitude matches `quat_propagate`, and at least one switch happened.
    #[test]
    fn mrp_shadow_switch_is_continuous_over_full_turn(
        q0 in unit_quat(), e in unit_vec(), wmag in 0.01..1.0f64
    ) {
        let steps = 2000usize;
        let w = e * wmag;
        let dt = TAU / wmag / steps as f64;
        let step_angle = wmag * dt;
        let mut s = mrp_from_quat(&q0);
        let mut switches = 0;
        for k in 1..=steps {
            let prev = s;
            let raw = mrp_rk4(&s, &w, dt);
            s = mrp_switch(&raw);
            if s != raw {
                switches += 1;
            }
            prop_assert!(s.norm() <= 1.0 + 1e-15, "|σ| = {}", s.norm());
            let d = angle_between(&quat_from_mrp(&prev), &quat_from_mrp(&s));
            prop_assert!((d - step_angle).abs() < 1e-9, "step {k}: {d} vs {step_angle}");
            let truth = quat_propagate(&q0, &w, k as f64 * dt);
            prop_assert!(angle_between(&truth, &quat_from_mrp(&s)) < 1e-8);
        }
        prop_assert!(switches >= 1);
        // After the full turn the attitude is back where it started.
        prop_assert!(angle_between(&quat_from_mrp(&s), &q0) < 1e-8);
    }
}

// ---------------------------------------------------------------------------------------
// Attitude error (SPEC §1: E = Λ̃^p ∘ Λ, δφ = 2 e0 e, C_e = C(E), δω = ω − C_e ω^p)
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(1024))]

    /// For `Λ = Λ^p ∘ exp(θ/2)` with small θ, `δφ = 2 e0 e = sin|θ| θ̂ ≈ θ` (error O(|θ|³)).
    #[test]
    fn small_error_angle_is_rotation_vector(
        p in unit_quat(), e in unit_vec(), lg in -9.0..-2.0f64, w in rate(), wp in rate()
    ) {
        let th = 10f64.powf(lg);
        let theta = e * th;
        let d = Quat::new((0.5 * th).cos(), theta.x / th * (0.5 * th).sin(),
                          theta.y / th * (0.5 * th).sin(), theta.z / th * (0.5 * th).sin());
        let err = attitude_error(&(p * d), &w, &p, &wp);
        prop_assert!(err.q_err.w >= 0.0);
        prop_assert!((err.delta_phi_rad - theta).norm() <= th * th * th / 6.0 * 1.01 + 1e-15);
        prop_assert!((err.delta_phi_rad - e * th.sin()).norm() <= 1e-15);
        // Sign of −Λ does not matter (short way).
        let err2 = attitude_error(&(-(p * d)), &w, &p, &wp);
        prop_assert!((err2.delta_phi_rad - err.delta_phi_rad).norm() <= 1e-15);
    }

    /// `Λ = Λ^p` gives `E = (1, 0)`, δφ = 0, `C_e = I`, δω = ω − ω^p.
    #[test]
    fn zero_error_gives_identity(p in unit_quat(), w in rate(), wp in rate()) {
        let err = attitude_error(&p, &w, &p, &wp);
        prop_assert!((err.q_err.w - 1.0).abs() < 1e-15);
        prop_assert!(err.q_err.imag().norm() < 1e-15);
        prop_assert!(err.delta_phi_rad.norm() < 1e-15);
        prop_assert!(mat_diff(&err.c_e, &Mat3::identity()) < 1e-15);
        prop_assert!((err.delta_omega_rad_s - (w - wp)).norm() < 1e-14);
    }

    /// A body following guidance with a fixed offset D (Λ = Λ^p ∘ D) has body rate
    /// `ω = C(D) ω^p`, hence δω = 0; `C_e = C(Λ) C(Λ^p)ᵗ` maps guidance to body axes; and a
    /// body-rate excess δ shows up as δω = δ.
    #[test]
    fn rate_error_zero_when_following_guidance(
        p in unit_quat(), d in unit_quat(), wp in rate(), extra in rate()
    ) {
        let q = p * d;
        let cd = dcm_from_quat(&d);
        let w = cd * wp;
        let err = attitude_error(&q, &w, &p, &wp);
        prop_assert!(err.delta_omega_rad_s.norm() < 1e-14 * (1.0 + wp.norm()));
        let ce = dcm_from_quat(&q) * dcm_from_quat(&p).transpose();
        prop_assert!(mat_diff(&err.c_e, &ce) < 1e-14);
        prop_assert!(quat_diff_pm(&err.q_err, &d) < 1e-14);
        let err2 = attitude_error(&q, &(w + extra), &p, &wp);
        prop_assert!((err2.delta_omega_rad_s - extra).norm() < 1e-14 * (1.0 + wp.norm()));
        // And following guidance in time keeps E constant: propagate both frames.
        let dt = 0.7;
        let p1 = quat_propagate(&p, &wp, dt);
        let q1 = quat_propagate(&q, &w, dt);
        let err1 = attitude_error(&q1, &w, &p1, &wp);
        prop_assert!(quat_diff_pm(&err1.q_err, &err.q_err) < 1e-13);
    }
}

// ---------------------------------------------------------------------------------------
// Orbital frame (o1 = r/|r|, o3 = r×v/|r×v|, o2 = o3 × o1; ω_o = (r a3/|h|, 0, |h|/r²))
// ---------------------------------------------------------------------------------------

const MU: f64 = 3.986_004_418e14;

/// Non-degenerate r, v: |r| ∈ [6.5e6, 4.5e7] m, |v| ∈ [0.5, 11] km/s, angle r–v in [5°, 175°].
fn orbit_state() -> impl Strategy<Value = (Vec3, Vec3)> {
    (unit_vec(), unit_vec(), 6.5e6..4.5e7f64, 500.0..11_000.0f64)
        .prop_filter("r not ∥ v", |(er, ev, _, _)| {
            er.dot(ev).abs() < 5f64.to_radians().cos()
        })
        .prop_map(|(er, ev, r, v)| (er * r, ev * v))
}

/// Two-body + constant extra acceleration, RK4 step for the state (r, v).
fn orbit_rk4(r: &Vec3, v: &Vec3, a_extra: &Vec3, h: f64) -> (Vec3, Vec3) {
    let acc = |r: &Vec3| -r * (MU / r.norm().powi(3)) + a_extra;
    let (k1r, k1v) = (*v, acc(r));
    let (k2r, k2v) = (v + k1v * (0.5 * h), acc(&(r + k1r * (0.5 * h))));
    let (k3r, k3v) = (v + k2v * (0.5 * h), acc(&(r + k2r * (0.5 * h))));
    let (k4r, k4v) = (v + k3v * h, acc(&(r + k3r * h)));
    (
        r + (k1r + k2r * 2.0 + k3r * 2.0 + k4r) * (h / 6.0),
        v + (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0),
    )
}

proptest! {
    #![proptest_config(config(1024))]

    /// Rows of `C(Λ_o)` are o1 = r̂, o2, o3 = (r×v)^; `C(Λ_o) r = (|r|, 0, 0)`; v lies in the
    /// o1–o2 plane with a positive along-track (o2) component; ω_3 = |r×v|/r², ω_1 = 0 for a = 0.
    #[test]
    fn orbital_frame_geometry((r, v) in orbit_state()) {
        let f = orbital_frame(&r, &v, &Vec3::zeros()).expect("non-degenerate r, v");
        prop_assert!((f.q_orb_eci.norm() - 1.0).abs() < 1e-15);
        let c = dcm_from_quat(&f.q_orb_eci);
        let h = r.cross(&v);
        let o1 = r / r.norm();
        let o3 = h / h.norm();
        let o2 = o3.cross(&o1);
        prop_assert!((c.row(0).transpose() - o1).norm() < 1e-14);
        prop_assert!((c.row(1).transpose() - o2).norm() < 1e-14);
        prop_assert!((c.row(2).transpose() - o3).norm() < 1e-14);
        let r_o = c * r;
        prop_assert!((r_o - Vec3::new(r.norm(), 0.0, 0.0)).norm() < 1e-14 * r.norm());
        let v_o = c * v;
        prop_assert!(v_o.z.abs() < 1e-13 * v.norm());
        prop_assert!(v_o.y > 0.0);
        let w3 = h.norm() / r.norm_squared();
        prop_assert!((f.omega_orb_rad_s.z - w3).abs() <= 1e-14 * w3);
        prop_assert_eq!(f.omega_orb_rad_s.x, 0.0);
        prop_assert_eq!(f.omega_orb_rad_s.y, 0.0);
    }

    /// ω_o and ω̇_o are the true motion of O along the trajectory: integrate two-body motion
    /// plus a constant extra acceleration a_x (so a3 ≠ 0), take central differences of Λ_o,
    /// `ω_o = 2 vec(Λ̃_o ∘ Λ̇_o)` in O axes; the ω̇_3 formula is checked for a_x = 0 (Kepler).
    #[test]
    fn orbital_frame_rate_is_frame_motion(
        (r, v) in orbit_state(), ea in unit_vec(), amag in 0.0..0.5f64
    ) {
        // Bound the orbit to stay above 6.4e6 m over ±0.2 s trivially (|v| dt ≪ r).
        let a_x = ea * amag;
        let a_tot = -r * (MU / r.norm().powi(3)) + a_x;
        let f = orbital_frame(&r, &v, &a_tot).expect("non-degenerate");
        let dt = 0.1;
        let n = 10;
        let (mut rp, mut vp) = (r, v);
        let (mut rm, mut vm) = (r, v);
        for _ in 0..n {
            (rp, vp) = orbit_rk4(&rp, &vp, &a_x, dt / n as f64);
            (rm, vm) = orbit_rk4(&rm, &vm, &a_x, -dt / n as f64);
        }
        let zero = Vec3::zeros();
        let qp = orbital_frame(&rp, &vp, &zero).expect("non-degenerate").q_orb_eci;
        let qm = orbital_frame(&rm, &vm, &zero).expect("non-degenerate").q_orb_eci;
        // Align signs with the centre quaternion before differencing.
        let align = |x: Quat| if x.coords.dot(&f.q_orb_eci.coords) < 0.0 { -x } else { x };
        let qdot = (align(qp).coords - align(qm).coords) / (2.0 * dt);
        let qdot = Quat::from(qdot);
        let w_fd = (f.q_orb_eci.conjugate() * qdot).imag() * 2.0;
        let scale = f.omega_orb_rad_s.norm();
        prop_assert!((w_fd - f.omega_orb_rad_s).norm() < 1e-6 * scale,
            "fd {w_fd:?} vs {:?}", f.omega_orb_rad_s);

        // ω̇_3 = −2|h|(r·v)/r⁴ for Keplerian motion: central difference of ω_3.
        let (mut rp, mut vp) = (r, v);
        let (mut rm, mut vm) = (r, v);
        for _ in 0..n {
            (rp, vp) = orbit_rk4(&rp, &vp, &zero, dt / n as f64);
            (rm, vm) = orbit_rk4(&rm, &vm, &zero, -dt / n as f64);
        }
        let w3 = |r: &Vec3, v: &Vec3| r.cross(v).norm() / r.norm_squared();
        let wdot_fd = (w3(&rp, &vp) - w3(&rm, &vm)) / (2.0 * dt);
        let f0 = orbital_frame(&r, &v, &Vec3::zeros()).expect("non-degenerate");
        let wdot = f0.omega_dot_orb_rad_s2.z;
        prop_assert!((wdot_fd - wdot).abs() <= 1e-6 * wdot.abs() + 1e-15,
            "fd {wdot_fd} vs {wdot}");
    }
}

/// Degenerate inputs: r = 0, r ∥ v, v = 0, non-finite → None.
#[test]
fn orbital_frame_degenerate_is_none() {
    let r = Vec3::new(7.0e6, 1.0e5, -2.0e5);
    let z = Vec3::zeros();
    assert!(orbital_frame(&z, &Vec3::new(0.0, 7.5e3, 0.0), &z).is_none());
    assert!(orbital_frame(&r, &(r * 1e-3), &z).is_none());
    assert!(orbital_frame(&r, &(r * -2e-3), &z).is_none());
    assert!(orbital_frame(&r, &z, &z).is_none());
    assert!(orbital_frame(&r, &Vec3::new(f64::NAN, 7.5e3, 0.0), &z).is_none());
    assert!(
        orbital_frame(
            &r,
            &Vec3::new(0.0, 7.5e3, 0.0),
            &Vec3::new(0.0, f64::INFINITY, 0.0)
        )
        .is_none()
    );
}

proptest! {
    #![proptest_config(config(1024))]

    /// Over a wide but physical range (|r| ∈ [1 m, 1e15 m], |v| ∈ [1e-6, 1e8] m/s, any
    /// directions, |a| ≤ 1e3 m/s²) the frame is either refused or fully finite and orthonormal.
    #[test]
    fn orbital_frame_is_none_or_finite_physical_range(
        er in unit_vec(), ev in unit_vec(), ea in unit_vec(),
        lr in 0.0..15.0f64, lv in -6.0..8.0f64, la in -9.0..3.0f64,
    ) {
        let (r, v, a) = (er * 10f64.powf(lr), ev * 10f64.powf(lv), ea * 10f64.powf(la));
        if let Some(f) = orbital_frame(&r, &v, &a) {
            let all_finite = f.q_orb_eci.coords.iter().all(|x| x.is_finite())
                && f.omega_orb_rad_s.iter().all(|x| x.is_finite())
                && f.omega_dot_orb_rad_s2.iter().all(|x| x.is_finite());
            prop_assert!(all_finite, "r = {r:?}, v = {v:?} -> {f:?}");
            let c = dcm_from_quat(&f.q_orb_eci);
            prop_assert!(((c * r).normalize() - Vec3::x()).norm() < 1e-9);
        }
    }

    /// For ANY finite r, v (full f64 range) the frame is either refused or fully finite:
    /// the documented contract ("None when the frame is undefined"; never NaN).
    #[test]
    fn orbital_frame_is_none_or_finite_any_f64(
        r in prop::array::uniform3(prop::num::f64::NORMAL | prop::num::f64::ZERO | prop::num::f64::SUBNORMAL),
        v in prop::array::uniform3(prop::num::f64::NORMAL | prop::num::f64::ZERO | prop::num::f64::SUBNORMAL),
    ) {
        let (r, v) = (Vec3::from(r), Vec3::from(v));
        if let Some(f) = orbital_frame(&r, &v, &Vec3::zeros()) {
            let all_finite = f.q_orb_eci.coords.iter().all(|x| x.is_finite())
                && f.omega_orb_rad_s.iter().all(|x| x.is_finite())
                && f.omega_dot_orb_rad_s2.iter().all(|x| x.is_finite());
            prop_assert!(all_finite, "r = {r:?}, v = {v:?} -> {f:?}");
            prop_assert!((f.q_orb_eci.norm() - 1.0).abs() < 1e-12);
        }
    }
}

/// The minimal case proptest found for the bug above, as a plain test.
#[test]
fn orbital_frame_extreme_finite_input_is_not_nan() {
    let r = Vec3::new(0.0, 6.2e198, 0.0);
    let v = Vec3::new(2.5e-235, 0.0, 0.0);
    if let Some(f) = orbital_frame(&r, &v, &Vec3::zeros()) {
        assert!(f.omega_orb_rad_s.iter().all(|x| x.is_finite()), "{f:?}");
    }
}
