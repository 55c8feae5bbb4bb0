//! One evaluation of the whole environment for the attitude loop (SPEC §7; issue 5 "one
//! full environment evaluation for the attitude loop"): everything the attitude dynamics
//! and sensors need at one instant, from one truth state.
//!
//! At `epoch + t_s`, from the GCRF position/velocity and the attitude `C_bi` (GCRF → body):
//! - `M = gcrf_to_itrf` (IAU 2006/2000B, [`crate::env::frames`]);
//! - gravity `Mᵀ g(M r)` from the spherical harmonics ([`crate::env::gravity`]);
//! - Sun and Moon positions from hourly nodes with cubic interpolation
//!   ([`crate::env::orbit::ephemeris_cache`], < 1 m from the series) and their third-body
//!   accelerations (Battin);
//! - the conical shadow fraction; NRLMSISE-00 density at the geodetic point of `M r`
//!   (optionally held over a short refresh interval, [`AttitudeEnvironment::with_density_refresh_s`]);
//! - IGRF-14 `B` in GCRF and body axes (`Mᵀ B(M r)`, `C_bi Mᵀ B`);
//! - flat-plate drag (co-rotating atmosphere) and SRP force and torque in body axes about
//!   the centre of mass, the Sun-tracking panels turned to the Sun.
//!
//! Every component is the validated model of its own area; this type only composes them
//! and keeps the caches (ephemeris nodes, the frames' nutation nodes) warm for a forward
//! moving loop.
use crate::env::atmosphere::{SpaceWeather, nrlmsise00_density_kg_m3};
use crate::env::ephemeris::{MU_MOON_M3_S2, MU_SUN_M3_S2, third_body_acceleration_m_s2};
use crate::env::error::{EnvError, require_finite};
use crate::env::frames::{EarthOrientation, gcrf_to_itrf, geodetic_from_itrf};
use crate::env::geomag::igrf14_itrf_t;
use crate::env::gravity::GravityModel;
use crate::env::orbit::ephemeris_cache::EphemerisCache;
use crate::env::surface::{
    ForceTorque, PlateModel, atmosphere_relative_velocity, drag_force_torque_body, shadow_fraction,
    srp_force_torque_body,
};
use hifitime::{Duration, Epoch};
use nalgebra::{Matrix3, Vector3};

/// The environment at one instant (SI; frames in the names).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnvironmentSample {
    /// GCRF → ITRF rotation at the instant.
    pub gcrf_to_itrf: Matrix3<f64>,
    /// Earth gravity acceleration (GCRF, m/s²).
    pub gravity_gcrf_m_s2: Vector3<f64>,
    /// Sun and Moon third-body accelerations together (GCRF, m/s²).
    pub third_body_gcrf_m_s2: Vector3<f64>,
    /// Geocentric Sun position (GCRF, m).
    pub sun_gcrf_m: Vector3<f64>,
    /// Geocentric Moon position (GCRF, m).
    pub moon_gcrf_m: Vector3<f64>,
    /// Fraction of the solar disc seen (1 sunlit, 0 umbra).
    pub shadow_fraction: f64,
    /// Total mass density (NRLMSISE-00, kg/m³).
    pub rho_kg_m3: f64,
    /// Geomagnetic field (IGRF-14, GCRF axes, T).
    pub b_gcrf_t: Vector3<f64>,
    /// Geomagnetic field in body axes (T).
    pub b_body_t: Vector3<f64>,
    /// Drag force and torque (body axes, N and N·m about the centre of mass).
    pub drag: ForceTorque,
    /// Solar-radiation-pressure force and torque (body axes).
    pub srp: ForceTorque,
}

/// The composed environment with its caches.
#[derive(Debug, Clone)]
pub struct AttitudeEnvironment {
    epoch: Epoch,
    gravity: GravityModel,
    plates: PlateModel,
    space_weather: SpaceWeather,
    eop: EarthOrientation,
    com_body_m: Vector3<f64>,
    ephemeris: EphemerisCache,
    density_refresh_s: f64,
    density_held: Option<(f64, f64)>,
}

impl AttitudeEnvironment {
    /// Composes the models; `t_s` of [`Self::evaluate`] counts from `epoch` (UTC).
    /// Refuses invalid space weather, Earth orientation or a non-finite centre of mass.
    pub fn new(
        epoch: Epoch,
        gravity: GravityModel,
        plates: PlateModel,
        space_weather: SpaceWeather,
        eop: EarthOrientation,
        com_body_m: Vector3<f64>,
    ) -> Result<Self, EnvError> {
        space_weather.validate()?;
        eop.validate()?;
        for x in com_body_m.iter() {
            require_finite("com_body_m", *x)?;
        }
        Ok(Self {
            epoch,
            gravity,
            plates,
            space_weather,
            eop,
            com_body_m,
            ephemeris: EphemerisCache::new(epoch),
            density_refresh_s: 0.0,
            density_held: None,
        })
    }

    /// Holds the NRLMSISE-00 density for `refresh_s` seconds of simulated time (0, the
    /// default, evaluates it at every call). The density changes on the orbit's time scale
    /// (minutes), while NRLMSISE-00 is the costliest model (≈ 2.7 µs); holding it over 1 s
    /// costs 0.13 % of the density at most at 600 km (test `held_density_error_over_one_second`).
    /// Refuses a negative or non-finite interval, or one above 60 s.
    pub fn with_density_refresh_s(mut self, refresh_s: f64) -> Result<Self, EnvError> {
        crate::env::error::require_in_range("density_refresh_s", refresh_s, 0.0, 60.0, "s")?;
        self.density_refresh_s = refresh_s;
        Ok(self)
    }

    /// The environment at `epoch + t_s` for the truth state `r_gcrf_m`, `v_gcrf_m_s` and the
    /// attitude `c_body_gcrf` (maps GCRF components to body components). Errors name the
    /// argument: a non-finite input, a position below the surface or above NRLMSISE-00's
    /// 1000 km, a date outside IGRF-14's 1900–2030.
    pub fn evaluate(
        &mut self,
        t_s: f64,
        r_gcrf_m: &Vector3<f64>,
        v_gcrf_m_s: &Vector3<f64>,
        c_body_gcrf: &Matrix3<f64>,
    ) -> Result<EnvironmentSample, EnvError> {
        require_finite("t_s", t_s)?;
        for (name, v) in [("r_gcrf_m", r_gcrf_m), ("v_gcrf_m_s", v_gcrf_m_s)] {
            for x in v.iter() {
                require_finite(name, *x)?;
            }
        }
        for x in c_body_gcrf.iter() {
            require_finite("c_body_gcrf", *x)?;
        }
        let epoch = self.epoch + Duration::from_seconds(t_s);
        let m = gcrf_to_itrf(epoch, &self.eop);
        let r_itrf_m = m * r_gcrf_m;
        let geodetic = geodetic_from_itrf(&r_itrf_m);
        let rho_kg_m3 = match self.density_held {
            Some((t_held, rho)) if t_s >= t_held && t_s - t_held < self.density_refresh_s => rho,
            _ => {
                let rho = nrlmsise00_density_kg_m3(
                    epoch,
                    geodetic.lat_rad,
                    geodetic.lon_rad,
                    geodetic.alt_m,
                    &self.space_weather,
                )?;
                self.density_held = Some((t_s, rho));
                rho
            }
        };
        let b_gcrf_t = m.transpose() * igrf14_itrf_t(epoch, &r_itrf_m)?;
        let gravity_gcrf_m_s2 = m.transpose() * self.gravity.acceleration_itrf_m_s2(&r_itrf_m);
        let sun_gcrf_m = self.ephemeris.sun_gcrf_m(t_s);
        let moon_gcrf_m = self.ephemeris.moon_gcrf_m(t_s);
        let third_body_gcrf_m_s2 =
            third_body_acceleration_m_s2(r_gcrf_m, &sun_gcrf_m, MU_SUN_M3_S2)
                + third_body_acceleration_m_s2(r_gcrf_m, &moon_gcrf_m, MU_MOON_M3_S2);
        let shadow = shadow_fraction(r_gcrf_m, &sun_gcrf_m);
        let sun_from_sat_body_m = c_body_gcrf * (sun_gcrf_m - r_gcrf_m);
        let sun_dir_body = sun_from_sat_body_m.normalize();
        let v_rel_body_m_s = c_body_gcrf * atmosphere_relative_velocity(r_gcrf_m, v_gcrf_m_s);
        let drag = drag_force_torque_body(
            &self.plates,
            &v_rel_body_m_s,
            rho_kg_m3,
            &sun_dir_body,
            &self.com_body_m,
        )?;
        let srp =
            srp_force_torque_body(&self.plates, &sun_from_sat_body_m, shadow, &self.com_body_m)?;
        Ok(EnvironmentSample {
            gcrf_to_itrf: m,
            gravity_gcrf_m_s2,
            third_body_gcrf_m_s2,
            sun_gcrf_m,
            moon_gcrf_m,
            shadow_fraction: shadow,
            rho_kg_m3,
            b_gcrf_t,
            b_body_t: c_body_gcrf * b_gcrf_t,
            drag,
            srp,
        })
    }
}
