//! 2-SPE geometry — SPEC §2. In the canonical cluster basis `Ox_c y_c z_c`, gimbal angles
//! `β_p` from `+x_c`:
//!
//! ```text
//! h_p = (cos β_p, sin β_p, 0)      p = 1, 2   (pair 1-2 turns in the x-y plane)
//! h_p = (cos β_p, 0, −sin β_p)     p = 3, 4   (pair 3-4 turns in the x-z plane)
//! h(β) = Σ h_p,   H = h_g R h(β)   (R: cluster → body)
//! A_h(β) = ∂h/∂β = [ −y1 −y2 −z3 −z4 ;  x1 x2 0 0 ;  0 0 −x3 −x4 ]
//! ```
//! with `x_p = cos β_p`, `y_p = sin β_p` (p = 1, 2), `z_p = sin β_p` (p = 3, 4).
//! The torque on the body is `M^g = −Ḣ = −h_g R A_h(β) β̇` (SPEC §2 **Reading**).
use super::Gimbals;
use crate::error::positive;
use crate::{Mat3, ParamError, Vec3, finite};
use nalgebra::Matrix3x4;

/// Normalised cluster momentum `h(β)` (cluster axes, units of `h_g`).
pub fn momentum(beta: &Gimbals) -> Vec3 {
    let [b1, b2, b3, b4] = *beta;
    let (y1, x1) = libm::sincos(b1);
    let (y2, x2) = libm::sincos(b2);
    let (z3, x3) = libm::sincos(b3);
    let (z4, x4) = libm::sincos(b4);
    Vec3::new(x1 + x2 + x3 + x4, y1 + y2, -(z3 + z4))
}

/// Jacobian `A_h(β) = ∂h/∂β` (3×4, cluster axes).
pub fn jacobian(beta: &Gimbals) -> Matrix3x4<f64> {
    let (sin_beta, cos_beta) = sin_cos(beta);
    jacobian_trig(&sin_beta, &cos_beta)
}

/// `(sin β_p, cos β_p)` of the four gimbals.
fn sin_cos(beta: &Gimbals) -> (Gimbals, Gimbals) {
    let [b1, b2, b3, b4] = *beta;
    let (s1, c1) = libm::sincos(b1);
    let (s2, c2) = libm::sincos(b2);
    let (s3, c3) = libm::sincos(b3);
    let (s4, c4) = libm::sincos(b4);
    ([s1, s2, s3, s4], [c1, c2, c3, c4])
}

/// [`jacobian`] from `sin β_p` and `cos β_p`.
#[inline]
pub fn jacobian_trig(sin_beta: &Gimbals, cos_beta: &Gimbals) -> Matrix3x4<f64> {
    let [y1, y2, z3, z4] = *sin_beta;
    let [x1, x2, x3, x4] = *cos_beta;
    Matrix3x4::new(-y1, -y2, -z3, -z4, x1, x2, 0.0, 0.0, 0.0, 0.0, -x3, -x4)
}

/// The cluster as mounted: rotor momentum `h_g` and the rotation `R` from cluster to body
/// axes (columns: the cluster axes `x_c, y_c, z_c` in body components).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cluster2Spe {
    h_g_nms: f64,
    r_body_cluster: Mat3,
}

impl Cluster2Spe {
    /// Cluster with rotor momentum `h_g_nms > 0` and mounting `r_body_cluster`
    /// (orthonormal, det +1 to 1e-9).
    pub fn new(h_g_nms: f64, r_body_cluster: &Mat3) -> Result<Self, ParamError> {
        let h_g = positive("h_g_nms", h_g_nms)?;
        let r = *r_body_cluster;
        let ortho = (r.transpose() * r - Mat3::identity()).amax();
        if !finite::mat3(&r) || ortho > 1e-9 || (r.determinant() - 1.0).abs() > 1e-9 {
            return Err(ParamError::new(
                "r_body_cluster",
                ortho,
                "a rotation matrix (RᵗR = I, det R = +1)",
            ));
        }
        Ok(Self {
            h_g_nms: h_g,
            r_body_cluster: r,
        })
    }

    /// Rotor momentum `h_g` (N·m·s).
    pub fn h_g_nms(&self) -> f64 {
        self.h_g_nms
    }

    /// Mounting `R` (cluster → body).
    pub fn r_body_cluster(&self) -> Mat3 {
        self.r_body_cluster
    }

    /// `H = h_g R h(β)` (N·m·s, body axes).
    pub fn momentum_body_nms(&self, beta: &Gimbals) -> Vec3 {
        self.r_body_cluster * momentum(beta) * self.h_g_nms
    }

    /// Torque on the body for gimbal rates `β̇`: `M^g = −h_g R A_h(β) β̇` (N·m, body axes).
    pub fn torque_body_nm(&self, beta: &Gimbals, beta_dot: &Gimbals) -> Vec3 {
        let (sin_beta, cos_beta) = sin_cos(beta);
        self.torque_body_nm_trig(&sin_beta, &cos_beta, beta_dot)
    }

    /// [`torque_body_nm`](Self::torque_body_nm) from `sin β_p`, `cos β_p`.
    pub fn torque_body_nm_trig(
        &self,
        sin_beta: &Gimbals,
        cos_beta: &Gimbals,
        beta_dot: &Gimbals,
    ) -> Vec3 {
        let rate = nalgebra::Vector4::from(*beta_dot);
        -(self.r_body_cluster * (jacobian_trig(sin_beta, cos_beta) * rate)) * self.h_g_nms
    }

    /// The normalised momentum rate `m^g = −Rᵗ M / h_g` the cluster must make for the
    /// body to receive torque `M` (SPEC §2 **Reading**).
    pub fn normalised_rate_for_torque(&self, torque_body_nm: &Vec3) -> Vec3 {
        -(self.r_body_cluster.transpose() * torque_body_nm) / self.h_g_nms
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn jacobian_matches_central_differences() {
        let beta = [0.3, -1.2, 2.1, 0.7];
        let a = jacobian(&beta);
        let d = 1e-6;
        for p in 0..4 {
            let mut bp = beta;
            let mut bm = beta;
            bp[p] += d;
            bm[p] -= d;
            let fd = (momentum(&bp) - momentum(&bm)) / (2.0 * d);
            assert_relative_eq!(a.column(p).into_owned(), fd, epsilon = 1e-9);
        }
    }

    #[test]
    fn zero_gimbal_angles_give_four_rotors_along_x() {
        assert_relative_eq!(
            momentum(&[0.0; 4]),
            Vec3::new(4.0, 0.0, 0.0),
            epsilon = 1e-15
        );
    }

    #[test]
    fn mounting_must_be_a_rotation() {
        assert!(Cluster2Spe::new(15.0, &Mat3::identity()).is_ok());
        assert!(Cluster2Spe::new(15.0, &(Mat3::identity() * 2.0)).is_err());
        assert!(Cluster2Spe::new(15.0, &Mat3::from_diagonal(&Vec3::new(1.0, 1.0, -1.0))).is_err());
        assert!(Cluster2Spe::new(0.0, &Mat3::identity()).is_err());
    }
}
