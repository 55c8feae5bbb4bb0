"""gnc.env surface forces: the conical Earth shadow against satkit 0.24.1 and a 50-digit
evaluation of Montenbruck & Gill §3.4.2 (crates/sim/tests/data/surface_satkit.json,
generated offline by tools/reference/surface_satkit.py); flat-plate drag and solar
radiation pressure against closed forms."""

import json
import math
import pathlib

import numpy as np
import pytest

from gnc import env

DATA = pathlib.Path(__file__).resolve().parents[2] / "crates/sim/tests/data"
AU = 149_597_870_700.0
P0 = 1367.0 / 299_792_458.0


def satkit():
    return json.loads((DATA / "surface_satkit.json").read_text())


def test_shadow_fraction_matches_satkit_and_mpmath():
    doc = satkit()
    worst_sk = worst_mp = 0.0
    for c in doc["cases"]:
        nu = env.shadow_fraction(c["r_sat_m"], c["r_sun_m"])
        assert 0.0 <= nu <= 1.0
        worst_sk = max(worst_sk, abs(nu - c["nu"]))
        worst_mp = max(worst_mp, abs(nu - c["nu_mp"]))
    assert worst_sk < 1e-9 and worst_mp < 1e-12, (worst_sk, worst_mp)


def orbit_pos(o, t):
    n = math.sqrt(o["mu_m3_s2"] / o["radius_m"] ** 3)
    u = n * t
    co, so = math.cos(o["raan_rad"]), math.sin(o["raan_rad"])
    ci, si = math.cos(o["inc_rad"]), math.sin(o["inc_rad"])
    cu, su = math.cos(u), math.sin(u)
    return o["radius_m"] * np.array([co * cu - so * su * ci, so * cu + co * su * ci, su * si])


def test_eclipse_events_match_satkit():
    doc = satkit()
    o, ev = doc["orbit"], doc["events"]
    sun = np.array(o["r_sun_m"])

    def root(f, lo, hi):
        flo = f(lo)
        assert flo * f(hi) < 0
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            if (f(mid) < 0) == (flo < 0):
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)

    pen = lambda t: env.shadow_function(orbit_pos(o, t), sun)  # noqa: E731
    umb = lambda t: env.umbra_function(orbit_pos(o, t), sun)  # noqa: E731
    for name, f in [("penumbra_entry_s", pen), ("umbra_entry_s", umb),
                    ("umbra_exit_s", umb), ("penumbra_exit_s", pen)]:
        t = root(f, ev[name] - 5.0, ev[name] + 5.0)
        assert abs(t - ev[name]) < 1e-3, (name, t, ev[name])
    # satkit's shadowed samples along the orbit (it loses ~1e-6 near the edges)
    for t, nu_sk, nu_mp in doc["orbit_samples"]:
        nu = env.shadow_fraction(orbit_pos(o, t), sun)
        assert abs(nu - nu_mp) < 1e-12 and abs(nu - nu_sk) < 1e-6


def test_shadow_closed_forms():
    sun = np.array([AU, 0.0, 0.0])
    r = 6378137.0 + 600e3
    assert env.shadow_fraction([-r, 0, 0], sun) == 0.0
    assert env.shadow_fraction([0, r, 0], sun) == 1.0
    assert env.shadow_function([0, r, 0], sun) > 0 > env.shadow_function([-r, 0, 0], sun)
    # penumbra edge at φ = b + a from the anti-Sun axis (b = asin(R_E/r), a the Sun's
    # apparent radius), up to the Sun's parallax r/AU
    a = math.asin(695_700_000.0 / AU)
    b = math.asin(6378137.0 / r)
    for phi, lit in [(b + a + 1e-4, True), (b + a - 1e-4, False)]:
        p = [-r * math.cos(phi), r * math.sin(phi), 0.0]
        assert (env.shadow_fraction(p, sun) == 1.0) == lit


def plate(area, n, cp=(0.0, 0.0, 0.0), s=0.0, d=0.0):
    return {"area_m2": area, "normal_body": n, "centre_of_pressure_body_m": cp,
            "specular": s, "diffuse": d}


def test_srp_normal_incidence_and_torque_sum():
    s, d, area = 0.3, 0.4, 2.0
    cp1, cp2 = np.array([1.0, 0.5, 0.0]), np.array([-0.5, 0.0, 2.0])
    n1 = np.array([1.0, 0.0, 0.0])
    n2 = np.array([0.0, 0.6, 0.8])
    m = env.PlateModel([plate(area, n1, cp1, s, d), plate(3.0, n2, cp2, 0.1, 0.2)])
    com = np.array([0.1, 0.2, -0.3])
    # Sun along n1 at 1 AU: plate 1 at normal incidence F = −P A (1 + s + 2d/3) n1;
    # plate 2 is edge-on (n2 ⊥ x): no force.
    f, t = env.srp_force_torque(n1 * AU, 1.0, com_body_m=com, model=m)
    want = -P0 * area * (1 + s + 2 * d / 3) * n1
    np.testing.assert_allclose(f, want, rtol=1e-12)
    np.testing.assert_allclose(t, np.cross(cp1 - com, want), rtol=1e-12, atol=1e-22)
    # Oblique Sun lighting both: torque = Σ (cp − com) × F_i with F_i from the photon
    # balance (absorbed −e, specular −2 cos θ n, diffuse −e − 2n/3, per unit P A cos θ).
    e = np.array([1.0, 1.0, 1.0]) / math.sqrt(3)
    total_f, total_t = np.zeros(3), np.zeros(3)
    for (a_, n_, cp_, s_, d_) in [(area, n1, cp1, s, d), (3.0, n2, cp2, 0.1, 0.2)]:
        c = n_ @ e
        fl = P0 * a_ * c
        fi = fl * ((1 - s_ - d_) * -e + s_ * (-2 * c * n_) + d_ * (-e - 2 * n_ / 3))
        total_f += fi
        total_t += np.cross(cp_ - com, fi)
    f, t = env.srp_force_torque(e * AU, 1.0, com_body_m=com, model=m)
    np.testing.assert_allclose(f, total_f, rtol=1e-12)
    np.testing.assert_allclose(t, total_t, rtol=1e-12)
    # shadow fraction and distance scaling
    f2, _ = env.srp_force_torque(e * 2 * AU, 0.5, com_body_m=com, model=m)
    np.testing.assert_allclose(f2, total_f / 8, rtol=1e-12)


def test_drag_on_the_eo_model_from_projected_areas():
    m = env.PlateModel.eo_default()
    assert m.cd == 2.2 and abs(m.total_area_m2 - 66.48) < 1e-12
    rng = np.random.default_rng(5)
    for _ in range(50):
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)
        e = rng.normal(size=3)
        v = 7500.0 * u
        f, t = env.drag_force_torque(v, 1e-12, e)
        # panel normal ⊥ y closest to the Sun: (e_x, 0, e_z)/|…|
        n = np.array([e[0], 0.0, e[2]]) / math.hypot(e[0], e[2])
        np.testing.assert_allclose(m.panel_normals_body(e)[0], n, atol=1e-15)
        area = 2.24 * abs(u[0]) + 2.8 * abs(u[1]) + 3.2 * abs(u[2]) + 50.0 * abs(n @ u)
        assert abs(m.projected_area_m2(u, e) - area) < 1e-12
        np.testing.assert_allclose(f, -0.5 * 1e-12 * 2.2 * area * 7500.0**2 * u, rtol=1e-12)
        assert -(f @ v) >= 0.0
        # symmetric bus and panels about the origin: the torque about it is zero
        assert np.linalg.norm(t) < 1e-12 * np.linalg.norm(f)


def test_cannonball_forms():
    rho, cda_m = 2e-13, 0.11
    v = np.array([0.0, 7500.0, 100.0])
    a = env.cannonball_drag_acceleration(rho, v, cda_m)
    np.testing.assert_allclose(a, -0.5 * rho * cda_m * np.linalg.norm(v) * v, rtol=1e-14)
    sun = np.array([AU, 0.0, 0.0])
    r = np.array([0.0, 7e6, 0.0])
    a = env.cannonball_srp_acceleration(r, sun, 0.06, 1.0)
    d = np.linalg.norm(r - sun)
    np.testing.assert_allclose(a, P0 * (AU / d) ** 2 * 0.06 * (r - sun) / d, rtol=1e-12)
    w = 7.292115e-5
    rv = env.atmosphere_relative_velocity([7e6, 0, 0], [0, 7500.0, 0])
    np.testing.assert_allclose(rv, [0, 7500.0 - w * 7e6, 0], rtol=1e-14)


@pytest.mark.parametrize(
    "call, needle",
    [
        (lambda: env.shadow_fraction([np.nan, 0, 0], [AU, 0, 0]), "r_sat_m"),
        (lambda: env.shadow_fraction([7e6, 0], [AU, 0, 0]), "r_sat_m"),
        (lambda: env.shadow_fraction([7e6, 0, 0], [7e6, 0, 0]), "r_sun_m"),
        (lambda: env.drag_force_torque([7500, 0, 0], -1.0, [1, 0, 0]), "rho_kg_m3"),
        (lambda: env.drag_force_torque([7500, 0, 0], 1e-12, [1, 0, 0], com_body_m=[0, 0]), "com_body_m"),
        (lambda: env.srp_force_torque([AU, 0, 0], 1.5), "shadow_fraction"),
        (lambda: env.srp_force_torque([1.0, 0, 0], 1.0), "sun_from_sat_body_m"),
        (lambda: env.cannonball_drag_acceleration(1e-12, [1, 0, 0], -0.1), "cd_a_over_m_m2_kg"),
        (lambda: env.PlateModel([plate(1.0, [0, 0, 2.0])]), "normal_body"),
        (lambda: env.PlateModel([plate(0.0, [0, 0, 1.0])]), "area_m2"),
        (lambda: env.PlateModel([plate(1.0, [0, 0, 1.0], s=0.6, d=0.6)]), "specular + diffuse"),
        (lambda: env.PlateModel([{**plate(1.0, [0, 0, 1.0]), "colour": 1}]), "colour"),
        (lambda: env.PlateModel([{"area_m2": 1.0}]), "missing key"),
        (lambda: env.PlateModel([]), "plates"),
        (lambda: env.PlateModel([plate(1.0, [0, 0, 1.0])], cd=0.0), "cd"),
        (lambda: env.PlateModel([], panels=[{
            "area_m2": 1.0, "axis_body": [0, 1, 0], "reference_normal_body": [0, 1, 0],
            "centre_of_pressure_body_m": [0, 0, 0], "specular": 0.1, "diffuse": 0.1}]),
         "reference_normal_body"),
    ],
)
def test_bad_input_is_a_value_error_naming_the_argument(call, needle):
    with pytest.raises(ValueError, match=needle.replace("+", r"\+")):
        call()


def test_custom_panel_tracks_the_sun():
    m = env.PlateModel([], panels=[{
        "area_m2": 10.0, "axis_body": [0, 0, 1], "reference_normal_body": [1, 0, 0],
        "centre_of_pressure_body_m": [0, 0, 0], "specular": 0.0, "diffuse": 0.0}])
    # Sun 30° above the panel's rotation plane: cos θ = cos 30°, absorbing plate.
    e = np.array([0.0, math.cos(math.radians(30)), math.sin(math.radians(30))])
    f, _ = env.srp_force_torque(e * AU, 1.0, model=m)
    np.testing.assert_allclose(f, -P0 * 10.0 * math.cos(math.radians(30)) * e, rtol=1e-12)
