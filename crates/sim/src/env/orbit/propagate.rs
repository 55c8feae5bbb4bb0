//! `propagate`: the state at fixed output steps from 0 to the duration inclusive, from the
//! integrator's dense output, plus located events (issue 5, `gnc.env.propagate`).
//!
//! Output times are `t_k = k · step` for `k = 0, 1, …` while `t_k ≤ duration` (to 1 ns), and
//! `duration` itself as the last row when it is not a multiple of the step. Rows inside a
//! step come from the 7th-order interpolant, rows on a step end from the step itself.
//!
//! With SRP on, the shadow edges (entry into and exit from the penumbra and the umbra, where
//! the SRP acceleration has kinks) end integrator steps exactly: a step that straddles one
//! is rolled back and redone up to the located edge. Without this the 8th-order formula
//! integrates the ≈ 8 s penumbra ramp with an error the step control does not see (10-day
//! SSO at rtol 1e-10: 3.8 km off the rtol 1e-13 run; with the edges: see the bench).
use super::dop853::{DenseStep, Dop853, Dop853Options, Dop853Stats, IntegrationError};
use super::elements::MeanElements;
use super::events::{Crossing, EventFunction, find_root};
use super::force_model::ForceModel;
use super::options::ForceOptions;
use crate::env::ephemeris::sun_position_gcrf_m;
use crate::env::error::{EnvError, require_finite, require_in_range};
use crate::env::frames::precession_nutation_matrix;
use crate::env::surface::{shadow_function, umbra_function};
use hifitime::{Duration, Epoch};
use nalgebra::{Matrix3, Vector3};

/// Why a propagation stopped: a model refusal (e.g. below the surface, naming the argument)
/// or an integrator failure.
pub type PropagationError = IntegrationError<EnvError>;

/// Longest propagation accepted (s): 10 years.
pub const MAX_DURATION_S: f64 = 3.2e8;
/// Most output rows.
pub const MAX_ROWS: usize = 20_000_000;

/// The result of [`propagate`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Propagation {
    /// Output times (s from the epoch).
    pub t_s: Vec<f64>,
    /// States `[r_m; v_m_s]` (GCRF) at `t_s`.
    pub states: Vec<[f64; 6]>,
    /// Events in time order.
    pub events: Vec<Crossing>,
    /// Integrator counters.
    pub stats: Dop853Stats,
}

/// The output times of a `(duration, step)` pair (validated).
pub fn output_times(duration_s: f64, output_step_s: f64) -> Result<Vec<f64>, EnvError> {
    require_in_range("duration_s", duration_s, 0.0, MAX_DURATION_S, "s")?;
    require_finite("output_step_s", output_step_s)?;
    if output_step_s <= 0.0 {
        return Err(EnvError::OutOfRange {
            argument: "output_step_s",
            value: output_step_s,
            allowed: "(0, duration_s] s".into(),
        });
    }
    let n = (duration_s / output_step_s + 1e-9).floor();
    if n + 2.0 > MAX_ROWS as f64 {
        return Err(EnvError::OutOfRange {
            argument: "output_step_s",
            value: output_step_s,
            allowed: format!("≥ duration_s / {MAX_ROWS} s (at most {MAX_ROWS} rows)"),
        });
    }
    let mut t: Vec<f64> = (0..=n as usize).map(|k| k as f64 * output_step_s).collect();
    if let Some(last) = t.last_mut() {
        if (*last - duration_s).abs() <= 1e-9 {
            *last = duration_s;
        } else {
            t.push(duration_s);
        }
    }
    Ok(t)
}

/// Propagates `(r0, v0)` (GCRF, m and m/s, at the model's epoch) over `duration_s`,
/// calling `on_row(t_s, state)` at every output time, and returns the events found by
/// `events` (in time order) and the integrator counters.
pub fn propagate_with(
    model: &mut ForceModel,
    r0_m: &Vector3<f64>,
    v0_m_s: &Vector3<f64>,
    duration_s: f64,
    output_step_s: f64,
    events: &mut [EventFunction],
    integrator: Dop853Options,
    mut on_row: impl FnMut(f64, &[f64; 6]),
) -> Result<(Vec<Crossing>, Dop853Stats), PropagationError> {
    let model_err = IntegrationError::Model;
    for (name, x) in [("r0_m", r0_m), ("v0_m_s", v0_m_s)] {
        for c in x.iter() {
            require_finite(name, *c).map_err(model_err)?;
        }
    }
    let times = output_times(duration_s, output_step_s).map_err(model_err)?;
    let y0 = [r0_m.x, r0_m.y, r0_m.z, v0_m_s.x, v0_m_s.y, v0_m_s.z];
    // Refuse a bad initial state before anything else (names `r_m` / `alt_m`).
    model.accelerations(0.0, r0_m, v0_m_s).map_err(model_err)?;
    on_row(0.0, &y0);
    for ev in events.iter_mut() {
        ev.start(0.0, &y0);
    }
    let mut crossings = Vec::new();
    if duration_s == 0.0 {
        return Ok((crossings, Dop853Stats::default()));
    }
    let epoch = model.epoch();
    let edges = model.has_srp();
    let mut f = |t: f64, y: &[f64; 6]| model.derivative(t, y);
    let mut ig = Dop853::new(&mut f, 0.0, y0, duration_s, integrator)?;
    let mut next = 1;
    // Shadow edges (penumbra and umbra boundaries: kinks of the SRP acceleration) end a
    // step exactly, so the 8th-order formula never straddles one.
    let mut edge_sign = shadow_edges(epoch, 0.0, &y0).map(f64::signum);
    let mut seg_end = duration_s;
    let mut landing: Option<usize> = None;
    while ig.t() < duration_s {
        let (t0, y0) = (ig.t(), *ig.y());
        ig.step(&mut f, seg_end)?;
        let (t1, y1) = (ig.t(), *ig.y());
        let mut dense: Option<DenseStep<6>> = None;
        if edges {
            let g1 = shadow_edges(epoch, t1, &y1);
            if let Some(i) = landing.take().filter(|_| t1 == seg_end) {
                // Landed on the edge: from here on the function has the other sign.
                for (k, s) in edge_sign.iter_mut().enumerate() {
                    *s = if k == i { -*s } else { g1[k].signum() };
                }
                seg_end = duration_s;
            } else {
                let crossed: Vec<usize> = (0..2)
                    .filter(|&k| g1[k].signum() != edge_sign[k] && g1[k] != 0.0)
                    .collect();
                if !crossed.is_empty() {
                    let d = *dense.insert(ig.dense(&mut f)?);
                    let mut best: Option<(f64, usize)> = None;
                    for &k in &crossed {
                        let gk = |t: f64| shadow_edges(epoch, t, &d.eval(t))[k];
                        let tc = find_root(gk, (t0, gk(t0), t1, g1[k]));
                        if best.is_none_or(|(tb, _)| tc < tb) {
                            best = Some((tc, k));
                        }
                    }
                    if let Some((tc, k)) = best.filter(|(tc, _)| tc - t0 > 1e-3) {
                        // Roll back and integrate up to the edge.
                        ig.reset_to(&mut f, t0, y0)?;
                        seg_end = tc;
                        landing = Some(k);
                        continue;
                    }
                    for &k in &crossed {
                        edge_sign[k] = g1[k].signum();
                    }
                }
            }
        }
        for ev in events.iter_mut() {
            if let Some((kind, a, ga, b, gb)) = ev.check(t1, &y1) {
                let d = match dense {
                    Some(d) => d,
                    None => *dense.insert(ig.dense(&mut f)?),
                };
                crossings.push(ev.locate(&d, kind, (a, ga, b, gb)));
            }
        }
        while next < times.len() && times[next] <= t1 {
            let t = times[next];
            if t == t1 {
                on_row(t, &y1);
            } else {
                let d = match dense {
                    Some(d) => d,
                    None => *dense.insert(ig.dense(&mut f)?),
                };
                on_row(t, &d.eval(t));
            }
            next += 1;
        }
    }
    crossings.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    Ok((crossings, ig.stats()))
}

/// [`propagate_with`] collecting the rows.
pub fn propagate(
    model: &mut ForceModel,
    r0_m: &Vector3<f64>,
    v0_m_s: &Vector3<f64>,
    duration_s: f64,
    output_step_s: f64,
    events: &mut [EventFunction],
    integrator: Dop853Options,
) -> Result<Propagation, PropagationError> {
    let mut out = Propagation::default();
    let (events, stats) = propagate_with(
        model,
        r0_m,
        v0_m_s,
        duration_s,
        output_step_s,
        events,
        integrator,
        |t, y| {
            out.t_s.push(t);
            out.states.push(*y);
        },
    )?;
    out.events = events;
    out.stats = stats;
    Ok(out)
}

/// The whole chain from typed options: builds the model at `epoch` and propagates with
/// the options' integrator tolerances, no events.
pub fn propagate_options(
    opts: &ForceOptions,
    epoch: Epoch,
    r0_m: &Vector3<f64>,
    v0_m_s: &Vector3<f64>,
    duration_s: f64,
    output_step_s: f64,
) -> Result<Propagation, PropagationError> {
    let mut model = ForceModel::new(opts, epoch).map_err(IntegrationError::Model)?;
    propagate(
        &mut model,
        r0_m,
        v0_m_s,
        duration_s,
        output_step_s,
        &mut [],
        opts.integrator,
    )
}

/// The two shadow edge functions at `(t, y)`: penumbra (`shadow_function`) and umbra
/// (`umbra_function`) boundaries.
fn shadow_edges(epoch: Epoch, t: f64, y: &[f64; 6]) -> [f64; 2] {
    let r = Vector3::new(y[0], y[1], y[2]);
    let sun = sun_position_gcrf_m(epoch + Duration::from_seconds(t));
    [shadow_function(&r, &sun), umbra_function(&r, &sun)]
}

/// Eclipse entry/exit on the surface engineer's conical shadow function, with the Sun at
/// `epoch + t`.
pub fn eclipse_events(epoch: Epoch) -> EventFunction {
    EventFunction::eclipses(move |t, y| {
        let r = Vector3::new(y[0], y[1], y[2]);
        shadow_function(&r, &sun_position_gcrf_m(epoch + Duration::from_seconds(t)))
    })
}

/// GCRF → true equator and equinox of date at the model's epoch: the axes in which the
/// J2 mean elements are computed (the Earth's pole is 0.08° off GCRF z in 2015; using GCRF
/// z instead doubles the residual 2u ripple of the mean semi-major axis of the SSO, from
/// 27 m to 57 m peak to peak). Held fixed over a run (the pole moves 20″/yr).
pub fn equator_of_date(model: &ForceModel) -> Matrix3<f64> {
    precession_nutation_matrix(model.epoch())
}

/// Mean altitude `ā − R` (m) of a GCRF state: Kozai's J2 mean semi-major axis
/// ([`MeanElements`]) in the axes `to_equator` (see [`equator_of_date`]) minus the
/// reference radius; NaN for a non-elliptic state.
pub fn mean_altitude_m(
    mu_m3_s2: f64,
    re_m: f64,
    j2: f64,
    to_equator: &Matrix3<f64>,
    y: &[f64; 6],
) -> f64 {
    let r = to_equator * Vector3::new(y[0], y[1], y[2]);
    let v = to_equator * Vector3::new(y[3], y[4], y[5]);
    MeanElements::from_state(mu_m3_s2, re_m, j2, &r, &v)
        .map(|m| m.a_m - re_m)
        .unwrap_or(f64::NAN)
}

/// SPEC §8 keeping trigger: the mean altitude has fallen by `drop_m` below its value at
/// `y0` (`altitude_below`; `altitude_above` when it comes back up). The first-order mean
/// altitude keeps a ≈ ±13 m ripple at twice the orbital frequency (O(J2²)), so the trigger
/// can fire up to ≈ 13 m (≈ 4 h at 70 m/day) early.
pub fn mean_altitude_drop_event(model: &ForceModel, y0: &[f64; 6], drop_m: f64) -> EventFunction {
    let (mu, re, j2) = (model.mu_m3_s2(), model.re_m(), model.j2());
    let m = equator_of_date(model);
    let h0 = mean_altitude_m(mu, re, j2, &m, y0);
    EventFunction::altitude(move |_, y| mean_altitude_m(mu, re, j2, &m, y), h0 - drop_m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn output_times_include_both_ends() {
        assert_eq!(output_times(10.0, 5.0).unwrap(), vec![0.0, 5.0, 10.0]);
        assert_eq!(output_times(10.0, 4.0).unwrap(), vec![0.0, 4.0, 8.0, 10.0]);
        assert_eq!(output_times(0.0, 4.0).unwrap(), vec![0.0]);
        let t = output_times(86_400.0, 60.0).unwrap();
        assert_eq!(t.len(), 1441);
        assert_eq!(*t.last().unwrap(), 86_400.0);
        assert!(
            output_times(10.0, 0.0)
                .unwrap_err()
                .to_string()
                .contains("output_step_s")
        );
        assert!(
            output_times(-1.0, 1.0)
                .unwrap_err()
                .to_string()
                .contains("duration_s")
        );
    }
}
