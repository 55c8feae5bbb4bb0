//! Three magnetorquers as hardware (SPEC §4): per-axis dipole `±l^m` over its PWM
//! on-window, torque `M^m = L^m × B` (the physical law `m × B`; SPEC §4 Reading).
use gnc_core::Vec3;

/// The magnetorquer set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Magnetorquers {
    /// Dipole magnitude per axis when on, `l^m` (A·m²).
    pub dipole_max_am2: f64,
    /// Per-axis sign (−1, 0, 1) and on-window `[t_on, t_off)`.
    pub windows: [Option<(f64, f64, f64)>; 3],
}

impl Magnetorquers {
    /// Dipole `L^m(t)` (A·m², body axes).
    pub fn dipole_at(&self, t_s: f64) -> Vec3 {
        let mut l = Vec3::zeros();
        for (i, w) in self.windows.iter().enumerate() {
            if let Some((a, b, s)) = w
                && t_s >= *a
                && t_s < *b
            {
                l[i] = s * self.dipole_max_am2;
            }
        }
        l
    }

    /// `M^m = L^m × B` (N·m) for `B` in tesla, body axes.
    pub fn torque_at(&self, t_s: f64, b_body_t: &Vec3) -> Vec3 {
        self.dipole_at(t_s).cross(b_body_t)
    }

    /// Window edges strictly inside `(t0, t1)`.
    pub fn edges_in(&self, t0: f64, t1: f64) -> impl Iterator<Item = f64> + '_ {
        self.windows
            .iter()
            .flatten()
            .flat_map(|&(a, b, _)| [a, b])
            .filter(move |&e| e > t0 && e < t1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn torque_is_m_cross_b() {
        let m = Magnetorquers {
            dipole_max_am2: 50.0,
            windows: [Some((0.0, 10.0, 1.0)), None, Some((5.0, 6.0, -1.0))],
        };
        let b = Vec3::new(0.0, 30e-6, 0.0);
        // (50, 0, 0) × (0, 30 µT, 0) = (0, 0, 1.5e-3) N·m.
        assert!((m.torque_at(1.0, &b) - Vec3::new(0.0, 0.0, 1.5e-3)).norm() < 1e-18);
        assert_eq!(m.dipole_at(5.5), Vec3::new(50.0, 0.0, -50.0));
        assert_eq!(m.dipole_at(10.0), Vec3::zeros());
    }
}
