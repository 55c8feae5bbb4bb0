//! Solar radiation pressure on flat plates and its torque (SPEC §7 "solar radiation
//! pressure with Earth shadow"; SPEC §6 `R^s`, `M^s`).
//!
//! The pressure at distance `d` from the Sun is `P = ν P₀ (1 AU/d)²`, with
//! `P₀ = Φ/c = 1367 W m⁻² / 299 792 458 m s⁻¹ = 4.5598·10⁻⁶ N/m²` (Montenbruck & Gill,
//! *Satellite Orbits*, §3.4.1, rounds it to 4.56·10⁻⁶; satkit's
//! `consts.solar_pressure_1au` is the same 1367/c) and ν the [shadow
//! fraction](super::shadow_fraction). A plate of area `A`, unit normal `n`, lit at
//! incidence `cos θ = n·e > 0` (`e` the unit vector to the Sun) with specular and diffuse
//! fractions `ρ_s, ρ_d` (absorbed `1 − ρ_s − ρ_d`; diffuse reflection Lambertian) takes
//! (Montenbruck & Gill eq. 3.75 extended with the diffuse term, Wertz, *Spacecraft Attitude
//! Determination and Control*, §17.2)
//!
//! ```text
//! F = −P A cos θ [ (1 − ρ_s) e + 2 (ρ_s cos θ + ρ_d/3) n ],      M = (r_cp − r_com) × F,
//! ```
//!
//! so at normal incidence `F = −P A (1 + ρ_s + 2ρ_d/3) n`. Thermal re-emission is
//! neglected.
use super::model::PlateModel;
use super::plate::Plate;
use super::{ForceTorque, require_finite_vec};
use crate::env::EnvError;
use crate::env::error::require_in_range;
use nalgebra::Vector3;

/// Solar radiation pressure at 1 AU (N/m²): total solar irradiance 1367 W/m² (the value of
/// Montenbruck & Gill §3.4 and Wertz) over the speed of light.
pub const SOLAR_PRESSURE_1AU_N_M2: f64 = 1367.0 / 299_792_458.0;

/// Astronomical unit (m), IAU 2012 Resolution B2.
const AU_M: f64 = 149_597_870_700.0;

/// Pressure (N/m²) at the satellite: `ν P₀ (1 AU / |r_sun − r_sat|)²`.
pub fn solar_pressure_n_m2(sun_from_sat_m: &Vector3<f64>, shadow_fraction: f64) -> f64 {
    let d2 = sun_from_sat_m.norm_squared();
    shadow_fraction * SOLAR_PRESSURE_1AU_N_M2 * (AU_M * AU_M / d2)
}

/// Cannonball SRP acceleration (m/s²) `ν P₀ (AU/d)² (C_r A/m) (r_sat − r_sun)/d`, pushing
/// away from the Sun (Montenbruck & Gill §3.4.1); positions geocentric, same axes. No
/// checks (hot path): the caller validates `C_r A/m ≥ 0` once.
pub fn cannonball_srp_acceleration_m_s2(
    r_sat_m: &Vector3<f64>,
    r_sun_m: &Vector3<f64>,
    cr_a_over_m_m2_kg: f64,
    shadow_fraction: f64,
) -> Vector3<f64> {
    let from_sun = r_sat_m - r_sun_m;
    let d = from_sun.norm();
    from_sun * (solar_pressure_n_m2(&from_sun, shadow_fraction) * cr_a_over_m_m2_kg / d)
}

/// SRP force (N, body axes) on one plate under pressure `pressure_n_m2` from the unit Sun
/// direction `e_sun_body` (see the module formula); zero when the face is not lit
/// (`n·e ≤ 0`), either face for a `two_sided` plate.
pub fn plate_srp_force_n(
    plate: &Plate,
    two_sided: bool,
    e_sun_body: &Vector3<f64>,
    pressure_n_m2: f64,
) -> Vector3<f64> {
    let mut n = plate.normal_body;
    let mut cos = n.dot(e_sun_body);
    if two_sided && cos < 0.0 {
        n = -n;
        cos = -cos;
    }
    if cos <= 0.0 {
        return Vector3::zeros();
    }
    let k = -pressure_n_m2 * plate.area_m2 * cos;
    e_sun_body * (k * (1.0 - plate.specular))
        + n * (k * 2.0 * (plate.specular * cos + plate.diffuse / 3.0))
}

/// SRP force and torque about the centre of mass `com_body_m` (body axes) on every plate
/// of `model`; `sun_from_sat_body_m` is the vector from the satellite to the Sun in body
/// axes (m; its length scales the pressure by `(1 AU/d)²`, its direction turns the panels),
/// `shadow_fraction` ∈ [0, 1] from [`super::shadow_fraction`].
pub fn srp_force_torque_body(
    model: &PlateModel,
    sun_from_sat_body_m: &Vector3<f64>,
    shadow_fraction: f64,
    com_body_m: &Vector3<f64>,
) -> Result<ForceTorque, EnvError> {
    require_in_range("shadow_fraction", shadow_fraction, 0.0, 1.0, "")?;
    require_finite_vec("sun_from_sat_body_m", sun_from_sat_body_m)?;
    require_finite_vec("com_body_m", com_body_m)?;
    let d = sun_from_sat_body_m.norm();
    // Below the Sun's radius the geometry is meaningless (and d = 0 would divide by zero);
    // `d` is finite (checked above).
    if d <= super::shadow::SUN_RADIUS_M {
        return Err(EnvError::OutOfRange {
            argument: "sun_from_sat_body_m",
            value: d,
            allowed: format!(
                "|sun_from_sat_body_m| > {} m (the solar radius)",
                super::shadow::SUN_RADIUS_M
            ),
        });
    }
    let e = sun_from_sat_body_m / d;
    let p = solar_pressure_n_m2(sun_from_sat_body_m, shadow_fraction);
    let mut out = ForceTorque::default();
    if p == 0.0 {
        return Ok(out);
    }
    for (plate, two_sided) in model.oriented_plates(&e) {
        let f = plate_srp_force_n(&plate, two_sided, &e, p);
        out.add_at(&f, &plate.centre_of_pressure_body_m, com_body_m);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pressure_constant_and_scaling() {
        // 1367/c, and M&G's rounded 4.56e-6 N/m².
        assert!((SOLAR_PRESSURE_1AU_N_M2 - 4.56e-6).abs() < 1e-9);
        let p = solar_pressure_n_m2(&Vector3::new(2.0 * AU_M, 0.0, 0.0), 1.0);
        assert!((p - SOLAR_PRESSURE_1AU_N_M2 / 4.0).abs() < 1e-22);
        assert_eq!(solar_pressure_n_m2(&Vector3::new(AU_M, 0.0, 0.0), 0.0), 0.0);
    }

    #[test]
    fn cannonball_points_away_from_the_sun() {
        let sun = Vector3::new(AU_M, 0.0, 0.0);
        let r = Vector3::new(0.0, 7.0e6, 0.0);
        let a = cannonball_srp_acceleration_m_s2(&r, &sun, 0.06, 1.0);
        let d = (r - sun).norm();
        let expected = SOLAR_PRESSURE_1AU_N_M2 * (AU_M / d).powi(2) * 0.06;
        assert!((a.norm() - expected).abs() < 1e-12 * expected);
        assert!(a.dot(&(r - sun)) > 0.0);
    }

    #[test]
    fn input_checks() {
        let m = PlateModel::eo_default();
        let e = srp_force_torque_body(&m, &Vector3::new(AU_M, 0.0, 0.0), 1.5, &Vector3::zeros())
            .unwrap_err();
        assert!(e.to_string().contains("shadow_fraction"), "{e}");
        let e = srp_force_torque_body(&m, &Vector3::zeros(), 1.0, &Vector3::zeros()).unwrap_err();
        assert!(e.to_string().contains("sun_from_sat_body_m"), "{e}");
    }
}
