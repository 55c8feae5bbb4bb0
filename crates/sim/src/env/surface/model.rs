//! The spacecraft's surface model: body plates (one-sided, outward normals of a closed
//! bus) plus Sun-tracking panels (two-sided), and the drag coefficient (SPEC §7–§8).
//!
//! [`PlateModel::eo_default`] is EO's satellite (SPEC §8: 1000 kg, two solar panels of
//! 50 m² in total, one-axis Sun tracking). The papers give no bus shape; we take the
//! thruster box of `gnc_core::thrusters::ThrusterLayout::eo_default`,
//! 2.0 (x) × 1.6 (y) × 1.4 (z) m centred on the body origin O (face centres at
//! `±1.0, ±0.8, ±0.7` m), in the EO body axes of the scenarios (x along-track,
//! y orbit normal, z zenith). Two 2.5 m × 10 m panels (25 m² each) hang on the ±y faces
//! with a 0.5 m yoke (centres of pressure at `y = ±6.3` m) and turn about body y, so their
//! normal stays in the orbit plane (x–z) as close to the Sun as one axis allows; the
//! reference normal is +z. Optical coefficients (our choice, typical values): bus MLI
//! `ρ_s = 0.2, ρ_d = 0.2` (absorbed 0.6); panels (solar cells, reflectivity ≈ 0.2)
//! `ρ_s = 0.1, ρ_d = 0.1` (absorbed 0.8). `C_d = 2.2`.
use super::drag::DEFAULT_DRAG_COEFFICIENT;
use super::panels::SunTrackingPanel;
use super::plate::Plate;
use crate::env::EnvError;
use crate::env::error::require_positive;
use nalgebra::Vector3;

/// Largest drag coefficient accepted (free-molecular flat-plate values are 2–3).
pub const MAX_DRAG_COEFFICIENT: f64 = 10.0;

/// Body plates, Sun-tracking panels and the drag coefficient.
#[derive(Debug, Clone, PartialEq)]
pub struct PlateModel {
    body_plates: Vec<Plate>,
    panels: Vec<SunTrackingPanel>,
    drag_coefficient: f64,
}

/// EO bus half-sizes (m): the thruster box `b = (1.0, 0.8, 0.7)`.
const EO_BUS_HALF_M: [f64; 3] = [1.0, 0.8, 0.7];
/// EO bus optical coefficients `(ρ_s, ρ_d)`.
const EO_BUS_OPTICS: (f64, f64) = (0.2, 0.2);
/// EO panel area (m²), each of two.
const EO_PANEL_AREA_M2: f64 = 25.0;
/// EO panel centre-of-pressure distance from the body x–z plane (m).
const EO_PANEL_CP_Y_M: f64 = 6.3;
/// EO panel optical coefficients `(ρ_s, ρ_d)`.
const EO_PANEL_OPTICS: (f64, f64) = (0.1, 0.1);

impl PlateModel {
    /// A checked model: every plate and panel valid (see [`Plate::new`],
    /// [`SunTrackingPanel::new`]), at least one of them, drag coefficient
    /// [`DEFAULT_DRAG_COEFFICIENT`].
    pub fn new(body_plates: Vec<Plate>, panels: Vec<SunTrackingPanel>) -> Result<Self, EnvError> {
        if body_plates.is_empty() && panels.is_empty() {
            return Err(EnvError::OutOfRange {
                argument: "plates",
                value: 0.0,
                allowed: "at least one body plate or panel".to_string(),
            });
        }
        for p in &body_plates {
            p.validate()?;
        }
        for p in &panels {
            p.validate()?;
        }
        Ok(Self {
            body_plates,
            panels,
            drag_coefficient: DEFAULT_DRAG_COEFFICIENT,
        })
    }

    /// The same model with drag coefficient `cd` ∈ (0, [`MAX_DRAG_COEFFICIENT`]].
    pub fn with_drag_coefficient(self, cd: f64) -> Result<Self, EnvError> {
        require_positive("cd", cd, "")?;
        if cd > MAX_DRAG_COEFFICIENT {
            return Err(EnvError::OutOfRange {
                argument: "cd",
                value: cd,
                allowed: format!("(0, {MAX_DRAG_COEFFICIENT}]"),
            });
        }
        Ok(Self {
            drag_coefficient: cd,
            ..self
        })
    }

    /// EO's satellite (see the module docs): the 2.0 × 1.6 × 1.4 m box bus and two 25 m²
    /// Sun-tracking panels about body y, `C_d = 2.2`.
    pub fn eo_default() -> Self {
        let [hx, hy, hz] = EO_BUS_HALF_M;
        let (s, d) = EO_BUS_OPTICS;
        let face = |axis: Vector3<f64>, half: f64, area_m2: f64| Plate {
            area_m2,
            normal_body: axis,
            centre_of_pressure_body_m: axis * half,
            specular: s,
            diffuse: d,
        };
        let (ax, ay, az) = (4.0 * hy * hz, 4.0 * hx * hz, 4.0 * hx * hy);
        let body_plates = vec![
            face(Vector3::x(), hx, ax),
            face(-Vector3::x(), hx, ax),
            face(Vector3::y(), hy, ay),
            face(-Vector3::y(), hy, ay),
            face(Vector3::z(), hz, az),
            face(-Vector3::z(), hz, az),
        ];
        let (ps, pd) = EO_PANEL_OPTICS;
        let panel = |y: f64| {
            SunTrackingPanel::from_parts(
                Plate {
                    area_m2: EO_PANEL_AREA_M2,
                    normal_body: Vector3::z(),
                    centre_of_pressure_body_m: Vector3::new(0.0, y, 0.0),
                    specular: ps,
                    diffuse: pd,
                },
                Vector3::y(),
            )
        };
        Self {
            body_plates,
            panels: vec![panel(EO_PANEL_CP_Y_M), panel(-EO_PANEL_CP_Y_M)],
            drag_coefficient: DEFAULT_DRAG_COEFFICIENT,
        }
    }

    /// Body plates (one-sided).
    pub fn body_plates(&self) -> &[Plate] {
        &self.body_plates
    }

    /// Sun-tracking panels (two-sided).
    pub fn panels(&self) -> &[SunTrackingPanel] {
        &self.panels
    }

    /// Drag coefficient `C_d`.
    pub fn drag_coefficient(&self) -> f64 {
        self.drag_coefficient
    }

    /// Total plate area (m²; both panel faces counted once).
    pub fn total_area_m2(&self) -> f64 {
        self.oriented_plates(&Vector3::zeros())
            .map(|(p, _)| p.area_m2)
            .sum()
    }

    /// Every plate as oriented for the Sun direction `sun_dir_body` (panels turned to it),
    /// with `true` for the two-sided ones (panels).
    pub fn oriented_plates<'a>(
        &'a self,
        sun_dir_body: &Vector3<f64>,
    ) -> impl Iterator<Item = (Plate, bool)> + 'a {
        let e = *sun_dir_body;
        self.body_plates
            .iter()
            .map(|p| (*p, false))
            .chain(self.panels.iter().map(move |p| (p.plate(&e), true)))
    }

    /// Area (m²) projected on the plane ⊥ `dir_body` (the area seen by a flow along
    /// `dir_body`, e.g. the relative velocity), panels turned to `sun_dir_body`. The
    /// effective cannonball `C_d A/m` of this attitude is `C_d · projected_area_m2 / m`.
    pub fn projected_area_m2(&self, dir_body: &Vector3<f64>, sun_dir_body: &Vector3<f64>) -> f64 {
        let n = dir_body.norm();
        if n == 0.0 {
            return 0.0;
        }
        let u = dir_body / n;
        self.oriented_plates(sun_dir_body)
            .map(|(p, two_sided)| {
                let c = p.normal_body.dot(&u);
                let c = if two_sided { c.abs() } else { c.max(0.0) };
                p.area_m2 * c
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eo_default_is_valid_and_has_the_spec_areas() {
        let m = PlateModel::eo_default();
        // Rebuilding through the checked constructors accepts the same parts.
        let again = PlateModel::new(m.body_plates().to_vec(), m.panels().to_vec()).unwrap();
        assert_eq!(again, m);
        let panels: f64 = m.panels().iter().map(|p| p.reference_plate().area_m2).sum();
        assert_eq!(panels, 50.0); // SPEC §8
        // Box 2.0 × 1.6 × 1.4 m: surface 2(2.24 + 2.8 + 3.2) = 16.48 m².
        assert!((m.total_area_m2() - 66.48).abs() < 1e-12);
        assert_eq!(m.drag_coefficient(), 2.2);
        // Flow along +x, Sun along +x (panels face the flow): 1.6·1.4 + 50 m².
        let a = m.projected_area_m2(&Vector3::x(), &Vector3::x());
        assert!((a - 52.24).abs() < 1e-12, "{a}");
        // Sun along z (panels edge-on to an x flow): only the bus face.
        let a = m.projected_area_m2(&Vector3::x(), &Vector3::z());
        assert!((a - 2.24).abs() < 1e-12, "{a}");
    }

    #[test]
    fn construction_errors() {
        assert!(PlateModel::new(vec![], vec![]).is_err());
        let e = PlateModel::eo_default()
            .with_drag_coefficient(0.0)
            .unwrap_err();
        assert!(e.to_string().contains("cd"), "{e}");
        assert!(
            PlateModel::eo_default()
                .with_drag_coefficient(11.0)
                .is_err()
        );
        assert!(
            PlateModel::eo_default()
                .with_drag_coefficient(f64::NAN)
                .is_err()
        );
        let bad = Plate {
            area_m2: -1.0,
            normal_body: Vector3::x(),
            centre_of_pressure_body_m: Vector3::zeros(),
            specular: 0.0,
            diffuse: 0.0,
        };
        let e = PlateModel::new(vec![bad], vec![]).unwrap_err();
        assert!(e.to_string().contains("area_m2"), "{e}");
    }
}
