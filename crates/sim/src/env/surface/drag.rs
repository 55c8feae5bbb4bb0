//! Free-molecular flat-plate drag and its torque (SPEC §7: "atmospheric drag … drag area
//! following the panels' attitude"; issue 5: `C_d` configurable, 2.2 by default).
//!
//! Each plate whose face meets the flow (`n·v̂ > 0`, `v` the velocity relative to the
//! atmosphere; either face of a two-sided panel) takes the momentum of the molecules it
//! sweeps, along the flow (Montenbruck & Gill, *Satellite Orbits*, §3.5.1, applied
//! per plate; Vallado, *Fundamentals of Astrodynamics and Applications*, ch. 8):
//!
//! ```text
//! F = −½ ρ C_d A (n·v̂) |v|² v̂,      M = (r_cp − r_com) × F.
//! ```
//!
//! Lift and the dependence of `C_d` on incidence (Sentman/Schaaf–Chambre) are neglected:
//! `C_d` is one coefficient for every plate. Mutual shielding of plates is neglected.
use super::model::PlateModel;
use super::plate::Plate;
use super::{ForceTorque, require_finite_vec};
use crate::env::EnvError;
use crate::env::error::require_finite;
use nalgebra::Vector3;

/// Default free-molecular drag coefficient (issue 5; the customary value for a satellite in
/// free-molecular flow, Montenbruck & Gill §3.5.1).
pub const DEFAULT_DRAG_COEFFICIENT: f64 = 2.2;

/// Earth rotation rate (rad/s), `ω_E = 7.292115·10⁻⁵` (GRS80/WGS84; `sim::env::frames`).
pub use crate::env::frames::OMEGA_EARTH_RAD_S;

/// Velocity relative to a co-rotating atmosphere, `v − ω_E × r` with `ω_E = ω_E ẑ`
/// (inertial axes; Montenbruck & Gill §3.5.1). Taking the GCRF z axis for the Earth's
/// rotation pole neglects precession–nutation (≈ 1.5·10⁻³ rad by 2015, i.e. < 1 m/s of
/// the ≈ 7.2 km/s relative speed) and winds.
pub fn atmosphere_relative_velocity(
    r_gcrf_m: &Vector3<f64>,
    v_gcrf_m_s: &Vector3<f64>,
) -> Vector3<f64> {
    let w = Vector3::new(0.0, 0.0, OMEGA_EARTH_RAD_S);
    v_gcrf_m_s - w.cross(r_gcrf_m)
}

/// Cannonball drag acceleration (m/s²) `−½ ρ (C_d A/m) |v_rel| v_rel` (Montenbruck & Gill
/// §3.5.1) for the propagator; `v_rel_m_s` from [`atmosphere_relative_velocity`]. No
/// checks (hot path): the caller validates `C_d A/m ≥ 0` once.
pub fn cannonball_drag_acceleration_m_s2(
    rho_kg_m3: f64,
    v_rel_m_s: &Vector3<f64>,
    cd_a_over_m_m2_kg: f64,
) -> Vector3<f64> {
    v_rel_m_s * (-0.5 * rho_kg_m3 * cd_a_over_m_m2_kg * v_rel_m_s.norm())
}

/// Drag force (N, body axes) on one plate: `−½ ρ C_d A (n·v̂) |v|² v̂` when the face meets
/// the flow (`n·v̂ > 0`, or `|n·v̂|` for a `two_sided` plate), zero otherwise.
pub fn plate_drag_force_n(
    plate: &Plate,
    two_sided: bool,
    v_rel_body_m_s: &Vector3<f64>,
    rho_kg_m3: f64,
    cd: f64,
) -> Vector3<f64> {
    let speed = v_rel_body_m_s.norm();
    if speed == 0.0 {
        return Vector3::zeros();
    }
    let cos = plate.normal_body.dot(v_rel_body_m_s) / speed;
    let cos = if two_sided { cos.abs() } else { cos.max(0.0) };
    // −½ ρ C_d A cos |v|² v̂ = −½ ρ C_d A cos |v| v
    v_rel_body_m_s * (-0.5 * rho_kg_m3 * cd * plate.area_m2 * cos * speed)
}

/// Drag force and torque about the centre of mass `com_body_m` (body axes) on every plate
/// of `model`, the panels turned to the Sun direction `sun_dir_body` (any length; it only
/// orients the panels). `v_rel_body_m_s` is the velocity relative to the atmosphere in body
/// axes, `rho_kg_m3 ≥ 0` the density.
pub fn drag_force_torque_body(
    model: &PlateModel,
    v_rel_body_m_s: &Vector3<f64>,
    rho_kg_m3: f64,
    sun_dir_body: &Vector3<f64>,
    com_body_m: &Vector3<f64>,
) -> Result<ForceTorque, EnvError> {
    require_finite("rho_kg_m3", rho_kg_m3)?;
    if rho_kg_m3 < 0.0 {
        return Err(EnvError::OutOfRange {
            argument: "rho_kg_m3",
            value: rho_kg_m3,
            allowed: "[0, inf) kg/m³".to_string(),
        });
    }
    require_finite_vec("v_rel_body_m_s", v_rel_body_m_s)?;
    require_finite_vec("sun_dir_body", sun_dir_body)?;
    require_finite_vec("com_body_m", com_body_m)?;
    let cd = model.drag_coefficient();
    let mut out = ForceTorque::default();
    for (plate, two_sided) in model.oriented_plates(sun_dir_body) {
        let f = plate_drag_force_n(&plate, two_sided, v_rel_body_m_s, rho_kg_m3, cd);
        out.add_at(&f, &plate.centre_of_pressure_body_m, com_body_m);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corotation_at_the_equator() {
        // A point co-rotating with the Earth has zero relative velocity.
        let r = Vector3::new(7.0e6, 0.0, 0.0);
        let v = Vector3::new(0.0, OMEGA_EARTH_RAD_S * 7.0e6, 0.0);
        assert!(atmosphere_relative_velocity(&r, &v).norm() < 1e-12);
        // Over the pole the atmosphere does not move.
        let r = Vector3::new(0.0, 0.0, 7.0e6);
        let v = Vector3::new(7.5e3, 0.0, 0.0);
        assert_eq!(atmosphere_relative_velocity(&r, &v), v);
    }

    #[test]
    fn cannonball_closed_form() {
        let v = Vector3::new(0.0, 7500.0, 0.0);
        let a = cannonball_drag_acceleration_m_s2(1e-12, &v, 0.11);
        assert!((a.y + 0.5 * 1e-12 * 0.11 * 7500.0 * 7500.0).abs() < 1e-20);
        assert_eq!(a.x, 0.0);
    }

    #[test]
    fn plate_faces() {
        let p = Plate::new(2.0, Vector3::x(), Vector3::zeros(), 0.0, 0.0).unwrap();
        let v = Vector3::new(-7000.0, 0.0, 0.0);
        assert_eq!(
            plate_drag_force_n(&p, false, &v, 1e-12, 2.2),
            Vector3::zeros()
        );
        let f = plate_drag_force_n(&p, true, &v, 1e-12, 2.2);
        assert!((f.x - 0.5 * 1e-12 * 2.2 * 2.0 * 7000.0 * 7000.0).abs() < 1e-18);
        let e = drag_force_torque_body(
            &PlateModel::eo_default(),
            &v,
            -1.0,
            &Vector3::x(),
            &Vector3::zeros(),
        )
        .unwrap_err();
        assert!(e.to_string().contains("rho_kg_m3"), "{e}");
    }
}
