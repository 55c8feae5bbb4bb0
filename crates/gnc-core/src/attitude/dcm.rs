//! Direction-cosine matrix `C(Λ) = I3 − 2[λ×] Q^t(λ)`, `Q(λ) = I3 λ0 + [λ×]` — SPEC §1.
use crate::{Mat3, Quat, Vec3};

/// Skew matrix `[a×]` so that `[a×] b = a × b`.
#[inline]
pub fn skew(a: &Vec3) -> Mat3 {
    Mat3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// `C(Λ)`: maps inertial components to body components for `Λ` = B in I (SPEC §1).
///
/// The SPEC formula `C = I3 − 2[λ×] Q^t`, `Q = I3 λ0 + [λ×]`, expanded with
/// `[λ×]² = λλᵗ − |λ|² I3` into `C = (1 − 2|λ|²) I3 + 2 λλᵗ − 2 λ0 [λ×]`, element by
/// element (12 products instead of the 27 of the matrix product; the test
/// `expanded_form_is_the_spec_product` holds it against the product). For a unit quaternion
/// this is orthonormal; the input is used as given (normalise it first).
#[inline]
pub fn dcm_from_quat(q: &Quat) -> Mat3 {
    let (w, x, y, z) = (q.w, q.i, q.j, q.k);
    let (x2, y2, z2) = (2.0 * x, 2.0 * y, 2.0 * z);
    let (xx, yy, zz) = (x * x2, y * y2, z * z2);
    let (xy, xz, yz) = (x * y2, x * z2, y * z2);
    let (wx, wy, wz) = (w * x2, w * y2, w * z2);
    Mat3::new(
        1.0 - (yy + zz),
        xy + wz,
        xz - wy,
        xy - wz,
        1.0 - (xx + zz),
        yz + wx,
        xz + wy,
        yz - wx,
        1.0 - (xx + yy),
    )
}

/// The unit quaternion `Λ` with `C(Λ) = c` (Shepperd's method, branch on the largest
/// diagonal term; result has `λ0 ≥ 0`). `c` is assumed orthonormal.
pub fn quat_from_dcm(c: &Mat3) -> Quat {
    // For C = C(Λ): C = I − 2λ0[λ×] + 2[λ×]², so
    // trace = 4λ0² − 1, C_ij − C_ji = 4 λ0 ε_ijk λk, C_ij + C_ji = 4 λi λj (i ≠ j).
    let (m11, m12, m13) = (c.m11, c.m12, c.m13);
    let (m21, m22, m23) = (c.m21, c.m22, c.m23);
    let (m31, m32, m33) = (c.m31, c.m32, c.m33);
    let tr = m11 + m22 + m33;
    let q = if tr >= m11 && tr >= m22 && tr >= m33 {
        let w4 = 2.0 * libm::sqrt(1.0 + tr);
        let inv = 1.0 / w4;
        Quat::new(
            0.25 * w4,
            (m23 - m32) * inv,
            (m31 - m13) * inv,
            (m12 - m21) * inv,
        )
    } else if m11 >= m22 && m11 >= m33 {
        let x4 = 2.0 * libm::sqrt(1.0 + 2.0 * m11 - tr);
        let inv = 1.0 / x4;
        Quat::new(
            (m23 - m32) * inv,
            0.25 * x4,
            (m12 + m21) * inv,
            (m13 + m31) * inv,
        )
    } else if m22 >= m33 {
        let y4 = 2.0 * libm::sqrt(1.0 + 2.0 * m22 - tr);
        let inv = 1.0 / y4;
        Quat::new(
            (m31 - m13) * inv,
            (m12 + m21) * inv,
            0.25 * y4,
            (m23 + m32) * inv,
        )
    } else {
        let z4 = 2.0 * libm::sqrt(1.0 + 2.0 * m33 - tr);
        let inv = 1.0 / z4;
        Quat::new(
            (m12 - m21) * inv,
            (m13 + m31) * inv,
            (m23 + m32) * inv,
            0.25 * z4,
        )
    };
    let q = if q.w < 0.0 { -q } else { q };
    // For an orthonormal `c` the result is a unit quaternion to a few ulp: one Newton step
    // `q (3 − |q|²)/2` then removes the residual without a root or a division (its error
    // is O(ε²)). Anything further from unit (a matrix that is not a rotation) is
    // normalised in full; non-finite input gives the identity.
    let n2 = q.norm_squared();
    if (n2 - 1.0).abs() < 1e-8 {
        q * (0.5 * (3.0 - n2))
    } else {
        super::quat_normalize(&q).unwrap_or_else(Quat::identity)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn quat_from_dcm_is_unit_for_rotations_and_for_scaled_matrices() {
        for q in [
            Quat::new(0.9, 0.2, -0.3, 0.1).normalize(),
            Quat::new(0.01, 0.7, 0.5, -0.5).normalize(),
            Quat::new(0.0, 0.0, 0.6, 0.8),
        ] {
            let c = dcm_from_quat(&q);
            let back = quat_from_dcm(&c);
            assert!((back.norm() - 1.0).abs() <= 4.0 * f64::EPSILON, "{back:?}");
            // Not a rotation (scaled by 1.1): still a unit quaternion, along the same axis.
            let scaled = quat_from_dcm(&(c * 1.1));
            assert!(
                (scaled.norm() - 1.0).abs() <= 4.0 * f64::EPSILON,
                "{scaled:?}"
            );
        }
        assert_eq!(
            quat_from_dcm(&(Mat3::identity() * f64::NAN)),
            Quat::identity()
        );
    }

    #[test]
    fn expanded_form_is_the_spec_product() {
        // SPEC §1 as printed: C = I3 − 2[λ×] Qᵗ, Q = I3 λ0 + [λ×], also for a non-unit
        // quaternion (integrator stages use it before normalisation).
        let spec = |q: &Quat| {
            let lx = skew(&q.imag());
            Mat3::identity() - (lx * (Mat3::identity() * q.w + lx).transpose()) * 2.0
        };
        for q in [
            Quat::new(0.9, 0.2, -0.3, 0.1).normalize(),
            Quat::new(-0.1, 0.7, 0.5, -0.5).normalize(),
            Quat::new(1.01, 0.02, -0.03, 0.04),
            Quat::identity(),
        ] {
            assert_relative_eq!(dcm_from_quat(&q), spec(&q), epsilon = 4.0 * f64::EPSILON);
        }
    }

    #[test]
    fn elementary_rotation_about_z_matches_passive_matrix() {
        // Λ = 30° about z: inertial x-axis seen in body axes is (cos30, −sin30, 0).
        let a = 30f64.to_radians();
        let q = Quat::new(libm::cos(a / 2.0), 0.0, 0.0, libm::sin(a / 2.0));
        let c = dcm_from_quat(&q);
        let expected = Mat3::new(
            libm::cos(a),
            libm::sin(a),
            0.0,
            -libm::sin(a),
            libm::cos(a),
            0.0,
            0.0,
            0.0,
            1.0,
        );
        assert_relative_eq!(c, expected, epsilon = 1e-15);
    }

    #[test]
    fn skew_is_cross_product() {
        let a = Vec3::new(1.0, -2.0, 3.0);
        let b = Vec3::new(0.5, 4.0, -1.0);
        assert_relative_eq!(skew(&a) * b, a.cross(&b), epsilon = 1e-15);
    }
}
