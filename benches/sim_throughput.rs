//! Simulator real-time factor on the default EO scenario (300 s simulated), with and
//! without MCAP logging. Real-time factor = 300 s / (time per iteration).
use criterion::{Criterion, criterion_group, criterion_main};
use sim::scenario::{DEFAULT_SCENARIO_TOML, RunOptions, parse_toml, run};

fn bench_rtf(c: &mut Criterion) {
    let mut sc = parse_toml(DEFAULT_SCENARIO_TOML, "default").unwrap();
    sc.simulation.duration_s = 300.0;
    sc.metrics.settle_after_s = 200.0;
    bench_log_variants(c, "eo_attitude_hold_300s", &sc, "gnc-bench-rtf", 20);
}

/// One benchmark group running `sc` without a log and with its MCAP log.
fn bench_log_variants(
    c: &mut Criterion,
    group: &str,
    sc: &sim::scenario::Scenario,
    tmp: &str,
    samples: usize,
) {
    let dir = std::env::temp_dir().join(tmp);
    let mut g = c.benchmark_group(group);
    g.sample_size(samples);
    g.bench_function("no_log", |b| {
        b.iter(|| run(sc, RunOptions::default()).unwrap().summary.sim_time_s)
    });
    g.bench_function("mcap_log", |b| {
        b.iter(|| {
            run(
                sc,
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
    bench_log_variants(c, "bench_attitude_cmg_5800s", &sc, "gnc-bench-peer", 10);
}

/// The clarabel reference allocator (issue 4 goal: ≤ 60 µs per solve) on the EO layout:
/// one `allocate` = 2–3 conic solves (impulse error, then propellant).
fn bench_optimal_allocation(c: &mut Criterion) {
    use gnc_core::Vec3;
    use gnc_core::thrusters::ThrusterLayout;
    use sim::analysis::optimal_allocation::OptimalAllocator;
    let layout = ThrusterLayout::eo_default().unwrap();
    let mut opt = OptimalAllocator::new(
        &layout.d_matrix(),
        layout.thrust_n(),
        layout.rho_m(),
        32.0,
        [false; 8],
    )
    .unwrap();
    let force = Vec3::new(1.2, 0.3, -0.2);
    let torque = Vec3::new(0.01, -0.02, 0.005);
    c.bench_function("optimal_allocation_clarabel_eo", |b| {
        b.iter(|| opt.allocate(&force, &torque).unwrap().propellant_time_s)
    });
}

criterion_group!(benches, bench_rtf, bench_peer, bench_optimal_allocation);
criterion_main!(benches);
