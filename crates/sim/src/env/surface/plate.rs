//! One flat plate of the surface model (SPEC §7: drag and solar pressure "on flat plates").
//!
//! A plate has an area, an outward unit normal and a centre of pressure in body axes, and
//! optical coefficients for solar radiation: the fractions of incident photons reflected
//! specularly (`specular`, ρ_s) and diffusely (`diffuse`, ρ_d); the rest,
//! `1 − ρ_s − ρ_d`, is absorbed (Montenbruck & Gill, *Satellite Orbits*, §3.4.1; Wertz,
//! *Spacecraft Attitude Determination and Control*, §17.2).
use crate::env::EnvError;
use crate::env::error::{require_finite, require_in_range, require_positive};
use nalgebra::Vector3;

/// Tolerance on `|normal| = 1` at construction.
pub const UNIT_NORMAL_TOL: f64 = 1e-6;

/// A flat plate in body axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plate {
    /// Area (m², > 0).
    pub area_m2: f64,
    /// Outward unit normal (body axes).
    pub normal_body: Vector3<f64>,
    /// Centre of pressure (m, body axes, about the body origin O).
    pub centre_of_pressure_body_m: Vector3<f64>,
    /// Specular reflection fraction ρ_s ∈ [0, 1].
    pub specular: f64,
    /// Diffuse reflection fraction ρ_d ∈ [0, 1], with ρ_s + ρ_d ≤ 1.
    pub diffuse: f64,
}

impl Plate {
    /// A checked plate: `area_m2 > 0`, `|normal_body| = 1` within [`UNIT_NORMAL_TOL`]
    /// (renormalised exactly), finite centre of pressure, `specular, diffuse ∈ [0, 1]`
    /// with `specular + diffuse ≤ 1`.
    pub fn new(
        area_m2: f64,
        normal_body: Vector3<f64>,
        centre_of_pressure_body_m: Vector3<f64>,
        specular: f64,
        diffuse: f64,
    ) -> Result<Self, EnvError> {
        let plate = Self {
            area_m2,
            normal_body,
            centre_of_pressure_body_m,
            specular,
            diffuse,
        };
        plate.validate()?;
        Ok(Self {
            normal_body: normal_body.normalize(),
            ..plate
        })
    }

    /// Checks the invariants listed at [`Plate::new`].
    pub fn validate(&self) -> Result<(), EnvError> {
        require_positive("area_m2", self.area_m2, "m²")?;
        require_unit("normal_body", &self.normal_body)?;
        for x in self.centre_of_pressure_body_m.iter() {
            require_finite("centre_of_pressure_body_m", *x)?;
        }
        require_in_range("specular", self.specular, 0.0, 1.0, "(fraction)")?;
        require_in_range("diffuse", self.diffuse, 0.0, 1.0, "(fraction)")?;
        require_in_range(
            "specular + diffuse",
            self.specular + self.diffuse,
            0.0,
            1.0,
            "(fraction; absorbed = 1 − specular − diffuse)",
        )?;
        Ok(())
    }

    /// Absorbed fraction `1 − ρ_s − ρ_d`.
    pub fn absorbed(&self) -> f64 {
        1.0 - self.specular - self.diffuse
    }

    /// The same plate with another normal (already unit).
    pub(crate) fn with_normal(&self, normal_body: Vector3<f64>) -> Self {
        Self {
            normal_body,
            ..*self
        }
    }
}

/// `|v| = 1` within [`UNIT_NORMAL_TOL`] (the error carries `|v|`).
pub(crate) fn require_unit(argument: &'static str, v: &Vector3<f64>) -> Result<(), EnvError> {
    for x in v.iter() {
        require_finite(argument, *x)?;
    }
    let n = v.norm();
    if (n - 1.0).abs() <= UNIT_NORMAL_TOL {
        Ok(())
    } else {
        Err(EnvError::OutOfRange {
            argument,
            value: n,
            allowed: format!("|{argument}| = 1 ± {UNIT_NORMAL_TOL} (a unit vector)"),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok() -> Plate {
        Plate::new(1.0, Vector3::z(), Vector3::zeros(), 0.2, 0.3).unwrap()
    }

    #[test]
    fn construction_checks_name_the_argument() {
        assert!((ok().absorbed() - 0.5).abs() < 1e-15);
        let e = Plate::new(0.0, Vector3::z(), Vector3::zeros(), 0.2, 0.3).unwrap_err();
        assert!(e.to_string().contains("area_m2"), "{e}");
        let e =
            Plate::new(1.0, Vector3::new(0.0, 0.0, 2.0), Vector3::zeros(), 0.2, 0.3).unwrap_err();
        assert!(e.to_string().contains("normal_body"), "{e}");
        let e = Plate::new(1.0, Vector3::z(), Vector3::zeros(), 0.7, 0.4).unwrap_err();
        assert!(e.to_string().contains("specular + diffuse"), "{e}");
        let e = Plate::new(1.0, Vector3::z(), Vector3::zeros(), -0.1, 0.4).unwrap_err();
        assert!(e.to_string().contains("specular"), "{e}");
        let e = Plate::new(
            1.0,
            Vector3::z(),
            Vector3::new(f64::NAN, 0.0, 0.0),
            0.1,
            0.4,
        )
        .unwrap_err();
        assert!(matches!(
            e,
            EnvError::NotFinite {
                argument: "centre_of_pressure_body_m",
                ..
            }
        ));
        let e = Plate::new(f64::INFINITY, Vector3::z(), Vector3::zeros(), 0.1, 0.4).unwrap_err();
        assert!(matches!(
            e,
            EnvError::NotFinite {
                argument: "area_m2",
                ..
            }
        ));
    }
}
