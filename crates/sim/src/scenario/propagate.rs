//! Propagation of one minor frame with the integration split at every on/off edge.
use crate::dynamics::gimbal_trig::IncrementCache;
use crate::dynamics::{Loads, RigidBody, RigidState, TrigChain, rk4_step_trig_in_place};
use crate::env::magnetic_dipole::dipole_field_eci_t;
use crate::hardware::magnetorquer::Magnetorquers;
use crate::hardware::thruster_bank::ThrusterBank;
use gnc_core::attitude::dcm_from_quat;

/// On/off actuators whose window edges split the integration steps.
#[derive(Default)]
pub struct Pulses {
    pub thrusters: Option<ThrusterBank>,
    pub magnetorquers: Option<Magnetorquers>,
}

/// Integrates `[t, t + T_q)` with RK4 steps of at most `h`, stopping exactly at every
/// thruster and magnetorquer window edge; loads are constant inside each segment. `x`
/// goes from the state at `t` to the state at `t + T_q` in place.
/// `trig`: the gimbal trig carried from step to step ([`TrigChain`], at `x` on entry and
/// on return). `cache` carries the stage increments across frames (see
/// [`IncrementCache`]).
#[allow(clippy::too_many_arguments)]
pub(crate) fn propagate_frame(
    body: &RigidBody,
    x: &mut RigidState,
    trig: &mut TrigChain,
    cache: &mut IncrementCache,
    base: &Loads,
    pulses: &Pulses,
    t_s: f64,
    t_q_s: f64,
    h_max_s: f64,
    epoch_unix_s: f64,
) {
    let t_end = t_s + t_q_s;
    // At most 2 edges per thruster and per magnetorquer axis, plus the frame end: no heap.
    let mut cuts = [0.0_f64; 2 * 8 + 2 * 3 + 1];
    let mut n_cuts = 0;
    let thr = pulses.thrusters.iter().flat_map(|b| b.edges_in(t_s, t_end));
    let mag = pulses
        .magnetorquers
        .iter()
        .flat_map(|m| m.edges_in(t_s, t_end));
    for e in thr.chain(mag).chain(std::iter::once(t_end)) {
        if let Some(slot) = cuts.get_mut(n_cuts) {
            *slot = e;
            n_cuts += 1;
        }
    }
    let cuts = &mut cuts[..n_cuts];
    cuts.sort_by(f64::total_cmp);
    let mut t0 = t_s;
    for &te in cuts.iter() {
        let seg = te - t0;
        if seg <= 1e-12 {
            continue;
        }
        let mid = t0 + 0.5 * seg;
        let mut loads = *base;
        if let Some(b) = &pulses.thrusters {
            let l = b.loads_at(mid);
            loads.force_body_n += l.force_body_n;
            loads.torque_ext_body_nm += l.torque_body_nm;
            loads.mass_flow_kg_s += l.mass_flow_kg_s;
        }
        if let Some(m) = &pulses.magnetorquers {
            // B at the segment start (it changes by ~1e-3 per second in LEO).
            let b_eci = dipole_field_eci_t(&x.r_eci_m, epoch_unix_s + t0);
            let b_body = dcm_from_quat(&x.q_body_eci) * b_eci;
            loads.torque_ext_body_nm += m.torque_at(mid, &b_body);
        }
        integrate_segment(body, x, trig, cache, &loads, seg, h_max_s);
        t0 = te;
    }
}

/// `seg` seconds under constant `loads`, in equal RK4 steps of at most `h_max_s`, on `x`
/// in place.
fn integrate_segment(
    body: &RigidBody,
    x: &mut RigidState,
    trig: &mut TrigChain,
    cache: &mut IncrementCache,
    loads: &Loads,
    seg: f64,
    h_max_s: f64,
) {
    let n = (seg / h_max_s - 1e-9).ceil().max(1.0);
    let step = seg / n;
    for _ in 0..n as u64 {
        let t0 = trig.current(body, x);
        let end = rk4_step_trig_in_place(body, x, t0.as_ref(), loads, step, cache);
        trig.advance(end);
    }
}
