//! Osculating Keplerian elements ↔ Cartesian state, and J2 mean elements (SPEC §8: δH, δΩ
//! and δi of the SSO read without the J2 short-period ripple).
//!
//! Osculating elements: the classical two-body conversion (Vallado, *Fundamentals of
//! Astrodynamics and Applications*, 4th ed., algorithms 9 `RV2COE` and 10 `COE2RV`), with
//! the usual conventions for the singular cases: circular (`e < 1e-11`) → `ω = 0`, the
//! anomaly is the argument of latitude; equatorial (`sin i < 1e-11`) → `Ω = 0`.
//!
//! Mean elements: first-order removal of the J2 **short-period** terms of Kozai (1959),
//! "The motion of a close Earth satellite", AJ 64, 367–377, eqs. for `δa`, `δi`, `δΩ` (the
//! same first-order terms as Brouwer 1959 / Schaub & Junkins, *Analytical Mechanics of
//! Space Systems*, App. F):
//!
//! - `δa = (J2 R²/2a) {(3cos²i − 1)[(a/r)³ − η⁻³] + 3 sin²i (a/r)³ cos(2ω + 2f)}`,
//! - `δi = (3 J2 R²/8p²) sin 2i [cos(2ω+2f) + e cos(2ω+f) + (e/3) cos(2ω+3f)]`,
//! - `δΩ = −(3 J2 R²/2p²) cos i [f − M + e sin f − ½ sin(2ω+2f) − (e/2) sin(2ω+f) − (e/6) sin(2ω+3f)]`,
//!
//! `η = √(1−e²)`, `p = a η²`, mean = osculating − δ (evaluated with the osculating
//! elements). Accuracy: the neglected terms are O(J2²) (≈ δa²/a ≈ 12 m in `a` for the
//! 600 km SSO) and the long-period terms (which are kept in the "mean" elements, as in
//! Kozai's definition); the residual ripple of the mean semi-major axis of the SSO is
//! measured in `crates/sim/tests/env_orbit.rs` against the ≈ 9.3 km amplitude of the
//! osculating one. The mean values drift slowly only through the real perturbations, so
//! a decay rate or a node rate fitted over an orbit or more is accurate to far better.
use crate::env::error::{EnvError, require_finite};
use nalgebra::Vector3;
use std::f64::consts::TAU;

/// Below this, the orbit is treated as circular / equatorial.
const SINGULAR: f64 = 1e-11;

/// Osculating classical elements (angles in rad, in `[0, 2π)`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeplerianElements {
    /// Semi-major axis (m).
    pub a_m: f64,
    /// Eccentricity (`0 ≤ e < 1`).
    pub e: f64,
    /// Inclination (rad, `[0, π]`).
    pub i_rad: f64,
    /// Right ascension of the ascending node Ω (rad).
    pub raan_rad: f64,
    /// Argument of perigee ω (rad).
    pub argp_rad: f64,
    /// True anomaly f (rad).
    pub true_anomaly_rad: f64,
}

impl KeplerianElements {
    /// Elements of the state `(r, v)` (GCRF or any inertial axes, m and m/s) about a body
    /// of gravitational parameter `mu_m3_s2`. Refuses non-finite input, `r = 0`, and
    /// non-elliptic states (`e ≥ 1`).
    pub fn from_state(
        mu_m3_s2: f64,
        r_m: &Vector3<f64>,
        v_m_s: &Vector3<f64>,
    ) -> Result<Self, EnvError> {
        for (name, x) in [("r_m", r_m), ("v_m_s", v_m_s)] {
            for c in x.iter() {
                require_finite(name, *c)?;
            }
        }
        let r = r_m.norm();
        if r.is_nan() || r <= 0.0 {
            return Err(EnvError::OutOfRange {
                argument: "r_m",
                value: r,
                allowed: "|r| > 0 m".into(),
            });
        }
        let h = r_m.cross(v_m_s);
        let hn = h.norm();
        let node = Vector3::z().cross(&h);
        let nn = node.norm();
        let v2 = v_m_s.norm_squared();
        let e_vec = (r_m * (v2 - mu_m3_s2 / r) - v_m_s * r_m.dot(v_m_s)) / mu_m3_s2;
        let e = e_vec.norm();
        let energy = v2 / 2.0 - mu_m3_s2 / r;
        if e.is_nan() || e >= 1.0 || energy >= 0.0 || hn <= 0.0 {
            return Err(EnvError::OutOfRange {
                argument: "v_m_s",
                value: e,
                allowed: "an elliptic orbit (eccentricity < 1)".into(),
            });
        }
        let a = -mu_m3_s2 / (2.0 * energy);
        let i = (h.z / hn).clamp(-1.0, 1.0).acos();
        let equatorial = nn / hn < SINGULAR;
        let raan = if equatorial {
            0.0
        } else {
            node.y.atan2(node.x).rem_euclid(TAU)
        };
        // Reference direction in the orbit plane: the node (or x̂ when equatorial).
        let p_hat = if equatorial { Vector3::x() } else { node / nn };
        let q_hat = (h / hn).cross(&p_hat);
        let angle = |w: &Vector3<f64>| w.dot(&q_hat).atan2(w.dot(&p_hat)).rem_euclid(TAU);
        let (argp, nu) = if e < SINGULAR {
            (0.0, angle(r_m))
        } else {
            let argp = angle(&e_vec);
            (argp, (angle(r_m) - argp).rem_euclid(TAU))
        };
        Ok(Self {
            a_m: a,
            e,
            i_rad: i,
            raan_rad: raan,
            argp_rad: argp,
            true_anomaly_rad: nu,
        })
    }

    /// The Cartesian state `(r_m, v_m_s)` of these elements.
    pub fn to_state(&self, mu_m3_s2: f64) -> (Vector3<f64>, Vector3<f64>) {
        let p = self.a_m * (1.0 - self.e * self.e);
        let (sf, cf) = self.true_anomaly_rad.sin_cos();
        let r = p / (1.0 + self.e * cf);
        let r_pf = Vector3::new(r * cf, r * sf, 0.0);
        let k = (mu_m3_s2 / p).sqrt();
        let v_pf = Vector3::new(-k * sf, k * (self.e + cf), 0.0);
        let rot = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), self.raan_rad)
            * nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), self.i_rad)
            * nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), self.argp_rad);
        (rot * r_pf, rot * v_pf)
    }

    /// Argument of latitude `u = ω + f` (rad, `[0, 2π)`).
    pub fn arg_latitude_rad(&self) -> f64 {
        (self.argp_rad + self.true_anomaly_rad).rem_euclid(TAU)
    }

    /// Mean anomaly M (rad, `[0, 2π)`).
    pub fn mean_anomaly_rad(&self) -> f64 {
        let e = self.e;
        let (sf, cf) = self.true_anomaly_rad.sin_cos();
        let ea = ((1.0 - e * e).sqrt() * sf).atan2(e + cf);
        (ea - e * ea.sin()).rem_euclid(TAU)
    }
}

/// J2 mean elements: osculating minus Kozai's first-order short-period terms (see the
/// module doc for the formulas and their accuracy).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeanElements {
    /// Mean semi-major axis (m).
    pub a_m: f64,
    /// Mean inclination (rad).
    pub i_rad: f64,
    /// Mean right ascension of the ascending node (rad, `[0, 2π)`).
    pub raan_rad: f64,
    /// Osculating eccentricity (kept for reference; its short-period part is not removed).
    pub e_osc: f64,
}

impl MeanElements {
    /// Mean elements of the state `(r, v)` for an Earth with `mu_m3_s2`, equatorial radius
    /// `re_m` and `j2` (inertial axes with z along the Earth's axis of figure; GCRF z is
    /// off it by ≈ 0.08° in 2015, which leaves a 0.08° × δΩ-sized error).
    pub fn from_state(
        mu_m3_s2: f64,
        re_m: f64,
        j2: f64,
        r_m: &Vector3<f64>,
        v_m_s: &Vector3<f64>,
    ) -> Result<Self, EnvError> {
        let osc = KeplerianElements::from_state(mu_m3_s2, r_m, v_m_s)?;
        Ok(Self::from_osculating(&osc, re_m, j2))
    }

    /// Mean elements from osculating ones.
    pub fn from_osculating(osc: &KeplerianElements, re_m: f64, j2: f64) -> Self {
        let (a, e, i) = (osc.a_m, osc.e, osc.i_rad);
        let f = osc.true_anomaly_rad;
        let w = osc.argp_rad;
        let eta2 = 1.0 - e * e;
        let eta = eta2.sqrt();
        let p = a * eta2;
        let r = p / (1.0 + e * f.cos());
        let (si, ci) = i.sin_cos();
        let ar3 = (a / r).powi(3);
        let c2u = (2.0 * w + 2.0 * f).cos();
        let da = j2 * re_m * re_m / (2.0 * a)
            * ((3.0 * ci * ci - 1.0) * (ar3 - 1.0 / (eta2 * eta)) + 3.0 * si * si * ar3 * c2u);
        let g = j2 * re_m * re_m / (p * p);
        let di = 3.0 / 8.0
            * g
            * (2.0 * i).sin()
            * (c2u + e * (2.0 * w + f).cos() + e / 3.0 * (2.0 * w + 3.0 * f).cos());
        let m = osc.mean_anomaly_rad();
        let mut f_minus_m = f - m;
        // Wrap f − M into (−π, π] (both are in [0, 2π)).
        f_minus_m = (f_minus_m + std::f64::consts::PI).rem_euclid(TAU) - std::f64::consts::PI;
        let draan = -1.5
            * g
            * ci
            * (f_minus_m + e * f.sin()
                - 0.5 * (2.0 * w + 2.0 * f).sin()
                - e / 2.0 * (2.0 * w + f).sin()
                - e / 6.0 * (2.0 * w + 3.0 * f).sin());
        Self {
            a_m: a - da,
            i_rad: i - di,
            raan_rad: (osc.raan_rad - draan).rem_euclid(TAU),
            e_osc: e,
        }
    }
}

/// Secular J2 rate of the node, `Ω̇ = −(3/2) n J2 (R/p)² cos i` (rad/s; Vallado eq. 9-41).
pub fn j2_raan_rate_rad_s(mu_m3_s2: f64, re_m: f64, j2: f64, a_m: f64, e: f64, i_rad: f64) -> f64 {
    let n = (mu_m3_s2 / a_m.powi(3)).sqrt();
    let p = a_m * (1.0 - e * e);
    -1.5 * n * j2 * (re_m / p).powi(2) * i_rad.cos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::kepler::{MU_EARTH_M3_S2, circular_orbit_state};

    #[test]
    fn round_trip_of_a_generic_orbit() {
        let el = KeplerianElements {
            a_m: 8.0e6,
            e: 0.15,
            i_rad: 0.9,
            raan_rad: 4.0,
            argp_rad: 1.2,
            true_anomaly_rad: 2.5,
        };
        let (r, v) = el.to_state(MU_EARTH_M3_S2);
        // Vis-viva (independent of the conversion).
        let a_vv = 1.0 / (2.0 / r.norm() - v.norm_squared() / MU_EARTH_M3_S2);
        assert!((a_vv - 8.0e6).abs() < 1e-6);
        let back = KeplerianElements::from_state(MU_EARTH_M3_S2, &r, &v).unwrap();
        for (x, y) in [
            (back.a_m / 8e6, 1.0),
            (back.e, 0.15),
            (back.i_rad, 0.9),
            (back.raan_rad, 4.0),
            (back.argp_rad, 1.2),
            (back.true_anomaly_rad, 2.5),
        ] {
            assert!((x - y).abs() < 1e-10, "{x} vs {y}");
        }
    }

    #[test]
    fn circular_orbit_gives_the_construction_angles() {
        let (r, v) =
            circular_orbit_state(MU_EARTH_M3_S2, 6_978_137.0, 97.8f64.to_radians(), 5.78, 0.4);
        let el = KeplerianElements::from_state(MU_EARTH_M3_S2, &r, &v).unwrap();
        assert!((el.a_m - 6_978_137.0).abs() < 1e-4);
        assert!(el.e < 1e-9);
        assert!((el.raan_rad - 5.78).abs() < 1e-12);
        assert!((el.arg_latitude_rad() - 0.4).abs() < 1e-9);
    }

    #[test]
    fn hyperbolic_and_nan_states_are_refused() {
        let r = Vector3::new(7e6, 0.0, 0.0);
        let e = KeplerianElements::from_state(MU_EARTH_M3_S2, &r, &Vector3::new(0.0, 12e3, 0.0));
        assert!(e.unwrap_err().to_string().contains("v_m_s"));
        let e = KeplerianElements::from_state(MU_EARTH_M3_S2, &r, &Vector3::new(f64::NAN, 0., 0.));
        assert!(matches!(e, Err(EnvError::NotFinite { .. })));
    }

    /// Kozai's δa at a circular orbit: from the energy integral, a_osc − ā =
    /// (3/2)(J2 R²/a) sin²i cos 2u to first order (derived independently from vis-viva
    /// with the J2 potential); check the amplitude to the second-order size δa²/a.
    #[test]
    fn mean_semi_major_axis_removes_the_circular_j2_ripple() {
        let (re, j2, a) = (6_378_137.0, 1.082_626_683_553_15e-3, 6_978_137.0);
        let i = 97.8f64.to_radians();
        let osc = KeplerianElements {
            a_m: a + 1.5 * j2 * re * re / a * i.sin().powi(2),
            e: 0.0,
            i_rad: i,
            raan_rad: 1.0,
            argp_rad: 0.0,
            true_anomaly_rad: 0.0,
        };
        let da = osc.a_m - a;
        let m = MeanElements::from_osculating(&osc, re, j2);
        assert!((m.a_m - a).abs() < 1.5 * da * da / a, "{}", m.a_m - a);
        // Quarter of an orbit later (u = 90°): the osculating a is below the mean.
        let osc = KeplerianElements {
            a_m: a - da,
            true_anomaly_rad: std::f64::consts::FRAC_PI_2,
            ..osc
        };
        let m = MeanElements::from_osculating(&osc, re, j2);
        assert!((m.a_m - a).abs() < 1.5 * da * da / a, "{}", m.a_m - a);
    }
}
