//! Classical fourth-order Runge–Kutta step. The runner calls it with steps that divide
//! the minor frame, so every control instant (and, later, every PWM edge) is a step
//! boundary: held commands are constant inside a step and never averaged.
use super::gimbal_trig::{GimbalTrig, IncrementCache, rotate};
use super::rigid_body::{Loads, RigidBody, RigidState};
use gnc_core::attitude::quat_normalize;

/// One RK4 step of length `h_s`; the quaternion is re-normalised at the end.
pub fn rk4_step(body: &RigidBody, x: &RigidState, loads: &Loads, h_s: f64) -> RigidState {
    let mut cache = IncrementCache::default();
    rk4_step_trig(
        body,
        x,
        body.gimbal_trig(x).as_ref(),
        loads,
        h_s,
        &mut cache,
    )
    .0
}

/// [`rk4_step`] with `(sin β_p, cos β_p)` of `x.beta_rad` given (`trig0`, e.g. shared with
/// the momentum the sensor reported for the same state).
///
/// With a CMG cluster whose rates are the held command (no servo lag), the stages' gimbal
/// angles are `β_0`, `β_0 + β̇ h/2` (twice) and `β_0 + β̇ h` exactly, and their sines and
/// cosines come from `trig0` by angle addition ([`super::gimbal_trig`]): one set of
/// `sin_cos` per step instead of four. Otherwise each stage evaluates its own. `cache`
/// keeps the increments' sin/cos from one step to the next while the held rates are the same.
///
/// Returns the new state and, when the stages used angle addition, the sines and cosines
/// of `β_0 + β̇ h` (the last stage's), which the next step can take as its `trig0`. They
/// differ from `sin_cos` of the returned `β` by the rounding of the angle additions and of
/// the RK4 sum (a few ulp a step); a caller that chains them re-evaluates `sin_cos` every
/// so often (the runner: every [`TRIG_RESYNC_STEPS`] frames).
pub fn rk4_step_trig(
    body: &RigidBody,
    x: &RigidState,
    trig0: Option<&GimbalTrig>,
    loads: &Loads,
    h_s: f64,
    cache: &mut IncrementCache,
) -> (RigidState, Option<GimbalTrig>) {
    let mut out = *x;
    let end = rk4_step_trig_in_place(body, &mut out, trig0, loads, h_s, cache);
    (out, end)
}

/// [`rk4_step_trig`] on the state in place: `x` becomes the state one step later, and the
/// end-of-step trig is returned. The same arithmetic; it only spares the loop the copies
/// of the state (200 bytes) in and out of the step.
pub fn rk4_step_trig_in_place(
    body: &RigidBody,
    x: &mut RigidState,
    trig0: Option<&GimbalTrig>,
    loads: &Loads,
    h_s: f64,
    cache: &mut IncrementCache,
) -> Option<GimbalTrig> {
    // Held rates (no servo lag): constant over the step, evaluated once; the stage trig
    // comes by angle addition.
    let held = match (&body.cmg, trig0) {
        (Some(cmg), Some(t0)) if cmg.rates_are_held() => {
            let rates = cmg.limited_command(&loads.gimbal_rate_cmd_rad_s);
            let (half, full) = cache.get(&rates, h_s);
            Some((rates, rotate(t0, half), rotate(t0, full)))
        }
        _ => None,
    };
    let (t1, t_half, t_full, rates) = match &held {
        Some((r, b, c)) => (trig0, Some(b), Some(c), Some(r)),
        None => (trig0.filter(|_| body.cmg.is_some()), None, None, None),
    };
    let k1 = body.derivative_rates(x, loads, t1, rates);
    let k2 = body.derivative_rates(&x.add_scaled(&k1, 0.5 * h_s), loads, t_half, rates);
    let k3 = body.derivative_rates(&x.add_scaled(&k2, 0.5 * h_s), loads, t_half, rates);
    let k4 = body.derivative_rates(&x.add_scaled(&k3, h_s), loads, t_full, rates);
    let q0 = x.q_body_eci;
    *x = x.rk4_update([&k1, &k2, &k3, &k4], h_s);
    x.q_body_eci = quat_normalize(&x.q_body_eci).unwrap_or(q0);
    held.map(|(_, _, end)| end)
}

/// Steps after which a chain of end-of-step gimbal trig (see [`rk4_step_trig`]) is
/// re-evaluated from the angles: 32 steps keep it within 1e-13 of `sin_cos(β)` at rates
/// near the limit (test `chained_trig_stays_within_rounding_of_the_angles`).
pub const TRIG_RESYNC_STEPS: u64 = 32;

/// The gimbal trig of the current state carried from step to step (see
/// [`rk4_step_trig`]): `sin_cos` of the angles is evaluated when the chain is empty (no
/// cluster, a servo lag, the first step) or [`TRIG_RESYNC_STEPS`] long.
#[derive(Clone, Copy, Debug, Default)]
pub struct TrigChain {
    trig: Option<GimbalTrig>,
    steps: u64,
}

impl TrigChain {
    /// `(sin β_p, cos β_p)` of `x`, the state the chain was last advanced to (`None`
    /// without a cluster).
    pub fn current(&mut self, body: &RigidBody, x: &RigidState) -> Option<GimbalTrig> {
        if self.trig.is_none() || self.steps >= TRIG_RESYNC_STEPS {
            self.trig = body.gimbal_trig(x);
            self.steps = 0;
        }
        self.trig
    }

    /// One RK4 step taken, with the end-of-step trig it returned (`None`: evaluate anew).
    pub fn advance(&mut self, end: Option<GimbalTrig>) {
        self.trig = end;
        self.steps += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use gnc_core::{Mat3, Quat, Vec3};

    fn body(gg: bool) -> RigidBody {
        let j = Mat3::new(1200.0, 30.0, -20.0, 30.0, 1000.0, 15.0, -20.0, 15.0, 800.0);
        RigidBody {
            mass_kg: 1000.0,
            inertia_kg_m2: j,
            inertia_inv: j.try_inverse().unwrap(),
            mu_m3_s2: 3.986004418e14,
            gravity: crate::env::Gravity::PointMass,
            gravity_gradient: gg,
            cmg: None,
        }
    }

    fn tumbling() -> RigidState {
        RigidState {
            r_eci_m: Vec3::new(6_978_137.0, 0.0, 0.0),
            v_eci_m_s: Vec3::new(0.0, 1_000.0, 7_500.0),
            q_body_eci: Quat::new(0.9, 0.2, -0.3, 0.1).normalize(),
            omega_body_rad_s: Vec3::new(0.05, -0.2, 0.1),
            h_body_nms: Vec3::new(3.0, -1.0, 2.0),
            beta_rad: [0.3, 2.0, -0.5, 1.1],
            beta_rate_rad_s: [0.0; 4],
            mass_kg: 1000.0,
        }
    }

    /// RK4 with every stage's gimbal trig evaluated by `sin_cos` (the textbook scheme).
    fn rk4_per_stage_trig(b: &RigidBody, x: &RigidState, l: &Loads, h: f64) -> RigidState {
        let k1 = b.derivative(x, l);
        let k2 = b.derivative(&x.add_scaled(&k1, 0.5 * h), l);
        let k3 = b.derivative(&x.add_scaled(&k2, 0.5 * h), l);
        let k4 = b.derivative(&x.add_scaled(&k3, h), l);
        let mut out = x.rk4_update([&k1, &k2, &k3, &k4], h);
        out.q_body_eci = quat_normalize(&out.q_body_eci).unwrap();
        out
    }

    #[test]
    fn angle_addition_stages_match_per_stage_trig_to_rounding() {
        // Same scheme, two ways of getting the stages' sin/cos: the states agree to a few
        // ulps after one step and stay within rounding-level drift over 1000 steps.
        use crate::hardware::cmg_cluster::{CmgFailureKind, CmgHardware};
        for (failure, rates) in [
            (None, [0.3, -0.2, 0.5, -0.4]),
            (Some((2, CmgFailureKind::Stuck)), [0.9, -1.0, 0.5, 0.01]),
            (Some((0, CmgFailureKind::RotorOff)), [3.0, -0.2, 0.5, -0.4]),
        ] {
            let mut b = body(true);
            b.cmg = Some(CmgHardware {
                cluster: gnc_core::cmg::Cluster2Spe::new(25.0, &Mat3::identity()).unwrap(),
                rate_limit_rad_s: 4.0,
                servo_lag_s: 0.0,
                failure,
            });
            let loads = Loads {
                gimbal_rate_cmd_rad_s: rates,
                ..Default::default()
            };
            let (mut a, mut r) = (tumbling(), tumbling());
            for i in 0..1000 {
                a = rk4_step(&b, &a, &loads, 0.125);
                r = rk4_per_stage_trig(&b, &r, &loads, 0.125);
                let tol = if i == 0 { 1e-14 } else { 1e-11 };
                let dw = (a.omega_body_rad_s - r.omega_body_rad_s).norm();
                let dq = (a.q_body_eci.coords - r.q_body_eci.coords).norm();
                assert!(
                    dw < tol * r.omega_body_rad_s.norm(),
                    "{failure:?} step {i}: dω {dw:e}"
                );
                assert!(dq < tol, "{failure:?} step {i}: dq {dq:e}");
                assert_eq!(a.beta_rad, r.beta_rad, "β is integrated the same way");
            }
        }
    }

    #[test]
    fn one_pass_update_is_the_textbook_rk4_sum() {
        // x + h/6 k1 + h/3 k2 + h/3 k3 + h/6 k4, term by term, on arbitrary states.
        let x = tumbling();
        let k: Vec<RigidState> = (1..=4)
            .map(|i| {
                let f = i as f64;
                let mut d = x.add_scaled(&x, 0.1 * f);
                d.beta_rate_rad_s = [0.5 * f, -f, 2.0, f * f];
                d.mass_kg = -0.01 * f;
                d
            })
            .collect();
        let h = 0.125;
        let seq = x
            .add_scaled(&k[0], h / 6.0)
            .add_scaled(&k[1], h / 3.0)
            .add_scaled(&k[2], h / 3.0)
            .add_scaled(&k[3], h / 6.0);
        let one = x.rk4_update([&k[0], &k[1], &k[2], &k[3]], h);
        let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(1.0);
        let flat = |s: &RigidState| -> Vec<f64> {
            let mut v: Vec<f64> = s.r_eci_m.iter().copied().collect();
            v.extend(s.v_eci_m_s.iter());
            v.extend(s.q_body_eci.coords.iter());
            v.extend(s.omega_body_rad_s.iter());
            v.extend(s.h_body_nms.iter());
            v.extend(s.beta_rad);
            v.extend(s.beta_rate_rad_s);
            v.push(s.mass_kg);
            v
        };
        for (i, (a, b)) in flat(&seq).iter().zip(flat(&one)).enumerate() {
            assert!(close(*a, b), "component {i}: {a} vs {b}");
        }
    }

    #[test]
    fn chained_trig_stays_within_rounding_of_the_angles() {
        use crate::dynamics::gimbal_trig::gimbal_trig;
        use crate::hardware::cmg_cluster::CmgHardware;
        let mut b = body(true);
        b.cmg = Some(CmgHardware {
            cluster: gnc_core::cmg::Cluster2Spe::new(25.0, &Mat3::identity()).unwrap(),
            rate_limit_rad_s: 4.0,
            servo_lag_s: 0.0,
            failure: None,
        });
        // Rates near the limit, so the angles sweep several turns over the chain.
        let loads = Loads {
            gimbal_rate_cmd_rad_s: [3.9, -3.7, 2.3, -0.04],
            ..Default::default()
        };
        let mut cache = IncrementCache::default();
        let mut x = tumbling();
        let mut trig = gimbal_trig(&x.beta_rad);
        let mut worst = 0.0_f64;
        for _ in 0..TRIG_RESYNC_STEPS {
            let (next, end) = rk4_step_trig(&b, &x, Some(&trig), &loads, 0.125, &mut cache);
            x = next;
            trig = end.expect("held rates give the end-of-step trig");
            for (p, (s, c)) in gimbal_trig(&x.beta_rad).iter().enumerate() {
                worst = worst.max((trig[p].0 - s).abs()).max((trig[p].1 - c).abs());
            }
        }
        // |β| reaches ~20 rad, where one ulp of β is 3.6e-15.
        assert!(worst < 1e-13, "chained trig off by {worst:e}");
        // A servo lag integrates the rates: no end-of-step trig to chain.
        b.cmg.as_mut().unwrap().servo_lag_s = 0.05;
        let t0 = gimbal_trig(&x.beta_rad);
        assert!(
            rk4_step_trig(&b, &x, Some(&t0), &loads, 0.125, &mut cache)
                .1
                .is_none()
        );
    }

    #[test]
    fn gravity_gradient_term_is_the_env_law() {
        // The derivative's inlined torque (inertial |r|) agrees with
        // `env::gravity_gradient_torque` (|C r|) to rounding.
        let x = tumbling();
        let d = body(true)
            .derivative(&x, &Loads::default())
            .omega_body_rad_s
            - body(false)
                .derivative(&x, &Loads::default())
                .omega_body_rad_s;
        let b = body(true);
        let c = gnc_core::attitude::dcm_from_quat(&x.q_body_eci);
        let m = crate::env::gravity_gradient_torque(b.mu_m3_s2, &(c * x.r_eci_m), &b.inertia_kg_m2);
        let expected = b.inertia_inv * m;
        assert!(
            (d - expected).norm() < 1e-12 * expected.norm(),
            "{d} vs {expected}"
        );
    }

    #[test]
    fn torque_free_tumble_conserves_momentum_and_energy() {
        // Conservation laws: with M = 0, C^t(Jω + H) is constant, and with H constant the
        // rotational energy ½ ωᵀJω is too (Ḣ = 0 and ω·(ω × G) = 0).
        let b = body(false);
        let mut x = tumbling();
        let k0 = b.angular_momentum_eci(&x);
        let e = |s: &RigidState| {
            0.5 * s
                .omega_body_rad_s
                .dot(&(b.inertia_kg_m2 * s.omega_body_rad_s))
        };
        let e0 = e(&x);
        for _ in 0..8000 {
            x = rk4_step(&b, &x, &Loads::default(), 0.125);
        }
        let dk = (b.angular_momentum_eci(&x) - k0).norm() / k0.norm();
        let de = (e(&x) - e0).abs() / e0;
        assert!(dk < 1e-9, "momentum drift {dk:e}");
        assert!(de < 1e-9, "energy drift {de:e}");
    }

    /// Relative change of the total angular momentum over 100 s with step `h`.
    fn momentum_drift(b: &RigidBody, loads: &Loads, h: f64) -> f64 {
        let mut x = tumbling();
        let k0 = b.angular_momentum_eci(&x);
        let n = (100.0 / h).round() as usize;
        for _ in 0..n {
            x = rk4_step(b, &x, loads, h);
        }
        (b.angular_momentum_eci(&x) - k0).norm() / k0.norm()
    }

    /// The model conserves momentum exactly iff the numerical drift is pure RK4
    /// truncation error: small, and shrinking ~16× when the step halves.
    fn assert_conserved(b: &RigidBody, loads: &Loads, what: &str) {
        let d1 = momentum_drift(b, loads, 0.0625);
        let d2 = momentum_drift(b, loads, 0.03125);
        assert!(d1 < 1e-6, "{what}: drift {d1:e}");
        assert!(
            d2 < 1e-12 || d1 / d2 > 12.0,
            "{what}: drift {d1:e} → {d2:e} is not 4th-order truncation"
        );
    }

    #[test]
    fn internal_torque_exchanges_momentum_without_changing_the_total() {
        let loads = Loads {
            torque_actuator_body_nm: Vec3::new(2.0, -1.0, 0.5),
            ..Default::default()
        };
        assert_conserved(&body(false), &loads, "ideal store");
    }

    #[test]
    fn cmg_gimballing_exchanges_momentum_without_changing_the_total() {
        // Conservation law: the cluster's torque is internal, so C^t(Jω + H_s + H_c) is
        // constant while the gimbals swing (with and without servo lag, with a failure).
        use crate::hardware::cmg_cluster::{CmgFailureKind, CmgHardware};
        for (lag, failure) in [
            (0.0, None),
            (0.2, None),
            (0.0, Some((1, CmgFailureKind::RotorOff))),
            (0.15, Some((3, CmgFailureKind::Stuck))),
        ] {
            let mut b = body(false);
            b.cmg = Some(CmgHardware {
                cluster: gnc_core::cmg::Cluster2Spe::new(25.0, &Mat3::identity()).unwrap(),
                rate_limit_rad_s: 1.0,
                servo_lag_s: lag,
                failure,
            });
            let loads = Loads {
                gimbal_rate_cmd_rad_s: [0.3, -0.2, 0.5, -0.4],
                ..Default::default()
            };
            assert_conserved(&b, &loads, &format!("lag {lag}, {failure:?}"));
        }
    }

    #[test]
    fn constant_thrust_follows_tsiolkovsky() {
        // Free space, fixed attitude, thrust F along body x with ṁ = F/I_sp for 100 s:
        // Δv = I_sp ln(m0/m1) (Tsiolkovsky), m1 = m0 − F t/I_sp.
        let mut b = body(false);
        b.mu_m3_s2 = 0.0;
        let mut x = tumbling();
        x.omega_body_rad_s = Vec3::zeros();
        x.h_body_nms = Vec3::zeros();
        let (f, isp) = (25.0, 2790.0);
        let loads = Loads {
            force_body_n: Vec3::new(f, 0.0, 0.0),
            mass_flow_kg_s: f / isp,
            ..Default::default()
        };
        let v0 = x.v_eci_m_s;
        for _ in 0..800 {
            x = rk4_step(&b, &x, &loads, 0.125);
        }
        let m1 = 1000.0 - f * 100.0 / isp;
        assert!((x.mass_kg - m1).abs() < 1e-9);
        let dv = (x.v_eci_m_s - v0).norm();
        assert!((dv - isp * (1000.0 / m1).ln()).abs() < 1e-9, "Δv {dv}");
    }

    #[test]
    fn kepler_orbit_keeps_energy_and_period() {
        // Circular orbit: after one period 2π√(a³/μ) the position returns (closed form).
        let b = body(false);
        let mu = b.mu_m3_s2;
        let a = 6_978_137.0_f64;
        let v = (mu / a).sqrt();
        let mut x = tumbling();
        x.v_eci_m_s = Vec3::new(0.0, v * 0.6, v * 0.8);
        let period = 2.0 * std::f64::consts::PI * (a * a * a / mu).sqrt();
        let n = 46_000usize;
        let h = period / n as f64;
        let r0 = x.r_eci_m;
        for _ in 0..n {
            x = rk4_step(&b, &x, &Loads::default(), h);
        }
        assert!(
            (x.r_eci_m - r0).norm() < 1e-3,
            "closure {} m",
            (x.r_eci_m - r0).norm()
        );
    }
}
