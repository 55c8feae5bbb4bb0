//! The composed attitude-loop environment (`sim::env::AttitudeEnvironment`): closed-form
//! bounds and identities on its outputs, agreement with the area models it composes, and
//! named errors on bad input. The area models themselves are validated against their public
//! references in `env_<area>.rs`.
use hifitime::Epoch;
use nalgebra::{Matrix3, Rotation3, Vector3};
use sim::env::atmosphere::SpaceWeather;
use sim::env::ephemeris::sun_position_gcrf_m;
use sim::env::frames::{EarthOrientation, parse_utc};
use sim::env::geomag::igrf14_gcrf_t;
use sim::env::gravity::GravityModel;
use sim::env::surface::PlateModel;
use sim::env::{AttitudeEnvironment, EnvError};

const MU: f64 = 3.986_004_415e14;
const RE: f64 = 6_378_136.3;
const J2: f64 = 1.082_626_7e-3;

fn epoch() -> Epoch {
    parse_utc("epoch", "2015-01-22T08:00:00Z").unwrap()
}

fn env() -> AttitudeEnvironment {
    AttitudeEnvironment::new(
        epoch(),
        GravityModel::egm96(20, 20).unwrap(),
        PlateModel::eo_default(),
        SpaceWeather::default(),
        EarthOrientation::default(),
        Vector3::zeros(),
    )
    .unwrap()
}

/// A 600 km circular orbit at i = 97.8° (SPEC §8) at time t.
fn state(t_s: f64) -> (Vector3<f64>, Vector3<f64>) {
    let r = RE + 600e3;
    let n = (MU / (r * r * r)).sqrt();
    let (i, u) = (97.8_f64.to_radians(), n * t_s);
    let p = Vector3::new(u.cos(), u.sin() * i.cos(), u.sin() * i.sin());
    let q = Vector3::new(-u.sin(), u.cos() * i.cos(), u.cos() * i.sin());
    (p * r, q * (r * n))
}

fn attitude(t_s: f64) -> Matrix3<f64> {
    *Rotation3::from_euler_angles(0.3 + 1e-3 * t_s, -0.2, 1.1).matrix()
}

#[test]
fn outputs_obey_closed_form_bounds_and_identities() {
    let mut e = env();
    for k in 0..400 {
        let t = 15.0 * k as f64;
        let (r, v) = state(t);
        let c = attitude(t);
        let s = e.evaluate(t, &r, &v, &c).unwrap();
        // Gravity: within the J2 band of the point mass, |g − μ/r²| ≤ 1.5 J2 (Re/r)² μ/r² · 3
        // (the zonal term's largest factor is 3 at the poles) plus higher terms (< 1e-5).
        let rn = r.norm();
        let g0 = MU / (rn * rn);
        let band = 4.5 * J2 * (RE / rn).powi(2) * g0 + 1e-5 * g0;
        assert!((s.gravity_gcrf_m_s2.norm() - g0).abs() <= band, "t {t}");
        assert!(s.gravity_gcrf_m_s2.dot(&r) < 0.0);
        // Rotations keep lengths.
        assert!((s.b_body_t.norm() - s.b_gcrf_t.norm()).abs() <= 1e-12 * s.b_gcrf_t.norm());
        let mmt = s.gcrf_to_itrf * s.gcrf_to_itrf.transpose();
        assert!((mmt - Matrix3::identity()).norm() < 1e-14);
        // The field at 600 km: between 15 000 and 60 000 nT everywhere on Earth.
        assert!(
            (1.5e-5..6e-5).contains(&s.b_gcrf_t.norm()),
            "{}",
            s.b_gcrf_t.norm()
        );
        // Density at 600 km with F10.7 = 150: 1e-14 … 1e-11 kg/m³.
        assert!((1e-14..1e-11).contains(&s.rho_kg_m3), "{}", s.rho_kg_m3);
        // Flat-plate drag is along −v_rel on every plate, so the sum is too.
        let w = Vector3::new(0.0, 0.0, sim::env::frames::OMEGA_EARTH_RAD_S);
        let v_rel_body = c * (v - w.cross(&r));
        let f = s.drag.force_body_n;
        assert!(f.norm() > 0.0);
        assert!(f.normalize().dot(&v_rel_body.normalize()) < -1.0 + 1e-12);
        // SRP never pulls towards the Sun; in umbra it vanishes.
        let sun_body = c * (s.sun_gcrf_m - r);
        assert!(s.srp.force_body_n.dot(&sun_body) <= 0.0);
        assert!((0.0..=1.0).contains(&s.shadow_fraction));
        if s.shadow_fraction == 0.0 {
            assert_eq!(s.srp.force_body_n, Vector3::zeros());
        }
        // Third bodies on a LEO satellite: tidal order 2 μ r / d³ (Moon ≤ 1.5e-6, Sun ≤ 7e-7).
        assert!(s.third_body_gcrf_m_s2.norm() < 2.5e-6);
    }
}

#[test]
fn agrees_with_the_area_models_it_composes() {
    let mut e = env();
    for k in 0..50 {
        let t = 97.0 * k as f64;
        let (r, v) = state(t);
        let s = e.evaluate(t, &r, &v, &attitude(t)).unwrap();
        let at = epoch() + hifitime::Duration::from_seconds(t);
        let sun = sun_position_gcrf_m(at);
        assert!(
            (s.sun_gcrf_m - sun).norm() < 1.0,
            "Sun nodes {}",
            (s.sun_gcrf_m - sun).norm()
        );
        let b = igrf14_gcrf_t(at, &r, &EarthOrientation::default()).unwrap();
        assert!((s.b_gcrf_t - b).norm() <= 1e-12 * b.norm());
    }
}

#[test]
fn bad_input_is_a_named_error() {
    let mut e = env();
    let (r, v) = state(0.0);
    let c = attitude(0.0);
    let low = r.normalize() * (RE - 5e3);
    assert!(matches!(
        e.evaluate(0.0, &low, &v, &c),
        Err(EnvError::BelowSurface { .. })
    ));
    let nan = Vector3::new(f64::NAN, 0.0, 0.0);
    let err = e.evaluate(0.0, &nan, &v, &c).unwrap_err();
    assert!(err.to_string().contains("r_gcrf_m"), "{err}");
    let err = e.evaluate(f64::INFINITY, &r, &v, &c).unwrap_err();
    assert!(err.to_string().contains("t_s"), "{err}");
    let high = r.normalize() * (RE + 2.0e6);
    let err = e.evaluate(0.0, &high, &v, &c).unwrap_err();
    assert!(err.to_string().contains("alt_m"), "{err}");
    let bad_sw = SpaceWeather {
        f107: 10.0,
        ..SpaceWeather::default()
    };
    let err = AttitudeEnvironment::new(
        epoch(),
        GravityModel::egm96(8, 8).unwrap(),
        PlateModel::eo_default(),
        bad_sw,
        EarthOrientation::default(),
        Vector3::zeros(),
    )
    .unwrap_err();
    assert!(err.to_string().contains("f107"), "{err}");
}

#[test]
fn held_density_error_over_one_second() {
    // Per-call NRLMSISE-00 against the density held for 1 s, along the SPEC §8 orbit at 0.25 s.
    let mut every = env();
    let mut held = env().with_density_refresh_s(1.0).unwrap();
    let mut worst: f64 = 0.0;
    for k in 0..24_000 {
        let t = 0.25 * k as f64;
        let (r, v) = state(t);
        let c = attitude(t);
        let a = every.evaluate(t, &r, &v, &c).unwrap().rho_kg_m3;
        let b = held.evaluate(t, &r, &v, &c).unwrap().rho_kg_m3;
        worst = worst.max((b - a).abs() / a);
    }
    println!("held 1 s: worst relative density error {worst:.3e} over one orbit");
    assert!(worst > 0.0 && worst <= 2e-3, "{worst}");
    assert!(env().with_density_refresh_s(-1.0).is_err());
    assert!(env().with_density_refresh_s(f64::NAN).is_err());
}
