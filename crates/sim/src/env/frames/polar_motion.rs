//! Earth orientation parameters and the polar-motion matrix
//! `W = R₃(−s′) R₂(x_p) R₁(y_p)` (TIRS → ITRS; IERS TN 36 eq. 5.3), used here in its
//! transposed, ITRS-from-TIRS sense `W⁻¹ = R₁(−y_p) R₂(−x_p) R₃(s′)` (ERFA `eraPom00`),
//! with the TIO locator `s′ = −47 µas · t` (TN 36 eq. 5.13, ERFA `eraSp00`).
//!
//! All three parameters are optional inputs, zero by default (IERS Bulletin A/B give
//! them; nothing is downloaded). The errors of the default:
//! * ΔUT1 = 0: the Earth's rotation angle is off by `ω ΔUT1`, |ΔUT1| < 0.9 s by the UTC
//!   definition, i.e. up to 6.6e-5 rad (13.5″): **≈ |ΔUT1| × 465 m/s along the equator**
//!   at the surface (≈ 420 m at 0.9 s), ≈ |ΔUT1| × 3.07 km/s at GEO;
//! * x_p = y_p = 0: polar motion is ≲ 0.3″–0.5″ (1.5–2.4 µrad), **≈ 10 m at the surface**
//!   (0.3″ × 6378 km = 9.3 m), ≈ 60 m at GEO.
use super::fundamental_arguments::ARCSEC_TO_RAD;
use super::rotation::{r1, r2, r3};
use crate::env::error::{EnvError, require_in_range};
use nalgebra::Matrix3;

/// Largest |ΔUT1| accepted (s): UTC keeps |UT1 − UTC| < 0.9 s; 1 s leaves margin.
pub const MAX_ABS_DUT1_S: f64 = 1.0;
/// Largest |x_p|, |y_p| accepted (rad): 2″, four times the largest observed polar motion.
pub const MAX_ABS_POLAR_MOTION_RAD: f64 = 2.0 * ARCSEC_TO_RAD;

/// Earth orientation parameters beyond the IAU 2006/2000B models: `dut1_s` = UT1 − UTC
/// (s), `xp_rad`, `yp_rad` = pole coordinates (rad) of the CIP in the ITRS (IERS
/// conventions: x_p toward Greenwich, y_p toward 90° W). `Default` = zeros (errors in the
/// module docs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EarthOrientation {
    /// UT1 − UTC (s).
    pub dut1_s: f64,
    /// Pole x coordinate (rad).
    pub xp_rad: f64,
    /// Pole y coordinate (rad).
    pub yp_rad: f64,
}

impl EarthOrientation {
    /// Checked construction: |ΔUT1| ≤ 1 s, |x_p|, |y_p| ≤ 2″ (9.7 µrad), all finite.
    pub fn new(dut1_s: f64, xp_rad: f64, yp_rad: f64) -> Result<Self, EnvError> {
        let eop = Self {
            dut1_s,
            xp_rad,
            yp_rad,
        };
        eop.validate()?;
        Ok(eop)
    }

    /// Checks the ranges of [`EarthOrientation::new`] (for values built field by field).
    pub fn validate(&self) -> Result<(), EnvError> {
        require_in_range("dut1_s", self.dut1_s, -MAX_ABS_DUT1_S, MAX_ABS_DUT1_S, "s")?;
        let p = MAX_ABS_POLAR_MOTION_RAD;
        require_in_range("xp_rad", self.xp_rad, -p, p, "rad")?;
        require_in_range("yp_rad", self.yp_rad, -p, p, "rad")?;
        Ok(())
    }
}

/// TIO locator `s′` (rad) at `t` Julian centuries of TT.
pub fn tio_locator_rad(t: f64) -> f64 {
    -47e-6 * ARCSEC_TO_RAD * t
}

/// Polar-motion matrix TIRS → ITRS, `R₁(−y_p) R₂(−x_p) R₃(s′)` (ERFA `eraPom00`).
pub fn polar_motion_matrix(eop: &EarthOrientation, t: f64) -> Matrix3<f64> {
    if eop.xp_rad == 0.0 && eop.yp_rad == 0.0 {
        // s′ alone (< 3 µas over a century) rotates about z like the Earth's angle
        return r3(tio_locator_rad(t));
    }
    r1(-eop.yp_rad) * r2(-eop.xp_rad) * r3(tio_locator_rad(t))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validation_names_the_argument() {
        assert!(EarthOrientation::new(0.3, 1e-6, -1e-6).is_ok());
        let e = EarthOrientation::new(1.5, 0.0, 0.0).unwrap_err();
        assert!(e.to_string().contains("dut1_s"), "{e}");
        let e = EarthOrientation::new(0.0, f64::NAN, 0.0).unwrap_err();
        assert!(e.to_string().contains("xp_rad"), "{e}");
        let e = EarthOrientation::new(0.0, 0.0, 1e-3).unwrap_err();
        assert!(e.to_string().contains("yp_rad"), "{e}");
    }

    #[test]
    fn small_angle_form() {
        // W⁻¹ ≈ I + [[0, 0, x_p], [0, 0, −y_p], [−x_p, y_p, 0]] for s′ = 0 (TN 36 eq. 5.3)
        let eop = EarthOrientation::new(0.0, 2e-6, -1e-6).unwrap();
        let w = polar_motion_matrix(&eop, 0.0);
        let approx = Matrix3::new(1.0, 0.0, 2e-6, 0.0, 1.0, 1e-6, -2e-6, -1e-6, 1.0);
        assert!((w - approx).abs().max() < 1e-11);
    }
}
