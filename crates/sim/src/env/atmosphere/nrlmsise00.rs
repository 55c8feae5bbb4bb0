//! NRLMSISE-00 empirical atmosphere (Picone, Hedin, Drob & Aikin 2002, "NRLMSISE-00
//! empirical model of the atmosphere: statistical comparisons and scientific issues",
//! *J. Geophys. Res.* 107(A12), 1468, doi:10.1029/2002JA009430); SPEC §7, issue 5.
//!
//! The model is the `nrlmsise00` crate 0.2.0 (MIT, Connor Johnstone), a complete port of
//! Dominik Brodowski's public-domain C translation (`nrlmsise-00.c`, 2003–2013) of NRL's
//! Fortran: `gts7`, `gtd7`/`gtd7d`, every expansion, profile and coefficient table, whose
//! test suite holds it to the C code's output bit for bit (17 standard cases and a
//! 2880-point grid). It is pure Rust, allocation-free, reentrant (no static state, unlike
//! the C) and has no panicking path in the model. We take it with `default-features =
//! false` (no compiled-in 535 KB GFZ space-weather record: the drivers are our input) and
//! its `fast` feature: the same model with the phase-shifted cosines of the expansions by
//! the angle-sum identity and the constant powers by repeated squaring, ≤ 4·10⁻¹⁴
//! relative from the bit-exact path (the crate's own measurement over its 2880-case grid,
//! which its tests enforce at 10⁻¹³) and 2.2× faster here.
//!
//! This file adds what the model leaves to its caller:
//! - validation (altitude 0–1000 km, latitude ±90°, finite inputs, [`SpaceWeather`]
//!   ranges), each refusal naming the argument and range ([`EnvError`]);
//! - the epoch → (day of year, UT seconds of day) conversion, in UTC;
//! - the local apparent solar time the model expects, `lst = UT_s/3600 + λ_deg/15` h,
//!   with the longitude first reduced to [0°, 360°) (the convention of NRL's and pymsis's
//!   drivers; the model's own harmonics use rounded 2π/24 and 2π/360 constants, so the
//!   wrap changes densities by ~10⁻⁵ relative and is chosen to match the reference);
//! - SI units and the total mass density for drag (`gtd7d`: anomalous oxygen included).

use std::sync::LazyLock;

use hifitime::Epoch;
use nrlmsise00::{Input, MagneticActivity, Model};

use super::space_weather::SpaceWeather;
use crate::env::error::{EnvError, require_finite, require_in_range, require_not_below};

/// Highest altitude accepted, m. NRLMSISE-00 is fitted from the ground to the exobase
/// (its published test cases go to 1000 km); above it the drag of any spacecraft is
/// negligible (≲ 10⁻¹⁴ kg/m³) and a caller should switch drag off rather than extrapolate.
pub const NRLMSISE00_MAX_ALT_M: f64 = 1.0e6;

/// Everything one NRLMSISE-00 evaluation gives, in SI (the reference's `d[0..9]` and
/// `t[0..2]` with `meters(.true.)`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nrlmsise00Output {
    /// Total mass density for drag, kg/m³ (`gtd7d`: He, O, N₂, O₂, Ar, H, N and
    /// anomalous O).
    pub rho_kg_m3: f64,
    /// Helium number density, m⁻³.
    pub n_he_m3: f64,
    /// Atomic oxygen number density, m⁻³ (zero below 72.5 km).
    pub n_o_m3: f64,
    /// Molecular nitrogen number density, m⁻³.
    pub n_n2_m3: f64,
    /// Molecular oxygen number density, m⁻³.
    pub n_o2_m3: f64,
    /// Argon number density, m⁻³.
    pub n_ar_m3: f64,
    /// Atomic hydrogen number density, m⁻³ (zero below 72.5 km).
    pub n_h_m3: f64,
    /// Atomic nitrogen number density, m⁻³ (zero below 72.5 km).
    pub n_n_m3: f64,
    /// Anomalous (hot) oxygen number density, m⁻³.
    pub n_anomalous_o_m3: f64,
    /// Neutral temperature at the altitude, K.
    pub t_k: f64,
    /// Exospheric temperature, K (the global average below 120 km, as in the reference).
    pub t_exo_k: f64,
}

/// The model with every switch on (SI units), built once: the `fast` path precomputes the
/// phase terms of every coefficient table.
static MODEL: LazyLock<Model> = LazyLock::new(Model::new);

/// NRLMSISE-00 total mass density for drag, kg/m³, at geodetic (WGS84) latitude
/// `lat_rad`, longitude `lon_rad` (east; any finite value) and altitude `alt_m` above the
/// ellipsoid, at `epoch` (used in UTC: day of year and seconds of day), with the drivers
/// `sw`. See [`nrlmsise00`] for the ranges and conventions.
pub fn nrlmsise00_density_kg_m3(
    epoch: Epoch,
    lat_rad: f64,
    lon_rad: f64,
    alt_m: f64,
    sw: &SpaceWeather,
) -> Result<f64, EnvError> {
    nrlmsise00(epoch, lat_rad, lon_rad, alt_m, sw).map(|o| o.rho_kg_m3)
}

/// NRLMSISE-00 densities and temperatures (Picone et al. 2002) at a geodetic position and
/// a UTC epoch.
///
/// Refuses (naming the argument): `alt_m` < 0 ([`EnvError::BelowSurface`]) or above
/// [`NRLMSISE00_MAX_ALT_M`]; `lat_rad` outside [−π/2, π/2]; a non-finite `lon_rad`;
/// drivers outside their ranges ([`SpaceWeather::validate`]). The magnetic activity is the
/// daily-Ap mode (reference switch 9 = 1), all other switches on.
pub fn nrlmsise00(
    epoch: Epoch,
    lat_rad: f64,
    lon_rad: f64,
    alt_m: f64,
    sw: &SpaceWeather,
) -> Result<Nrlmsise00Output, EnvError> {
    require_not_below("alt_m", alt_m, 0.0)?;
    require_in_range("alt_m", alt_m, 0.0, NRLMSISE00_MAX_ALT_M, "m")?;
    let half_pi = std::f64::consts::FRAC_PI_2;
    require_in_range("lat_rad", lat_rad, -half_pi, half_pi, "rad")?;
    require_finite("lon_rad", lon_rad)?;
    sw.validate()?;

    let (day_of_year, ut_s) = day_of_year_and_ut_seconds(epoch);
    let lon_deg = lon_rad.to_degrees().rem_euclid(360.0);
    let input = Input {
        day_of_year,
        seconds_of_day: ut_s,
        altitude_km: alt_m * 1e-3,
        latitude_deg: lat_rad.to_degrees(),
        longitude_deg: lon_deg,
        local_solar_time_h: local_solar_time_h(ut_s, lon_deg),
        f107_average: sw.f107a,
        f107: sw.f107,
        magnetic: MagneticActivity::Daily { ap: sw.ap },
    };
    let out = MODEL.gtd7d::<f64>(&input);
    Ok(Nrlmsise00Output {
        rho_kg_m3: out.total_mass,
        n_he_m3: out.helium,
        n_o_m3: out.atomic_oxygen,
        n_n2_m3: out.molecular_nitrogen,
        n_o2_m3: out.molecular_oxygen,
        n_ar_m3: out.argon,
        n_h_m3: out.hydrogen,
        n_n_m3: out.atomic_nitrogen,
        n_anomalous_o_m3: out.anomalous_oxygen,
        t_k: out.temperature,
        t_exo_k: out.exospheric_temperature,
    })
}

/// Local apparent solar time as NRLMSISE-00 expects it (reference input notes: "STL =
/// SEC/3600 + GLONG/15"), hours; `lon_deg` east, here in [0, 360), so the result is in
/// [0, 48) h (the model's harmonics are periodic in it).
pub fn local_solar_time_h(ut_s: f64, lon_deg: f64) -> f64 {
    ut_s / 3600.0 + lon_deg / 15.0
}

/// The UTC day of year (1 = 1 January) and seconds since 00:00 UTC (86400+ inside a leap
/// second) of `epoch`: the model's `doy` and `sec`.
pub fn day_of_year_and_ut_seconds(epoch: Epoch) -> (i32, f64) {
    let (year, month, day, hour, minute, second, nanos) = epoch.to_gregorian_utc();
    const CUMULATIVE: [i32; 12] = [0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334];
    let leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    let month_index = usize::from(month.clamp(1, 12)) - 1;
    let doy = CUMULATIVE[month_index] + i32::from(day) + i32::from(leap && month > 2);
    let ut_s = f64::from(hour) * 3600.0
        + f64::from(minute) * 60.0
        + f64::from(second)
        + f64::from(nanos) * 1e-9;
    (doy, ut_s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn epoch(y: i32, mo: u8, d: u8, h: u8, mi: u8, s: u8) -> Epoch {
        Epoch::from_gregorian_utc(y, mo, d, h, mi, s, 0)
    }

    #[test]
    fn day_of_year_and_seconds() {
        assert_eq!(
            day_of_year_and_ut_seconds(epoch(2015, 1, 22, 8, 0, 0)),
            (22, 28800.0)
        );
        assert_eq!(
            day_of_year_and_ut_seconds(epoch(2020, 3, 1, 0, 0, 1)),
            (61, 1.0)
        );
        assert_eq!(
            day_of_year_and_ut_seconds(epoch(2019, 3, 1, 0, 0, 0)),
            (60, 0.0)
        );
        assert_eq!(
            day_of_year_and_ut_seconds(epoch(2000, 12, 31, 23, 59, 59)),
            (366, 86399.0)
        );
        assert_eq!(
            day_of_year_and_ut_seconds(epoch(2100, 12, 31, 0, 0, 0)).0,
            365
        );
    }

    /// The reference C code's standard test case 1 (nrlmsise-00_test.c output: doy 172,
    /// 29000 s, 400 km, 60° N, −70° E, lst 16 h, F10.7 = F10.7a = 150, Ap 4):
    /// ρ = 4.074714e-15 g/cm³ (gtd7), N₂ = 1.998211e7 cm⁻³, T = 1241.416 K,
    /// T∞ = 1250.540 K. The case's lst is inconsistent with its UT and longitude, which
    /// our wrapper always derives, so it is run through the crate directly: this checks
    /// the dependency and its SI units.
    #[test]
    fn reference_standard_case_through_the_crate() {
        let input = Input {
            day_of_year: 172,
            seconds_of_day: 29000.0,
            altitude_km: 400.0,
            latitude_deg: 60.0,
            longitude_deg: -70.0,
            local_solar_time_h: 16.0,
            f107_average: 150.0,
            f107: 150.0,
            magnetic: MagneticActivity::Daily { ap: 4.0 },
        };
        let out = MODEL.gtd7::<f64>(&input);
        // g/cm³ → kg/m³ is × 1000.
        assert!(
            (out.total_mass / 4.074714e-12 - 1.0).abs() < 1e-6,
            "{}",
            out.total_mass
        );
        assert!((out.molecular_nitrogen / 1.998211e13 - 1.0).abs() < 1e-6);
        assert!((out.temperature - 1241.416).abs() < 1e-3);
        assert!((out.exospheric_temperature - 1250.540).abs() < 1e-3);
    }

    #[test]
    fn refusals_name_the_argument() {
        let e = epoch(2015, 1, 22, 8, 0, 0);
        let sw = SpaceWeather::default();
        let msg = |r: Result<f64, EnvError>| r.unwrap_err().to_string();
        assert!(matches!(
            nrlmsise00_density_kg_m3(e, 0.0, 0.0, -1.0, &sw),
            Err(EnvError::BelowSurface {
                argument: "alt_m",
                ..
            })
        ));
        assert!(msg(nrlmsise00_density_kg_m3(e, 0.0, 0.0, 1.1e6, &sw)).contains("`alt_m`"));
        assert!(msg(nrlmsise00_density_kg_m3(e, 0.0, 0.0, f64::NAN, &sw)).contains("`alt_m`"));
        assert!(msg(nrlmsise00_density_kg_m3(e, 1.6, 0.0, 4e5, &sw)).contains("`lat_rad`"));
        assert!(
            msg(nrlmsise00_density_kg_m3(e, 0.0, f64::INFINITY, 4e5, &sw)).contains("`lon_rad`")
        );
        let bad = SpaceWeather { ap: 500.0, ..sw };
        assert!(msg(nrlmsise00_density_kg_m3(e, 0.0, 0.0, 4e5, &bad)).contains("`ap`"));
    }

    #[test]
    fn whole_domain_is_finite_positive_and_longitude_periodic() {
        let sw_hi = SpaceWeather {
            f107: 400.0,
            f107a: 400.0,
            ap: 400.0,
        };
        let sw_lo = SpaceWeather {
            f107: 50.0,
            f107a: 50.0,
            ap: 0.0,
        };
        let e = epoch(2003, 10, 29, 21, 0, 0);
        for sw in [sw_lo, SpaceWeather::default(), sw_hi] {
            for alt_km in [0.0, 32.5, 72.5, 100.0, 123.435, 300.0, 600.0, 1000.0] {
                for lat_deg in [-90.0, -45.0, 0.0, 89.9, 90.0_f64] {
                    let r = |lon: f64| {
                        nrlmsise00_density_kg_m3(e, lat_deg.to_radians(), lon, alt_km * 1e3, &sw)
                            .unwrap()
                    };
                    let rho = r(1.0);
                    assert!(
                        rho.is_finite() && rho > 0.0,
                        "{alt_km} km {lat_deg}°: {rho}"
                    );
                    let wrapped = r(1.0 - 2.0 * std::f64::consts::PI);
                    assert!((wrapped / rho - 1.0).abs() < 1e-12, "{rho} vs {wrapped}");
                }
            }
        }
    }
}
