//! Validation of `sim::env::atmosphere` (issue 5, *Validation*):
//! - NRLMSISE-00 against `pymsis` 0.13 with `version=0` (NRL's Fortran NRLMSISE-00, `gtd7d`)
//!   on 1800 points at 200–800 km, 4 epochs, 12 positions, F10.7/F10.7a in {70, 150, 250},
//!   Ap in {4, 15, 50}, generated offline by `tools/reference/atmosphere_pymsis.py`.
//!   Goal (issue): total mass density within 1 % everywhere.
//! - The exponential model against the published Vallado (2013) table 8-4.
use hifitime::Epoch;
use serde_json::Value;
use sim::env::EnvError;
use sim::env::atmosphere::{
    ExponentialAtmosphere, SpaceWeather, nrlmsise00, nrlmsise00_density_kg_m3,
};

const PYMSIS: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/atmosphere_pymsis.json"
));
const VALLADO: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/atmosphere_vallado_table8_4.csv"
));

/// `YYYY-MM-DDThh:mm:ssZ` (the generator's format) as a UTC epoch.
fn utc(text: &str) -> Epoch {
    let n = |a: usize, b: usize| text[a..b].parse::<u8>().unwrap();
    let year = text[0..4].parse::<i32>().unwrap();
    Epoch::from_gregorian_utc(year, n(5, 7), n(8, 10), n(11, 13), n(14, 16), n(17, 19), 0)
}

struct Point {
    epoch: Epoch,
    lat_deg: f64,
    lon_deg: f64,
    alt_km: f64,
    sw: SpaceWeather,
    /// rho, N2, O2, O, He, H, Ar, N, anomalous O, T (pymsis's order).
    reference: [f64; 10],
}

fn pymsis_points() -> Vec<Point> {
    let doc: Value = serde_json::from_str(PYMSIS).unwrap();
    let columns: Vec<&str> = doc["columns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    assert_eq!(columns[7], "rho_kg_m3");
    assert_eq!(columns[16], "t_k");
    doc["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|row| {
            let f = |i: usize| row[i].as_f64().unwrap();
            let mut reference = [0.0; 10];
            for (k, r) in reference.iter_mut().enumerate() {
                *r = f(7 + k);
            }
            Point {
                epoch: utc(row[0].as_str().unwrap()),
                lat_deg: f(1),
                lon_deg: f(2),
                alt_km: f(3),
                sw: SpaceWeather {
                    f107: f(4),
                    f107a: f(5),
                    ap: f(6),
                },
                reference,
            }
        })
        .collect()
}

#[test]
fn nrlmsise00_matches_pymsis_within_one_percent_200_to_800_km() {
    let points = pymsis_points();
    assert_eq!(points.len(), 1800);
    let names = [
        "rho",
        "N2",
        "O2",
        "O",
        "He",
        "H",
        "Ar",
        "N",
        "anomalous O",
        "T",
    ];
    let mut worst = [(0.0_f64, 0usize); 10];
    for (i, p) in points.iter().enumerate() {
        assert!((200.0..=800.0).contains(&p.alt_km));
        let out = nrlmsise00(
            p.epoch,
            p.lat_deg.to_radians(),
            p.lon_deg.to_radians(),
            p.alt_km * 1e3,
            &p.sw,
        )
        .unwrap();
        let ours = [
            out.rho_kg_m3,
            out.n_n2_m3,
            out.n_o2_m3,
            out.n_o_m3,
            out.n_he_m3,
            out.n_h_m3,
            out.n_ar_m3,
            out.n_n_m3,
            out.n_anomalous_o_m3,
            out.t_k,
        ];
        for k in 0..10 {
            // Anomalous O is ~0 at 200 km (1e-2 m⁻³ in a 1e16 m⁻³ gas): compare it only
            // where it carries mass.
            if k == 8 && p.reference[k] < 1e6 {
                continue;
            }
            let rel = (ours[k] / p.reference[k] - 1.0).abs();
            if rel > worst[k].0 {
                worst[k] = (rel, i);
            }
        }
        let rho = nrlmsise00_density_kg_m3(
            p.epoch,
            p.lat_deg.to_radians(),
            p.lon_deg.to_radians(),
            p.alt_km * 1e3,
            &p.sw,
        )
        .unwrap();
        assert_eq!(rho, out.rho_kg_m3);
    }
    for (k, (rel, i)) in worst.iter().enumerate() {
        let p = &points[*i];
        println!(
            "max |rel err| {:<12} {rel:.2e} at {} km, lat {}, lon {}, F10.7 {}/{}, Ap {}",
            names[k], p.alt_km, p.lat_deg, p.lon_deg, p.sw.f107, p.sw.f107a, p.sw.ap
        );
    }
    // Total mass density: the goal.
    assert!(worst[0].0 <= 0.01, "rho: {:.3e}", worst[0].0);
    // The species and temperature too (single-precision Fortran vs double; 7 digits).
    for (k, (rel, _)) in worst.iter().enumerate() {
        assert!(*rel <= 0.01, "{}: {rel:.3e}", names[k]);
    }
}

#[test]
fn nrlmsise00_responds_to_drivers_as_the_reference_does() {
    // Higher solar flux and geomagnetic activity heat and expand the thermosphere:
    // density at 400 km rises with each (pymsis grid shows the same ordering).
    let e = utc("2015-01-22T08:00:00Z");
    let (lat, lon) = (0.3, 1.2);
    let rho = |f107: f64, f107a: f64, ap: f64| {
        nrlmsise00_density_kg_m3(e, lat, lon, 4e5, &SpaceWeather { f107, f107a, ap }).unwrap()
    };
    assert!(rho(70.0, 70.0, 4.0) < rho(150.0, 150.0, 4.0));
    assert!(rho(150.0, 150.0, 4.0) < rho(250.0, 250.0, 4.0));
    assert!(rho(150.0, 150.0, 4.0) < rho(150.0, 150.0, 50.0));
    assert_eq!(
        nrlmsise00_density_kg_m3(e, lat, lon, 4e5, &SpaceWeather::default()).unwrap(),
        rho(150.0, 150.0, 4.0)
    );
}

/// The published table, parsed: (h0 km, rho0 kg/m³, H km).
fn vallado_rows() -> Vec<(f64, f64, f64)> {
    VALLADO
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
            (v[0], v[1], v[2])
        })
        .collect()
}

#[test]
fn exponential_reproduces_vallado_table_8_4_at_its_base_altitudes() {
    let rows = vallado_rows();
    assert_eq!(rows.len(), 28);
    for &(h0, rho0, _) in &rows {
        let rho = ExponentialAtmosphere::density_kg_m3(h0 * 1e3).unwrap();
        assert!((rho / rho0 - 1.0).abs() < 1e-12, "{h0} km: {rho} vs {rho0}");
    }
}

#[test]
fn exponential_bands_meet_the_next_published_base_density() {
    // The table's scale heights are H = Δh / ln(ρ₀/ρ₁) to four digits, so the profile
    // arriving at each base from below reproduces the next published ρ₀ (0.14 % at 25 km,
    // ≤ 1e-4 above): this checks the band selection, the sign and the km units of H.
    let rows = vallado_rows();
    for w in rows.windows(2) {
        let (h1, rho1, _) = w[1];
        let below = ExponentialAtmosphere::density_kg_m3(h1 * 1e3 - 1e-6).unwrap();
        let tol = if h1 <= 25.0 { 2e-3 } else { 1e-4 };
        assert!(
            (below / rho1 - 1.0).abs() < tol,
            "{h1} km: {below} vs {rho1}"
        );
        // Half way up the band the density is the geometric mean of its ends.
        let (h0, rho0, _) = w[0];
        let mid = ExponentialAtmosphere::density_kg_m3(0.5 * (h0 + h1) * 1e3).unwrap();
        assert!(
            (mid / (rho0 * rho1).sqrt() - 1.0).abs() < tol,
            "{h0}–{h1} km: {mid}"
        );
    }
}

#[test]
fn exponential_is_the_same_order_as_nrlmsise00_at_moderate_activity() {
    // A plausibility bound, not an accuracy claim: the static table (CIRA-72 mean) and
    // NRLMSISE-00 at F10.7 = 150, Ap = 4 agree within a factor 3 at 200–800 km when
    // NRLMSISE-00 is averaged over local time.
    let e = utc("2015-03-20T00:00:00Z");
    for alt_km in [200.0, 300.0, 400.0, 500.0, 600.0, 700.0, 800.0] {
        let n = 24;
        let mean = (0..n)
            .map(|k| {
                let lon = (k as f64) * std::f64::consts::TAU / n as f64;
                nrlmsise00_density_kg_m3(e, 0.0, lon, alt_km * 1e3, &SpaceWeather::default())
                    .unwrap()
            })
            .sum::<f64>()
            / n as f64;
        let exp = ExponentialAtmosphere::density_kg_m3(alt_km * 1e3).unwrap();
        let ratio = exp / mean;
        assert!(
            (1.0 / 3.0..3.0).contains(&ratio),
            "{alt_km} km: ratio {ratio}"
        );
    }
}

#[test]
fn bad_inputs_are_errors_naming_the_argument() {
    let e = utc("2015-01-22T08:00:00Z");
    let sw = SpaceWeather::default();
    let err = nrlmsise00_density_kg_m3(e, 0.0, 0.0, -10.0, &sw).unwrap_err();
    assert!(matches!(
        err,
        EnvError::BelowSurface {
            argument: "alt_m",
            ..
        }
    ));
    let msg = nrlmsise00_density_kg_m3(e, 2.0, 0.0, 4e5, &sw)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("lat_rad") && msg.contains("rad"), "{msg}");
    let sw_bad = SpaceWeather { f107: 20.0, ..sw };
    let msg = nrlmsise00_density_kg_m3(e, 0.0, 0.0, 4e5, &sw_bad)
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("f107") && msg.contains("[50, 400] sfu"),
        "{msg}"
    );
    let msg = ExponentialAtmosphere::density_kg_m3(2e6)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("alt_m"), "{msg}");
}
