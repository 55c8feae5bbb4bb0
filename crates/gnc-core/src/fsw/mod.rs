//! The multi-rate flight executive (SPEC §5): one call per minor frame `T_q`.
//!
//! Every minor frame: screen the sensor packet, compute guidance and the error
//! quaternion, filter its vector part. Every `T_u = n T_q` (frames `s ≡ 0 mod n`): run
//! the attitude law, hand the required torque to the actuator seam
//! ([`TorqueActuator`]), hold the command until the next control instant.
pub mod actuator;
pub mod executive;
pub mod packet;
pub mod propulsion;
pub mod status;

pub use actuator::{ActuatorCommand, IdealTorque, TorqueActuator};
pub use executive::{Fsw, FswOutput, FswParams, Telemetry};
pub use packet::SensorPacket;
pub use propulsion::{
    BurnSession, DipoleCommand, Propulsion, PropulsionOutput, PropulsionParams, ThrusterCommand,
    ThrusterConfig, UnloadingConfig,
};
pub use status::FswStatus;
