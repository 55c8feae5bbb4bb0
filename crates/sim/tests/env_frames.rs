//! Validation of `sim::env::frames` (issue 5, *Validation*) against ERFA, the BSD clone of
//! the IAU SOFA library: `tests/data/frames_erfa.json`, written offline by
//! `tools/reference/frames_erfa.py` (pyerfa 2.0.1.5) — 64 UTC dates 1980–2050 (J2000,
//! the EO epoch 2015-01-22T08:00, a leap-second edge, random dates) with random
//! ΔUT1 ∈ [−0.9, 0.9] s, x_p, y_p ∈ [−0.5″, 0.5″], and 400 WGS84 positions from −10 km
//! to 5e7 m altitude.
//!
//! Two kinds of reference:
//! * the same model built from ERFA pieces ("2000B equivalent": `eraPn06` fed with
//!   `eraNut00b` + the IAU 2006 adjustments, `eraGst06` = ERA − EO, `eraC2teqx`) — tight
//!   tolerances (µas), which catch any wrong coefficient;
//! * ERFA's full IAU 2006/2000A (`eraPnm06a`, `eraGst06a`, `eraC2t06a`) — the cost of
//!   2000B, goal ≤ 1 mas.
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;
use serde_json::Value;
use sim::env::frames::{
    EarthOrientation, Geodetic, OMEGA_EARTH_RAD_S, WGS84_A_M, WGS84_B_M, earth_rotation_angle_rad,
    ecliptic_of_date_to_gcrf, gast_rad, gcrf_to_itrf, geodetic_from_itrf, gmst_rad,
    itrf_from_geodetic, julian_centuries_tt, ned_to_itrf, parse_utc, precession_nutation_matrix,
    tt_days_since_j2000, ut1_days_since_j2000, utc_days_since_j2000,
};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

const ERFA: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/frames_erfa.json"
));
const MAS: f64 = PI / 180.0 / 3600.0 / 1000.0;
const UAS: f64 = MAS / 1000.0;

fn doc() -> Value {
    serde_json::from_str(ERFA).expect("frames_erfa.json parses")
}

fn mat(v: &Value) -> Matrix3<f64> {
    let rows: Vec<Vec<f64>> = serde_json::from_value(v.clone()).unwrap();
    Matrix3::from_fn(|i, j| rows[i][j])
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

/// Rotation angle (rad) of `a bᵀ` (small-angle, from its skew part).
fn angle_between(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    let r = a * b.transpose();
    0.5 * ((r[(2, 1)] - r[(1, 2)]).powi(2)
        + (r[(0, 2)] - r[(2, 0)]).powi(2)
        + (r[(1, 0)] - r[(0, 1)]).powi(2))
    .sqrt()
}

fn wrap(a: f64) -> f64 {
    (a + PI).rem_euclid(TAU) - PI
}

struct Row {
    epoch: hifitime::Epoch,
    eop: EarthOrientation,
    v: Value,
}

fn rows() -> Vec<Row> {
    let d = doc();
    d["epochs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| Row {
            epoch: parse_utc("utc", v["utc"].as_str().unwrap()).unwrap(),
            eop: EarthOrientation::new(f(&v["dut1_s"]), f(&v["xp_rad"]), f(&v["yp_rad"])).unwrap(),
            v: v.clone(),
        })
        .collect()
}

fn jd_days(v: &Value) -> f64 {
    (f(&v[0]) - 2_451_545.0) + f(&v[1])
}

#[test]
fn time_scales_match_erfa() {
    // UTC, TT (leap seconds from hifitime vs ERFA's table) and UT1 = UTC + ΔUT1 as days
    // since J2000: within 2e-11 day (1.7 µs, the f64 resolution of a two-part JD sum).
    // On a leap-second day ERFA's quasi-JD(UTC) divides the day into 86 401 s, ours into
    // 86 400 s (SOFA note "leap-second days"), so JD(UTC) is compared on the other days;
    // TT and UT1 are compared on all days.
    let mut worst = [0.0f64; 3];
    for r in rows() {
        let leap_day = r.v["utc"].as_str().unwrap().starts_with("2016-12-31");
        let utc = if leap_day {
            jd_days(&r.v["jd_utc"])
        } else {
            utc_days_since_j2000(r.epoch).days()
        };
        let tt = tt_days_since_j2000(r.epoch).days();
        let ut1 = ut1_days_since_j2000(r.epoch, r.eop.dut1_s).days();
        for (k, (mine, theirs)) in [
            (utc, &r.v["jd_utc"]),
            (tt, &r.v["jd_tt"]),
            (ut1, &r.v["jd_ut1"]),
        ]
        .into_iter()
        .enumerate()
        {
            worst[k] = worst[k].max((mine - jd_days(theirs)).abs());
        }
        let t = julian_centuries_tt(r.epoch);
        assert!((t - jd_days(&r.v["jd_tt"]) / 36_525.0).abs() < 1e-15);
    }
    eprintln!(
        "max |Δ| days: utc {:.2e}, tt {:.2e}, ut1 {:.2e}",
        worst[0], worst[1], worst[2]
    );
    assert!(worst.iter().all(|w| *w < 2e-11), "{worst:?}");
}

#[test]
fn earth_rotation_and_sidereal_time_match_erfa() {
    let (mut era_w, mut gmst_w, mut gast_b_w, mut gast_a_w) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for r in rows() {
        let era = earth_rotation_angle_rad(r.epoch, &r.eop);
        let gmst = gmst_rad(r.epoch, &r.eop);
        let gast = gast_rad(r.epoch, &r.eop);
        era_w = era_w.max(wrap(era - f(&r.v["era"])).abs());
        gmst_w = gmst_w.max(wrap(gmst - f(&r.v["gmst06"])).abs());
        gast_b_w = gast_b_w.max(wrap(gast - f(&r.v["gst06b"])).abs());
        gast_a_w = gast_a_w.max(wrap(gast - f(&r.v["gst06a"])).abs());
        let gmst0 = gmst_rad(r.epoch, &EarthOrientation::default());
        assert!(wrap(gmst0 - f(&r.v["gmst06_noeop"])).abs() < 10.0 * UAS);
        assert!((0.0..TAU).contains(&era) && (0.0..TAU).contains(&gast));
    }
    eprintln!(
        "ERA {:.3} µas, GMST06 {:.3} µas, GAST vs 2000B-equivalent {:.3} µas, vs eraGst06a {:.3} mas",
        era_w / UAS,
        gmst_w / UAS,
        gast_b_w / UAS,
        gast_a_w / MAS
    );
    assert!(era_w < 10.0 * UAS, "ERA {} µas", era_w / UAS);
    assert!(gmst_w < 10.0 * UAS, "GMST {} µas", gmst_w / UAS);
    // GMST + EE vs ERA − EO: the two GAST definitions of IERS TN 36 agree to a few µas
    assert!(gast_b_w < 20.0 * UAS, "GAST(B) {} µas", gast_b_w / UAS);
    // GAST carries the 2000B error of Δψ cos ε_A, which is ≈ 2.5× the pole error (1 mas);
    // it cancels in GCRF→ITRF, where NPB carries the same Δψ (see gcrf_to_itrf_matches_erfa)
    assert!(gast_a_w < 3.0 * MAS, "GAST vs 2000A {} mas", gast_a_w / MAS);
}

#[test]
fn precession_nutation_matches_erfa() {
    let (mut b_w, mut a_w, mut pole_w, mut ecl_w) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for r in rows() {
        let npb = precession_nutation_matrix(r.epoch);
        b_w = b_w.max(angle_between(&npb, &mat(&r.v["pnm06b"])));
        let a = mat(&r.v["pnm06a"]);
        a_w = a_w.max(angle_between(&npb, &a));
        // the CIP (celestial pole of date) is the third row of NPB
        let pole = npb.row(2).transpose();
        let pole_a = a.row(2).transpose();
        pole_w = pole_w.max(pole.cross(&pole_a).norm());
        let ecl = ecliptic_of_date_to_gcrf(r.epoch);
        ecl_w = ecl_w.max(angle_between(&ecl, &mat(&r.v["ecm06"]).transpose()));
    }
    eprintln!(
        "NPB vs 2000B-equivalent {:.4} µas, vs eraPnm06a {:.3} mas (pole {:.3} mas); ecliptic {:.4} µas",
        b_w / UAS,
        a_w / MAS,
        pole_w / MAS,
        ecl_w / UAS
    );
    assert!(b_w < 1.0 * UAS, "NPB(B) {} µas", b_w / UAS);
    // 2000B: the pole to ≈ 1 mas (McCarthy & Luzum 2003); the full matrix also carries
    // the Δψ error along the equator (≈ 2.5× larger), which GAST cancels in GCRF→ITRF
    assert!(pole_w < 1.0 * MAS, "pole vs 2000A {} mas", pole_w / MAS);
    assert!(a_w < 3.0 * MAS, "NPB vs 2000A {} mas", a_w / MAS);
    assert!(ecl_w < 0.1 * UAS, "ecliptic {} µas", ecl_w / UAS);
}

#[test]
fn gcrf_to_itrf_matches_erfa() {
    let (mut b_w, mut a_w, mut z_w) = (0.0f64, 0.0f64, 0.0f64);
    for r in rows() {
        let m = gcrf_to_itrf(r.epoch, &r.eop);
        b_w = b_w.max(angle_between(&m, &mat(&r.v["c2t06b"])));
        a_w = a_w.max(angle_between(&m, &mat(&r.v["c2t06a"])));
        let m0 = gcrf_to_itrf(r.epoch, &EarthOrientation::default());
        z_w = z_w.max(angle_between(&m0, &mat(&r.v["c2t06b_noeop"])));
    }
    eprintln!(
        "GCRF→ITRF vs 2000B-equivalent {:.3} µas (zero EOP {:.3} µas), vs eraC2t06a {:.3} mas",
        b_w / UAS,
        z_w / UAS,
        a_w / MAS
    );
    assert!(b_w < 20.0 * UAS, "C2T(B) {} µas", b_w / UAS);
    assert!(z_w < 20.0 * UAS, "C2T(B, no EOP) {} µas", z_w / UAS);
    assert!(a_w < 1.0 * MAS, "C2T vs 2000A {} mas", a_w / MAS);
}

#[test]
fn the_default_eop_error_is_what_the_docs_state() {
    // ΔUT1 = 0.5 s moves an equatorial surface point by ≈ 0.5 s × ω a = 233 m
    let e = parse_utc("utc", "2015-01-22T08:00:00Z").unwrap();
    let m0 = gcrf_to_itrf(e, &EarthOrientation::default());
    let m1 = gcrf_to_itrf(e, &EarthOrientation::new(0.5, 0.0, 0.0).unwrap());
    let r_itrf = Vector3::new(WGS84_A_M, 0.0, 0.0);
    let shift = (m1 * m0.transpose() * r_itrf - r_itrf).norm();
    let expected = 0.5 * OMEGA_EARTH_RAD_S * 1.002_737_811_911_354_6 / 1.002_737_9 * WGS84_A_M;
    assert!((shift - expected).abs() < 0.5, "{shift} vs {expected}");
    // x_p = 0.3″ tilts the pole: a polar surface point moves by 0.3″ × b ≈ 9.2 m
    let m2 = gcrf_to_itrf(
        e,
        &EarthOrientation::new(0.0, 0.3 * 1000.0 * MAS, 0.0).unwrap(),
    );
    let r_pole = Vector3::new(0.0, 0.0, WGS84_B_M);
    let shift = (m2 * m0.transpose() * r_pole - r_pole).norm();
    assert!(
        (shift - 0.3 * 1000.0 * MAS * WGS84_B_M).abs() < 0.01,
        "{shift}"
    );
}

#[test]
fn geodetic_matches_erfa_both_ways() {
    // Forward: eraGd2gc. Inverse: the generating geodetic coordinates are the truth;
    // ERFA's eraGc2gd (Fukushima 2006) is itself off by up to 2.6e-11 rad in latitude at
    // 15 000–35 000 km altitude (its own round trip shows it), ours is not.
    let d = doc();
    let (mut fwd_w, mut lat_w, mut alt_w, mut rt_w) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (mut erfa_lat_w, mut erfa_alt_w) = (0.0f64, 0.0f64);
    for p in d["geodetic_wgs84"].as_array().unwrap() {
        let g = Geodetic::new(f(&p["lat_rad"]), f(&p["lon_rad"]), f(&p["alt_m"])).unwrap();
        let r_ref: Vec<f64> = serde_json::from_value(p["r_itrf_m"].clone()).unwrap();
        let r_ref = Vector3::from_column_slice(&r_ref);
        let r = itrf_from_geodetic(&g);
        let scale = r_ref.norm().max(WGS84_A_M);
        fwd_w = fwd_w.max((r - r_ref).norm() / scale);
        let back = geodetic_from_itrf(&r_ref);
        lat_w = lat_w.max((back.lat_rad - g.lat_rad).abs());
        assert!(wrap(back.lon_rad - g.lon_rad).abs() < 1e-15);
        alt_w = alt_w.max((back.alt_m - g.alt_m).abs() / scale);
        let gd = &p["gc2gd"];
        erfa_lat_w = erfa_lat_w.max((f(&gd[0]) - g.lat_rad).abs());
        erfa_alt_w = erfa_alt_w.max((f(&gd[2]) - g.alt_m).abs() / scale);
        assert!(wrap(f(&gd[1]) - back.lon_rad).abs() < 1e-15);
        let r2 = itrf_from_geodetic(&back);
        rt_w = rt_w.max((r2 - r_ref).norm() / scale);
    }
    eprintln!(
        "geodetic: forward vs eraGd2gc {fwd_w:.2e} (rel); inverse lat {lat_w:.2e} rad, alt \
         {alt_w:.2e} (rel) [eraGc2gd: {erfa_lat_w:.2e} rad, {erfa_alt_w:.2e}]; round trip {rt_w:.2e} (rel)"
    );
    // a few ulp of |r|: 1e-15 relative is 6.4 nm at the surface, 42 nm at GEO
    assert!(fwd_w < 1e-15, "{fwd_w}");
    assert!(lat_w < 1e-15, "{lat_w}");
    assert!(alt_w < 2e-15, "{alt_w}");
    assert!(rt_w < 2e-15, "{rt_w}");
    // and ERFA's inverse agrees with ours to its own accuracy
    assert!(
        erfa_lat_w < 5e-11 && erfa_alt_w < 1e-10,
        "{erfa_lat_w} {erfa_alt_w}"
    );
}

#[test]
fn ned_to_itrf_has_down_along_the_ellipsoid_normal() {
    // d̂ is the direction of decreasing altitude: finite difference of itrf_from_geodetic
    for (lat, lon) in [(0.3, 1.2), (-1.2, -2.9), (FRAC_PI_2 - 1e-3, 0.4)] {
        let g0 = Geodetic {
            lat_rad: lat,
            lon_rad: lon,
            alt_m: 500.0,
        };
        let g1 = Geodetic { alt_m: 499.0, ..g0 };
        let down = itrf_from_geodetic(&g1) - itrf_from_geodetic(&g0);
        let m = ned_to_itrf(lat, lon);
        assert!((m.column(2) - down).norm() < 1e-9);
        let gn = Geodetic {
            lat_rad: lat + 1e-7,
            ..g0
        };
        let north = (itrf_from_geodetic(&gn) - itrf_from_geodetic(&g0)).normalize();
        assert!((m.column(0) - north).norm() < 1e-6);
        assert!((m.transpose() * m - Matrix3::identity()).abs().max() < 1e-15);
        assert!((m.determinant() - 1.0).abs() < 1e-15);
    }
}

fn epoch_strategy() -> impl Strategy<Value = (hifitime::Epoch, EarthOrientation)> {
    (
        0.0..(70.0 * 365.25 * 86_400.0),
        -0.9..0.9f64,
        -2.4e-6..2.4e-6f64,
        -2.4e-6..2.4e-6f64,
    )
        .prop_map(|(s, dut1, xp, yp)| {
            let e0 = parse_utc("utc", "1980-01-01T00:00:00Z").unwrap();
            (
                e0 + hifitime::Duration::from_seconds(s),
                EarthOrientation::new(dut1, xp, yp).unwrap(),
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn gcrf_to_itrf_is_a_rotation((epoch, eop) in epoch_strategy()) {
        let m = gcrf_to_itrf(epoch, &eop);
        prop_assert!((m * m.transpose() - Matrix3::identity()).abs().max() < 1e-15);
        prop_assert!((m.determinant() - 1.0).abs() < 1e-15);
        let n = precession_nutation_matrix(epoch);
        prop_assert!((n * n.transpose() - Matrix3::identity()).abs().max() < 1e-15);
        let e = ecliptic_of_date_to_gcrf(epoch);
        prop_assert!((e * e.transpose() - Matrix3::identity()).abs().max() < 1e-15);
    }

    #[test]
    fn the_earth_turns_at_omega((epoch, eop) in epoch_strategy()) {
        // over 10 s the GCRF→ITRF matrix turns about the pole at 7.2921151e-5 rad/s
        let m0 = gcrf_to_itrf(epoch, &eop);
        let m1 = gcrf_to_itrf(epoch + hifitime::Duration::from_seconds(10.0), &eop);
        let d = m1 * m0.transpose();
        let rate = d[(0, 1)].atan2(d[(0, 0)]) / 10.0;
        prop_assert!((rate - 7.292_115_146_7e-5).abs() < 1e-11, "{}", rate);
    }

    #[test]
    fn geodetic_round_trip(lat in -FRAC_PI_2..FRAC_PI_2, lon in -PI..PI, alt in -6.3e6..5e7f64) {
        let g = Geodetic::new(lat, lon, alt).unwrap();
        let r = itrf_from_geodetic(&g);
        let back = geodetic_from_itrf(&r);
        let r2 = itrf_from_geodetic(&back);
        // a point's position is recovered to a few ulp of |r| (1e-9 m below ~1000 km
        // altitude); its coordinates where they are unique (outside the evolute)
        prop_assert!((r2 - r).norm() <= 4.0 * f64::EPSILON * r.norm().max(WGS84_A_M), "{}", (r2 - r).norm());
        if alt > -0.9 * WGS84_B_M {
            prop_assert!((back.alt_m - alt).abs() <= 4.0 * f64::EPSILON * r.norm().max(WGS84_A_M));
        }
    }

    #[test]
    fn position_round_trip(x in -5e7..5e7f64, y in -5e7..5e7f64, z in -5e7..5e7f64) {
        let r = Vector3::new(x, y, z);
        let r2 = itrf_from_geodetic(&geodetic_from_itrf(&r));
        prop_assert!((r2 - r).norm() <= 4.0 * f64::EPSILON * r.norm().max(WGS84_A_M), "{}", (r2 - r).norm());
    }

    #[test]
    fn interior_round_trip(x in -7e6..7e6f64, y in -7e6..7e6f64, z in -7e6..7e6f64) {
        let r = Vector3::new(x, y, z);
        let g = geodetic_from_itrf(&r);
        prop_assert!(g.lat_rad.abs() <= FRAC_PI_2 && g.alt_m.is_finite());
        let r2 = itrf_from_geodetic(&g);
        prop_assert!((r2 - r).norm() <= 1e-8, "{}", (r2 - r).norm());
    }
}

/// CPU time of this thread (s) from `/proc/thread-self/stat` (utime + stime, in the
/// kernel's 100 Hz ticks): a cost measure that a loaded machine does not inflate the way
/// it inflates wall-clock benches.
fn thread_cpu_s() -> f64 {
    let stat = std::fs::read_to_string("/proc/thread-self/stat").unwrap_or_default();
    let after = stat.rsplit_once(')').map(|(_, s)| s).unwrap_or("");
    let fields: Vec<&str> = after.split_whitespace().collect();
    let ticks = |i: usize| {
        fields
            .get(i)
            .and_then(|s| s.parse::<f64>().ok())
            .unwrap_or(0.0)
    };
    // fields after the command name start at field 3 ("state"): utime is 14, stime 15
    (ticks(11) + ticks(12)) / 100.0
}

/// Cost per call in CPU time (run: `cargo test --release -p sim --test env_frames --
/// --ignored --nocapture cpu_cost`). A forward-moving 10 Hz loop (interpolation cache
/// hits) and random dates (four nodes each).
#[test]
#[ignore]
fn cpu_cost() {
    let e0 = parse_utc("utc", "2015-01-22T08:00:00Z").unwrap();
    let eop = EarthOrientation::new(0.3, 1e-6, 2e-6).unwrap();
    let n = 2_000_000;
    let mut acc = 0.0;
    let c0 = thread_cpu_s();
    for i in 0..n {
        let e = e0 + hifitime::Duration::from_seconds(0.1 * i as f64);
        acc += gcrf_to_itrf(std::hint::black_box(e), &eop)[(0, 1)];
    }
    let c1 = thread_cpu_s();
    for i in 0..n / 20 {
        let e = e0 + hifitime::Duration::from_seconds(86_400.0 * 3.7 * i as f64);
        acc += gcrf_to_itrf(std::hint::black_box(e), &eop)[(0, 1)];
    }
    let c2 = thread_cpu_s();
    let r = itrf_from_geodetic(&Geodetic {
        lat_rad: 0.7,
        lon_rad: -1.2,
        alt_m: 600e3,
    });
    for i in 0..n {
        let g = geodetic_from_itrf(&std::hint::black_box(r * (1.0 + 1e-9 * i as f64)));
        acc += g.alt_m;
    }
    let c3 = thread_cpu_s();
    for i in 0..n {
        let g = Geodetic {
            lat_rad: 0.7,
            lon_rad: -1.2,
            alt_m: 600e3 + i as f64 * 1e-3,
        };
        acc += itrf_from_geodetic(&std::hint::black_box(g)).z;
    }
    let c4 = thread_cpu_s();
    eprintln!(
        "CPU per call: gcrf_to_itrf {:.0} ns (10 Hz loop), {:.0} ns (random dates); \
         geodetic_from_itrf {:.0} ns; itrf_from_geodetic {:.0} ns  [{acc:.1e}]",
        (c1 - c0) / n as f64 * 1e9,
        (c2 - c1) / (n / 20) as f64 * 1e9,
        (c3 - c2) / n as f64 * 1e9,
        (c4 - c3) / n as f64 * 1e9
    );
}
