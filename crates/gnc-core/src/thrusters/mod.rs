//! Eight on/off thrusters with pulse-width modulation — SPEC §3 (EO: 8 electric
//! thrusters, RV: 8 × DST-25).
//!
//! - [`layout`]: points `ρ_p`, nozzle axes `e_p`, `P^m`, the allocation matrix `D^e`
//!   (columns `{−e_p ; −r_p × e_p}`), its null space and the capability check; the EO and
//!   RV symmetric box layouts
//! - [`allocation`]: the explicit law `τ = (D^e)^# t^p + N c`, `min τ_p = 0`, scaled to the
//!   period, with failed-off thrusters and the capability they cost
//! - [`pwm`]: `PWM(t − T_zu^e, t_r, τ_m, v)` — one on-window per period per thruster
//!
//! Thruster `p = 1..8` of the papers is index `p − 1` here. All construction-time algebra
//! (SVD, Cholesky) is fixed-size nalgebra without `std`.
pub mod allocation;
mod analysis;
pub mod layout;
pub mod pwm;

pub use allocation::{
    Allocation, AllocationStatus, Capability, ExplicitAllocator, MAX_HALF_SPACES, NullShift,
};
pub use layout::{
    BOX_CORNER_SIGNS, EO_PERIOD_S, EO_THRUST_N, RV_PERIOD_S, RV_THRUST_N, ThrusterLayout,
};
pub use pwm::Pwm;
