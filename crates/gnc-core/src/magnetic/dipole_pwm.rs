//! The magnetorquer dipole PWM — SPEC §4 (EO), in the form of the SPEC §3 PWM.
//!
//! Each body axis i is either off or at full dipole `s_i l^m`. For the plan made at
//! `t_r = r T_u^m`, with command delay `T_zu^m`:
//!
//! ```text
//! l_i(t) = s_i l^m   for t ∈ [t_r + T_zu^m, t_r + T_zu^m + τ_i),   0 otherwise
//! L^m(t) = Σ_i l_i(t) e_i,   M^m(t) = L^m(t) × B(t)   (physical law m × B, SPEC §4 Reading)
//! ```
//!
//! The delay shifts the whole period: the plan of period r governs
//! `[t_r + T_zu^m, t_{r+1} + T_zu^m)`, so with `0 ≤ τ_i ≤ T_u^m` and `T_zu^m < T_u^m` the
//! windows of successive periods never overlap (a window may end after `t_{r+1}`; the
//! executive keeps plan r until `t_{r+1} + T_zu^m`). With `B` held over the windows the
//! delivered torque impulse is `(Σ_i s_i l^m τ_i e_i) × B`.
use super::unloading::UnloadingPlan;
use crate::discrete::sign;
use crate::error::{non_negative, positive};
use crate::{ParamError, Vec3};

/// Dipole PWM with `l^m`, `T_u^m`, `T_zu^m`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DipolePwm {
    dipole_max_am2: f64,
    period_s: f64,
    delay_s: f64,
}

impl DipolePwm {
    /// `dipole_max_am2 = l^m > 0` (A·m², per axis), `period_s = T_u^m > 0` (s),
    /// `delay_s = T_zu^m ∈ [0, T_u^m)` (s); `l^m T_u^m` must be finite.
    pub fn new(dipole_max_am2: f64, period_s: f64, delay_s: f64) -> Result<Self, ParamError> {
        let l = positive("dipole_max_am2", dipole_max_am2)?;
        let t = positive("period_s", period_s)?;
        let d = non_negative("delay_s", delay_s)?;
        if d >= t {
            return Err(ParamError::new("delay_s", d, "0 <= delay_s < period_s"));
        }
        if !(l * t).is_finite() {
            return Err(ParamError::new(
                "dipole_max_am2",
                l,
                "dipole_max_am2 * period_s finite",
            ));
        }
        Ok(Self {
            dipole_max_am2: l,
            period_s: t,
            delay_s: d,
        })
    }

    /// `l^m` (A·m²).
    pub fn dipole_max_am2(&self) -> f64 {
        self.dipole_max_am2
    }

    /// `T_u^m` (s).
    pub fn period_s(&self) -> f64 {
        self.period_s
    }

    /// `T_zu^m` (s).
    pub fn delay_s(&self) -> f64 {
        self.delay_s
    }

    /// Sign and on-time of each axis as executed: the plan's fields screened so that the
    /// hardware bounds hold whatever the plan holds (its fields are public): `Sign s_i`,
    /// and `τ_i` clamped to `[0, T_u^m]` (a NaN on-time gives 0).
    fn axes(&self, plan: &UnloadingPlan) -> [(f64, f64); 3] {
        let [s0, s1, s2] = plan.signs;
        let [t0, t1, t2] = plan.on_times_s;
        let tau = |t: f64| {
            if t > 0.0 { t.min(self.period_s) } else { 0.0 }
        };
        [
            (sign(s0), tau(t0)),
            (sign(s1), tau(t1)),
            (sign(s2), tau(t2)),
        ]
    }

    /// The dipole level of each axis while on, `Σ_i s_i l^m e_i` (A·m²).
    pub fn dipole_level_am2(&self, plan: &UnloadingPlan) -> Vec3 {
        let [(s0, _), (s1, _), (s2, _)] = self.axes(plan);
        Vec3::new(s0, s1, s2) * self.dipole_max_am2
    }

    /// The dipole impulse the PWM delivers over the period, `Σ_i s_i l^m τ_i e_i` (A·m²·s).
    pub fn dipole_impulse_am2s(&self, plan: &UnloadingPlan) -> Vec3 {
        let [(s0, t0), (s1, t1), (s2, t2)] = self.axes(plan);
        Vec3::new(s0 * t0, s1 * t1, s2 * t2) * self.dipole_max_am2
    }

    /// The on/off edges `(t_r + T_zu^m, t_r + T_zu^m + τ_i)` of each axis (s), `None` when
    /// the axis stays off (zero sign or on-time, or a non-finite `t_r`). The window is
    /// half-open: [`dipole_at`](Self::dipole_at) is non-zero on axis i exactly for
    /// `t ∈ [on, off)`, so a simulator can stop its integrator at these edges.
    pub fn windows(&self, plan: &UnloadingPlan, t_r_s: f64) -> [Option<(f64, f64)>; 3] {
        let on = t_r_s + self.delay_s;
        self.axes(plan).map(|(s, tau)| {
            let off = on + tau;
            (on.is_finite() && off.is_finite() && s != 0.0 && off > on).then_some((on, off))
        })
    }

    /// The dipole `L^m(t)` (A·m², body axes) commanded by `plan` (made at `t_r_s`):
    /// `s_i l^m` on axis i for `t ∈ [t_r + T_zu^m, t_r + T_zu^m + τ_i)`, else 0 on that axis.
    /// Every component satisfies `|l_i| ≤ l^m`; a NaN time gives zero.
    pub fn dipole_at(&self, plan: &UnloadingPlan, t_s: f64, t_r_s: f64) -> Vec3 {
        let [w0, w1, w2] = self.windows(plan, t_r_s);
        let level = self.dipole_level_am2(plan);
        let on = |w: Option<(f64, f64)>| match w {
            Some((a, b)) if t_s >= a && t_s < b => 1.0,
            _ => 0.0,
        };
        Vec3::new(level.x * on(w0), level.y * on(w1), level.z * on(w2))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::magnetic::MagneticUnloading;

    #[test]
    fn windows_and_levels() {
        let u = MagneticUnloading::new(50.0, 32.0, 0.5).unwrap();
        let pwm = u.pwm();
        let b = Vec3::new(0.0, 0.0, 4e-5);
        // M^pm = (−0.01, 0, 0) → L^mp = (0, −250, 0), τ_y = 5 s.
        let p = u.plan(&Vec3::new(0.01, 0.0, 0.0), &b);
        let w = pwm.windows(&p, 64.0);
        assert_eq!(w[0], None);
        assert_eq!(w[2], None);
        let (on, off) = w[1].unwrap();
        assert_eq!(on, 64.5);
        assert!((off - 69.5).abs() < 1e-12);
        assert_eq!(pwm.dipole_at(&p, 64.4, 64.0), Vec3::zeros());
        assert_eq!(pwm.dipole_at(&p, on, 64.0), Vec3::new(0.0, -50.0, 0.0));
        assert_eq!(pwm.dipole_at(&p, 69.0, 64.0), Vec3::new(0.0, -50.0, 0.0));
        assert_eq!(pwm.dipole_at(&p, off, 64.0), Vec3::zeros());
        assert_eq!(pwm.dipole_at(&p, f64::NAN, 64.0), Vec3::zeros());
        assert_eq!(pwm.windows(&p, f64::NAN), [None; 3]);
    }

    #[test]
    fn tampered_plan_is_screened() {
        let u = MagneticUnloading::new(50.0, 32.0, 0.0).unwrap();
        let pwm = u.pwm();
        let mut p = UnloadingPlan::INVALID;
        p.signs = [7.0, f64::NAN, -3.0];
        p.on_times_s = [100.0, 5.0, f64::NAN];
        let w = pwm.windows(&p, 0.0);
        assert_eq!(w, [Some((0.0, 32.0)), None, None]);
        assert_eq!(pwm.dipole_at(&p, 1.0, 0.0), Vec3::new(50.0, 0.0, 0.0));
        assert_eq!(pwm.dipole_impulse_am2s(&p), Vec3::new(1600.0, 0.0, 0.0));
    }
}
