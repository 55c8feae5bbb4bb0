//! Earth gravity by spherical harmonics (SPEC §7): embedded fully normalised EGM96 and JGM3
//! coefficients to degree/order 36, truncatable, evaluated by the singularity-free
//! Cunningham / Montenbruck–Gill recursion in Earth-fixed Cartesian coordinates; point mass
//! and J2-only options; constant overrides (`μ`, `R`, `J2`) to match other tools.
//!
//! - [`coefficients`]: the embedded coefficient sets ([`GravityField`]).
//! - [`harmonics`]: the recursion and the sums (acceleration, potential).
//! - [`model`]: [`GravityModel`], the public face.
//!
//! The gravity-gradient *torque* of the attitude dynamics is the central-field law of
//! [`crate::env::gravity_gradient`] (`3μ/r⁵ r × J r`); the harmonics change it by `O(J2)`
//! ≈ 1e-3 relative, below the attitude loop's needs.
pub mod coefficients;
pub(crate) mod harmonics;
pub mod model;

pub use coefficients::{GravityField, MAX_DEGREE, egm96_field, jgm3_field};
pub use model::{GravityModel, check_position};
