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

/// The truth integrator of the peer benchmark, one RK4 step of 0.125 s: rigid body with
/// J = diag(1200, 1000, 800) kg·m², point mass + J2, gravity-gradient torque, the 2-SPE
/// cluster (25 N·m·s) with held gimbal rates, the gimbal trig chained from step to step as
/// the runner does (four right-hand sides a step).
fn bench_rk4_step(c: &mut Criterion) {
    use gnc_core::{Mat3, Quat, Vec3};
    use sim::dynamics::gimbal_trig::IncrementCache;
    use sim::dynamics::{Loads, RigidBody, RigidState, TrigChain, rk4_step_trig_in_place};
    use sim::env::{Gravity, J2_EGM96, MU_EARTH_M3_S2, R_EARTH_EQ_M};
    use sim::hardware::cmg_cluster::CmgHardware;
    let j = Mat3::from_diagonal(&Vec3::new(1200.0, 1000.0, 800.0));
    let body = RigidBody {
        mass_kg: 1000.0,
        inertia_kg_m2: j,
        inertia_inv: j.try_inverse().unwrap(),
        mu_m3_s2: MU_EARTH_M3_S2,
        gravity: Gravity::J2 {
            j2: J2_EGM96,
            re_m: R_EARTH_EQ_M,
        },
        gravity_gradient: true,
        cmg: Some(CmgHardware {
            cluster: gnc_core::cmg::Cluster2Spe::new(25.0, &Mat3::identity()).unwrap(),
            rate_limit_rad_s: 1.0,
            servo_lag_s: 0.0,
            failure: None,
        }),
    };
    let x0 = RigidState {
        r_eci_m: Vec3::new(6_978_137.0, 0.0, 0.0),
        v_eci_m_s: Vec3::new(0.0, -1_035.0, 7_481.0),
        q_body_eci: Quat::new(0.99, 0.05, -0.05, 0.1).normalize(),
        omega_body_rad_s: Vec3::new(1e-4, -1.1e-3, 2e-4),
        h_body_nms: Vec3::zeros(),
        beta_rad: [0.3, 2.0, -0.5, 1.1],
        beta_rate_rad_s: [0.0; 4],
        mass_kg: 1000.0,
    };
    let loads = Loads {
        gimbal_rate_cmd_rad_s: [1e-3, -2e-3, 5e-4, 3e-3],
        ..Default::default()
    };
    let mut x = x0;
    let mut chain = TrigChain::default();
    let mut cache = IncrementCache::default();
    c.bench_function("rk4_step_cmg_j2_gravity_gradient", |b| {
        b.iter(|| {
            let t0 = chain.current(&body, &x);
            let end = rk4_step_trig_in_place(&body, &mut x, t0.as_ref(), &loads, 0.125, &mut cache);
            chain.advance(end);
            x.omega_body_rad_s.x
        })
    });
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

criterion_group!(
    benches,
    bench_rtf,
    bench_peer,
    bench_rk4_step,
    bench_optimal_allocation
);
criterion_main!(benches);
