//! The CMG cluster behind the executive's actuator seam (SPEC §2, §5): the law's required
//! torque `M^g_k` becomes `m^g = −Rᵗ M^g_k / h_g`, the explicit law (or the three-CMG law
//! after a failure) gives `v_k` at the measured `β_k`, and the command is
//! `u_k = Sat(β̇^m, Qntr(β̇_0, v_k))`, held over `T_u`.
use super::Gimbals;
use super::command::GimbalRateCommand;
use super::degraded::DegradedLaw;
use super::distribution::{Distribution, PairState};
use super::explicit_law::{CmgHealth, ExplicitLaw};
use super::geometry::Cluster2Spe;
use crate::fsw::{ActuatorCommand, SensorPacket, TorqueActuator};
use crate::{Mat3, ParamError, Vec3};

/// Parameters of the CMG actuator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CmgActuatorParams {
    /// Rotor momentum `h_g` (N·m·s).
    pub h_g_nms: f64,
    /// Mounting `R` (cluster → body).
    pub r_body_cluster: Mat3,
    /// Distribution parameter `ρ` (0 < ρ < 1).
    pub rho: f64,
    /// Return gain `k_f` of `Φ_ρ = −k_f f_ρ` (1/s).
    pub k_f_per_s: f64,
    /// `β̇^m` (rad/s).
    pub rate_max_rad_s: f64,
    /// `β̇_0` (rad/s).
    pub rate_quantum_rad_s: f64,
    /// Singular threshold on the pair (or three-CMG) determinants.
    pub delta_sing: f64,
    /// Damping of the singularity-robust inverse.
    pub lambda0: f64,
}

impl CmgActuatorParams {
    /// The EO choice: `h_g = 25 N·m·s`, `ρ = 0.5`, `k_f = 0.5 s⁻¹`, `β̇^m = 1 rad/s`,
    /// `β̇_0 = 1e-4 rad/s`, `δ = 0.05`, `λ0 = 0.05`, cluster axes = body axes.
    pub fn eo_default() -> Self {
        Self {
            h_g_nms: 25.0,
            r_body_cluster: Mat3::identity(),
            rho: 0.5,
            k_f_per_s: 0.5,
            rate_max_rad_s: 1.0,
            rate_quantum_rad_s: 1e-4,
            delta_sing: 0.05,
            lambda0: 0.05,
        }
    }
}

/// What the CMG actuator did at the last control instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CmgTelemetry {
    /// Unquantised solution `v_k` (rad/s).
    pub v_rad_s: Gimbals,
    /// Command `u_k` (rad/s).
    pub u_rad_s: Gimbals,
    /// Health of the explicit law (pair determinants, `f_ρ`, flags).
    pub health: CmgHealth,
    /// Some gimbal rate saturated at `β̇^m`.
    pub saturated: bool,
    /// Failed CMG in use by the law (index 0..4), if any.
    pub failed: Option<usize>,
    /// `det A_3` of the three-CMG law (NaN when four are in use).
    pub det_degraded: f64,
}

/// The actuator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CmgActuator {
    cluster: Cluster2Spe,
    law: ExplicitLaw,
    degraded: DegradedLaw,
    command: GimbalRateCommand,
    failed: Option<usize>,
    last: CmgTelemetry,
}

impl CmgActuator {
    /// Validates every parameter.
    pub fn new(p: &CmgActuatorParams) -> Result<Self, ParamError> {
        let cluster = Cluster2Spe::new(p.h_g_nms, &p.r_body_cluster)?;
        let law = ExplicitLaw::new(
            Distribution::new(p.rho, p.k_f_per_s)?,
            p.delta_sing,
            p.lambda0,
        )?;
        Ok(Self {
            cluster,
            law,
            degraded: DegradedLaw::new(p.delta_sing, p.lambda0)?,
            command: GimbalRateCommand::new(p.rate_max_rad_s, p.rate_quantum_rad_s)?,
            failed: None,
            last: CmgTelemetry {
                v_rad_s: [0.0; 4],
                u_rad_s: [0.0; 4],
                health: law.solve(&[0.0, 1.0, 0.0, 1.0], &Vec3::zeros()).health,
                saturated: false,
                failed: None,
                det_degraded: f64::NAN,
            },
        })
    }

    /// The cluster geometry.
    pub fn cluster(&self) -> &Cluster2Spe {
        &self.cluster
    }

    /// The explicit law.
    pub fn law(&self) -> &ExplicitLaw {
        &self.law
    }

    /// Declares CMG `index` (0..4) failed (switching to the three-CMG law) or, with
    /// `None`, all four healthy. An index ≥ 4 is ignored and returns `false`.
    pub fn set_failed(&mut self, index: Option<usize>) -> bool {
        match index {
            Some(i) if i > 3 => false,
            other => {
                self.failed = other;
                true
            }
        }
    }

    /// Telemetry of the last control instant.
    pub fn telemetry(&self) -> &CmgTelemetry {
        &self.last
    }
}

impl TorqueActuator for CmgActuator {
    type Command = Gimbals;

    fn command(
        &mut self,
        torque_body_nm: &Vec3,
        packet: &SensorPacket,
    ) -> ActuatorCommand<Gimbals> {
        let beta = packet.gimbal_angles_rad;
        let m_g = self.cluster.normalised_rate_for_torque(torque_body_nm);
        // sin/cos of the measured angles once: the law and the expected torque share them.
        let pairs = beta
            .iter()
            .all(|b| b.is_finite())
            .then(|| PairState::at(&beta));
        let nominal = match &pairs {
            Some(p) => self.law.solve_at(p, &m_g),
            None => self.law.solve(&beta, &m_g),
        };
        let (v, det_degraded, degraded_flag) = match self.failed {
            None => (nominal.v_rad_s, f64::NAN, false),
            Some(k) => {
                let d = self.degraded.solve(&beta, &m_g, k);
                (d.v_rad_s, d.det, d.near_singular || d.invalid_input)
            }
        };
        let (u, saturated) = self.command.apply(&v);
        self.last = CmgTelemetry {
            v_rad_s: v,
            u_rad_s: u,
            health: nominal.health,
            saturated,
            failed: self.failed,
            det_degraded,
        };
        let law_flag = match self.failed {
            None => !nominal.health.nominal(),
            Some(_) => degraded_flag,
        };
        ActuatorCommand {
            command: u,
            torque_expected_body_nm: match &pairs {
                Some(p) => self.cluster.torque_body_nm_trig(&p.s, &p.x, &u),
                None => self.cluster.torque_body_nm(&beta, &u),
            },
            limited: saturated || law_flag,
        }
    }

    fn safe_command(&self) -> Gimbals {
        [0.0; 4]
    }
}
