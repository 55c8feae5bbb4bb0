//! Criterion benches of the flight laws (issue 2 target: fsw minor frame ≤ 1 µs).
use criterion::{Criterion, criterion_group, criterion_main};
use gnc_core::attitude::{
    dcm_from_quat, euler312_from_quat, mrp_from_quat, quat_from_dcm, quat_from_euler312,
    quat_from_mrp, quat_propagate,
};
use gnc_core::cmg::{CmgActuator, CmgActuatorParams, Distribution, ExplicitLaw, GimbalRateCommand};
use gnc_core::control::{AttitudeLaw, AttitudeLawInput, AttitudeLawParams};
use gnc_core::fsw::{Fsw, FswParams, IdealTorque, SensorPacket};
use gnc_core::{Mat3, Quat, Vec3};
use std::hint::black_box;

fn inertia() -> Mat3 {
    Mat3::from_diagonal(&Vec3::new(1200.0, 1000.0, 800.0))
}

fn packet(t: f64) -> SensorPacket {
    let w = 1.1e-3;
    SensorPacket {
        t_s: t,
        q_body_eci: Quat::new(0.9, 0.1, 0.2, 0.3).normalize(),
        omega_body_rad_s: Vec3::new(1e-4, -2e-4, w),
        r_eci_m: Vec3::new(6.978e6 * (w * t).cos(), 6.978e6 * (w * t).sin(), 0.0),
        v_eci_m_s: Vec3::new(-7.56e3 * (w * t).sin(), 7.56e3 * (w * t).cos(), 0.0),
        h_body_nms: Vec3::new(0.1, 0.2, 0.3),
        gimbal_angles_rad: [0.0; 4],
        b_body_t: Vec3::zeros(),
    }
}

fn bench_law(c: &mut Criterion) {
    let mut law = AttitudeLaw::new(&AttitudeLawParams::eo_default(inertia())).unwrap();
    let input = AttitudeLawInput {
        eps_f_rad: Vec3::new(1e-4, -2e-4, 3e-5),
        omega_body_rad_s: Vec3::new(1e-3, 2e-3, -1e-3),
        h_body_nms: Vec3::new(2.5, 0.4, 0.8),
        c_e: Mat3::identity(),
        omega_target_rad_s: Vec3::new(0.0, 0.0, 1.1e-3),
        omega_dot_target_rad_s2: Vec3::zeros(),
    };
    c.bench_function("attitude_law_step", |b| {
        b.iter(|| law.step(black_box(&input)))
    });
}

fn bench_fsw(c: &mut Criterion) {
    let params = FswParams {
        t_q_s: 0.125,
        t_f_s: 0.25,
        law: AttitudeLawParams::eo_default(inertia()),
        q_body_orb_target: Quat::identity(),
        slew: None,
    };
    let mut fsw = Fsw::new(&params, IdealTorque::new(20.0).unwrap()).unwrap();
    let pk = packet(100.0);
    // Two consecutive calls: one control frame + one filter-only frame (T_u = 2 T_q).
    c.bench_function("fsw_minor_frame_pair", |b| {
        b.iter(|| {
            let a = fsw.step(black_box(&pk));
            let b2 = fsw.step(black_box(&pk));
            (a.command, b2.command)
        })
    });
}

fn bench_conversions(c: &mut Criterion) {
    let q = Quat::new(0.9, 0.1, 0.2, 0.3).normalize();
    let sigma = mrp_from_quat(&q);
    let ang = euler312_from_quat(&q);
    let cm = dcm_from_quat(&q);
    let mut g = c.benchmark_group("attitude_conversions");
    g.bench_function("mrp_from_quat", |b| b.iter(|| mrp_from_quat(black_box(&q))));
    g.bench_function("quat_from_mrp", |b| {
        b.iter(|| quat_from_mrp(black_box(&sigma)))
    });
    g.bench_function("euler312_from_quat", |b| {
        b.iter(|| euler312_from_quat(black_box(&q)))
    });
    g.bench_function("quat_from_euler312", |b| {
        b.iter(|| quat_from_euler312(black_box(&ang)))
    });
    g.bench_function("quat_from_dcm", |b| {
        b.iter(|| quat_from_dcm(black_box(&cm)))
    });
    g.bench_function("quat_propagate", |b| {
        b.iter(|| {
            quat_propagate(
                black_box(&q),
                black_box(&Vec3::new(1e-3, 2e-3, 3e-3)),
                0.125,
            )
        })
    });
    g.finish();
}

fn bench_cmg(c: &mut Criterion) {
    let law = ExplicitLaw::new(Distribution::new(0.5, 0.5).unwrap(), 0.05, 0.05).unwrap();
    let cmd = GimbalRateCommand::new(1.0, 1e-4).unwrap();
    let beta = [0.4, 2.6, -0.3, 2.9];
    let m = Vec3::new(0.01, -0.02, 0.015);
    c.bench_function("cmg_explicit_law_plus_quantisation", |b| {
        b.iter(|| cmd.apply(&law.solve(black_box(&beta), black_box(&m)).v_rad_s))
    });
    let params = FswParams {
        t_q_s: 0.125,
        t_f_s: 0.25,
        law: AttitudeLawParams::eo_default(inertia()),
        q_body_orb_target: Quat::identity(),
        slew: None,
    };
    let mut fsw = Fsw::new(
        &params,
        CmgActuator::new(&CmgActuatorParams::eo_default()).unwrap(),
    )
    .unwrap();
    let mut pk = packet(100.0);
    pk.gimbal_angles_rad = beta;
    c.bench_function("fsw_minor_frame_pair_cmg", |b| {
        b.iter(|| {
            let a = fsw.step(black_box(&pk));
            let b2 = fsw.step(black_box(&pk));
            (a.command, b2.command)
        })
    });
}

fn bench_thrusters_magnetics(c: &mut Criterion) {
    use gnc_core::magnetic::MagneticUnloading;
    use gnc_core::thrusters::{ExplicitAllocator, Pwm, ThrusterLayout};
    let layout = ThrusterLayout::eo_default().unwrap();
    let alloc = ExplicitAllocator::new(&layout, 32.0).unwrap();
    let force = Vec3::new(3.7, 0.2, -0.1);
    let torque = Vec3::new(0.01, -0.02, 0.005);
    c.bench_function("thrusters_explicit_allocation", |b| {
        b.iter(|| alloc.allocate(black_box(&force), black_box(&torque)))
    });
    let pwm = Pwm::new(32.0, 0.1, 0.5).unwrap();
    let tau = alloc.allocate(&force, &torque).on_times_s;
    c.bench_function("thrusters_pwm_windows", |b| {
        b.iter(|| pwm.windows(black_box(700.0), black_box(&tau)))
    });
    let unl = MagneticUnloading::new(50.0, 32.0, 0.25).unwrap();
    let h = Vec3::new(2.5, 0.4, 0.8);
    let bf = Vec3::new(12e-6, -25e-6, 18e-6);
    c.bench_function("magnetic_unloading_plan", |b| {
        b.iter(|| unl.plan(black_box(&h), black_box(&bf)))
    });
}

criterion_group!(
    benches,
    bench_law,
    bench_fsw,
    bench_conversions,
    bench_cmg,
    bench_thrusters_magnetics
);
criterion_main!(benches);
