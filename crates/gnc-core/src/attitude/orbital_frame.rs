//! Orbital frame O from position and velocity — SPEC §1 (RV frame, used by EO too).
//!
//! `o1 = r/|r|` (radial, zenith), `o3 = (r × v)/|r × v|` (orbit normal),
//! `o2 = o3 × o1` (transverse; the along-track axis, close to the velocity direction).
//! Its angular velocity in O axes is `ω_o = (r a3/|h|, 0, |h|/r²)`, with `h = r × v`
//! and `a3` the component of the total acceleration along `o3` (zero for central
//! gravity: then O turns about `o3` only). `ω̇_o` keeps the dominant term
//! `d/dt(|h|/r²) = −2 |h| (r·v)/r⁴` about `o3` (exact for Keplerian motion).
use crate::{Mat3, Quat, Vec3, finite};

/// Attitude and motion of the orbital frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitalFrame {
    /// `Λ_o`: the orbital frame O in I.
    pub q_orb_eci: Quat,
    /// `ω_o` in O axes (rad/s).
    pub omega_orb_rad_s: Vec3,
    /// `ω̇_o` in O axes (rad/s²).
    pub omega_dot_orb_rad_s2: Vec3,
}

/// O from `r`, `v` (inertial, m and m/s) and the acceleration `a` (inertial, m/s²; pass
/// the gravity model's value, or zero to ignore out-of-plane forcing). `None` when the
/// frame is undefined (non-finite input, `r ≈ 0` or `r ∥ v`).
pub fn orbital_frame(r_eci_m: &Vec3, v_eci_m_s: &Vec3, a_eci_m_s2: &Vec3) -> Option<OrbitalFrame> {
    if !(finite::vec3(r_eci_m) && finite::vec3(v_eci_m_s) && finite::vec3(a_eci_m_s2)) {
        return None;
    }
    // Squared norms first: the range checks need no root, and the two roots and the two
    // reciprocals below are independent (products replace the divisions).
    let r2 = r_eci_m.norm_squared();
    let h = r_eci_m.cross(v_eci_m_s);
    let h2 = h.norm_squared();
    // Physical range only (r ≥ 1 m, r ≤ 1e13 m; the norms of huge/tiny finite inputs
    // overflow or underflow); `h2 > 1e-18 r² v²` (|h| > 1e-9 r v) also rejects h = 0,
    // r ∥ v and NaN from an overflow.
    if !((1.0..=1e26).contains(&r2) && h2.is_finite() && h2 > 1e-18 * r2 * v_eci_m_s.norm_squared())
    {
        return None;
    }
    let r = libm::sqrt(r2);
    let h_norm = libm::sqrt(h2);
    let inv_r = 1.0 / r;
    let inv_h = 1.0 / h_norm;
    let o1 = r_eci_m * inv_r;
    let o3 = h * inv_h;
    let o2 = o3.cross(&o1);
    // C_{O←I} has rows o1, o2, o3.
    let c_orb_eci = Mat3::from_rows(&[o1.transpose(), o2.transpose(), o3.transpose()]);
    let q_orb_eci = super::quat_from_dcm(&c_orb_eci);
    let a3 = a_eci_m_s2.dot(&o3);
    let r_dot = r_eci_m.dot(v_eci_m_s) * inv_r;
    let inv_r2 = inv_r * inv_r;
    let frame = OrbitalFrame {
        q_orb_eci,
        omega_orb_rad_s: Vec3::new(r * a3 * inv_h, 0.0, h_norm * inv_r2),
        omega_dot_orb_rad_s2: Vec3::new(0.0, 0.0, -2.0 * h_norm * r_dot * inv_r2 * inv_r),
    };
    let ok = finite::quat(&frame.q_orb_eci)
        && finite::vec3(&frame.omega_orb_rad_s)
        && finite::vec3(&frame.omega_dot_orb_rad_s2);
    ok.then_some(frame)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn equatorial_circular_orbit_frame() {
        // r along x, v along y: O axes coincide with I axes; rate = v/r about z.
        let f = orbital_frame(
            &Vec3::new(7.0e6, 0.0, 0.0),
            &Vec3::new(0.0, 7.5e3, 0.0),
            &Vec3::zeros(),
        )
        .unwrap();
        assert_relative_eq!(f.q_orb_eci, Quat::identity(), epsilon = 1e-15);
        assert_relative_eq!(
            f.omega_orb_rad_s,
            Vec3::new(0.0, 0.0, 7.5e3 / 7.0e6),
            epsilon = 1e-18
        );
    }

    #[test]
    fn degenerate_inputs_give_none() {
        let r = Vec3::new(7.0e6, 0.0, 0.0);
        assert!(orbital_frame(&r, &(r * 1e-3), &Vec3::zeros()).is_none());
        assert!(orbital_frame(&Vec3::zeros(), &Vec3::new(0.0, 1.0, 0.0), &Vec3::zeros()).is_none());
        assert!(orbital_frame(&Vec3::new(f64::NAN, 0.0, 0.0), &r, &Vec3::zeros()).is_none());
    }
}
