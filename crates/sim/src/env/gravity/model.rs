//! [`GravityModel`]: a truncated spherical-harmonic Earth field (SPEC §7) — an embedded
//! standard model (EGM96, JGM3) to any degree/order ≤ 36, the J2-only field, or a point
//! mass — with optional constant overrides so a user can match another tool.
//!
//! `a = −GM r/r³ + ∇U_pert`, the perturbation summed by the Cunningham recursion
//! ([`super::harmonics`], Montenbruck & Gill 2000 §3.2.5), in the Earth-fixed frame (ITRF)
//! of the coefficients.
use nalgebra::Vector3;

use super::coefficients::{GravityField, MAX_DEGREE, central_field, egm96_field, jgm3_field};
use super::harmonics::{Factors, Series, factors};
use crate::env::EnvError;
use crate::env::error::{require_finite, require_positive};

/// WGS84 semi-major axis (m), NIMA TR8350.2 (2000) Table 3.1: the checked evaluations
/// refuse points inside the ellipsoid.
const WGS84_A_M: f64 = 6_378_137.0;
/// WGS84 semi-minor axis (m), NIMA TR8350.2 (2000) Table 3.3.
const WGS84_B_M: f64 = 6_356_752.314_245;

/// `C̄20 = −J2/√5` (Heiskanen & Moritz 1967, eq. 1-73 with `P̄20 = √5 P20`).
fn c20_from_j2(j2: f64) -> f64 {
    -j2 / 5f64.sqrt()
}

/// A truncated spherical-harmonic gravity field, evaluated without heap allocation.
///
/// Small and `Copy`: it refers to the embedded coefficient table (parsed once) and holds
/// the truncation and the constants.
#[derive(Clone, Copy)]
pub struct GravityModel {
    field: &'static GravityField,
    factors: &'static Factors,
    degree: usize,
    order: usize,
    mu_m3_s2: f64,
    re_m: f64,
    c20: f64,
}

impl core::fmt::Debug for GravityModel {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("GravityModel")
            .field("field", &self.field.name)
            .field("degree", &self.degree)
            .field("order", &self.order)
            .field("mu_m3_s2", &self.mu_m3_s2)
            .field("re_m", &self.re_m)
            .field("c20", &self.c20)
            .finish()
    }
}

fn check_truncation(degree: usize, order: usize) -> Result<(), EnvError> {
    if degree > MAX_DEGREE {
        return Err(EnvError::OutOfRange {
            argument: "degree",
            value: degree as f64,
            allowed: format!("[0, {MAX_DEGREE}] (integer)"),
        });
    }
    if order > degree {
        return Err(EnvError::OutOfRange {
            argument: "order",
            value: order as f64,
            allowed: format!("[0, degree = {degree}] (integer)"),
        });
    }
    Ok(())
}

impl GravityModel {
    fn from_field(
        field: &'static GravityField,
        degree: usize,
        order: usize,
    ) -> Result<Self, EnvError> {
        check_truncation(degree, order)?;
        Ok(Self {
            field,
            factors: factors(),
            degree,
            order,
            mu_m3_s2: field.mu_m3_s2,
            re_m: field.radius_m,
            c20: field.c[2][0],
        })
    }

    /// EGM96 (Lemoine et al. 1998, NASA/TP-1998-206861; tide-free) truncated to
    /// `degree ≤ 36`, `order ≤ degree`; its own `GM = 3.986004415e14 m³/s²`,
    /// `R = 6378136.3 m`.
    pub fn egm96(degree: usize, order: usize) -> Result<Self, EnvError> {
        Self::from_field(egm96_field()?, degree, order)
    }

    /// JGM3 (Tapley et al. 1996) truncated to `degree ≤ 36`, `order ≤ degree`; its own
    /// `GM = 3.986004415e14 m³/s²`, `R = 6378136.3 m`.
    pub fn jgm3(degree: usize, order: usize) -> Result<Self, EnvError> {
        Self::from_field(jgm3_field()?, degree, order)
    }

    /// Central field `−μ r/r³` (`re_m` is kept as the model's reference radius; it only
    /// matters if J2 is added with [`Self::with_j2`], which then refuses: degree 0).
    pub fn point_mass(mu_m3_s2: f64, re_m: f64) -> Result<Self, EnvError> {
        let model = Self::from_field(central_field(), 0, 0)?;
        model.with_constants(mu_m3_s2, re_m)
    }

    /// Point mass plus the zonal `J2` term only (unnormalised `J2 = −√5 C̄20`; e.g. EGM96
    /// `1.0826266835531513e-3`): Vallado, *Fundamentals of Astrodynamics*, 4th ed., eq. 8-30.
    /// Same as degree 2, order 0 of a field whose only other coefficient is `C̄00 = 1`.
    pub fn j2_only(mu_m3_s2: f64, re_m: f64, j2: f64) -> Result<Self, EnvError> {
        let model = Self::from_field(central_field(), 2, 0)?;
        model.with_constants(mu_m3_s2, re_m)?.with_j2(j2)
    }

    /// Replaces `GM` and `R` in front of the series (`U = GM/r Σ (R/r)^n …`), keeping the
    /// normalised coefficients as they are — what another tool configured with other
    /// constants computes. The field therefore scales: the central term with `μ`, degree
    /// `n` with `μ Rⁿ`. `mu_m3_s2 > 0`, `re_m > 0`, both finite.
    pub fn with_constants(self, mu_m3_s2: f64, re_m: f64) -> Result<Self, EnvError> {
        Ok(Self {
            mu_m3_s2: require_positive("mu_m3_s2", mu_m3_s2, "m³/s²")?,
            re_m: require_positive("re_m", re_m, "m")?,
            ..self
        })
    }

    /// Replaces the zonal `J2` (unnormalised, `C̄20 = −J2/√5`), all other coefficients
    /// unchanged — how `constants = {"j2": …}` of `gnc.env.propagate` is honoured. `J2`
    /// finite with `|J2| ≤ 0.1`; the model must contain degree 2 (error `degree` otherwise).
    pub fn with_j2(self, j2: f64) -> Result<Self, EnvError> {
        require_finite("j2", j2)?;
        if j2.abs() > 0.1 {
            return Err(EnvError::OutOfRange {
                argument: "j2",
                value: j2,
                allowed: "[-0.1, 0.1]".into(),
            });
        }
        if self.degree < 2 {
            return Err(EnvError::OutOfRange {
                argument: "degree",
                value: self.degree as f64,
                allowed: "≥ 2 for a J2 override".into(),
            });
        }
        Ok(Self {
            c20: c20_from_j2(j2),
            ..self
        })
    }

    /// `GM` used (m³/s²).
    pub fn mu_m3_s2(&self) -> f64 {
        self.mu_m3_s2
    }

    /// Reference radius `R` used (m).
    pub fn radius_m(&self) -> f64 {
        self.re_m
    }

    /// Unnormalised `J2 = −√5 C̄20` used (0 for degree < 2).
    pub fn j2(&self) -> f64 {
        if self.degree >= 2 {
            -self.c20 * 5f64.sqrt()
        } else {
            0.0
        }
    }

    /// Highest degree summed.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// Highest order summed.
    pub fn order(&self) -> usize {
        self.order
    }

    /// Name of the coefficient set (`"EGM96"`, `"JGM3"`, `"central"`).
    pub fn field_name(&self) -> &'static str {
        self.field.name
    }

    fn series(&self) -> Series<'static> {
        Series {
            field: self.field,
            factors: self.factors,
            degree: self.degree,
            order: self.order,
            mu_m3_s2: self.mu_m3_s2,
            re_m: self.re_m,
            c20: self.c20,
        }
    }

    /// Gravitational acceleration (m/s², ITRF axes) at `r_itrf_m` (m): central term plus
    /// the harmonics to the model's degree and order. Unchecked, for the integrator's hot
    /// loop: a NaN position gives NaN, the origin gives non-finite values; use
    /// [`Self::checked_acceleration_itrf_m_s2`] on untrusted input. No heap allocation.
    pub fn acceleration_itrf_m_s2(&self, r_itrf_m: &Vector3<f64>) -> Vector3<f64> {
        let r2 = r_itrf_m.norm_squared();
        let central = -r_itrf_m * (self.mu_m3_s2 / (r2 * r2.sqrt()));
        central + self.series().acceleration(r_itrf_m)
    }

    /// Acceleration minus the central term `−μ r/r³` (m/s², ITRF axes), summed on its own
    /// (not by subtraction), so it keeps full relative precision.
    pub fn perturbation_acceleration_itrf_m_s2(&self, r_itrf_m: &Vector3<f64>) -> Vector3<f64> {
        self.series().acceleration(r_itrf_m)
    }

    /// Potential `U = μ/r + U_pert` (m²/s², sign convention `a = +∇U`).
    pub fn potential_m2_s2(&self, r_itrf_m: &Vector3<f64>) -> f64 {
        self.mu_m3_s2 / r_itrf_m.norm() + self.series().potential(r_itrf_m)
    }

    /// Perturbing potential `U − μ/r` (m²/s²).
    pub fn perturbation_potential_m2_s2(&self, r_itrf_m: &Vector3<f64>) -> f64 {
        self.series().potential(r_itrf_m)
    }

    /// [`Self::acceleration_itrf_m_s2`] after [`check_position`]: finite components and
    /// not below the surface (inside the WGS84 ellipsoid the exterior series has no
    /// physical meaning).
    pub fn checked_acceleration_itrf_m_s2(
        &self,
        r_itrf_m: &Vector3<f64>,
    ) -> Result<Vector3<f64>, EnvError> {
        check_position(r_itrf_m)?;
        Ok(self.acceleration_itrf_m_s2(r_itrf_m))
    }
}

/// Checks an Earth-fixed position for the gravity models: finite components
/// ([`EnvError::NotFinite`] naming `r_itrf_m`) and on or outside the WGS84 ellipsoid
/// `(x² + y²)/a² + z²/b² ≥ 1` ([`EnvError::BelowSurface`], altitude measured along the
/// radius).
pub fn check_position(r_itrf_m: &Vector3<f64>) -> Result<(), EnvError> {
    for &x in r_itrf_m.iter() {
        require_finite("r_itrf_m", x)?;
    }
    let (a2, b2) = (WGS84_A_M * WGS84_A_M, WGS84_B_M * WGS84_B_M);
    let q = (r_itrf_m.x * r_itrf_m.x + r_itrf_m.y * r_itrf_m.y) / a2 + r_itrf_m.z * r_itrf_m.z / b2;
    if q < 1.0 {
        let r = r_itrf_m.norm();
        return Err(EnvError::BelowSurface {
            argument: "r_itrf_m",
            alt_m: r - r / q.sqrt(),
            min_alt_m: 0.0,
        });
    }
    Ok(())
}
