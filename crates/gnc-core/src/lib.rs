//! # gnc-core — the flight software
//!
//! `#![no_std]`, no heap, no panics, deterministic. Every law is a value built by
//! `new(params) -> Result<Self, ParamError>` (parameters are checked once, at
//! construction) and stepped with pure arithmetic; an output that cannot be computed
//! comes back flagged and safe, never as a panic or NaN.
//!
//! Modules follow `SPEC.md` (shared with the project):
//! - [`attitude`]: quaternions, `C(Λ)`, 3-1-2 angles, MRP, error quaternion, orbital frame (§1)
//! - [`filter`]: the first-order discrete error filter (§5)
//! - [`discrete`]: zero-order hold, level quantiser `Qntr`, saturation `Sat` (§2)
//! - [`control`]: the digital attitude law (§5, EO eq. 2 / RV eq. 7)
//! - [`guidance`]: attitude guidance (orbital-frame hold)
//! - [`fsw`]: the multi-rate executive wiring them into one flight application
//!
//! Conventions: quaternions scalar-first `(λ0, λ)`, Hamilton product, `Λ` is the body
//! frame B in the inertial frame I, `Λ̇ = Λ ∘ ω / 2` with `ω` in body axes, and
//! `C(Λ)` maps inertial components to body components. SI units throughout.
#![no_std]
#![forbid(unsafe_code)]

#[cfg(feature = "std")]
extern crate std;

pub mod attitude;
pub mod cmg;
pub mod control;
pub mod discrete;
pub mod error;
pub mod filter;
mod finite;
pub mod fsw;
pub mod guidance;
pub mod magnetic;
pub mod thrusters;

pub use error::ParamError;

/// Three-vector of `f64` (nalgebra, fixed size, no heap).
pub type Vec3 = nalgebra::Vector3<f64>;
/// 3×3 matrix of `f64`.
pub type Mat3 = nalgebra::Matrix3<f64>;
/// Quaternion, constructed scalar-first with `Quat::new(λ0, λ1, λ2, λ3)`.
pub type Quat = nalgebra::Quaternion<f64>;
