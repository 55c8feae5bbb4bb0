//! What a run reports: the summary (also `summary.json`), its metrics, and the logged
//! series kept in memory.
use serde::Serialize;

/// Figures of merit of an attitude run. The attitude-error figures sample the true error
/// at the flight software's control instants (every `fsw.t_u_s`).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct AttitudeMetrics {
    /// Statistics start here (s).
    pub settle_after_s: f64,
    /// RMS of the true error angle after settling (arcsec).
    pub att_err_rms_arcsec: f64,
    /// Maximum of the true error angle after settling (arcsec).
    pub att_err_max_arcsec: f64,
    /// RMS per 3-1-2 axis (roll, yaw, pitch) after settling (arcsec).
    pub att_err_rms_axis_arcsec: [f64; 3],
    /// Time the error angle last exceeded 60″ (s), NaN if never.
    pub last_above_60_arcsec_s: f64,
    /// Largest commanded torque component over the run (N·m).
    pub max_torque_cmd_nm: f64,
    /// Actuator momentum at the end (N·m·s, body axes).
    pub final_h_body_nms: [f64; 3],
    /// Minor frames with a non-nominal FSW status.
    pub flagged_frames: u64,
    /// CMG figures (absent with the ideal actuator).
    pub cmg: Option<CmgMetrics>,
    /// Thruster and unloading figures (absent without them).
    pub propulsion: Option<PropulsionMetrics>,
}

/// Figures of merit of thrusters and magnetorquers over the run.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct PropulsionMetrics {
    /// Osculating semi-major axis at the start and the end (m).
    pub semi_major_axis_start_m: f64,
    pub semi_major_axis_end_m: f64,
    /// Propellant used (kg).
    pub propellant_kg: f64,
    /// Thruster commands issued and how many were scaled to fit the period.
    pub thruster_commands: u64,
    pub scaled_commands: u64,
    /// Σ |R^p| demanded (N·s).
    pub demanded_force_impulse_ns: f64,
    /// Unloading periods planned, and how many had |κ| > 1/2.
    pub unloading_periods: u64,
    pub kappa_above_half_periods: u64,
    /// |H| at the first and the last unloading plan (N·m·s).
    pub h_norm_first_plan_nms: f64,
    pub h_norm_last_plan_nms: f64,
    /// Largest increase of |H| over a period planned with |κ| ≤ 1/2 (N·m·s; ≤ 0: never).
    pub max_h_norm_increase_nms: f64,
}

/// Figures of merit of the CMG cluster over the run.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct CmgMetrics {
    /// `max |f_ρ(β)|` over the run, after the first control period.
    pub max_abs_f_rho: f64,
    /// `|f_ρ(β)|` at the end.
    pub final_abs_f_rho: f64,
    /// Smallest `min(|sin(β2 − β1)|, |sin(β3 − β4)|)` over the run.
    pub min_pair_det: f64,
    /// Largest envelope usage `|h_x|/max|h_x|` (1 = boundary).
    pub max_envelope_ratio: f64,
    /// Largest gimbal-rate command (rad/s).
    pub max_rate_cmd_rad_s: f64,
    /// Control instants with a saturated or near-singular command.
    pub limited_control_frames: u64,
}

/// What a run reports (also written as `summary.json`).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// Noise seed used.
    pub seed: u64,
    /// Simulated time reached (s).
    pub sim_time_s: f64,
    /// Wall-clock time of the run (s).
    pub wall_time_s: f64,
    /// `sim_time_s / wall_time_s`.
    pub real_time_factor: f64,
    /// True when stopped early.
    pub interrupted: bool,
    /// Minor frames executed.
    pub frames: u64,
    /// MCAP messages written (0 without a log).
    pub messages_logged: u64,
    /// The MCAP file, if any.
    pub mcap_path: Option<String>,
    /// Attitude metrics.
    pub metrics: AttitudeMetrics,
}

/// Logged samples kept in memory (one row per logging instant).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Series {
    pub t_s: Vec<f64>,
    pub att_err_euler312_arcsec: Vec<[f64; 3]>,
    pub att_err_angle_arcsec: Vec<f64>,
    pub omega_body_rad_s: Vec<[f64; 3]>,
    pub q_body_eci: Vec<[f64; 4]>,
    pub h_body_nms: Vec<[f64; 3]>,
    pub torque_cmd_body_nm: Vec<[f64; 3]>,
    pub eps_f_rad: Vec<[f64; 3]>,
    pub status: Vec<u16>,
    /// CMG gimbal angles (empty without CMGs).
    pub beta_rad: Vec<[f64; 4]>,
    /// CMG gimbal-rate commands (empty without CMGs).
    pub gimbal_rate_cmd_rad_s: Vec<[f64; 4]>,
    /// `f_ρ(β)` (empty without CMGs).
    pub f_rho: Vec<f64>,
}

/// Result of a run.
#[derive(Clone, Debug)]
pub struct RunOutput {
    pub summary: Summary,
    pub series: Series,
}
