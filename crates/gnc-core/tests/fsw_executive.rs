//! The multi-rate flight executive `Fsw<IdealTorque>` (SPEC §5).
//!
//! - the filter runs every minor frame `t_s = s T_q`, the law on frames `s ≡ 0 mod n`,
//!   `n = T_u/T_q`, and the actuator command is held (zero-order hold) in between;
//! - invalid packets never panic, give flagged status and, on a control frame, the safe
//!   (zero-torque) command; the executive recovers on the next valid packet;
//! - an on-orbit closed loop integrated here (rigid body `J ω̇ + ω × G = M`, `G = Jω + H`,
//!   `Ḣ = −M`, `Λ̇ = Λ ∘ ω/2`, point-mass gravity and its gravity-gradient torque) settles
//!   from 5° to below 1 arcsec: the torque sign convention of the law is right.
// Test code: helper functions (not only #[test] fns) may unwrap, index and panic;
// clippy.toml's allow-*-in-tests covers only the #[test] functions themselves.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]
use gnc_core::attitude::{attitude_error, quat_from_dcm};
use gnc_core::control::{AttitudeLaw, AttitudeLawInput, AttitudeLawParams};
use gnc_core::discrete::sat3;
use gnc_core::filter::ErrorFilter;
use gnc_core::fsw::{Fsw, FswParams, FswStatus, IdealTorque, SensorPacket};
use gnc_core::guidance::OrbitalHold;
use gnc_core::{Mat3, Quat, Vec3};
use proptest::prelude::*;
use std::f64::consts::TAU;

const MU: f64 = 3.986_004_418e14;
const R_EARTH: f64 = 6_378_137.0;
const T_Q: f64 = 0.125;

fn j_eo() -> Mat3 {
    Mat3::from_diagonal(&Vec3::new(1200.0, 1000.0, 800.0))
}

fn fsw_params(t_q: f64, t_u: f64, t_f: f64) -> FswParams {
    let mut law = AttitudeLawParams::eo_default(j_eo());
    law.t_u_s = t_u;
    FswParams {
        t_q_s: t_q,
        t_f_s: t_f,
        law,
        q_body_orb_target: Quat::identity(),
        slew: None,
    }
}

/// Circular orbit of altitude `h` and inclination `inc`, at argument of latitude `u`:
/// `r = R (cos u, sin u cos i, sin u sin i)`, `v = V (−sin u, cos u cos i, cos u sin i)`,
/// `V = √(μ/R)`.
fn circular_orbit(h: f64, inc: f64, u: f64) -> (Vec3, Vec3) {
    let rr = R_EARTH + h;
    let vv = (MU / rr).sqrt();
    let (su, cu) = u.sin_cos();
    let (si, ci) = inc.sin_cos();
    (
        Vec3::new(cu, su * ci, su * si) * rr,
        Vec3::new(-su, cu * ci, cu * si) * vv,
    )
}

/// `C_{O←I}` with rows o1 = r̂, o2 = o3 × o1, o3 = (r × v)^ — written here independently.
fn c_orb_eci(r: &Vec3, v: &Vec3) -> Mat3 {
    let o1 = r.normalize();
    let o3 = r.cross(v).normalize();
    let o2 = o3.cross(&o1);
    Mat3::from_rows(&[o1.transpose(), o2.transpose(), o3.transpose()])
}

/// `C(Λ) = (λ0² − |λ|²) I + 2 λ λᵗ − 2 λ0 [λ×]` (SPEC §1 expanded), independent of `src/`.
fn dcm(q: &Quat) -> Mat3 {
    let l = q.imag();
    let lx = Mat3::new(0.0, -l.z, l.y, l.z, 0.0, -l.x, -l.y, l.x, 0.0);
    Mat3::identity() * (q.w * q.w - l.norm_squared()) + (l * l.transpose()) * 2.0 - lx * (2.0 * q.w)
}

/// Rotation angle of a DCM: atan2(|vee(C − Cᵗ)|/2, (tr C − 1)/2).
fn dcm_angle(c: &Mat3) -> f64 {
    let v = Vec3::new(c.m23 - c.m32, c.m31 - c.m13, c.m12 - c.m21);
    (0.5 * v.norm()).atan2(0.5 * (c.trace() - 1.0))
}

/// Small rotation `exp(θ/2)`.
fn rot(theta: &Vec3) -> Quat {
    let a = theta.norm();
    if a == 0.0 {
        return Quat::identity();
    }
    Quat::from_parts((0.5 * a).cos(), theta * ((0.5 * a).sin() / a))
}

/// A valid packet at frame `s`: orbit at 600 km, attitude wobbling a few degrees about the
/// orbital frame, body rate varying — every frame differs from the previous one.
fn wobbling_packet(s: u64) -> SensorPacket {
    let t = s as f64 * T_Q;
    let n = (MU / (R_EARTH + 6e5).powi(3)).sqrt();
    let (r, v) = circular_orbit(6e5, 97.8f64.to_radians(), n * t);
    let q_o = quat_from_dcm(&c_orb_eci(&r, &v));
    let th = Vec3::new(
        0.03 * (0.7 * t).sin(),
        -0.02 * (0.3 * t).cos(),
        0.04 * (1.1 * t).sin(),
    );
    SensorPacket {
        t_s: t,
        q_body_eci: q_o * rot(&th),
        omega_body_rad_s: Vec3::new(1e-3 * (0.5 * t).cos(), n + 2e-4 * t.sin(), -5e-4),
        r_eci_m: r,
        v_eci_m_s: v,
        h_body_nms: Vec3::new(2.5, 0.4, 0.8),
        gimbal_angles_rad: [0.0; 4],
        b_body_t: Vec3::zeros(),
    }
}

// ---------------------------------------------------------------------------------------
// Scheduling and hold
// ---------------------------------------------------------------------------------------

/// For n = T_u/T_q ∈ {1, 2, 3, 4, 8}: the law runs exactly on frames s ≡ 0 mod n, the command
/// in between is the one computed at the last control frame, and every command equals a
/// reference pipeline assembled here from the public pieces (filter every frame, law every
/// n-th frame, `Sat` of the torque).
#[test]
fn control_runs_on_multiples_of_n_and_command_is_held() {
    let limit = 50.0;
    for n in [1u64, 2, 3, 4, 8] {
        let t_u = n as f64 * T_Q;
        let t_f = 0.4;
        let p = fsw_params(T_Q, t_u, t_f);
        let mut fsw = Fsw::new(&p, IdealTorque::new(limit).unwrap()).unwrap();
        assert_eq!(fsw.frames_per_control(), n);

        // Reference pipeline.
        let hold = OrbitalHold::new(&p.q_body_orb_target).unwrap();
        let mut filter = ErrorFilter::new(T_Q, t_f).unwrap();
        let mut law = AttitudeLaw::new(&p.law).unwrap();
        let mut held_ref = Vec3::zeros();
        let mut last_control_cmd = Vec3::zeros();

        for s in 0..200u64 {
            let pk = wobbling_packet(s);
            let out = fsw.step(&pk);
            let tel = out.telemetry;
            assert_eq!(tel.frame, s);
            assert_eq!(tel.t_s, pk.t_s);
            assert_eq!(tel.control_frame, s % n == 0, "n = {n}, s = {s}");
            assert!(tel.status.nominal(), "n = {n}, s = {s}: {:?}", tel.status);

            let tgt = hold.target(&pk.r_eci_m, &pk.v_eci_m_s).unwrap();
            let err = attitude_error(
                &pk.q_body_eci,
                &pk.omega_body_rad_s,
                &tgt.q_target_eci,
                &tgt.omega_target_rad_s,
            );
            let e = err.q_err.imag();
            if s == 0 {
                filter.prime(&e);
            }
            let eps_f = filter.step(&e).unwrap() * (-2.0 * err.q_err.w);
            assert!((tel.eps_f_rad - eps_f).norm() < 1e-14, "s = {s}");
            assert!((tel.delta_phi_rad - err.delta_phi_rad).norm() < 1e-14);

            if s % n == 0 {
                let lo = law
                    .step(&AttitudeLawInput {
                        eps_f_rad: eps_f,
                        omega_body_rad_s: pk.omega_body_rad_s,
                        h_body_nms: pk.h_body_nms,
                        c_e: err.c_e,
                        omega_target_rad_s: tgt.omega_target_rad_s,
                        omega_dot_target_rad_s2: tgt.omega_dot_target_rad_s2,
                    })
                    .unwrap();
                held_ref = sat3(limit, &lo.torque_body_nm);
                // A new command at every control frame (inputs change every frame).
                if s > 0 {
                    assert_ne!(out.command, last_control_cmd, "n = {n}, s = {s}");
                }
                last_control_cmd = out.command;
            } else {
                // Zero-order hold: bit-identical to the last control frame's command.
                assert_eq!(out.command, last_control_cmd, "n = {n}, s = {s}");
            }
            assert!(
                (out.command - held_ref).norm() <= 1e-12 * (1.0 + held_ref.norm()),
                "n = {n}, s = {s}: {:?} vs {held_ref:?}",
                out.command
            );
            assert_eq!(tel.torque_expected_body_nm, out.command);
        }
    }
}

/// `Λ` and `−Λ` are the same attitude: the executive's outputs are identical.
#[test]
fn quaternion_sign_does_not_matter() {
    let p = fsw_params(T_Q, 0.25, 0.3);
    let mut a = Fsw::new(&p, IdealTorque::new(50.0).unwrap()).unwrap();
    let mut b = Fsw::new(&p, IdealTorque::new(50.0).unwrap()).unwrap();
    for s in 0..50 {
        let pk = wobbling_packet(s);
        let mut pk_neg = pk;
        pk_neg.q_body_eci = -pk.q_body_eci;
        let (oa, ob) = (a.step(&pk), b.step(&pk_neg));
        assert!((oa.command - ob.command).norm() < 1e-12);
    }
}

// ---------------------------------------------------------------------------------------
// Parameter validation
// ---------------------------------------------------------------------------------------

fn new_err(p: &FswParams) -> Option<&'static str> {
    Fsw::new(p, IdealTorque::new(1.0).unwrap())
        .err()
        .map(|e| e.field)
}

#[test]
fn t_u_not_a_multiple_of_t_q_is_refused_with_field_name() {
    assert_eq!(new_err(&fsw_params(0.1, 0.25, 0.0)), Some("law.t_u_s"));
    assert_eq!(new_err(&fsw_params(0.125, 0.3, 0.0)), Some("law.t_u_s"));
    assert_eq!(new_err(&fsw_params(0.125, 0.0625, 0.0)), Some("law.t_u_s")); // T_u < T_q
    assert_eq!(
        new_err(&fsw_params(0.125, 0.25 + 1e-6, 0.0)),
        Some("law.t_u_s")
    );
    assert_eq!(new_err(&fsw_params(0.125, -0.25, 0.0)), Some("law.t_u_s"));
    assert_eq!(
        new_err(&fsw_params(0.125, f64::NAN, 0.0)),
        Some("law.t_u_s")
    );
    assert_eq!(new_err(&fsw_params(0.0, 0.25, 0.0)), Some("t_q_s"));
    assert_eq!(
        new_err(&fsw_params(f64::INFINITY, 0.25, 0.0)),
        Some("t_q_s")
    );
    // Multiples up to floating-point round-off are accepted: 0.3/0.1 = 2.9999999999999996.
    let fsw = Fsw::new(&fsw_params(0.1, 0.3, 0.0), IdealTorque::new(1.0).unwrap()).unwrap();
    assert_eq!(fsw.frames_per_control(), 3);
    let fsw = Fsw::new(
        &fsw_params(0.125, 0.125, 0.0),
        IdealTorque::new(1.0).unwrap(),
    )
    .unwrap();
    assert_eq!(fsw.frames_per_control(), 1);
    // Other fields are named too.
    assert_eq!(new_err(&fsw_params(0.125, 0.25, -1.0)), Some("t_f_s"));
    let mut p = fsw_params(0.125, 0.25, 0.0);
    p.law.tau1_s[2] = 0.0;
    assert_eq!(new_err(&p), Some("tau1_s[2]"));
    let mut p = fsw_params(0.125, 0.25, 0.0);
    p.q_body_orb_target = Quat::new(0.0, 0.0, 0.0, 0.0);
    assert_eq!(new_err(&p), Some("q_body_orb_target"));
    assert!(IdealTorque::new(0.0).is_err());
    assert!(IdealTorque::new(f64::NAN).is_err());
    assert!(IdealTorque::new(f64::NEG_INFINITY).is_err());
}

// ---------------------------------------------------------------------------------------
// Invalid packets
// ---------------------------------------------------------------------------------------

struct BadCase {
    name: &'static str,
    corrupt: fn(&mut SensorPacket),
    flag: u16,
}

fn bad_cases() -> Vec<BadCase> {
    vec![
        BadCase {
            name: "NaN quaternion",
            corrupt: |p| p.q_body_eci.coords.x = f64::NAN,
            flag: FswStatus::ATTITUDE_INVALID,
        },
        BadCase {
            name: "zero quaternion",
            corrupt: |p| p.q_body_eci = Quat::new(0.0, 0.0, 0.0, 0.0),
            flag: FswStatus::ATTITUDE_INVALID,
        },
        BadCase {
            name: "quaternion of norm 1.5",
            corrupt: |p| p.q_body_eci *= 1.5,
            flag: FswStatus::ATTITUDE_INVALID,
        },
        BadCase {
            name: "infinite quaternion",
            corrupt: |p| p.q_body_eci.coords.w = f64::INFINITY,
            flag: FswStatus::ATTITUDE_INVALID,
        },
        BadCase {
            name: "NaN rate",
            corrupt: |p| p.omega_body_rad_s.y = f64::NAN,
            flag: FswStatus::ATTITUDE_INVALID,
        },
        BadCase {
            name: "r = 0",
            corrupt: |p| p.r_eci_m = Vec3::zeros(),
            flag: FswStatus::NAVIGATION_INVALID,
        },
        BadCase {
            name: "r ∥ v",
            corrupt: |p| p.v_eci_m_s = p.r_eci_m * 1e-3,
            flag: FswStatus::NAVIGATION_INVALID,
        },
        BadCase {
            name: "NaN position",
            corrupt: |p| p.r_eci_m.z = f64::NAN,
            flag: FswStatus::NAVIGATION_INVALID,
        },
        BadCase {
            name: "NaN momentum",
            corrupt: |p| p.h_body_nms.x = f64::NAN,
            flag: FswStatus::LAW_INVALID,
        },
    ]
}

const INPUT_FLAGS: u16 =
    FswStatus::ATTITUDE_INVALID | FswStatus::NAVIGATION_INVALID | FswStatus::LAW_INVALID;

/// On a control frame a bad packet gives exactly its flag plus SAFE_COMMAND and the zero
/// torque command; the next valid packet is nominal again, and the next control frame
/// commands a finite, non-zero torque with nominal status.
#[test]
fn bad_packet_on_control_frame_gives_flagged_safe_command_and_recovers() {
    for case in bad_cases() {
        let p = fsw_params(T_Q, 0.25, 0.3); // n = 2
        let mut fsw = Fsw::new(&p, IdealTorque::new(50.0).unwrap()).unwrap();
        // Frames 0..=13 valid; frame 13 holds the command computed at frame 12.
        let mut held_before = Vec3::zeros();
        for s in 0..14u64 {
            let out = fsw.step(&wobbling_packet(s));
            assert!(out.telemetry.status.nominal());
            held_before = out.command;
        }
        assert_ne!(held_before, Vec3::zeros(), "{}", case.name);
        let mut s = 14u64;

        // Frame 14: control frame, bad packet.
        let mut bad = wobbling_packet(s);
        (case.corrupt)(&mut bad);
        let out = fsw.step(&bad);
        let st = out.telemetry.status;
        assert!(out.telemetry.control_frame);
        assert_eq!(
            st.0 & INPUT_FLAGS,
            case.flag,
            "{}: status {:#07b}",
            case.name,
            st.0
        );
        assert!(st.has(FswStatus::SAFE_COMMAND), "{}", case.name);
        assert!(!st.nominal());
        assert_eq!(out.command, Vec3::zeros(), "{}", case.name);
        assert_eq!(out.telemetry.torque_expected_body_nm, Vec3::zeros());
        assert_eq!(out.telemetry.torque_required_body_nm, Vec3::zeros());
        s += 1;

        // Frame 15: valid, not a control frame: nominal, safe command still held.
        let out = fsw.step(&wobbling_packet(s));
        assert!(!out.telemetry.control_frame);
        assert!(out.telemetry.status.nominal(), "{}", case.name);
        assert_eq!(out.command, Vec3::zeros());
        s += 1;

        // Frame 16: valid control frame: nominal, a real (non-zero, finite) command again.
        let out = fsw.step(&wobbling_packet(s));
        assert!(out.telemetry.control_frame);
        assert!(out.telemetry.status.nominal(), "{}", case.name);
        assert!(out.command.iter().all(|x| x.is_finite()));
        assert!(
            out.command.norm() > 1e-3,
            "{}: {:?}",
            case.name,
            out.command
        );
        assert!(out.telemetry.eps_f_rad.iter().all(|x| x.is_finite()));
    }
}

/// On a non-control frame a bad packet is flagged but does not disturb the held command.
#[test]
fn bad_packet_between_control_frames_is_flagged_and_hold_kept() {
    for case in bad_cases() {
        let p = fsw_params(T_Q, 0.5, 0.0); // n = 4
        let mut fsw = Fsw::new(&p, IdealTorque::new(50.0).unwrap()).unwrap();
        let mut last = Vec3::zeros();
        for s in 0..5u64 {
            last = fsw.step(&wobbling_packet(s)).command; // frame 4 is a control frame
        }
        let mut bad = wobbling_packet(5);
        (case.corrupt)(&mut bad);
        let out = fsw.step(&bad);
        assert!(!out.telemetry.control_frame);
        assert_eq!(
            out.telemetry.status.0 & INPUT_FLAGS & !FswStatus::LAW_INVALID,
            case.flag & !FswStatus::LAW_INVALID,
            "{}",
            case.name
        );
        assert!(!out.telemetry.status.has(FswStatus::SAFE_COMMAND));
        assert_eq!(out.command, last, "{}", case.name);
    }
}

// ---------------------------------------------------------------------------------------
// Arbitrary packets (proptest): never panic, never a non-finite command
// ---------------------------------------------------------------------------------------

fn normal() -> impl Strategy<Value = f64> {
    (1e-300..1.0f64, 0.0..1.0f64).prop_map(|(u1, u2)| (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos())
}

/// Each field: sometimes plausible, sometimes any f64 at all (NaN, ±inf, subnormal, huge).
fn field(plausible: impl Strategy<Value = f64> + Clone) -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        2 => plausible,
        1 => any::<f64>(),
        1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY),
                         Just(0.0), Just(-0.0), Just(f64::MAX), Just(f64::MIN_POSITIVE), Just(1e300)],
    ]
}

fn packet() -> impl Strategy<Value = SensorPacket> {
    let quat = prop_oneof![
        (normal(), normal(), normal(), normal())
            .prop_filter("nonzero", |(a, b, c, d)| a * a + b * b + c * c + d * d
                > 1e-6)
            .prop_map(|(a, b, c, d)| Quat::new(a, b, c, d).normalize()),
        (
            field(-1.0..1.0f64),
            field(-1.0..1.0f64),
            field(-1.0..1.0f64),
            field(-1.0..1.0f64)
        )
            .prop_map(|(a, b, c, d)| Quat::new(a, b, c, d)),
    ];
    let orbit = prop_oneof![
        (0.0..TAU, 0.0..std::f64::consts::PI).prop_map(|(u, i)| circular_orbit(6e5, i, u)),
        (
            prop::array::uniform3(field(-1e7..1e7f64)),
            prop::array::uniform3(field(-1e4..1e4f64))
        )
            .prop_map(|(r, v)| (Vec3::from(r), Vec3::from(v))),
    ];
    (
        field(0.0..1e5f64),
        quat,
        prop::array::uniform3(field(-0.1..0.1f64)),
        orbit,
        prop::array::uniform3(field(-50.0..50.0f64)),
    )
        .prop_map(|(t, q, w, (r, v), h)| SensorPacket {
            t_s: t,
            q_body_eci: q,
            omega_body_rad_s: Vec3::from(w),
            r_eci_m: r,
            v_eci_m_s: v,
            h_body_nms: Vec3::from(h),
            gimbal_angles_rad: [0.0; 4],
            b_body_t: Vec3::zeros(),
        })
}

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

fn check_sequence(limit: f64, packets: &[SensorPacket]) -> Result<(), TestCaseError> {
    let mut fsw = Fsw::new(
        &fsw_params(T_Q, 0.25, 0.3),
        IdealTorque::new(limit).unwrap(),
    )
    .unwrap();
    for (k, pk) in packets.iter().enumerate() {
        let out = fsw.step(pk);
        prop_assert!(
            out.command.iter().all(|x| x.is_finite()),
            "frame {k}: non-finite command {:?} for {pk:?}",
            out.command
        );
        prop_assert!(out.command.abs().max() <= limit);
        let st = out.telemetry.status;
        if out.telemetry.control_frame && st.0 & INPUT_FLAGS != 0 {
            prop_assert!(st.has(FswStatus::SAFE_COMMAND));
            prop_assert_eq!(out.command, Vec3::zeros());
        }
        prop_assert!(out.telemetry.eps_f_rad.iter().all(|x| x.is_finite()));
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(1024))]

    /// Sequences of arbitrary packets with a finite torque limit: no panic, finite commands
    /// within the limit, zero on flagged control frames.
    #[test]
    fn arbitrary_packets_never_panic_nor_emit_non_finite(
        packets in prop::collection::vec(packet(), 1..12)
    ) {
        check_sequence(50.0, &packets)?;
    }

    /// Same with the unlimited ideal torque source (`IdealTorque::new(f64::INFINITY)`, which
    /// the API allows).
    #[test]
    fn arbitrary_packets_unlimited_actuator(
        packets in prop::collection::vec(packet(), 1..12)
    ) {
        check_sequence(f64::INFINITY, &packets)?;
    }
}

/// The shrunk case of the bug above, deterministic.
#[test]
fn overflowing_law_output_is_not_emitted() {
    let mut fsw = Fsw::new(
        &fsw_params(T_Q, 0.25, 0.0),
        IdealTorque::new(f64::INFINITY).unwrap(),
    )
    .unwrap();
    let mut pk = wobbling_packet(0);
    pk.omega_body_rad_s = Vec3::new(10.0, 0.0, 0.0);
    pk.h_body_nms = Vec3::new(0.0, 1e308, 0.0);
    let out = fsw.step(&pk);
    assert!(
        out.command.iter().all(|x| x.is_finite()),
        "command {:?}, status {:?}",
        out.command,
        out.telemetry.status
    );
}

// ---------------------------------------------------------------------------------------
// On-orbit closed loop
// ---------------------------------------------------------------------------------------

/// Truth state: position, velocity (I), attitude Λ (B in I), body rate, actuator momentum.
#[derive(Clone, Copy, Debug)]
struct State {
    r: Vec3,
    v: Vec3,
    q: Quat,
    w: Vec3,
    h: Vec3,
}

/// Derivatives for a torque `m` held over the step:
/// `ṙ = v`, `v̇ = −μ r/|r|³`, `Λ̇ = Λ ∘ ω/2`, `J ω̇ = m + M_gg − ω × (Jω + H)`, `Ḣ = −m`,
/// gravity gradient `M_gg = 3μ/|r|⁵ r_b × J r_b`, `r_b = C(Λ) r`.
fn deriv(x: &State, m: &Vec3, j: &Mat3, j_inv: &Mat3) -> State {
    let rn = x.r.norm();
    let r_b = dcm(&x.q) * x.r;
    let m_gg = r_b.cross(&(j * r_b)) * (3.0 * MU / rn.powi(5));
    let g = j * x.w + x.h;
    State {
        r: x.v,
        v: -x.r * (MU / rn.powi(3)),
        q: x.q * Quat::from_imag(x.w) * 0.5,
        w: j_inv * (m + m_gg - x.w.cross(&g)),
        h: -m,
    }
}

fn axpy(x: &State, k: &State, a: f64) -> State {
    State {
        r: x.r + k.r * a,
        v: x.v + k.v * a,
        q: x.q + k.q * a,
        w: x.w + k.w * a,
        h: x.h + k.h * a,
    }
}

fn rk4(x: &State, m: &Vec3, j: &Mat3, j_inv: &Mat3, dt: f64) -> State {
    let k1 = deriv(x, m, j, j_inv);
    let k2 = deriv(&axpy(x, &k1, 0.5 * dt), m, j, j_inv);
    let k3 = deriv(&axpy(x, &k2, 0.5 * dt), m, j, j_inv);
    let k4 = deriv(&axpy(x, &k3, dt), m, j, j_inv);
    let mut out = axpy(x, &k1, dt / 6.0);
    out = axpy(&out, &k2, dt / 3.0);
    out = axpy(&out, &k3, dt / 3.0);
    out = axpy(&out, &k4, dt / 6.0);
    out.q = out.q.normalize();
    out
}

/// True angle between B and O.
fn true_error(x: &State) -> f64 {
    dcm_angle(&(dcm(&x.q) * c_orb_eci(&x.r, &x.v).transpose()))
}

/// Runs the closed loop for `t_end` s; `sign = +1` applies the command as given, `−1` flips
/// it (negative control). Returns (t, true error angle, |δφ| telemetry) per frame.
fn closed_loop(t_end: f64, sign: f64) -> Vec<(f64, f64, f64)> {
    let j = j_eo();
    let j_inv = j.try_inverse().unwrap();
    let p = fsw_params(T_Q, 0.25, 0.0);
    let mut fsw = Fsw::new(&p, IdealTorque::new(200.0).unwrap()).unwrap();
    // 600 km circular orbit, i = 97.8° (SPEC §8), start at u = 0.3 rad.
    let (r, v) = circular_orbit(6e5, 97.8f64.to_radians(), 0.3);
    let n = (MU / r.norm().powi(3)).sqrt();
    // Body 5° off O about a skew axis, rotating with O (ω = C(δ) (0, 0, n)).
    let delta = rot(&(Vec3::new(1.0, -2.0, 0.5).normalize() * 5f64.to_radians()));
    let q_o = quat_from_dcm(&c_orb_eci(&r, &v));
    let mut x = State {
        r,
        v,
        q: q_o * delta,
        w: dcm(&delta) * Vec3::new(0.0, 0.0, n),
        h: Vec3::zeros(),
    };
    let sub = 5;
    let dt = T_Q / sub as f64;
    let frames = (t_end / T_Q).round() as u64;
    let mut hist = Vec::new();
    for s in 0..frames {
        let t = s as f64 * T_Q;
        let pk = SensorPacket {
            t_s: t,
            q_body_eci: x.q,
            omega_body_rad_s: x.w,
            r_eci_m: x.r,
            v_eci_m_s: x.v,
            h_body_nms: x.h,
            gimbal_angles_rad: [0.0; 4],
            b_body_t: Vec3::zeros(),
        };
        let out = fsw.step(&pk);
        assert!(
            out.telemetry.status.nominal() || sign < 0.0,
            "t = {t}: {:?}",
            out.telemetry.status
        );
        hist.push((t, true_error(&x), out.telemetry.delta_phi_rad.norm()));
        let m = out.command * sign;
        for _ in 0..sub {
            x = rk4(&x, &m, &j, &j_inv, dt);
        }
    }
    hist
}

#[test]
fn on_orbit_closed_loop_settles_below_one_arcsec_within_200_s() {
    let arcsec = 1f64.to_radians() / 3600.0;
    let hist = closed_loop(300.0, 1.0);
    let (_, e0, _) = hist[0];
    assert!((e0 - 5f64.to_radians()).abs() < 1e-9, "initial error {e0}");
    for &(t, e, dphi) in &hist {
        // Noise-free: the executive's δφ = 2 e0 e is sin of the true error angle.
        assert!(
            (dphi - e.sin()).abs() < 1e-9,
            "t = {t}: |δφ| {dphi} vs sin θ {}",
            e.sin()
        );
        if t >= 200.0 {
            assert!(e < arcsec, "t = {t} s: error {:.3} arcsec", e / arcsec);
        }
    }
}

/// Negative control: applying the opposite torque drives the attitude away — the test above
/// really checks the sign convention.
#[test]
fn on_orbit_closed_loop_with_flipped_torque_diverges() {
    let hist = closed_loop(60.0, -1.0);
    let worst = hist.iter().map(|h| h.1).fold(0.0, f64::max);
    assert!(worst > 20f64.to_radians(), "max error {worst}");
}
