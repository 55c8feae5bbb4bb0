//! The scenario runner: truth dynamics, sensor, the `gnc-core` executive, the actuator,
//! metrics, an MCAP log and in-memory series.
//!
//! Time is counted in minor frames `s` (`t = s T_q`). At each frame the sensor samples the
//! truth, `Fsw::step` runs and its held command applies over `[t_s, t_s + T_q)`, which the
//! RK4 integrator covers with whole steps: every control instant is a step boundary.
use super::metrics::ErrorStats;
use super::propagate::propagate_frame;
use super::propulsion_setup::{OrbitStats, build_propulsion, semi_major_axis};
use super::schema::{Actuator, CmgConfig, GravityModel, Scenario};
pub use super::summary::{
    AttitudeMetrics, CmgMetrics, PropulsionMetrics, RunOutput, Series, Summary,
};
use super::topics::{
    ActuatorMsg, AttErrMsg, Channels, CmgMsg, FswMsg, MagneticMsg, SensorMsg, ThrusterCmdMsg,
    ThrusterStateMsg, TruthMsg,
};
use super::validate::inertia_matrix;
use crate::SimError;
use crate::dynamics::gimbal_trig::IncrementCache;
use crate::dynamics::{Loads, RigidBody, RigidState, TrigChain};
use crate::env::magnetic_dipole::dipole_field_eci_t;
use crate::env::{Gravity, J2_EGM96, MU_EARTH_M3_S2, R_EARTH_EQ_M, circular_orbit_state};
use crate::hardware::cmg_cluster::CmgHardware;
use crate::hardware::{AttitudeSensor, SensorNoise};
use crate::log::mcap_log::McapLog;
use gnc_core::attitude::{dcm_from_quat, euler312_from_quat, orbital_frame, quat_from_euler312};
use gnc_core::cmg::envelope::{envelope_ratio, gimbal_angles_on_surface};
use gnc_core::cmg::{CmgActuator, CmgActuatorParams, Gimbals};
use gnc_core::control::AttitudeLawParams;
use gnc_core::fsw::{
    DipoleCommand, Fsw, FswParams, IdealTorque, SensorPacket, Telemetry, ThrusterCommand,
};
use gnc_core::guidance::{AttitudeGuidance, OrbitalHold, SlewParams};
use gnc_core::{Quat, Vec3};
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// Arc-seconds per radian.
pub const ARCSEC_PER_RAD: f64 = 180.0 * 3600.0 / std::f64::consts::PI;

/// How to run.
#[derive(Default)]
pub struct RunOptions<'a> {
    /// Write `run.mcap` and `summary.json` here.
    pub out_dir: Option<PathBuf>,
    /// Overrides `simulation.seed`.
    pub seed: Option<u64>,
    /// Set to `true` (e.g. by Ctrl-C) to stop early; the log is closed cleanly.
    pub stop: Option<Arc<AtomicBool>>,
    /// Called with the completed fraction about every 0.5 %.
    pub progress: Option<Box<dyn FnMut(f64) + 'a>>,
    /// Keep the logged samples in memory ([`Series`]).
    pub record_series: bool,
}

fn arr3(v: &Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}
fn arr4(q: &Quat) -> [f64; 4] {
    [q.w, q.i, q.j, q.k]
}

fn deg(v: &[f64; 3]) -> Vec3 {
    Vec3::new(v[0], v[1], v[2]).map(f64::to_radians)
}

/// Initial truth state: circular orbit, attitude offset from the orbital frame, gimbal
/// angles realising the requested initial momentum on `f_ρ = 0`.
fn initial_state(s: &Scenario, cmg: Option<&CmgHardware>) -> Result<RigidState, SimError> {
    let o = &s.orbit;
    let (r, v) = circular_orbit_state(
        MU_EARTH_M3_S2,
        R_EARTH_EQ_M + o.altitude_km * 1e3,
        o.inclination_deg.to_radians(),
        o.raan_deg.to_radians(),
        o.arg_latitude_deg.to_radians(),
    );
    let hold = OrbitalHold::new(&Quat::identity())?;
    let orb = hold.target(&r, &v).ok_or_else(|| SimError::Diverged {
        t_s: 0.0,
        what: "orbital frame undefined at the initial state".into(),
    })?;
    let a = &s.initial_attitude;
    let axis = Vec3::from(a.axis_body).normalize();
    let offset = gnc_core::attitude::quat_exp_rotation(&(axis * a.angle_deg.to_radians()));
    let q = orb.q_target_eci * offset;
    // Body rate = orbital-frame rate seen in body axes + the relative rate.
    let omega = dcm_from_quat(&offset) * orb.omega_target_rad_s + deg(&a.rate_rel_orbital_deg_s);
    let beta = match (cmg, &s.actuator) {
        (Some(hw), Actuator::Cmg2spe(c)) => initial_gimbals(hw, c)?,
        _ => [0.0; 4],
    };
    Ok(RigidState {
        r_eci_m: r,
        v_eci_m_s: v,
        q_body_eci: q,
        omega_body_rad_s: omega,
        h_body_nms: Vec3::zeros(),
        beta_rad: beta,
        beta_rate_rad_s: [0.0; 4],
        mass_kg: s.spacecraft.mass_kg,
    })
}

fn initial_gimbals(hw: &CmgHardware, c: &CmgConfig) -> Result<Gimbals, SimError> {
    let h_body = Vec3::from(c.initial_h_body_nms);
    let h_cluster = hw.cluster.r_body_cluster().transpose() * h_body / hw.cluster.h_g_nms();
    gimbal_angles_on_surface(&h_cluster, c.rho).ok_or_else(|| {
        SimError::Param(gnc_core::ParamError {
            field: "actuator.initial_h_body_nms",
            value: h_body.norm(),
            allowed: "inside the cluster's momentum envelope",
        })
    })
}

/// True attitude error of `x` against `guidance` at `t`: the angle `2 atan2(|e|, |e0|)` and
/// the 3-1-2 angles of the error quaternion `e = Λ̃^p ∘ Λ` (scalar part ≥ 0), in arc-seconds;
/// NaN where the orbital frame is undefined. The same operations as
/// `AttitudeGuidance::target` + `attitude_error` (so the same bits) without the rate terms
/// those also compute.
fn truth_error(guidance: &AttitudeGuidance, t_s: f64, x: &RigidState) -> (f64, [f64; 3]) {
    match orbital_frame(&x.r_eci_m, &x.v_eci_m_s, &Vec3::zeros()) {
        Some(o) => error_against(&(o.q_orb_eci * guidance.relative(t_s).q_rel), &x.q_body_eci),
        None => (f64::NAN, [f64::NAN; 3]),
    }
}

/// The error angle and 3-1-2 angles (arc-seconds) of `q_body_eci` against the target
/// attitude `q_target_eci` (see [`truth_error`]).
fn error_against(q_target_eci: &Quat, q_body_eci: &Quat) -> (f64, [f64; 3]) {
    let e = q_target_eci.conjugate() * q_body_eci;
    let e = if e.w < 0.0 { -e } else { e };
    let angle = 2.0 * e.imag().norm().atan2(e.w.abs()) * ARCSEC_PER_RAD;
    (angle, arr3(&(euler312_from_quat(&e) * ARCSEC_PER_RAD)))
}

/// [`truth_error`] at the frame whose FSW telemetry is `tm` and sensor packet `packet`:
/// when the packet's navigation is the true position and velocity bit for bit (no
/// navigation noise), the FSW's guidance target is the truth's (same programme, same
/// inputs, same operations), so it is taken from the telemetry instead of evaluated again.
fn frame_truth_error(
    guidance: &AttitudeGuidance,
    tm: &Telemetry,
    packet: &SensorPacket,
    x: &RigidState,
) -> (f64, [f64; 3]) {
    let same_nav = packet.r_eci_m == x.r_eci_m && packet.v_eci_m_s == x.v_eci_m_s;
    match tm.q_target_eci {
        Some(q_target) if same_nav => error_against(&q_target, &x.q_body_eci),
        _ => truth_error(guidance, tm.t_s, x),
    }
}

fn finite_state(x: &RigidState) -> bool {
    // `c · 0` is 0 for a finite `c` and NaN otherwise, so a sum of such products is 0
    // exactly when every component is finite (no branch per component, no overflow); one
    // partial sum per state part keeps the additions independent.
    let zeros = |part: &[f64]| part.iter().fold(0.0, |s, c| s + c * 0.0);
    let sum = zeros(x.r_eci_m.as_slice())
        + zeros(x.v_eci_m_s.as_slice())
        + zeros(x.omega_body_rad_s.as_slice())
        + zeros(x.h_body_nms.as_slice())
        + zeros(x.q_body_eci.coords.as_slice())
        + zeros(&x.beta_rad)
        + zeros(&x.beta_rate_rad_s);
    sum == 0.0
}

/// The flight application, with the actuator the scenario asks for.
// One value per run, on the stack: boxing the larger variant would buy nothing.
#[allow(clippy::large_enum_variant)]
enum FlightApp {
    Ideal(Fsw<IdealTorque>),
    Cmg(Fsw<CmgActuator>),
}

/// One minor frame's result, actuator-independent.
struct FrameOut {
    telemetry: Telemetry,
    loads: Loads,
}

impl FlightApp {
    fn set_torque_feedforward(&mut self, m: &Vec3) {
        match self {
            FlightApp::Ideal(f) => f.set_torque_feedforward(m),
            FlightApp::Cmg(f) => f.set_torque_feedforward(m),
        }
    }

    fn step(&mut self, packet: &SensorPacket) -> FrameOut {
        match self {
            FlightApp::Ideal(f) => {
                let o = f.step(packet);
                FrameOut {
                    telemetry: o.telemetry,
                    loads: Loads {
                        torque_actuator_body_nm: o.command,
                        ..Default::default()
                    },
                }
            }
            FlightApp::Cmg(f) => {
                let o = f.step(packet);
                FrameOut {
                    telemetry: o.telemetry,
                    loads: Loads {
                        gimbal_rate_cmd_rad_s: o.command,
                        ..Default::default()
                    },
                }
            }
        }
    }
}

fn cmg_params(c: &CmgConfig) -> CmgActuatorParams {
    CmgActuatorParams {
        h_g_nms: c.h_g_nms,
        r_body_cluster: dcm_from_quat(&quat_from_euler312(&deg(&c.mount_euler312_deg))).transpose(),
        rho: c.rho,
        k_f_per_s: c.k_f_per_s,
        rate_max_rad_s: c.rate_max_rad_s,
        rate_quantum_rad_s: c.rate_quantum_rad_s,
        delta_sing: c.delta_sing,
        lambda0: c.lambda0,
    }
}

/// Running CMG statistics.
struct CmgStats {
    max_abs_f: f64,
    final_abs_f: f64,
    min_det: f64,
    max_env: f64,
    max_rate: f64,
    limited: u64,
}

/// Runs a validated scenario.
pub fn run(s: &Scenario, mut opts: RunOptions<'_>) -> Result<RunOutput, SimError> {
    let wall = Instant::now();
    let seed = opts.seed.unwrap_or(s.simulation.seed);
    let t_q = s.sensors.t_q_s;
    let j = inertia_matrix(&s.spacecraft.inertia_kg_m2);
    let f = &s.fsw;
    let law = AttitudeLawParams {
        t_u_s: f.t_u_s,
        tau1_s: f.tau1_s,
        tau2_s: f.tau2_s,
        k_per_s2: f.k_per_s2,
        inertia_kg_m2: j,
    };
    let q_target_orb = quat_from_euler312(&deg(&f.target_euler312_deg));
    let slew = f.slew.as_ref().map(|sl| SlewParams {
        t_start_s: sl.start_s,
        duration_s: sl.duration_s,
        q_body_orb_end: quat_from_euler312(&deg(&sl.to_euler312_deg)),
    });
    let params = FswParams {
        t_q_s: t_q,
        t_f_s: f.t_f_s,
        law,
        q_body_orb_target: q_target_orb,
        slew,
    };
    let (mut app, cmg_hw, cmg_cfg) = match &s.actuator {
        Actuator::IdealTorque { max_torque_nm } => (
            FlightApp::Ideal(Fsw::new(&params, IdealTorque::new(*max_torque_nm)?)?),
            None,
            None,
        ),
        Actuator::Cmg2spe(c) => {
            let p = cmg_params(c);
            let act = CmgActuator::new(&p)?;
            let hw = CmgHardware {
                cluster: *act.cluster(),
                rate_limit_rad_s: c.hw_rate_limit_rad_s,
                servo_lag_s: c.servo_lag_s,
                failure: None,
            };
            (
                FlightApp::Cmg(Fsw::new(&params, act)?),
                Some(hw),
                Some(c.as_ref()),
            )
        }
    };
    let mut body = RigidBody {
        mass_kg: s.spacecraft.mass_kg,
        inertia_kg_m2: j,
        inertia_inv: j.try_inverse().ok_or(gnc_core::ParamError {
            field: "spacecraft.inertia_kg_m2",
            value: j.determinant(),
            allowed: "invertible",
        })?,
        mu_m3_s2: MU_EARTH_M3_S2,
        gravity: match s.environment.gravity {
            GravityModel::PointMass => Gravity::PointMass,
            GravityModel::J2 => Gravity::J2 {
                j2: J2_EGM96,
                re_m: R_EARTH_EQ_M,
            },
        },
        gravity_gradient: s.spacecraft.gravity_gradient,
        cmg: cmg_hw,
    };
    let truth_guidance = AttitudeGuidance::new(&q_target_orb, slew.as_ref())?;
    let mut sensor = AttitudeSensor::new(
        SensorNoise {
            attitude_rad: s.sensors.attitude_noise_arcsec / ARCSEC_PER_RAD,
            rate_rad_s: s.sensors.rate_noise_rad_s,
            position_m: s.sensors.position_noise_m,
            velocity_m_s: s.sensors.velocity_noise_m_s,
            gimbal_rad: cmg_cfg.map_or(0.0, |c| c.gimbal_noise_rad),
        },
        seed,
    );

    let mut log = match &opts.out_dir {
        Some(dir) => {
            std::fs::create_dir_all(dir).map_err(|e| SimError::Io {
                path: dir.clone(),
                source: e,
            })?;
            let mut log = McapLog::create_with(
                &dir.join("run.mcap"),
                s.simulation.log_encoding,
                s.simulation.log_compression,
            )?;
            let ch = Channels::register(
                &mut log,
                s.simulation.log_topics.as_deref(),
                cmg_hw.is_some(),
                s.thrusters.is_some(),
                s.magnetorquers.is_some(),
            )?;
            Some((log, ch))
        }
        None => None,
    };

    let mut x = initial_state(s, cmg_hw.as_ref())?;
    let n_frames = (s.simulation.duration_s / t_q).round() as u64;
    let sub_steps = (t_q / s.simulation.dt_dynamics_s).round().max(1.0) as u64;
    let h = t_q / sub_steps as f64;
    let log_every = (s.simulation.log_every_s / t_q).round().max(1.0) as u64;
    let epoch_ns = (s.epoch.unix_utc_s * 1e9).round() as u64;
    let settle = s.metrics.settle_after_s;
    let progress_every = (n_frames / 200).max(1);
    let failure = cmg_cfg.and_then(|c| c.failure.clone());
    let epoch_s = s.epoch.unix_utc_s;
    let (mut propulsion, mut pulses) = build_propulsion(s)?;
    let mut orbit = OrbitStats {
        sma_start_m: semi_major_axis(&x),
        ..Default::default()
    };
    let mut last_plan: Option<DipoleCommand> = None;
    let mut last_thr: Option<ThrusterCommand> = None;

    let mut stats = ErrorStats::default();
    let mut series = Series::default();
    let mut last_above_60 = f64::NAN;
    let mut max_torque = 0.0_f64;
    let mut flagged = 0_u64;
    let mut interrupted = false;
    let mut frames = 0_u64;
    let mut t = 0.0;
    let mut cstats = CmgStats {
        max_abs_f: 0.0,
        final_abs_f: 0.0,
        min_det: f64::INFINITY,
        max_env: 0.0,
        max_rate: 0.0,
        limited: 0,
    };

    let mut increments = IncrementCache::default();
    let mut trig_chain = TrigChain::default();
    for frame in 0..=n_frames {
        t = frame as f64 * t_q;
        if let (Some(fl), Some(hw)) = (&failure, body.cmg.as_mut()) {
            let idx = usize::from(fl.cmg - 1);
            if t >= fl.at_s && hw.failure.is_none() {
                hw.failure = Some((idx, fl.kind));
            }
            if let FlightApp::Cmg(fsw) = &mut app
                && t >= fl.at_s + fl.detection_delay_s
                && fsw.actuator().telemetry().failed.is_none()
            {
                fsw.actuator_mut().set_failed(Some(idx));
            }
        }
        // sin/cos of the gimbal angles once per frame, carried over from the last
        // integration stage: the momentum below and the first stage share them.
        let trig0 = trig_chain.current(&body, &x);
        let h_total = body.momentum_body_nms_trig(&x, trig0.as_ref());
        let b_body = if pulses.magnetorquers.is_some() {
            dcm_from_quat(&x.q_body_eci) * dipole_field_eci_t(&x.r_eci_m, epoch_s + t)
        } else {
            Vec3::zeros()
        };
        let packet = sensor.measure(t, &x, &h_total, &b_body);
        if let Some(p) = propulsion.as_mut() {
            let po = p.step(&packet);
            if let (Some(cmd), Some(bank)) = (po.thruster, pulses.thrusters.as_mut()) {
                bank.windows = cmd.windows;
                orbit.commands += 1;
                if cmd.allocation.scale < 1.0 {
                    orbit.scaled_commands += 1;
                }
                orbit.demanded_impulse_ns += cmd.impulse_force_body_ns.norm();
                last_thr = Some(cmd);
            }
            if let (Some(cmd), Some(m)) = (po.dipole, pulses.magnetorquers.as_mut()) {
                m.windows = cmd.windows;
                if cmd.plan.kappa.abs() > 0.5 {
                    orbit.kappa_above_half += 1;
                }
                orbit.dipole_periods += 1;
                orbit
                    .h_norm_at_plans
                    .push((packet.h_body_nms.norm(), cmd.plan.kappa));
                last_plan = Some(cmd);
            }
            // Feed-forward of the torque the windows will apply over the coming control period.
            let m_ff = p.mean_torque_body_nm(t, t + s.fsw.t_u_s, &packet.b_body_t);
            app.set_torque_feedforward(&m_ff);
        }
        let out = app.step(&packet);
        frames += 1;
        let tm = out.telemetry;
        if !tm.status.nominal() {
            flagged += 1;
        }
        let torque = tm.torque_expected_body_nm;
        max_torque = max_torque.max(torque.amax());

        // True error against the same guidance programme, from the true state, at the
        // control instants (the metrics) and on logging frames.
        let log_frame = frame % log_every == 0;
        let (angle, axes) = if tm.control_frame || log_frame {
            frame_truth_error(&truth_guidance, &tm, &packet, &x)
        } else {
            (f64::NAN, [f64::NAN; 3])
        };
        if tm.control_frame {
            if angle > 60.0 {
                last_above_60 = t;
            }
            if t >= settle {
                stats.add(angle, &axes);
            }
        }

        // The CMG message feeds the statistics (control frames) and the log/series.
        let want_cmg = tm.control_frame
            || (log_frame
                && (opts.record_series || log.as_ref().is_some_and(|(_, ch)| ch.cmg.is_some())));
        let cmg_msg = match (&app, body.cmg.as_ref()) {
            (FlightApp::Cmg(fsw), Some(hw)) if want_cmg => {
                let ct = fsw.actuator().telemetry();
                let u = out.loads.gimbal_rate_cmd_rad_s;
                let rates = hw.rates(&x.beta_rate_rad_s, &u);
                // The rotors' share of `h_total` (computed above), normalised, cluster axes.
                let h_c = hw.cluster.r_body_cluster().transpose() * (h_total - x.h_body_nms)
                    / hw.cluster.h_g_nms();
                let hl = &ct.health;
                let env = envelope_ratio(&h_c);
                if tm.control_frame {
                    if frame > 0 {
                        cstats.max_abs_f = cstats.max_abs_f.max(hl.f_rho.abs());
                    }
                    cstats.final_abs_f = hl.f_rho.abs();
                    cstats.min_det = cstats
                        .min_det
                        .min(hl.det_pair12.abs().min(hl.det_pair34.abs()));
                    cstats.max_env = cstats.max_env.max(env);
                    cstats.max_rate = cstats
                        .max_rate
                        .max(u.iter().fold(0.0_f64, |m, v| m.max(v.abs())));
                    if ct.saturated || !hl.nominal() {
                        cstats.limited += 1;
                    }
                }
                let health = u16::from(hl.near_singular_12)
                    | (u16::from(hl.near_singular_34) << 1)
                    | (u16::from(ct.saturated) << 2)
                    | (u16::from(hl.invalid_input) << 3);
                Some(CmgMsg {
                    t_s: t,
                    beta_rad: x.beta_rad,
                    rate_cmd_rad_s: u,
                    rate_actual_rad_s: rates,
                    v_rad_s: ct.v_rad_s,
                    h_body_nms: arr3(&h_total),
                    f_rho: hl.f_rho,
                    det_pair12: hl.det_pair12,
                    det_pair34: hl.det_pair34,
                    det_system: hl.det_system,
                    envelope_ratio: env,
                    health,
                    failed_hw: hw.failure.map_or(0, |(k, _)| k as u8 + 1),
                    failed_fsw: ct.failed.map_or(0, |k| k as u8 + 1),
                })
            }
            _ => None,
        };

        if log_frame {
            if let Some((log, ch)) = log.as_mut() {
                let ts = epoch_ns + (t * 1e9).round() as u64;
                if let Some(c) = ch.truth {
                    log.write_deferred(
                        c,
                        ts,
                        &TruthMsg {
                            t_s: t,
                            r_eci_m: arr3(&x.r_eci_m),
                            v_eci_m_s: arr3(&x.v_eci_m_s),
                            q_body_eci: arr4(&x.q_body_eci),
                            omega_body_rad_s: arr3(&x.omega_body_rad_s),
                            h_body_nms: arr3(&h_total),
                            att_err_euler312_arcsec: axes,
                            att_err_angle_arcsec: angle,
                        },
                    )?;
                }
                if let Some(c) = ch.sensor {
                    log.write_deferred(
                        c,
                        ts,
                        &SensorMsg {
                            t_s: t,
                            q_body_eci: arr4(&packet.q_body_eci),
                            omega_body_rad_s: arr3(&packet.omega_body_rad_s),
                            r_eci_m: arr3(&packet.r_eci_m),
                            v_eci_m_s: arr3(&packet.v_eci_m_s),
                            h_body_nms: arr3(&packet.h_body_nms),
                        },
                    )?;
                }
                if let Some(c) = ch.fsw {
                    log.write_deferred(
                        c,
                        ts,
                        &FswMsg {
                            t_s: t,
                            frame: tm.frame,
                            control_frame: tm.control_frame,
                            q_err: arr4(&tm.q_err),
                            delta_phi_rad: arr3(&tm.delta_phi_rad),
                            delta_omega_rad_s: arr3(&tm.delta_omega_rad_s),
                            eps_f_rad: arr3(&tm.eps_f_rad),
                            m_tilde_rad_s2: arr3(&tm.m_tilde_rad_s2),
                            torque_required_body_nm: arr3(&tm.torque_required_body_nm),
                            status: tm.status.0,
                        },
                    )?;
                }
                if let Some(c) = ch.actuator {
                    log.write_deferred(
                        c,
                        ts,
                        &ActuatorMsg {
                            t_s: t,
                            torque_cmd_body_nm: arr3(&torque),
                            h_body_nms: arr3(&h_total),
                            limited: tm.status.has(gnc_core::fsw::FswStatus::ACTUATOR_LIMITED),
                        },
                    )?;
                }
                if let (Some(c), Some(m)) = (ch.cmg, &cmg_msg) {
                    log.write_deferred(c, ts, m)?;
                }
                if let (Some(c), Some(cmd)) = (ch.thruster_cmd, &last_thr)
                    && (cmd.t_r_s - t).abs() < 0.5 * t_q
                {
                    let a = &cmd.allocation;
                    log.write_deferred(
                        c,
                        ts,
                        &ThrusterCmdMsg {
                            t_s: t,
                            impulse_force_body_ns: arr3(&cmd.impulse_force_body_ns),
                            impulse_torque_body_nms: arr3(&cmd.impulse_torque_body_nms),
                            on_times_s: a.on_times_s,
                            scale: a.scale,
                            propellant_time_s: a.propellant_time_s,
                            residual_force_ns: arr3(&a.residual_force_ns),
                        },
                    )?;
                }
                if let (Some(c), Some(bank)) = (ch.thruster_state, &pulses.thrusters) {
                    let l = bank.loads_at(t);
                    log.write_deferred(
                        c,
                        ts,
                        &ThrusterStateMsg {
                            t_s: t,
                            force_body_n: arr3(&l.force_body_n),
                            torque_body_nm: arr3(&l.torque_body_nm),
                            firing: l.firing,
                            mass_kg: x.mass_kg,
                            semi_major_axis_m: semi_major_axis(&x),
                        },
                    )?;
                }
                if let (Some(c), Some(m)) = (ch.magnetic, &pulses.magnetorquers) {
                    let (kappa, h_plan, on) =
                        last_plan.map_or((f64::NAN, [0.0; 3], [0.0; 3]), |p| {
                            (
                                p.plan.kappa,
                                arr3(&(p.plan.torque_impulse_nms * -1.0)),
                                p.plan.on_times_s,
                            )
                        });
                    log.write_deferred(
                        c,
                        ts,
                        &MagneticMsg {
                            t_s: t,
                            dipole_body_am2: arr3(&m.dipole_at(t)),
                            b_body_t: arr3(&packet.b_body_t),
                            torque_body_nm: arr3(&m.torque_at(t, &packet.b_body_t)),
                            kappa,
                            h_at_plan_body_nms: h_plan,
                            on_times_s: on,
                        },
                    )?;
                }
                if let Some(c) = ch.attitude_error {
                    log.write_deferred(
                        c,
                        ts,
                        &AttErrMsg {
                            t_s: t,
                            att_err_euler312_arcsec: axes,
                            att_err_angle_arcsec: angle,
                        },
                    )?;
                }
            }
            if opts.record_series {
                series.t_s.push(t);
                series.att_err_euler312_arcsec.push(axes);
                series.att_err_angle_arcsec.push(angle);
                series.omega_body_rad_s.push(arr3(&x.omega_body_rad_s));
                series.q_body_eci.push(arr4(&x.q_body_eci));
                series.h_body_nms.push(arr3(&h_total));
                series.torque_cmd_body_nm.push(arr3(&torque));
                series.eps_f_rad.push(arr3(&tm.eps_f_rad));
                series.status.push(tm.status.0);
                if let Some(m) = &cmg_msg {
                    series.beta_rad.push(m.beta_rad);
                    series.gimbal_rate_cmd_rad_s.push(m.rate_cmd_rad_s);
                    series.f_rho.push(m.f_rho);
                }
            }
        }
        if frame == n_frames {
            break;
        }
        if opts
            .stop
            .as_ref()
            .is_some_and(|s| s.load(Ordering::Relaxed))
        {
            interrupted = true;
            break;
        }
        if frame % progress_every == 0
            && let Some(p) = opts.progress.as_mut()
        {
            p(frame as f64 / n_frames as f64);
        }

        propagate_frame(
            &body,
            &mut x,
            &mut trig_chain,
            &mut increments,
            &out.loads,
            &pulses,
            t,
            t_q,
            h,
            epoch_s,
        );
        if !finite_state(&x) {
            // The log (dropped on return) keeps every message written so far.
            return Err(SimError::Diverged {
                t_s: t + t_q,
                what: "non-finite truth state".into(),
            });
        }
    }
    if let Some(p) = opts.progress.as_mut() {
        p(1.0);
    }

    let (messages, mcap_path) = match log {
        Some((log, _)) => {
            let path = log.path().display().to_string();
            (log.finish()?, Some(path))
        }
        None => (0, None),
    };
    let wall_s = wall.elapsed().as_secs_f64();
    let summary = Summary {
        scenario: s.name.clone(),
        seed,
        sim_time_s: t,
        wall_time_s: wall_s,
        real_time_factor: if wall_s > 0.0 {
            t / wall_s
        } else {
            f64::INFINITY
        },
        interrupted,
        frames,
        messages_logged: messages,
        mcap_path,
        metrics: AttitudeMetrics {
            settle_after_s: settle,
            att_err_rms_arcsec: stats.rms_angle(),
            att_err_max_arcsec: stats.max_angle(),
            att_err_rms_axis_arcsec: stats.rms_axis(),
            last_above_60_arcsec_s: last_above_60,
            max_torque_cmd_nm: max_torque,
            final_h_body_nms: arr3(&body.momentum_body_nms(&x)),
            flagged_frames: flagged,
            propulsion: propulsion.as_ref().map(|_| PropulsionMetrics {
                semi_major_axis_start_m: orbit.sma_start_m,
                semi_major_axis_end_m: semi_major_axis(&x),
                propellant_kg: s.spacecraft.mass_kg - x.mass_kg,
                thruster_commands: orbit.commands,
                scaled_commands: orbit.scaled_commands,
                demanded_force_impulse_ns: orbit.demanded_impulse_ns,
                unloading_periods: orbit.dipole_periods,
                kappa_above_half_periods: orbit.kappa_above_half,
                h_norm_first_plan_nms: orbit.h_norm_at_plans.first().map_or(f64::NAN, |p| p.0),
                h_norm_last_plan_nms: orbit.h_norm_at_plans.last().map_or(f64::NAN, |p| p.0),
                max_h_norm_increase_nms: orbit
                    .h_norm_at_plans
                    .windows(2)
                    .filter(|w| w[0].1.abs() <= 0.5)
                    .map(|w| w[1].0 - w[0].0)
                    .fold(f64::NEG_INFINITY, f64::max),
            }),
            cmg: body.cmg.map(|_| CmgMetrics {
                max_abs_f_rho: cstats.max_abs_f,
                final_abs_f_rho: cstats.final_abs_f,
                min_pair_det: cstats.min_det,
                max_envelope_ratio: cstats.max_env,
                max_rate_cmd_rad_s: cstats.max_rate,
                limited_control_frames: cstats.limited,
            }),
        },
    };
    if let Some(dir) = &opts.out_dir {
        let path = dir.join("summary.json");
        let text = serde_json::to_string_pretty(&summary).unwrap_or_default();
        std::fs::write(&path, text).map_err(|e| SimError::Io { path, source: e })?;
    }
    Ok(RunOutput { summary, series })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The FSW's guidance target (what `Telemetry::q_target_eci` carries) gives the truth
    /// error bit for bit when the navigation is the truth: the shortcut of
    /// [`frame_truth_error`] changes no metric.
    #[test]
    fn fsw_target_gives_the_truth_error_bit_for_bit() {
        let slew = SlewParams {
            t_start_s: 10.0,
            duration_s: 60.0,
            q_body_orb_end: quat_from_euler312(&Vec3::new(0.5, -0.3, 0.2)),
        };
        for sl in [None, Some(&slew)] {
            let q0 = quat_from_euler312(&Vec3::new(0.01, 0.02, -0.03));
            let g = AttitudeGuidance::new(&q0, sl).unwrap();
            for i in 0..200 {
                let t = f64::from(i) * 0.37;
                let a = 0.01 * f64::from(i);
                let x = RigidState {
                    r_eci_m: Vec3::new(6.978e6 * a.cos(), 6.978e6 * a.sin(), 1e5 * a),
                    v_eci_m_s: Vec3::new(-7.5e3 * a.sin(), 1.0e3 * a.cos(), 7.4e3),
                    q_body_eci: Quat::new(0.9, 0.1 * a, -0.2, 0.3).normalize(),
                    omega_body_rad_s: Vec3::zeros(),
                    h_body_nms: Vec3::zeros(),
                    beta_rad: [0.0; 4],
                    beta_rate_rad_s: [0.0; 4],
                    mass_kg: 1000.0,
                };
                let target = g.target(t, &x.r_eci_m, &x.v_eci_m_s).unwrap();
                let shortcut = error_against(&target.q_target_eci, &x.q_body_eci);
                let full = truth_error(&g, t, &x);
                assert_eq!(shortcut.0.to_bits(), full.0.to_bits(), "t = {t}");
                for k in 0..3 {
                    assert_eq!(shortcut.1[k].to_bits(), full.1[k].to_bits(), "t = {t}");
                }
            }
        }
    }
}
