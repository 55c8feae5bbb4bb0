//! Control laws. [`attitude_law`]: the digital attitude law of SPEC §5.
pub mod attitude_law;
pub mod inertia;

pub use attitude_law::{
    AttitudeLaw, AttitudeLawInput, AttitudeLawOutput, AttitudeLawParams, LawCoefficients,
};
