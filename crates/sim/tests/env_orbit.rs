//! Orbit propagation (issue 5, SPEC §7–§8): DOP853 against the closed-form two-body
//! solution and conservation laws; the SSO of SPEC §8 against satkit 0.24.1 (reference
//! values generated offline by `tools/reference/orbit_satkit.py`); the J2 node rate against
//! its closed form; events; the EO decay figure (printed, with its assumptions).
use hifitime::Epoch;
use nalgebra::Vector3;
use serde_json::Value;
use sim::env::frames::{EarthOrientation, parse_utc};
use sim::env::orbit::{
    Dop853, Dop853Options, EventFunction, EventKind, ForceModel, ForceOptions, MeanElements,
    eclipse_events, mean_altitude_drop_event, propagate,
};
use std::convert::Infallible;
use std::f64::consts::{PI, TAU};

const REF: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/orbit_satkit.json"
));

fn reference() -> Value {
    serde_json::from_str(REF).unwrap()
}

fn vec3(v: &Value) -> Vector3<f64> {
    Vector3::new(
        v[0].as_f64().unwrap(),
        v[1].as_f64().unwrap(),
        v[2].as_f64().unwrap(),
    )
}

fn epoch() -> Epoch {
    parse_utc("epoch", "2015-01-22T08:00:00Z").unwrap()
}

/// Independent two-body solution: Kepler's equation by Newton, perifocal → inertial by
/// explicit rotations (Ω, i, ω).
fn kepler_state(mu: f64, a: f64, e: f64, inc: f64, raan: f64, argp: f64, m: f64) -> [f64; 6] {
    let mut ea = if e < 0.8 { m } else { PI };
    for _ in 0..50 {
        ea -= (ea - e * ea.sin() - m) / (1.0 - e * ea.cos());
    }
    let n = (mu / a.powi(3)).sqrt();
    let b = a * (1.0 - e * e).sqrt();
    let (se, ce) = ea.sin_cos();
    let (x, y) = (a * (ce - e), b * se);
    let d = 1.0 - e * ce;
    let (vx, vy) = (-a * n * se / d, b * n * ce / d);
    let rot = |x: f64, y: f64| {
        let (so, co) = raan.sin_cos();
        let (si, ci) = inc.sin_cos();
        let (sw, cw) = argp.sin_cos();
        let (x1, y1) = (cw * x - sw * y, sw * x + cw * y);
        let (y2, z2) = (ci * y1, si * y1);
        (co * x1 - so * y2, so * x1 + co * y2, z2)
    };
    let (rx, ry, rz) = rot(x, y);
    let (wx, wy, wz) = rot(vx, vy);
    [rx, ry, rz, wx, wy, wz]
}

/// 10 orbits of an e = 0.1 orbit at rtol 1e-12: position error vs the closed form, and
/// the energy / angular momentum drift.
#[test]
fn ten_kepler_orbits_match_the_closed_form() {
    let mu = 3.986004418e14;
    let (a, e, inc, raan, argp) = (7.5e6, 0.1, 0.9, 2.0, 0.7);
    let y0 = kepler_state(mu, a, e, inc, raan, argp, 0.0);
    let period = TAU * (a.powi(3) / mu).sqrt();
    let t_end = 10.0 * period;
    let mut f = |_t: f64, y: &[f64; 6]| -> Result<[f64; 6], Infallible> {
        let r2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
        let k = -mu / (r2 * r2.sqrt());
        Ok([y[3], y[4], y[5], k * y[0], k * y[1], k * y[2]])
    };
    let opts = Dop853Options {
        rtol: 1e-12,
        atol: 1e-9,
        ..Dop853Options::default()
    };
    let mut ig = Dop853::new(&mut f, 0.0, y0, t_end, opts).unwrap();
    let energy = |y: &[f64; 6]| {
        let r = (y[0] * y[0] + y[1] * y[1] + y[2] * y[2]).sqrt();
        0.5 * (y[3] * y[3] + y[4] * y[4] + y[5] * y[5]) - mu / r
    };
    let ang = |y: &[f64; 6]| Vector3::new(y[0], y[1], y[2]).cross(&Vector3::new(y[3], y[4], y[5]));
    let (e0, h0) = (energy(&y0), ang(&y0));
    let (mut de, mut dh): (f64, f64) = (0.0, 0.0);
    let mut worst_mid: f64 = 0.0;
    while ig.t() < t_end {
        ig.step(&mut f, t_end).unwrap();
        de = de.max(((energy(ig.y()) - e0) / e0).abs());
        dh = dh.max((ang(ig.y()) - h0).norm() / h0.norm());
        // Dense output at mid-step against the closed form.
        let tm = 0.5 * (ig.t_old() + ig.t());
        let d = ig.dense(&mut f).unwrap();
        let ym = d.eval(tm);
        let n = (mu / a.powi(3)).sqrt();
        let exact = kepler_state(mu, a, e, inc, raan, argp, n * tm);
        worst_mid = worst_mid.max(
            ((ym[0] - exact[0]).powi(2) + (ym[1] - exact[1]).powi(2) + (ym[2] - exact[2]).powi(2))
                .sqrt(),
        );
    }
    let n = (mu / a.powi(3)).sqrt();
    let exact = kepler_state(mu, a, e, inc, raan, argp, n * t_end);
    let y = ig.y();
    let err =
        ((y[0] - exact[0]).powi(2) + (y[1] - exact[1]).powi(2) + (y[2] - exact[2]).powi(2)).sqrt();
    println!(
        "Kepler 10 orbits rtol 1e-12: |Δr| = {err:.3e} m, dense mid-step max {worst_mid:.3e} m, \
         |ΔE/E| = {de:.1e}, |Δh|/h = {dh:.1e}, {:?}",
        ig.stats()
    );
    assert!(err < 1e-2, "{err}");
    assert!(worst_mid < 1e-2, "{worst_mid}");
    assert!(de < 1e-11 && dh < 1e-11, "{de:e} {dh:e}");
}

struct Case {
    forces: Value,
    rows: Vec<(f64, [f64; 6])>,
}

fn case(name: &str) -> Case {
    let r = reference();
    let c = r["cases"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["case"] == name)
        .unwrap();
    let mut forces = serde_json::json!({
        "degree": c["degree"], "order": c["order"], "sun": c["sun"], "moon": c["moon"],
        "space_weather": {"f107": 150, "f107a": 150, "ap": 4},
        "tolerance": {"rtol": 1e-13, "atol": 1e-7},
    });
    let cd = c["cd_a_over_m"].as_f64().unwrap();
    if cd > 0.0 {
        forces["drag"] = serde_json::json!({ "cd_a_over_m": cd });
    }
    let cr = c["cr_a_over_m"].as_f64().unwrap();
    if cr > 0.0 {
        forces["srp"] = serde_json::json!({ "cr_a_over_m": cr });
    }
    let rows = c["rows_t_r_v"]
        .as_array()
        .unwrap()
        .iter()
        .map(|row| {
            let v: Vec<f64> = row
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            (v[0], [v[1], v[2], v[3], v[4], v[5], v[6]])
        })
        .collect();
    Case { forces, rows }
}

/// satkit's EOP at the epoch (UT1 − UTC and the pole), so both sides rotate the Earth alike.
fn satkit_eop() -> EarthOrientation {
    let r = reference();
    let e = &r["eop_at_epoch"];
    let as2rad = PI / 180.0 / 3600.0;
    EarthOrientation::new(
        e["dut1_s"].as_f64().unwrap(),
        e["xp_arcsec"].as_f64().unwrap() * as2rad,
        e["yp_arcsec"].as_f64().unwrap() * as2rad,
    )
    .unwrap()
}

/// Largest position difference (m) to satkit over one day of the case, with our model.
fn max_diff_to_satkit(name: &str) -> f64 {
    let c = case(name);
    let r = reference();
    let opts = ForceOptions::from_json(&c.forces).unwrap();
    let mut model = ForceModel::with_eop(&opts, epoch(), satkit_eop()).unwrap();
    let out = propagate(
        &mut model,
        &vec3(&r["r0_m"]),
        &vec3(&r["v0_m_s"]),
        86_400.0,
        600.0,
        &mut [],
        opts.integrator,
    )
    .unwrap();
    assert_eq!(out.t_s.len(), c.rows.len());
    let mut worst: f64 = 0.0;
    for ((t, y), (tr, yr)) in out.t_s.iter().zip(&out.states).zip(&c.rows) {
        assert_eq!(t, tr);
        let d = ((y[0] - yr[0]).powi(2) + (y[1] - yr[1]).powi(2) + (y[2] - yr[2]).powi(2)).sqrt();
        worst = worst.max(d);
    }
    println!(
        "{name}: max |Δr| vs satkit over 1 day = {worst:.3} m ({:?})",
        out.stats
    );
    worst
}

#[test]
fn sso_point_mass_matches_satkit() {
    assert!(max_diff_to_satkit("point_mass") < 0.01);
}

/// Issue 5: J2 only ≤ 1 m over one day.
#[test]
fn sso_j2_only_matches_satkit_to_1_m() {
    assert!(max_diff_to_satkit("j2") < 1.0);
}

/// 8×8 EGM96 + Sun + Moon (no surface forces): isolates our analytic ephemerides.
#[test]
fn sso_gravity_and_third_bodies_match_satkit() {
    assert!(max_diff_to_satkit("gravity8_sun_moon") < 1.0);
}

/// Issue 5: full model (8×8, Sun, Moon, drag 0.11 m²/kg, SRP 0.06 m²/kg) ≤ 200 m.
#[test]
fn sso_full_model_matches_satkit_to_200_m() {
    assert!(max_diff_to_satkit("full") < 200.0);
}

/// Mean elements over one day of J2-only: the node drifts at the closed-form J2 rate
/// `−1.5 n J2 (R/p)² cos i` (≈ +0.99°/day for the SSO) and the mean semi-major axis stays
/// flat (its ripple is a small fraction of the 9.3 km osculating one).
#[test]
fn sso_node_drift_and_mean_semi_major_axis() {
    let r = reference();
    let opts = ForceOptions::from_json(&serde_json::json!({"degree": 2, "order": 0})).unwrap();
    let mut model = ForceModel::new(&opts, epoch()).unwrap();
    let out = propagate(
        &mut model,
        &vec3(&r["r0_m"]),
        &vec3(&r["v0_m_s"]),
        86_400.0,
        60.0,
        &mut [],
        opts.integrator,
    )
    .unwrap();
    let (mu, re, j2) = (model.mu_m3_s2(), model.re_m(), model.j2());
    let to_eq = sim::env::orbit::equator_of_date(&model);
    let mean: Vec<MeanElements> = out
        .states
        .iter()
        .map(|y| {
            MeanElements::from_state(
                mu,
                re,
                j2,
                &(to_eq * Vector3::new(y[0], y[1], y[2])),
                &(to_eq * Vector3::new(y[3], y[4], y[5])),
            )
            .unwrap()
        })
        .collect();
    let osc_a: Vec<f64> = out
        .states
        .iter()
        .map(|y| {
            let rr = Vector3::new(y[0], y[1], y[2]).norm();
            let v2 = y[3] * y[3] + y[4] * y[4] + y[5] * y[5];
            1.0 / (2.0 / rr - v2 / mu)
        })
        .collect();
    let span = |x: &[f64]| {
        x.iter().cloned().fold(f64::MIN, f64::max) - x.iter().cloned().fold(f64::MAX, f64::min)
    };
    let a_mean: Vec<f64> = mean.iter().map(|m| m.a_m).collect();
    let (osc_span, mean_span) = (span(&osc_a), span(&a_mean));
    // Node drift: least-squares slope of the unwrapped mean node.
    let raan: Vec<f64> = mean
        .iter()
        .scan(None::<f64>, |prev, m| {
            let mut x = m.raan_rad;
            if let Some(p) = *prev {
                while x - p > PI {
                    x -= TAU;
                }
                while x - p < -PI {
                    x += TAU;
                }
            }
            *prev = Some(x);
            Some(x)
        })
        .collect();
    let n = raan.len() as f64;
    let (st, sx) = (
        out.t_s.iter().sum::<f64>() / n,
        raan.iter().sum::<f64>() / n,
    );
    let slope = out
        .t_s
        .iter()
        .zip(&raan)
        .map(|(t, x)| (t - st) * (x - sx))
        .sum::<f64>()
        / out.t_s.iter().map(|t| (t - st).powi(2)).sum::<f64>();
    let deg_day = slope.to_degrees() * 86_400.0;
    let m0 = &mean[0];
    let closed = sim::env::orbit::j2_raan_rate_rad_s(mu, re, j2, m0.a_m, 0.0, m0.i_rad)
        .to_degrees()
        * 86_400.0;
    println!(
        "J2 SSO: mean node rate {deg_day:.5} °/day (closed form {closed:.5}); osculating a \
         span {osc_span:.1} m, mean a span {mean_span:.2} m"
    );
    assert!(
        (deg_day - closed).abs() < 0.01 * closed.abs(),
        "{deg_day} vs {closed}"
    );
    assert!((deg_day - 0.99).abs() < 0.03, "{deg_day}");
    assert!(
        osc_span > 15_000.0 && mean_span < 0.01 * osc_span,
        "{osc_span} {mean_span}"
    );
}

/// Node crossings and eclipses over one day of the SSO: ≈ 15 orbits → 15 ascending and 15
/// descending nodes at z = 0 with the right sign of v_z; eclipse entries/exits alternate,
/// sit on the zero of the shadow function, with ≈ 35 min eclipses (January, β ≈ 30°?).
#[test]
fn sso_events_nodes_and_eclipses() {
    let r = reference();
    let opts = ForceOptions::from_json(&serde_json::json!({"degree": 2, "order": 0})).unwrap();
    let mut model = ForceModel::new(&opts, epoch()).unwrap();
    let (r0, v0) = (vec3(&r["r0_m"]), vec3(&r["v0_m_s"]));
    let y0 = [r0.x, r0.y, r0.z, v0.x, v0.y, v0.z];
    let mut evs = vec![
        EventFunction::nodes(),
        eclipse_events(epoch()),
        mean_altitude_drop_event(&model, &y0, 75.0),
    ];
    let out = propagate(
        &mut model,
        &r0,
        &v0,
        86_400.0,
        600.0,
        &mut evs,
        opts.integrator,
    )
    .unwrap();
    let count = |k| out.events.iter().filter(|c| c.kind == k).count();
    let (asc, desc) = (
        count(EventKind::AscendingNode),
        count(EventKind::DescendingNode),
    );
    let (entry, exit) = (
        count(EventKind::EclipseEntry),
        count(EventKind::EclipseExit),
    );
    println!(
        "1 day: {asc} ascending, {desc} descending nodes, {entry} eclipse entries, {exit} exits"
    );
    assert!(
        (14..=15).contains(&asc) && (14..=15).contains(&desc),
        "{asc} {desc}"
    );
    for c in &out.events {
        match c.kind {
            EventKind::AscendingNode => assert!(c.state[2].abs() < 0.05 && c.state[5] > 0.0),
            EventKind::DescendingNode => assert!(c.state[2].abs() < 0.05 && c.state[5] < 0.0),
            _ => {}
        }
    }
    // J2 alone does not decay the orbit: no altitude trigger.
    assert_eq!(count(EventKind::AltitudeBelow), 0);
    // Nodal period ≈ 5800 s.
    let asc_t: Vec<f64> = out
        .events
        .iter()
        .filter(|c| c.kind == EventKind::AscendingNode)
        .map(|c| c.t_s)
        .collect();
    let period = (asc_t[asc_t.len() - 1] - asc_t[0]) / (asc_t.len() - 1) as f64;
    assert!((5700.0..5900.0).contains(&period), "{period}");
    if entry > 0 {
        assert!((entry as i64 - exit as i64).abs() <= 1);
        let sun = |t: f64| sim::env::ephemeris::sun_position_gcrf_m(model.epoch_at(t));
        for c in out
            .events
            .iter()
            .filter(|c| matches!(c.kind, EventKind::EclipseEntry | EventKind::EclipseExit))
        {
            let rr = Vector3::new(c.state[0], c.state[1], c.state[2]);
            let s = sim::env::surface::shadow_function(&rr, &sun(c.t_s));
            // 1 µs of motion changes the angle by ~ 1e-9 rad.
            assert!(s.abs() < 1e-7, "{s}");
        }
    }
}

/// EO's finding (SPEC §8): the SSO's radius falls by 13.5 m/day. Our models: the decay of
/// the mean semi-major axis over 2 days for the stated assumptions, printed; the test
/// checks the physics, not EO's number: drag decays the orbit, more with more area.
#[test]
fn eo_decay_rate_under_drag() {
    let r = reference();
    let (r0, v0) = (vec3(&r["r0_m"]), vec3(&r["v0_m_s"]));
    let decay = |cd_a_m: f64, f107: f64, f107a: f64, ap: f64| {
        let forces = serde_json::json!({"degree": 8, "order": 8, "sun": true, "moon": true,
            "drag": {"cd_a_over_m": cd_a_m}, "srp": {"cr_a_over_m": 0.06},
            "space_weather": {"f107": f107, "f107a": f107a, "ap": ap}});
        let opts = ForceOptions::from_json(&forces).unwrap();
        let mut model = ForceModel::new(&opts, epoch()).unwrap();
        let days = 2.0;
        let out = propagate(
            &mut model,
            &r0,
            &v0,
            days * 86_400.0,
            60.0,
            &mut [],
            opts.integrator,
        )
        .unwrap();
        let (mu, re, j2) = (model.mu_m3_s2(), model.re_m(), model.j2());
        let to_eq = sim::env::orbit::equator_of_date(&model);
        // Ranking: mean |a| of each perturbation and its secular da/dt = (2a²/μ) v·a_p
        // (Gauss), averaged over the run (not printed for the harmonics: their osculating
        // da/dt oscillates at 2u with ≈ 20 m/s amplitude and does not average out over a
        // non-integer number of orbits).
        let mut mag = [0.0f64; 5];
        let mut dadt = [0.0f64; 5];
        for (t, y) in out.t_s.iter().zip(&out.states) {
            let rr = Vector3::new(y[0], y[1], y[2]);
            let vv = Vector3::new(y[3], y[4], y[5]);
            let acc = model.accelerations(*t, &rr, &vv).unwrap();
            let a_osc = 1.0 / (2.0 / rr.norm() - vv.norm_squared() / mu);
            for (k, ap) in [acc.harmonics, acc.drag, acc.sun, acc.moon, acc.srp]
                .iter()
                .enumerate()
            {
                mag[k] += ap.norm() / out.t_s.len() as f64;
                dadt[k] += 2.0 * a_osc * a_osc / mu * vv.dot(ap) / out.t_s.len() as f64 * 86_400.0;
            }
        }
        println!(
            "  cd_a/m {cd_a_m:.3}: mean |a| (m/s²) harmonics {:.2e}, drag {:.2e}, sun {:.2e}, \
             moon {:.2e}, srp {:.2e}; secular da/dt (m/day) drag {:.2}, sun {:.3}, \
             moon {:.3}, srp {:.3}",
            mag[0], mag[1], mag[2], mag[3], mag[4], dadt[1], dadt[2], dadt[3], dadt[4]
        );
        let h: Vec<f64> = out
            .states
            .iter()
            .map(|y| sim::env::orbit::mean_altitude_m(mu, re, j2, &to_eq, y))
            .collect();
        let n = h.len() as f64;
        let (st, sh) = (out.t_s.iter().sum::<f64>() / n, h.iter().sum::<f64>() / n);
        let slope = out
            .t_s
            .iter()
            .zip(&h)
            .map(|(t, x)| (t - st) * (x - sh))
            .sum::<f64>()
            / out.t_s.iter().map(|t| (t - st).powi(2)).sum::<f64>();
        slope * 86_400.0
    };
    // EO: 1000 kg, panels 50 m² face-on to the flow, Cd 2.2 → C_d A/m = 0.11 m²/kg;
    // January 2015 activity (CelesTrak SW-All: F10.7(Jan 21) = 123.9, F10.7a = 142.7,
    // Ap(Jan 22) = 12), and the issue's round numbers 140/140/10.
    let d_face = decay(0.11, 123.9, 142.7, 12.0);
    let d_round = decay(0.11, 140.0, 140.0, 10.0);
    let d_avg = decay(0.11 * 2.0 / PI, 123.9, 142.7, 12.0);
    println!(
        "EO decay (mean altitude, m/day): face-on 50 m² {d_face:.2} (SW-All Jan 2015), \
         {d_round:.2} (140/140/10); orbit-averaged Sun-tracking panels (2/π · 50 m²) {d_avg:.2}"
    );
    assert!(d_face < 0.0 && d_avg < 0.0 && d_face < d_avg);
}

/// `gnc propagate FILE`: one nodal period of the SSO → MCAP with the four topics, one row
/// per output step, the events, and located errors for unknown keys.
#[test]
fn orbit_scenario_writes_the_mcap_topics() {
    let dir = std::env::temp_dir().join(format!("gnc_orbit_scenario_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let toml = dir.join("s.toml");
    std::fs::write(
        &toml,
        r#"name = "sso_one_orbit"
[orbit]
epoch_utc = "2015-01-22T08:00:00Z"
altitude_m = 600000.0
inclination_deg = 97.8
raan_deg = 331.36
duration_s = 6000.0
output_step_s = 60.0
[forces]
degree = 4
drag = { cd_a_over_m = 0.11 }
[events]
nodes = true
eclipses = true
"#,
    )
    .unwrap();
    let out = dir.join("out");
    let s = sim::env::orbit::run_orbit_scenario(&toml, Some(&out)).unwrap();
    assert_eq!(s.rows, 101);
    let bytes = std::fs::read(out.join("run.mcap")).unwrap();
    let mut per_topic = std::collections::BTreeMap::<String, usize>::new();
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        *per_topic.entry(m.channel.topic.clone()).or_default() += 1;
    }
    assert_eq!(per_topic["/orbit/state"], 101);
    assert_eq!(per_topic["/orbit/elements"], 101);
    assert_eq!(per_topic["/orbit/accelerations"], 101);
    // One descending and one ascending node (the run starts on the ascending node), one
    // eclipse (entry + exit).
    assert!(per_topic["/orbit/events"] >= 3, "{per_topic:?}");
    assert!(out.join("summary.json").exists());
    std::fs::write(
        &toml,
        "[orbit]\nepoch_utc = \"2015-01-22\"\naltitude = 6e5\n",
    )
    .unwrap();
    let e = sim::env::orbit::run_orbit_scenario(&toml, Some(&out)).unwrap_err();
    assert!(
        e.contains("altitude") && e.contains("altitude_m, inclination_deg"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).ok();
}
