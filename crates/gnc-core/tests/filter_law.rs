//! The error filter, the digital attitude law and the command primitives (SPEC §5, §2).
//!
//! Closed forms used (all derived in the comments, none taken from `src/`):
//! - filter `(1 + b1)/(1 + b1 z⁻¹)`, pole `ρ = −b1 = exp(−T_q/T_f)`: impulse response
//!   `h_s = (1 − ρ) ρ^s`, step response `1 − ρ^{s+1}`, DC gain 1;
//! - law `m̃ = K (g + P ε)`, `g⁺ = B g + C ε`: impulse response `k p, k c, k c b, k c b², …`,
//!   transfer `k (p + c/(z − b))`, which must equal `k` times the Tustin image of
//!   `(1 + τ1 s)/(1 + τ2 s)`, `s = (2/T_u)(z − 1)/(z + 1)`;
//! - double integrator with zero-order hold at `T`: `φ⁺ = φ + T ω + T²/2 u`, `ω⁺ = ω + T u`;
//! - `Qntr(a, x) = a E[x/a + 0.5 Sign x]`, `Sat(b, x)` = clamp to `[−b, b]`.
// Test code: helper functions (not only #[test] fns) may unwrap, index and panic;
// clippy.toml's allow-*-in-tests covers only the #[test] functions themselves.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]
use gnc_core::control::{AttitudeLaw, AttitudeLawInput, AttitudeLawParams, LawCoefficients};
use gnc_core::discrete::{Quantizer, sat, sat3, sign};
use gnc_core::filter::ErrorFilter;
use gnc_core::{Mat3, Vec3};
use proptest::prelude::*;

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

fn j_eo() -> Mat3 {
    Mat3::from_diagonal(&Vec3::new(1200.0, 1000.0, 800.0))
}

/// Minimal complex arithmetic for frequency responses.
#[derive(Clone, Copy, Debug)]
struct C64 {
    re: f64,
    im: f64,
}

impl C64 {
    fn new(re: f64, im: f64) -> Self {
        Self { re, im }
    }
    fn real(re: f64) -> Self {
        Self { re, im: 0.0 }
    }
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.im + o.im)
    }
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.im - o.im)
    }
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    fn div(self, o: Self) -> Self {
        let d = o.re * o.re + o.im * o.im;
        Self::new(
            (self.re * o.re + self.im * o.im) / d,
            (self.im * o.re - self.re * o.im) / d,
        )
    }
    fn scale(self, k: f64) -> Self {
        Self::new(self.re * k, self.im * k)
    }
    fn abs(self) -> f64 {
        self.re.hypot(self.im)
    }
}

fn law_input(eps: Vec3) -> AttitudeLawInput {
    AttitudeLawInput {
        eps_f_rad: eps,
        omega_body_rad_s: Vec3::zeros(),
        h_body_nms: Vec3::zeros(),
        c_e: Mat3::identity(),
        omega_target_rad_s: Vec3::zeros(),
        omega_dot_target_rad_s2: Vec3::zeros(),
    }
}

fn params(t_u: f64, tau1: [f64; 3], tau2: [f64; 3], k: [f64; 3]) -> AttitudeLawParams {
    AttitudeLawParams {
        t_u_s: t_u,
        tau1_s: tau1,
        tau2_s: tau2,
        k_per_s2: k,
        inertia_kg_m2: j_eo(),
    }
}

// ---------------------------------------------------------------------------------------
// ErrorFilter (SPEC §5): b1 = −exp(−T_q/T_f), x⁺ = −b1 x + b1 e, e^f = (1 + b1)(e − x)
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(512))]

    /// Unit step from rest: `e^f_s = (1 + b1) Σ_{j≤s} (−b1)^j = 1 − ρ^{s+1}`, ρ = exp(−T_q/T_f).
    #[test]
    fn filter_step_response(t_q in 0.01..1.0f64, t_f in 0.01..10.0f64,
                            amp in prop::array::uniform3(-10.0..10.0f64)) {
        let mut f = ErrorFilter::new(t_q, t_f).unwrap();
        let rho = (-t_q / t_f).exp();
        prop_assert!((f.b1() + rho).abs() < 1e-15);
        let a = Vec3::from(amp);
        for s in 0..200u32 {
            let y = f.step(&a).unwrap();
            let expected = a * (1.0 - rho.powi(s as i32 + 1));
            prop_assert!((y - expected).abs().max() < 1e-13 * (1.0 + a.abs().max()),
                "s = {s}: {y:?} vs {expected:?}");
        }
    }

    /// Unit impulse from rest: `h_0 = 1 − ρ`, `h_s = (1 − ρ) ρ^s`; the sum (DC gain) is 1.
    #[test]
    fn filter_impulse_response_and_dc_gain(t_q in 0.01..1.0f64, t_f in 0.01..10.0f64) {
        let mut f = ErrorFilter::new(t_q, t_f).unwrap();
        let rho = (-t_q / t_f).exp();
        let mut sum = 0.0;
        let n = ((40.0 / (t_q / t_f)).ceil() as usize).max(10);
        for s in 0..n {
            let e = if s == 0 { Vec3::new(1.0, -1.0, 0.5) } else { Vec3::zeros() };
            let y = f.step(&e).unwrap();
            let h = (1.0 - rho) * rho.powi(s as i32);
            prop_assert!((y.x - h).abs() < 1e-15, "s = {s}");
            prop_assert!((y.y + h).abs() < 1e-15);
            prop_assert!((y.z - 0.5 * h).abs() < 1e-15);
            sum += y.x;
        }
        prop_assert!((sum - 1.0).abs() < 1e-12, "DC gain {sum}");
    }

    /// Frequency response on the unit circle equals `(1 + b1)/(1 + b1 z⁻¹)`, measured from
    /// the steady-state response to a sinusoid; |W(1)| = 1 (unit DC gain).
    #[test]
    fn filter_frequency_response(t_q in 0.05..0.5f64, t_f in 0.05..2.0f64, th in 0.01..3.1f64) {
        let mut f = ErrorFilter::new(t_q, t_f).unwrap();
        let b1 = -(-t_q / t_f).exp();
        let zinv = C64::new(th.cos(), -th.sin());
        let w = C64::real(1.0 + b1).div(C64::real(1.0).add(zinv.scale(b1)));
        // Drive cos(θ s) and sin(θ s) on two axes; after the transient the output is
        // Re/Im of W e^{iθs}.
        let n = (60.0 / (t_q / t_f)).ceil() as usize + 50;
        for s in 0..n {
            let ph = th * s as f64;
            let y = f.step(&Vec3::new(ph.cos(), ph.sin(), 1.0)).unwrap();
            if s + 20 >= n {
                let z = C64::new(ph.cos(), ph.sin()).mul(w);
                prop_assert!((y.x - z.re).abs() < 1e-10);
                prop_assert!((y.y - z.im).abs() < 1e-10);
                prop_assert!((y.z - 1.0).abs() < 1e-10);
            }
        }
    }

    /// `prime(e)` puts the filter at steady state for a constant `e` (no start-up transient).
    #[test]
    fn filter_prime_is_steady_state(t_q in 0.01..1.0f64, t_f in 0.0..10.0f64,
                                     e in prop::array::uniform3(-1.0..1.0f64)) {
        let mut f = ErrorFilter::new(t_q, t_f).unwrap();
        let e = Vec3::from(e);
        f.prime(&e);
        for _ in 0..20 {
            prop_assert!((f.step(&e).unwrap() - e).abs().max() < 1e-14);
        }
    }
}

#[test]
fn filter_zero_time_constant_passes_through() {
    let mut f = ErrorFilter::new(0.125, 0.0).unwrap();
    assert_eq!(f.b1(), 0.0);
    for k in 0..5 {
        let e = Vec3::new(k as f64, -2.0 * k as f64, 0.1);
        assert_eq!(f.step(&e), Some(e));
    }
}

#[test]
fn filter_bad_parameters_named() {
    assert_eq!(
        ErrorFilter::new(0.0, 1.0).err().map(|e| e.field),
        Some("t_q_s")
    );
    assert_eq!(
        ErrorFilter::new(f64::NAN, 1.0).err().map(|e| e.field),
        Some("t_q_s")
    );
    assert_eq!(
        ErrorFilter::new(0.1, -1e-9).err().map(|e| e.field),
        Some("t_f_s")
    );
    assert_eq!(
        ErrorFilter::new(0.1, f64::INFINITY).err().map(|e| e.field),
        Some("t_f_s")
    );
}

// ---------------------------------------------------------------------------------------
// AttitudeLaw coefficients (SPEC §5, d_u = 2/T_u)
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(512))]

    /// At z = e^{iθ} on the unit circle: `p + c/(z − b) = p (z − a)/(z − b)` equals the Tustin
    /// image `(1 + τ1 s)/(1 + τ2 s)`, `s = d_u (z − 1)/(z + 1)` (complex arithmetic by hand);
    /// and `a, b` are the images of the analog zero −1/τ1 and pole −1/τ2 (`z = (1 + sT/2)/(1 − sT/2)`).
    #[test]
    fn law_coefficients_are_tustin_of_lead(
        t_u in 0.01..2.0f64, tau1 in 0.01..50.0f64, tau2 in 0.01..50.0f64, th in 1e-4..3.1f64
    ) {
        let co = LawCoefficients::from_time_constants(t_u, tau1, tau2);
        let d = 2.0 / t_u;
        let z = C64::new(th.cos(), th.sin());
        let one = C64::real(1.0);
        let s = z.sub(one).div(z.add(one)).scale(d);
        let analog = one.add(s.scale(tau1)).div(one.add(s.scale(tau2)));
        let digital = C64::real(co.p).add(C64::real(co.c).div(z.sub(C64::real(co.b))));
        let factored = z.sub(C64::real(co.a)).div(z.sub(C64::real(co.b))).scale(co.p);
        let tol = 1e-11 * (1.0 + analog.abs());
        prop_assert!(digital.sub(analog).abs() < tol, "{digital:?} vs {analog:?}");
        prop_assert!(factored.sub(analog).abs() < tol);
        // Zero and pole maps of Tustin.
        let tustin = |sr: f64| (1.0 + sr * t_u / 2.0) / (1.0 - sr * t_u / 2.0);
        prop_assert!((co.a - tustin(-1.0 / tau1)).abs() < 1e-12);
        prop_assert!((co.b - tustin(-1.0 / tau2)).abs() < 1e-12);
        prop_assert!(co.b.abs() < 1.0 && co.a.abs() < 1.0);
        // High-frequency limit z = −1 ↔ s = ∞: p (−1 − a)/(−1 − b) = τ1/τ2.
        prop_assert!((co.p * (1.0 + co.a) / (1.0 + co.b) - tau1 / tau2).abs() < 1e-9 * tau1 / tau2);
    }

    /// The law's recursion realises `k (p + c/(z − b))`: impulse response
    /// `m̃_0 = k p ε`, `m̃_j = k c b^{j−1} ε` (j ≥ 1), and the torque is `J m̃` when ω = H = 0
    /// and the guidance is at rest. Per-axis independent parameters.
    #[test]
    fn law_impulse_response(
        t_u in 0.05..1.0f64,
        tau1 in prop::array::uniform3(0.05..20.0f64),
        tau2 in prop::array::uniform3(0.05..20.0f64),
        k in prop::array::uniform3(1e-3..1.0f64),
    ) {
        let mut law = AttitudeLaw::new(&params(t_u, tau1, tau2, k)).unwrap();
        let co = law.coefficients();
        for i in 0..3 {
            let expected = LawCoefficients::from_time_constants(t_u, tau1[i], tau2[i]);
            prop_assert_eq!(co[i], expected);
        }
        let eps = Vec3::new(1e-3, -2e-3, 3e-3);
        for j in 0..200 {
            let e = if j == 0 { eps } else { Vec3::zeros() };
            let out = law.step(&law_input(e)).unwrap();
            for i in 0..3 {
                let h = if j == 0 { co[i].p } else { co[i].c * co[i].b.powi(j - 1) };
                let expected = k[i] * h * eps[i];
                prop_assert!((out.m_tilde_rad_s2[i] - expected).abs() < 1e-15 + 1e-12 * expected.abs(),
                    "axis {i} step {j}: {} vs {expected}", out.m_tilde_rad_s2[i]);
            }
            prop_assert!((out.torque_body_nm - j_eo() * out.m_tilde_rad_s2).abs().max() < 1e-15);
        }
    }

    /// DC gain from ε to m̃ is k: `k (p + c/(1 − b)) = k`, and iterating the law on a constant
    /// ε converges to k ε.
    #[test]
    fn law_dc_gain_is_k(
        t_u in 0.05..1.0f64, tau1 in 0.05..20.0f64, tau2 in 0.05..20.0f64, k in 1e-3..1.0f64,
        eps in prop::array::uniform3(-0.1..0.1f64),
    ) {
        let co = LawCoefficients::from_time_constants(t_u, tau1, tau2);
        prop_assert!((co.p + co.c / (1.0 - co.b) - 1.0).abs() < 1e-12);
        let mut law = AttitudeLaw::new(&params(t_u, [tau1; 3], [tau2; 3], [k; 3])).unwrap();
        let eps = Vec3::from(eps);
        let n = (40.0 / -co.b.abs().max(1e-3).ln()).ceil() as usize + 2;
        let mut out = law.step(&law_input(eps)).unwrap();
        for _ in 0..n {
            out = law.step(&law_input(eps)).unwrap();
        }
        prop_assert!((out.m_tilde_rad_s2 - eps * k).abs().max() < 1e-13);
    }
}

#[test]
fn law_eo_default_values() {
    let p = AttitudeLawParams::eo_default(j_eo());
    assert_eq!(p.t_u_s, 0.25);
    assert_eq!(p.tau1_s, [7.9; 3]);
    assert_eq!(p.tau2_s, [0.79; 3]);
    assert_eq!(p.k_per_s2, [0.0506; 3]);
    assert_eq!(p.inertia_kg_m2, j_eo());
}

// ---------------------------------------------------------------------------------------
// Closed loop: single-axis double integrator φ̈ = m̃ with exact ZOH at T_u, T_f = 0, ε = −φ
// ---------------------------------------------------------------------------------------

/// Runs the EO default law on φ̈ = m̃ (axis `axis`) from φ0 and returns (φ, ω) history.
fn double_integrator(axis: usize, phi0: f64, t_end: f64) -> Vec<(f64, f64, f64)> {
    let p = AttitudeLawParams::eo_default(j_eo());
    let t = p.t_u_s;
    let mut law = AttitudeLaw::new(&p).unwrap();
    let (mut phi, mut omega) = (phi0, 0.0);
    let mut hist = Vec::new();
    let steps = (t_end / t).round() as usize;
    for k in 0..steps {
        hist.push((k as f64 * t, phi, omega));
        let mut eps = Vec3::zeros();
        eps[axis] = -phi; // ε = −δφ
        let mut input = law_input(eps);
        input.omega_body_rad_s[axis] = omega; // single axis: ω × Jω = 0
        let u = law.step(&input).unwrap().m_tilde_rad_s2;
        for i in 0..3 {
            if i != axis {
                assert_eq!(u[i], 0.0);
            }
        }
        let u = u[axis];
        // Exact ZOH discretisation of φ̈ = u over T.
        phi += t * omega + 0.5 * t * t * u;
        omega += t * u;
    }
    hist.push((steps as f64 * t, phi, omega));
    hist
}

#[test]
fn closed_loop_double_integrator_converges_with_eo_default() {
    for axis in 0..3 {
        let hist = double_integrator(axis, 0.1, 600.0);
        // Last time |φ| was ≥ 1e-6: the loop has settled after it (and stays settled to 600 s).
        let last_out = hist
            .iter()
            .rev()
            .find(|(_, phi, _)| phi.abs() >= 1e-6)
            .map(|(t, _, _)| *t)
            .unwrap_or(0.0);
        assert!(
            last_out < 300.0,
            "axis {axis}: |φ| ≥ 1e-6 rad until t = {last_out} s"
        );
        let (_, phi_end, omega_end) = hist[hist.len() - 1];
        assert!(phi_end.abs() < 1e-9 && omega_end.abs() < 1e-9);
        // The response is a regulation, not a limit cycle: the peak overshoot is bounded.
        let peak_neg = hist.iter().map(|(_, p, _)| -p).fold(0.0, f64::max);
        assert!(peak_neg < 0.1, "overshoot {peak_neg}");
    }
}

/// With ε = +φ (wrong sign) the same loop diverges: the closed-loop test above is able to fail.
#[test]
fn closed_loop_double_integrator_wrong_sign_diverges() {
    let p = AttitudeLawParams::eo_default(j_eo());
    let t = p.t_u_s;
    let mut law = AttitudeLaw::new(&p).unwrap();
    let (mut phi, mut omega): (f64, f64) = (0.1, 0.0);
    for _ in 0..400 {
        let u = law
            .step(&law_input(Vec3::new(phi, 0.0, 0.0)))
            .unwrap()
            .m_tilde_rad_s2
            .x;
        phi += t * omega + 0.5 * t * t * u;
        omega += t * u;
    }
    assert!(phi.abs() > 1.0);
}

// ---------------------------------------------------------------------------------------
// Qntr(a, x) = a E[x/a + 0.5 Sign x] and Sat(b, x) (SPEC §2 notation)
// ---------------------------------------------------------------------------------------

/// Quantiser step log-uniform in [1e-6, 10].
fn step() -> impl Strategy<Value = f64> {
    (-6.0..1.0f64).prop_map(|lg| 10f64.powf(lg))
}

proptest! {
    #![proptest_config(config(2048))]

    /// |Qntr(a, x) − x| ≤ a/2, and the result is an integer multiple of a (|x/a| ≤ 1e6).
    #[test]
    fn qntr_error_and_lattice(a in step(), r in -1e6..1e6f64) {
        let q = Quantizer::new(a).unwrap();
        prop_assert_eq!(q.step(), a);
        let x = r * a;
        let y = q.apply(x);
        prop_assert!((y - x).abs() <= 0.5 * a * (1.0 + 1e-9), "a {a} x {x} y {y}");
        let n = y / a;
        prop_assert!((n - n.round()).abs() < 1e-9, "y/a = {n}");
        // Round half away from zero, by hand: n = trunc(x/a + 0.5 sign x).
        let n_hand = (x / a + 0.5 * x.signum() * if x == 0.0 { 0.0 } else { 1.0 }).trunc();
        prop_assert_eq!(y, a * n_hand);
    }

    /// Odd symmetry Qntr(−x) = −Qntr(x), and monotone: x ≤ x' ⇒ Qntr(x) ≤ Qntr(x').
    #[test]
    fn qntr_odd_and_monotone(a in step(), r1 in -1e6..1e6f64, r2 in -1e6..1e6f64) {
        let q = Quantizer::new(a).unwrap();
        let (x1, x2) = (r1 * a, r2 * a);
        prop_assert_eq!(q.apply(-x1), -q.apply(x1));
        let (lo, hi) = if x1 <= x2 { (x1, x2) } else { (x2, x1) };
        prop_assert!(q.apply(lo) <= q.apply(hi));
        // Neighbours too (monotonicity at the rounding boundaries).
        let b = (r1.round() + 0.5) * a;
        prop_assert!(q.apply(b - 1e-9 * a) <= q.apply(b));
        prop_assert!(q.apply(b) <= q.apply(b + 1e-9 * a));
    }

    /// Non-finite input gives 0; any finite input with |x/a| < 1e300 gives a finite, odd result.
    #[test]
    fn qntr_non_finite_and_large_inputs(a in step(), x in any::<f64>()) {
        let q = Quantizer::new(a).unwrap();
        let y = q.apply(x);
        if !x.is_finite() {
            prop_assert_eq!(y, 0.0);
        } else if (x / a).abs() < 1e300 {
            prop_assert!(y.is_finite());
            prop_assert!((y - x).abs() <= 0.5 * a + 1e-15 * x.abs());
        }
        prop_assert_eq!(q.apply(-x), -y);
    }

    /// Sat(b, x) ∈ [−b, b], equals x inside, ±b outside, keeps the sign; NaN → 0.
    #[test]
    fn sat_bounds(b in 0.0..1e3f64, x in any::<f64>()) {
        let y = sat(b, x);
        if x.is_nan() {
            prop_assert_eq!(y, 0.0);
        } else {
            prop_assert!(y.abs() <= b);
            if x.abs() <= b {
                prop_assert_eq!(y, x);
            } else {
                prop_assert_eq!(y, b * x.signum());
            }
            prop_assert!(y * x >= 0.0);
        }
        prop_assert_eq!(sat(-b, x), y); // the bound's sign is irrelevant
        let v = sat3(b, &Vec3::new(x, -x, 0.5 * b));
        prop_assert_eq!(v.x, y);
        prop_assert_eq!(v.y, sat(b, -x));
        prop_assert_eq!(v.z, 0.5 * b);
    }
}

#[test]
fn qntr_hand_values_and_sign() {
    // Dyadic step so that the half-way points are exact in binary.
    let q = Quantizer::new(0.125).unwrap();
    // Half-way points round away from zero: 0.5 a → a, −1.5 a → −2 a, 2.5 a → 3 a.
    assert_eq!(q.apply(0.0625), 0.125);
    assert_eq!(q.apply(-0.1875), -0.25);
    assert_eq!(q.apply(0.3125), 0.375);
    assert_eq!(q.apply(0.062), 0.0);
    assert_eq!(q.apply(-0.062), 0.0);
    assert_eq!(q.apply(0.0), 0.0);
    assert_eq!(q.apply(f64::INFINITY), 0.0);
    assert_eq!(sign(3.0), 1.0);
    assert_eq!(sign(-0.1), -1.0);
    assert_eq!(sign(0.0), 0.0);
    assert_eq!(sign(f64::NAN), 0.0);
    assert!(Quantizer::new(0.0).is_err());
    assert!(Quantizer::new(-1.0).is_err());
    assert!(Quantizer::new(f64::NAN).is_err());
}

/// Qntr(a, x) for a finite x must be finite (the nearest multiple of a to a finite x is
/// finite; for |x/a| ≥ 2^53 it is x itself to double precision).
#[test]
fn qntr_finite_input_never_overflows() {
    let q = Quantizer::new(1e-4).unwrap();
    for x in [1e305, -9.6e304, f64::MAX] {
        let y = q.apply(x);
        assert!(y.is_finite(), "Qntr(1e-4, {x:e}) = {y}");
    }
}
