//! The seam between the attitude law and the torque actuators.
//!
//! The law produces the torque the body must receive, `M^g_k`; an actuator turns it into
//! hardware commands for the coming control period. [`IdealTorque`] realises it directly
//! (with a per-axis limit); the 2-SPE CMG cluster (SPEC §2) plugs in here with gimbal-rate
//! commands.
use super::SensorPacket;
use crate::discrete::sat3;
use crate::error::positive;
use crate::{ParamError, Vec3};

/// What an actuator commands for a period, and the torque it expects to deliver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActuatorCommand<C: Copy> {
    /// Hardware command held over the period.
    pub command: C,
    /// Body torque the command should produce (N·m, body axes).
    pub torque_expected_body_nm: Vec3,
    /// True when the demand was clipped or scaled.
    pub limited: bool,
}

/// A torque actuator driven by the executive once per control period.
pub trait TorqueActuator {
    /// The hardware command type (held by the executive between control instants).
    type Command: Copy + core::fmt::Debug;
    /// Command for the required body torque `M^g_k` given the latest packet.
    fn command(
        &mut self,
        torque_body_nm: &Vec3,
        packet: &SensorPacket,
    ) -> ActuatorCommand<Self::Command>;
    /// The command issued when no valid demand exists (zero torque).
    fn safe_command(&self) -> Self::Command;
}

/// An ideal torque source: delivers `Sat(M_max, M^g)` per axis. In the simulator it is a
/// momentum store (`Ḣ = −M`), so `G = Jω + H` stays meaningful.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IdealTorque {
    max_torque_nm: f64,
}

impl IdealTorque {
    /// Torque source limited to `max_torque_nm > 0` per axis (may be `f64::INFINITY`).
    pub fn new(max_torque_nm: f64) -> Result<Self, ParamError> {
        if max_torque_nm.is_infinite() && max_torque_nm > 0.0 {
            return Ok(Self { max_torque_nm });
        }
        Ok(Self {
            max_torque_nm: positive("max_torque_nm", max_torque_nm)?,
        })
    }
}

impl TorqueActuator for IdealTorque {
    type Command = Vec3;

    fn command(&mut self, torque_body_nm: &Vec3, _packet: &SensorPacket) -> ActuatorCommand<Vec3> {
        let m = sat3(self.max_torque_nm, torque_body_nm);
        ActuatorCommand {
            command: m,
            torque_expected_body_nm: m,
            limited: m != *torque_body_nm,
        }
    }

    fn safe_command(&self) -> Vec3 {
        Vec3::zeros()
    }
}
