//! Spherical-harmonic gravity (`sim::env::gravity`, SPEC §7) against closed forms, its own
//! potential, and reference values generated offline:
//! - `tests/data/gravity_mpmath.json` (tools/reference/gravity_mpmath.py): an independent
//!   60-digit evaluation (closed-form Legendre polynomials, numerical gradient);
//! - `tests/data/gravity_satkit.json` (tools/reference/gravity_satkit.py): satkit 0.24.1.
use nalgebra::Vector3;
use serde_json::Value;
use sim::env::EnvError;
use sim::env::gravity::{GravityModel, egm96_field};

const MU: f64 = 3.986004415e14;
const RE: f64 = 6378136.3;

fn v3(v: &Value) -> Vector3<f64> {
    let a = v.as_array().unwrap();
    Vector3::new(
        a[0].as_f64().unwrap(),
        a[1].as_f64().unwrap(),
        a[2].as_f64().unwrap(),
    )
}

fn load(text: &str) -> (Vec<Vector3<f64>>, Vec<Value>) {
    let doc: Value = serde_json::from_str(text).unwrap();
    let pos = doc["positions_itrf_m"]
        .as_array()
        .unwrap()
        .iter()
        .map(v3)
        .collect();
    (pos, doc["cases"].as_array().unwrap().clone())
}

fn model(case: &Value) -> GravityModel {
    let (n, m) = (
        case["degree"].as_u64().unwrap() as usize,
        case["order"].as_u64().unwrap() as usize,
    );
    match case["model"].as_str().unwrap() {
        "egm96" => GravityModel::egm96(n, m).unwrap(),
        "jgm3" => GravityModel::jgm3(n, m).unwrap(),
        other => panic!("{other}"),
    }
}

/// Vallado, *Fundamentals of Astrodynamics and Applications*, 4th ed., eq. 8-30.
fn j2_closed_form(mu: f64, re: f64, j2: f64, r: &Vector3<f64>) -> Vector3<f64> {
    let r2 = r.norm_squared();
    let rn = r2.sqrt();
    let z2 = r.z * r.z / r2;
    let k = -1.5 * j2 * mu * re * re / (r2 * r2 * rn);
    Vector3::new(
        r.x * (1.0 - 5.0 * z2),
        r.y * (1.0 - 5.0 * z2),
        r.z * (3.0 - 5.0 * z2),
    ) * k
}

fn sample_points() -> Vec<Vector3<f64>> {
    let mut pts = vec![
        Vector3::new(0.0, 0.0, 6.978e6),
        Vector3::new(0.0, 0.0, -4.2164e7),
        Vector3::new(7.0e6, 0.0, 0.0),
        Vector3::new(0.0, -6.5e6, 1.0e3),
    ];
    for i in 0..40 {
        let t = i as f64;
        let r = 6.6e6 + 9.0e5 * (0.37 * t).sin().abs() + if i % 7 == 0 { 3.5e7 } else { 0.0 };
        let colat = (0.5 + 0.5 * (1.3 * t + 0.2).cos()).clamp(0.0, 1.0).acos() * 2.0;
        let lon = 2.1 * t;
        pts.push(Vector3::new(
            r * colat.sin() * lon.cos(),
            r * colat.sin() * lon.sin(),
            r * colat.cos(),
        ));
    }
    pts
}

#[test]
fn point_mass_is_the_central_field() {
    let g = GravityModel::point_mass(MU, RE).unwrap();
    for r in sample_points() {
        let a = g.acceleration_itrf_m_s2(&r);
        let expected = -r * MU / r.norm().powi(3);
        assert!(
            (a - expected).norm() <= 1e-15 * expected.norm(),
            "{r}: {a} vs {expected}"
        );
        assert_eq!(g.perturbation_acceleration_itrf_m_s2(&r), Vector3::zeros());
    }
    assert_eq!(
        (g.mu_m3_s2(), g.radius_m(), g.degree(), g.j2()),
        (MU, RE, 0, 0.0)
    );
}

#[test]
fn j2_only_matches_the_cartesian_closed_form_and_egm96_degree_2_order_0() {
    let j2 = -5f64.sqrt() * egm96_field().unwrap().coefficient(2, 0).unwrap().0;
    let g = GravityModel::j2_only(MU, RE, j2).unwrap();
    assert!((g.j2() / j2 - 1.0).abs() < 1e-15);
    let e20 = GravityModel::egm96(2, 0).unwrap();
    for r in sample_points() {
        let expected = j2_closed_form(MU, RE, j2, &r);
        let pert = g.perturbation_acceleration_itrf_m_s2(&r);
        assert!(
            (pert - expected).norm() <= 1e-14 * expected.norm(),
            "{r}: {pert} vs {expected}"
        );
        // EGM96 has C̄10 = 0: its degree-2 zonal truncation is the J2 field.
        let p20 = e20.perturbation_acceleration_itrf_m_s2(&r);
        assert!(
            (p20 - pert).norm() <= 1e-14 * pert.norm(),
            "{r}: {p20} vs {pert}"
        );
        let total = g.acceleration_itrf_m_s2(&r);
        let central = -r * MU / r.norm().powi(3);
        assert!((total - central - expected).norm() <= 1e-15 * total.norm());
    }
}

#[test]
fn constants_override_scales_as_the_series_says() {
    let j2 = 1.08263e-3;
    let base = GravityModel::j2_only(MU, RE, j2).unwrap();
    // Other tool's constants: central term ∝ μ, degree-2 term ∝ μ R².
    let other = base.with_constants(2.0 * MU, 1.5 * RE).unwrap();
    let r = Vector3::new(4.1e6, -3.3e6, 4.4e6);
    let expected = j2_closed_form(2.0 * MU, 1.5 * RE, j2, &r);
    let got = other.perturbation_acceleration_itrf_m_s2(&r);
    assert!((got - expected).norm() <= 1e-14 * expected.norm());
    assert_eq!((other.mu_m3_s2(), other.radius_m()), (2.0 * MU, 1.5 * RE));
    // J2 override on a full field changes exactly the J2 part (linearity in C̄20).
    let full = GravityModel::egm96(8, 8).unwrap();
    let j2_egm = full.j2();
    let swapped = full.with_j2(1.0e-3).unwrap();
    let delta = swapped.acceleration_itrf_m_s2(&r) - full.acceleration_itrf_m_s2(&r);
    let expected = j2_closed_form(MU, RE, 1.0e-3, &r) - j2_closed_form(MU, RE, j2_egm, &r);
    assert!(
        (delta - expected).norm() <= 1e-9 * expected.norm(),
        "{delta} vs {expected}"
    );
    assert_eq!(swapped.j2(), 1.0e-3);
}

#[test]
fn acceleration_is_the_gradient_of_the_potential() {
    let g = GravityModel::egm96(36, 36).unwrap();
    let h = 1.0; // m; truncation (36 h/r)² ≈ 3e-11, rounding ε U/h ≈ 4e-12 m/s²
    for r in sample_points() {
        let u = |p: Vector3<f64>| g.perturbation_potential_m2_s2(&p);
        let grad = Vector3::new(
            (u(r + Vector3::x() * h) - u(r - Vector3::x() * h)) / (2.0 * h),
            (u(r + Vector3::y() * h) - u(r - Vector3::y() * h)) / (2.0 * h),
            (u(r + Vector3::z() * h) - u(r - Vector3::z() * h)) / (2.0 * h),
        );
        let a = g.perturbation_acceleration_itrf_m_s2(&r);
        assert!((a - grad).norm() <= 1e-8 * a.norm(), "{r}: {a} vs {grad}");
        let total = g.potential_m2_s2(&r) - MU / r.norm();
        assert!((total - u(r)).abs() <= 1e-9 * u(r).abs());
    }
}

#[test]
fn poles_are_finite_and_continuous() {
    let g = GravityModel::egm96(36, 36).unwrap();
    for &(r, sign) in &[(6.978e6, 1.0), (6.978e6, -1.0), (4.2164e7, 1.0)] {
        let pole = Vector3::new(0.0, 0.0, sign * r);
        let a0 = g.acceleration_itrf_m_s2(&pole);
        assert!(a0.iter().all(|x| x.is_finite()), "{a0}");
        // Horizontal components at the pole come only from the order-1 terms.
        let zonal = GravityModel::egm96(36, 0)
            .unwrap()
            .acceleration_itrf_m_s2(&pole);
        assert!(
            zonal.x == 0.0 && zonal.y == 0.0 && zonal.z.is_finite(),
            "{zonal}"
        );
        for colat in [1e-12, 1e-9, 1e-6] {
            for lon in [0.0, 1.0, 2.5, -2.0] {
                let p = Vector3::new(
                    r * f64::sin(colat) * f64::cos(lon),
                    r * f64::sin(colat) * f64::sin(lon),
                    sign * r * f64::cos(colat),
                );
                let a = g.acceleration_itrf_m_s2(&p);
                // |∂a/∂x| ≈ 3μ/r³ ≈ 4e-6 /s: a 1e-6 rad step moves ≤ 3e-5 m/s².
                let bound = 4.0 * 3.0 * MU / r.powi(3) * r * colat + 1e-14 * a0.norm();
                assert!(
                    (a - a0).norm() <= bound,
                    "colat {colat} lon {lon}: {a} vs {a0}"
                );
            }
        }
    }
}

#[test]
fn matches_independent_60_digit_reference_to_1e_12() {
    let (positions, cases) = load(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/gravity_mpmath.json"
    )));
    assert!(positions.len() >= 100);
    for case in &cases {
        let g = model(case);
        let acc = case["pert_acc_m_s2"].as_array().unwrap();
        let pot = case["pert_potential_m2_s2"].as_array().unwrap();
        let (mut worst_acc, mut worst_pot) = (0.0f64, 0.0f64);
        for (i, r) in positions.iter().enumerate() {
            let reference = v3(&acc[i]);
            let err = (g.perturbation_acceleration_itrf_m_s2(r) - reference).norm();
            worst_acc = worst_acc.max(err / reference.norm());
            // The perturbing potential crosses zero: relative to the J2 scale μ/r (R/r)² 1e-3.
            let u = pot[i].as_f64().unwrap();
            let scale = u.abs().max(1e-3 * MU / r.norm() * (RE / r.norm()).powi(2));
            worst_pot = worst_pot.max((g.perturbation_potential_m2_s2(r) - u).abs() / scale);
        }
        eprintln!(
            "mpmath egm96 {}x{}: perturbing acceleration {worst_acc:.2e}, potential {worst_pot:.2e} (relative)",
            g.degree(),
            g.order()
        );
        assert!(
            worst_acc <= 1e-12 && worst_pot <= 1e-12,
            "{}x{}: {worst_acc:e} {worst_pot:e}",
            g.degree(),
            g.order()
        );
    }
}

#[test]
fn matches_satkit_egm96_and_jgm3() {
    let (positions, cases) = load(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/gravity_satkit.json"
    )));
    assert!(positions.len() >= 100);
    for case in &cases {
        let g = model(case);
        let acc = case["acc_m_s2"].as_array().unwrap();
        // satkit returns the total, summed with the central term inside its recursion: it
        // carries ~6 ulp of |a| of rounding (measured against the mpmath reference), which
        // at GEO is 3e-11 of the perturbation. Tolerance: 1e-12 |a_pert| + 8 ulp |a|.
        let (mut worst_pert, mut worst_ulp) = (0.0f64, 0.0f64);
        for (i, r) in positions.iter().enumerate() {
            let reference = v3(&acc[i]);
            let pert = g.perturbation_acceleration_itrf_m_s2(r).norm();
            let err = (g.acceleration_itrf_m_s2(r) - reference).norm();
            let ulp = f64::EPSILON * reference.norm();
            worst_pert = worst_pert.max(err / pert);
            worst_ulp = worst_ulp.max(err / ulp);
            assert!(
                err <= 1e-12 * pert + 8.0 * ulp,
                "{} {}x{} at {r}: {err:e}",
                case["model"],
                g.degree(),
                g.order()
            );
        }
        eprintln!(
            "satkit {} {}x{}: worst |Δa|/|a_pert| {worst_pert:.2e}, worst |Δa|/ulp(|a|) {worst_ulp:.1}",
            case["model"],
            g.degree(),
            g.order()
        );
    }
}

#[test]
fn bad_arguments_are_named_errors() {
    let e = GravityModel::egm96(37, 0).unwrap_err();
    assert!(
        matches!(
            e,
            EnvError::OutOfRange {
                argument: "degree",
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("[0, 36]"), "{e}");
    let e = GravityModel::jgm3(8, 9).unwrap_err();
    assert!(
        matches!(
            e,
            EnvError::OutOfRange {
                argument: "order",
                ..
            }
        ),
        "{e}"
    );
    assert!(matches!(
        GravityModel::point_mass(f64::NAN, RE),
        Err(EnvError::NotFinite {
            argument: "mu_m3_s2",
            ..
        })
    ));
    assert!(matches!(
        GravityModel::j2_only(MU, -1.0, 1e-3),
        Err(EnvError::OutOfRange {
            argument: "re_m",
            ..
        })
    ));
    assert!(matches!(
        GravityModel::j2_only(MU, RE, f64::INFINITY),
        Err(EnvError::NotFinite { argument: "j2", .. })
    ));
    assert!(matches!(
        GravityModel::point_mass(MU, RE).unwrap().with_j2(1e-3),
        Err(EnvError::OutOfRange {
            argument: "degree",
            ..
        })
    ));
    let g = GravityModel::egm96(8, 8).unwrap();
    assert!(matches!(
        g.checked_acceleration_itrf_m_s2(&Vector3::new(7e6, f64::NAN, 0.0)),
        Err(EnvError::NotFinite {
            argument: "r_itrf_m",
            ..
        })
    ));
    // km given for m: 7000 m from the centre, 6 371 130 m below the equator.
    let e = g
        .checked_acceleration_itrf_m_s2(&Vector3::new(7e3, 0.0, 0.0))
        .unwrap_err();
    match e {
        EnvError::BelowSurface {
            argument: "r_itrf_m",
            alt_m,
            ..
        } => assert!((alt_m + 6_371_137.0).abs() < 1e-6),
        other => panic!("{other}"),
    }
    // WGS84 (a = 6378137 m, b = 6356752.314245 m): 1 m above the pole is fine, 1 m below
    // the pole and 1 m below the equator are not.
    assert!(
        g.checked_acceleration_itrf_m_s2(&Vector3::new(0.0, 0.0, -6_356_753.4))
            .is_ok()
    );
    assert!(
        g.checked_acceleration_itrf_m_s2(&Vector3::new(0.0, 0.0, 6_356_751.3))
            .is_err()
    );
    assert!(
        g.checked_acceleration_itrf_m_s2(&Vector3::new(0.0, 6_378_136.0, 0.0))
            .is_err()
    );
    let ok = g
        .checked_acceleration_itrf_m_s2(&Vector3::new(6_378_138.0, 0.0, 0.0))
        .unwrap();
    assert_eq!(
        ok,
        g.acceleration_itrf_m_s2(&Vector3::new(6_378_138.0, 0.0, 0.0))
    );
}
