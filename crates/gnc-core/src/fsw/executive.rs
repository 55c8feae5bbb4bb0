//! The executive: `Fsw::step` once per minor frame `T_q` (SPEC §5).
use super::{ActuatorCommand, FswStatus, SensorPacket, TorqueActuator};
use crate::attitude::attitude_error;
use crate::control::{AttitudeLaw, AttitudeLawInput, AttitudeLawParams};
use crate::error::positive;
use crate::filter::ErrorFilter;
use crate::guidance::{AttitudeGuidance, SlewParams};
use crate::{ParamError, Quat, Vec3, finite};

/// Configuration of the flight application.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FswParams {
    /// Minor frame (measurement and filter) period `T_q` (s).
    pub t_q_s: f64,
    /// Error-filter time constant `T_f` (s, 0 = no filter).
    pub t_f_s: f64,
    /// The attitude law (its `t_u_s` is the control period, a multiple of `T_q`).
    pub law: AttitudeLawParams,
    /// Guidance: orbital-frame hold with offset `Λ^o` (B in O)…
    pub q_body_orb_target: Quat,
    /// …then, optionally, an eigenaxis slew to another offset.
    pub slew: Option<SlewParams>,
}

/// Telemetry of one minor frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Telemetry {
    /// Minor-frame index `s`.
    pub frame: u64,
    /// Packet time (s).
    pub t_s: f64,
    /// True when the law ran this frame.
    pub control_frame: bool,
    /// `Λ^p`, the guidance target attitude at `t_s` from the packet's navigation (`None`
    /// when the orbital frame is undefined).
    pub q_target_eci: Option<Quat>,
    /// `E = Λ̃^p ∘ Λ` from the measurement (short way).
    pub q_err: Quat,
    /// `δφ = 2 e0 e` (rad).
    pub delta_phi_rad: Vec3,
    /// `δω = ω − C_e ω^p` (rad/s).
    pub delta_omega_rad_s: Vec3,
    /// Filtered error `ε^f = −2 e0 e^f` (rad).
    pub eps_f_rad: Vec3,
    /// `m̃` of the last control instant (rad/s²).
    pub m_tilde_rad_s2: Vec3,
    /// `M^g` required by the law at the last control instant (N·m).
    pub torque_required_body_nm: Vec3,
    /// Torque the held actuator command should deliver (N·m).
    pub torque_expected_body_nm: Vec3,
    /// Health flags of this frame.
    pub status: FswStatus,
}

/// Output of one minor frame: the held actuator command and telemetry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FswOutput<C: Copy> {
    /// Command to apply from now until the next control instant.
    pub command: C,
    /// Telemetry.
    pub telemetry: Telemetry,
}

/// The flight application for an actuator `A`.
#[derive(Clone, Debug)]
pub struct Fsw<A: TorqueActuator> {
    frames_per_control: u64,
    frame: u64,
    filter: ErrorFilter,
    law: AttitudeLaw,
    guidance: AttitudeGuidance,
    actuator: A,
    held: ActuatorCommand<A::Command>,
    last_m_tilde: Vec3,
    last_torque_required: Vec3,
    filter_primed: bool,
    torque_ext_est: Vec3,
}

/// `n = T_u / T_q` when it is an integer in `1..=10_000` (to 1e-9 relative).
fn frames_per_control(t_q_s: f64, t_u_s: f64) -> Result<u64, ParamError> {
    let t_q = positive("t_q_s", t_q_s)?;
    let t_u = positive("law.t_u_s", t_u_s)?;
    let ratio = t_u / t_q;
    let n = libm::round(ratio);
    if (1.0..=10_000.0).contains(&n) && (ratio - n).abs() <= 1e-9 * ratio {
        Ok(n as u64)
    } else {
        Err(ParamError::new(
            "law.t_u_s",
            t_u_s,
            "an integer multiple (1..=10000) of t_q_s",
        ))
    }
}

impl<A: TorqueActuator> Fsw<A> {
    /// Builds the application; every parameter is validated here.
    pub fn new(params: &FswParams, actuator: A) -> Result<Self, ParamError> {
        let n = frames_per_control(params.t_q_s, params.law.t_u_s)?;
        let safe = actuator.safe_command();
        Ok(Self {
            frames_per_control: n,
            frame: 0,
            filter: ErrorFilter::new(params.t_q_s, params.t_f_s)?,
            law: AttitudeLaw::new(&params.law)?,
            guidance: AttitudeGuidance::new(&params.q_body_orb_target, params.slew.as_ref())?,
            actuator,
            held: ActuatorCommand {
                command: safe,
                torque_expected_body_nm: Vec3::zeros(),
                limited: false,
            },
            last_m_tilde: Vec3::zeros(),
            last_torque_required: Vec3::zeros(),
            filter_primed: false,
            torque_ext_est: Vec3::zeros(),
        })
    }

    /// Minor frames per control period, `n = T_u/T_q`.
    pub fn frames_per_control(&self) -> u64 {
        self.frames_per_control
    }

    /// The actuator (e.g. to inspect its state).
    pub fn actuator(&self) -> &A {
        &self.actuator
    }

    /// The guidance programme.
    pub fn guidance(&self) -> &AttitudeGuidance {
        &self.guidance
    }

    /// Feed-forward of a known external torque (N·m, body axes) over the coming control
    /// period, e.g. the planned magnetorquer `L × B` or thruster moments: the actuator is
    /// asked for `M^g − M_ext`. A non-finite value is ignored (zero is used).
    pub fn set_torque_feedforward(&mut self, torque_ext_body_nm: &Vec3) {
        self.torque_ext_est = if finite::vec3(torque_ext_body_nm) {
            *torque_ext_body_nm
        } else {
            Vec3::zeros()
        };
    }

    /// Mutable access to the actuator (e.g. to report a failure).
    pub fn actuator_mut(&mut self) -> &mut A {
        &mut self.actuator
    }

    /// One minor frame. Never panics; invalid inputs give flagged, safe outputs.
    pub fn step(&mut self, packet: &SensorPacket) -> FswOutput<A::Command> {
        let frame = self.frame;
        self.frame = self.frame.wrapping_add(1);
        let control_frame = frame.is_multiple_of(self.frames_per_control);
        let mut status = FswStatus::default();
        let mut telemetry = Telemetry {
            frame,
            t_s: packet.t_s,
            control_frame,
            q_target_eci: None,
            q_err: Quat::identity(),
            delta_phi_rad: Vec3::zeros(),
            delta_omega_rad_s: Vec3::zeros(),
            eps_f_rad: Vec3::zeros(),
            m_tilde_rad_s2: self.last_m_tilde,
            torque_required_body_nm: self.last_torque_required,
            torque_expected_body_nm: self.held.torque_expected_body_nm,
            status,
        };

        // A measured attitude within 1 % of unit norm (NaN or ∞ fails the range) and a
        // finite rate; normalised with the norm already taken.
        let n = packet.q_body_eci.norm();
        let q_meas = ((0.99..=1.01).contains(&n) && finite::vec3(&packet.omega_body_rad_s))
            .then(|| packet.q_body_eci * (1.0 / n));
        let target = self
            .guidance
            .target(packet.t_s, &packet.r_eci_m, &packet.v_eci_m_s);
        if q_meas.is_none() {
            status.set(FswStatus::ATTITUDE_INVALID);
        }
        if target.is_none() {
            status.set(FswStatus::NAVIGATION_INVALID);
        }
        telemetry.q_target_eci = target.map(|t| t.q_target_eci);

        let measured = q_meas.zip(target).and_then(|(q, tgt)| {
            let err = attitude_error(
                &q,
                &packet.omega_body_rad_s,
                &tgt.q_target_eci,
                &tgt.omega_target_rad_s,
            );
            let e = err.q_err.imag();
            if !self.filter_primed {
                self.filter.prime(&e);
                self.filter_primed = true;
            }
            let e_f = self.filter.step(&e)?;
            Some((err, tgt, e_f * (-2.0 * err.q_err.w)))
        });

        if let Some((err, _, eps_f)) = &measured {
            telemetry.q_err = err.q_err;
            telemetry.delta_phi_rad = err.delta_phi_rad;
            telemetry.delta_omega_rad_s = err.delta_omega_rad_s;
            telemetry.eps_f_rad = *eps_f;
        }

        if control_frame {
            let law_out = measured.and_then(|(err, tgt, eps_f)| {
                self.law.step(&AttitudeLawInput {
                    eps_f_rad: eps_f,
                    omega_body_rad_s: packet.omega_body_rad_s,
                    h_body_nms: packet.h_body_nms,
                    c_e: err.c_e,
                    omega_target_rad_s: tgt.omega_target_rad_s,
                    omega_dot_target_rad_s2: tgt.omega_dot_target_rad_s2,
                })
            });
            match law_out {
                Some(out) => {
                    self.last_m_tilde = out.m_tilde_rad_s2;
                    // J ω̇ = M^g + M_ext − ω × G: the actuator supplies the law's torque
                    // less the external torque the flight software expects.
                    let required = out.torque_body_nm - self.torque_ext_est;
                    self.last_torque_required = required;
                    self.held = self.actuator.command(&required, packet);
                }
                None => {
                    if measured.is_some() {
                        status.set(FswStatus::LAW_INVALID);
                    }
                    status.set(FswStatus::SAFE_COMMAND);
                    self.last_m_tilde = Vec3::zeros();
                    self.last_torque_required = Vec3::zeros();
                    self.held = ActuatorCommand {
                        command: self.actuator.safe_command(),
                        torque_expected_body_nm: Vec3::zeros(),
                        limited: false,
                    };
                }
            }
            telemetry.m_tilde_rad_s2 = self.last_m_tilde;
            telemetry.torque_required_body_nm = self.last_torque_required;
            telemetry.torque_expected_body_nm = self.held.torque_expected_body_nm;
        }
        if self.held.limited {
            status.set(FswStatus::ACTUATOR_LIMITED);
        }
        telemetry.status = status;
        FswOutput {
            command: self.held.command,
            telemetry,
        }
    }
}
