//! Validation of an inertia tensor (symmetric positive definite, finite).
use crate::{Mat3, ParamError, finite};

/// Checks that `j` is finite, symmetric (to 1e-9 relative) and positive definite
/// (Sylvester's criterion on the leading minors).
pub fn validate_inertia(j: &Mat3) -> Result<(), ParamError> {
    if !finite::mat3(j) {
        return Err(ParamError::new("inertia_kg_m2", f64::NAN, "finite entries"));
    }
    let scale = j.m11.abs().max(j.m22.abs()).max(j.m33.abs());
    let asym = (j.m12 - j.m21)
        .abs()
        .max((j.m13 - j.m31).abs())
        .max((j.m23 - j.m32).abs());
    if asym > 1e-9 * scale {
        return Err(ParamError::new(
            "inertia_kg_m2",
            asym,
            "symmetric (|J_ij − J_ji| ≤ 1e-9·max J_ii)",
        ));
    }
    let minor2 = j.m11 * j.m22 - j.m12 * j.m21;
    let det = j.determinant();
    if !(j.m11 > 0.0 && minor2 > 0.0 && det > 0.0) {
        return Err(ParamError::new("inertia_kg_m2", det, "positive definite"));
    }
    Ok(())
}
