//! The orbit force model (SPEC §7): Earth gravity (point mass, J2 only or spherical
//! harmonics n×m of EGM96/JGM3, evaluated in ITRF), Sun and Moon as third bodies, cannonball
//! drag in a co-rotating atmosphere (NRLMSISE-00 or exponential density) and cannonball
//! solar radiation pressure with the conical Earth shadow.
//!
//! `r̈ = Mᵀ a_grav(M r) + a_sun + a_moon + a_drag + a_srp` in GCRF, `M` = GCRF → ITRF.
//!
//! **Frame cache.** `M(t) = W R3(GAST) NPB` is computed in full (frames engineer's
//! `gcrf_to_itrf`, IAU 2006/2000B) at most every [`FRAME_REFRESH_S`] = 600 s of simulated
//! time, at `t_c`; in between `M(t) = R3(ω_ERA (t − t_c)) M(t_c)` with the exact ERA rate
//! `ω_ERA = 2π · 1.002 737 811 911 354 48 / 86 400 s` (IERS Conventions 2010, eq. 5.15):
//! the Earth rotation angle is applied exactly at every call, only the slowly varying
//! precession–nutation (and the polar motion, which should commute with R3) is frozen. The
//! frozen part moves by < 2·10⁻⁹ rad in 600 s (pole precession 20″/yr, equation of the
//! equinoxes ≲ 1″ over months, nutation rates ≲ 10⁻¹¹ rad/s); with non-zero polar motion
//! the commutation error is ≤ |x_p, y_p| (≤ 1·10⁻⁶ rad). The resulting error of the 8×8
//! harmonic acceleration at 600 km is 3·10⁻¹¹ m/s² at the end of a 600 s interval with the
//! default zero EOP (test `frame_cache_costs_less_than_1e_10_m_s2`, against the full
//! matrix at every call) — a position error of ≲ ½ · 3·10⁻¹¹ · 600² ≈ 5 µm per interval.
//!
//! **Sun and Moon** come from [`EphemerisCache`]: cubic interpolation between hourly nodes
//! of the analytic series (< 1 m from the series).
//!
//! References: Montenbruck & Gill, *Satellite Orbits*, Springer 2000, §3.2 (gravity in the
//! Earth-fixed frame), §3.3 (third bodies), §3.4 (SRP, eq. 3.99), §3.5 (drag, eq. 3.97 with
//! the co-rotating atmosphere `v_rel = v − ω⊕ × r`).
use super::ephemeris_cache::EphemerisCache;
use super::options::{AtmosphereModel, ForceOptions, GravityField};
use crate::env::atmosphere::{ExponentialAtmosphere, SpaceWeather, nrlmsise00_density_kg_m3};
use crate::env::ephemeris::{
    MU_MOON_M3_S2, MU_SUN_M3_S2, check_epoch, third_body_acceleration_m_s2,
};
use crate::env::error::EnvError;
use crate::env::frames::{EarthOrientation, WGS84_B_M, gcrf_to_itrf, geodetic_from_itrf};
use crate::env::gravity::GravityModel;
use crate::env::surface::{
    atmosphere_relative_velocity, cannonball_drag_acceleration_m_s2,
    cannonball_srp_acceleration_m_s2, shadow_fraction,
};
use hifitime::{Duration, Epoch};
use nalgebra::{Matrix3, Vector3};

/// Simulated time between two full evaluations of the GCRF → ITRF matrix (s).
pub const FRAME_REFRESH_S: f64 = 600.0;

/// Rate of the Earth rotation angle (rad per UT1 second), IERS 2010 eq. 5.15.
#[allow(clippy::excessive_precision)]
pub const ERA_RATE_RAD_S: f64 = std::f64::consts::TAU * 1.002_737_811_911_354_48 / 86_400.0;

/// The contributions to the acceleration (m/s², GCRF) at one state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Accelerations {
    /// Central term `−μ r/r³`.
    pub central: Vector3<f64>,
    /// Harmonics of degree ≥ 2 (zonal J2 … tesserals).
    pub harmonics: Vector3<f64>,
    /// Sun (third body).
    pub sun: Vector3<f64>,
    /// Moon (third body).
    pub moon: Vector3<f64>,
    /// Drag.
    pub drag: Vector3<f64>,
    /// Solar radiation pressure.
    pub srp: Vector3<f64>,
}

impl Accelerations {
    /// The sum.
    pub fn total(&self) -> Vector3<f64> {
        self.central + self.harmonics + self.sun + self.moon + self.drag + self.srp
    }
}

/// `R3(θ)`: frame rotation by θ about z.
fn r3(theta: f64) -> Matrix3<f64> {
    let (s, c) = theta.sin_cos();
    Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0)
}

/// The force model at an epoch; evaluate with `t_s` seconds (SI, TAI scale) after it.
#[derive(Clone, Debug)]
pub struct ForceModel {
    epoch: Epoch,
    gravity: GravityModel,
    harmonics: bool,
    sun: bool,
    moon: bool,
    drag: Option<(f64, AtmosphereModel)>,
    srp: Option<f64>,
    space_weather: SpaceWeather,
    eop: EarthOrientation,
    /// Cached `(t_c, M(t_c))`.
    frame: Option<(f64, Matrix3<f64>)>,
    /// Interpolated Sun and Moon.
    ephemeris: EphemerisCache,
    refresh_s: f64,
}

impl ForceModel {
    /// Builds the model of `opts` at `epoch` (Earth orientation zero: UT1 = UTC, no polar
    /// motion). Gravity: degree 0 → point mass with the field's `GM`; else the field to
    /// `degree × order`; `constants` then replaces `μ`, `R` and/or `J2`.
    pub fn new(opts: &ForceOptions, epoch: Epoch) -> Result<Self, EnvError> {
        Self::with_eop(opts, epoch, EarthOrientation::default())
    }

    /// As [`ForceModel::new`] with Earth orientation parameters.
    pub fn with_eop(
        opts: &ForceOptions,
        epoch: Epoch,
        eop: EarthOrientation,
    ) -> Result<Self, EnvError> {
        eop.validate()?;
        opts.space_weather.validate()?;
        check_epoch("epoch_utc", epoch)?;
        let (deg, ord) = if opts.degree == 0 {
            (2, 0)
        } else {
            (opts.degree, opts.order)
        };
        let mut g = match opts.field {
            GravityField::Egm96 => GravityModel::egm96(deg, ord)?,
            GravityField::Jgm3 => GravityModel::jgm3(deg, ord)?,
        };
        let c = &opts.constants;
        let mu = c.mu_m3_s2.unwrap_or(g.mu_m3_s2());
        let re = c.re_m.unwrap_or(g.radius_m());
        if opts.degree == 0 {
            if c.j2.is_some() {
                return Err(EnvError::OutOfRange {
                    argument: "constants.j2",
                    value: c.j2.unwrap_or(f64::NAN),
                    allowed: "only with forces.degree ≥ 2 (a point mass has no J2)".into(),
                });
            }
            g = GravityModel::point_mass(mu, re)?;
        } else {
            if c.mu_m3_s2.is_some() || c.re_m.is_some() {
                g = g.with_constants(mu, re)?;
            }
            if let Some(j2) = c.j2 {
                g = g.with_j2(j2)?;
            }
        }
        Ok(Self {
            epoch,
            gravity: g,
            harmonics: opts.degree >= 2,
            sun: opts.sun,
            moon: opts.moon,
            drag: opts
                .drag
                .map(|d| (d.cd_a_over_m_m2_kg, d.atmosphere))
                .filter(|d| d.0 > 0.0),
            srp: opts.srp.map(|s| s.cr_a_over_m_m2_kg).filter(|&cr| cr > 0.0),
            space_weather: opts.space_weather,
            eop,
            frame: None,
            ephemeris: EphemerisCache::new(epoch),
            refresh_s: FRAME_REFRESH_S,
        })
    }

    /// Sets the frame-cache interval (s, > 0; 0 → the full matrix at every call).
    pub fn with_frame_refresh_s(mut self, refresh_s: f64) -> Self {
        self.refresh_s = refresh_s.max(0.0);
        self.frame = None;
        self
    }

    /// Epoch of `t_s = 0`.
    pub fn epoch(&self) -> Epoch {
        self.epoch
    }

    /// `μ` of the central term (m³/s²).
    pub fn mu_m3_s2(&self) -> f64 {
        self.gravity.mu_m3_s2()
    }

    /// Reference radius (m).
    pub fn re_m(&self) -> f64 {
        self.gravity.radius_m()
    }

    /// Unnormalised J2 of the field (EGM96's if the model is a point mass, for mean
    /// elements).
    pub fn j2(&self) -> f64 {
        if self.harmonics {
            self.gravity.j2()
        } else {
            crate::env::gravity_field::J2_EGM96
        }
    }

    /// Whether drag is on.
    pub fn has_drag(&self) -> bool {
        self.drag.is_some()
    }

    /// Whether SRP (with its shadow edges) is on.
    pub fn has_srp(&self) -> bool {
        self.srp.is_some()
    }

    /// The epoch `t_s` after [`ForceModel::epoch`].
    pub fn epoch_at(&self, t_s: f64) -> Epoch {
        self.epoch + Duration::from_seconds(t_s)
    }

    /// GCRF → ITRF at `t_s`, through the cache (see the module doc).
    pub fn gcrf_to_itrf(&mut self, t_s: f64) -> Matrix3<f64> {
        match self.frame {
            Some((tc, m)) if (t_s - tc).abs() <= self.refresh_s && self.refresh_s > 0.0 => {
                r3(ERA_RATE_RAD_S * (t_s - tc)) * m
            }
            _ => {
                let m = gcrf_to_itrf(self.epoch_at(t_s), &self.eop);
                self.frame = Some((t_s, m));
                m
            }
        }
    }

    /// Every contribution at `(t_s, r, v)` (GCRF, m, m/s). Refuses a position below the
    /// WGS84 polar radius (`r_m`) or, with drag, below the ellipsoid / above the density
    /// model (`alt_m`).
    pub fn accelerations(
        &mut self,
        t_s: f64,
        r_m: &Vector3<f64>,
        v_m_s: &Vector3<f64>,
    ) -> Result<Accelerations, EnvError> {
        let mut a = Accelerations::default();
        let rn2 = r_m.norm_squared();
        let rn = rn2.sqrt();
        if rn.is_nan() || rn < WGS84_B_M {
            return Err(EnvError::BelowSurface {
                argument: "r_m",
                alt_m: rn - WGS84_B_M,
                min_alt_m: 0.0,
            });
        }
        a.central = -r_m * (self.gravity.mu_m3_s2() / (rn2 * rn));
        let need_itrf = self.harmonics || self.drag.is_some();
        let m = if need_itrf {
            self.gcrf_to_itrf(t_s)
        } else {
            Matrix3::identity()
        };
        let r_itrf = m * r_m;
        if self.harmonics {
            a.harmonics = m.transpose() * self.gravity.perturbation_acceleration_itrf_m_s2(&r_itrf);
        }
        let r_sun = if self.sun || self.srp.is_some() {
            self.ephemeris.sun_gcrf_m(t_s)
        } else {
            Vector3::zeros()
        };
        if self.sun {
            a.sun = third_body_acceleration_m_s2(r_m, &r_sun, MU_SUN_M3_S2);
        }
        if self.moon {
            let r_moon = self.ephemeris.moon_gcrf_m(t_s);
            a.moon = third_body_acceleration_m_s2(r_m, &r_moon, MU_MOON_M3_S2);
        }
        if let Some((cd_a_m, atm)) = self.drag {
            let e = self.epoch_at(t_s);
            let geo = geodetic_from_itrf(&r_itrf);
            let rho = match atm {
                AtmosphereModel::Nrlmsise00 => nrlmsise00_density_kg_m3(
                    e,
                    geo.lat_rad,
                    geo.lon_rad,
                    geo.alt_m,
                    &self.space_weather,
                )?,
                AtmosphereModel::Exponential => ExponentialAtmosphere::density_kg_m3(geo.alt_m)?,
            };
            let v_rel = atmosphere_relative_velocity(r_m, v_m_s);
            a.drag = cannonball_drag_acceleration_m_s2(rho, &v_rel, cd_a_m);
        }
        if let Some(cr_a_m) = self.srp {
            let nu = shadow_fraction(r_m, &r_sun);
            if nu > 0.0 {
                a.srp = cannonball_srp_acceleration_m_s2(r_m, &r_sun, cr_a_m, nu);
            }
        }
        Ok(a)
    }

    /// `d/dt [r; v] = [v; a]` for the integrator (state in GCRF, m and m/s).
    pub fn derivative(&mut self, t_s: f64, y: &[f64; 6]) -> Result<[f64; 6], EnvError> {
        let r = Vector3::new(y[0], y[1], y[2]);
        let v = Vector3::new(y[3], y[4], y[5]);
        let a = self.accelerations(t_s, &r, &v)?.total();
        Ok([y[3], y[4], y[5], a.x, a.y, a.z])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::frames::parse_utc;
    use serde_json::json;

    fn model(forces: serde_json::Value) -> ForceModel {
        let e = parse_utc("epoch", "2015-01-22T08:00:00Z").unwrap();
        ForceModel::new(&ForceOptions::from_json(&forces).unwrap(), e).unwrap()
    }

    /// The cached rotation against the full IAU 2006/2000B matrix at every call: the
    /// 8×8 acceleration differs by < 1e-10 m/s² over a 600 s cache interval (pole
    /// precession ≈ 3e-12 rad/s × 600 s × |a_J2| ≈ 0.011 m/s² ≈ 2e-11 m/s²).
    #[test]
    fn frame_cache_costs_less_than_1e_10_m_s2() {
        let mut cached = model(json!({"degree": 8, "order": 8}));
        let mut exact = model(json!({"degree": 8, "order": 8})).with_frame_refresh_s(0.0);
        let r = Vector3::new(6.2e6, -2.1e6, 2.3e6);
        let v = Vector3::new(1e3, 3e3, 6.5e3);
        let mut worst: f64 = 0.0;
        for k in 0..=40 {
            let t = 15.0 * k as f64;
            let a = cached.accelerations(t, &r, &v).unwrap().harmonics;
            let b = exact.accelerations(t, &r, &v).unwrap().harmonics;
            worst = worst.max((a - b).norm());
        }
        assert!(worst < 1e-10 && worst > 0.0, "{worst:e}");
    }

    #[test]
    fn point_mass_is_central_and_below_surface_is_refused() {
        let mut m = model(json!({}));
        let r = Vector3::new(7e6, 0.0, 0.0);
        let a = m.accelerations(0.0, &r, &Vector3::zeros()).unwrap();
        assert_eq!(a.harmonics, Vector3::zeros());
        assert!((a.central.x + m.mu_m3_s2() / 49e12).abs() < 1e-15);
        let e = m
            .accelerations(0.0, &Vector3::new(6e6, 0.0, 0.0), &Vector3::zeros())
            .unwrap_err();
        assert!(
            matches!(
                e,
                EnvError::BelowSurface {
                    argument: "r_m",
                    ..
                }
            ),
            "{e}"
        );
    }

    /// Drag opposes the velocity relative to the co-rotating air; SRP points away from
    /// the Sun in sunlight; both vanish when not requested.
    #[test]
    fn drag_and_srp_have_the_right_directions() {
        let mut m = model(
            json!({"drag": {"cd_a_over_m": 0.11}, "srp": {"cr_a_over_m": 0.06},
            "sun": true}),
        );
        let e = m.epoch();
        let sun = crate::env::ephemeris::sun_position_gcrf_m(e);
        // On the sunward side at 600 km.
        let r = sun.normalize() * 6_978_137.0;
        let v = Vector3::z() * 7_560.0;
        let a = m.accelerations(0.0, &r, &v).unwrap();
        let v_rel = atmosphere_relative_velocity(&r, &v);
        assert!(a.drag.normalize().dot(&v_rel.normalize()) < -0.999_999);
        assert!(a.srp.normalize().dot(&(r - sun).normalize()) > 0.999_999);
        // P0 (AU/d)² Cr A/m ≈ 4.56e-6 · 0.06.
        assert!(
            (a.srp.norm() / (4.56e-6 * 0.06) - 1.0).abs() < 0.05,
            "{}",
            a.srp.norm()
        );
        // Behind the Earth: no SRP.
        let a = m.accelerations(0.0, &(-r), &v).unwrap();
        assert_eq!(a.srp, Vector3::zeros());
    }

    #[test]
    fn constants_override_and_j2_only() {
        let e = parse_utc("epoch", "2015-01-22T08:00:00Z").unwrap();
        let mut o = ForceOptions::from_json(&json!({"degree": 2, "order": 0})).unwrap();
        o.constants = super::super::options::ConstantsOverride::from_json(
            &json!({"mu": 3.986004418e14, "re": 6378137.0, "j2": 1.08262668e-3}),
        )
        .unwrap();
        let m = ForceModel::new(&o, e).unwrap();
        assert_eq!(m.mu_m3_s2(), 3.986004418e14);
        assert_eq!(m.re_m(), 6378137.0);
        assert!((m.j2() - 1.08262668e-3).abs() < 1e-18);
        o.degree = 0;
        assert!(
            ForceModel::new(&o, e)
                .unwrap_err()
                .to_string()
                .contains("constants.j2")
        );
    }
}
