//! Linear analysis of the digital attitude loop of SPEC §5 for one rigid-body axis.
//!
//! This module re-derives the loop from the SPEC §5 formulas on purpose and does **not**
//! use `gnc-core`: it is an independent check of the flight code's coefficients.
//!
//! # Model (SPEC §5, one axis)
//!
//! After the feedback linearisation of the law (`M^g = ω × G + J (… + m̃)`), the rigid
//! body seen by the law is a double integrator in the angle error φ:
//!
//! ```text
//! φ̈ = u,   u(t) = m̃_k  for t ∈ [t_k, t_k + T_u)          (zero-order hold)
//! ```
//!
//! - Measurement at every `t_s = s T_q`, filter input `ε_s = −φ(t_s)`.
//! - First-order filter `W(s) = 1/(1 + T_f s)` discretised without hold, run every `T_q`:
//!   `b1 = −exp(−T_q/T_f)`, `x_{s+1} = −b1 x_s + b1 ε_s`,
//!   `ε^f_s = −(1 + b1) x_s + (1 + b1) ε_s`. `T_f = 0` means "no filter": `b1 = 0`,
//!   `ε^f = ε`.
//! - Law at every control instant `t_k = k T_u = k n T_q` (the filter output of the
//!   sample taken at that same instant is used, with no computational delay):
//!   `d_u = 2/T_u`, `a = (d_u τ1 − 1)/(d_u τ1 + 1)`, `b = (d_u τ2 − 1)/(d_u τ2 + 1)`,
//!   `p = (1 − b)/(1 − a)`, `c = p (b − a)`, `g_{k+1} = b g_k + c ε^f_k`,
//!   `m̃_k = k (g_k + p ε^f_k)` (the "consistent reading" of SPEC §5).
//!
//! # Lifted system (rate `T_u`)
//!
//! State `s_k = [φ_k, φ̇_k, x_{nk}, g_k]` at `t_k` (filter state *before* the sample at
//! `t_k` is processed), input `u_k` (actuator), output `y_k = m̃_k`:
//!
//! ```text
//! s_{k+1} = A s_k + B u_k,   y_k = C s_k + D u_k
//! ```
//!
//! with, writing `φ(t_k + τ) = φ_k + τ φ̇_k + τ²/2 u_k` for the plant under the held input,
//!
//! ```text
//! φ_{k+1}  = φ_k + T_u φ̇_k + T_u²/2 u_k
//! φ̇_{k+1} = φ̇_k + T_u u_k
//! x        ← −b1 x + b1 ε(t_k + j T_q),  j = 0 … n−1      (n filter steps per period)
//! ε^f_k    = (1 + b1) (−φ_k − x_{nk})
//! g_{k+1}  = b g_k + c ε^f_k
//! y_k      = k (g_k + p ε^f_k)                              (so D = 0)
//! ```
//!
//! The real loop closes as `u_k = y_k`, so the closed-loop matrix is
//! `A_cl = A + B (1 − D)⁻¹ C` and the loop is stable iff its spectral radius is < 1.
//!
//! # Open loop and margins
//!
//! Breaking the loop at the actuator input gives the open-loop transfer
//! `L(z) = −C (zI − A)⁻¹ B − D`, evaluated at `z = e^{jωT_u}`. With that sign,
//! `det(zI − A_cl) = det(zI − A) (1 + L(z))` (negative-feedback convention). Margins come
//! from a log sweep of ω from 1e-4 rad/s to the Nyquist frequency `π/T_u`, with every
//! sign change refined by bisection:
//!
//! - gain crossover `|L| = 1`: phase margin `PM = 180° + arg L`, wrapped to (−180°, 180°];
//!   the crossover with the smallest PM is reported;
//! - phase crossover `arg L = −180°` (`Im L = 0`, `Re L < 0`): gain margin
//!   `GM = −20 log10 |L|`. The smallest positive GM (the gain increase that destabilises
//!   the loop) is reported; if every phase crossover has `|L| ≥ 1`, the one closest to
//!   0 dB (a negative GM) is reported; with no phase crossover, GM = +∞ and the phase
//!   crossover frequency is NaN.

use core::f64::consts::PI;
use nalgebra::{Complex, Matrix4, RowSVector, RowVector4, Schur, Vector4};

/// Lower end of the frequency sweep \[rad/s\].
const OMEGA_MIN_RAD_S: f64 = 1e-4;
/// Sweep density (points per decade).
const POINTS_PER_DECADE: f64 = 400.0;
/// Bisection iterations (on ln ω) for each crossing.
const BISECTION_ITERATIONS: usize = 80;
/// Tolerance on `T_u/T_q` being an integer.
const RATIO_TOLERANCE: f64 = 1e-9;
/// Largest accepted `n = T_u/T_q` (keeps the lifting loop bounded).
const MAX_RATIO: f64 = 1e6;

/// Parameters of one axis of the SPEC §5 loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopParams {
    /// Measurement / filter period `T_q` \[s\], > 0.
    pub t_q_s: f64,
    /// Control period `T_u = n T_q` \[s\], n integer ≥ 1.
    pub t_u_s: f64,
    /// Filter time constant `T_f` \[s\], ≥ 0 (0 = no filter).
    pub t_f_s: f64,
    /// Lead-network numerator time constant `τ1` \[s\], > 0.
    pub tau1_s: f64,
    /// Lead-network denominator time constant `τ2` \[s\], > 0.
    pub tau2_s: f64,
    /// Law gain `k` \[s⁻²\] (DC gain from ε to m̃), > 0.
    pub k_per_s2: f64,
}

/// Result of [`analyse_loop`].
#[derive(Debug, Clone, PartialEq)]
pub struct LoopAnalysis {
    /// Eigenvalues of the closed-loop lifted matrix `A_cl` (z-plane, rate `T_u`), in the
    /// order of the state `[φ, φ̇, x, g]` decomposition (unsorted). With `T_f = 0` the
    /// (decoupled) filter state contributes a pole at exactly 0.
    pub closed_loop_poles: Vec<Complex<f64>>,
    /// Largest pole modulus.
    pub spectral_radius: f64,
    /// `spectral_radius < 1`.
    pub stable: bool,
    /// Gain-crossover frequency `|L| = 1` \[rad/s\] (NaN if none in the sweep).
    pub gain_crossover_rad_s: f64,
    /// Phase margin \[deg\] in (−180, 180] (NaN if no gain crossover in the sweep).
    pub phase_margin_deg: f64,
    /// Gain margin \[dB\], `f64::INFINITY` if there is no phase crossover.
    pub gain_margin_db: f64,
    /// Phase-crossover frequency `arg L = −180°` \[rad/s\] (NaN if none).
    pub phase_crossover_rad_s: f64,
}

/// Coefficients of SPEC §5 for one axis, derived from validated [`LoopParams`].
#[derive(Debug, Clone, Copy)]
struct Coefficients {
    /// `n = T_u / T_q`.
    n: usize,
    t_q: f64,
    t_u: f64,
    /// Filter coefficient `b1 = −exp(−T_q/T_f)` (0 without filter).
    b1: f64,
    /// Law coefficients `b, p, c, k` (`a` only enters through `p` and `c`).
    b: f64,
    p: f64,
    c: f64,
    k: f64,
}

/// Lifted LTI system at rate `T_u`, input `u_k`, output `y_k = m̃_k`.
#[derive(Debug, Clone, Copy)]
struct Lifted {
    a: Matrix4<f64>,
    b: Vector4<f64>,
    c: RowVector4<f64>,
    d: f64,
    t_u: f64,
}

/// Linear functional over the augmented vector `[φ_k, φ̇_k, x, g_k, u_k]`.
type Row5 = RowSVector<f64, 5>;
const I_PHI: usize = 0;
const I_RATE: usize = 1;
const I_X: usize = 2;
const I_G: usize = 3;
const I_U: usize = 4;

fn unit(i: usize) -> Row5 {
    let mut r = Row5::zeros();
    r[i] = 1.0;
    r
}

fn check_positive(name: &str, v: f64, unit: &str) -> Result<(), String> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(format!("{name} = {v}: must be finite and > 0 {unit}"))
    }
}

/// Validates the parameters and derives the SPEC §5 coefficients.
fn coefficients(p: &LoopParams) -> Result<Coefficients, String> {
    check_positive("t_q_s", p.t_q_s, "s")?;
    check_positive("t_u_s", p.t_u_s, "s")?;
    check_positive("tau1_s", p.tau1_s, "s")?;
    check_positive("tau2_s", p.tau2_s, "s")?;
    check_positive("k_per_s2", p.k_per_s2, "s^-2")?;
    if !(p.t_f_s.is_finite() && p.t_f_s >= 0.0) {
        return Err(format!(
            "t_f_s = {}: must be finite and >= 0 s (0 = no filter)",
            p.t_f_s
        ));
    }
    let ratio = p.t_u_s / p.t_q_s;
    let n_f = ratio.round();
    if !((1.0..=MAX_RATIO).contains(&n_f) && (ratio - n_f).abs() <= RATIO_TOLERANCE) {
        return Err(format!(
            "t_u_s / t_q_s = {} / {} = {ratio}: must be an integer n in [1, {MAX_RATIO}] \
             (within {RATIO_TOLERANCE})",
            p.t_u_s, p.t_q_s
        ));
    }
    if PI / p.t_u_s <= OMEGA_MIN_RAD_S {
        return Err(format!(
            "t_u_s = {}: must be < {} s so that the Nyquist frequency exceeds the sweep start \
             {OMEGA_MIN_RAD_S} rad/s",
            p.t_u_s,
            PI / OMEGA_MIN_RAD_S
        ));
    }
    // n_f is an integer in [1, 1e6]: the conversion is exact.
    let n = n_f as usize;

    // Filter (SPEC §5): b1 = −exp(−T_q/T_f); T_f = 0 → pass-through, b1 = 0 exactly.
    let b1 = if p.t_f_s == 0.0 {
        0.0
    } else {
        -(-p.t_q_s / p.t_f_s).exp()
    };
    // Law (SPEC §5): Tustin image of (1 + τ1 s)/(1 + τ2 s) scaled to unit DC gain.
    let d_u = 2.0 / p.t_u_s;
    let a = (d_u * p.tau1_s - 1.0) / (d_u * p.tau1_s + 1.0);
    let b = (d_u * p.tau2_s - 1.0) / (d_u * p.tau2_s + 1.0);
    let pp = (1.0 - b) / (1.0 - a);
    let c = pp * (b - a);
    Ok(Coefficients {
        n,
        t_q: p.t_q_s,
        t_u: p.t_u_s,
        b1,
        b,
        p: pp,
        c,
        k: p.k_per_s2,
    })
}

/// Filter input `ε(t_k + τ) = −φ(t_k + τ) = −(φ_k + τ φ̇_k + τ²/2 u_k)` as a functional.
fn epsilon_at(tau: f64) -> Row5 {
    -(unit(I_PHI) + unit(I_RATE) * tau + unit(I_U) * (0.5 * tau * tau))
}

/// Builds the lifted system `(A, B, C, D)` of the module documentation.
fn lifted_system(co: &Coefficients) -> Lifted {
    let (t, b1) = (co.t_u, co.b1);
    // Plant over one control period under the held u_k.
    let phi_next = unit(I_PHI) + unit(I_RATE) * t + unit(I_U) * (0.5 * t * t);
    let rate_next = unit(I_RATE) + unit(I_U) * t;
    // Filter: n steps, sample j taken at t_k + j T_q.
    let mut x = unit(I_X);
    for j in 0..co.n {
        x = x * (-b1) + epsilon_at(j as f64 * co.t_q) * b1;
    }
    // Filter output at t_k (sample j = 0, state before its update).
    let eps_f = (epsilon_at(0.0) - unit(I_X)) * (1.0 + b1);
    // Law.
    let g_next = unit(I_G) * co.b + eps_f * co.c;
    let y = (unit(I_G) + eps_f * co.p) * co.k;

    let mut a = Matrix4::zeros();
    let mut b = Vector4::zeros();
    for (i, row) in [phi_next, rate_next, x, g_next].iter().enumerate() {
        for j in 0..4 {
            a[(i, j)] = row[j];
        }
        b[i] = row[I_U];
    }
    let c = RowVector4::new(y[I_PHI], y[I_RATE], y[I_X], y[I_G]);
    Lifted {
        a,
        b,
        c,
        d: y[I_U],
        t_u: t,
    }
}

/// Closed-loop matrix for `u_k = y_k`: `A_cl = A + B (1 − D)⁻¹ C`.
fn closed_loop_matrix(l: &Lifted) -> Result<Matrix4<f64>, String> {
    let den = 1.0 - l.d;
    if den == 0.0 {
        return Err("algebraic loop: D = 1, the closed loop is ill-posed".into());
    }
    Ok(l.a + l.b * l.c / den)
}

/// `L(e^{jωT_u}) = −C (zI − A)⁻¹ B − D`.
fn open_loop_at(l: &Lifted, omega: f64) -> Result<Complex<f64>, String> {
    let z = Complex::from_polar(1.0, omega * l.t_u);
    let ac = l.a.map(|v| Complex::new(v, 0.0));
    let bc = l.b.map(|v| Complex::new(v, 0.0));
    let cc = l.c.map(|v| Complex::new(v, 0.0));
    let m = Matrix4::<Complex<f64>>::identity() * z - ac;
    let v = m.lu().solve(&bc).ok_or_else(|| {
        format!("zI - A is singular at omega = {omega} rad/s (open-loop pole on |z| = 1)")
    })?;
    Ok(-(cc * v)[0] - l.d)
}

/// Open-loop response `L(e^{jωT_u})` of the SPEC §5 loop broken at the actuator input
/// `u_k`, negative-feedback convention (the closed loop is stable iff the zeros of
/// `1 + L(z)` are inside the unit circle). See the module documentation.
pub fn open_loop_response(p: &LoopParams, omega_rad_s: f64) -> Result<Complex<f64>, String> {
    if !(omega_rad_s.is_finite() && omega_rad_s >= 0.0) {
        return Err(format!(
            "omega_rad_s = {omega_rad_s}: must be finite and >= 0 rad/s"
        ));
    }
    let co = coefficients(p)?;
    open_loop_at(&lifted_system(&co), omega_rad_s)
}

/// Bisection on ln ω of a sign change of `f` in `[w0, w1]` (`f(w0)` and `f(w1)` of
/// opposite signs or one of them zero).
fn bisect(mut w0: f64, mut w1: f64, f: &dyn Fn(f64) -> Result<f64, String>) -> Result<f64, String> {
    let mut f0 = f(w0)?;
    for _ in 0..BISECTION_ITERATIONS {
        let wm = (w0 * w1).sqrt();
        let fm = f(wm)?;
        if (fm < 0.0) == (f0 < 0.0) && fm != 0.0 {
            w0 = wm;
            f0 = fm;
        } else {
            w1 = wm;
        }
    }
    Ok((w0 * w1).sqrt())
}

/// Phase margin `180° + arg L` wrapped to (−180°, 180°].
fn phase_margin_deg(l: Complex<f64>) -> f64 {
    let pm = 180.0 + l.arg().to_degrees();
    if pm > 180.0 { pm - 360.0 } else { pm }
}

/// Margins from the frequency sweep (see module documentation).
struct Margins {
    gain_crossover_rad_s: f64,
    phase_margin_deg: f64,
    gain_margin_db: f64,
    phase_crossover_rad_s: f64,
}

fn sweep_margins(l: &Lifted) -> Result<Margins, String> {
    let w_max = PI / l.t_u;
    let decades = (w_max / OMEGA_MIN_RAD_S).log10();
    // decades ∈ (0, ~11] after validation: the conversion is exact enough and bounded.
    let n_points = ((decades * POINTS_PER_DECADE).ceil() as usize).max(2);
    let grid: Vec<f64> = (0..=n_points)
        .map(|i| OMEGA_MIN_RAD_S * (w_max / OMEGA_MIN_RAD_S).powf(i as f64 / n_points as f64))
        .collect();
    let resp: Vec<Complex<f64>> = grid
        .iter()
        .map(|&w| open_loop_at(l, w))
        .collect::<Result<_, _>>()?;

    let gain_fn = |w: f64| open_loop_at(l, w).map(|v| v.norm() - 1.0);
    let imag_fn = |w: f64| open_loop_at(l, w).map(|v| v.im);

    let mut gain_crossings = Vec::new();
    let mut phase_crossings = Vec::new();
    for i in 0..n_points {
        let (w0, w1) = (grid[i], grid[i + 1]);
        let (l0, l1) = (resp[i], resp[i + 1]);
        let (g0, g1) = (l0.norm() - 1.0, l1.norm() - 1.0);
        if g0 != 0.0 && ((g0 < 0.0) != (g1 < 0.0) || g1 == 0.0) {
            gain_crossings.push(bisect(w0, w1, &gain_fn)?);
        }
        // Phase crossover: Im L changes sign (or is exactly 0 at a grid point) with Re L < 0.
        let w = if l0.im == 0.0 {
            Some(w0)
        } else if l1.im != 0.0 && (l0.im < 0.0) != (l1.im < 0.0) {
            Some(bisect(w0, w1, &imag_fn)?)
        } else {
            None
        };
        if let Some(w) = w
            && open_loop_at(l, w)?.re < 0.0
        {
            phase_crossings.push(w);
        }
    }
    if resp[n_points].im == 0.0 && resp[n_points].re < 0.0 {
        phase_crossings.push(grid[n_points]);
    }

    let mut out = Margins {
        gain_crossover_rad_s: f64::NAN,
        phase_margin_deg: f64::NAN,
        gain_margin_db: f64::INFINITY,
        phase_crossover_rad_s: f64::NAN,
    };
    for w in gain_crossings {
        let pm = phase_margin_deg(open_loop_at(l, w)?);
        if out.phase_margin_deg.is_nan() || pm < out.phase_margin_deg {
            out.gain_crossover_rad_s = w;
            out.phase_margin_deg = pm;
        }
    }
    // Prefer the smallest positive GM; otherwise the negative GM closest to 0 dB.
    let mut best: Option<(f64, f64)> = None;
    for w in phase_crossings {
        let gm = -20.0 * open_loop_at(l, w)?.norm().log10();
        let better = match best {
            None => true,
            Some((_, g)) if g > 0.0 => gm > 0.0 && gm < g,
            Some((_, g)) => gm > 0.0 || gm > g,
        };
        if better {
            best = Some((w, gm));
        }
    }
    if let Some((w, gm)) = best {
        out.phase_crossover_rad_s = w;
        out.gain_margin_db = gm;
    }
    Ok(out)
}

/// Linear analysis of one axis of the SPEC §5 attitude loop: closed-loop poles of the
/// lifted (rate `T_u`) system, stability, phase and gain margins. See the module
/// documentation for the method.
///
/// Errors name the offending field and its allowed range.
pub fn analyse_loop(p: &LoopParams) -> Result<LoopAnalysis, String> {
    let co = coefficients(p)?;
    let lifted = lifted_system(&co);
    let a_cl = closed_loop_matrix(&lifted)?;
    let schur = Schur::try_new(a_cl, f64::EPSILON, 100_000)
        .ok_or("closed-loop eigenvalues: Schur decomposition did not converge")?;
    let closed_loop_poles: Vec<Complex<f64>> =
        schur.complex_eigenvalues().iter().copied().collect();
    let spectral_radius = closed_loop_poles
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max);
    let m = sweep_margins(&lifted)?;
    Ok(LoopAnalysis {
        closed_loop_poles,
        spectral_radius,
        stable: spectral_radius < 1.0,
        gain_crossover_rad_s: m.gain_crossover_rad_s,
        phase_margin_deg: m.phase_margin_deg,
        gain_margin_db: m.gain_margin_db,
        phase_crossover_rad_s: m.phase_crossover_rad_s,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// EO default candidate of the brief.
    fn eo_candidate() -> LoopParams {
        LoopParams {
            t_q_s: 0.125,
            t_u_s: 0.25,
            t_f_s: 0.25,
            tau1_s: 7.9,
            tau2_s: 0.79,
            k_per_s2: 0.0506,
        }
    }

    /// Law coefficients `(a, b, p)` written out again from SPEC §5, for the closed forms.
    fn law_abp(t_u: f64, tau1: f64, tau2: f64) -> (f64, f64, f64) {
        let d = 2.0 / t_u;
        let a = (d * tau1 - 1.0) / (d * tau1 + 1.0);
        let b = (d * tau2 - 1.0) / (d * tau2 + 1.0);
        (a, b, (1.0 - b) / (1.0 - a))
    }

    /// Roots of the monic cubic `z³ + c2 z² + c1 z + c0` by Cardano's formula, polished
    /// by Newton steps (independent of nalgebra's eigen-solver).
    fn cubic_roots(c2: f64, c1: f64, c0: f64) -> [Complex<f64>; 3] {
        let shift = c2 / 3.0;
        let pp = c1 - c2 * c2 / 3.0;
        let qq = 2.0 * c2.powi(3) / 27.0 - c2 * c1 / 3.0 + c0;
        let disc = Complex::new((qq / 2.0).powi(2) + (pp / 3.0).powi(3), 0.0);
        let mut u = (Complex::new(-qq / 2.0, 0.0) + disc.sqrt()).cbrt();
        if u.norm() < 1e-300 {
            u = (Complex::new(-qq / 2.0, 0.0) - disc.sqrt()).cbrt();
        }
        let v = if u.norm() < 1e-300 {
            Complex::new(0.0, 0.0)
        } else {
            -pp / (3.0 * u)
        };
        let w = Complex::from_polar(1.0, 2.0 * PI / 3.0);
        let f = |z: Complex<f64>| ((z + c2) * z + c1) * z + c0;
        let df = |z: Complex<f64>| (3.0 * z + 2.0 * c2) * z + c1;
        [u + v, u * w + v * w * w, u * w * w + v * w].map(|t| {
            let mut z = t - shift;
            for _ in 0..3 {
                let d = df(z);
                if d.norm() > 0.0 {
                    z -= f(z) / d;
                }
            }
            z
        })
    }

    /// Every expected root is matched by a distinct computed pole within `tol`.
    fn assert_same_roots(expected: &[Complex<f64>], got: &[Complex<f64>], tol: f64) {
        assert_eq!(expected.len(), got.len(), "{expected:?} vs {got:?}");
        let mut used = vec![false; got.len()];
        for e in expected {
            let (j, d) = got
                .iter()
                .enumerate()
                .filter(|(j, _)| !used[*j])
                .map(|(j, g)| (j, (g - e).norm()))
                .min_by(|x, y| x.1.total_cmp(&y.1))
                .unwrap();
            assert!(
                d < tol,
                "root {e} unmatched (best distance {d:e}); got {got:?}"
            );
            used[j] = true;
        }
    }

    /// Single-rate closed form: `L(z) = k p (z−a)/(z−b) · F(z) · T²(z+1)/(2(z−1)²)`, with
    /// the filter `F(z) = (1+b1) z/(z+b1)` (n = 1 only).
    fn closed_form_l(t: f64, b1: f64, tau1: f64, tau2: f64, k: f64, w: f64) -> Complex<f64> {
        let (a, b, p) = law_abp(t, tau1, tau2);
        let z = Complex::from_polar(1.0, w * t);
        let one = Complex::new(1.0, 0.0);
        let lead = k * p * (z - a) / (z - b);
        let filt = (1.0 + b1) * z / (z + b1);
        let zoh = t * t * (z + one) / (2.0 * (z - one) * (z - one));
        lead * filt * zoh
    }

    #[test]
    fn poles_match_closed_form_cubic_without_filter() {
        for (t, tau1, tau2, k) in [
            (0.25, 7.9, 0.79, 0.0506),
            (0.25, 7.9, 0.79, 5.0),
            (0.5, 3.0, 0.2, 0.4),
            (0.1, 2.0, 4.0, 1.5), // lag network, τ2 > τ1
        ] {
            let params = LoopParams {
                t_q_s: t,
                t_u_s: t,
                t_f_s: 0.0,
                tau1_s: tau1,
                tau2_s: tau2,
                k_per_s2: k,
            };
            let (a, b, p) = law_abp(t, tau1, tau2);
            // 2(z−1)²(z−b) + q (z+1)(z−a) = 0, q = T² k p; divided by 2.
            let q = t * t * k * p;
            let c2 = (-2.0 * (2.0 + b) + q) / 2.0;
            let c1 = (2.0 * (1.0 + 2.0 * b) + q * (1.0 - a)) / 2.0;
            let c0 = (-2.0 * b - q * a) / 2.0;
            let mut expected = cubic_roots(c2, c1, c0).to_vec();
            // Sanity of the cubic solve itself.
            for z in &expected {
                let r = ((z + c2) * z + c1) * z + c0;
                assert!(r.norm() < 1e-13, "cubic residual {r}");
            }
            // The filter state is decoupled (b1 = 0): x_{k+1} = 0 → pole at 0.
            expected.push(Complex::new(0.0, 0.0));
            let an = analyse_loop(&params).unwrap();
            assert_same_roots(&expected, &an.closed_loop_poles, 1e-9);
            let rho = expected.iter().map(|z| z.norm()).fold(0.0, f64::max);
            assert!((an.spectral_radius - rho).abs() < 1e-9);
            assert_eq!(an.stable, rho < 1.0);
        }
    }

    #[test]
    fn open_loop_matches_single_rate_closed_form() {
        // n = 1 with and without filter; n = 2 without filter (pass-through: the
        // intermediate samples do not matter, so the T_u single-rate form holds).
        for (t_q, t_u, t_f) in [(0.25, 0.25, 0.0), (0.25, 0.25, 0.4), (0.125, 0.25, 0.0)] {
            let params = LoopParams {
                t_q_s: t_q,
                t_u_s: t_u,
                t_f_s: t_f,
                ..eo_candidate()
            };
            let b1 = if t_f == 0.0 { 0.0 } else { -(-t_q / t_f).exp() };
            for w in [1e-3, 0.05, 0.37, 2.0, 7.0, 12.0] {
                let got = open_loop_response(&params, w).unwrap();
                let want = closed_form_l(t_u, b1, 7.9, 0.79, 0.0506, w);
                assert!(
                    (got - want).norm() <= 1e-9 * want.norm(),
                    "t_q={t_q} t_u={t_u} t_f={t_f} w={w}: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn low_frequency_gain_is_k_over_omega_squared() {
        let params = eo_candidate();
        let w = 1e-4;
        let l = open_loop_response(&params, w).unwrap();
        let ratio = l.norm() * w * w / params.k_per_s2;
        assert!((ratio - 1.0).abs() < 1e-3, "|L| w²/k = {ratio}");
        // Double integrator with negative feedback: L ≈ −k/ω² (phase ≈ −180°).
        assert!(l.re < 0.0 && (l.im / l.re).abs() < 1e-2, "L = {l}");
    }

    #[test]
    fn lifting_matches_sample_by_sample_simulation() {
        // n = 4, filter on: run SPEC §5 literally at the T_q rate and compare with A_cl^k.
        let params = LoopParams {
            t_q_s: 0.0625,
            t_u_s: 0.25,
            t_f_s: 0.3,
            tau1_s: 5.0,
            tau2_s: 0.5,
            k_per_s2: 0.2,
        };
        let (t_q, n) = (params.t_q_s, 4);
        let b1 = -(-t_q / params.t_f_s).exp();
        let (a, b, p) = law_abp(params.t_u_s, params.tau1_s, params.tau2_s);
        let (c, k) = (p * (b - a), params.k_per_s2);

        let s0 = Vector4::new(0.01, -0.002, 0.003, -0.0005);
        let (mut phi, mut rate, mut x, mut g, mut u) = (s0[0], s0[1], s0[2], s0[3], 0.0);
        let a_cl = closed_loop_matrix(&lifted_system(&coefficients(&params).unwrap())).unwrap();
        let mut s = s0;
        for sample in 0..(40 * n) {
            let eps = -phi;
            let eps_f = -(1.0 + b1) * x + (1.0 + b1) * eps;
            if sample % n == 0 {
                let got = Vector4::new(phi, rate, x, g);
                assert!((got - s).norm() < 1e-12, "k={}: {got} vs {s}", sample / n);
                u = k * (g + p * eps_f);
                g = b * g + c * eps_f;
                s = a_cl * s;
            }
            x = -b1 * x + b1 * eps;
            phi += rate * t_q + 0.5 * u * t_q * t_q;
            rate += u * t_q;
        }
    }

    #[test]
    fn eo_candidate_is_stable_with_margins() {
        let an = analyse_loop(&eo_candidate()).unwrap();
        eprintln!("EO candidate (T_q=0.125, T_u=0.25, T_f=0.25, tau1=7.9, tau2=0.79, k=0.0506):");
        eprintln!("  closed-loop poles  = {:?}", an.closed_loop_poles);
        eprintln!("  spectral radius    = {:.6}", an.spectral_radius);
        eprintln!(
            "  gain crossover     = {:.4} rad/s",
            an.gain_crossover_rad_s
        );
        eprintln!("  phase margin       = {:.2} deg", an.phase_margin_deg);
        eprintln!(
            "  phase crossover    = {:.4} rad/s",
            an.phase_crossover_rad_s
        );
        eprintln!("  gain margin        = {:.2} dB", an.gain_margin_db);
        assert!(an.stable);
        assert!(
            (30.0..=70.0).contains(&an.phase_margin_deg),
            "PM = {}",
            an.phase_margin_deg
        );
        assert!(an.gain_margin_db > 6.0, "GM = {}", an.gain_margin_db);
        // At the crossovers the defining conditions hold.
        let p = eo_candidate();
        let lg = open_loop_response(&p, an.gain_crossover_rad_s).unwrap();
        assert!((lg.norm() - 1.0).abs() < 1e-9);
        let lp = open_loop_response(&p, an.phase_crossover_rad_s).unwrap();
        assert!(lp.re < 0.0 && lp.im.abs() < 1e-9 * lp.norm());
    }

    #[test]
    fn gain_scaled_by_gain_margin_is_marginally_stable() {
        // Nyquist: multiplying k by 10^(GM/20) puts a closed-loop pole on |z| = 1 at
        // z = e^{j ω_pc T_u}.
        let p = eo_candidate();
        let an = analyse_loop(&p).unwrap();
        let scaled = LoopParams {
            k_per_s2: p.k_per_s2 * 10f64.powf(an.gain_margin_db / 20.0),
            ..p
        };
        let an2 = analyse_loop(&scaled).unwrap();
        assert!(
            (an2.spectral_radius - 1.0).abs() < 1e-7,
            "rho = {}",
            an2.spectral_radius
        );
        let z_pc = Complex::from_polar(1.0, an.phase_crossover_rad_s * p.t_u_s);
        assert!(
            an2.closed_loop_poles
                .iter()
                .any(|z| (z - z_pc).norm() < 1e-6),
            "{z_pc} not in {:?}",
            an2.closed_loop_poles
        );
    }

    #[test]
    fn hundredfold_gain_is_unstable() {
        let p = eo_candidate();
        let an = analyse_loop(&LoopParams {
            k_per_s2: 100.0 * p.k_per_s2,
            ..p
        })
        .unwrap();
        assert!(!an.stable, "rho = {}", an.spectral_radius);
        assert!(an.spectral_radius > 1.0);
        assert!(an.phase_margin_deg < 0.0, "PM = {}", an.phase_margin_deg);
        assert!(an.gain_margin_db < 0.0, "GM = {}", an.gain_margin_db);
    }

    #[test]
    fn parameter_validation() {
        let ok = eo_candidate();
        let cases: [(LoopParams, &str); 7] = [
            (LoopParams { t_u_s: 0.3, ..ok }, "t_u_s / t_q_s"),
            (LoopParams { t_u_s: 0.1, ..ok }, "t_u_s / t_q_s"),
            (LoopParams { tau1_s: -1.0, ..ok }, "tau1_s"),
            (
                LoopParams {
                    tau2_s: -0.79,
                    ..ok
                },
                "tau2_s",
            ),
            (LoopParams { t_f_s: -0.1, ..ok }, "t_f_s"),
            (
                LoopParams {
                    t_q_s: f64::NAN,
                    ..ok
                },
                "t_q_s",
            ),
            (
                LoopParams {
                    k_per_s2: 0.0,
                    ..ok
                },
                "k_per_s2",
            ),
        ];
        for (p, field) in cases {
            let e = analyse_loop(&p).unwrap_err();
            assert!(e.starts_with(field), "{p:?}: {e}");
            let e2 = open_loop_response(&p, 1.0).unwrap_err();
            assert_eq!(e, e2);
        }
        // Integer ratio within 1e-9 is accepted (floating-point T_q).
        assert!(
            analyse_loop(&LoopParams {
                t_q_s: 0.1,
                t_u_s: 0.3,
                ..ok
            })
            .is_ok()
        );
        assert!(
            open_loop_response(&ok, -1.0)
                .unwrap_err()
                .contains("omega_rad_s")
        );
    }
}
