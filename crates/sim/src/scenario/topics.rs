//! MCAP topics of an attitude run: one flat JSON message type per channel, each with a
//! JSON schema (readable by Foxglove and by the Python `mcap` package).
use crate::log::mcap_log::{ChannelId, FieldKind, LogError, McapLog, json_schema_for_f64_fields};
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

/// Registers `/cmg/state`.
pub fn register_cmg(log: &mut McapLog) -> Result<ChannelId, LogError> {
    use FieldKind::{Array, Integer, Scalar, Vec3};
    let schema = json_schema_for_f64_fields(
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
            ("health", Integer),
            ("failed_hw", Integer),
            ("failed_fsw", Integer),
        ],
    );
    log.add_channel("/cmg/state", "gnc.CmgState", &schema)
}

/// The channel ids of a run.
#[derive(Clone, Copy, Debug)]
pub struct Channels {
    pub truth: ChannelId,
    pub sensor: ChannelId,
    pub fsw: ChannelId,
    pub actuator: ChannelId,
}

impl Channels {
    /// Registers the four channels with their schemas.
    pub fn register(log: &mut McapLog) -> Result<Self, LogError> {
        use FieldKind::{Bool, Integer, Quat, Scalar, Vec3};
        let truth = json_schema_for_f64_fields(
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
        );
        let sensor = json_schema_for_f64_fields(
            "gnc.SensorPacket",
            &[
                ("t_s", Scalar),
                ("q_body_eci", Quat),
                ("omega_body_rad_s", Vec3),
                ("r_eci_m", Vec3),
                ("v_eci_m_s", Vec3),
                ("h_body_nms", Vec3),
            ],
        );
        let fsw = json_schema_for_f64_fields(
            "gnc.FswTelemetry",
            &[
                ("t_s", Scalar),
                ("frame", Integer),
                ("control_frame", Bool),
                ("q_err", Quat),
                ("delta_phi_rad", Vec3),
                ("delta_omega_rad_s", Vec3),
                ("eps_f_rad", Vec3),
                ("m_tilde_rad_s2", Vec3),
                ("torque_required_body_nm", Vec3),
                ("status", Integer),
            ],
        );
        let actuator = json_schema_for_f64_fields(
            "gnc.ActuatorState",
            &[
                ("t_s", Scalar),
                ("torque_cmd_body_nm", Vec3),
                ("h_body_nms", Vec3),
                ("limited", Bool),
            ],
        );
        Ok(Self {
            truth: log.add_channel("/truth/state", "gnc.TruthState", &truth)?,
            sensor: log.add_channel("/sensor/packet", "gnc.SensorPacket", &sensor)?,
            fsw: log.add_channel("/fsw/telemetry", "gnc.FswTelemetry", &fsw)?,
            actuator: log.add_channel("/actuator/state", "gnc.ActuatorState", &actuator)?,
        })
    }
}
