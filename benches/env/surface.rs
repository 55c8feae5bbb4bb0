//! Surface forces (`sim::env::surface`, SPEC §7): the conical shadow fraction, and flat-plate
//! drag + SRP with torques on the EO model (6 bus faces + 2 Sun-tracking panels) — what the
//! attitude loop evaluates each step.
use std::hint::black_box;

use criterion::Criterion;
use nalgebra::Vector3;
use sim::env::surface::{
    PlateModel, drag_force_torque_body, shadow_fraction, shadow_function, srp_force_torque_body,
};

/// This area's benches.
pub fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("surface");
    // Sun at 2015-01-22T08:00 UTC; a sunlit point and one half-way through the penumbra
    // (ν ≈ 0.50, the overlap branch, the costliest) of the SPEC §8 orbit.
    let r_sun = Vector3::new(7.747_826_299e10, -1.148_679_044e11, -4.979_660_071e10);
    let lit = Vector3::new(-2.1e6, 4.3e6, 5.0e6);
    let pen = Vector3::new(-1_420_925.358, -289_367.517, 6_825_806.440);
    group.bench_function("shadow_fraction_lit", |b| {
        b.iter(|| shadow_fraction(black_box(&lit), black_box(&r_sun)))
    });
    group.bench_function("shadow_fraction_penumbra", |b| {
        b.iter(|| shadow_fraction(black_box(&pen), black_box(&r_sun)))
    });
    group.bench_function("shadow_function", |b| {
        b.iter(|| shadow_function(black_box(&lit), black_box(&r_sun)))
    });
    let m = PlateModel::eo_default();
    let v_rel = Vector3::new(7450.0, 120.0, -30.0);
    let sun_body = Vector3::new(0.4, 0.5, 0.77).normalize() * 1.47e11;
    let com = Vector3::new(0.02, -0.01, 0.05);
    group.bench_function("eo_plate_drag_and_srp", |b| {
        b.iter(|| {
            let d = drag_force_torque_body(
                black_box(&m),
                black_box(&v_rel),
                black_box(3.0e-13),
                black_box(&sun_body),
                black_box(&com),
            );
            let s = srp_force_torque_body(
                black_box(&m),
                black_box(&sun_body),
                black_box(1.0),
                black_box(&com),
            );
            (d, s)
        })
    });
    group.finish();
}
