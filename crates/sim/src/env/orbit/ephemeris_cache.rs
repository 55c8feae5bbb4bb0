//! Sun and Moon positions for the force model, interpolated between nodes of the analytic
//! ephemerides (ephemeris engineer's `sun_position_gcrf_m`, `moon_position_gcrf_m`).
//!
//! Nodes every [`NODE_STEP_S`] = 3600 s of simulated time; inside `[t_k, t_{k+1}]` the
//! cubic Lagrange polynomial through the nodes `k−1 … k+2`. Its error is
//! `≈ (3/128) h⁴ |x⁗|` at mid-interval (Abramowitz & Stegun 25.2.3 with the 4-point
//! remainder); for the Moon `|x⁗| ≈ r ω⁴ = 3.8e8 m · (2.66e-6 s⁻¹)⁴ ≈ 2e-14 m/s⁴`, i.e.
//! ≈ 0.1 m with h = 3600 s (the series themselves are good to ~10 km), and far less for the
//! Sun. Measured in the test: < 1 m for the Moon, < 1 m for the Sun over 3 days. The
//! third-body acceleration changes by `|δr|/|r_body|` relative: < 1e-8 of ≈ 1e-6 m/s².
use crate::env::ephemeris::{moon_position_gcrf_m, sun_position_gcrf_m};
use hifitime::{Duration, Epoch};
use nalgebra::Vector3;

/// Spacing of the interpolation nodes (s).
pub const NODE_STEP_S: f64 = 3600.0;

/// Four consecutive nodes `k0 … k0+3` of one body.
#[derive(Clone, Debug)]
struct Nodes {
    k0: i64,
    r: [Vector3<f64>; 4],
}

/// Interpolated Sun and Moon positions (GCRF, m) at `epoch + t_s`.
#[derive(Clone, Debug)]
pub struct EphemerisCache {
    epoch: Epoch,
    sun: Option<Nodes>,
    moon: Option<Nodes>,
}

fn lagrange4(r: &[Vector3<f64>; 4], s: f64) -> Vector3<f64> {
    // Nodes at s = −1, 0, 1, 2.
    let l0 = -s * (s - 1.0) * (s - 2.0) / 6.0;
    let l1 = (s + 1.0) * (s - 1.0) * (s - 2.0) / 2.0;
    let l2 = -(s + 1.0) * s * (s - 2.0) / 2.0;
    let l3 = (s + 1.0) * s * (s - 1.0) / 6.0;
    r[0] * l0 + r[1] * l1 + r[2] * l2 + r[3] * l3
}

fn eval(
    slot: &mut Option<Nodes>,
    epoch: Epoch,
    f: fn(Epoch) -> Vector3<f64>,
    t_s: f64,
) -> Vector3<f64> {
    let k = (t_s / NODE_STEP_S).floor() as i64;
    let k0 = k - 1;
    let at = |j: i64| f(epoch + Duration::from_seconds(j as f64 * NODE_STEP_S));
    let nodes = match slot {
        Some(n) if n.k0 == k0 => n,
        Some(n) if n.k0 + 1 == k0 => {
            // Moving forward by one interval: shift and add one node.
            n.r.rotate_left(1);
            n.r[3] = at(k0 + 3);
            n.k0 = k0;
            n
        }
        _ => slot.insert(Nodes {
            k0,
            r: [at(k0), at(k0 + 1), at(k0 + 2), at(k0 + 3)],
        }),
    };
    lagrange4(&nodes.r, t_s / NODE_STEP_S - k as f64)
}

impl EphemerisCache {
    /// An empty cache for times after `epoch`.
    pub fn new(epoch: Epoch) -> Self {
        Self {
            epoch,
            sun: None,
            moon: None,
        }
    }

    /// Sun position (GCRF, m) at `t_s`.
    pub fn sun_gcrf_m(&mut self, t_s: f64) -> Vector3<f64> {
        eval(&mut self.sun, self.epoch, sun_position_gcrf_m, t_s)
    }

    /// Moon position (GCRF, m) at `t_s`.
    pub fn moon_gcrf_m(&mut self, t_s: f64) -> Vector3<f64> {
        eval(&mut self.moon, self.epoch, moon_position_gcrf_m, t_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::frames::parse_utc;

    #[test]
    fn interpolation_is_within_a_metre_of_the_series() {
        let epoch = parse_utc("epoch", "2015-01-22T08:00:00Z").unwrap();
        let mut c = EphemerisCache::new(epoch);
        let (mut ws, mut wm): (f64, f64) = (0.0, 0.0);
        for i in 0..=3 * 86_400 / 97 {
            let t = i as f64 * 97.0;
            let e = epoch + Duration::from_seconds(t);
            ws = ws.max((c.sun_gcrf_m(t) - sun_position_gcrf_m(e)).norm());
            wm = wm.max((c.moon_gcrf_m(t) - moon_position_gcrf_m(e)).norm());
        }
        // Jump back (as an event search does): still exact at the nodes' accuracy.
        let e = epoch + Duration::from_seconds(1234.5);
        assert!((c.moon_gcrf_m(1234.5) - moon_position_gcrf_m(e)).norm() < 1.0);
        assert!(ws < 1.0 && wm < 1.0, "sun {ws} m, moon {wm} m");
    }
}
