//! End to end with thrusters and magnetorquers (issue 4): the EO 41 N·s session raises the
//! semi-major axis by the closed-form 2aΔv/v with the propellant its I_sp implies, and the
//! magnetic drive unloads the CMG cluster without ever increasing |H| when |κ| ≤ 1/2.
mod support;
use sim::env::MU_EARTH_M3_S2;
use sim::scenario::{RunOptions, load_file, run};
use std::path::Path;

fn scenario(name: &str) -> sim::scenario::Scenario {
    load_file(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(name),
    )
    .unwrap()
}

#[test]
fn orbit_raising_session_delivers_41_ns_in_11_periods() {
    let sc = scenario("eo_orbit_raise.toml");
    let dir = support::temp_dir("orbit-raise");
    let out = run(
        &sc,
        RunOptions {
            out_dir: Some(dir.clone()),
            ..Default::default()
        },
    )
    .unwrap();
    let m = &out.summary.metrics;
    let p = m.propulsion.as_ref().unwrap();
    // 11 PWM periods, none scaled: the demand (41 N·s / 11 per period) fits in 32 s.
    assert_eq!(p.thruster_commands, 11);
    assert_eq!(p.scaled_commands, 0);
    // Gauss: a tangential Δv on a circular orbit changes a by 2 a Δv / v (Δv ≪ v).
    let a0 = p.semi_major_axis_start_m;
    let v = (MU_EARTH_M3_S2 / a0).sqrt();
    let dv = 41.0 / sc.spacecraft.mass_kg;
    let expected = 2.0 * a0 * dv / v;
    let got = p.semi_major_axis_end_m - a0;
    assert!(
        (got - expected).abs() < 0.01 * expected,
        "Δa {got} m vs {expected} m"
    );
    // Propellant: every thruster-second burns P^m/I_sp; the on-times come from the log.
    let msgs = support::read_mcap(&dir.join("run.mcap"));
    let on_time: f64 = msgs
        .iter()
        .filter(|m| m.0 == "/thrusters/command")
        .map(|m| {
            m.3["on_times_s"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .sum::<f64>()
        })
        .sum();
    let thrusters = sc.thrusters.as_ref().unwrap();
    let expected_kg = 0.083 * on_time / thrusters.isp_m_s;
    assert!(
        (p.propellant_kg - expected_kg).abs() < 1e-3 * expected_kg,
        "{} vs {expected_kg}",
        p.propellant_kg
    );
    // The along-track impulse is 41 N·s, so Σ τ P^m ≥ 41 N·s (cant losses only add).
    assert!(
        0.083 * on_time >= 41.0 * 0.999,
        "Σ τ P^m = {}",
        0.083 * on_time
    );
    // Attitude held by the CMGs through the burn.
    assert!(
        m.att_err_rms_arcsec < 3.0 && m.att_err_max_arcsec < 10.0,
        "{m:?}"
    );
    assert!(
        msgs.iter()
            .any(|m| m.0 == "/thrusters/state" && m.3["firing"].as_u64().unwrap() > 0)
    );
}

#[test]
fn magnetic_unloading_reduces_the_cluster_momentum() {
    let mut sc = scenario("eo_unloading.toml");
    sc.simulation.duration_s = 6000.0;
    let out = run(&sc, RunOptions::default()).unwrap();
    let p = out.summary.metrics.propulsion.as_ref().unwrap();
    assert!(p.unloading_periods > 100);
    // Never increases |H| over a period planned with |κ| ≤ 1/2 (SPEC §4), and unloads.
    assert!(p.max_h_norm_increase_nms <= 0.0, "{p:?}");
    assert!(
        p.h_norm_last_plan_nms < 0.5 * p.h_norm_first_plan_nms,
        "{p:?}"
    );
    // Initial |H| = |{2.5, 0.4, 0.8}| (SPEC §9).
    assert!(
        (p.h_norm_first_plan_nms - (2.5f64 * 2.5 + 0.16 + 0.64).sqrt()).abs() < 0.05,
        "{p:?}"
    );
    // The planned L × B is fed forward into the attitude law: the hold stays at the noise level.
    let m = &out.summary.metrics;
    assert!(
        m.att_err_rms_arcsec < 3.0 && m.att_err_max_arcsec < 10.0,
        "{m:?}"
    );
}
