//! MCAP topics of an attitude run: one flat JSON message type per channel, each with a
//! JSON schema (readable by Foxglove and by the Python `mcap` package).
use crate::log::mcap_log::{ChannelId, FieldKind, LogError, McapLog};
use serde::Serialize;

/// `/truth/state`: the simulated world.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct TruthMsg {
    pub t_s: f64,
    pub r_eci_m: [f64; 3],
    pub v_eci_m_s: [f64; 3],
    pub q_body_eci: [f64; 4],
    pub omega_body_rad_s: [f64; 3],
    pub h_body_nms: [f64; 3],
    /// True attitude error vs the guidance target, 3-1-2 angles (roll, yaw, pitch), arcsec.
    pub att_err_euler312_arcsec: [f64; 3],
    /// True attitude error angle `2 atan2(|e|, |e0|)`, arcsec.
    pub att_err_angle_arcsec: f64,
}

/// `/sensor/packet`: what the flight computer received.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct SensorMsg {
    pub t_s: f64,
    pub q_body_eci: [f64; 4],
    pub omega_body_rad_s: [f64; 3],
    pub r_eci_m: [f64; 3],
    pub v_eci_m_s: [f64; 3],
    pub h_body_nms: [f64; 3],
}

/// `/fsw/telemetry`: the executive's telemetry.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct FswMsg {
    pub t_s: f64,
    pub frame: u64,
    pub control_frame: bool,
    pub q_err: [f64; 4],
    pub delta_phi_rad: [f64; 3],
    pub delta_omega_rad_s: [f64; 3],
    pub eps_f_rad: [f64; 3],
    pub m_tilde_rad_s2: [f64; 3],
    pub torque_required_body_nm: [f64; 3],
    pub status: u16,
}

/// `/actuator/state`: the torque actuator.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct ActuatorMsg {
    pub t_s: f64,
    pub torque_cmd_body_nm: [f64; 3],
    pub h_body_nms: [f64; 3],
    pub limited: bool,
}

/// `/cmg/state`: the CMG cluster (hardware and flight law).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct CmgMsg {
    pub t_s: f64,
    /// True gimbal angles β (rad).
    pub beta_rad: [f64; 4],
    /// Held command u = Sat(β̇^m, Qntr(β̇_0, v)) (rad/s).
    pub rate_cmd_rad_s: [f64; 4],
    /// Actual gimbal rates (rad/s).
    pub rate_actual_rad_s: [f64; 4],
    /// Unquantised law solution v (rad/s).
    pub v_rad_s: [f64; 4],
    /// Cluster momentum H (N·m·s, body axes).
    pub h_body_nms: [f64; 3],
    /// Distribution function f_ρ(β) at the last solve.
    pub f_rho: f64,
    pub det_pair12: f64,
    pub det_pair34: f64,
    pub det_system: f64,
    /// |h_x| / max|h_x|(h_y, h_z): envelope usage (1 = boundary).
    pub envelope_ratio: f64,
    /// Health bits: 1 pair 1-2 near singular, 2 pair 3-4, 4 saturated, 8 invalid input.
    pub health: u16,
    /// Failed CMG in the hardware (1..4, 0 = none).
    pub failed_hw: u8,
    /// Failed CMG as known to the flight law (1..4, 0 = none).
    pub failed_fsw: u8,
}

/// `/truth/attitude_error`: the true attitude error alone (the peer benchmark's log).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct AttErrMsg {
    pub t_s: f64,
    /// 3-1-2 angles (roll, yaw, pitch) of the error, arcsec.
    pub att_err_euler312_arcsec: [f64; 3],
    /// Error angle, arcsec.
    pub att_err_angle_arcsec: f64,
}

/// Every topic a run can log.
pub const ALL_TOPICS: [&str; 9] = [
    "/truth/state",
    "/truth/attitude_error",
    "/sensor/packet",
    "/fsw/telemetry",
    "/actuator/state",
    "/cmg/state",
    "/thrusters/command",
    "/thrusters/state",
    "/magnetic/state",
];

/// `/thrusters/command`: one message per PWM period with a command.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct ThrusterCmdMsg {
    pub t_s: f64,
    /// Demanded force impulse R^p (N·s, body axes).
    pub impulse_force_body_ns: [f64; 3],
    /// Demanded torque impulse M^p (N·m·s, body axes).
    pub impulse_torque_body_nms: [f64; 3],
    /// Explicit-law on-times τ_p (s).
    pub on_times_s: [f64; 8],
    /// Scaling applied to fit the period (1 = demand met).
    pub scale: f64,
    /// Σ τ_p (thruster-seconds).
    pub propellant_time_s: f64,
    /// Demanded − realised force impulse (N·s).
    pub residual_force_ns: [f64; 3],
}

/// `/thrusters/state`: realised thrust (sampled at the logging instant).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct ThrusterStateMsg {
    pub t_s: f64,
    /// R^e (N, body axes).
    pub force_body_n: [f64; 3],
    /// M^e about O (N·m, body axes).
    pub torque_body_nm: [f64; 3],
    /// Thrusters firing.
    pub firing: u8,
    /// Spacecraft mass (kg).
    pub mass_kg: f64,
    /// Osculating semi-major axis (m, vis-viva with point-mass μ).
    pub semi_major_axis_m: f64,
}

/// `/magnetic/state`: magnetorquers and unloading.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct MagneticMsg {
    pub t_s: f64,
    /// Dipole L^m (A·m², body axes).
    pub dipole_body_am2: [f64; 3],
    /// Field B (T, body axes).
    pub b_body_t: [f64; 3],
    /// Torque L^m × B (N·m, body axes).
    pub torque_body_nm: [f64; 3],
    /// κ of the last plan.
    pub kappa: f64,
    /// Cluster momentum H at the last plan (N·m·s, body axes).
    pub h_at_plan_body_nms: [f64; 3],
    /// Planned on-times (s).
    pub on_times_s: [f64; 3],
}

/// The channel ids of a run (`None`: topic not logged).
#[derive(Clone, Copy, Debug, Default)]
pub struct Channels {
    pub truth: Option<ChannelId>,
    pub attitude_error: Option<ChannelId>,
    pub sensor: Option<ChannelId>,
    pub fsw: Option<ChannelId>,
    pub actuator: Option<ChannelId>,
    pub cmg: Option<ChannelId>,
    pub thruster_cmd: Option<ChannelId>,
    pub thruster_state: Option<ChannelId>,
    pub magnetic: Option<ChannelId>,
}

impl Channels {
    /// Registers the requested topics (all of [`ALL_TOPICS`] when `topics` is `None`;
    /// `/cmg/state` only with CMGs) with their schemas.
    pub fn register(
        log: &mut McapLog,
        topics: Option<&[String]>,
        has_cmg: bool,
        has_thrusters: bool,
        has_magnetorquers: bool,
    ) -> Result<Self, LogError> {
        use FieldKind::{Array, Bool, Quat, Scalar, U8, U16, U64, Vec3};
        let want = |t: &str| topics.is_none_or(|l| l.iter().any(|x| x == t));
        let mut ch = Channels::default();
        if want("/truth/state") {
            ch.truth = Some(log.add_fields_channel(
                "/truth/state",
                "gnc.TruthState",
                &[
                    ("t_s", Scalar),
                    ("r_eci_m", Vec3),
                    ("v_eci_m_s", Vec3),
                    ("q_body_eci", Quat),
                    ("omega_body_rad_s", Vec3),
                    ("h_body_nms", Vec3),
                    ("att_err_euler312_arcsec", Vec3),
                    ("att_err_angle_arcsec", Scalar),
                ],
            )?);
        }
        if want("/truth/attitude_error") {
            ch.attitude_error = Some(log.add_fields_channel(
                "/truth/attitude_error",
                "gnc.AttitudeError",
                &[
                    ("t_s", Scalar),
                    ("att_err_euler312_arcsec", Vec3),
                    ("att_err_angle_arcsec", Scalar),
                ],
            )?);
        }
        if want("/sensor/packet") {
            ch.sensor = Some(log.add_fields_channel(
                "/sensor/packet",
                "gnc.SensorPacket",
                &[
                    ("t_s", Scalar),
                    ("q_body_eci", Quat),
                    ("omega_body_rad_s", Vec3),
                    ("r_eci_m", Vec3),
                    ("v_eci_m_s", Vec3),
                    ("h_body_nms", Vec3),
                ],
            )?);
        }
        if want("/fsw/telemetry") {
            ch.fsw = Some(log.add_fields_channel(
                "/fsw/telemetry",
                "gnc.FswTelemetry",
                &[
                    ("t_s", Scalar),
                    ("frame", U64),
                    ("control_frame", Bool),
                    ("q_err", Quat),
                    ("delta_phi_rad", Vec3),
                    ("delta_omega_rad_s", Vec3),
                    ("eps_f_rad", Vec3),
                    ("m_tilde_rad_s2", Vec3),
                    ("torque_required_body_nm", Vec3),
                    ("status", U16),
                ],
            )?);
        }
        if want("/actuator/state") {
            ch.actuator = Some(log.add_fields_channel(
                "/actuator/state",
                "gnc.ActuatorState",
                &[
                    ("t_s", Scalar),
                    ("torque_cmd_body_nm", Vec3),
                    ("h_body_nms", Vec3),
                    ("limited", Bool),
                ],
            )?);
        }
        if has_cmg && want("/cmg/state") {
            ch.cmg = Some(log.add_fields_channel(
                "/cmg/state",
                "gnc.CmgState",
                &[
                    ("t_s", Scalar),
                    ("beta_rad", Array(4)),
                    ("rate_cmd_rad_s", Array(4)),
                    ("rate_actual_rad_s", Array(4)),
                    ("v_rad_s", Array(4)),
                    ("h_body_nms", Vec3),
                    ("f_rho", Scalar),
                    ("det_pair12", Scalar),
                    ("det_pair34", Scalar),
                    ("det_system", Scalar),
                    ("envelope_ratio", Scalar),
                    ("health", U16),
                    ("failed_hw", U8),
                    ("failed_fsw", U8),
                ],
            )?);
        }
        if has_thrusters && want("/thrusters/command") {
            ch.thruster_cmd = Some(log.add_fields_channel(
                "/thrusters/command",
                "gnc.ThrusterCommand",
                &[
                    ("t_s", Scalar),
                    ("impulse_force_body_ns", Vec3),
                    ("impulse_torque_body_nms", Vec3),
                    ("on_times_s", Array(8)),
                    ("scale", Scalar),
                    ("propellant_time_s", Scalar),
                    ("residual_force_ns", Vec3),
                ],
            )?);
        }
        if has_thrusters && want("/thrusters/state") {
            ch.thruster_state = Some(log.add_fields_channel(
                "/thrusters/state",
                "gnc.ThrusterState",
                &[
                    ("t_s", Scalar),
                    ("force_body_n", Vec3),
                    ("torque_body_nm", Vec3),
                    ("firing", U8),
                    ("mass_kg", Scalar),
                    ("semi_major_axis_m", Scalar),
                ],
            )?);
        }
        if has_magnetorquers && want("/magnetic/state") {
            ch.magnetic = Some(log.add_fields_channel(
                "/magnetic/state",
                "gnc.MagneticState",
                &[
                    ("t_s", Scalar),
                    ("dipole_body_am2", Vec3),
                    ("b_body_t", Vec3),
                    ("torque_body_nm", Vec3),
                    ("kappa", Scalar),
                    ("h_at_plan_body_nms", Vec3),
                    ("on_times_s", Vec3),
                ],
            )?);
        }
        Ok(ch)
    }
}
