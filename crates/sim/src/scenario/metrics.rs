//! Running statistics of the true attitude error after settling.

/// RMS and maximum of the error angle and per-axis RMS, from `settle_after_s` on.
#[derive(Clone, Copy, Debug, Default)]
pub struct ErrorStats {
    n: u64,
    sum2_angle: f64,
    sum2_axis: [f64; 3],
    max_angle: f64,
}

impl ErrorStats {
    /// Adds one sample (arcsec).
    pub fn add(&mut self, angle_arcsec: f64, axis_arcsec: &[f64; 3]) {
        self.n += 1;
        self.sum2_angle += angle_arcsec * angle_arcsec;
        for (s, a) in self.sum2_axis.iter_mut().zip(axis_arcsec) {
            *s += a * a;
        }
        self.max_angle = self.max_angle.max(angle_arcsec);
    }

    /// Samples counted.
    pub fn count(&self) -> u64 {
        self.n
    }

    /// RMS of the angle (NaN with no samples).
    pub fn rms_angle(&self) -> f64 {
        (self.sum2_angle / self.n as f64).sqrt()
    }

    /// Per-axis RMS.
    pub fn rms_axis(&self) -> [f64; 3] {
        self.sum2_axis.map(|s| (s / self.n as f64).sqrt())
    }

    /// Maximum angle.
    pub fn max_angle(&self) -> f64 {
        self.max_angle
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rms_and_max_of_known_samples() {
        let mut s = ErrorStats::default();
        s.add(3.0, &[3.0, 0.0, 0.0]);
        s.add(4.0, &[0.0, 4.0, 0.0]);
        assert!((s.rms_angle() - (12.5f64).sqrt()).abs() < 1e-15);
        assert_eq!(s.max_angle(), 4.0);
        assert_eq!(s.rms_axis()[2], 0.0);
    }
}
