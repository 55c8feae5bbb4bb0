//! IGRF-14 (`sim::env::geomag`, SPEC §11, issue 5) against independent references:
//! - `ppigrf` 2.1.0 (IGRF-14) at the ground, 600 km and GEO, 1900–2030, poles included
//!   (values generated offline by `tools/reference/geomag_ppigrf.py`, goal ≤ 0.1 nT);
//! - potential-field properties: `∇·B = 0` and `∇×B = 0` by central differences;
//! - the degree-1 expansion equals the centred-dipole closed form
//!   `B = a³ [3 (m·r̂) r̂ − m] / r³`, `m = (g11, h11, g10)`.
use hifitime::Epoch;
use nalgebra::{Matrix3, Vector3};
use sim::env::EnvError;
use sim::env::frames::EarthOrientation;
use sim::env::geomag::{
    IGRF_REFERENCE_RADIUS_M, igrf14_coefficients, igrf14_gcrf_t, igrf14_itrf_t,
    igrf14_itrf_to_degree_t, igrf14_ned_nt,
};
use sim::env::magnetic_dipole::gmst_rad;

const REFERENCE: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/geomag_ppigrf.json"
));

/// WGS84 (NIMA TR8350.2) geodetic → Earth-fixed, written out here independently.
fn itrf_from_geodetic(lat: f64, lon: f64, h: f64) -> Vector3<f64> {
    let (a, f) = (6_378_137.0, 1.0 / 298.257_223_563);
    let e2 = f * (2.0 - f);
    let n = a / (1.0 - e2 * lat.sin().powi(2)).sqrt();
    Vector3::new(
        (n + h) * lat.cos() * lon.cos(),
        (n + h) * lat.cos() * lon.sin(),
        (n * (1.0 - e2) + h) * lat.sin(),
    )
}

/// Columns: north, east, down unit vectors in Earth-fixed axes.
fn ned_basis(lat: f64, lon: f64) -> Matrix3<f64> {
    let (sl, cl) = lat.sin_cos();
    let (so, co) = lon.sin_cos();
    Matrix3::from_columns(&[
        Vector3::new(-sl * co, -sl * so, cl),
        Vector3::new(-so, co, 0.0),
        Vector3::new(-cl * co, -cl * so, -sl),
    ])
}

fn utc(y: i32, mo: u8, d: u8) -> Epoch {
    Epoch::from_gregorian_utc_at_midnight(y, mo, d)
}

#[test]
fn matches_ppigrf_within_0p1_nt_at_ground_leo_and_geo() {
    let doc: serde_json::Value = serde_json::from_str(REFERENCE).unwrap();
    let points = doc["points"].as_array().unwrap();
    assert!(points.len() >= 200, "{} points", points.len());
    let mut worst: std::collections::BTreeMap<String, (f64, String)> = Default::default();
    let (mut n_poles, mut n_gt_2025) = (0, 0);
    for p in points {
        let t: Vec<i64> = p["ymdhms"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_i64().unwrap())
            .collect();
        let epoch = Epoch::from_gregorian_utc(
            t[0] as i32,
            t[1] as u8,
            t[2] as u8,
            t[3] as u8,
            t[4] as u8,
            t[5] as u8,
            0,
        );
        let lat = p["lat_deg"].as_f64().unwrap();
        let lon = p["lon_deg"].as_f64().unwrap();
        let alt = p["alt_m"].as_f64().unwrap();
        let want: Vec<f64> = p["b_ned_nt"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let got = igrf14_ned_nt(epoch, lat.to_radians(), lon.to_radians(), alt).unwrap();
        let err = (got - Vector3::from_column_slice(&want)).amax();
        let set = p["set"].as_str().unwrap().to_string();
        let label = format!(
            "{} lat {lat:.3} lon {lon:.3}: got {got:?} want {want:?}",
            p["utc"]
        );
        let e = worst.entry(set).or_insert((0.0, String::new()));
        if err > e.0 {
            *e = (err, label);
        }
        n_poles += usize::from(lat.abs() == 90.0);
        n_gt_2025 += usize::from(t[0] >= 2025);
    }
    assert!(n_poles >= 6 && n_gt_2025 >= 6);
    assert_eq!(worst.len(), 3, "ground, 600 km and GEO sets");
    for (set, (err, label)) in &worst {
        println!("max |ΔB| vs ppigrf, {set}: {err:.2e} nT ({label})");
        assert!(*err <= 0.1, "{set}: {err} nT at {label}");
    }
}

#[test]
fn itrf_field_is_the_ned_field_rotated() {
    let epoch = utc(2015, 1, 15);
    for (lat_deg, lon_deg, alt) in [
        (0.0, 0.0, 0.0),
        (51.5, -0.1, 600e3),
        (-33.9, 151.2, 35_786e3),
        (78.0, 15.0, 700e3),
        (90.0, 40.0, 600e3),
        (-90.0, -120.0, 0.0),
    ] {
        let (lat, lon) = (f64::to_radians(lat_deg), f64::to_radians(lon_deg));
        let ned = igrf14_ned_nt(epoch, lat, lon, alt).unwrap();
        let itrf = igrf14_itrf_t(epoch, &itrf_from_geodetic(lat, lon, alt)).unwrap() * 1e9;
        let diff = (ned_basis(lat, lon) * ned - itrf).norm();
        assert!(
            diff < 1e-6 * itrf.norm(),
            "{lat_deg} {lon_deg} {alt}: {diff} nT"
        );
    }
}

#[test]
fn poles_are_finite_and_continuous() {
    let epoch = utc(2024, 6, 1);
    for z in [6_356_752.3, -6_356_752.3, 7.0e6, -4.2e7] {
        let on_axis = igrf14_itrf_t(epoch, &Vector3::new(0.0, 0.0, z)).unwrap();
        assert!(on_axis.iter().all(|x| x.is_finite()), "{on_axis:?}");
        for phi in [0.0f64, 1.0, 2.5, -2.0] {
            // 1 µm off the axis in four directions: with |∇B| ≲ 3|B|/r ≈ 3e-11 T/m the
            // field changes by < 3e-17 T; the limit must not depend on the direction.
            let near = Vector3::new(1e-6 * phi.cos(), 1e-6 * phi.sin(), z);
            let b = igrf14_itrf_t(epoch, &near).unwrap();
            assert!(
                (b - on_axis).norm() < 1e-16,
                "z {z} φ {phi}: {b:?} vs {on_axis:?}"
            );
        }
    }
    for lon in [-3.0f64, 0.0, 1.0] {
        for lat in [std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2] {
            let b = igrf14_ned_nt(epoch, lat, lon, 0.0).unwrap();
            assert!(b.iter().all(|x| x.is_finite()), "{b:?}");
        }
    }
}

/// `B = −∇V` with `∇²V = 0`: the Jacobian of `B` is symmetric and traceless. Central
/// differences with a 10 m step (relative truncation ~1e-12, rounding ~1e-9).
#[test]
fn field_is_divergence_and_curl_free() {
    let epoch = utc(2020, 3, 20);
    let points = [
        Vector3::new(6.9e6, 0.0, 0.0),
        Vector3::new(-2.1e6, 5.3e6, 4.1e6),
        Vector3::new(1.0e3, -2.0e3, 6.9e6),
        Vector3::new(0.0, 0.0, -6.4e6),
        Vector3::new(3.0e7, -2.5e7, 1.0e6),
        Vector3::new(4.5e6, 4.5e6, -2.0e6),
    ];
    let h = 10.0;
    for r in points {
        let mut jac = Matrix3::zeros(); // jac[(i, j)] = ∂B_i/∂x_j
        for j in 0..3 {
            let mut dr = Vector3::zeros();
            dr[j] = h;
            let bp = igrf14_itrf_t(epoch, &(r + dr)).unwrap();
            let bm = igrf14_itrf_t(epoch, &(r - dr)).unwrap();
            jac.set_column(j, &((bp - bm) / (2.0 * h)));
        }
        let scale = jac.norm();
        let div = jac.trace();
        let curl = Vector3::new(
            jac[(2, 1)] - jac[(1, 2)],
            jac[(0, 2)] - jac[(2, 0)],
            jac[(1, 0)] - jac[(0, 1)],
        );
        assert!(scale > 0.0);
        assert!(
            div.abs() < 1e-7 * scale,
            "{r:?}: div {div:e}, |J| {scale:e}"
        );
        assert!(
            curl.norm() < 1e-7 * scale,
            "{r:?}: curl {curl:?}, |J| {scale:e}"
        );
    }
}

/// Degree 1 = centred dipole, with the published IGRF-14 2025.0 coefficients
/// g10 = −29350.0, g11 = −1410.3, h11 = 4545.5 nT (Alken et al. 2025).
#[test]
fn degree_one_is_the_dipole_closed_form() {
    let epoch = utc(2025, 1, 1);
    let c = igrf14_coefficients(epoch).unwrap();
    assert_eq!(
        (c.g(1, 0), c.g(1, 1), c.h(1, 1)),
        (-29350.0, -1410.3, 4545.5)
    );
    let m = Vector3::new(-1410.3e-9, 4545.5e-9, -29350.0e-9);
    let a = IGRF_REFERENCE_RADIUS_M;
    for r in [
        Vector3::<f64>::new(7.0e6, 0.0, 0.0),
        Vector3::new(1.0e6, -5.0e6, 4.0e6),
        Vector3::new(0.0, 0.0, 6.4e6),
        Vector3::new(-3.0e7, 2.0e7, -1.0e7),
    ] {
        let u = r.normalize();
        let want = (u * (3.0 * m.dot(&u)) - m) * (a / r.norm()).powi(3);
        let got = igrf14_itrf_to_degree_t(epoch, &r, 1).unwrap();
        assert!(
            (got - want).norm() < 1e-12 * want.norm(),
            "{r:?}: {got:?} vs {want:?}"
        );
    }
}

#[test]
fn bad_input_is_an_error_naming_the_argument() {
    let ok = utc(2015, 1, 1);
    let r = Vector3::new(7.0e6, 0.0, 0.0);
    let name = |e: EnvError| match e {
        EnvError::OutOfRange { argument, .. }
        | EnvError::NotFinite { argument, .. }
        | EnvError::BelowSurface { argument, .. } => argument,
        e => panic!("unexpected {e}"),
    };
    // Dates: 1900-01-01 and 2030-01-01 are inside, one second outside is not.
    assert!(igrf14_ned_nt(utc(1900, 1, 1), 0.1, 0.2, 0.0).is_ok());
    assert!(igrf14_itrf_t(utc(2030, 1, 1), &r).is_ok());
    let before = Epoch::from_gregorian_utc(1899, 12, 31, 23, 59, 59, 0);
    let after = Epoch::from_gregorian_utc(2030, 1, 1, 0, 0, 1, 0);
    for e in [before, after] {
        let err = igrf14_itrf_t(e, &r).unwrap_err();
        assert!(err.to_string().contains("2030-01-01"), "{err}");
        assert_eq!(name(err), "utc");
        assert_eq!(name(igrf14_ned_nt(e, 0.0, 0.0, 0.0).unwrap_err()), "utc");
    }
    assert_eq!(
        name(igrf14_ned_nt(ok, 1.6, 0.0, 0.0).unwrap_err()),
        "lat_rad"
    );
    assert_eq!(
        name(igrf14_ned_nt(ok, f64::NAN, 0.0, 0.0).unwrap_err()),
        "lat_rad"
    );
    assert_eq!(
        name(igrf14_ned_nt(ok, 0.0, f64::INFINITY, 0.0).unwrap_err()),
        "lon_rad"
    );
    assert_eq!(
        name(igrf14_ned_nt(ok, 0.0, 0.0, f64::NAN).unwrap_err()),
        "alt_m"
    );
    assert!(igrf14_ned_nt(ok, 0.0, 0.0, -999.0).is_ok());
    let err = igrf14_ned_nt(ok, 0.0, 0.0, -1001.0).unwrap_err();
    assert!(
        matches!(
            err,
            EnvError::BelowSurface {
                argument: "alt_m",
                ..
            }
        ),
        "{err}"
    );
    assert_eq!(
        name(igrf14_itrf_t(ok, &Vector3::new(f64::NAN, 0.0, 0.0)).unwrap_err()),
        "r_itrf_m"
    );
    for inside in [
        Vector3::zeros(),
        Vector3::new(6.0e6, 0.0, 0.0),
        Vector3::new(0.0, 0.0, -6.35e6),
    ] {
        let err = igrf14_itrf_t(ok, &inside).unwrap_err();
        assert!(
            matches!(
                err,
                EnvError::BelowSurface {
                    argument: "r_itrf_m",
                    ..
                }
            ),
            "{err}"
        );
    }
    for d in [0, 14] {
        assert_eq!(
            name(igrf14_itrf_to_degree_t(ok, &r, d).unwrap_err()),
            "max_degree"
        );
    }
}

/// GCRF axes: near J2000.0 the GCRF → ITRF rotation is the sidereal rotation about z up
/// to bias + nutation (≲ 20″ ≈ 1e-4 rad). With the IAU 1982 GMST of the foundation's
/// dipole model (independent of `env::frames`), `R₃(−θ) B_itrf(R₃(θ) r)` must agree with
/// `igrf14_gcrf_t` to ≲ 1e-4 rad of rotation plus the field change over the ≲ 1 km
/// position offset (measured 1.4e-5 – 7e-5 of |B|; bound 3e-4).
#[test]
fn gcrf_field_is_the_itrf_field_rotated_by_the_earth() {
    let epoch = Epoch::from_gregorian_utc(2000, 1, 1, 12, 0, 0, 0);
    let theta = gmst_rad(946_728_000.0); // the same instant as Unix seconds
    let r3 = |a: f64| {
        let (s, c) = a.sin_cos();
        Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0)
    };
    let eop = EarthOrientation::default();
    for r in [
        Vector3::new(7.0e6, 0.0, 0.0),
        Vector3::new(1.0e6, 4.0e6, -5.5e6),
        Vector3::new(0.0, 0.0, 6.9e6),
    ] {
        let got = igrf14_gcrf_t(epoch, &r, &eop).unwrap();
        let want = r3(-theta) * igrf14_itrf_t(epoch, &(r3(theta) * r)).unwrap();
        println!(
            "GCRF vs GMST-only rotation at {r:?}: |Δb|/|b| = {:.1e}",
            (got - want).norm() / want.norm()
        );
        assert!(
            (got - want).norm() < 3e-4 * want.norm(),
            "{r:?}: {got:?} vs {want:?}"
        );
        assert!((got.norm() - want.norm()).abs() < 3e-4 * want.norm());
    }
    let err = igrf14_gcrf_t(epoch, &Vector3::new(f64::NAN, 0.0, 7e6), &eop).unwrap_err();
    assert!(
        matches!(
            err,
            EnvError::NotFinite {
                argument: "r_gcrf_m",
                ..
            }
        ),
        "{err}"
    );
    let err = igrf14_gcrf_t(epoch, &Vector3::new(1e6, 0.0, 0.0), &eop).unwrap_err();
    assert!(matches!(err, EnvError::BelowSurface { .. }), "{err}");
}

/// This thread's CPU time (ns) from Linux `/proc/thread-self/schedstat` (first field), so
/// the figure does not depend on how many other processes share the cores.
fn thread_cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

/// CPU time of one degree-13 evaluation (a measurement, not a check; run in release:
/// `cargo test --release -p sim --test env_geomag -- --ignored --nocapture cpu_time`).
#[test]
#[ignore]
fn cpu_time_per_evaluation() {
    let epoch = utc(2015, 1, 22);
    let r = Vector3::new(3.1e6, -4.2e6, 4.6e6);
    let n = 400_000u32;
    let Some(t0) = thread_cpu_ns() else { return };
    let mut acc = 0.0;
    for i in 0..n {
        let dr = Vector3::new(f64::from(i % 7), 0.0, 0.0);
        acc += igrf14_itrf_t(std::hint::black_box(epoch), &(r + dr))
            .unwrap()
            .x;
    }
    let t1 = thread_cpu_ns().unwrap();
    println!(
        "igrf14_itrf_t: {:.0} ns CPU per evaluation ({acc:e})",
        (t1 - t0) as f64 / f64::from(n)
    );
    // Parts: the time interpolation alone, the synthesis alone.
    use sim::env::geomag::igrf14_interval;
    use sim::env::geomag::spherical::{SphericalPoint, field_cartesian_nt};
    let t0 = thread_cpu_ns().unwrap();
    let mut ok = 0u32;
    for _ in 0..n {
        ok += u32::from(std::hint::black_box(igrf14_interval(std::hint::black_box(epoch))).is_ok());
    }
    let t1 = thread_cpu_ns().unwrap();
    let c = igrf14_interval(epoch).unwrap();
    for i in 0..n {
        let p = SphericalPoint::from_cartesian(&(r + Vector3::new(f64::from(i % 7), 0.0, 0.0)));
        acc += field_cartesian_nt(std::hint::black_box(&c), &p, 13).x;
    }
    let t2 = thread_cpu_ns().unwrap();
    println!(
        "  of which time interpolation {:.0} ns, synthesis {:.0} ns ({ok} {acc:e})",
        (t1 - t0) as f64 / f64::from(n),
        (t2 - t1) as f64 / f64::from(n)
    );
}
