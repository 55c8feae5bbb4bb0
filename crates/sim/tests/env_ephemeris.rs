//! Sun and Moon ephemerides vs JPL DE421 (issue 5 validation: goals ≤ 0.01° Sun,
//! ≤ 0.05° Moon). Reference: `tests/data/ephemeris_skyfield.json`, geometric geocentric
//! positions in GCRF from skyfield 1.55 + skyfield-data's `de421.bsp`, written offline by
//! `tools/reference/ephemeris_skyfield.py` (640 random dates 1950–2050, 80 more in
//! 1900–1950 and 2050–2053.8).
//!
//! `tests/data/ephemeris_satkit.json` (JPL DE440 through satkit, offline, written by
//! `tools/reference/ephemeris_satkit.py`) covers the rest of the validity span, 2053–2100
//! (60 dates); on its 20 dates in 1950–2050 DE440 and DE421 agree to 0.005″ (checked by
//! the generator).
//!
//! Run with `--nocapture` to see the max/RMS figures.
use hifitime::{Epoch, TimeScale};
use nalgebra::Vector3;
use sim::env::ephemeris::{moon_position_gcrf_m, sun_position_gcrf_m};

const DE421: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/ephemeris_skyfield.json"
));
const DE440: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/ephemeris_satkit.json"
));

const ARCSEC_PER_RAD: f64 = 648_000.0 / std::f64::consts::PI;

struct Row {
    jd_tt: f64,
    sun_m: Vector3<f64>,
    moon_m: Vector3<f64>,
}

fn rows(text: &str) -> Vec<Row> {
    let doc: serde_json::Value = serde_json::from_str(text).expect("reference json");
    let v3 = |x: &serde_json::Value| {
        let a: Vec<f64> = x
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_f64().unwrap())
            .collect();
        Vector3::new(a[0], a[1], a[2])
    };
    doc["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| Row {
            jd_tt: r["jd_tt"].as_f64().unwrap(),
            sun_m: v3(&r["sun_gcrf_m"]),
            moon_m: v3(&r["moon_gcrf_m"]),
        })
        .collect()
}

/// Max and RMS of the angle (″) and of |Δ range| (km) over the rows selected by `span`.
#[derive(Debug)]
struct Stats {
    n: usize,
    max_angle_arcsec: f64,
    rms_angle_arcsec: f64,
    max_range_km: f64,
    rms_range_km: f64,
}

fn stats(
    rows: &[Row],
    span: (f64, f64),
    model: fn(Epoch) -> Vector3<f64>,
    reference: fn(&Row) -> Vector3<f64>,
) -> Stats {
    let (mut n, mut ma, mut sa, mut mr, mut sr) = (0, 0.0_f64, 0.0, 0.0_f64, 0.0);
    for row in rows.iter().filter(|r| (span.0..span.1).contains(&r.jd_tt)) {
        let epoch = Epoch::from_jde_in_time_scale(row.jd_tt, TimeScale::TT);
        let (ours, truth) = (model(epoch), reference(row));
        let angle = ours.cross(&truth).norm().atan2(ours.dot(&truth)) * ARCSEC_PER_RAD;
        let dr_km = (ours.norm() - truth.norm()).abs() / 1e3;
        n += 1;
        ma = ma.max(angle);
        sa += angle * angle;
        mr = mr.max(dr_km);
        sr += dr_km * dr_km;
    }
    let nf = n as f64;
    Stats {
        n,
        max_angle_arcsec: ma,
        rms_angle_arcsec: (sa / nf).sqrt(),
        max_range_km: mr,
        rms_range_km: (sr / nf).sqrt(),
    }
}

const JD_1950: f64 = 2_433_282.5;
const JD_2050: f64 = 2_469_807.5;
const ALL: (f64, f64) = (0.0, f64::INFINITY);
const JD_2053_10: f64 = 2_471_184.5;

#[test]
fn sun_direction_and_distance_vs_de421_and_de440() {
    let rows = rows(DE421);
    let core = stats(&rows, (JD_1950, JD_2050), sun_position_gcrf_m, |r| r.sun_m);
    let all = stats(&rows, ALL, sun_position_gcrf_m, |r| r.sun_m);
    let late = stats(
        &rows_late(),
        (JD_2053_10, f64::INFINITY),
        sun_position_gcrf_m,
        |r| r.sun_m,
    );
    println!(
        "Sun vs DE421 1950–2050: {core:?}\nSun vs DE421 1900–2053: {all:?}\nSun vs DE440 2053–2100: {late:?}"
    );
    assert!(core.n >= 500 && late.n >= 50);
    // Goal of issue 5: 0.01° = 36″.
    assert!(core.max_angle_arcsec <= 36.0, "{core:?}");
    // What the 94-term truncation delivers (2.1″ max, 0.67″ RMS measured): regression guard
    // over the whole validity span.
    for s in [&all, &late] {
        assert!(
            s.max_angle_arcsec <= 3.0 && s.rms_angle_arcsec <= 1.0,
            "{s:?}"
        );
        // Distance: 1500 km = 1e-5 au (870 km max, 290 km RMS measured).
        assert!(s.max_range_km <= 1500.0 && s.rms_range_km <= 400.0, "{s:?}");
    }
}

#[test]
fn moon_direction_and_distance_vs_de421_and_de440() {
    let rows = rows(DE421);
    let core = stats(&rows, (JD_1950, JD_2050), moon_position_gcrf_m, |r| {
        r.moon_m
    });
    let all = stats(&rows, ALL, moon_position_gcrf_m, |r| r.moon_m);
    let late = stats(
        &rows_late(),
        (JD_2053_10, f64::INFINITY),
        moon_position_gcrf_m,
        |r| r.moon_m,
    );
    println!(
        "Moon vs DE421 1950–2050: {core:?}\nMoon vs DE421 1900–2053: {all:?}\nMoon vs DE440 2053–2100: {late:?}"
    );
    assert!(core.n >= 500 && late.n >= 50);
    // Goal of issue 5: 0.05° = 180″.
    assert!(core.max_angle_arcsec <= 180.0, "{core:?}");
    // Meeus ch. 47 delivers 12.3″ max, 3.0″ RMS, 12 km max in range (measured): regression
    // guard over the whole validity span.
    for s in [&all, &late] {
        assert!(
            s.max_angle_arcsec <= 20.0 && s.rms_angle_arcsec <= 5.0,
            "{s:?}"
        );
        assert!(s.max_range_km <= 20.0 && s.rms_range_km <= 5.0, "{s:?}");
    }
}

/// The DE440 rows (2053–2100 and a 1950–2050 overlap).
fn rows_late() -> Vec<Row> {
    rows(DE440)
}
