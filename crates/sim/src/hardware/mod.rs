//! Hardware models around the flight computer: sensors and actuators.
pub mod attitude_sensor;
pub mod cmg_cluster;

pub use attitude_sensor::{AttitudeSensor, SensorNoise};
