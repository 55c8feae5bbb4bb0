//! The full environment evaluation for the attitude loop (issue 5, *Performance*: ≤ 5 µs):
//! `sim::env::AttitudeEnvironment::evaluate` along a 600 km, 97.8° circular orbit stepped
//! forward by the control period 0.25 s (as the attitude loop calls it: the ephemeris and
//! nutation node caches stay warm), with EGM96 8×8 and 20×20 gravity, NRLMSISE-00, IGRF-14,
//! Sun, Moon, shadow, and EO plate drag and SRP; NRLMSISE-00 at every call (`every_0s`) or
//! held over 1 s (`every_1s`).
use criterion::Criterion;
use nalgebra::{Matrix3, Vector3};
use sim::env::AttitudeEnvironment;
use sim::env::atmosphere::SpaceWeather;
use sim::env::frames::{EarthOrientation, parse_utc};
use sim::env::gravity::GravityModel;
use sim::env::surface::PlateModel;
use std::hint::black_box;

fn orbit_state(t_s: f64) -> (Vector3<f64>, Vector3<f64>) {
    let r = 6_978_136.3_f64;
    let n = (3.986_004_415e14 / (r * r * r)).sqrt();
    let (i, u) = (97.8_f64.to_radians(), n * t_s);
    let p = Vector3::new(u.cos(), u.sin() * i.cos(), u.sin() * i.sin());
    let q = Vector3::new(-u.sin(), u.cos() * i.cos(), u.cos() * i.sin());
    (p * r, q * (r * n))
}

/// This area's benches.
pub fn bench(c: &mut Criterion) {
    let epoch = parse_utc("epoch", "2015-01-22T08:00:00Z").expect("a valid UTC date");
    for (degree, density_refresh_s) in [(8usize, 0.0), (20, 0.0), (8, 1.0), (20, 1.0)] {
        let mut env = AttitudeEnvironment::new(
            epoch,
            GravityModel::egm96(degree, degree).expect("degree within 36"),
            PlateModel::eo_default(),
            SpaceWeather::default(),
            EarthOrientation::default(),
            Vector3::zeros(),
        )
        .and_then(|e| e.with_density_refresh_s(density_refresh_s))
        .expect("valid defaults");
        let attitude = Matrix3::identity();
        let mut t_s = 0.0;
        c.bench_function(
            &format!("full/attitude_environment_egm96_{degree}x{degree}_density_every_{density_refresh_s}s"),
            |b| {
                b.iter(|| {
                    t_s += 0.25;
                    let (r, v) = orbit_state(t_s);
                    env.evaluate(black_box(t_s), &r, &v, black_box(&attitude))
                })
            },
        );
    }
}
