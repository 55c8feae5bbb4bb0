//! Gravity-gradient torque of a central field: `M = 3μ/r⁵ (r_b × J r_b)`, `r_b` the
//! position in body axes (Hughes, *Spacecraft Attitude Dynamics*, eq. 4.3.9 form).
use gnc_core::{Mat3, Vec3};

/// Torque about the centre of mass (N·m, body axes).
pub fn gravity_gradient_torque(mu_m3_s2: f64, r_body_m: &Vec3, inertia_kg_m2: &Mat3) -> Vec3 {
    let r = r_body_m.norm();
    let r5 = r * r * r * r * r;
    r_body_m.cross(&(inertia_kg_m2 * r_body_m)) * (3.0 * mu_m3_s2 / r5)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pitch_torque_matches_textbook_small_angle_value() {
        // Body z normal to orbit, tilted θ about z from radial: M_z = (3μ/2r³)(J_yy − J_xx) sin 2θ.
        let mu = 3.986004418e14;
        let r = 7.0e6;
        let th = 0.1_f64;
        let j = Mat3::from_diagonal(&Vec3::new(1200.0, 1000.0, 800.0));
        // Radial unit vector seen in body axes when the body is yawed +θ about z.
        let r_b = Vec3::new(th.cos(), -th.sin(), 0.0) * r;
        let m = gravity_gradient_torque(mu, &r_b, &j);
        let expected = 1.5 * mu / (r * r * r) * (1000.0 - 1200.0) * (2.0 * th).sin();
        assert!(
            (m.z + expected).abs() < 1e-12 * expected.abs().max(1e-30) + 1e-15,
            "{} vs {}",
            m.z,
            -expected
        );
        assert!(m.x.abs() < 1e-18 && m.y.abs() < 1e-18);
    }
}
