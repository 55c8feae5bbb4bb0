//! The 2-SPE gyrodyne (CMG) cluster — SPEC §2.
//!
//! - [`geometry`]: rotor-momentum directions `h_p(β)`, `h(β)`, `A_h(β)`, mounting in body axes
//! - [`distribution`]: the distribution function `f_ρ(β)` and its gradient `a_f`
//! - [`explicit_law`]: the closed-form solution of `A_h v = m^g`, `a_f^t v = −k_f f_ρ`
//! - [`envelope`]: the momentum envelope under `f_ρ = 0` and inverse kinematics
//! - [`command`]: the digital gimbal-rate command `u = Sat(β̇^m, Qntr(β̇_0, v))`
//! - [`degraded`]: the three-CMG law used when one gyrodyne has failed
pub mod actuator;
pub mod command;
pub mod degraded;
pub mod distribution;
pub mod envelope;
pub mod explicit_law;
pub mod geometry;

pub use actuator::{CmgActuator, CmgActuatorParams, CmgTelemetry};
pub use command::GimbalRateCommand;
pub use degraded::{DegradedLaw, DegradedOutput};
pub use distribution::{Distribution, PairState};
pub use envelope::{envelope_ratio, gimbal_angles_on_surface, in_envelope, max_hx_on_envelope};
pub use explicit_law::{CmgHealth, ExplicitLaw, SteeringOutput};
pub use geometry::{Cluster2Spe, jacobian, momentum};

/// Four gimbal angles or rates, indexed by CMG `p = 1..4` as `[0..4]`.
pub type Gimbals = [f64; 4];
