//! Surface forces: the conical Earth shadow, free-molecular flat-plate drag and solar
//! radiation pressure on the spacecraft's plates, with their torques (SPEC §7; issue 5).
//!
//! - [`shadow`]: conical umbra/penumbra with the apparent-disc overlap (Montenbruck & Gill,
//!   *Satellite Orbits*, 2000, §3.4.2): [`shadow_fraction`] ∈ [0, 1] and the continuous
//!   event functions [`shadow_function`] / [`umbra_function`].
//! - [`plate`]: one flat plate (area, unit normal, centre of pressure, optical
//!   coefficients); [`panels`]: a solar panel turned about one body axis so that its
//!   normal is the one closest to the Sun (SPEC §8); [`model`]: the set of plates with
//!   [`PlateModel::eo_default`] (EO's box bus and two 25 m² panels).
//! - [`drag`]: flat-plate drag `F = −½ ρ C_d A (n·v̂) |v|² v̂`, the co-rotating atmosphere,
//!   the cannonball form for the propagator.
//! - [`srp`]: flat-plate solar pressure with specular/diffuse/absorbed fractions
//!   (Montenbruck & Gill eq. 3.75 with the diffuse term of Wertz, *Spacecraft Attitude
//!   Determination and Control*, §17.2), the cannonball form.
//!
//! Vectors are plain `Vector3<f64>` arguments (positions in GCRF metres, body-axis
//! directions), so the models do not depend on a particular ephemeris or atmosphere.
//! Self-shadowing (panel ↔ bus) and the shielding of one plate by another are neglected.
use nalgebra::Vector3;

pub mod drag;
pub mod model;
pub mod panels;
pub mod plate;
pub mod shadow;
pub mod srp;

pub use drag::{
    DEFAULT_DRAG_COEFFICIENT, OMEGA_EARTH_RAD_S, atmosphere_relative_velocity,
    cannonball_drag_acceleration_m_s2, drag_force_torque_body, plate_drag_force_n,
};
pub use model::PlateModel;
pub use panels::SunTrackingPanel;
pub use plate::Plate;
pub use shadow::{
    EARTH_SHADOW_RADIUS_M, SUN_RADIUS_M, ShadowGeometry, shadow_fraction, shadow_function,
    umbra_function,
};
pub use srp::{
    SOLAR_PRESSURE_1AU_N_M2, cannonball_srp_acceleration_m_s2, plate_srp_force_n,
    solar_pressure_n_m2, srp_force_torque_body,
};

/// A force and its torque about the centre of mass, both in body axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ForceTorque {
    /// Force (N, body axes).
    pub force_body_n: Vector3<f64>,
    /// Torque about the centre of mass (N·m, body axes).
    pub torque_body_nm: Vector3<f64>,
}

impl ForceTorque {
    /// Adds the force `f` applied at `point_body_m` (torque `(point − com) × f`).
    pub fn add_at(
        &mut self,
        f: &Vector3<f64>,
        point_body_m: &Vector3<f64>,
        com_body_m: &Vector3<f64>,
    ) {
        self.force_body_n += f;
        self.torque_body_nm += (point_body_m - com_body_m).cross(f);
    }
}

/// Checks that every component of `v` is finite, naming the argument otherwise.
pub(crate) fn require_finite_vec(
    argument: &'static str,
    v: &Vector3<f64>,
) -> Result<(), crate::env::EnvError> {
    for x in v.iter() {
        crate::env::error::require_finite(argument, *x)?;
    }
    Ok(())
}
