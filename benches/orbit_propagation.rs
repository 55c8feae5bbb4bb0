//! 10-day propagation of the SSO of SPEC §8 with EGM96 8×8 + Sun + Moon + NRLMSISE-00 drag
//! (C_d A/m = 0.11 m²/kg) + SRP (C_r A/m = 0.06 m²/kg), side by side with satkit 0.24.1
//! (`tools/reference/orbit_satkit_bench.py` times satkit on the same orbit).
//!
//! "Same accuracy": satkit at its default 1e-8 tolerances is 137 m off its own 1e-13 run
//! after 10 days (same force switches); the bench runs DOP853 at `rtol = 1e-9`,
//! `atol = 1e-3`, whose 10-day error against our `rtol = 1e-13` run is printed once before
//! timing (and must be at least as small; `rtol = 1e-10` is printed too).
use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;
use sim::env::frames::parse_utc;
use sim::env::orbit::{Dop853Options, ForceModel, ForceOptions, propagate};
use std::hint::black_box;

const TEN_DAYS_S: f64 = 10.0 * 86_400.0;

fn sso() -> (Vector3<f64>, Vector3<f64>) {
    let (gm, r): (f64, f64) = (3.986_004_415e14, 6_378_137.0 + 600e3);
    let (inc, raan) = (97.8f64.to_radians(), 331.36f64.to_radians());
    let v = (gm / r).sqrt();
    let p = Vector3::new(raan.cos(), raan.sin(), 0.0);
    let q = Vector3::new(-raan.sin() * inc.cos(), raan.cos() * inc.cos(), inc.sin());
    (p * r, q * v)
}

fn options(rtol: f64, atol: f64) -> ForceOptions {
    let mut o = ForceOptions::from_json(&serde_json::json!({
        "degree": 8, "order": 8, "sun": true, "moon": true,
        "drag": {"cd_a_over_m": 0.11}, "srp": {"cr_a_over_m": 0.06},
        "space_weather": {"f107": 150, "f107a": 150, "ap": 4},
    }))
    .expect("options");
    o.integrator = Dop853Options {
        rtol,
        atol,
        ..Dop853Options::default()
    };
    o
}

/// End state after 10 days (one output row at the end).
fn run(opts: &ForceOptions) -> ([f64; 6], u64) {
    let epoch = parse_utc("epoch", "2015-01-22T08:00:00Z").expect("epoch");
    let (r0, v0) = sso();
    let mut model = ForceModel::new(opts, epoch).expect("model");
    let out = propagate(
        &mut model,
        &r0,
        &v0,
        TEN_DAYS_S,
        TEN_DAYS_S,
        &mut [],
        opts.integrator,
    )
    .expect("propagation");
    (out.states[out.states.len() - 1], out.stats.evaluations)
}

fn bench(c: &mut Criterion) {
    let bench_opts = options(1e-9, 1e-3);
    let (tight, _) = run(&options(1e-13, 1e-7));
    for (rtol, atol) in [(1e-9, 1e-3), (1e-10, 1e-4)] {
        let (y, evals) = run(&options(rtol, atol));
        let d2 = (0..3).map(|i| (y[i] - tight[i]).powi(2)).sum::<f64>();
        println!(
            "orbit 10-day SSO (rtol {rtol:e}): {evals} evaluations, |dr| vs rtol 1e-13 = {:.3} m \
             (satkit 1e-8: 137 m)",
            d2.sqrt()
        );
    }
    let mut g = c.benchmark_group("orbit");
    g.sample_size(10);
    g.bench_function("sso_10_days_8x8_sun_moon_drag_srp", |b| {
        b.iter(|| black_box(run(black_box(&bench_opts))))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
