//! Hardware models around the flight computer: sensors and actuators.
pub mod attitude_sensor;

pub use attitude_sensor::{AttitudeSensor, SensorNoise};
