//! The digital attitude law — SPEC §5 (EO eq. 2, RV eq. 7).
//!
//! Per axis `i`, with `d_u = 2/T_u`:
//!
//! ```text
//! a_i = (d_u τ1i − 1)/(d_u τ1i + 1),  b_i = (d_u τ2i − 1)/(d_u τ2i + 1)
//! p_i = (1 − b_i)/(1 − a_i),          c_i = p_i (b_i − a_i)
//! g_{k+1} = B g_k + C ε^f_k
//! m̃_k     = K (g_k + P ε^f_k)
//! M^g_k   = ω_k × G_k + J (C_ek ω̇^p_k + [C_ek ω^p_k ×] ω_k + m̃_k),  G_k = J ω_k + H_k
//! ```
//!
//! `p + c/(z − b) = p (z − a)/(z − b)` is the Tustin image of the lead network
//! `(1 + τ1 s)/(1 + τ2 s)` at unit DC gain, so the DC gain from `ε` to `m̃` is `k_i`
//! (SPEC §5 **Reading** `m̃ = K (g + P ε)`). `m̃` is an angular-acceleration command
//! (rad/s²); `M^g` is the torque the body must receive (N·m, body axes).
use super::inertia::validate_inertia;
use crate::error::positive;
use crate::{Mat3, ParamError, Vec3, finite};

/// Tuning and plant data of the law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeLawParams {
    /// Control period `T_u` (s).
    pub t_u_s: f64,
    /// Lead time constants `τ1i` (s), per body axis.
    pub tau1_s: [f64; 3],
    /// Lag time constants `τ2i` (s), per body axis.
    pub tau2_s: [f64; 3],
    /// Gains `k_i` (s⁻²): DC stiffness from `ε` to `m̃`.
    pub k_per_s2: [f64; 3],
    /// Inertia `J` about the pole O, body axes (kg·m²).
    pub inertia_kg_m2: Mat3,
}

impl AttitudeLawParams {
    /// The EO default tuning at `T_u = 0.25 s`: crossover near 0.4 rad/s with a
    /// lead ratio τ1/τ2 = 10 centred on it (`τ2 = 1/(ω_c √10)`, `k = ω_c²/√10`).
    /// See `sim::analysis::attitude_loop` for the margins of the sampled loop.
    pub fn eo_default(inertia_kg_m2: Mat3) -> Self {
        let tau2 = 0.79;
        let tau1 = 7.9;
        let k = 0.0506;
        Self {
            t_u_s: 0.25,
            tau1_s: [tau1; 3],
            tau2_s: [tau2; 3],
            k_per_s2: [k; 3],
            inertia_kg_m2,
        }
    }
}

/// The discrete coefficients `a, b, p, c` of one axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LawCoefficients {
    /// Zero of the lead network in z, `a`.
    pub a: f64,
    /// Pole of the lead network in z, `b`.
    pub b: f64,
    /// Direct gain `p = (1 − b)/(1 − a)`.
    pub p: f64,
    /// State-input gain `c = p (b − a)`.
    pub c: f64,
}

impl LawCoefficients {
    /// Coefficients from `T_u`, `τ1`, `τ2` (all validated > 0 by the caller).
    pub fn from_time_constants(t_u_s: f64, tau1_s: f64, tau2_s: f64) -> Self {
        let d_u = 2.0 / t_u_s;
        let a = (d_u * tau1_s - 1.0) / (d_u * tau1_s + 1.0);
        let b = (d_u * tau2_s - 1.0) / (d_u * tau2_s + 1.0);
        // a < 1 for every τ1 > 0, so 1 − a > 0.
        let p = (1.0 - b) / (1.0 - a);
        Self {
            a,
            b,
            p,
            c: p * (b - a),
        }
    }
}

/// One control instant's inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeLawInput {
    /// Filtered error `ε^f_k = −δφ` (rad, body axes).
    pub eps_f_rad: Vec3,
    /// Body rate `ω_k` (rad/s, body axes).
    pub omega_body_rad_s: Vec3,
    /// Actuator momentum `H_k` (N·m·s, body axes).
    pub h_body_nms: Vec3,
    /// `C_ek`: guidance frame → body.
    pub c_e: Mat3,
    /// Guidance rate `ω^p_k` (rad/s, guidance axes).
    pub omega_target_rad_s: Vec3,
    /// Guidance acceleration `ω̇^p_k` (rad/s², guidance axes).
    pub omega_dot_target_rad_s2: Vec3,
}

/// One control instant's outputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeLawOutput {
    /// `m̃_k` (rad/s²).
    pub m_tilde_rad_s2: Vec3,
    /// `M^g_k`: torque required on the body (N·m, body axes).
    pub torque_body_nm: Vec3,
}

/// The law with its state `g`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeLaw {
    coeff: [LawCoefficients; 3],
    k: Vec3,
    inertia: Mat3,
    g: Vec3,
}

fn per_axis<T: Copy>(
    a: [T; 3],
    f: impl Fn(T, usize) -> Result<f64, ParamError>,
) -> Result<[f64; 3], ParamError> {
    let [x, y, z] = a;
    Ok([f(x, 0)?, f(y, 1)?, f(z, 2)?])
}

const TAU1: [&str; 3] = ["tau1_s[0]", "tau1_s[1]", "tau1_s[2]"];
const TAU2: [&str; 3] = ["tau2_s[0]", "tau2_s[1]", "tau2_s[2]"];
const GAIN: [&str; 3] = ["k_per_s2[0]", "k_per_s2[1]", "k_per_s2[2]"];

fn name(names: &[&'static str; 3], i: usize) -> &'static str {
    names.get(i).copied().unwrap_or("axis")
}

impl AttitudeLaw {
    /// Validates the parameters (all finite and > 0, `J` symmetric positive definite)
    /// and precomputes `a, b, p, c` per axis.
    pub fn new(params: &AttitudeLawParams) -> Result<Self, ParamError> {
        let t_u = positive("t_u_s", params.t_u_s)?;
        let tau1 = per_axis(params.tau1_s, |x, i| positive(name(&TAU1, i), x))?;
        let tau2 = per_axis(params.tau2_s, |x, i| positive(name(&TAU2, i), x))?;
        let k = per_axis(params.k_per_s2, |x, i| positive(name(&GAIN, i), x))?;
        validate_inertia(&params.inertia_kg_m2)?;
        let [t1x, t1y, t1z] = tau1;
        let [t2x, t2y, t2z] = tau2;
        Ok(Self {
            coeff: [
                LawCoefficients::from_time_constants(t_u, t1x, t2x),
                LawCoefficients::from_time_constants(t_u, t1y, t2y),
                LawCoefficients::from_time_constants(t_u, t1z, t2z),
            ],
            k: Vec3::from(k),
            inertia: params.inertia_kg_m2,
            g: Vec3::zeros(),
        })
    }

    /// Per-axis coefficients `a, b, p, c`.
    pub fn coefficients(&self) -> [LawCoefficients; 3] {
        self.coeff
    }

    /// The working variable `g_k`.
    pub fn state(&self) -> Vec3 {
        self.g
    }

    /// Resets `g` to zero (mode change).
    pub fn reset(&mut self) {
        self.g = Vec3::zeros();
    }

    fn diag(&self, f: impl Fn(&LawCoefficients) -> f64) -> Vec3 {
        let [x, y, z] = &self.coeff;
        Vec3::new(f(x), f(y), f(z))
    }

    /// One control instant. Returns `None` (state untouched) when an input is not
    /// finite; the executive then flags the frame and commands its safe output.
    pub fn step(&mut self, input: &AttitudeLawInput) -> Option<AttitudeLawOutput> {
        let ok = finite::vec3(&input.eps_f_rad)
            && finite::vec3(&input.omega_body_rad_s)
            && finite::vec3(&input.h_body_nms)
            && finite::mat3(&input.c_e)
            && finite::vec3(&input.omega_target_rad_s)
            && finite::vec3(&input.omega_dot_target_rad_s2);
        if !ok {
            return None;
        }
        let eps = input.eps_f_rad;
        let p = self.diag(|c| c.p);
        let b = self.diag(|c| c.b);
        let c = self.diag(|c| c.c);
        let g_prev = self.g;
        let m_tilde = self.k.component_mul(&(self.g + p.component_mul(&eps)));
        self.g = b.component_mul(&self.g) + c.component_mul(&eps);

        let omega = input.omega_body_rad_s;
        let g_total = self.inertia * omega + input.h_body_nms;
        let omega_p_body = input.c_e * input.omega_target_rad_s;
        let accel =
            input.c_e * input.omega_dot_target_rad_s2 + omega_p_body.cross(&omega) + m_tilde;
        let torque = omega.cross(&g_total) + self.inertia * accel;
        if !(finite::vec3(&torque) && finite::vec3(&m_tilde)) {
            // Overflow from absurd (finite) inputs: refuse, keep the previous state.
            self.g = g_prev;
            return None;
        }
        Some(AttitudeLawOutput {
            m_tilde_rad_s2: m_tilde,
            torque_body_nm: torque,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn params() -> AttitudeLawParams {
        AttitudeLawParams::eo_default(Mat3::from_diagonal(&Vec3::new(1200.0, 1000.0, 800.0)))
    }

    #[test]
    fn coefficients_are_the_tustin_lead_network() {
        // Tustin: (1 + τ1 s)/(1 + τ2 s) with s = d(z−1)/(z+1) equals
        // ((1 + dτ1)/(1 + dτ2)) (z − a)/(z − b); check p and the value at an arbitrary z.
        let (t_u, tau1, tau2) = (0.25, 3.0, 0.5);
        let co = LawCoefficients::from_time_constants(t_u, tau1, tau2);
        let d = 2.0 / t_u;
        assert_relative_eq!(co.p, (1.0 + d * tau1) / (1.0 + d * tau2), epsilon = 1e-14);
        let z = 1.7;
        let s = d * (z - 1.0) / (z + 1.0);
        let analog = (1.0 + tau1 * s) / (1.0 + tau2 * s);
        let digital = co.p + co.c / (z - co.b);
        assert_relative_eq!(digital, analog, epsilon = 1e-13);
    }

    #[test]
    fn dc_gain_from_eps_to_m_tilde_is_k() {
        // Constant ε: g converges to c ε/(1 − b) and m̃ → k (c/(1 − b) + p) ε = k ε.
        let mut law = AttitudeLaw::new(&params()).unwrap();
        let eps = Vec3::new(1e-3, -2e-3, 5e-4);
        let input = AttitudeLawInput {
            eps_f_rad: eps,
            omega_body_rad_s: Vec3::zeros(),
            h_body_nms: Vec3::zeros(),
            c_e: Mat3::identity(),
            omega_target_rad_s: Vec3::zeros(),
            omega_dot_target_rad_s2: Vec3::zeros(),
        };
        let mut out = law.step(&input).unwrap();
        for _ in 0..2000 {
            out = law.step(&input).unwrap();
        }
        let k = params().k_per_s2;
        assert_relative_eq!(
            out.m_tilde_rad_s2,
            Vec3::new(k[0] * eps.x, k[1] * eps.y, k[2] * eps.z),
            epsilon = 1e-15
        );
    }

    #[test]
    fn gyroscopic_feedforward_cancels_the_body_coupling() {
        // ε = 0, no guidance motion: M^g = ω × (Jω + H) exactly.
        let mut law = AttitudeLaw::new(&params()).unwrap();
        let omega = Vec3::new(0.01, -0.02, 0.005);
        let h = Vec3::new(2.5, 0.4, 0.8);
        let out = law
            .step(&AttitudeLawInput {
                eps_f_rad: Vec3::zeros(),
                omega_body_rad_s: omega,
                h_body_nms: h,
                c_e: Mat3::identity(),
                omega_target_rad_s: Vec3::zeros(),
                omega_dot_target_rad_s2: Vec3::zeros(),
            })
            .unwrap();
        let j = params().inertia_kg_m2;
        assert_relative_eq!(
            out.torque_body_nm,
            omega.cross(&(j * omega + h)),
            epsilon = 1e-15
        );
    }

    #[test]
    fn bad_parameters_are_rejected_with_the_field_name() {
        let mut p = params();
        p.tau2_s[1] = -1.0;
        assert_eq!(
            AttitudeLaw::new(&p).err().map(|e| e.field),
            Some("tau2_s[1]")
        );
        let mut p = params();
        p.inertia_kg_m2.m12 = 5.0;
        assert_eq!(
            AttitudeLaw::new(&p).err().map(|e| e.field),
            Some("inertia_kg_m2")
        );
        let mut p = params();
        p.inertia_kg_m2.m33 = -800.0;
        assert!(AttitudeLaw::new(&p).is_err());
        let mut p = params();
        p.t_u_s = f64::NAN;
        assert!(AttitudeLaw::new(&p).is_err());
    }

    #[test]
    fn non_finite_input_is_refused_and_state_kept() {
        let mut law = AttitudeLaw::new(&params()).unwrap();
        let input = AttitudeLawInput {
            eps_f_rad: Vec3::new(f64::NAN, 0.0, 0.0),
            omega_body_rad_s: Vec3::zeros(),
            h_body_nms: Vec3::zeros(),
            c_e: Mat3::identity(),
            omega_target_rad_s: Vec3::zeros(),
            omega_dot_target_rad_s2: Vec3::zeros(),
        };
        assert!(law.step(&input).is_none());
        assert_eq!(law.state(), Vec3::zeros());
    }
}
