//! Magnetic drive (magnetorquers) and momentum unloading — SPEC §4 (EO).
//!
//! - [`unloading`]: the unloading law of one PWM period — the split of the required torque
//!   impulse `M_r^p = −H_r^a` into the part `⊥ B` (magnetorquers) and the part `∥ B`
//!   (thrusters), the dipole impulse `L_r^mp` and the per-axis signs and on-times
//! - [`dipole_pwm`]: the per-axis dipole PWM with period `T_u^m` and delay `T_zu^m`, and
//!   its exact on/off edges for a simulator
//!
//! **Torque convention** (SPEC §4 Reading): the magnetorquer torque on the body is the
//! physical law `M^m = L^m × B` (dipole `L^m` in A·m², induction `B` in T, body axes; EO
//! prints `−L^m × V`). With the attitude held, the cluster absorbs that torque:
//! `ΔH_cluster = +∫ M^m dt`, so the plan built from `M_r^p = −H_r^a` lowers the cluster
//! momentum by the part of `H_r^a` perpendicular to `B`.
pub mod dipole_pwm;
pub mod unloading;

pub use dipole_pwm::DipolePwm;
pub use unloading::{MagneticUnloading, UnloadingFlags, UnloadingPlan};
