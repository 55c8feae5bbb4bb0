//! Hardware models around the flight computer: sensors and actuators.
pub mod attitude_sensor;
pub mod cmg_cluster;
pub mod magnetorquer;
pub mod thruster_bank;

pub use attitude_sensor::{AttitudeSensor, SensorNoise};
