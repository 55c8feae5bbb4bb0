//! Sun and Moon ephemerides (`sim::env::ephemeris`): one evaluation each, both together
//! (what the attitude loop needs per step), and the third-body acceleration.
use criterion::Criterion;
use nalgebra::Vector3;
use sim::env::ephemeris::{
    MU_SUN_M3_S2, moon_position_gcrf_m, sun_position_gcrf_m, third_body_acceleration_m_s2,
};
use sim::env::frames::parse_utc;
use std::hint::black_box;

/// This area's benches.
pub fn bench(c: &mut Criterion) {
    let epoch = parse_utc("epoch", "2015-01-22T08:00:00Z").expect("valid date");
    // Warm the embedded tables (parsed once) outside the timing.
    let _ = (sun_position_gcrf_m(epoch), moon_position_gcrf_m(epoch));
    let mut g = c.benchmark_group("ephemeris");
    g.bench_function("sun_position_gcrf_m", |b| {
        b.iter(|| sun_position_gcrf_m(black_box(epoch)))
    });
    g.bench_function("moon_position_gcrf_m", |b| {
        b.iter(|| moon_position_gcrf_m(black_box(epoch)))
    });
    g.bench_function("sun_and_moon", |b| {
        b.iter(|| {
            let e = black_box(epoch);
            (sun_position_gcrf_m(e), moon_position_gcrf_m(e))
        })
    });
    let r_sat = Vector3::new(6_978_137.0, 0.0, 0.0);
    let r_sun = sun_position_gcrf_m(epoch);
    g.bench_function("third_body_acceleration_m_s2", |b| {
        b.iter(|| third_body_acceleration_m_s2(black_box(&r_sat), black_box(&r_sun), MU_SUN_M3_S2))
    });
    g.finish();
}
