//! Surface forces (issue 5, SPEC §7): conical Earth shadow against satkit 0.24.1 and
//! against the cone geometry; flat-plate drag and solar pressure against closed forms
//! (photon-momentum balance, projected areas) and physical properties.
use nalgebra::{Rotation3, Unit, Vector3};
use proptest::prelude::*;
use serde_json::Value;
use sim::env::surface::{
    ForceTorque, Plate, PlateModel, SOLAR_PRESSURE_1AU_N_M2, SUN_RADIUS_M, SunTrackingPanel,
    atmosphere_relative_velocity, cannonball_drag_acceleration_m_s2,
    cannonball_srp_acceleration_m_s2, drag_force_torque_body, shadow_fraction, shadow_function,
    srp_force_torque_body, umbra_function,
};

type V3 = Vector3<f64>;

const SATKIT: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/surface_satkit.json"
));
const AU_M: f64 = 149_597_870_700.0;
const R_E: f64 = 6_378_137.0;

fn v3(v: &Value) -> V3 {
    V3::new(
        v[0].as_f64().unwrap(),
        v[1].as_f64().unwrap(),
        v[2].as_f64().unwrap(),
    )
}

struct Orbit {
    radius: f64,
    inc: f64,
    raan: f64,
    n: f64,
    sun: V3,
}

impl Orbit {
    fn from_json(j: &Value) -> Self {
        let o = &j["orbit"];
        let radius = o["radius_m"].as_f64().unwrap();
        let mu = o["mu_m3_s2"].as_f64().unwrap();
        Self {
            radius,
            inc: o["inc_rad"].as_f64().unwrap(),
            raan: o["raan_rad"].as_f64().unwrap(),
            n: (mu / radius.powi(3)).sqrt(),
            sun: v3(&o["r_sun_m"]),
        }
    }
    /// The generator's circular-orbit formula (tools/reference/surface_satkit.py).
    fn pos(&self, t: f64) -> V3 {
        let u = self.n * t;
        let (su, cu) = u.sin_cos();
        let (so, co) = self.raan.sin_cos();
        let (si, ci) = self.inc.sin_cos();
        V3::new(co * cu - so * su * ci, so * cu + co * su * ci, su * si) * self.radius
    }
}

/// Root of `f` on `[lo, hi]` by bisection (sign change assumed).
fn bisect(mut lo: f64, mut hi: f64, f: impl Fn(f64) -> f64) -> f64 {
    let flo = f(lo);
    assert!(flo * f(hi) < 0.0, "no sign change on [{lo}, {hi}]");
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (f(mid) < 0.0) == (flo < 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-9 {
            break;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn shadow_fraction_matches_satkit_cases() {
    let j: Value = serde_json::from_str(SATKIT).unwrap();
    let (mut worst_satkit, mut worst_mp) = (0.0_f64, 0.0_f64);
    let mut partial = 0;
    for c in j["cases"].as_array().unwrap() {
        let nu = shadow_fraction(&v3(&c["r_sat_m"]), &v3(&c["r_sun_m"]));
        let want = c["nu"].as_f64().unwrap();
        worst_satkit = worst_satkit.max((nu - want).abs());
        worst_mp = worst_mp.max((nu - c["nu_mp"].as_f64().unwrap()).abs());
        if want > 0.0 && want < 1.0 {
            partial += 1;
        }
    }
    assert!(partial >= 20, "too few penumbra/annular cases: {partial}");
    assert!(
        worst_satkit < 1e-9,
        "worst |ν − ν_satkit| = {worst_satkit:e}"
    );
    assert!(worst_mp < 1e-12, "worst |ν − ν_mpmath| = {worst_mp:e}");
}

#[test]
fn orbit_samples_and_eclipse_events_match_satkit() {
    let j: Value = serde_json::from_str(SATKIT).unwrap();
    let orbit = Orbit::from_json(&j);
    // satkit evaluates the textbook acos form in double precision, which loses up to
    // ~1e-6 near the penumbra edges (its 50-digit evaluation is `nu_mp`); ours keeps ~1e-12.
    let (mut worst_satkit, mut worst_mp) = (0.0_f64, 0.0_f64);
    for s in j["orbit_samples"].as_array().unwrap() {
        let t = s[0].as_f64().unwrap();
        let nu = shadow_fraction(&orbit.pos(t), &orbit.sun);
        worst_satkit = worst_satkit.max((nu - s[1].as_f64().unwrap()).abs());
        worst_mp = worst_mp.max((nu - s[2].as_f64().unwrap()).abs());
    }
    assert!(
        worst_satkit < 1e-6,
        "worst |ν − ν_satkit| along the orbit = {worst_satkit:e}"
    );
    assert!(
        worst_mp < 1e-12,
        "worst |ν − ν_mpmath| along the orbit = {worst_mp:e}"
    );

    let ev = &j["events"];
    let get = |k: &str| ev[k].as_f64().unwrap();
    let pen = |t: f64| shadow_function(&orbit.pos(t), &orbit.sun);
    let umb = |t: f64| umbra_function(&orbit.pos(t), &orbit.sun);
    // Bracket each event ±5 s around satkit's time (penumbra lasts ≈ 10 s at 600 km) and
    // find our own zero; the event functions' signs must be the documented ones.
    let cases = [
        (
            "penumbra_entry_s",
            get("penumbra_entry_s"),
            &pen as &dyn Fn(f64) -> f64,
            -1.0,
        ),
        ("umbra_entry_s", get("umbra_entry_s"), &umb, -1.0),
        ("umbra_exit_s", get("umbra_exit_s"), &umb, 1.0),
        ("penumbra_exit_s", get("penumbra_exit_s"), &pen, 1.0),
    ];
    for (name, t_ref, f, slope) in cases {
        let (lo, hi) = (t_ref - 5.0, t_ref + 5.0);
        assert!(
            f(lo) * slope < 0.0 && f(hi) * slope > 0.0,
            "{name}: wrong sign pattern"
        );
        let t = bisect(lo, hi, f);
        // satkit's event times are bisected to 1e-7 s on its ν.
        assert!(
            (t - t_ref).abs() < 1e-3,
            "{name}: {t} s vs satkit {t_ref} s"
        );
    }
    // Monotonic through the penumbra: ν falls from entry to umbra, rises from umbra to exit.
    let steps = 2000;
    let mut prev = 1.0;
    for k in 0..=steps {
        let t = get("penumbra_entry_s")
            + (get("umbra_entry_s") - get("penumbra_entry_s")) * f64::from(k) / f64::from(steps);
        let nu = shadow_fraction(&orbit.pos(t), &orbit.sun);
        assert!(
            nu <= prev + 1e-15,
            "ν not decreasing at t = {t}: {nu} > {prev}"
        );
        prev = nu;
    }
    assert!(prev < 1e-6);
    let mut prev = 0.0;
    for k in 0..=steps {
        let t = get("umbra_exit_s")
            + (get("penumbra_exit_s") - get("umbra_exit_s")) * f64::from(k) / f64::from(steps);
        let nu = shadow_fraction(&orbit.pos(t), &orbit.sun);
        assert!(nu >= prev - 1e-15, "ν not increasing at t = {t}");
        prev = nu;
    }
    assert!(prev > 1.0 - 1e-6);
}

/// A point at distance `r` from the Earth's centre on a cone with vertex on the shadow
/// axis at `x_v` (signed, along the Sun direction +x) and half-angle `alpha`, opening
/// toward −x; the meridian plane is x–y.
fn point_on_cone(x_v: f64, alpha: f64, r: f64, toward_minus_x: bool) -> V3 {
    // P = (x_v + s t_x, s t_y, 0) with unit direction t; |P| = r solves a quadratic in s.
    let t = if toward_minus_x {
        V3::new(-alpha.cos(), alpha.sin(), 0.0)
    } else {
        V3::new(alpha.cos(), alpha.sin(), 0.0)
    };
    let v = V3::new(x_v, 0.0, 0.0);
    let b = v.dot(&t);
    let c = v.norm_squared() - r * r;
    // Both vertices lie ≈ 1.4e9 m from the Earth, so the line crosses the sphere |P| = r
    // twice: keep the crossing on the anti-Sun side (x < 0).
    let q = (b * b - c).sqrt();
    let (p1, p2) = (v + t * (-b - q), v + t * (-b + q));
    if p1.x < 0.0 { p1 } else { p2 }
}

#[test]
fn umbra_and_penumbra_cone_boundaries_from_geometry() {
    // Sun on +x at 1 AU. Penumbra cone: internal common tangent of the two spheres, vertex
    // between them at x = R_E d/(R_S + R_E) (≈ 1.36e9 m), sin α = (R_S + R_E)/d. Umbra cone: external
    // tangent, vertex behind the Earth at x = −R_E d/(R_S − R_E), sin α = (R_S − R_E)/d.
    let d = AU_M;
    let sun = V3::new(d, 0.0, 0.0);
    let (rs, re) = (SUN_RADIUS_M, R_E);
    let xp = re * d / (rs + re);
    let ap = ((rs + re) / d).asin();
    let xu = -re * d / (rs - re);
    let au = ((rs - re) / d).asin();
    for r in [6.978e6, 1.2e7, 4.2164e7, 4.0e8] {
        // The penumbra cone opens toward −x from its vertex in front of the Earth.
        let p = point_on_cone(xp, ap, r, true);
        assert!(p.x < 0.0);
        let out = p + V3::new(0.0, 1.0, 0.0) * (1e-6 * r);
        let inn = p - V3::new(0.0, 1.0, 0.0) * (1e-6 * r);
        assert!(
            shadow_function(&p, &sun).abs() < 1e-9,
            "r = {r}: {}",
            shadow_function(&p, &sun)
        );
        assert_eq!(shadow_fraction(&out, &sun), 1.0, "r = {r}");
        let nu_in = shadow_fraction(&inn, &sun);
        assert!(nu_in < 1.0 && nu_in > 0.99, "r = {r}: {nu_in}");
        // The umbra cone narrows toward its vertex behind the Earth (direction +x from it).
        let q = point_on_cone(xu, au, r, false);
        assert!(q.x < 0.0);
        assert!(
            umbra_function(&q, &sun).abs() < 1e-9,
            "r = {r}: {}",
            umbra_function(&q, &sun)
        );
        let out = q + V3::new(0.0, 1.0, 0.0) * (1e-6 * r);
        let inn = q - V3::new(0.0, 1.0, 0.0) * (1e-6 * r);
        assert_eq!(shadow_fraction(&inn, &sun), 0.0, "r = {r}");
        let nu_out = shadow_fraction(&out, &sun);
        assert!(nu_out > 0.0 && nu_out < 0.01, "r = {r}: {nu_out}");
    }
    // Broadside and behind the Earth at 600 km.
    let r = R_E + 600e3;
    assert_eq!(shadow_fraction(&V3::new(0.0, r, 0.0), &sun), 1.0);
    assert_eq!(shadow_fraction(&V3::new(0.0, 0.0, -r), &sun), 1.0);
    assert_eq!(shadow_fraction(&V3::new(-r, 0.0, 0.0), &sun), 0.0);
}

#[test]
fn eclipse_angles_against_the_cylinder_closed_form() {
    // Satellite at angle φ from the anti-Sun axis, radius r: P = r(−cos φ, sin φ, 0), Sun
    // on +x. Seen from P the Earth's centre and the Sun are c = φ + O(δ) apart (δ ≈ r/AU,
    // the Sun's parallax), and the Earth's apparent radius is b = asin(R_E/r), which is
    // also the cylindrical-shadow edge (r sin φ = R_E). Hence the conical edges in closed
    // form: penumbra entry φ = b + a, umbra entry φ = b − a, a the Sun's apparent radius.
    let sun = V3::new(AU_M, 0.0, 0.0);
    let r = R_E + 600e3;
    let at = |phi: f64| V3::new(-r * phi.cos(), r * phi.sin(), 0.0);
    let phi_pen = bisect(0.0, std::f64::consts::FRAC_PI_2, |p| {
        shadow_function(&at(p), &sun)
    });
    let phi_umb = bisect(0.0, std::f64::consts::FRAC_PI_2, |p| {
        umbra_function(&at(p), &sun)
    });
    let a = (SUN_RADIUS_M / (AU_M + r)).asin();
    let phi_cyl = (R_E / r).asin();
    let delta = r / AU_M;
    assert!(
        phi_umb < phi_cyl && phi_cyl < phi_pen,
        "{phi_umb} {phi_cyl} {phi_pen}"
    );
    assert!(
        (phi_pen - (phi_cyl + a)).abs() < 2.0 * delta,
        "{phi_pen} vs {}",
        phi_cyl + a
    );
    assert!(
        (phi_umb - (phi_cyl - a)).abs() < 2.0 * delta,
        "{phi_umb} vs {}",
        phi_cyl - a
    );
    // On a circular orbit through the shadow axis the penumbra passage lasts 2a/n.
    let n = (3.986004418e14 / r.powi(3)).sqrt();
    let t_pen = (phi_pen - phi_umb) / n;
    assert!((t_pen - 2.0 * a / n).abs() < 0.05, "{t_pen} s");
}

// ---------------------------------------------------------------------------------------
// Plates: drag and solar radiation pressure

/// SRP force on one plate from the photon-momentum balance (independent of the code's
/// closed form): incident photons travel along −e with momentum flux P; a fraction
/// absorbed gives P A cos θ (−e); specular reflection sends them along −e + 2 cos θ n,
/// so the plate takes P A cos θ ρ_s (−e − (−e + 2 cos θ n)); diffuse (Lambertian)
/// re-emission absorbs the incident momentum and recoils with 2/3 of it along −n.
fn srp_photon_balance(area: f64, n: V3, s: f64, d: f64, e: V3, p: f64) -> V3 {
    let cos = n.dot(&e);
    if cos <= 0.0 {
        return V3::zeros();
    }
    let flux = p * area * cos;
    let absorbed = -e * (flux * (1.0 - s - d));
    let incident_dir = -e;
    let reflected_dir = -e + n * (2.0 * cos);
    let specular = (incident_dir - reflected_dir) * (flux * s);
    let diffuse = (-e - n * (2.0 / 3.0)) * (flux * d);
    absorbed + specular + diffuse
}

/// EO panel normal closest to the Sun for rotation about body y, from the panel angle:
/// the panel normal is (sin ψ, 0, cos ψ) with ψ = atan2(e_x, e_z).
fn eo_panel_normal(e: V3) -> V3 {
    let psi = e.x.atan2(e.z);
    V3::new(psi.sin(), 0.0, psi.cos())
}

fn one_plate_model(area: f64, n: V3, s: f64, d: f64) -> PlateModel {
    PlateModel::new(
        vec![Plate::new(area, n, V3::zeros(), s, d).unwrap()],
        vec![],
    )
    .unwrap()
}

fn bus_only() -> PlateModel {
    PlateModel::new(PlateModel::eo_default().body_plates().to_vec(), vec![]).unwrap()
}

#[test]
fn srp_normal_incidence_and_grazing_closed_forms() {
    let n = V3::new(1.0, 2.0, 2.0) / 3.0;
    let (area, s, d) = (3.0, 0.3, 0.4);
    let m = one_plate_model(area, n, s, d);
    // Sun along n at exactly 1 AU: F = −P A (1 + ρ_s + 2ρ_d/3) n.
    let ft = srp_force_torque_body(&m, &(n * AU_M), 1.0, &V3::zeros()).unwrap();
    let want = -n * (SOLAR_PRESSURE_1AU_N_M2 * area * (1.0 + s + 2.0 * d / 3.0));
    assert!(
        (ft.force_body_n - want).norm() < 1e-12 * want.norm(),
        "{:?} vs {want:?}",
        ft.force_body_n
    );
    // Half shadowed, at 2 AU: a factor ν/4.
    let ft2 = srp_force_torque_body(&m, &(n * 2.0 * AU_M), 0.5, &V3::zeros()).unwrap();
    assert!((ft2.force_body_n - want / 8.0).norm() < 1e-12 * want.norm());
    // Grazing: the Sun in the plate's plane, and just behind it.
    let t = n.cross(&V3::x()).normalize();
    let g = srp_force_torque_body(&m, &(t * AU_M), 1.0, &V3::zeros()).unwrap();
    assert_eq!(g.force_body_n, V3::zeros());
    let behind = srp_force_torque_body(&m, &(-n * AU_M), 1.0, &V3::zeros()).unwrap();
    assert_eq!(behind.force_body_n, V3::zeros());
    // Near grazing the force vanishes like cos θ.
    let eps = 1e-6;
    let e = (t + n * eps).normalize();
    let ng = srp_force_torque_body(&m, &(e * AU_M), 1.0, &V3::zeros()).unwrap();
    assert!(ng.force_body_n.norm() < 2.0 * eps * SOLAR_PRESSURE_1AU_N_M2 * area);
    // Pure absorber: −P A cos θ e; pure specular: −2 P A cos² θ n (M&G eq. 3.75 limits).
    let e = (n + t).normalize();
    let cos = n.dot(&e);
    let absorber = one_plate_model(area, n, 0.0, 0.0);
    let f = srp_force_torque_body(&absorber, &(e * AU_M), 1.0, &V3::zeros())
        .unwrap()
        .force_body_n;
    let want = -e * (SOLAR_PRESSURE_1AU_N_M2 * area * cos);
    assert!((f - want).norm() < 1e-12 * want.norm());
    let mirror = one_plate_model(area, n, 1.0, 0.0);
    let f = srp_force_torque_body(&mirror, &(e * AU_M), 1.0, &V3::zeros())
        .unwrap()
        .force_body_n;
    let want = -n * (2.0 * SOLAR_PRESSURE_1AU_N_M2 * area * cos * cos);
    assert!((f - want).norm() < 1e-12 * want.norm());
}

#[test]
fn drag_flat_plate_closed_form_and_cannonball() {
    // A plate facing the flow: F = −½ ρ C_d A |v|² v̂, same as the cannonball with C_d A/m.
    let (rho, area, cd, mass) = (3.0e-13, 4.0, 2.2, 1000.0);
    let v = V3::new(0.0, 0.0, 7600.0);
    let m = one_plate_model(area, V3::z(), 0.0, 0.0)
        .with_drag_coefficient(cd)
        .unwrap();
    let ft = drag_force_torque_body(&m, &v, rho, &V3::x(), &V3::zeros()).unwrap();
    let want = V3::new(0.0, 0.0, -0.5 * rho * cd * area * 7600.0 * 7600.0);
    assert!((ft.force_body_n - want).norm() < 1e-12 * want.norm());
    let a = cannonball_drag_acceleration_m_s2(rho, &v, cd * area / mass);
    assert!((a * mass - want).norm() < 1e-12 * want.norm());
    // The plate's back face does not feel the flow; at 60° incidence a factor 1/2.
    let back = drag_force_torque_body(&m, &(-v), rho, &V3::x(), &V3::zeros()).unwrap();
    assert_eq!(back.force_body_n, V3::zeros());
    let v60 = V3::new(7600.0 * 60f64.to_radians().sin(), 0.0, 7600.0 * 0.5);
    let f60 = drag_force_torque_body(&m, &v60, rho, &V3::x(), &V3::zeros())
        .unwrap()
        .force_body_n;
    assert!((f60.norm() - 0.5 * want.norm()).abs() < 1e-12 * want.norm());
    assert!((f60.normalize() + v60.normalize()).norm() < 1e-12);
}

#[test]
fn srp_cannonball_matches_a_sunward_absorbing_plate() {
    // Absorbing plate of area A facing the Sun: F/m = P (AU/d)² A/m along −e, which is the
    // cannonball form with C_r = 1.
    let sun = V3::new(AU_M * 0.98, 0.0, 0.0);
    let r = V3::new(0.0, 0.0, 7.0e6);
    let to_sun = sun - r;
    let e = to_sun.normalize();
    let (area, mass) = (5.0, 1000.0);
    let m = one_plate_model(area, e, 0.0, 0.0);
    let f = srp_force_torque_body(&m, &to_sun, 0.7, &V3::zeros())
        .unwrap()
        .force_body_n;
    let a = cannonball_srp_acceleration_m_s2(&r, &sun, area / mass, 0.7);
    assert!((a * mass - f).norm() < 1e-12 * f.norm(), "{a:?} {f:?}");
}

#[test]
fn relative_velocity_of_the_corotating_atmosphere() {
    // ω × r for r = (x, y, z): ω(−y, x, 0).
    let r = V3::new(4.0e6, -5.0e6, 2.0e6);
    let v = V3::new(1.0e3, 2.0e3, 7.0e3);
    let w = 7.292115e-5;
    let want = V3::new(v.x + w * r.y, v.y - w * r.x, v.z);
    assert!((atmosphere_relative_velocity(&r, &v) - want).norm() < 1e-9);
}

fn unit(x: f64, y: f64, z: f64) -> Option<V3> {
    let v = V3::new(x, y, z);
    (v.norm() > 0.1).then(|| v.normalize())
}

fn dir() -> impl Strategy<Value = V3> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64).prop_filter_map("short", |(x, y, z)| unit(x, y, z))
}

/// Drag on the EO model from the projected areas: bus faces A_x|v̂_x| + A_y|v̂_y| + A_z|v̂_z|
/// (half of each pair faces the flow) plus the panels' 50 m² |n·v̂|.
fn eo_drag_closed_form(v: V3, rho: f64, cd: f64, e_sun: V3) -> V3 {
    let u = v.normalize();
    let (ax, ay, az) = (1.6 * 1.4, 2.0 * 1.4, 2.0 * 1.6);
    let area = ax * u.x.abs()
        + ay * u.y.abs()
        + az * u.z.abs()
        + 50.0 * eo_panel_normal(e_sun).dot(&u).abs();
    -u * (0.5 * rho * cd * area * v.norm_squared())
}

/// SRP force and torque on the EO model plate by plate with the photon balance, the torque
/// summed here as Σ (r_cp − r_com) × F_i.
fn eo_srp_reference(e: V3, p: f64, com: V3) -> ForceTorque {
    let (s, d) = (0.2, 0.2);
    let mut out = ForceTorque::default();
    let faces = [
        (V3::x(), 1.0, 1.6 * 1.4),
        (-V3::x(), 1.0, 1.6 * 1.4),
        (V3::y(), 0.8, 2.0 * 1.4),
        (-V3::y(), 0.8, 2.0 * 1.4),
        (V3::z(), 0.7, 2.0 * 1.6),
        (-V3::z(), 0.7, 2.0 * 1.6),
    ];
    for (n, h, a) in faces {
        let f = srp_photon_balance(a, n, s, d, e, p);
        out.force_body_n += f;
        out.torque_body_nm += (n * h - com).cross(&f);
    }
    let n = eo_panel_normal(e);
    for y in [6.3, -6.3] {
        let f = srp_photon_balance(25.0, n, 0.1, 0.1, e, p);
        out.force_body_n += f;
        out.torque_body_nm += (V3::new(0.0, y, 0.0) - com).cross(&f);
    }
    out
}

fn rotated(model: &PlateModel, r: &Rotation3<f64>) -> PlateModel {
    let body = model
        .body_plates()
        .iter()
        .map(|p| {
            Plate::new(
                p.area_m2,
                r * p.normal_body,
                r * p.centre_of_pressure_body_m,
                p.specular,
                p.diffuse,
            )
            .unwrap()
        })
        .collect();
    let panels = model
        .panels()
        .iter()
        .map(|q| {
            let p = q.reference_plate();
            SunTrackingPanel::new(
                r * q.axis_body(),
                r * p.normal_body,
                p.area_m2,
                r * p.centre_of_pressure_body_m,
                p.specular,
                p.diffuse,
            )
            .unwrap()
        })
        .collect();
    PlateModel::new(body, panels)
        .unwrap()
        .with_drag_coefficient(model.drag_coefficient())
        .unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn eo_drag_matches_projected_areas_and_dissipates(u in dir(), e in dir(), speed in 6500.0..8000.0f64,
                                                     rho in 1e-14..1e-10f64, cx in -0.2..0.2f64, cz in -0.2..0.2f64) {
        let m = PlateModel::eo_default();
        let v = u * speed;
        let com = V3::new(cx, 0.05, cz);
        let ft = drag_force_torque_body(&m, &v, rho, &e, &com).unwrap();
        let want = eo_drag_closed_form(v, rho, 2.2, e);
        prop_assert!((ft.force_body_n - want).norm() <= 1e-12 * want.norm(), "{:?} vs {:?}", ft.force_body_n, want);
        // Drag only removes energy: power −F·v ≥ 0 (and F ∥ −v).
        prop_assert!(-ft.force_body_n.dot(&v) >= 0.0);
        prop_assert!(ft.force_body_n.cross(&v).norm() <= 1e-12 * ft.force_body_n.norm() * speed);
        // Torque about the com: Σ r_i × F_i with F ∥ v̂ on every plate is (r_cp^eff − com) × F,
        // so it is ⊥ F.
        prop_assert!(ft.torque_body_nm.dot(&ft.force_body_n).abs() <= 1e-9 * ft.torque_body_nm.norm() * ft.force_body_n.norm() + 1e-30);
    }

    #[test]
    fn eo_srp_matches_the_photon_balance_plate_by_plate(e in dir(), nu in 0.0..1.0f64, dist in 0.98..1.02f64,
                                                       cx in -0.3..0.3f64, cy in -0.3..0.3f64, cz in -0.3..0.3f64) {
        let m = PlateModel::eo_default();
        let com = V3::new(cx, cy, cz);
        let to_sun = e * (dist * AU_M);
        let ft = srp_force_torque_body(&m, &to_sun, nu, &com).unwrap();
        let p = nu * SOLAR_PRESSURE_1AU_N_M2 / (dist * dist);
        let want = eo_srp_reference(e, p, com);
        let scale = SOLAR_PRESSURE_1AU_N_M2 * 60.0;
        prop_assert!((ft.force_body_n - want.force_body_n).norm() <= 1e-12 * scale);
        prop_assert!((ft.torque_body_nm - want.torque_body_nm).norm() <= 1e-12 * scale * 7.0);
        // Radiation pushes away from the Sun: F·e ≤ 0.
        prop_assert!(ft.force_body_n.dot(&e) <= 1e-30);
    }

    #[test]
    fn symmetric_box_has_no_torque_about_its_centre(u in dir(), e in dir(), rho in 1e-14..1e-10f64) {
        // For a rectangular box, each lit face's force is α e + β n_i at r_i ∥ n_i, so the
        // torque is Σ α_i r_i × e with α_i ∝ A_i |r_i| cos θ_i (and A_i |r_i| = volume/2 for
        // every face): the sum is ∝ (Σ ±cos θ_i n_i) × e = e × e = 0.
        let m = bus_only();
        let d = drag_force_torque_body(&m, &(u * 7500.0), rho, &e, &V3::zeros()).unwrap();
        prop_assert!(d.torque_body_nm.norm() <= 1e-12 * d.force_body_n.norm().max(1e-30));
        let s = srp_force_torque_body(&m, &(e * AU_M), 1.0, &V3::zeros()).unwrap();
        prop_assert!(s.torque_body_nm.norm() <= 1e-12 * s.force_body_n.norm());
        // Off the centre the torque is (c_p − com) × F with c_p the centre: −com × F.
        let com = V3::new(0.1, -0.2, 0.3);
        let s2 = srp_force_torque_body(&m, &(e * AU_M), 1.0, &com).unwrap();
        prop_assert!((s2.torque_body_nm + com.cross(&s2.force_body_n)).norm() <= 1e-12 * s2.force_body_n.norm());
    }

    #[test]
    fn forces_rotate_with_the_attitude(u in dir(), e in dir(), ax in dir(), angle in -3.1..3.1f64) {
        // Rotating the whole spacecraft (plates, panels' axes) and the inputs rotates the
        // force and the torque.
        let r = Rotation3::from_axis_angle(&Unit::new_normalize(ax), angle);
        let m = PlateModel::eo_default();
        let mr = rotated(&m, &r);
        let com = V3::new(0.1, 0.0, -0.05);
        let d = drag_force_torque_body(&m, &(u * 7500.0), 1e-12, &e, &com).unwrap();
        let dr = drag_force_torque_body(&mr, &(r * u * 7500.0), 1e-12, &(r * e), &(r * com)).unwrap();
        prop_assert!((dr.force_body_n - r * d.force_body_n).norm() <= 1e-11 * d.force_body_n.norm());
        prop_assert!((dr.torque_body_nm - r * d.torque_body_nm).norm() <= 1e-11 * d.force_body_n.norm() * 7.0);
        let s = srp_force_torque_body(&m, &(e * AU_M), 1.0, &com).unwrap();
        let sr = srp_force_torque_body(&mr, &(r * e * AU_M), 1.0, &(r * com)).unwrap();
        prop_assert!((sr.force_body_n - r * s.force_body_n).norm() <= 1e-11 * s.force_body_n.norm());
        prop_assert!((sr.torque_body_nm - r * s.torque_body_nm).norm() <= 1e-11 * s.force_body_n.norm() * 7.0);
    }
}

/// Largest change of force (and torque / 7 m) between successive Sun directions on
/// `e(θ)`, θ over a full turn in `steps` steps, for SRP and drag (flow along body x).
fn max_steps(e_of: impl Fn(f64) -> V3, steps: u32) -> (f64, f64, f64) {
    let m = PlateModel::eo_default();
    let com = V3::new(0.05, 0.02, -0.1);
    let v = V3::new(7500.0, 0.0, 0.0);
    let dth = 2.0 * std::f64::consts::PI / f64::from(steps);
    let eval = |th: f64| {
        let e = e_of(th);
        let s = srp_force_torque_body(&m, &(e * AU_M), 1.0, &com).unwrap();
        let d = drag_force_torque_body(&m, &v, 1e-12, &e, &com).unwrap();
        (s, d)
    };
    let jump = |a: &ForceTorque, b: &ForceTorque| {
        (a.force_body_n - b.force_body_n)
            .norm()
            .max((a.torque_body_nm - b.torque_body_nm).norm() / 7.0)
    };
    let (mut s0, mut d0) = eval(0.0);
    let (mut max_ds, mut max_dd) = (0.0_f64, 0.0_f64);
    for k in 1..=steps {
        let (s, d) = eval(f64::from(k) * dth);
        max_ds = max_ds.max(jump(&s, &s0));
        max_dd = max_dd.max(jump(&d, &d0));
        (s0, d0) = (s, d);
    }
    (max_ds, max_dd, dth)
}

#[test]
fn forces_are_continuous_while_the_panels_track_the_sun() {
    // Scales: full SRP force ≈ P·60 m²·1.3; drag ≈ ½ρ C_d 52 m² v². A jump would be
    // O(scale); a Lipschitz change is O(scale · dθ · turning rate of the panel normal).
    let srp_scale = SOLAR_PRESSURE_1AU_N_M2 * 60.0 * 1.3;
    let drag_scale = 0.5 * 1e-12 * 2.2 * 52.24 * 7500.0 * 7500.0;
    // 1. A great circle through the panels' axis (body y): the tracking normal flips sign
    // there, where the Sun sees the panels edge-on: the solar force is continuous.
    let (ds, _, dth) = max_steps(
        |th| V3::new(0.3 * th.sin(), th.cos(), th.sin()).normalize(),
        10_000,
    );
    assert!(
        ds < 3.0 * srp_scale * dth,
        "SRP step {ds:e} vs scale·dθ {:e}",
        srp_scale * dth
    );
    // 2. A circle passing 0.05 rad from the axis: the normal turns by ≈ 180° over ≈ 0.1
    // rad of θ (rate ≲ 1/0.05), both forces change smoothly at that rate.
    let miss = 0.05_f64;
    let (ds, dd, dth) = max_steps(
        |th| V3::new(0.3 * th.sin() + miss, th.cos(), th.sin()).normalize(),
        20_000,
    );
    assert!(ds < 3.0 * srp_scale * dth / miss, "SRP step {ds:e}");
    assert!(
        dd < 3.0 * drag_scale * dth / miss,
        "drag step {dd:e} vs {:e}",
        drag_scale * dth / miss
    );
    // Halving the step halves the largest change (continuity, not a jump).
    let (ds2, dd2, _) = max_steps(
        |th| V3::new(0.3 * th.sin() + miss, th.cos(), th.sin()).normalize(),
        40_000,
    );
    assert!(
        ds2 < 0.6 * ds && dd2 < 0.6 * dd,
        "{ds2:e}/{ds:e} {dd2:e}/{dd:e}"
    );
    // 3. Exactly on the axis the ideal tracker's angle is undefined: the reference normal
    // (+z) is used, and the drag (which needs an angle) takes that orientation; the
    // simulator's panel-angle state should use `SunTrackingPanel::plate_at_normal` there.
    let m = PlateModel::eo_default();
    assert_eq!(m.panels()[0].normal_body(&V3::y()), V3::z());
    let on_axis = srp_force_torque_body(&m, &(V3::y() * AU_M), 1.0, &V3::zeros()).unwrap();
    let bus_only =
        srp_force_torque_body(&bus_only(), &(V3::y() * AU_M), 1.0, &V3::zeros()).unwrap();
    assert!((on_axis.force_body_n - bus_only.force_body_n).norm() < 1e-20);
}
