//! Property tests of the 2-SPE gyrodyne (CMG) cluster of SPEC §2.
//!
//! Everything expected here comes from closed forms written out in this file, never from
//! `src/`:
//! - geometry: `h_p = (cos β_p, sin β_p, 0)` (p = 1, 2), `h_p = (cos β_p, 0, −sin β_p)`
//!   (p = 3, 4), `h = Σ h_p`, columns of `A_h = ∂h/∂β` are `(−sin β_p, cos β_p, 0)` and
//!   `(−sin β_p, 0, −cos β_p)` — every column is a unit vector, so `‖A_h‖₂ ≤ ‖A_h‖_F = 2`;
//!   body torque `M = −Ḣ = −h_g R A_h β̇`;
//! - distribution function `f_ρ = x̃12 − x̃34 + ρ (x̃12 x̃34 − 1)`, `x̃12 = x12/q_y`,
//!   `x̃34 = x34/q_z`, `q_s = (4 − s²)^½` (evaluated here as
//!   `q_y² = x12² + 4 sin²((β1 − β2)/2)`, free of cancellation near `|y| = 2`),
//!   `z = −(z3 + z4)`; its gradient `a_f` by central differences extrapolated to `h → 0`
//!   (Ridders, which also estimates its own error, ~1e-13), and — because 1e-12 checks
//!   need more than any finite difference can guarantee — exactly, by dual numbers
//!   through the same hand-written `f_ρ`; the two are checked against each other;
//! - the x-rate split of the explicit law, derived from `ḟ = −k_f f` (see `u12_hand`);
//! - envelope `|h_y| ≤ 2, |h_z| ≤ 2, |h_x| ≤ q_y + q_z` (each pair's momentum is ≤ 2);
//! - `Qntr(a, x) = a E[x/a + 0.5 Sign x]`, `Sat(b, x)` = clamp;
//! - damped (singularity-robust) inverse bound: `|Aᵗ(AAᵗ + λ²I)⁻¹ r| ≤ |r| max σ/(σ² + λ²)
//!   ≤ |r| min(1/(2λ), 1/σ_min)`; for a 2×2 pair with unit columns `σ1² + σ2² = 2`,
//!   `σ1 σ2 = |det|`, so `σ_min ≥ |det|/√2`; for three unit columns `σ_min ≥ |det|/3`.
//!
//! The bulk-sample tests use a SplitMix64 generator written here (fixed seeds, so a
//! failure is reproducible); the sample counts are ≥ 1e5 in release builds (`--release`:
//! explicit law 2e5, envelope 1e6, inverse kinematics 2e5, degraded law 1e5, actuator 1e5)
//! and scaled down in debug builds to keep `cargo test` quick (1e5, 1e6, 1e5, 2.5e4, 2e4).
//! Figures (near-singular fraction, f_ρ drift, envelope maximum, degraded residuals) are
//! printed: run with `-- --nocapture` to see them.
//!
//! Two tests are `#[ignore]`d as known bugs (precision loss near the envelope's y/z
//! corners, `|h_y| → 2` or `|h_z| → 2`); run them with `-- --ignored`.
// Test code: helper functions (not only #[test] fns) may unwrap, index and panic;
// clippy.toml's allow-*-in-tests covers only the #[test] functions themselves.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]
use gnc_core::attitude::dcm_from_quat;
use gnc_core::cmg::degraded::DegradedLaw;
use gnc_core::cmg::envelope::envelope_ratio;
use gnc_core::cmg::{
    Cluster2Spe, CmgActuator, CmgActuatorParams, Distribution, ExplicitLaw, GimbalRateCommand,
    Gimbals, gimbal_angles_on_surface, in_envelope, jacobian, max_hx_on_envelope, momentum,
};
use gnc_core::fsw::{SensorPacket, TorqueActuator};
use gnc_core::{Mat3, Quat, Vec3};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

// ---------------------------------------------------------------------------------------
// Deterministic generator for the bulk-sample tests
// ---------------------------------------------------------------------------------------

/// SplitMix64 (Steele, Lea, Flood 2014): tiny, full-period, good enough for sampling.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        Self(seed)
    }
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }
    /// Standard normal (Box–Muller).
    fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.unit(); // (0, 1]
        let u2 = self.unit();
        (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos()
    }
    fn vec3_normal(&mut self) -> Vec3 {
        Vec3::new(self.normal(), self.normal(), self.normal())
    }
    fn unit_vec(&mut self) -> Vec3 {
        loop {
            let v = self.vec3_normal();
            if v.norm() > 1e-6 {
                return v.normalize();
            }
        }
    }
    fn unit_quat(&mut self) -> Quat {
        loop {
            let q = Quat::new(self.normal(), self.normal(), self.normal(), self.normal());
            if q.norm() > 1e-6 {
                return q.normalize();
            }
        }
    }
    fn angles(&mut self) -> Gimbals {
        [
            self.range(-PI, PI),
            self.range(-PI, PI),
            self.range(-PI, PI),
            self.range(-PI, PI),
        ]
    }
    /// `10^U(lo, hi)`.
    fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        10f64.powf(self.range(lo, hi))
    }
}

/// Sample count: `release` in optimised builds, `debug` otherwise.
fn samples(release: usize, debug: usize) -> usize {
    if cfg!(debug_assertions) {
        debug
    } else {
        release
    }
}

// ---------------------------------------------------------------------------------------
// Independent closed forms (SPEC §2)
// ---------------------------------------------------------------------------------------

/// `h(β) = Σ h_p`, SPEC §2, written out.
fn h_hand(b: &Gimbals) -> Vec3 {
    Vec3::new(
        b[0].cos() + b[1].cos() + b[2].cos() + b[3].cos(),
        b[0].sin() + b[1].sin(),
        -(b[2].sin() + b[3].sin()),
    )
}

/// Columns of `A_h(β) = [ −y1 −y2 −z3 −z4 ; x1 x2 0 0 ; 0 0 −x3 −x4 ]`.
fn cols_hand(b: &Gimbals) -> [Vec3; 4] {
    [
        Vec3::new(-b[0].sin(), b[0].cos(), 0.0),
        Vec3::new(-b[1].sin(), b[1].cos(), 0.0),
        Vec3::new(-b[2].sin(), 0.0, -b[2].cos()),
        Vec3::new(-b[3].sin(), 0.0, -b[3].cos()),
    ]
}

/// `A_h v` from the hand-written columns.
fn a_times(b: &Gimbals, v: &Gimbals) -> Vec3 {
    let c = cols_hand(b);
    c[0] * v[0] + c[1] * v[1] + c[2] * v[2] + c[3] * v[3]
}

/// `A_h A_hᵗ = Σ c_p c_pᵗ` over the columns in `use_cols`.
fn gram(b: &Gimbals, use_cols: &[usize]) -> Mat3 {
    let c = cols_hand(b);
    use_cols
        .iter()
        .fold(Mat3::zeros(), |g, &p| g + c[p] * c[p].transpose())
}

/// Largest singular value of the columns `use_cols` of `A_h`.
fn sigma_max(b: &Gimbals, use_cols: &[usize]) -> f64 {
    gram(b, use_cols)
        .symmetric_eigenvalues()
        .max()
        .max(0.0)
        .sqrt()
}

/// `|v|₂` of a gimbal vector.
fn norm4(v: &Gimbals) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// The arithmetic `f_ρ` needs, so that one hand-written formula serves both plain `f64`
/// and forward-mode dual numbers (exact derivatives, to rounding).
trait Real:
    Copy
    + std::ops::Add<Output = Self>
    + std::ops::Sub<Output = Self>
    + std::ops::Mul<Output = Self>
    + std::ops::Div<Output = Self>
{
    fn c(x: f64) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn hypot(self, o: Self) -> Self;
}

impl Real for f64 {
    fn c(x: f64) -> Self {
        x
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
    fn hypot(self, o: Self) -> Self {
        f64::hypot(self, o)
    }
}

/// Dual number `v + d ε`, `ε² = 0`.
#[derive(Clone, Copy, Debug)]
struct Dual {
    v: f64,
    d: f64,
}

impl std::ops::Add for Dual {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Dual {
            v: self.v + o.v,
            d: self.d + o.d,
        }
    }
}
impl std::ops::Sub for Dual {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Dual {
            v: self.v - o.v,
            d: self.d - o.d,
        }
    }
}
impl std::ops::Mul for Dual {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Dual {
            v: self.v * o.v,
            d: self.d * o.v + self.v * o.d,
        }
    }
}
impl std::ops::Div for Dual {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        Dual {
            v: self.v / o.v,
            d: (self.d * o.v - self.v * o.d) / (o.v * o.v),
        }
    }
}
impl Real for Dual {
    fn c(x: f64) -> Self {
        Dual { v: x, d: 0.0 }
    }
    fn sin(self) -> Self {
        Dual {
            v: self.v.sin(),
            d: self.d * self.v.cos(),
        }
    }
    fn cos(self) -> Self {
        Dual {
            v: self.v.cos(),
            d: -self.d * self.v.sin(),
        }
    }
    fn hypot(self, o: Self) -> Self {
        let r = self.v.hypot(o.v);
        Dual {
            v: r,
            d: (self.v * self.d + o.v * o.d) / r,
        }
    }
}

/// Pair quantities `(x12, x34, y, z, q_y, q_z, x̃12, x̃34)` of SPEC §2. `q_y` is taken in
/// the cancellation-free form `q_y² = 4 − y² = x12² + 4 sin²((β1 − β2)/2)` (from
/// `x12² + y² = 2 + 2 cos(β1 − β2)`), likewise `q_z² = x34² + 4 sin²((β3 − β4)/2)`.
fn pairs_gen<T: Real>(b: &[T; 4]) -> [T; 8] {
    let two = T::c(2.0);
    let x12 = b[0].cos() + b[1].cos();
    let x34 = b[2].cos() + b[3].cos();
    let y = b[0].sin() + b[1].sin();
    let z = T::c(0.0) - (b[2].sin() + b[3].sin());
    let q_y = x12.hypot(two * ((b[0] - b[1]) / two).sin());
    let q_z = x34.hypot(two * ((b[2] - b[3]) / two).sin());
    [x12, x34, y, z, q_y, q_z, x12 / q_y, x34 / q_z]
}

/// `f_ρ(β) = x̃12 − x̃34 + ρ (x̃12 x̃34 − 1)`.
fn f_gen<T: Real>(b: &[T; 4], rho: f64) -> T {
    let [.., xt12, xt34] = pairs_gen(b);
    xt12 - xt34 + T::c(rho) * (xt12 * xt34 - T::c(1.0))
}

fn pairs_hand(b: &Gimbals) -> [f64; 8] {
    pairs_gen(b)
}

fn f_hand(b: &Gimbals, rho: f64) -> f64 {
    f_gen(b, rho)
}

/// `a_f = ∂f_ρ/∂β` of the hand-written `f_ρ`, exactly (dual numbers).
fn a_f_exact(b: &Gimbals, rho: f64) -> [f64; 4] {
    std::array::from_fn(|p| {
        let bd: [Dual; 4] = std::array::from_fn(|k| Dual {
            v: b[k],
            d: if k == p { 1.0 } else { 0.0 },
        });
        f_gen(&bd, rho).d
    })
}

/// Ridders' extrapolation of central differences (Numerical Recipes `dfridr`):
/// `(f(x + h) − f(x − h))/(2h)` for `h = h0, h0/1.4, …`, Richardson-extrapolated in `h²`;
/// returns the derivative and its error estimate.
fn ridders(f: impl Fn(f64) -> f64, h0: f64) -> (f64, f64) {
    const CON: f64 = 1.4;
    const CON2: f64 = CON * CON;
    const NTAB: usize = 10;
    let mut a = [[0.0f64; NTAB]; NTAB];
    let mut h = h0;
    a[0][0] = (f(h) - f(-h)) / (2.0 * h);
    let (mut ans, mut err) = (a[0][0], f64::INFINITY);
    for i in 1..NTAB {
        h /= CON;
        a[0][i] = (f(h) - f(-h)) / (2.0 * h);
        let mut fac = CON2;
        for j in 1..=i {
            a[j][i] = (a[j - 1][i] * fac - a[j - 1][i - 1]) / (fac - 1.0);
            fac *= CON2;
            let errt = (a[j][i] - a[j - 1][i])
                .abs()
                .max((a[j][i] - a[j - 1][i - 1]).abs());
            if errt <= err {
                err = errt;
                ans = a[j][i];
            }
        }
        if (a[i][i] - a[i - 1][i - 1]).abs() >= 2.0 * err {
            break;
        }
    }
    (ans, err)
}

/// `a_f = ∂f_ρ/∂β` by extrapolated central differences of the hand-written `f_ρ`, with a
/// per-component error estimate: Ridders from three starting steps `h0 = 0.03, 0.015,
/// 0.007` (a large `h0` can sit too far from the Taylor regime), keeping the run with the
/// smallest own error estimate.
fn a_f_fd(b: &Gimbals, rho: f64) -> ([f64; 4], [f64; 4]) {
    let mut g = [0.0; 4];
    let mut e = [0.0; 4];
    for p in 0..4 {
        let best = [0.03, 0.015, 0.007]
            .map(|h0| {
                ridders(
                    |s| {
                        let mut bb = *b;
                        bb[p] += s;
                        f_hand(&bb, rho)
                    },
                    h0,
                )
            })
            .into_iter()
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .unwrap();
        g[p] = best.0;
        e[p] = best.1;
    }
    (g, e)
}

/// The distribution row `a_f·v = −k_f f_ρ` at `β`: returns `|a_f·v + k_f f|/S` with the
/// exact `a_f` of the hand-written `f_ρ`, and that `a_f` after checking it against the
/// extrapolated central differences (to `1e-9 + 10 × their error estimate`). The scale
/// `S = k_f F + |a_f| |v|` uses the size `F = |x̃12| + |x̃34| + ρ (1 + |x̃12 x̃34|)` of the
/// terms that cancel in `f_ρ` (its rounding floor is `~ε F` whatever `|f_ρ|` is).
fn distribution_row_residual(b: &Gimbals, v: &Gimbals, rho: f64, k_f: f64) -> (f64, [f64; 4]) {
    let f = f_hand(b, rho);
    let [.., xt12, xt34] = pairs_hand(b);
    let size_f = xt12.abs() + xt34.abs() + rho * (1.0 + (xt12 * xt34).abs());
    let a_f = a_f_exact(b, rho);
    let (fd, err) = a_f_fd(b, rho);
    for p in 0..4 {
        assert!(
            (fd[p] - a_f[p]).abs() <= 1e-9 * (1.0 + a_f[p].abs()) + 10.0 * err[p],
            "a_f[{p}]: dual {} vs finite differences {} (± {:e}) at β {b:?}",
            a_f[p],
            fd[p],
            err[p]
        );
    }
    let scale = k_f * size_f + dot4(&a_f, &a_f).sqrt() * norm4(v);
    ((dot4(&a_f, v) + k_f * f).abs() / scale, a_f)
}

fn dot4(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// 3×3 determinant `c0 · (c1 × c2)` of three columns.
fn det3(c0: &Vec3, c1: &Vec3, c2: &Vec3) -> f64 {
    c0.dot(&c1.cross(c2))
}

/// 4×4 determinant of the rows `[A_h; a_fᵗ]` by cofactor expansion along the last row.
fn det_system_hand(b: &Gimbals, a_f: &[f64; 4]) -> f64 {
    let c = cols_hand(b);
    let mut d = 0.0;
    for (j, a) in a_f.iter().enumerate() {
        let rest: Vec<Vec3> = (0..4).filter(|&k| k != j).map(|k| c[k]).collect();
        let minor = det3(&rest[0], &rest[1], &rest[2]);
        // Entry (row 3, column j): sign (−1)^(3 + j).
        let sign = if (3 + j) % 2 == 0 { 1.0 } else { -1.0 };
        d += sign * a * minor;
    }
    d
}

/// The x-rate `u12 = ẋ12` the distribution row asks of pair 1-2 (pair 3-4 gets
/// `u34 = m_x − u12`). From `x̃12 = x12/q_y` and `q̇_y = −y ẏ/q_y`:
/// `d x̃12/dt = ẋ12/q_y + x12 y ẏ/q_y³`, likewise `d x̃34/dt = ẋ34/q_z + x34 z ż/q_z³`, with
/// `ẏ = m_y`, `ż = m_z`, `ẋ12 + ẋ34 = m_x`. Then
/// `ḟ = (1 + ρ x̃34) d x̃12/dt + (ρ x̃12 − 1) d x̃34/dt = −k_f f` is linear in `u12`.
fn u12_hand(b: &Gimbals, m: &Vec3, rho: f64, k_f: f64) -> f64 {
    let [x12, x34, y, z, q_y, q_z, xt12, xt34] = pairs_hand(b);
    let f = xt12 - xt34 + rho * (xt12 * xt34 - 1.0);
    let d12 = 1.0 + rho * xt34;
    let d34 = rho * xt12 - 1.0;
    // d12 (u/q_y + x12 y m_y/q_y³) + d34 ((m_x − u)/q_z + x34 z m_z/q_z³) = −k_f f
    let coeff = d12 / q_y - d34 / q_z;
    let rest = d12 * x12 * y * m.y / q_y.powi(3) + d34 * (m.x / q_z + x34 * z * m.z / q_z.powi(3));
    (-k_f * f - rest) / coeff
}

/// Bound on `|v_pair|` for a pair with unit columns, determinant `d`, right-hand side
/// `|r|`: exact solve `|r|/σ_min ≤ √2 |r|/d`; damped (`d < δ`, `λ = λ0 (1 − d/δ)`)
/// `|r| min(1/(2λ), √2/d)`.
fn pair_rate_bound(d: f64, r: f64, delta: f64, lambda0: f64) -> f64 {
    let d = d.abs();
    let exact = if d > 0.0 {
        2f64.sqrt() / d
    } else {
        f64::INFINITY
    };
    if d >= delta {
        r * exact
    } else {
        let lam = lambda0 * (1.0 - d / delta);
        r * exact.min(1.0 / (2.0 * lam))
    }
}

/// Envelope usage by the closed form: `|h_x| / (q_y + q_z)`; `∞` outside `|h_y|, |h_z| ≤ 2`.
fn ratio_hand(h: &Vec3) -> f64 {
    if h.y.abs() > 2.0 || h.z.abs() > 2.0 {
        return f64::INFINITY;
    }
    h.x.abs() / ((4.0 - h.y * h.y).sqrt() + (4.0 - h.z * h.z).sqrt())
}

/// `Qntr(a, x) = a E[x/a + 0.5 Sign x]` (E: truncation toward zero).
fn qntr_hand(a: f64, x: f64) -> f64 {
    let s = if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    };
    a * (x / a + 0.5 * s).trunc()
}

/// A point strictly inside the envelope (`ratio < max_ratio`, `|h_y|, |h_z| < yz_max`),
/// uniform in the box `|h_x| ≤ 4`, `|h_y|, |h_z| ≤ yz_max` by rejection.
fn h_inside(rng: &mut Rng, max_ratio: f64, yz_max: f64) -> Vec3 {
    loop {
        let h = Vec3::new(
            rng.range(-4.0, 4.0),
            rng.range(-yz_max, yz_max),
            rng.range(-yz_max, yz_max),
        );
        if ratio_hand(&h) < max_ratio {
            return h;
        }
    }
}

fn eo_law() -> ExplicitLaw {
    ExplicitLaw::new(Distribution::new(0.5, 0.5).unwrap(), 0.05, 0.05).unwrap()
}

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        // Integration tests have no lib.rs beside them: keep failures in the report only.
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

fn angle() -> impl Strategy<Value = f64> {
    -PI..PI
}

fn gimbals() -> impl Strategy<Value = Gimbals> {
    prop::array::uniform4(angle())
}

/// Uniform unit quaternion from four normals (Box–Muller).
fn unit_quat() -> impl Strategy<Value = Quat> {
    let normal = || {
        (1e-300..1.0f64, 0.0..1.0f64)
            .prop_map(|(u1, u2)| (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos())
    };
    (normal(), normal(), normal(), normal())
        .prop_filter("non-degenerate", |(a, b, c, d)| {
            a * a + b * b + c * c + d * d > 1e-6
        })
        .prop_map(|(a, b, c, d)| Quat::new(a, b, c, d).normalize())
}

// ---------------------------------------------------------------------------------------
// 1. Geometry
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(2048))]

    /// `momentum` and `jacobian` are the SPEC §2 formulas.
    #[test]
    fn momentum_and_jacobian_are_the_spec_formulas(b in gimbals()) {
        let h = momentum(&b);
        prop_assert!((h - h_hand(&b)).amax() <= 1e-15, "h {h} vs {}", h_hand(&b));
        let a = jacobian(&b);
        let c = cols_hand(&b);
        for p in 0..4 {
            for i in 0..3 {
                prop_assert!((a[(i, p)] - c[p][i]).abs() <= 1e-15, "A[{i},{p}]");
            }
        }
    }

    /// Columns of `A_h` are central differences of `h(β)` (step 1e-5: truncation
    /// `h² |h'''|/6 ≤ 2e-11`, rounding `≈ 4 ε/1e-5 ≈ 1e-10`).
    #[test]
    fn jacobian_columns_are_finite_differences_of_momentum(b in gimbals()) {
        let a = jacobian(&b);
        let d = 1e-5;
        for p in 0..4 {
            let (mut bp, mut bm) = (b, b);
            bp[p] += d;
            bm[p] -= d;
            let fd = (h_hand(&bp) - h_hand(&bm)) / (2.0 * d);
            let col = Vec3::new(a[(0, p)], a[(1, p)], a[(2, p)]);
            prop_assert!((col - fd).amax() <= 1e-9, "column {p}: {col} vs {fd}");
        }
    }

    /// `M = −h_g R A_h β̇` is minus the rate of `H = h_g R h(β)` along `β̇`:
    /// `M ≈ −(H(β + εβ̇) − H(β − εβ̇))/(2ε)`, for a random mounting `R`.
    #[test]
    fn cluster_torque_is_minus_momentum_rate(
        b in gimbals(), q in unit_quat(),
        rate in prop::array::uniform4(-1.0..1.0f64), h_g in 1.0..200.0f64,
    ) {
        let r = dcm_from_quat(&q).transpose();
        let c = Cluster2Spe::new(h_g, &r).unwrap();
        prop_assert_eq!(c.h_g_nms(), h_g);
        // H = h_g R h(β) by hand.
        let h_body = r * h_hand(&b) * h_g;
        prop_assert!((c.momentum_body_nms(&b) - h_body).amax() <= 1e-12 * h_g);
        let eps = 1e-6;
        let shift = |s: f64| -> Gimbals { std::array::from_fn(|p| b[p] + s * eps * rate[p]) };
        let fd = -(c.momentum_body_nms(&shift(1.0)) - c.momentum_body_nms(&shift(-1.0)))
            / (2.0 * eps);
        let m = c.torque_body_nm(&b, &rate);
        prop_assert!((m - fd).amax() <= 1e-8 * h_g, "torque {m} vs −dH/dt {fd}");
        // And equals −h_g R A_h β̇ written by hand.
        prop_assert!((m + r * a_times(&b, &rate) * h_g).amax() <= 1e-12 * h_g);
    }

    /// `m = normalised_rate_for_torque(M) = −Rᵗ M/h_g`, and any `v` with `A_h v = m`
    /// (here the minimum-norm `v = A_hᵗ (A_h A_hᵗ)⁻¹ m`, computed by hand) gives back
    /// `torque_body_nm(β, v) = M`.
    #[test]
    fn torque_round_trip_through_normalised_rate(
        b in gimbals(), q in unit_quat(), h_g in 1.0..200.0f64,
        t in prop::array::uniform3(-10.0..10.0f64),
    ) {
        let g = gram(&b, &[0, 1, 2, 3]);
        prop_assume!(g.determinant() > 1e-2);
        let r = dcm_from_quat(&q).transpose();
        let c = Cluster2Spe::new(h_g, &r).unwrap();
        let torque = Vec3::new(t[0], t[1], t[2]);
        let m = c.normalised_rate_for_torque(&torque);
        prop_assert!((m + r.transpose() * torque / h_g).amax() <= 1e-14 * (1.0 + torque.amax()));
        let w = g.try_inverse().unwrap() * m;
        let cols = cols_hand(&b);
        let v: Gimbals = std::array::from_fn(|p| cols[p].dot(&w));
        prop_assert!((a_times(&b, &v) - m).norm() <= 1e-12 * (m.norm() + norm4(&v)));
        let back = c.torque_body_nm(&b, &v);
        prop_assert!((back - torque).norm() <= 1e-11 * (1.0 + torque.norm()),
            "requested {torque}, got {back}");
    }
}

// ---------------------------------------------------------------------------------------
// 2. Explicit law
// ---------------------------------------------------------------------------------------

/// On ≥ 1e5 random states inside the envelope (perturbed off the surface by ±0.05 rad
/// per gimbal so `f_ρ ≠ 0`) and random `m`: whenever the law reports nominal health,
/// `A_h v = m` and `a_f·v = −k_f f_ρ`, with `a_f` from finite differences of the
/// hand-written `f_ρ`; the health figures are the closed forms too.
#[test]
fn explicit_law_solves_the_four_by_four_system() {
    let (rho, k_f, delta, lambda0) = (0.5, 0.5, 0.05, 0.05);
    let law = ExplicitLaw::new(Distribution::new(rho, k_f).unwrap(), delta, lambda0).unwrap();
    let n = samples(200_000, 100_000);
    let mut rng = Rng::new(0x5EED_0002);
    let (mut nominal, mut near) = (0usize, 0usize);
    let (mut worst_a, mut worst_f, mut worst_det) = (0.0f64, 0.0f64, 0.0f64);
    let mut f_max = 0.0f64;
    for _ in 0..n {
        let h = h_inside(&mut rng, 0.95, 1.9);
        let on = gimbal_angles_on_surface(&h, rho).expect("inside the envelope");
        let b: Gimbals = std::array::from_fn(|p| on[p] + rng.range(-0.05, 0.05));
        let m = rng.vec3_normal() * rng.log_uniform(-6.0, 0.0);
        let out = law.solve(&b, &m);
        let hl = out.health;
        let v = out.v_rad_s;
        assert!(!hl.invalid_input, "valid input flagged invalid at {b:?}");
        assert!(v.iter().all(|x| x.is_finite()));
        let d12 = (b[1] - b[0]).sin();
        let d34 = (b[2] - b[3]).sin();
        assert!((hl.det_pair12 - d12).abs() <= 1e-12 && (hl.det_pair34 - d34).abs() <= 1e-12);
        // Flags follow |det| < δ (away from the threshold itself).
        if (d12.abs() - delta).abs() > 1e-9 {
            assert_eq!(
                hl.near_singular_12,
                d12.abs() < delta,
                "flag 12 at det {d12}"
            );
        }
        if (d34.abs() - delta).abs() > 1e-9 {
            assert_eq!(
                hl.near_singular_34,
                d34.abs() < delta,
                "flag 34 at det {d34}"
            );
        }
        let f = f_hand(&b, rho);
        assert!((hl.f_rho - f).abs() <= 1e-12, "f_rho {} vs {f}", hl.f_rho);
        f_max = f_max.max(f.abs());
        if !hl.nominal() {
            near += 1;
            continue;
        }
        nominal += 1;
        let scale = m.norm() + norm4(&v);
        let ra = (a_times(&b, &v) - m).norm() / scale;
        worst_a = worst_a.max(ra);
        assert!(ra <= 1e-12, "A_h v − m: {ra:e} at β {b:?}, m {m}");
        let (rf, a_f) = distribution_row_residual(&b, &v, rho, k_f);
        worst_f = worst_f.max(rf);
        assert!(rf <= 1e-12, "a_f·v + k_f f: {rf:e} at β {b:?}, m {m}");
        // det [A_h; a_fᵗ] (relative agreement to 1e-9).
        let dh = det_system_hand(&b, &a_f);
        let rd = (hl.det_system - dh).abs() / (dh.abs() + 1e-12);
        worst_det = worst_det.max(rd);
        assert!(rd <= 1e-9, "det_system {} vs {dh}", hl.det_system);
    }
    println!(
        "explicit law: {n} states, {nominal} nominal, {near} near-singular ({:.4} %), \
         max |f_rho| sampled {f_max:.3}; worst |A_h v − m|/(|m|+|v|) = {worst_a:.2e}, \
         worst |a_f·v + k_f f|/(k_f F + |a_f||v|) = {worst_f:.2e}, worst det_system rel = \
         {worst_det:.2e}",
        100.0 * near as f64 / n as f64
    );
    assert!(
        nominal > n * 9 / 10,
        "too few nominal states: {nominal}/{n}"
    );
}

proptest! {
    #![proptest_config(config(2048))]

    /// Same properties with random parameters `ρ, k_f, δ, λ0`.
    #[test]
    fn explicit_law_random_parameters(
        rho in 0.05..0.95f64, k_f in 0.0..3.0f64, delta in 0.005..0.3f64, lambda0 in 1e-3..0.5f64,
        seed in any::<u64>(),
    ) {
        let mut rng = Rng::new(seed);
        let law = ExplicitLaw::new(Distribution::new(rho, k_f).unwrap(), delta, lambda0).unwrap();
        let h = h_inside(&mut rng, 0.95, 1.9);
        let on = gimbal_angles_on_surface(&h, rho).unwrap();
        // On the surface f_ρ = 0 to rounding.
        prop_assert!(f_hand(&on, rho).abs() <= 1e-12);
        let b: Gimbals = std::array::from_fn(|p| on[p] + rng.range(-0.05, 0.05));
        let m = rng.vec3_normal() * rng.log_uniform(-6.0, 0.0);
        let out = law.solve(&b, &m);
        prop_assume!(out.health.nominal());
        let v = out.v_rad_s;
        prop_assert!((a_times(&b, &v) - m).norm() <= 1e-12 * (m.norm() + norm4(&v)));
        let (rf, _) = distribution_row_residual(&b, &v, rho, k_f);
        prop_assert!(rf <= 1e-12, "row residual {rf:e}");
    }

    /// Near-singular pairs (`β2 = β1 + ε`, `β3 = β4 + π + ε`, exact collinear/anti-collinear
    /// included): no panic, finite rates, the right flag, and each pair's rates bounded by
    /// the damped-inverse bound `|r| min(1/(2λ), √2/|det|)` with `r = (u12, m_y)` or
    /// `(m_x − u12, m_z)` computed by hand.
    #[test]
    fn explicit_law_near_singular_is_bounded_and_flagged(
        b1 in angle(), b4 in angle(), other in prop::array::uniform2(angle()),
        e12 in prop_oneof![Just(0.0), -0.06..0.06f64],
        e34 in prop_oneof![Just(0.0), -0.06..0.06f64],
        which in 0..3usize,
        m in prop::array::uniform3(-1.0..1.0f64), lm in -6.0..0.0f64,
    ) {
        let (rho, k_f, delta, lambda0) = (0.5, 0.5, 0.05, 0.05);
        let law = eo_law();
        // which = 0: pair 1-2 collinear-ish; 1: pair 1-2 anti-collinear-ish;
        // 2: pair 3-4 anti-collinear-ish (β3 = β4 + π + ε); the other pair random.
        let b: Gimbals = match which {
            0 => [b1, b1 + e12, other[0], other[1]],
            1 => [b1, b1 + PI + e12, other[0], other[1]],
            _ => [other[0], other[1], b4 + PI + e34, b4],
        };
        let m = Vec3::new(m[0], m[1], m[2]) * 10f64.powf(lm);
        let [.., q_y, q_z, _, _] = pairs_hand(&b);
        prop_assume!(q_y > 1e-3 && q_z > 1e-3);
        let out = law.solve(&b, &m);
        let v = out.v_rad_s;
        let hl = out.health;
        prop_assert!(!hl.invalid_input);
        prop_assert!(v.iter().all(|x| x.is_finite()), "{v:?}");
        let d12 = (b[1] - b[0]).sin();
        let d34 = (b[2] - b[3]).sin();
        if (d12.abs() - delta).abs() > 1e-9 {
            prop_assert_eq!(hl.near_singular_12, d12.abs() < delta);
        }
        if (d34.abs() - delta).abs() > 1e-9 {
            prop_assert_eq!(hl.near_singular_34, d34.abs() < delta);
        }
        if which < 2 && e12.abs() < 0.9 * delta {
            prop_assert!(hl.near_singular_12 && !hl.nominal());
        }
        if which == 2 && e34.abs() < 0.9 * delta {
            prop_assert!(hl.near_singular_34 && !hl.nominal());
        }
        let u12 = u12_hand(&b, &m, rho, k_f);
        let u34 = m.x - u12;
        let r12 = u12.hypot(m.y);
        let r34 = u34.hypot(m.z);
        let n12 = v[0].hypot(v[1]);
        let n34 = v[2].hypot(v[3]);
        let slack = 1.0 + 1e-9;
        let bound12 = pair_rate_bound(d12, r12, delta, lambda0) * slack + 1e-300;
        let bound34 = pair_rate_bound(d34, r34, delta, lambda0) * slack + 1e-300;
        prop_assert!(n12 <= bound12, "pair 12: |v| {n12:e} > bound {bound12:e} (det {d12:e})");
        prop_assert!(n34 <= bound34, "pair 34: |v| {n34:e} > bound {bound34:e} (det {d34:e})");
    }

    /// NaN or ±∞ anywhere in `β` or `m`: zero rates, `invalid_input`, not nominal.
    #[test]
    fn explicit_law_invalid_input_gives_zero_flagged(
        b in gimbals(), m in prop::array::uniform3(-1.0..1.0f64),
        slot in 0..7usize,
        bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)],
    ) {
        let mut b = b;
        let mut m = Vec3::new(m[0], m[1], m[2]);
        if slot < 4 { b[slot] = bad } else { m[slot - 4] = bad }
        let out = eo_law().solve(&b, &m);
        prop_assert!(out.health.invalid_input && !out.health.nominal());
        prop_assert_eq!(out.v_rad_s, [0.0; 4]);
    }
}

/// Exact singular states named in the brief, and the saturated corner `|y| = 2`.
#[test]
fn explicit_law_exact_singular_states() {
    let law = eo_law();
    let m = Vec3::new(0.01, -0.02, 0.03);
    // β1 = β2 (pair 1-2 collinear), β3 = β4 + π (pair 3-4 anti-collinear), both at once.
    for (b, s12, s34) in [
        ([0.3, 0.3, -0.4, 1.9], true, false),
        ([0.3, 2.0, 1.0 + PI, 1.0], false, true),
        ([0.3, 0.3, 1.0 + PI, 1.0], true, true),
        ([0.7, 0.7 + PI, -0.4, 1.9], true, false),
        ([0.0, 0.0, 0.0, 0.0], true, true),
    ] {
        let out = law.solve(&b, &m);
        assert!(out.v_rad_s.iter().all(|x| x.is_finite()), "{b:?}");
        assert_eq!(out.health.near_singular_12, s12, "{b:?}");
        assert_eq!(out.health.near_singular_34, s34, "{b:?}");
        assert!(!out.health.invalid_input);
        // |v_pair| ≤ |r_pair|/(2 λ0) at det = 0.
        let u12 = u12_hand(&b, &m, 0.5, 0.5);
        if s12 {
            assert!(out.v_rad_s[0].hypot(out.v_rad_s[1]) <= u12.hypot(m.y) / 0.1 * (1.0 + 1e-9));
        }
        if s34 {
            let u34 = m.x - u12;
            assert!(out.v_rad_s[2].hypot(out.v_rad_s[3]) <= u34.hypot(m.z) / 0.1 * (1.0 + 1e-9));
        }
    }
    // Pair 1-2 at its y-saturation corner β1 = β2 = π/2 (q_y = 0): finite, flagged. (The
    // rates are not uniformly bounded there: the distribution row's x12 y m_y/q_y³ term
    // grows like 1/ε, |v| ≈ 250 rad/s at ε = 1e-4 for this |m| ≈ 0.04 — inherent to f_ρ,
    // whose x̃12 jumps from −1 to 1 across the corner; the command saturates it.)
    for eps in [0.0, 1e-12, 1e-8, 1e-4] {
        let b = [FRAC_PI_2 - eps, FRAC_PI_2 - eps, -0.4, 1.9];
        let out = law.solve(&b, &m);
        assert!(
            out.v_rad_s.iter().all(|x| x.is_finite()),
            "{b:?}: {:?}",
            out.v_rad_s
        );
        assert!(out.health.near_singular_12 || out.health.invalid_input);
        assert!(!out.health.nominal());
    }
}

proptest! {
    #![proptest_config(config(2048))]

    /// The damped pair inverse takes over continuously at `|det| = δ` (`λ = λ0 (1 − |det|/δ)`
    /// vanishes there): rates just inside and just outside the threshold agree.
    #[test]
    fn explicit_law_is_continuous_at_the_singular_threshold(
        b1 in angle(), others in prop::array::uniform2(angle()), side in any::<bool>(),
        m in prop::array::uniform3(-0.1..0.1f64),
    ) {
        let delta = 0.05;
        let law = eo_law();
        let m = Vec3::new(m[0], m[1], m[2]);
        // sin(β2 − β1) = ±δ (1 ± 1e-9), spread Δ = asin(…) or π − asin(…).
        let spread = |d: f64| if side { d.asin() } else { PI - d.asin() };
        let inside = [b1, b1 + spread(delta * (1.0 - 1e-9)), others[0], others[1]];
        let outside = [b1, b1 + spread(delta * (1.0 + 1e-9)), others[0], others[1]];
        let [.., q_y, q_z, _, _] = pairs_hand(&inside);
        prop_assume!(q_y > 0.1 && q_z > 0.1);
        let a = law.solve(&inside, &m);
        let b = law.solve(&outside, &m);
        prop_assume!(!b.health.near_singular_34);
        prop_assert!(a.health.near_singular_12 && !b.health.near_singular_12);
        let diff = (0..4).map(|p| (a.v_rad_s[p] - b.v_rad_s[p]).abs()).fold(0.0, f64::max);
        prop_assert!(diff <= 1e-6 * (1.0 + norm4(&b.v_rad_s)), "jump {diff:e} at the threshold");
    }
}

/// Pair 1-2 collinear along `+y` (`β1 = β2 = π/2 − ε`): in exact arithmetic
/// `x12 = 2 sin ε`, `q_y = (4 − 4 cos² ε)^½ = 2 sin ε`, so `x̃12 = 1` and
/// `f_ρ = (1 − ρ)(1 − x̃34)`; mirrored for pair 3-4 (`β3 = β4 = −π/2 + ε`: `x̃34 = 1`,
/// `f_ρ = (1 + ρ)(x̃12 − 1)`). Also `|x̃| ≤ 1` always (a pair's momentum is ≤ 2), so
/// `|f_ρ| ≤ 2 (1 + ρ)`. A cancellation-free `q_y² = x12² + 4 sin²((β1 − β2)/2)` meets
/// these to ~1e-15; `√(4 − y²)` loses all digits once `4 − y²` nears `ε_mach`.
#[test]
fn explicit_law_f_rho_near_the_saturation_corner() {
    let rho = 0.5;
    let law = eo_law();
    let m = Vec3::new(0.01, -0.02, 0.03);
    for k in 3..=12 {
        let eps = 10f64.powi(-k);
        // Pair 1-2 at its +y corner; pair 3-4 generic.
        let b = [FRAC_PI_2 - eps, FRAC_PI_2 - eps, -0.4, 1.9];
        let [.., xt34] = pairs_hand(&b);
        let expect = (1.0 - rho) * (1.0 - xt34);
        let got = law.solve(&b, &m).health.f_rho;
        assert!(
            got.abs() <= 2.0 * (1.0 + rho),
            "ε {eps:e}: |f_rho| = {got} > 2(1 + ρ)"
        );
        assert!(
            (got - expect).abs() <= 1e-9,
            "ε {eps:e}: f_rho {got} vs {expect}"
        );
        // Pair 3-4 at its corner (z = −(sin β3 + sin β4) = 2 cos ε); pair 1-2 generic.
        let b = [0.3, 2.0, -FRAC_PI_2 + eps, -FRAC_PI_2 + eps];
        let [.., xt12, _] = pairs_hand(&b);
        let expect = (1.0 + rho) * (xt12 - 1.0);
        let got = law.solve(&b, &m).health.f_rho;
        assert!(
            got.abs() <= 2.0 * (1.0 + rho),
            "ε {eps:e}: |f_rho| = {got} > 2(1 + ρ)"
        );
        assert!(
            (got - expect).abs() <= 1e-9,
            "ε {eps:e}: f_rho {got} vs {expect}"
        );
    }
}

// ---------------------------------------------------------------------------------------
// 3. The distribution law keeps the state on the surface
// ---------------------------------------------------------------------------------------

/// One classic RK4 step of `β̇ = v(β, m(t))`.
fn rk4(law: &ExplicitLaw, b: &Gimbals, t: f64, dt: f64, m: &dyn Fn(f64) -> Vec3) -> Gimbals {
    let rate = |bb: &Gimbals, tt: f64| law.solve(bb, &m(tt)).v_rad_s;
    let add =
        |a: &Gimbals, k: &Gimbals, s: f64| -> Gimbals { std::array::from_fn(|p| a[p] + s * k[p]) };
    let k1 = rate(b, t);
    let k2 = rate(&add(b, &k1, dt / 2.0), t + dt / 2.0);
    let k3 = rate(&add(b, &k2, dt / 2.0), t + dt / 2.0);
    let k4 = rate(&add(b, &k3, dt), t + dt);
    std::array::from_fn(|p| b[p] + dt / 6.0 * (k1[p] + 2.0 * k2[p] + 2.0 * k3[p] + k4[p]))
}

/// With `m = 0` the flow keeps `h` fixed and obeys `ḟ = −k_f f` exactly, so
/// `f(t) = f(0) e^{−k_f t}`. RK4 over `8/k_f`: agreement to
/// `1e-8 |f(0)|` with `dt = 0.01 s` (the RK4 error of the scalar decay alone is
/// `≈ (k_f dt)⁵/120` per step), `h` constant to 1e-10.
#[test]
fn distribution_decays_exponentially_with_zero_demand() {
    let mut rng = Rng::new(0x5EED_0003);
    let mut worst = 0.0f64;
    let runs = samples(40, 8);
    for _ in 0..runs {
        let rho = rng.range(0.2, 0.8);
        let k_f = rng.range(0.2, 2.0);
        let law = ExplicitLaw::new(Distribution::new(rho, k_f).unwrap(), 0.05, 0.05).unwrap();
        let (b0, f0) = loop {
            let h = h_inside(&mut rng, 0.8, 1.5);
            if h.y.abs() < 0.3 || h.z.abs() < 0.3 {
                continue; // keep clear of the internal (anti-collinear) singular lines
            }
            let on = gimbal_angles_on_surface(&h, rho).unwrap();
            let b: Gimbals = std::array::from_fn(|p| on[p] + rng.range(-0.05, 0.05));
            let f0 = f_hand(&b, rho);
            if f0.abs() > 1e-3 && law.solve(&b, &Vec3::zeros()).health.nominal() {
                break (b, f0);
            }
        };
        let h0 = h_hand(&b0);
        let dt = 0.01;
        let steps = (8.0 / k_f / dt).ceil() as usize;
        let mut b = b0;
        for k in 0..steps {
            b = rk4(&law, &b, k as f64 * dt, dt, &|_| Vec3::zeros());
            let t = (k + 1) as f64 * dt;
            assert!(law.solve(&b, &Vec3::zeros()).health.nominal());
            let err = (f_hand(&b, rho) - f0 * (-k_f * t).exp()).abs() / f0.abs();
            worst = worst.max(err);
            assert!(err <= 1e-8, "f(t) off exp decay by {err:e} at t {t}");
            assert!((h_hand(&b) - h0).amax() <= 1e-10, "h drifted");
        }
    }
    println!("f_rho decay: {runs} runs, worst |f − f0 e^(−k_f t)|/|f0| = {worst:.2e}");
}

/// `h_ref(t) = c + a ⊙ sin(ω t + φ)` inside the envelope (ratio ≤ 0.85,
/// `0.3 ≤ |h_y|, |h_z| ≤ 1.45`, so both pairs stay off their singular states), and
/// `m = ḣ_ref = a ⊙ ω ⊙ cos(ω t + φ)`.
struct Demand {
    c: Vec3,
    a: Vec3,
    w: Vec3,
    ph: Vec3,
}

impl Demand {
    fn random(rng: &mut Rng) -> Self {
        let sgn = |rng: &mut Rng| if rng.unit() < 0.5 { -1.0 } else { 1.0 };
        let c = Vec3::new(
            rng.range(-0.8, 0.8),
            sgn(rng) * rng.range(0.7, 1.1),
            sgn(rng) * rng.range(0.7, 1.1),
        );
        let a = Vec3::new(
            rng.range(0.2, 1.2),
            rng.range(0.1, 0.35),
            rng.range(0.1, 0.35),
        );
        let w = Vec3::new(
            rng.range(0.005, 0.08),
            rng.range(0.005, 0.08),
            rng.range(0.005, 0.08),
        );
        let ph = Vec3::new(
            rng.range(0.0, TAU),
            rng.range(0.0, TAU),
            rng.range(0.0, TAU),
        );
        Self { c, a, w, ph }
    }
    fn h(&self, t: f64) -> Vec3 {
        Vec3::from_fn(|i, _| self.c[i] + self.a[i] * (self.w[i] * t + self.ph[i]).sin())
    }
    fn m(&self, t: f64) -> Vec3 {
        Vec3::from_fn(|i, _| self.a[i] * self.w[i] * (self.w[i] * t + self.ph[i]).cos())
    }
}

/// Long run (1e4 s, dt = 0.25 s) with a random time-varying demand inside the envelope,
/// starting on the surface:
/// - continuous law (RK4): `|f_ρ|` stays below 1e-7 and `h` tracks `h_ref` to 1e-7
///   (observed ≈ 1e-8 and 8e-8 over six runs);
/// - digital law (rate `v_k` held over the period, `β_{k+1} = β_k + v_k dt`, demand
///   `m_k = (h_ref(t_{k+1}) − h(β_k))/dt`): `|f_ρ|` stays below 1e-3, `h` within 1e-4
///   (observed ≈ 2e-4 and 9e-5: the held-rate error per period is `O(|v|² dt²)` and the
///   return term `−k_f f` removes it at the rate `k_f`).
#[test]
fn distribution_holds_the_surface_over_a_long_run() {
    let (rho, k_f) = (0.5, 0.5);
    let law = ExplicitLaw::new(Distribution::new(rho, k_f).unwrap(), 0.05, 0.05).unwrap();
    let mut rng = Rng::new(0x5EED_0033);
    let runs = samples(6, 1);
    let dt = 0.25;
    let steps = (1.0e4 / dt) as usize;
    let (mut f_rk4, mut h_rk4, mut f_zoh, mut h_zoh, mut v_peak) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..runs {
        let d = Demand::random(&mut rng);
        let b0 = gimbal_angles_on_surface(&d.h(0.0), rho).unwrap();
        // Continuous law, RK4.
        let mut b = b0;
        for k in 0..steps {
            let t = k as f64 * dt;
            let out = law.solve(&b, &d.m(t));
            assert!(out.health.nominal(), "left the nominal region at t {t}");
            v_peak = v_peak.max(out.v_rad_s.iter().fold(0.0, |a, x| a.max(x.abs())));
            b = rk4(&law, &b, t, dt, &|tt| d.m(tt));
            let hr = d.h(t + dt);
            assert!(ratio_hand(&hr) <= 0.85 && hr.y.abs() >= 0.3 && hr.z.abs() >= 0.3);
            f_rk4 = f_rk4.max(f_hand(&b, rho).abs());
            h_rk4 = h_rk4.max((h_hand(&b) - hr).amax());
        }
        // Digital law, held rates.
        let mut b = b0;
        for k in 0..steps {
            let t = k as f64 * dt;
            let m = (d.h(t + dt) - h_hand(&b)) / dt;
            let out = law.solve(&b, &m);
            assert!(
                out.health.nominal(),
                "digital: left the nominal region at t {t}"
            );
            b = std::array::from_fn(|p| b[p] + out.v_rad_s[p] * dt);
            f_zoh = f_zoh.max(f_hand(&b, rho).abs());
            h_zoh = h_zoh.max((h_hand(&b) - d.h(t + dt)).amax());
        }
    }
    println!(
        "long run: {runs} × 1e4 s, dt {dt} s, peak |v| {v_peak:.3} rad/s; RK4: max |f_rho| \
         {f_rk4:.2e}, max |h − h_ref| {h_rk4:.2e}; held rates: max |f_rho| {f_zoh:.2e}, \
         max |h − h_ref| {h_zoh:.2e}"
    );
    assert!(f_rk4 <= 1e-7, "RK4 drift {f_rk4:e}");
    assert!(h_rk4 <= 1e-7, "RK4 h tracking {h_rk4:e}");
    assert!(f_zoh <= 1e-3, "held-rate drift {f_zoh:e}");
    assert!(h_zoh <= 1e-4, "held-rate h tracking {h_zoh:e}");
}

// ---------------------------------------------------------------------------------------
// 4. Envelope
// ---------------------------------------------------------------------------------------

/// For uniform random `β` (1e6 in release), `h(β)` satisfies the closed-form envelope, and
/// the sampled maximum of `envelope_ratio` exceeds 0.99 (the boundary is reached).
#[test]
fn envelope_contains_every_momentum_and_is_reached() {
    let n = samples(1_000_000, 1_000_000);
    let mut rng = Rng::new(0x5EED_0004);
    let mut max_ratio = 0.0f64;
    for _ in 0..n {
        let b = rng.angles();
        let h = momentum(&b);
        assert!(h.y.abs() <= 2.0 + 1e-12 && h.z.abs() <= 2.0 + 1e-12);
        let q_y = (4.0 - h.y * h.y).max(0.0).sqrt();
        let q_z = (4.0 - h.z * h.z).max(0.0).sqrt();
        assert!(h.x.abs() <= q_y + q_z + 1e-12, "h {h} outside the envelope");
        let r = envelope_ratio(&h);
        assert!(r <= 1.0 + 1e-12, "ratio {r} at β {b:?}");
        if q_y + q_z > 1e-3 {
            assert!((r - h.x.abs() / (q_y + q_z)).abs() <= 1e-12);
        }
        max_ratio = max_ratio.max(r);
    }
    println!("envelope: {n} uniform β, max envelope_ratio = {max_ratio:.6}");
    assert!(max_ratio > 0.99, "boundary not reached: {max_ratio}");
}

proptest! {
    #![proptest_config(config(4096))]

    /// `max_hx_on_envelope = q_y + q_z` (None beyond 2), `envelope_ratio = |h_x|/max`,
    /// `in_envelope(h, margin)` ⇔ `|h_y|, |h_z| ≤ 2(1 − margin)` and ratio ≤ 1 − margin.
    #[test]
    fn envelope_helpers_are_consistent(
        hx in -5.0..5.0f64, hy in -2.3..2.3f64, hz in -2.3..2.3f64, margin in 0.0..0.5f64,
    ) {
        let h = Vec3::new(hx, hy, hz);
        let mx = max_hx_on_envelope(hy, hz);
        if hy.abs() > 2.0 || hz.abs() > 2.0 {
            prop_assert!(mx.is_none());
            prop_assert_eq!(envelope_ratio(&h), f64::INFINITY);
            prop_assert!(!in_envelope(&h, margin));
        } else {
            let q = (4.0 - hy * hy).sqrt() + (4.0 - hz * hz).sqrt();
            let mx = mx.unwrap();
            prop_assert!((mx - q).abs() <= 1e-14);
            let r = envelope_ratio(&h);
            prop_assert!((r - hx.abs() / q).abs() <= 1e-14 * (1.0 + r));
            let lim = 2.0 * (1.0 - margin);
            let expect = hy.abs() <= lim && hz.abs() <= lim && hx.abs() / q <= 1.0 - margin;
            // Skip the rounding knife-edge of the comparisons.
            let edge = (hx.abs() / q - (1.0 - margin)).abs() < 1e-12
                || (hy.abs() - lim).abs() < 1e-12 || (hz.abs() - lim).abs() < 1e-12;
            if !edge {
                prop_assert_eq!(in_envelope(&h, margin), expect);
            }
        }
        prop_assert!(!in_envelope(&Vec3::new(f64::NAN, hy, hz), margin));
    }
}

/// Inverse kinematics on the surface: for random `h` inside the envelope,
/// `momentum(β) = h` and (for `|h_y|, |h_z| ≤ 2 − 1e-3`) `f_ρ(β) = 0` to 1e-12, random ρ,
/// with the documented pair
/// orientation `sin(β2 − β1) ≥ 0`, `sin(β3 − β4) ≥ 0`; and `None` outside or for bad ρ.
#[test]
fn inverse_kinematics_on_the_surface() {
    let n = samples(200_000, 100_000);
    let mut rng = Rng::new(0x5EED_0044);
    let (mut worst_h, mut worst_f) = (0.0f64, 0.0f64);
    let (mut inside, mut outside) = (0usize, 0usize);
    for _ in 0..n {
        let rho = rng.range(0.01, 0.99);
        let h = Vec3::new(
            rng.range(-4.2, 4.2),
            rng.range(-2.1, 2.1),
            rng.range(-2.1, 2.1),
        );
        let r = ratio_hand(&h);
        let got = gimbal_angles_on_surface(&h, rho);
        if r < 1.0 - 1e-9 && h.y.abs() < 2.0 - 1e-9 && h.z.abs() < 2.0 - 1e-9 {
            inside += 1;
            let b = got.unwrap_or_else(|| panic!("None inside: h {h}, ρ {rho}"));
            let eh = (h_hand(&b) - h).amax();
            worst_h = worst_h.max(eh);
            assert!(eh <= 1e-12, "momentum off by {eh:e} at h {h}");
            // Within 1e-3 of |h_y| = 2 or |h_z| = 2 see the ignored test below.
            if h.y.abs() <= 2.0 - 1e-3 && h.z.abs() <= 2.0 - 1e-3 {
                let ef = f_hand(&b, rho).abs();
                worst_f = worst_f.max(ef);
                assert!(ef <= 1e-12, "f_rho = {ef:e} at h {h}, ρ {rho}");
            }
            assert!((b[1] - b[0]).sin() >= -1e-12 && (b[2] - b[3]).sin() >= -1e-12);
        } else if r > 1.0 + 1e-9 {
            outside += 1;
            assert!(got.is_none(), "Some outside: h {h}");
        }
    }
    println!(
        "inverse kinematics: {inside} inside, {outside} outside; worst |h(β) − h| {worst_h:.2e}, \
         worst |f_rho| {worst_f:.2e} (|h_y|, |h_z| ≤ 2 − 1e-3)"
    );
    for rho in [0.0, 1.0, -0.5, f64::NAN] {
        assert!(gimbal_angles_on_surface(&Vec3::new(0.5, 0.2, 0.1), rho).is_none());
    }
    assert!(gimbal_angles_on_surface(&Vec3::new(f64::NAN, 0.0, 0.0), 0.5).is_none());
}

/// Inverse kinematics within `d = 2 − |h_y| ∈ [1e-10, 1e-3]` of the y-corner of the
/// envelope: `f_ρ(β) = 0` to 1e-12 plus the unavoidable part — the rounding of the
/// returned angles (`2 ε_mach max(1, |β_p|)`) propagated through the exact gradient `a_f`
/// (which grows like `d^{-1/2}` there). The pair spread `Δ/2 = acos(|p|/2)` with `|p|/2`
/// within `~d` of 1 amplifies the rounding of `|p|/2` to `~ε/√d` in the angles and to
/// `~2.5e-16/d` in `f_ρ` (2.4e-12 at `d = 1e-4`, 2.7e-9 at 1e-7, 3e-6 at 1e-10). The
/// cancellation-free `Δ/2 = atan2(q √((1 − t)(1 + t)), |p|)` (`4 − |p|² = q²(1 − t²)`)
/// meets this bound with a factor ≥ 3 to spare (checked outside `src/`).
#[test]
fn inverse_kinematics_near_the_saturation_corner() {
    let mut rng = Rng::new(0x5EED_0045);
    for k in 3..=10 {
        let d = 10f64.powi(-k);
        for _ in 0..samples(5_000, 1_000) {
            let rho = rng.range(0.01, 0.99);
            let sy = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
            let (hy, hz) = if rng.unit() < 0.5 {
                (sy * (2.0 - d * rng.range(0.5, 1.0)), rng.range(-1.9, 1.9))
            } else {
                (rng.range(-1.9, 1.9), sy * (2.0 - d * rng.range(0.5, 1.0)))
            };
            let q = (4.0 - hy * hy).sqrt() + (4.0 - hz * hz).sqrt();
            let h = Vec3::new(rng.range(-0.999, 0.999) * q, hy, hz);
            let b = gimbal_angles_on_surface(&h, rho).expect("inside the envelope");
            assert!((h_hand(&b) - h).amax() <= 1e-12);
            let a_f = a_f_exact(&b, rho);
            let rounding: f64 = (0..4)
                .map(|p| a_f[p].abs() * 2.0 * f64::EPSILON * b[p].abs().max(1.0))
                .sum();
            let ef = f_hand(&b, rho).abs();
            assert!(
                ef <= 1e-12 + rounding,
                "2 − |h| = {d:e}: |f_rho| = {ef:e} > 1e-12 + {rounding:e} at h {h}, ρ {rho}"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// 5. Digital gimbal-rate command
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(4096))]

    /// `u = Sat(β̇^m, Qntr(β̇_0, v))`: bounded, on the grid unless saturated, within `β̇_0/2`
    /// of `v` below `β̇^m − β̇_0`, odd, flag iff some `|Qntr(v)| > β̇^m`.
    #[test]
    fn gimbal_rate_command_quantises_and_saturates(
        rate_max in 0.01..2.0f64, frac in 1e-5..1.0f64,
        v in prop::array::uniform4(-3.0..3.0f64),
    ) {
        let quantum = rate_max * frac;
        let cmd = GimbalRateCommand::new(rate_max, quantum).unwrap();
        prop_assert_eq!(cmd.rate_max_rad_s(), rate_max);
        prop_assert_eq!(cmd.quantum_rad_s(), quantum);
        let (u, sat) = cmd.apply(&v);
        let mut any = false;
        for p in 0..4 {
            let q = qntr_hand(quantum, v[p]);
            any |= q.abs() > rate_max;
            prop_assert!(u[p].abs() <= rate_max);
            prop_assert_eq!(u[p], q.clamp(-rate_max, rate_max));
            if u[p].abs() < rate_max {
                let k = u[p] / quantum;
                prop_assert!(
                    (k - k.round()).abs() <= 1e-9 * (1.0 + k.abs()),
                    "u {} not on grid", u[p]
                );
            }
            if v[p].abs() <= rate_max - quantum {
                prop_assert!(
                    (u[p] - v[p]).abs() <= quantum / 2.0 * (1.0 + 1e-12),
                    "|u − v| > β̇_0/2"
                );
            }
        }
        prop_assert_eq!(sat, any);
        let (un, sn) = cmd.apply(&v.map(|x| -x));
        prop_assert_eq!(un, u.map(|x| -x));
        prop_assert_eq!(sn, sat);
    }
}

#[test]
fn gimbal_rate_command_edge_cases() {
    let cmd = GimbalRateCommand::new(1.0, 1e-4).unwrap();
    let (u, sat) = cmd.apply(&[f64::NAN, 0.5, f64::NAN, -0.2]);
    assert_eq!(u[0], 0.0);
    assert_eq!(u[2], 0.0);
    assert!(!sat);
    let (u, _) = cmd.apply(&[f64::INFINITY, f64::NEG_INFINITY, 1e300, -1e300]);
    assert!(u.iter().all(|x| x.is_finite() && x.abs() <= 1.0), "{u:?}");
    assert_eq!(u[2], 1.0);
    assert_eq!(u[3], -1.0);
    // Half a quantum rounds away from zero; exact saturation is not flagged.
    let (u, sat) = cmd.apply(&[0.5e-4, -0.5e-4, 1.0, 0.0]);
    assert!((u[0] - 1e-4).abs() < 1e-18 && (u[1] + 1e-4).abs() < 1e-18);
    assert_eq!(u[2], 1.0);
    assert!(!sat);
    // Parameter validation.
    assert!(GimbalRateCommand::new(1.0, 1.5).is_err());
    assert!(GimbalRateCommand::new(1.0, 1.0).is_ok());
    assert!(GimbalRateCommand::new(0.0, 0.0).is_err());
    assert!(GimbalRateCommand::new(1.0, 0.0).is_err());
    assert!(GimbalRateCommand::new(1.0, -1e-4).is_err());
    assert!(GimbalRateCommand::new(-1.0, 1e-4).is_err());
    assert!(GimbalRateCommand::new(f64::NAN, 1e-4).is_err());
    assert!(GimbalRateCommand::new(1.0, f64::NAN).is_err());
    assert!(GimbalRateCommand::new(f64::INFINITY, 1e-4).is_err());
}

// ---------------------------------------------------------------------------------------
// 6. Degraded three-CMG law
// ---------------------------------------------------------------------------------------

fn remaining(failed: usize) -> Vec<usize> {
    (0..4).filter(|&p| p != failed).collect()
}

/// `det A_3` of the three remaining columns (in index order).
fn det_a3(b: &Gimbals, failed: usize) -> f64 {
    let c = cols_hand(b);
    let r = remaining(failed);
    det3(&c[r[0]], &c[r[1]], &c[r[2]])
}

/// For each failed index and random `β`: away from the singular set (`|det A_3| > 0.1`)
/// `A_h v = m` to 1e-12 and `v[failed] = 0`; inside `|det| < δ` finite, flagged, bounded
/// by `|m| min(1/(2λ), 3/|det|)`; the torque residual there is reported.
#[test]
fn degraded_law_realises_the_demand_with_three_cmgs() {
    let (delta, lambda0) = (0.05, 0.05);
    let law = DegradedLaw::new(delta, lambda0).unwrap();
    let n = samples(100_000, 25_000);
    let mut rng = Rng::new(0x5EED_0006);
    let mut worst = 0.0f64;
    let mut damped_res: Vec<f64> = Vec::new();
    let mut exact_count = 0usize;
    for i in 0..n {
        let failed = i % 4;
        let b = rng.angles();
        let m = rng.vec3_normal() * rng.log_uniform(-6.0, 0.0);
        let out = law.solve(&b, &m, failed);
        let det = det_a3(&b, failed);
        assert!(!out.invalid_input);
        assert!(out.v_rad_s.iter().all(|x| x.is_finite()));
        assert_eq!(out.v_rad_s[failed], 0.0);
        assert!(
            (out.det.abs() - det.abs()).abs() <= 1e-12,
            "det {} vs {det}",
            out.det
        );
        if (det.abs() - delta).abs() > 1e-9 {
            assert_eq!(out.near_singular, det.abs() < delta, "flag at det {det}");
        }
        let v = out.v_rad_s;
        let res = (a_times(&b, &v) - m).norm();
        if det.abs() > 0.1 {
            exact_count += 1;
            let r = res / (m.norm() + norm4(&v));
            worst = worst.max(r);
            assert!(r <= 1e-12, "failed {failed}: residual {r:e} at β {b:?}");
        }
        let bound = if det.abs() < delta {
            let lam = lambda0 * (1.0 - det.abs() / delta);
            m.norm() * (1.0 / (2.0 * lam)).min(3.0 / det.abs())
        } else {
            m.norm() * 3.0 / det.abs()
        };
        assert!(
            norm4(&v) <= bound * (1.0 + 1e-9),
            "|v| {} > {bound}",
            norm4(&v)
        );
        if out.near_singular {
            damped_res.push(res / m.norm());
        }
    }
    damped_res.sort_by(f64::total_cmp);
    let pct = |q: f64| damped_res[((damped_res.len() - 1) as f64 * q) as usize];
    println!(
        "degraded: {n} samples, {exact_count} with |det A3| > 0.1 (worst rel residual \
         {worst:.2e}); {} damped: |A_h v − m|/|m| median {:.3}, p90 {:.3}, p99 {:.3}, max {:.3}",
        damped_res.len(),
        pct(0.5),
        pct(0.9),
        pct(0.99),
        pct(1.0)
    );
    assert!(damped_res.len() > 100);
    // The damped inverse never makes the torque error worse than doing nothing.
    assert!(pct(1.0) <= 1.0 + 1e-12);
}

proptest! {
    #![proptest_config(config(2048))]

    /// Exactly singular three-CMG states (failed 0: `cos β2 = 0` or `β3 = β4`) and invalid
    /// input: finite, flagged, zero rate on the failed gimbal.
    #[test]
    fn degraded_law_singular_and_invalid(
        b in gimbals(), m in prop::array::uniform3(-1.0..1.0f64), failed in 0..4usize,
        kind in 0..3usize,
    ) {
        let law = DegradedLaw::new(0.05, 0.05).unwrap();
        let m = Vec3::new(m[0], m[1], m[2]);
        let mut b = b;
        match (failed, kind) {
            // Make the two columns of the other pair collinear (β_a = β_b).
            (0 | 1, 0) => b[3] = b[2],
            (2 | 3, 0) => b[1] = b[0],
            // Or the surviving member of the failed pair perpendicular to x.
            (0, 1) => b[1] = FRAC_PI_2,
            (1, 1) => b[0] = FRAC_PI_2,
            (2, 1) => b[3] = FRAC_PI_2,
            (3, 1) => b[2] = FRAC_PI_2,
            // NaN in a healthy gimbal's angle.
            _ => b[(failed + 1) % 4] = f64::NAN,
        }
        let out = law.solve(&b, &m, failed);
        prop_assert!(out.v_rad_s.iter().all(|x| x.is_finite()));
        if kind == 2 {
            prop_assert!(out.invalid_input);
            prop_assert_eq!(out.v_rad_s, [0.0; 4]);
        } else {
            prop_assert!(det_a3(&b, failed).abs() < 1e-12);
            prop_assert!(out.near_singular && !out.invalid_input);
            prop_assert_eq!(out.v_rad_s[failed], 0.0);
            prop_assert!(norm4(&out.v_rad_s) <= m.norm() / 0.1 * (1.0 + 1e-9));
        }
        prop_assert!(law.solve(&[0.1, 0.2, 0.3, 0.4], &m, 4).invalid_input);
        let inf = Vec3::new(f64::INFINITY, 0.0, 0.0);
        prop_assert!(law.solve(&[0.1, 0.2, 0.3, 0.4], &inf, failed).invalid_input);
    }
}

// ---------------------------------------------------------------------------------------
// 7. The CMG actuator behind the executive's seam
// ---------------------------------------------------------------------------------------

fn packet(b: &Gimbals) -> SensorPacket {
    SensorPacket {
        gimbal_angles_rad: *b,
        ..SensorPacket::default()
    }
}

/// Quantisation bound: `u − v = e`, `|e_p| ≤ β̇_0/2` on the `n` active gimbals (no
/// saturation), so `|M_exp − M| = h_g |R A_h e| ≤ h_g σ_max(A_h) |e| ≤ h_g σ_max √n β̇_0/2`
/// (≤ `2 h_g β̇_0` = 5e-3 N·m for the EO choice), plus the law's rounding.
fn quantisation_bound(h_g: f64, b: &Gimbals, active: &[usize], quantum: f64) -> f64 {
    h_g * sigma_max(b, active) * (active.len() as f64).sqrt() * quantum / 2.0
}

/// For random `β` on the surface and random torques the rate limit allows (no
/// saturation), the expected torque `−h_g R A_h u` (checked against the hand formula)
/// equals the request to within the quantisation bound; a random mounting `R` too.
#[test]
fn actuator_expected_torque_is_the_request() {
    let mut rng = Rng::new(0x5EED_0007);
    let n = samples(100_000, 20_000);
    let (mut kept, mut worst_rel_bound, mut worst_abs) = (0usize, 0.0f64, 0.0f64);
    for i in 0..n {
        let mut p = CmgActuatorParams::eo_default();
        if i % 2 == 1 {
            p.r_body_cluster = dcm_from_quat(&rng.unit_quat()).transpose();
        }
        let mut act = CmgActuator::new(&p).unwrap();
        let h = h_inside(&mut rng, 0.9, 1.8);
        let b = gimbal_angles_on_surface(&h, p.rho).unwrap();
        let torque = rng.unit_vec() * rng.log_uniform(-3.0, 1.0);
        let out = act.command(&torque, &packet(&b));
        let tel = *act.telemetry();
        assert_eq!(out.command, tel.u_rad_s);
        assert!(tel.failed.is_none() && tel.det_degraded.is_nan());
        // Expected torque is −h_g R A_h u by hand.
        let hand = -(p.r_body_cluster * a_times(&b, &out.command)) * p.h_g_nms;
        assert!((out.torque_expected_body_nm - hand).amax() <= 1e-12 * (1.0 + hand.amax()));
        if tel.saturated || !tel.health.nominal() {
            assert!(out.limited);
            continue;
        }
        let vmax = tel.v_rad_s.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        if vmax > p.rate_max_rad_s - p.rate_quantum_rad_s {
            continue;
        }
        kept += 1;
        assert!(!out.limited);
        let bound = quantisation_bound(p.h_g_nms, &b, &[0, 1, 2, 3], p.rate_quantum_rad_s);
        assert!(bound <= 2.0 * p.h_g_nms * p.rate_quantum_rad_s * (1.0 + 1e-12));
        let err = (out.torque_expected_body_nm - torque).norm();
        worst_abs = worst_abs.max(err);
        worst_rel_bound = worst_rel_bound.max(err / bound);
        assert!(
            err <= bound * (1.0 + 1e-9) + 1e-11 * torque.norm(),
            "torque error {err:e} > bound {bound:e} (request {torque})"
        );
    }
    println!(
        "actuator: {kept}/{n} unsaturated nominal requests; worst |M_exp − M| {worst_abs:.2e} N·m \
         = {worst_rel_bound:.3} of the bound h_g σ_max(A_h) β̇_0 (≤ 2 h_g β̇_0 = 5e-3 N·m)"
    );
    assert!(kept > n / 2, "too few usable requests: {kept}/{n}");
}

/// `set_failed(Some(i))` switches to the three-CMG law: zero rate on gimbal `i`, telemetry
/// shows the failure and `det A_3`, the torque is still the request (quantisation bound,
/// `|det A_3| > 0.1`); `set_failed(Some(7))` is refused and changes nothing;
/// `set_failed(None)` restores the four-CMG law.
#[test]
fn actuator_failure_switches_to_three_cmg_law() {
    let p = CmgActuatorParams::eo_default();
    let mut rng = Rng::new(0x5EED_0077);
    let mut act = CmgActuator::new(&p).unwrap();
    let mut checked = 0usize;
    for k in 0..samples(20_000, 4_000) {
        let failed = k % 4;
        assert!(act.set_failed(Some(failed)));
        let b = rng.angles();
        let det = det_a3(&b, failed);
        let torque = rng.unit_vec() * rng.log_uniform(-3.0, 0.3);
        let out = act.command(&torque, &packet(&b));
        let tel = *act.telemetry();
        assert_eq!(tel.failed, Some(failed));
        assert_eq!(out.command[failed], 0.0);
        assert_eq!(tel.v_rad_s[failed], 0.0);
        assert!((tel.det_degraded.abs() - det.abs()).abs() <= 1e-12);
        // Refused index: no change of mode.
        assert!(!act.set_failed(Some(7)));
        assert!(!act.set_failed(Some(4)));
        let again = act.command(&torque, &packet(&b));
        assert_eq!(act.telemetry().failed, Some(failed));
        assert_eq!(again.command, out.command);
        if det.abs() <= 0.1 || tel.saturated {
            continue;
        }
        let vmax = tel.v_rad_s.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        if vmax > p.rate_max_rad_s - p.rate_quantum_rad_s {
            continue;
        }
        checked += 1;
        assert!(!out.limited);
        let bound = quantisation_bound(p.h_g_nms, &b, &remaining(failed), p.rate_quantum_rad_s);
        let err = (out.torque_expected_body_nm - torque).norm();
        assert!(
            err <= bound * (1.0 + 1e-9) + 1e-11 * torque.norm(),
            "failed {failed}: torque error {err:e} > {bound:e}"
        );
    }
    assert!(checked > 100, "only {checked} three-CMG requests checked");
    assert!(act.set_failed(None));
    let b = [0.4, 2.6, -0.3, 2.9];
    act.command(&Vec3::new(0.1, -0.2, 0.05), &packet(&b));
    let tel = *act.telemetry();
    assert!(tel.failed.is_none() && tel.det_degraded.is_nan());
    assert!(tel.v_rad_s.iter().all(|x| *x != 0.0));
    assert_eq!(act.safe_command(), [0.0; 4]);
}
