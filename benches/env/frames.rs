//! Earth orientation and geodetic conversions (`sim::env::frames`, SPEC §1/§7): one
//! GCRF→ITRF matrix (IAU 2006/2000B, equinox based, with and without EOP), its parts
//! (NPB, GAST), one geodetic ↔ ITRF conversion each way, and UTC parsing.
use std::hint::black_box;

use criterion::Criterion;
use nalgebra::Vector3;
use sim::env::frames::{
    EarthOrientation, Geodetic, gast_rad, gcrf_to_itrf, geodetic_from_itrf, itrf_from_geodetic,
    parse_utc, precession_nutation_matrix,
};

/// This area's benches.
pub fn bench(c: &mut Criterion) {
    let epoch = parse_utc("utc", "2015-01-22T08:00:00Z").expect("epoch");
    let eop = EarthOrientation::new(0.3, 1e-6, 2e-6).expect("eop");
    let zero = EarthOrientation::default();
    let mut group = c.benchmark_group("frames");
    group.bench_function("gcrf_to_itrf", |b| {
        b.iter(|| gcrf_to_itrf(black_box(epoch), black_box(&eop)))
    });
    group.bench_function("gcrf_to_itrf_zero_eop", |b| {
        b.iter(|| gcrf_to_itrf(black_box(epoch), black_box(&zero)))
    });
    group.bench_function("precession_nutation_matrix", |b| {
        b.iter(|| precession_nutation_matrix(black_box(epoch)))
    });
    group.bench_function("gast", |b| {
        b.iter(|| gast_rad(black_box(epoch), black_box(&eop)))
    });
    let g = Geodetic {
        lat_rad: 0.7,
        lon_rad: -1.2,
        alt_m: 600e3,
    };
    let r = itrf_from_geodetic(&g);
    group.bench_function("itrf_from_geodetic", |b| {
        b.iter(|| itrf_from_geodetic(black_box(&g)))
    });
    group.bench_function("geodetic_from_itrf", |b| {
        b.iter(|| geodetic_from_itrf(black_box(&r)))
    });
    let deep = Vector3::new(1e3, -2e3, 5e2);
    group.bench_function("geodetic_from_itrf_interior", |b| {
        b.iter(|| geodetic_from_itrf(black_box(&deep)))
    });
    group.bench_function("parse_utc", |b| {
        b.iter(|| parse_utc("utc", black_box("2015-01-22T08:00:00.125Z")))
    });
    group.finish();
}
