//! One evaluation of the spherical-harmonic gravity (`sim::env::gravity`, SPEC §7) at
//! 8×8, 20×20 and 36×36 (EGM96), plus J2-only and point mass, at a 600 km SSO position.
use std::hint::black_box;

use criterion::Criterion;
use nalgebra::Vector3;
use sim::env::gravity::GravityModel;

/// This area's benches.
pub fn bench(c: &mut Criterion) {
    let r = Vector3::new(-2.1e6, 4.3e6, 5.0e6);
    let mut group = c.benchmark_group("gravity");
    for n in [8usize, 20, 36] {
        let g = GravityModel::egm96(n, n).expect("embedded EGM96");
        group.bench_function(format!("egm96_{n}x{n}"), |b| {
            b.iter(|| black_box(&g).acceleration_itrf_m_s2(black_box(&r)))
        });
    }
    let j2 = GravityModel::j2_only(3.986004415e14, 6378136.3, 1.0826266835531513e-3).expect("J2");
    group.bench_function("j2_only", |b| {
        b.iter(|| black_box(&j2).acceleration_itrf_m_s2(black_box(&r)))
    });
    group.finish();
}
