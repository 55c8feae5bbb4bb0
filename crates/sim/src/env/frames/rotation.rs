//! Elementary frame rotations `R₁(α)`, `R₂(α)`, `R₃(α)` (SPEC §1 notation `[α]_i`): the
//! matrix that gives the components of a fixed vector in axes rotated by `+α` about axis
//! `i` (passive, right-handed; the IERS TN 36 §5.1 and SOFA `eraRx/Ry/Rz` convention).
use nalgebra::Matrix3;

/// `R₁(α)`: rotation of the axes by `α` (rad) about x.
pub fn r1(alpha_rad: f64) -> Matrix3<f64> {
    let (s, c) = alpha_rad.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c)
}

/// `R₂(α)`: rotation of the axes by `α` (rad) about y.
pub fn r2(alpha_rad: f64) -> Matrix3<f64> {
    let (s, c) = alpha_rad.sin_cos();
    Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c)
}

/// `R₃(α)`: rotation of the axes by `α` (rad) about z.
pub fn r3(alpha_rad: f64) -> Matrix3<f64> {
    let (s, c) = alpha_rad.sin_cos();
    Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    #[test]
    fn axes_rotated_by_plus_alpha_see_a_fixed_vector_turned_by_minus_alpha() {
        // x̂ seen from axes turned by +90° about z lies along −ŷ'.
        let v = r3(std::f64::consts::FRAC_PI_2) * Vector3::x();
        assert!((v - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-15);
        let v = r1(std::f64::consts::FRAC_PI_2) * Vector3::y();
        assert!((v - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-15);
        let v = r2(std::f64::consts::FRAC_PI_2) * Vector3::z();
        assert!((v - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-15);
    }
}
