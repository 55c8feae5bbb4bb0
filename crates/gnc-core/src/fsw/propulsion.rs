//! The propulsion executive: orbit-keeping thruster sessions (SPEC §3, §8) and magnetic
//! momentum unloading (SPEC §4), stepped once per minor frame beside the attitude
//! executive ([`super::Fsw`]).
//!
//! - **Burn sessions**: a session of `n` PWM periods `T_u^e` from `t_start` delivers the
//!   impulse `I` along the measured orbital velocity: each period asks the explicit
//!   allocator for `R^p = (I/n) C(Λ) v̂` (body axes) and `M^p = 0`, and the PWM gives each
//!   thruster its on-window `[t_r + T_zu^e, t_r + T_zu^e + τ_p)`.
//! - **Unloading**: every `T_u^m` in `[t_start, t_stop)`, the law plans the dipole for
//!   `H^a = H − H_target` with the measured field; when `|κ| > 1/2` the part of the torque
//!   impulse parallel to `B` goes to the thrusters (if fitted) in the same period.
use super::SensorPacket;
use crate::attitude::{dcm_from_quat, quat_normalize};
use crate::error::non_negative;
use crate::magnetic::{MagneticUnloading, UnloadingPlan};
use crate::thrusters::{Allocation, ExplicitAllocator, Pwm, ThrusterLayout};
use crate::{ParamError, Vec3, finite};

/// One orbit-keeping session.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BurnSession {
    /// First PWM period starts here (s).
    pub start_s: f64,
    /// Number of PWM periods.
    pub periods: u32,
    /// Total impulse along the orbital velocity (N·s; negative = retrograde).
    pub impulse_ns: f64,
}

/// Thruster subsystem configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrusterConfig {
    /// Geometry and `P^m`.
    pub layout: ThrusterLayout,
    /// PWM period `T_u^e` (s).
    pub period_s: f64,
    /// Minimum on-time `τ_m` (s).
    pub min_on_s: f64,
    /// Command delay `T_zu^e` (s).
    pub delay_s: f64,
    /// Thrusters known to have failed off (the allocator reallocates with the others).
    pub failed: [bool; 8],
}

/// Unloading configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnloadingConfig {
    /// `l^m` (A·m²).
    pub dipole_max_am2: f64,
    /// `T_u^m` (s).
    pub period_s: f64,
    /// `T_zu^m` (s).
    pub delay_s: f64,
    /// Active from (s).
    pub start_s: f64,
    /// Active until (s).
    pub stop_s: f64,
    /// Cluster momentum to unload to (N·m·s, body axes).
    pub h_target_body_nms: Vec3,
}

/// Configuration of the propulsion executive (up to 4 burn sessions, fixed size).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PropulsionParams {
    /// Thrusters, if fitted.
    pub thrusters: Option<ThrusterConfig>,
    /// Burn sessions (need thrusters).
    pub burns: [Option<BurnSession>; 4],
    /// Magnetic unloading, if fitted.
    pub unloading: Option<UnloadingConfig>,
}

/// A thruster command for one PWM period.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrusterCommand {
    /// Period start `t_r` (s).
    pub t_r_s: f64,
    /// Demanded force impulse `R^p` (N·s, body axes).
    pub impulse_force_body_ns: Vec3,
    /// Demanded torque impulse `M^p` (N·m·s, body axes).
    pub impulse_torque_body_nms: Vec3,
    /// The explicit allocation.
    pub allocation: Allocation,
    /// On-windows `[t_on, t_off)` per thruster.
    pub windows: [Option<(f64, f64)>; 8],
}

/// A magnetorquer command for one period.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DipoleCommand {
    /// Period start `t_r` (s).
    pub t_r_s: f64,
    /// The unloading plan.
    pub plan: UnloadingPlan,
    /// Per-axis `(t_on, t_off, sign)`.
    pub windows: [Option<(f64, f64, f64)>; 3],
}

/// Output of one minor frame: new commands when a period starts this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PropulsionOutput {
    /// New thruster command (hold it until the next one).
    pub thruster: Option<ThrusterCommand>,
    /// New dipole command.
    pub dipole: Option<DipoleCommand>,
    /// The packet could not be used (attitude, velocity or field invalid).
    pub invalid_input: bool,
}

/// The executive.
#[derive(Clone, Copy, Debug)]
pub struct Propulsion {
    params: PropulsionParams,
    allocator: Option<ExplicitAllocator>,
    pwm: Option<Pwm>,
    unloading: Option<MagneticUnloading>,
    thrusters_free_at_s: f64,
    next_dipole_period: u64,
    last_thruster: Option<ThrusterCommand>,
    last_dipole: Option<DipoleCommand>,
}

fn period_index(t_s: f64, start_s: f64, period_s: f64) -> f64 {
    (t_s - start_s) / period_s
}

impl Propulsion {
    /// Validates the configuration.
    pub fn new(params: &PropulsionParams) -> Result<Self, ParamError> {
        let (allocator, pwm) = match &params.thrusters {
            Some(t) => (
                Some(if t.failed.iter().any(|f| *f) {
                    ExplicitAllocator::new(&t.layout, t.period_s)?.with_failed(t.failed)?
                } else {
                    ExplicitAllocator::new(&t.layout, t.period_s)?
                }),
                Some(Pwm::new(t.period_s, t.min_on_s, t.delay_s)?),
            ),
            None => (None, None),
        };
        for b in params.burns.iter().flatten() {
            if allocator.is_none() {
                return Err(ParamError::new(
                    "burns",
                    b.start_s,
                    "burn sessions need thrusters",
                ));
            }
            non_negative("burns.start_s", b.start_s)?;
            if !b.impulse_ns.is_finite() || b.periods == 0 {
                return Err(ParamError::new(
                    "burns.periods",
                    f64::from(b.periods),
                    ">= 1 with a finite impulse",
                ));
            }
        }
        let unloading = match &params.unloading {
            Some(u) => {
                non_negative("unloading.start_s", u.start_s)?;
                if u.stop_s.is_nan() || u.stop_s < u.start_s || !finite::vec3(&u.h_target_body_nms)
                {
                    return Err(ParamError::new(
                        "unloading.stop_s",
                        u.stop_s,
                        ">= unloading.start_s, finite target",
                    ));
                }
                Some(MagneticUnloading::new(
                    u.dipole_max_am2,
                    u.period_s,
                    u.delay_s,
                )?)
            }
            None => None,
        };
        Ok(Self {
            params: *params,
            allocator,
            pwm,
            unloading,
            thrusters_free_at_s: f64::NEG_INFINITY,
            next_dipole_period: 0,
            last_thruster: None,
            last_dipole: None,
        })
    }

    /// Mean torque of the commanded windows over `[t0, t1)` (N·m, body axes): the
    /// magnetorquers' `L × B` with the measured field `b_body_t` and the thrusters'
    /// `Σ ρ_p × P_p`, each weighted by the fraction of `[t0, t1)` its window covers. The
    /// attitude executive takes it as feed-forward for the coming control period.
    pub fn mean_torque_body_nm(&self, t0_s: f64, t1_s: f64, b_body_t: &Vec3) -> Vec3 {
        let len = t1_s - t0_s;
        if !(len > 0.0 && len.is_finite()) {
            return Vec3::zeros();
        }
        let frac = |a: f64, b: f64| ((b.min(t1_s) - a.max(t0_s)) / len).max(0.0);
        let mut m = Vec3::zeros();
        if let (Some(d), Some(cfg)) = (&self.last_dipole, &self.params.unloading) {
            let mut l = Vec3::zeros();
            for (axis, w) in [Vec3::x(), Vec3::y(), Vec3::z()]
                .iter()
                .zip(d.windows.iter())
            {
                if let Some((a, b, s)) = w {
                    l += axis * (s * cfg.dipole_max_am2 * frac(*a, *b));
                }
            }
            m += l.cross(b_body_t);
        }
        if let (Some(c), Some(cfg)) = (&self.last_thruster, &self.params.thrusters) {
            let lay = &cfg.layout;
            let arms = lay
                .positions_body_m()
                .iter()
                .zip(lay.nozzle_dirs_body().iter());
            for ((w, failed), (rho, e)) in c.windows.iter().zip(cfg.failed.iter()).zip(arms) {
                if let Some((a, b)) = w
                    && !failed
                {
                    m += rho.cross(&(-e * lay.thrust_n())) * frac(*a, *b);
                }
            }
        }
        if finite::vec3(&m) { m } else { Vec3::zeros() }
    }

    /// One minor frame at `packet.t_s`.
    pub fn step(&mut self, packet: &SensorPacket) -> PropulsionOutput {
        let mut out = PropulsionOutput::default();
        let t = packet.t_s;
        let Some(q) = quat_normalize(&packet.q_body_eci) else {
            out.invalid_input = true;
            return out;
        };
        let c = dcm_from_quat(&q);

        // Magnetic unloading first: its parallel part may go to the thrusters.
        let mut torque_for_thrusters = Vec3::zeros();
        if let (Some(u), Some(cfg)) = (&self.unloading, &self.params.unloading) {
            let k = period_index(t, cfg.start_s, cfg.period_s);
            let kr = libm::round(k);
            if t >= cfg.start_s - 1e-9
                && t < cfg.stop_s
                && (k - kr).abs() < 1e-6
                && kr as u64 >= self.next_dipole_period
            {
                self.next_dipole_period = kr as u64 + 1;
                let plan = u.plan(
                    &(packet.h_body_nms - cfg.h_target_body_nms),
                    &packet.b_body_t,
                );
                if plan.flags.invalid_input {
                    out.invalid_input = true;
                }
                torque_for_thrusters = plan.thruster_demand_nms();
                let w = u.pwm().windows(&plan, t);
                let mut windows = [None; 3];
                for ((slot, win), s) in windows.iter_mut().zip(w.iter()).zip(plan.signs.iter()) {
                    *slot = win.map(|(a, b)| (a, b, *s));
                }
                out.dipole = Some(DipoleCommand {
                    t_r_s: t,
                    plan,
                    windows,
                });
                self.last_dipole = out.dipole;
            }
        }

        if let (Some(alloc), Some(pwm), Some(cfg)) =
            (&self.allocator, &self.pwm, &self.params.thrusters)
        {
            let mut force = Vec3::zeros();
            let mut due = torque_for_thrusters != Vec3::zeros();
            for b in self.params.burns.iter().flatten() {
                let k = period_index(t, b.start_s, cfg.period_s);
                let kr = libm::round(k);
                if (k - kr).abs() < 1e-6 && kr >= 0.0 && kr < f64::from(b.periods) {
                    let v = packet.v_eci_m_s;
                    let vn = v.norm();
                    if !(finite::vec3(&v) && vn > 0.0) {
                        out.invalid_input = true;
                        continue;
                    }
                    force += c * (v / vn) * (b.impulse_ns / f64::from(b.periods));
                    due = true;
                }
            }
            // One on-window per thruster per period: no new command before the last ends.
            if due && t >= self.thrusters_free_at_s - 1e-9 {
                self.thrusters_free_at_s = t + cfg.period_s;
                let allocation = alloc.allocate(&force, &torque_for_thrusters);
                let mut windows = [None; 8];
                for (slot, tau) in windows.iter_mut().zip(allocation.on_times_s.iter()) {
                    *slot = pwm.window(t, *tau);
                }
                out.thruster = Some(ThrusterCommand {
                    t_r_s: t,
                    impulse_force_body_ns: force,
                    impulse_torque_body_nms: torque_for_thrusters,
                    allocation,
                    windows,
                });
                self.last_thruster = out.thruster;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Quat;

    #[test]
    fn mean_torque_is_the_window_fraction_of_l_cross_b() {
        // One unloading period at t = 0: the plan's windows start at the delay; over the
        // first control period [0, 0.25) an axis whose window opens at 0.1 s covers 60 %.
        let params = PropulsionParams {
            thrusters: None,
            burns: [None; 4],
            unloading: Some(UnloadingConfig {
                dipole_max_am2: 50.0,
                period_s: 32.0,
                delay_s: 0.1,
                start_s: 0.0,
                stop_s: 1e9,
                h_target_body_nms: Vec3::zeros(),
            }),
        };
        let mut p = Propulsion::new(&params).unwrap();
        let b = Vec3::new(10e-6, -20e-6, 30e-6);
        let packet = SensorPacket {
            q_body_eci: Quat::identity(),
            h_body_nms: Vec3::new(2.5, 0.4, 0.8),
            b_body_t: b,
            ..SensorPacket::default()
        };
        let d = p.step(&packet).dipole.unwrap();
        // Hand value: every axis that is on (on-time ≥ 0.15 s) contributes s_i l^m e_i × B · 0.6.
        let mut l = Vec3::zeros();
        for i in 0..3 {
            if d.plan.on_times_s[i] >= 0.15 {
                l[i] = d.plan.signs[i] * 50.0 * 0.6;
            }
        }
        let m = p.mean_torque_body_nm(0.0, 0.25, &b);
        assert!((m - l.cross(&b)).norm() < 1e-15, "{m} vs {}", l.cross(&b));
        assert!(m.norm() > 0.0);
    }
}
