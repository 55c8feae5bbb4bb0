//! Every `gnc-core` step runs without touching the heap: a counting global allocator
//! counts allocations made on this thread while the flight laws step.
use gnc_core::attitude::{euler312_from_quat, mrp_from_quat, quat_from_mrp, quat_propagate};
use gnc_core::cmg::{CmgActuator, CmgActuatorParams};
use gnc_core::control::AttitudeLawParams;
use gnc_core::fsw::{Fsw, FswParams, IdealTorque, SensorPacket};
use gnc_core::{Mat3, Quat, Vec3};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;
// Both per thread: tests run in parallel threads and must not see each other's allocations.
thread_local! {
    static ARMED: Cell<bool> = const { Cell::new(false) };
    static ALLOCS: Cell<u64> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if ARMED.with(|a| a.get()) {
            ALLOCS.with(|n| n.set(n.get() + 1));
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn counted<R>(f: impl FnOnce() -> R) -> (R, u64) {
    let before = ALLOCS.with(Cell::get);
    ARMED.with(|a| a.set(true));
    let r = f();
    ARMED.with(|a| a.set(false));
    (r, ALLOCS.with(Cell::get) - before)
}

/// A packet on a circular equatorial orbit (r = 6978 km, n = 1.1e-3 rad/s) at `t_s`.
fn orbit_packet(t_s: f64, q_body_eci: Quat) -> SensorPacket {
    let (s, c) = (1.1e-3 * t_s).sin_cos();
    SensorPacket {
        t_s,
        q_body_eci,
        omega_body_rad_s: Vec3::new(0.0, 0.0, 1.1e-3),
        r_eci_m: Vec3::new(6.978e6 * c, 6.978e6 * s, 0.0),
        v_eci_m_s: Vec3::new(-7.56e3 * s, 7.56e3 * c, 0.0),
        h_body_nms: Vec3::new(0.1, 0.2, 0.3),
        ..SensorPacket::default()
    }
}

#[test]
fn the_counter_sees_an_allocation() {
    // The instrument works: a Vec allocates once.
    let (_v, n) = counted(|| std::hint::black_box(vec![1u8; 16]));
    assert_eq!(n, 1);
}

#[test]
fn fsw_and_attitude_functions_do_not_allocate() {
    let j = Mat3::from_diagonal(&Vec3::new(1200.0, 1000.0, 800.0));
    let params = FswParams {
        t_q_s: 0.125,
        t_f_s: 0.25,
        law: AttitudeLawParams::eo_default(j),
        q_body_orb_target: Quat::identity(),
        slew: None,
    };
    let ((), n) = counted(|| {
        let mut fsw = Fsw::new(&params, IdealTorque::new(20.0).unwrap()).unwrap();
        let mut q = Quat::new(0.9, 0.1, 0.2, 0.3).normalize();
        let mut sum = 0.0;
        for s in 0..20_000u32 {
            let t = f64::from(s) * 0.125;
            q = quat_propagate(&q, &Vec3::new(1e-3, -2e-3, 5e-4), 0.125);
            let sigma = mrp_from_quat(&q);
            sum += euler312_from_quat(&quat_from_mrp(&sigma)).x;
            let packet = orbit_packet(
                t,
                if s % 977 == 0 {
                    Quat::new(f64::NAN, 0.0, 0.0, 0.0)
                } else {
                    q
                },
            );
            sum += std::hint::black_box(fsw.step(&packet)).command.x;
        }
        std::hint::black_box(sum);
    });
    assert_eq!(n, 0, "gnc-core allocated {n} times");
}

#[test]
fn fsw_with_cmgs_does_not_allocate() {
    let j = Mat3::from_diagonal(&Vec3::new(1200.0, 1000.0, 800.0));
    let params = FswParams {
        t_q_s: 0.125,
        t_f_s: 0.25,
        law: AttitudeLawParams::eo_default(j),
        q_body_orb_target: Quat::identity(),
        slew: Some(gnc_core::guidance::SlewParams {
            t_start_s: 10.0,
            duration_s: 100.0,
            q_body_orb_end: Quat::new(0.9, 0.2, 0.1, 0.3),
        }),
    };
    let ((), n) = counted(|| {
        let mut fsw = Fsw::new(
            &params,
            CmgActuator::new(&CmgActuatorParams::eo_default()).unwrap(),
        )
        .unwrap();
        let mut sum = 0.0;
        for s in 0..20_000u32 {
            let t = f64::from(s) * 0.125;
            if s == 10_000 {
                fsw.actuator_mut().set_failed(Some(2));
            }
            let packet = SensorPacket {
                gimbal_angles_rad: [0.3, 2.5, -0.2, 2.8],
                ..orbit_packet(t, Quat::new(0.9, 0.1, 0.2, 0.3).normalize())
            };
            sum += std::hint::black_box(fsw.step(&packet)).command[0];
        }
        std::hint::black_box(sum);
    });
    assert_eq!(n, 0, "gnc-core allocated {n} times");
}

#[test]
fn thruster_and_magnetic_laws_do_not_allocate() {
    use gnc_core::fsw::{
        BurnSession, Propulsion, PropulsionParams, ThrusterConfig, UnloadingConfig,
    };
    use gnc_core::thrusters::ThrusterLayout;
    let layout = ThrusterLayout::eo_default().unwrap();
    let params = PropulsionParams {
        thrusters: Some(ThrusterConfig {
            layout,
            period_s: 32.0,
            min_on_s: 0.1,
            delay_s: 0.0,
            failed: [false; 8],
        }),
        burns: [
            Some(BurnSession {
                start_s: 64.0,
                periods: 11,
                impulse_ns: 41.0,
            }),
            None,
            None,
            None,
        ],
        unloading: Some(UnloadingConfig {
            dipole_max_am2: 50.0,
            period_s: 32.0,
            delay_s: 0.25,
            start_s: 0.0,
            stop_s: 1e9,
            h_target_body_nms: Vec3::zeros(),
        }),
    };
    let ((), n) = counted(|| {
        let mut prop = Propulsion::new(&params).unwrap();
        let mut sum = 0.0;
        for s in 0..8_000u32 {
            let t = f64::from(s) * 0.125;
            let packet = SensorPacket {
                t_s: t,
                q_body_eci: Quat::new(0.9, 0.1, 0.2, 0.3).normalize(),
                r_eci_m: Vec3::new(6.978e6, 0.0, 0.0),
                v_eci_m_s: Vec3::new(0.0, 7.56e3, 0.0),
                h_body_nms: Vec3::new(2.5, 0.4, 0.8),
                b_body_t: Vec3::new(12e-6, -25e-6, 18e-6),
                ..SensorPacket::default()
            };
            let out = std::hint::black_box(prop.step(&packet));
            sum += out.thruster.map_or(0.0, |c| c.allocation.propellant_time_s);
            sum += out.dipole.map_or(0.0, |d| d.plan.on_times_s[0]);
        }
        std::hint::black_box(sum);
    });
    assert_eq!(n, 0, "gnc-core allocated {n} times");
}
