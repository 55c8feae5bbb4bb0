//! Atmosphere benches (issue 5, *Performance*: the attitude loop's environment evaluation
//! ≤ 5 µs in total): one NRLMSISE-00 evaluation (total mass density, 600 km, daily Ap) and
//! one exponential-model density.
use criterion::Criterion;
use sim::env::atmosphere::{ExponentialAtmosphere, SpaceWeather, nrlmsise00_density_kg_m3};
use sim::env::frames::parse_utc;
use std::hint::black_box;

/// This area's benches.
pub fn bench(c: &mut Criterion) {
    let epoch = parse_utc("epoch", "2015-01-22T08:00:00Z").expect("a valid UTC date");
    let sw = SpaceWeather::default();
    c.bench_function("atmosphere/nrlmsise00_density_600km", |b| {
        b.iter(|| {
            nrlmsise00_density_kg_m3(
                black_box(epoch),
                black_box(0.7),
                black_box(1.57),
                black_box(600e3),
                black_box(&sw),
            )
        })
    });
    c.bench_function("atmosphere/exponential_density_600km", |b| {
        b.iter(|| ExponentialAtmosphere::density_kg_m3(black_box(600e3)))
    });
}
