//! `gnc propagate FILE`: an orbit-only scenario (TOML) propagated with the full force
//! model and logged to MCAP (SPEC §8: the SSO's decay, node and inclination histories).
//!
//! ```toml
//! name = "eo_orbit_decay"
//! [orbit]                       # circular orbit from elements (SPEC §8)
//! epoch_utc = "2015-01-22T08:00:00Z"
//! altitude_m = 600000.0         # above R = 6378137 m
//! inclination_deg = 97.8
//! raan_deg = 331.36
//! arg_latitude_deg = 0.0
//! duration_s = 864000.0
//! output_step_s = 60.0
//! [forces]                      # exactly the `forces` mapping of gnc.env.propagate
//! degree = 8
//! [events]
//! nodes = true
//! eclipses = true
//! altitude_drop_m = 75.0        # SPEC §8 keeping trigger (mean altitude)
//! ```
//!
//! MCAP topics: `/orbit/state` (`t_s`, `r_gcrf_m`, `v_gcrf_m_s`), `/orbit/elements`
//! (osculating `a_m`, `e`, `i_deg`, `raan_deg`, `arg_latitude_deg` in GCRF; Kozai mean
//! `mean_a_m`, `mean_i_deg`, `mean_raan_deg`, `mean_altitude_m` in the true equator and
//! equinox of the epoch, see [`equator_of_date`]), `/orbit/events` (`t_s`, `kind`,
//! `r_gcrf_m`), `/orbit/accelerations` (m/s², GCRF: `central`, `harmonics`, `sun`, `moon`,
//! `drag`, `srp`). Log time = epoch-relative seconds in ns.
use super::elements::{KeplerianElements, MeanElements};
use super::events::EventFunction;
use super::force_model::ForceModel;
use super::options::ForceOptions;
use super::propagate::{eclipse_events, equator_of_date, mean_altitude_drop_event, propagate_with};
use crate::env::error::{EnvError, require_in_range};
use crate::env::frames::parse_utc;
use crate::env::kepler::circular_orbit_state;
use crate::log::mcap_log::{FieldKind, McapLog};
use nalgebra::Vector3;
use serde::Serialize;
use serde_json::Value;
use std::path::{Path, PathBuf};

/// Reference radius for `altitude_m` (WGS84 equatorial radius, m).
pub const ALTITUDE_REFERENCE_M: f64 = 6_378_137.0;

/// What a run reports.
#[derive(Clone, Debug, Serialize)]
pub struct OrbitRunSummary {
    /// Scenario name.
    pub name: String,
    /// MCAP file written.
    pub mcap_path: String,
    /// Rows logged.
    pub rows: usize,
    /// Events found (kind, t_s).
    pub events: Vec<(String, f64)>,
    /// Least-squares slope of the mean altitude (m/day).
    pub mean_altitude_rate_m_day: f64,
    /// Least-squares slope of the mean node (deg/day).
    pub mean_raan_rate_deg_day: f64,
    /// Integrator right-hand-side evaluations.
    pub evaluations: u64,
    /// Wall-clock time of the propagation (s).
    pub wall_time_s: f64,
}

fn bad(argument: &'static str, why: impl Into<String>) -> String {
    format!("`{argument}`: {}", why.into())
}

fn get_f64(map: &serde_json::Map<String, Value>, key: &'static str) -> Result<f64, String> {
    map.get(key)
        .ok_or_else(|| bad(key, "missing"))?
        .as_f64()
        .ok_or_else(|| bad(key, "expected a number"))
}

#[derive(Serialize, Clone, Copy)]
struct StateMsg {
    t_s: f64,
    r_gcrf_m: [f64; 3],
    v_gcrf_m_s: [f64; 3],
}

#[derive(Serialize, Clone, Copy)]
struct ElementsMsg {
    t_s: f64,
    a_m: f64,
    e: f64,
    i_deg: f64,
    raan_deg: f64,
    arg_latitude_deg: f64,
    mean_a_m: f64,
    mean_i_deg: f64,
    mean_raan_deg: f64,
    mean_altitude_m: f64,
}

#[derive(Serialize, Clone, Copy)]
struct AccelMsg {
    t_s: f64,
    central: [f64; 3],
    harmonics: [f64; 3],
    sun: [f64; 3],
    moon: [f64; 3],
    drag: [f64; 3],
    srp: [f64; 3],
}

#[derive(Serialize)]
struct EventMsg<'a> {
    t_s: f64,
    kind: &'a str,
    r_gcrf_m: [f64; 3],
}

fn arr(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn slope(t: &[f64], x: &[f64]) -> f64 {
    let n = t.len() as f64;
    if t.len() < 2 {
        return 0.0;
    }
    let (mt, mx) = (t.iter().sum::<f64>() / n, x.iter().sum::<f64>() / n);
    let num: f64 = t.iter().zip(x).map(|(a, b)| (a - mt) * (b - mx)).sum();
    let den: f64 = t.iter().map(|a| (a - mt).powi(2)).sum();
    num / den
}

/// Parses and runs the scenario at `path`, writing `<out_dir>/run.mcap` and
/// `<out_dir>/summary.json` (`out_dir` default `out/<name>`). Errors name the file and the
/// offending key.
pub fn run_orbit_scenario(path: &Path, out_dir: Option<&Path>) -> Result<OrbitRunSummary, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let toml_value: toml::Value =
        toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let doc = serde_json::to_value(&toml_value).map_err(|e| format!("{}: {e}", path.display()))?;
    let ctx = |e: String| format!("{}: {e}", path.display());
    let top = doc
        .as_object()
        .ok_or_else(|| ctx("expected a table".into()))?;
    for k in top.keys() {
        if !matches!(k.as_str(), "name" | "orbit" | "forces" | "events") {
            return Err(ctx(EnvError::UnknownKey {
                what: "section",
                key: k.clone(),
                allowed: "name, orbit, forces, events".into(),
            }
            .to_string()));
        }
    }
    let name = top
        .get("name")
        .and_then(Value::as_str)
        .unwrap_or("orbit")
        .to_string();
    let orbit = top
        .get("orbit")
        .and_then(Value::as_object)
        .ok_or_else(|| ctx(bad("orbit", "missing [orbit] table")))?;
    const ORBIT_KEYS: &str = "epoch_utc, altitude_m, inclination_deg, raan_deg, \
                              arg_latitude_deg, duration_s, output_step_s";
    for k in orbit.keys() {
        if !ORBIT_KEYS.split(", ").any(|a| a == k) {
            return Err(ctx(EnvError::UnknownKey {
                what: "orbit key",
                key: k.clone(),
                allowed: ORBIT_KEYS.into(),
            }
            .to_string()));
        }
    }
    let epoch_text = orbit
        .get("epoch_utc")
        .and_then(Value::as_str)
        .ok_or_else(|| ctx(bad("orbit.epoch_utc", "missing (UTC ISO-8601 string)")))?;
    let epoch = parse_utc("orbit.epoch_utc", epoch_text).map_err(|e| ctx(e.to_string()))?;
    let num = |k: &'static str| get_f64(orbit, k).map_err(ctx);
    let env = |r: Result<f64, EnvError>| r.map_err(|e| ctx(e.to_string()));
    let alt = env(require_in_range(
        "orbit.altitude_m",
        num("altitude_m")?,
        1.0e5,
        1.0e8,
        "m",
    ))?;
    let inc = env(require_in_range(
        "orbit.inclination_deg",
        num("inclination_deg")?,
        0.0,
        180.0,
        "deg",
    ))?;
    let raan = env(require_in_range(
        "orbit.raan_deg",
        num("raan_deg")?,
        -360.0,
        360.0,
        "deg",
    ))?;
    let u = env(require_in_range(
        "orbit.arg_latitude_deg",
        orbit
            .get("arg_latitude_deg")
            .and_then(Value::as_f64)
            .unwrap_or(0.0),
        -360.0,
        360.0,
        "deg",
    ))?;
    let duration = num("duration_s")?;
    let step = num("output_step_s")?;
    let empty = Value::Object(serde_json::Map::new());
    let forces = top.get("forces").unwrap_or(&empty);
    let opts = ForceOptions::from_json(forces).map_err(|e| ctx(e.to_string()))?;
    let mut model = ForceModel::new(&opts, epoch).map_err(|e| ctx(e.to_string()))?;
    let (r0, v0) = circular_orbit_state(
        model.mu_m3_s2(),
        ALTITUDE_REFERENCE_M + alt,
        inc.to_radians(),
        raan.to_radians(),
        u.to_radians(),
    );
    let y0 = [r0.x, r0.y, r0.z, v0.x, v0.y, v0.z];
    let mut events: Vec<EventFunction> = Vec::new();
    if let Some(ev) = top.get("events") {
        let ev = ev
            .as_object()
            .ok_or_else(|| ctx(bad("events", "expected a table")))?;
        for (k, v) in ev {
            match k.as_str() {
                "nodes" if v.as_bool() == Some(true) => events.push(EventFunction::nodes()),
                "eclipses" if v.as_bool() == Some(true) => events.push(eclipse_events(epoch)),
                "nodes" | "eclipses" => {}
                "altitude_drop_m" => {
                    let d = env(require_in_range(
                        "events.altitude_drop_m",
                        v.as_f64().unwrap_or(f64::NAN),
                        0.0,
                        1.0e6,
                        "m",
                    ))?;
                    events.push(mean_altitude_drop_event(&model, &y0, d));
                }
                other => {
                    return Err(ctx(EnvError::UnknownKey {
                        what: "event",
                        key: other.into(),
                        allowed: "nodes, eclipses, altitude_drop_m".into(),
                    }
                    .to_string()));
                }
            }
        }
    }
    let out_dir: PathBuf =
        out_dir.map_or_else(|| PathBuf::from("out").join(&name), Path::to_path_buf);
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let mcap_path = out_dir.join("run.mcap");
    let mut log = McapLog::create(&mcap_path).map_err(|e| e.to_string())?;
    use FieldKind::{Scalar, Text, Vec3};
    let add = |log: &mut McapLog, topic: &str, title: &str, fields: &[(&str, FieldKind)]| {
        log.add_fields_channel(topic, title, fields)
            .map_err(|e| e.to_string())
    };
    let ch_state = add(
        &mut log,
        "/orbit/state",
        "OrbitState",
        &[("t_s", Scalar), ("r_gcrf_m", Vec3), ("v_gcrf_m_s", Vec3)],
    )?;
    let ch_el = add(
        &mut log,
        "/orbit/elements",
        "OrbitElements",
        &[
            ("t_s", Scalar),
            ("a_m", Scalar),
            ("e", Scalar),
            ("i_deg", Scalar),
            ("raan_deg", Scalar),
            ("arg_latitude_deg", Scalar),
            ("mean_a_m", Scalar),
            ("mean_i_deg", Scalar),
            ("mean_raan_deg", Scalar),
            ("mean_altitude_m", Scalar),
        ],
    )?;
    let ch_ev = add(
        &mut log,
        "/orbit/events",
        "OrbitEvent",
        &[("t_s", Scalar), ("kind", Text), ("r_gcrf_m", Vec3)],
    )?;
    let ch_acc = add(
        &mut log,
        "/orbit/accelerations",
        "OrbitAccelerations",
        &[
            ("t_s", Scalar),
            ("central", Vec3),
            ("harmonics", Vec3),
            ("sun", Vec3),
            ("moon", Vec3),
            ("drag", Vec3),
            ("srp", Vec3),
        ],
    )?;
    let mut logger = model.clone();
    let (mu, re, j2) = (model.mu_m3_s2(), model.re_m(), model.j2());
    let to_equator = equator_of_date(&model);
    let mut log_err: Option<String> = None;
    let (mut ts, mut hs, mut raans) = (Vec::new(), Vec::new(), Vec::new());
    let started = std::time::Instant::now();
    let result = propagate_with(
        &mut model,
        &r0,
        &v0,
        duration,
        step,
        &mut events,
        opts.integrator,
        |t, y| {
            if log_err.is_some() {
                return;
            }
            let r = Vector3::new(y[0], y[1], y[2]);
            let v = Vector3::new(y[3], y[4], y[5]);
            let ns = (t * 1e9).round() as u64;
            let mut write = || -> Result<(), String> {
                log.write_deferred(
                    ch_state,
                    ns,
                    &StateMsg {
                        t_s: t,
                        r_gcrf_m: arr(&r),
                        v_gcrf_m_s: arr(&v),
                    },
                )
                .map_err(|e| e.to_string())?;
                let osc = KeplerianElements::from_state(mu, &r, &v).map_err(|e| e.to_string())?;
                let mean =
                    MeanElements::from_state(mu, re, j2, &(to_equator * r), &(to_equator * v))
                        .map_err(|e| e.to_string())?;
                log.write_deferred(
                    ch_el,
                    ns,
                    &ElementsMsg {
                        t_s: t,
                        a_m: osc.a_m,
                        e: osc.e,
                        i_deg: osc.i_rad.to_degrees(),
                        raan_deg: osc.raan_rad.to_degrees(),
                        arg_latitude_deg: osc.arg_latitude_rad().to_degrees(),
                        mean_a_m: mean.a_m,
                        mean_i_deg: mean.i_rad.to_degrees(),
                        mean_raan_deg: mean.raan_rad.to_degrees(),
                        mean_altitude_m: mean.a_m - re,
                    },
                )
                .map_err(|e| e.to_string())?;
                ts.push(t);
                hs.push(mean.a_m - re);
                raans.push(mean.raan_rad);
                let a = logger.accelerations(t, &r, &v).map_err(|e| e.to_string())?;
                log.write_deferred(
                    ch_acc,
                    ns,
                    &AccelMsg {
                        t_s: t,
                        central: arr(&a.central),
                        harmonics: arr(&a.harmonics),
                        sun: arr(&a.sun),
                        moon: arr(&a.moon),
                        drag: arr(&a.drag),
                        srp: arr(&a.srp),
                    },
                )
                .map_err(|e| e.to_string())
            };
            if let Err(e) = write() {
                log_err = Some(e);
            }
        },
    );
    let wall = started.elapsed().as_secs_f64();
    if let Some(e) = log_err {
        return Err(format!("{}: {e}", mcap_path.display()));
    }
    let (crossings, stats) = result.map_err(|e| ctx(e.to_string()))?;
    for c in &crossings {
        log.write(
            ch_ev,
            (c.t_s * 1e9).round() as u64,
            &EventMsg {
                t_s: c.t_s,
                kind: c.kind.name(),
                r_gcrf_m: [c.state[0], c.state[1], c.state[2]],
            },
        )
        .map_err(|e| e.to_string())?;
    }
    log.finish().map_err(|e| e.to_string())?;
    // Unwrap the node for its rate.
    let mut unwrapped = Vec::with_capacity(raans.len());
    let mut prev: Option<f64> = None;
    for mut x in raans {
        if let Some(p) = prev {
            x += (std::f64::consts::TAU) * ((p - x) / std::f64::consts::TAU).round();
        }
        prev = Some(x);
        unwrapped.push(x);
    }
    let summary = OrbitRunSummary {
        name,
        mcap_path: mcap_path.display().to_string(),
        rows: ts.len(),
        events: crossings
            .iter()
            .map(|c| (c.kind.name().to_string(), c.t_s))
            .collect(),
        mean_altitude_rate_m_day: slope(&ts, &hs) * 86_400.0,
        mean_raan_rate_deg_day: slope(&ts, &unwrapped).to_degrees() * 86_400.0,
        evaluations: stats.evaluations,
        wall_time_s: wall,
    };
    let json = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    std::fs::write(out_dir.join("summary.json"), json + "\n")
        .map_err(|e| format!("{}: {e}", out_dir.display()))?;
    Ok(summary)
}
