//! The sensor packet delivered to the executive at each minor frame.
use crate::{Quat, Vec3};

/// Measurements at `t_s = s T_q` (SPEC §5): strapdown INS attitude corrected by star
/// trackers, INS body rate, GNSS position and velocity, actuator momentum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorPacket {
    /// Measurement time (s since the scenario epoch).
    pub t_s: f64,
    /// Measured attitude `Λ` (B in I).
    pub q_body_eci: Quat,
    /// Measured body rate `ω` (rad/s, body axes).
    pub omega_body_rad_s: Vec3,
    /// GNSS position (m, inertial).
    pub r_eci_m: Vec3,
    /// GNSS velocity (m/s, inertial).
    pub v_eci_m_s: Vec3,
    /// Actuator angular momentum `H` (N·m·s, body axes), e.g. from measured gimbal angles.
    pub h_body_nms: Vec3,
    /// Measured CMG gimbal angles `β_s` (rad; zeros without CMGs).
    pub gimbal_angles_rad: [f64; 4],
    /// Magnetometer: geomagnetic induction `B` (tesla, body axes; zero without one).
    pub b_body_t: Vec3,
}

impl Default for SensorPacket {
    fn default() -> Self {
        Self {
            t_s: 0.0,
            q_body_eci: Quat::identity(),
            omega_body_rad_s: Vec3::zeros(),
            r_eci_m: Vec3::zeros(),
            v_eci_m_s: Vec3::zeros(),
            h_body_nms: Vec3::zeros(),
            gimbal_angles_rad: [0.0; 4],
            b_body_t: Vec3::zeros(),
        }
    }
}
