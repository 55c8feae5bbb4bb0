//! The magnetic momentum-unloading law of one PWM period — SPEC §4 (EO).
//!
//! At `t_r = r T_u^m`, given the required decrease `H_r^a` of the accumulated cluster
//! momentum and the induction `B_r` (body axes, e.g. the field predicted for the middle of
//! the period):
//!
//! ```text
//! M_r^p  = −H_r^a                                   required torque impulse (N·m·s)
//! b_r    = B_r/|B_r|,  m_r = −H_r^a/|H_r^a|,  κ = ⟨b_r, m_r⟩
//! M_r^pm = b_r × (M_r^p × b_r)                      ⊥ B: magnetorquers
//! M_r^pe = b_r ⟨M_r^p, b_r⟩                         ∥ B: thrusters
//! |κ| ≤ cos(π/3) = 1/2  →  thrusters are not used
//! L_r^mp = b_r × M_r^pm / |B_r|                     dipole impulse (A·m²·s)
//! s_ir = Sign l_ir^mp,  τ̃_ir = |l_ir^mp| / l^m
//! max_i τ̃_ir > T_u^m  →  τ_ir = T_u^m τ̃_ir / max_i τ̃_ir    (direction kept)
//! ```
//!
//! **Torque convention** (SPEC §4 Reading): `M^m = L^m × B`, the physical law `m × B`
//! (EO prints `−L^m × V`). Check of the dipole impulse: with `M_r^pm ⊥ b_r`,
//! `L_r^mp × B_r = (b_r × M_r^pm) × b_r = M_r^pm ⟨b_r, b_r⟩ − b_r ⟨b_r, M_r^pm⟩ = M_r^pm`.
//! The attitude loop holds the body, so the cluster absorbs the torque,
//! `ΔH_cluster = +∫ M^m dt = M_r^pm` (unscaled), i.e. the cluster loses the part of
//! `H_r^a` perpendicular to `B_r`.
//!
//! **What is not realised.** When `|κ| ≤ 1/2` the parallel part `M_r^pe` is reported but
//! [`UnloadingPlan::use_thrusters`] is false: it is simply not realised this period — it
//! stays in the cluster, is part of the next period's `H_{r+1}^a`, and becomes (partly)
//! perpendicular to `B` as the field turns along the orbit. Likewise, when the on-times are
//! scaled, `(1 − scale) M_r^pm` stays in the cluster.
use super::dipole_pwm::DipolePwm;
use crate::discrete::sign;
use crate::{ParamError, Vec3, finite};

/// `cos(π/3)`: above this `|κ|` the part of `M_r^p` parallel to `B` goes to the thrusters.
pub const KAPPA_THRUSTER_THRESHOLD: f64 = 0.5;

/// Flags of one plan.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UnloadingFlags {
    /// The inputs could not be used (non-finite `H` or `B`, `B = 0`, or values so extreme
    /// that the arithmetic overflows): the plan is all zeros, nothing is commanded.
    pub invalid_input: bool,
    /// `max_i τ̃_i > T_u^m`: the on-times were scaled down by [`UnloadingPlan::scale`]
    /// (direction of the dipole impulse kept, magnitude reduced).
    pub scaled: bool,
}

/// The unloading plan of one period (SPEC §4), body axes throughout.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnloadingPlan {
    /// `κ = ⟨b_r, m_r⟩ ∈ [−1, 1]`: cosine of the angle between `B` and the required torque
    /// impulse (0 when `H_r^a = 0`).
    pub kappa: f64,
    /// `M_r^p = −H_r^a` (N·m·s): the required torque impulse.
    pub torque_impulse_nms: Vec3,
    /// `M_r^pm = b_r × (M_r^p × b_r)` (N·m·s): the part `⊥ B`, for the magnetorquers.
    pub torque_impulse_mag_nms: Vec3,
    /// `M_r^pe = b_r ⟨M_r^p, b_r⟩` (N·m·s): the part `∥ B`. A torque impulse for the thruster
    /// allocator (SPEC §3) when [`use_thrusters`](Self::use_thrusters); otherwise not
    /// realised this period (it stays in the cluster).
    pub torque_impulse_thr_nms: Vec3,
    /// `|κ| > 1/2`: hand [`torque_impulse_thr_nms`](Self::torque_impulse_thr_nms) to the
    /// thrusters.
    pub use_thrusters: bool,
    /// `L_r^mp = b_r × M_r^pm / |B_r|` (A·m²·s): the dipole impulse before any scaling.
    pub dipole_impulse_am2s: Vec3,
    /// `s_i = Sign l_i^mp ∈ {−1, 0, 1}` per body axis.
    pub signs: [f64; 3],
    /// `τ_i ∈ [0, T_u^m]` (s): the on-time of axis i at full dipole `s_i l^m`.
    pub on_times_s: [f64; 3],
    /// `τ_i = scale · τ̃_i`: `1` when not scaled, `T_u^m / max_i τ̃_i < 1` when scaled, `0`
    /// for an invalid input (nothing is delivered).
    pub scale: f64,
    /// What the plan delivers with `B` constant over the windows:
    /// `(Σ_i s_i l^m τ_i e_i) × B_r` (N·m·s) — equal to `scale · M_r^pm` up to round-off.
    pub expected_torque_impulse_nms: Vec3,
    /// Flags.
    pub flags: UnloadingFlags,
}

impl UnloadingPlan {
    /// The safe plan for unusable input: zero everything, flagged.
    pub const INVALID: Self = Self {
        kappa: 0.0,
        torque_impulse_nms: Vec3::new(0.0, 0.0, 0.0),
        torque_impulse_mag_nms: Vec3::new(0.0, 0.0, 0.0),
        torque_impulse_thr_nms: Vec3::new(0.0, 0.0, 0.0),
        use_thrusters: false,
        dipole_impulse_am2s: Vec3::new(0.0, 0.0, 0.0),
        signs: [0.0; 3],
        on_times_s: [0.0; 3],
        scale: 0.0,
        expected_torque_impulse_nms: Vec3::new(0.0, 0.0, 0.0),
        flags: UnloadingFlags {
            invalid_input: true,
            scaled: false,
        },
    };

    /// The torque impulse to pass to the thruster allocator this period: `M_r^pe` when
    /// [`use_thrusters`](Self::use_thrusters), else zero.
    pub fn thruster_demand_nms(&self) -> Vec3 {
        if self.use_thrusters {
            self.torque_impulse_thr_nms
        } else {
            Vec3::zeros()
        }
    }

    fn is_finite(&self) -> bool {
        self.kappa.is_finite()
            && finite::vec3(&self.torque_impulse_nms)
            && finite::vec3(&self.torque_impulse_mag_nms)
            && finite::vec3(&self.torque_impulse_thr_nms)
            && finite::vec3(&self.dipole_impulse_am2s)
            && self.on_times_s.iter().all(|t| t.is_finite())
            && self.scale.is_finite()
            && finite::vec3(&self.expected_torque_impulse_nms)
    }
}

/// `v/|v|`, computed on `v / max_i |v_i|` so that neither tiny nor huge finite components
/// underflow or overflow; `None` for a zero or non-finite `v`.
fn unit(v: &Vec3) -> Option<Vec3> {
    unit_and_norm(v).map(|(u, _)| u)
}

/// `(v/|v|, |v|)` by the same scaling as [`unit`], with one division.
fn unit_and_norm(v: &Vec3) -> Option<(Vec3, f64)> {
    let s = v.x.abs().max(v.y.abs()).max(v.z.abs());
    if !(s.is_finite() && s > 0.0) {
        return None;
    }
    let w = v * (1.0 / s);
    let wn = w.norm();
    let u = w * (1.0 / wn);
    let n = s * wn;
    (finite::vec3(&u) && n.is_finite() && n > 0.0).then_some((u, n))
}

/// The unloading law with its parameters `l^m`, `T_u^m`, `T_zu^m` (SPEC §4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MagneticUnloading {
    pwm: DipolePwm,
}

impl MagneticUnloading {
    /// `dipole_max_am2 = l^m > 0` (A·m², per axis), `period_s = T_u^m > 0` (s),
    /// `delay_s = T_zu^m ∈ [0, T_u^m)` (s); `l^m T_u^m` must be finite.
    pub fn new(dipole_max_am2: f64, period_s: f64, delay_s: f64) -> Result<Self, ParamError> {
        Ok(Self {
            pwm: DipolePwm::new(dipole_max_am2, period_s, delay_s)?,
        })
    }

    /// `l^m` (A·m²).
    pub fn dipole_max_am2(&self) -> f64 {
        self.pwm.dipole_max_am2()
    }

    /// `T_u^m` (s).
    pub fn period_s(&self) -> f64 {
        self.pwm.period_s()
    }

    /// `T_zu^m` (s).
    pub fn delay_s(&self) -> f64 {
        self.pwm.delay_s()
    }

    /// The dipole PWM with the same `l^m`, `T_u^m`, `T_zu^m`, to execute the plans.
    pub fn pwm(&self) -> DipolePwm {
        self.pwm
    }

    /// The plan of one period (SPEC §4): `h_excess_body_nms = H_r^a`, the required decrease
    /// of the cluster momentum (N·m·s), and `b_body_t = B_r` (T), both in body axes.
    ///
    /// Never panics and never returns NaN: non-finite `H`, non-finite or zero `B`, or an
    /// overflow gives [`UnloadingPlan::INVALID`] (zero on-times, flagged). `H = 0` gives a
    /// valid plan with zero on-times and `κ = 0`.
    pub fn plan(&self, h_excess_body_nms: &Vec3, b_body_t: &Vec3) -> UnloadingPlan {
        if !(finite::vec3(h_excess_body_nms) && finite::vec3(b_body_t)) {
            return UnloadingPlan::INVALID;
        }
        let Some((b_hat, b_norm)) = unit_and_norm(b_body_t) else {
            return UnloadingPlan::INVALID;
        };
        let l_max = self.pwm.dipole_max_am2();
        let period = self.pwm.period_s();

        // M^p = −H^a; κ = ⟨b, m⟩ with m = M^p/|M^p| (0 when M^p = 0).
        let m_p = -h_excess_body_nms;
        let kappa = unit(&m_p).map_or(0.0, |m_hat| b_hat.dot(&m_hat).clamp(-1.0, 1.0));

        // Split: ⊥ B for the magnetorquers, ∥ B for the thrusters.
        let m_pm = b_hat.cross(&m_p.cross(&b_hat));
        let m_pe = b_hat * m_p.dot(&b_hat);
        let use_thrusters = kappa.abs() > KAPPA_THRUSTER_THRESHOLD;

        // Dipole impulse, signs and unscaled on-times.
        let l_mp = b_hat.cross(&m_pm) * (1.0 / b_norm);
        let signs = [sign(l_mp.x), sign(l_mp.y), sign(l_mp.z)];
        let inv_l = 1.0 / l_max;
        let tilde = [
            l_mp.x.abs() * inv_l,
            l_mp.y.abs() * inv_l,
            l_mp.z.abs() * inv_l,
        ];
        let tilde_max = tilde[0].max(tilde[1]).max(tilde[2]);
        let (scale, scaled) = if tilde_max > period {
            (period / tilde_max, true)
        } else {
            (1.0, false)
        };
        // min(T_u^m) guards the 1-ulp overshoot of T_u^m τ̃_max / τ̃_max.
        let on_times_s = tilde.map(|t| (t * scale).min(period));

        let mut plan = UnloadingPlan {
            kappa,
            torque_impulse_nms: m_p,
            torque_impulse_mag_nms: m_pm,
            torque_impulse_thr_nms: m_pe,
            use_thrusters,
            dipole_impulse_am2s: l_mp,
            signs,
            on_times_s,
            scale,
            expected_torque_impulse_nms: Vec3::zeros(),
            flags: UnloadingFlags {
                invalid_input: false,
                scaled,
            },
        };
        plan.expected_torque_impulse_nms = self.pwm.dipole_impulse_am2s(&plan).cross(b_body_t);
        if plan.is_finite() {
            plan
        } else {
            UnloadingPlan::INVALID
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law() -> MagneticUnloading {
        MagneticUnloading::new(50.0, 32.0, 0.5).unwrap()
    }

    #[test]
    fn parameters_are_validated() {
        assert!(MagneticUnloading::new(0.0, 32.0, 0.0).is_err());
        assert!(MagneticUnloading::new(f64::NAN, 32.0, 0.0).is_err());
        assert!(MagneticUnloading::new(50.0, -1.0, 0.0).is_err());
        assert!(MagneticUnloading::new(50.0, 32.0, -0.1).is_err());
        assert!(MagneticUnloading::new(50.0, 32.0, 32.0).is_err());
        assert!(MagneticUnloading::new(1e300, 1e300, 0.0).is_err());
        let u = MagneticUnloading::new(50.0, 32.0, 0.0).unwrap();
        assert_eq!(
            (u.dipole_max_am2(), u.period_s(), u.delay_s()),
            (50.0, 32.0, 0.0)
        );
    }

    #[test]
    fn hand_example_unscaled() {
        // B along z, H^a = (0.01, 0, 0.02): M^p = (−0.01, 0, −0.02), M^pm = (−0.01, 0, 0),
        // M^pe = (0, 0, −0.02); κ = −0.02/|M^p| = −0.894 → thrusters.
        // L^mp = z × (−0.01, 0, 0) / 4e−5 = (0, −250, 0) A·m²·s → τ_y = 5 s, s_y = −1.
        let b = Vec3::new(0.0, 0.0, 4e-5);
        let p = law().plan(&Vec3::new(0.01, 0.0, 0.02), &b);
        assert!(!p.flags.invalid_input && !p.flags.scaled);
        assert!((p.kappa + 0.02 / 0.0005f64.sqrt()).abs() < 1e-12);
        assert!(p.use_thrusters);
        assert!((p.torque_impulse_mag_nms - Vec3::new(-0.01, 0.0, 0.0)).norm() < 1e-15);
        assert!((p.torque_impulse_thr_nms - Vec3::new(0.0, 0.0, -0.02)).norm() < 1e-15);
        assert_eq!(p.thruster_demand_nms(), p.torque_impulse_thr_nms);
        assert!((p.dipole_impulse_am2s - Vec3::new(0.0, -250.0, 0.0)).norm() < 1e-9);
        assert_eq!(p.signs, [0.0, -1.0, 0.0]);
        assert!((p.on_times_s[1] - 5.0).abs() < 1e-12);
        assert_eq!(p.scale, 1.0);
        // (−50 · 5 e_y) × B = −250 · 4e−5 (y × z) = (−0.01, 0, 0) = M^pm.
        assert!((p.expected_torque_impulse_nms - p.torque_impulse_mag_nms).norm() < 1e-15);
    }

    #[test]
    fn scaled_keeps_direction() {
        let b = Vec3::new(2e-5, -1e-5, 3e-5);
        let p = law().plan(&Vec3::new(2.5, 0.4, 0.8), &b);
        assert!(p.flags.scaled && p.scale < 1.0);
        let tmax = p.on_times_s.iter().copied().fold(0.0, f64::max);
        assert!((tmax - 32.0).abs() < 1e-12 && tmax <= 32.0);
        let e = p.expected_torque_impulse_nms;
        let m = p.torque_impulse_mag_nms;
        assert!(e.cross(&m).norm() <= 1e-12 * m.norm_squared());
        assert!((e.norm() - p.scale * m.norm()).abs() <= 1e-12 * m.norm());
    }

    #[test]
    fn thrusters_off_below_half() {
        // M^p at 70° from B: κ = cos 70° < 1/2.
        let b = Vec3::new(0.0, 0.0, 3e-5);
        let a70 = 70f64.to_radians();
        let p = law().plan(&Vec3::new(-0.01 * a70.sin(), 0.0, -0.01 * a70.cos()), &b);
        assert!(p.kappa > 0.0 && p.kappa <= 0.5 && !p.use_thrusters);
        assert_eq!(p.thruster_demand_nms(), Vec3::zeros());
        assert!(p.torque_impulse_thr_nms.norm() > 0.0);
    }

    #[test]
    fn bad_and_zero_inputs() {
        let u = law();
        let b = Vec3::new(1e-5, 2e-5, 3e-5);
        let h = Vec3::new(1.0, 0.0, 0.0);
        for (h, b) in [
            (h, Vec3::zeros()),
            (h, Vec3::new(f64::NAN, 0.0, 0.0)),
            (h, Vec3::new(f64::INFINITY, 0.0, 0.0)),
            (Vec3::new(f64::NAN, 0.0, 0.0), b),
            (Vec3::new(0.0, f64::NEG_INFINITY, 0.0), b),
            (Vec3::new(1e308, 1e308, 0.0), b),
            (h, Vec3::new(0.0, 1e-320, 0.0)),
        ] {
            let p = u.plan(&h, &b);
            assert!(p.flags.invalid_input, "{h:?} {b:?}");
            assert_eq!(p, UnloadingPlan::INVALID);
        }
        let p = u.plan(&Vec3::zeros(), &b);
        assert!(!p.flags.invalid_input && !p.flags.scaled && !p.use_thrusters);
        assert_eq!(p.on_times_s, [0.0; 3]);
        assert_eq!(p.kappa, 0.0);
        assert_eq!(p.expected_torque_impulse_nms, Vec3::zeros());
        // Tiny but non-zero H: κ still defined (no underflow in the normalisation).
        let p = u.plan(&Vec3::new(0.0, 0.0, -1e-200), &Vec3::new(0.0, 0.0, 3e-5));
        assert!((p.kappa - 1.0).abs() < 1e-15 && !p.flags.invalid_input);
    }
}
