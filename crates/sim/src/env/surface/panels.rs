//! A solar panel turned about one body axis so that its normal is the one closest to the
//! Sun (SPEC §8: "two solar panels of 50 m² in total whose normal is kept closest to the
//! Sun by one-axis rotation").
//!
//! With the unit rotation axis `a` and the unit Sun direction `e` (body axes), the panel
//! normal is the unit vector perpendicular to `a` that maximises `n·e`:
//!
//! ```text
//! n = (e − (e·a) a) / |e − (e·a) a|,      n·e = √(1 − (e·a)²) ≥ 0.
//! ```
//!
//! When the Sun lies on the axis (`e ∥ a`) every such `n` sees the Sun edge-on; the
//! reference normal given at construction is used then (the solar force is zero there
//! whatever `n` is, so the force stays continuous). The panel is ideal tracking: the
//! simulator's panel-angle dynamics (SPEC §6) can instead build its [`Plate`] with
//! [`SunTrackingPanel::plate_at_normal`]. Both faces can be hit (by the flow or, with a
//! non-ideal angle, by the Sun); both faces have the same coefficients.
use super::plate::{Plate, require_unit};
use crate::env::EnvError;
use nalgebra::Vector3;

/// Below this `|e − (e·a) a|` the Sun is taken to lie on the rotation axis.
const ON_AXIS_TOL: f64 = 1e-12;

/// Largest `|a·n₀|` accepted for the reference normal `n₀` (⊥ axis).
const PERPENDICULAR_TOL: f64 = 1e-6;

/// A Sun-tracking panel: a [`Plate`] (with its reference normal) and its rotation axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SunTrackingPanel {
    plate: Plate,
    axis_body: Vector3<f64>,
}

impl SunTrackingPanel {
    /// A panel turning about `axis_body` (unit), whose normal is `reference_normal_body`
    /// (unit, ⊥ axis) when the Sun is on the axis. `area_m2`, centre of pressure and
    /// coefficients as for [`Plate::new`].
    pub fn new(
        axis_body: Vector3<f64>,
        reference_normal_body: Vector3<f64>,
        area_m2: f64,
        centre_of_pressure_body_m: Vector3<f64>,
        specular: f64,
        diffuse: f64,
    ) -> Result<Self, EnvError> {
        require_unit("axis_body", &axis_body)?;
        let plate = Plate::new(
            area_m2,
            reference_normal_body,
            centre_of_pressure_body_m,
            specular,
            diffuse,
        )?;
        let axis_body = axis_body.normalize();
        let dot = axis_body.dot(&plate.normal_body);
        if dot.abs() > PERPENDICULAR_TOL {
            return Err(EnvError::OutOfRange {
                argument: "reference_normal_body",
                value: dot,
                allowed: format!(
                    "axis_body · reference_normal_body within ±{PERPENDICULAR_TOL} (perpendicular)"
                ),
            });
        }
        // Remove the tolerated residual so the reference normal is exactly ⊥ the axis.
        let n0 = (plate.normal_body - axis_body * dot).normalize();
        Ok(Self {
            plate: plate.with_normal(n0),
            axis_body,
        })
    }

    /// Panel from parts already known valid (the EO default; checked by its tests).
    pub(crate) fn from_parts(plate: Plate, axis_body: Vector3<f64>) -> Self {
        Self { plate, axis_body }
    }

    /// Checks the invariants of [`SunTrackingPanel::new`].
    pub fn validate(&self) -> Result<(), EnvError> {
        require_unit("axis_body", &self.axis_body)?;
        self.plate.validate()?;
        let dot = self.axis_body.dot(&self.plate.normal_body);
        if dot.abs() > PERPENDICULAR_TOL {
            return Err(EnvError::OutOfRange {
                argument: "reference_normal_body",
                value: dot,
                allowed: format!("axis_body · reference_normal_body within ±{PERPENDICULAR_TOL}"),
            });
        }
        Ok(())
    }

    /// Rotation axis (unit, body axes).
    pub fn axis_body(&self) -> Vector3<f64> {
        self.axis_body
    }

    /// The panel as a plate with its reference normal.
    pub fn reference_plate(&self) -> &Plate {
        &self.plate
    }

    /// Panel normal closest to the direction `sun_dir_body` (any length; zero or on the
    /// axis gives the reference normal).
    pub fn normal_body(&self, sun_dir_body: &Vector3<f64>) -> Vector3<f64> {
        let p = sun_dir_body - self.axis_body * self.axis_body.dot(sun_dir_body);
        let n = p.norm();
        if n > ON_AXIS_TOL * sun_dir_body.norm() && n > 0.0 {
            p / n
        } else {
            self.plate.normal_body
        }
    }

    /// The panel as a plate oriented to the Sun direction `sun_dir_body`.
    pub fn plate(&self, sun_dir_body: &Vector3<f64>) -> Plate {
        self.plate.with_normal(self.normal_body(sun_dir_body))
    }

    /// The panel as a plate with a given normal (e.g. from a panel-angle state), which
    /// must be unit and ⊥ the axis.
    pub fn plate_at_normal(&self, normal_body: &Vector3<f64>) -> Result<Plate, EnvError> {
        require_unit("normal_body", normal_body)?;
        let dot = self.axis_body.dot(normal_body);
        if dot.abs() > PERPENDICULAR_TOL {
            return Err(EnvError::OutOfRange {
                argument: "normal_body",
                value: dot,
                allowed: format!("axis_body · normal_body within ±{PERPENDICULAR_TOL}"),
            });
        }
        Ok(self.plate.with_normal(normal_body.normalize()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn panel() -> SunTrackingPanel {
        SunTrackingPanel::new(
            Vector3::y(),
            Vector3::z(),
            25.0,
            Vector3::new(0.0, 6.3, 0.0),
            0.1,
            0.1,
        )
        .unwrap()
    }

    #[test]
    fn normal_is_the_projection_of_the_sun_direction() {
        let p = panel();
        let e = Vector3::new(1.0, 2.0, -1.0).normalize();
        let n = p.normal_body(&e);
        assert!((n - Vector3::new(1.0, 0.0, -1.0).normalize()).norm() < 1e-15);
        // n·e = √(1 − (e·a)²) and no unit vector ⊥ a does better (sampled).
        let best = (1.0 - e.y * e.y).sqrt();
        assert!((n.dot(&e) - best).abs() < 1e-15);
        for k in 0..360 {
            let th = f64::from(k).to_radians();
            let m = Vector3::new(th.cos(), 0.0, th.sin());
            assert!(m.dot(&e) <= best + 1e-15);
        }
        assert_eq!(p.normal_body(&Vector3::y()), Vector3::z());
        assert_eq!(p.normal_body(&Vector3::zeros()), Vector3::z());
    }

    #[test]
    fn construction_rejects_bad_axes() {
        let e = SunTrackingPanel::new(Vector3::y(), Vector3::y(), 25.0, Vector3::zeros(), 0.1, 0.1)
            .unwrap_err();
        assert!(e.to_string().contains("reference_normal_body"), "{e}");
        let e = SunTrackingPanel::new(
            Vector3::y() * 2.0,
            Vector3::z(),
            25.0,
            Vector3::zeros(),
            0.1,
            0.1,
        )
        .unwrap_err();
        assert!(e.to_string().contains("axis_body"), "{e}");
        assert!(panel().plate_at_normal(&Vector3::y()).is_err());
        assert!(panel().plate_at_normal(&Vector3::x()).is_ok());
    }
}
