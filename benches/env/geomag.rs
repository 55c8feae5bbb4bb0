//! Geomagnetic-field benches (issue 5, *Performance*: the attitude loop's environment
//! evaluation ≤ 5 µs in total; geomag target ≤ 2 µs): one full degree-13 IGRF-14
//! evaluation in Earth-fixed axes at 600 km (time interpolation of the 195 coefficients,
//! Legendre recursion, synthesis), the geodetic NED variant, and the GCRF variant
//! (which adds the IAU 2006/2000B GCRF → ITRF rotation).
use criterion::Criterion;
use nalgebra::Vector3;
use sim::env::frames::{EarthOrientation, parse_utc};
use sim::env::geomag::{igrf14_gcrf_t, igrf14_itrf_t, igrf14_ned_nt};
use std::hint::black_box;

/// This area's benches.
pub fn bench(c: &mut Criterion) {
    let epoch = parse_utc("epoch", "2015-01-22T08:00:00Z").expect("a valid UTC date");
    let r_m = Vector3::new(3.1e6, -4.2e6, 4.6e6); // |r| ≈ 6.97e6 m (≈ 600 km altitude)
    let eop = EarthOrientation::default();
    c.bench_function("geomag/igrf14_itrf_t_degree13_600km", |b| {
        b.iter(|| igrf14_itrf_t(black_box(epoch), black_box(&r_m)))
    });
    c.bench_function("geomag/igrf14_ned_nt_degree13_600km", |b| {
        b.iter(|| {
            igrf14_ned_nt(
                black_box(epoch),
                black_box(0.7),
                black_box(1.57),
                black_box(600e3),
            )
        })
    });
    c.bench_function("geomag/igrf14_gcrf_t_degree13_600km", |b| {
        b.iter(|| igrf14_gcrf_t(black_box(epoch), black_box(&r_m), black_box(&eop)))
    });
}
