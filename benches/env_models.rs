//! Criterion benches of the environment models (issue 5): one evaluation of each model,
//! and the full environment evaluation the attitude loop would make. Each area owns one
//! file under `benches/env/`.
use criterion::{Criterion, criterion_group, criterion_main};

#[path = "env/atmosphere.rs"]
mod atmosphere;
#[path = "env/ephemeris.rs"]
mod ephemeris;
#[path = "env/frames.rs"]
mod frames;
#[path = "env/full.rs"]
mod full;
#[path = "env/geomag.rs"]
mod geomag;
#[path = "env/gravity.rs"]
mod gravity;
#[path = "env/surface.rs"]
mod surface;

fn all(c: &mut Criterion) {
    frames::bench(c);
    gravity::bench(c);
    ephemeris::bench(c);
    atmosphere::bench(c);
    surface::bench(c);
    geomag::bench(c);
    full::bench(c);
}

criterion_group!(benches, all);
criterion_main!(benches);
