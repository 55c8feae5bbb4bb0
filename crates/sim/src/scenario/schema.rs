//! The scenario file schema (TOML; also accepted as JSON from Python).
//!
//! Units are in the field names. Angles are in degrees or arc-seconds here, at the edge,
//! and converted to radians when the run is built. Unknown fields are errors.
use crate::log::encoding::MessageEncoding;
use crate::log::mcap_log::ChunkCompression;
use serde::{Deserialize, Serialize};

/// A whole scenario.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Short identifier, used for output names.
    pub name: String,
    /// What the scenario shows.
    #[serde(default)]
    pub description: String,
    /// Start epoch (UTC); MCAP timestamps are this epoch + simulation time.
    #[serde(default)]
    pub epoch: Epoch,
    /// Durations and steps.
    pub simulation: Simulation,
    /// Mass properties.
    pub spacecraft: Spacecraft,
    /// Initial orbit.
    pub orbit: CircularOrbit,
    /// Initial attitude and rate relative to the orbital frame.
    #[serde(default)]
    pub initial_attitude: InitialAttitude,
    /// Sensor noise and the minor-frame period.
    #[serde(default)]
    pub sensors: Sensors,
    /// Flight-software tuning.
    #[serde(default)]
    pub fsw: FswConfig,
    /// Torque actuator.
    #[serde(default)]
    pub actuator: Actuator,
    /// Environment models.
    #[serde(default)]
    pub environment: Environment,
    /// Eight PWM thrusters (SPEC §3), if fitted.
    #[serde(default)]
    pub thrusters: Option<ThrustersConfig>,
    /// Orbit-keeping burn sessions (at most 4; need thrusters).
    #[serde(default)]
    pub burns: Vec<Burn>,
    /// Magnetorquers with momentum unloading (SPEC §4), if fitted.
    #[serde(default)]
    pub magnetorquers: Option<MagnetorquersConfig>,
    /// Which figures of merit to compute.
    #[serde(default)]
    pub metrics: Metrics,
}

/// Start epoch.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Epoch {
    /// Seconds since 1970-01-01T00:00:00 UTC (default: EO epoch 2015-01-22T08:00:00Z).
    #[serde(default = "default_epoch")]
    pub unix_utc_s: f64,
}

fn default_epoch() -> f64 {
    1_421_913_600.0
}

impl Default for Epoch {
    fn default() -> Self {
        Self {
            unix_utc_s: default_epoch(),
        }
    }
}

/// Durations and steps.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Simulation {
    /// Simulated time span (s).
    pub duration_s: f64,
    /// Dynamics integration step (s); must divide `sensors.t_q_s`.
    #[serde(default = "default_dt")]
    pub dt_dynamics_s: f64,
    /// Logging period (s); a multiple of `sensors.t_q_s`.
    #[serde(default = "default_log_every")]
    pub log_every_s: f64,
    /// Random seed of the sensor noise (the CLI's `--seed` overrides it).
    #[serde(default)]
    pub seed: u64,
    /// MCAP topics to log (default: all of them; see `topics::ALL_TOPICS`).
    #[serde(default)]
    pub log_topics: Option<Vec<String>>,
    /// Message encoding of the MCAP log: `"json"` (default) or `"cdr"`.
    #[serde(default)]
    pub log_encoding: MessageEncoding,
    /// Chunk compression of the MCAP log: `"zstd"` (default) or `"none"`.
    #[serde(default)]
    pub log_compression: ChunkCompression,
}

fn default_dt() -> f64 {
    0.125
}
fn default_log_every() -> f64 {
    0.25
}

/// Mass properties.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Spacecraft {
    /// Mass (kg).
    pub mass_kg: f64,
    /// Inertia about the centre of mass, body axes (kg·m²), rows.
    pub inertia_kg_m2: [[f64; 3]; 3],
    /// Include the gravity-gradient torque.
    #[serde(default = "yes")]
    pub gravity_gradient: bool,
}

fn yes() -> bool {
    true
}

/// A circular orbit.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CircularOrbit {
    /// Altitude above the equatorial radius (km).
    pub altitude_km: f64,
    /// Inclination (deg).
    pub inclination_deg: f64,
    /// Right ascension of the ascending node (deg).
    pub raan_deg: f64,
    /// Argument of latitude at the start (deg).
    #[serde(default)]
    pub arg_latitude_deg: f64,
}

/// Initial attitude: a rotation `angle_deg` about `axis_body` away from the orbital frame.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct InitialAttitude {
    /// Rotation axis (body axes, normalised here).
    #[serde(default = "default_axis")]
    pub axis_body: [f64; 3],
    /// Rotation angle (deg).
    #[serde(default)]
    pub angle_deg: f64,
    /// Body rate relative to the orbital frame (deg/s, body axes).
    #[serde(default)]
    pub rate_rel_orbital_deg_s: [f64; 3],
}

fn default_axis() -> [f64; 3] {
    [1.0, 0.0, 0.0]
}

impl Default for InitialAttitude {
    fn default() -> Self {
        Self {
            axis_body: default_axis(),
            angle_deg: 0.0,
            rate_rel_orbital_deg_s: [0.0; 3],
        }
    }
}

/// Sensors.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Sensors {
    /// Minor frame: measurement and filter period `T_q` (s).
    #[serde(default = "default_t_q")]
    pub t_q_s: f64,
    /// Attitude noise, 1σ per axis (arc-seconds).
    #[serde(default = "default_att_noise")]
    pub attitude_noise_arcsec: f64,
    /// Body-rate noise, 1σ per axis (rad/s).
    #[serde(default = "default_rate_noise")]
    pub rate_noise_rad_s: f64,
    /// GNSS position noise, 1σ per axis (m).
    #[serde(default)]
    pub position_noise_m: f64,
    /// GNSS velocity noise, 1σ per axis (m/s).
    #[serde(default)]
    pub velocity_noise_m_s: f64,
}

fn default_t_q() -> f64 {
    0.125
}
fn default_att_noise() -> f64 {
    3.0
}
fn default_rate_noise() -> f64 {
    1e-6
}

impl Default for Sensors {
    fn default() -> Self {
        Self {
            t_q_s: default_t_q(),
            attitude_noise_arcsec: default_att_noise(),
            rate_noise_rad_s: default_rate_noise(),
            position_noise_m: 0.0,
            velocity_noise_m_s: 0.0,
        }
    }
}

/// Flight-software tuning (SPEC §5). Defaults: the EO tuning of `gnc-core`.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct FswConfig {
    /// Control period `T_u` (s), a multiple of `sensors.t_q_s`.
    #[serde(default = "default_t_u")]
    pub t_u_s: f64,
    /// Error-filter time constant `T_f` (s; 0 = none).
    #[serde(default = "default_t_f")]
    pub t_f_s: f64,
    /// Lead time constants `τ1` (s).
    #[serde(default = "default_tau1")]
    pub tau1_s: [f64; 3],
    /// Lag time constants `τ2` (s).
    #[serde(default = "default_tau2")]
    pub tau2_s: [f64; 3],
    /// Gains `k` (s⁻²).
    #[serde(default = "default_k")]
    pub k_per_s2: [f64; 3],
    /// Held attitude relative to the orbital frame, 3-1-2 angles (roll, yaw, pitch; deg).
    #[serde(default)]
    pub target_euler312_deg: [f64; 3],
    /// Optional eigenaxis slew to another orbital-frame attitude.
    #[serde(default)]
    pub slew: Option<Slew>,
}

/// An eigenaxis slew (SPEC §1 guidance; profile in `gnc_core::guidance::slew`).
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Slew {
    /// Start time (s).
    pub start_s: f64,
    /// Duration (s).
    pub duration_s: f64,
    /// Final attitude relative to the orbital frame, 3-1-2 angles (deg).
    pub to_euler312_deg: [f64; 3],
}

fn eo_law() -> gnc_core::control::AttitudeLawParams {
    gnc_core::control::AttitudeLawParams::eo_default(gnc_core::Mat3::identity())
}
fn default_t_u() -> f64 {
    eo_law().t_u_s
}
fn default_t_f() -> f64 {
    0.25
}
fn default_tau1() -> [f64; 3] {
    eo_law().tau1_s
}
fn default_tau2() -> [f64; 3] {
    eo_law().tau2_s
}
fn default_k() -> [f64; 3] {
    eo_law().k_per_s2
}

impl Default for FswConfig {
    fn default() -> Self {
        Self {
            t_u_s: default_t_u(),
            t_f_s: default_t_f(),
            tau1_s: default_tau1(),
            tau2_s: default_tau2(),
            k_per_s2: default_k(),
            target_euler312_deg: [0.0; 3],
            slew: None,
        }
    }
}

/// Torque actuator choice.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields, tag = "kind", rename_all = "snake_case")]
pub enum Actuator {
    /// An ideal momentum-exchange torque source limited per axis.
    IdealTorque {
        /// Per-axis torque limit (N·m).
        max_torque_nm: f64,
    },
    /// The 2-SPE cluster of four CMGs (SPEC §2).
    Cmg2spe(Box<CmgConfig>),
}

impl Default for Actuator {
    fn default() -> Self {
        Self::IdealTorque {
            max_torque_nm: 20.0,
        }
    }
}

fn eo_cmg() -> gnc_core::cmg::CmgActuatorParams {
    gnc_core::cmg::CmgActuatorParams::eo_default()
}
fn d_h_g() -> f64 {
    eo_cmg().h_g_nms
}
fn d_rho() -> f64 {
    eo_cmg().rho
}
fn d_k_f() -> f64 {
    eo_cmg().k_f_per_s
}
fn d_rate_max() -> f64 {
    eo_cmg().rate_max_rad_s
}
fn d_quantum() -> f64 {
    eo_cmg().rate_quantum_rad_s
}
fn d_delta() -> f64 {
    eo_cmg().delta_sing
}
fn d_lambda() -> f64 {
    eo_cmg().lambda0
}
fn d_hw_limit() -> f64 {
    1.2
}

/// The CMG cluster: flight law parameters and hardware.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CmgConfig {
    /// Rotor momentum `h_g` (N·m·s).
    #[serde(default = "d_h_g")]
    pub h_g_nms: f64,
    /// Cluster mounting: 3-1-2 angles of the cluster basis in body axes (deg).
    #[serde(default)]
    pub mount_euler312_deg: [f64; 3],
    /// Distribution parameter `ρ` (0 < ρ < 1).
    #[serde(default = "d_rho")]
    pub rho: f64,
    /// `k_f` of `Φ_ρ = −k_f f_ρ` (1/s).
    #[serde(default = "d_k_f")]
    pub k_f_per_s: f64,
    /// Commanded-rate saturation `β̇^m` (rad/s).
    #[serde(default = "d_rate_max")]
    pub rate_max_rad_s: f64,
    /// Rate quantum `β̇_0` (rad/s).
    #[serde(default = "d_quantum")]
    pub rate_quantum_rad_s: f64,
    /// Singular threshold on the pair determinants.
    #[serde(default = "d_delta")]
    pub delta_sing: f64,
    /// Damping of the singularity-robust inverse.
    #[serde(default = "d_lambda")]
    pub lambda0: f64,
    /// Hardware gimbal-rate limit (rad/s).
    #[serde(default = "d_hw_limit")]
    pub hw_rate_limit_rad_s: f64,
    /// Gimbal servo time constant (s; 0 = ideal).
    #[serde(default)]
    pub servo_lag_s: f64,
    /// Initial cluster momentum (N·m·s, body axes), realised on `f_ρ = 0`.
    #[serde(default)]
    pub initial_h_body_nms: [f64; 3],
    /// Gimbal-angle measurement noise, 1σ (rad).
    #[serde(default)]
    pub gimbal_noise_rad: f64,
    /// Failure injection.
    #[serde(default)]
    pub failure: Option<CmgFailure>,
}

/// One CMG failing at a given time.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CmgFailure {
    /// Which CMG (1..4).
    pub cmg: u8,
    /// When it fails (s).
    pub at_s: f64,
    /// `stuck` or `rotor_off`.
    pub kind: crate::hardware::cmg_cluster::CmgFailureKind,
    /// Delay before the flight software is told and switches to the three-CMG law (s).
    #[serde(default = "d_detect")]
    pub detection_delay_s: f64,
}

fn d_detect() -> f64 {
    1.0
}

/// Environment models.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Environment {
    /// `point_mass` or `j2`.
    #[serde(default)]
    pub gravity: GravityModel,
}

impl Default for Environment {
    fn default() -> Self {
        Self {
            gravity: GravityModel::PointMass,
        }
    }
}

/// Orbit gravity model.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum GravityModel {
    /// Central term only.
    #[default]
    PointMass,
    /// Central + J2 (EGM96 value).
    J2,
}

/// Figures of merit.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Metrics {
    /// Attitude-error statistics are taken from this time on (s), sampled at the flight
    /// software's control instants (every `fsw.t_u_s`).
    #[serde(default = "default_settle")]
    pub settle_after_s: f64,
}

fn default_settle() -> f64 {
    200.0
}

impl Default for Metrics {
    fn default() -> Self {
        Self {
            settle_after_s: default_settle(),
        }
    }
}

/// Which shipped thruster geometry.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ThrusterLayoutChoice {
    /// EO: eight electric thrusters at the body corners, `P^m = 83 mN`.
    Eo,
    /// RV: eight DST-25, `P^m = 25 N`.
    Rv,
}

/// The thruster subsystem.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ThrustersConfig {
    /// Geometry (`gnc_core::thrusters::ThrusterLayout::{eo_default, rv_default}`).
    pub layout: ThrusterLayoutChoice,
    /// Effective exhaust velocity (m/s). EO gives none: 15 690 m/s is the SPT-100's
    /// 1600 s, the Hall thruster whose nominal thrust is EO's 83 mN.
    pub isp_m_s: f64,
    /// PWM period `T_u^e` (s).
    pub period_s: f64,
    /// Minimum on-time `τ_m` (s).
    #[serde(default)]
    pub min_on_s: f64,
    /// Command delay `T_zu^e` (s).
    #[serde(default)]
    pub delay_s: f64,
    /// Failed-off thrusters (1..8).
    #[serde(default)]
    pub failed: Vec<u8>,
}

/// One orbit-keeping session: `periods` PWM periods from `start_s`, total `impulse_ns`
/// along the orbital velocity.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Burn {
    /// Start (s).
    pub start_s: f64,
    /// PWM periods.
    pub periods: u32,
    /// Impulse (N·s).
    pub impulse_ns: f64,
}

/// Magnetorquers and the unloading law.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MagnetorquersConfig {
    /// `l^m` (A·m²).
    pub dipole_max_am2: f64,
    /// `T_u^m` (s).
    pub period_s: f64,
    /// `T_zu^m` (s).
    #[serde(default)]
    pub delay_s: f64,
    /// Unloading from (s).
    #[serde(default)]
    pub start_s: f64,
    /// Unloading until (s; default: the whole run).
    #[serde(default)]
    pub stop_s: Option<f64>,
    /// Target cluster momentum (N·m·s, body axes).
    #[serde(default)]
    pub h_target_body_nms: [f64; 3],
}
