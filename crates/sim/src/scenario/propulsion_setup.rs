//! Building the propulsion executive and its hardware from a scenario, and the orbit
//! bookkeeping of a run.
use super::propagate::Pulses;
use super::schema::{Scenario, ThrusterLayoutChoice};
use crate::SimError;
use crate::dynamics::RigidState;
use crate::env::MU_EARTH_M3_S2;
use crate::hardware::magnetorquer::Magnetorquers;
use crate::hardware::thruster_bank::ThrusterBank;
use gnc_core::Vec3;
use gnc_core::fsw::{BurnSession, Propulsion, PropulsionParams, ThrusterConfig, UnloadingConfig};
use gnc_core::thrusters::ThrusterLayout;

/// Orbit and propulsion bookkeeping of a run.
#[derive(Default)]
pub(crate) struct OrbitStats {
    pub(crate) sma_start_m: f64,
    pub(crate) commands: u64,
    pub(crate) scaled_commands: u64,
    pub(crate) demanded_impulse_ns: f64,
    pub(crate) dipole_periods: u64,
    pub(crate) kappa_above_half: u64,
    /// (|H|, κ) at each unloading plan.
    pub(crate) h_norm_at_plans: Vec<(f64, f64)>,
}

/// Osculating semi-major axis from vis-viva (point-mass μ).
pub(crate) fn semi_major_axis(x: &RigidState) -> f64 {
    let r = x.r_eci_m.norm();
    1.0 / (2.0 / r - x.v_eci_m_s.norm_squared() / MU_EARTH_M3_S2)
}

/// The propulsion executive and its hardware, when the scenario fits thrusters or
/// magnetorquers.
pub(crate) fn build_propulsion(s: &Scenario) -> Result<(Option<Propulsion>, Pulses), SimError> {
    let mut pulses = Pulses::default();
    let thrusters = match &s.thrusters {
        Some(t) => {
            let layout = match t.layout {
                ThrusterLayoutChoice::Eo => ThrusterLayout::eo_default()?,
                ThrusterLayoutChoice::Rv => {
                    let (a, b, bx, by, bz) = ThrusterLayout::rv_default_params();
                    ThrusterLayout::rv_default(a, b, bx, by, bz)?
                }
            };
            let mut failed = [false; 8];
            for f in &t.failed {
                failed[usize::from(*f) - 1] = true;
            }
            pulses.thrusters = Some(ThrusterBank {
                positions_body_m: *layout.positions_body_m(),
                nozzle_dirs_body: *layout.nozzle_dirs_body(),
                thrust_n: layout.thrust_n(),
                isp_m_s: t.isp_m_s,
                failed,
                windows: [None; 8],
            });
            Some(ThrusterConfig {
                layout,
                period_s: t.period_s,
                min_on_s: t.min_on_s,
                delay_s: t.delay_s,
                failed,
            })
        }
        None => None,
    };
    let mut burns = [None; 4];
    for (slot, b) in burns.iter_mut().zip(&s.burns) {
        *slot = Some(BurnSession {
            start_s: b.start_s,
            periods: b.periods,
            impulse_ns: b.impulse_ns,
        });
    }
    let unloading = s.magnetorquers.as_ref().map(|m| {
        pulses.magnetorquers = Some(Magnetorquers {
            dipole_max_am2: m.dipole_max_am2,
            windows: [None; 3],
        });
        UnloadingConfig {
            dipole_max_am2: m.dipole_max_am2,
            period_s: m.period_s,
            delay_s: m.delay_s,
            start_s: m.start_s,
            stop_s: m.stop_s.unwrap_or(f64::INFINITY),
            h_target_body_nms: Vec3::from(m.h_target_body_nms),
        }
    });
    if thrusters.is_none() && unloading.is_none() {
        return Ok((None, pulses));
    }
    let p = Propulsion::new(&PropulsionParams {
        thrusters,
        burns,
        unloading,
    })?;
    Ok((Some(p), pulses))
}
