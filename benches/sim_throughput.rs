//! Simulator real-time factor on the default EO scenario (300 s simulated), with and
//! without MCAP logging. Real-time factor = 300 s / (time per iteration).
use criterion::{Criterion, criterion_group, criterion_main};
use sim::scenario::{DEFAULT_SCENARIO_TOML, RunOptions, parse_toml, run};

fn bench_rtf(c: &mut Criterion) {
    let mut sc = parse_toml(DEFAULT_SCENARIO_TOML, "default").unwrap();
    sc.simulation.duration_s = 300.0;
    sc.metrics.settle_after_s = 200.0;
    let dir = std::env::temp_dir().join("gnc-bench-rtf");
    let mut g = c.benchmark_group("eo_attitude_hold_300s");
    g.sample_size(20);
    g.bench_function("no_log", |b| {
        b.iter(|| run(&sc, RunOptions::default()).unwrap().summary.sim_time_s)
    });
    g.bench_function("mcap_log", |b| {
        b.iter(|| {
            run(
                &sc,
                RunOptions {
                    out_dir: Some(dir.clone()),
                    ..Default::default()
                },
            )
            .unwrap()
            .summary
            .sim_time_s
        })
    });
    g.finish();
}

/// The peer benchmark of issue 3 (`scenarios/bench_attitude_cmg.toml`, 5800 s, CMGs, J2,
/// logging every 0.25 s). Real-time factor = 5800 s / (time per iteration).
fn bench_peer(c: &mut Criterion) {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/bench_attitude_cmg.toml");
    let sc = sim::scenario::load_file(&path).unwrap();
    let dir = std::env::temp_dir().join("gnc-bench-peer");
    let mut g = c.benchmark_group("bench_attitude_cmg_5800s");
    g.sample_size(10);
    g.bench_function("mcap_log", |b| {
        b.iter(|| {
            run(
                &sc,
                RunOptions {
                    out_dir: Some(dir.clone()),
                    ..Default::default()
                },
            )
            .unwrap()
            .summary
            .sim_time_s
        })
    });
    g.bench_function("no_log", |b| {
        b.iter(|| run(&sc, RunOptions::default()).unwrap().summary.sim_time_s)
    });
    g.finish();
}

criterion_group!(benches, bench_rtf, bench_peer);
criterion_main!(benches);
